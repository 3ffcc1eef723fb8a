/* The WGS84 frame shared by the simulation, the terrain and the tool (geodesy.c). Not installed. */
#ifndef CHUTE_LIB_GEODESY_H
#define CHUTE_LIB_GEODESY_H
#include <math.h>
#include "chute/geodesy.h"

#define CH_GEO_DEG (3.14159265358979323846 / 180.0)
/* A track stops where the distance to the Earth's axis, (N + h) cos lat, falls below this (m). */
#define CH_GEO_AXIS_MIN_M 1.0

/*
 * Meridian (m) and prime-vertical (n) radii of curvature from s = sin(latitude): the one
 * arithmetic of the library and the tool (the terrain's placement and the CLI's tangent
 * plane use it, so their numbers are those they always had).
 */
static inline void chute_i_wgs84_radii_sin(double s, double *m, double *n)
{
    const double e2 = CHUTE_WGS84_F * (2.0 - CHUTE_WGS84_F);
    double w = sqrt(1.0 - e2 * s * s);
    *n = CHUTE_WGS84_A / w;
    *m = CHUTE_WGS84_A * (1.0 - e2) / (w * w * w);
}

/* The payload's geographic track: latitude, longitude (rad, longitude unwrapped) at the local
 * point (x, y) it was last advanced to. on: 0 not begun, 1 on, 2 stopped near a pole (at t). */
typedef struct chute_i_geo_track {
    double lat, lon, x, y, stop_t;
    int on;
} chute_i_geo_track;

/*
 * Moves (lat, lon) (rad) along the local chord (de, dn) (m) at height h: the chord is cut
 * into pieces of at most 5 km, each integrated by RK4 in its parameter. -1 (nothing written)
 * when a stage comes within CH_GEO_AXIS_MIN_M of the axis.
 */
int chute_i_geo_move(double *lat, double *lon, double h, double de, double dn);
/* A longitude (deg) into [-180, 180]. */
static inline double chute_i_geo_wrap180(double lon)
{
    if (!(fabs(lon) <= 540.0)) lon = fmod(lon, 360.0);
    while (lon > 180.0) lon -= 360.0;
    while (lon < -180.0) lon += 360.0;
    return lon;
}
#endif
