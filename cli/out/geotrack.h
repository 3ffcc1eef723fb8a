/*
 * Geographic outputs of `chute sim` with a geographic release: trajectory.kml (the payload's
 * 3-D track, altitudeMode absolute: z is the altitude the config's release.altitude_m and
 * release.ground_altitude_m are given in) and trajectory.geojson (a LineString of
 * [longitude, latitude, altitude], RFC 7946), with the release and landing points. The first
 * point of the track is the first recorded row: the release.
 */
#ifndef CLI_GEOTRACK_H
#define CLI_GEOTRACK_H
#include <stddef.h>
#include <stdio.h>
#include "geo.h"

/* Most track points written: longer recordings are thinned evenly, keeping the first and last. */
#define GEOTRACK_MAX_POINTS 20000

typedef struct geotrack {
    size_t n;
    const double *t, *x, *y, *z;   /* payload track, n points */
    const geo_origin *geo;
    const char *title;             /* the run, for names */
    const char *description;       /* landing statistics for the placemarks (may be NULL) */
    const double *lat, *lon;       /* the library's track (chute_sim_get_geo_position), n points; NULL:
                                      geo's conversion of x, y */
} geotrack;

void geotrack_kml(FILE *f, const geotrack *g);
void geotrack_geojson(FILE *f, const geotrack *g);

#endif
