/*
 * Geographic outputs of a Monte Carlo run with a geographic release point: landings.geojson
 * (RFC 7946: [longitude, latitude] order, counter-clockwise rings) and landings.kml. Both hold
 * the landing points, the release and target points, the mean, the CEP circle about the mean,
 * the 50/90/95/99 % ellipses as polygons (filled with transparency in KML) and the config's
 * drop zones with P(in zone); the KML mean carries the statistics as its description.
 */
#ifndef CLI_GEOFILE_H
#define CLI_GEOFILE_H
#include <stdio.h>
#include "config.h"
#include "geo.h"
#include "results.h"

/* Coordinates are written to 1e-7 degrees (about 1 cm): what a landing point means. */
#define GEO_DECIMALS 7

void geofile_geojson(FILE *f, const mc_results *r, const cli_config *cfg, const geo_origin *geo);
void geofile_kml(FILE *f, const mc_results *r, const cli_config *cfg, const geo_origin *geo);

/* Pieces for other geographic files (carp.geojson, trajectory.geojson): */
#include "json.h"
/* [lon, lat] rounded to GEO_DECIMALS, as an array item. */
void geofile_gj_lonlat(json_w *w, double lon, double lat);
/* Opens a Point Feature at (x, y) and writes its geometry; the caller adds properties and closes it. */
void geofile_gj_begin_point(json_w *w, const geo_origin *g, double x, double y);
/* The config's zones as Polygon Features (counter-clockwise, closed), with P(in zone) when r has statistics (r may be NULL). */
void geofile_gj_zones(json_w *w, const cli_config *cfg, const geo_origin *g, const mc_results *r);
/* The release point as a Point Feature with its altitude (m MSL), heading (deg true) and ground
 * speed from the horizontal velocity (left out when it is 0); vel may be NULL. */
void geofile_gj_release(json_w *w, const geo_origin *g, const double pos[3], const double vel[3], const char *kind);
/* The same as a KML Placemark at its altitude (absolute, extruded to the ground), the values in
 * its description (after `description`, may be NULL) and ExtendedData. */
void geofile_kml_release(FILE *f, const geo_origin *g, const double pos[3], const double vel[3], const char *name,
                         const char *description);
/* The KML styles: landing, mark, outline, zone, track, window. */
void geofile_kml_styles(FILE *f);
void geofile_kml_point(FILE *f, const geo_origin *g, double x, double y, const char *name, const char *style,
                       const char *description);
void geofile_kml_zones(FILE *f, const cli_config *cfg, const geo_origin *g, const mc_results *r);

#endif
