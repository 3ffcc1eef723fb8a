/*
 * libchute - geodesy: the simulation's local frame on the WGS84 ellipsoid (docs/model.md,
 * "Geographic frame").
 *
 * The equations of motion stay in the local Cartesian frame (x east, y north, z up at the
 * release), so every result without a geographic origin is what it always was. A simulation
 * given a geographic origin also carries the payload's latitude and longitude: after each
 * accepted step the step's horizontal displacement (de, dn) is read as local east and north
 * at the body and integrated along the step's chord,
 *
 *     dlat = dn / (M(lat) + h),   dlon = de / ((N(lat) + h) cos lat),
 *
 * with M, N the WGS84 meridian and prime-vertical radii of curvature and h the origin's
 * reference height (the ground's: the metres of x and y are metres on the ground). A steady
 * wind of constant local azimuth thus moves the body along a rhumb line.
 *
 * Near a pole east and north lose their meaning: a track that comes within 1 m of the
 * Earth's axis ((N + h) cos lat < 1 m) stops; the run goes on in the local frame and the
 * latitude/longitude getters then fail with CHUTE_E_STATE (chute_sim_get_geo_stop says when).
 */
#ifndef CHUTE_GEODESY_H
#define CHUTE_GEODESY_H
#include "common.h"
#include "sim.h"
#ifdef __cplusplus
extern "C" {
#endif

#define CHUTE_WGS84_A 6378137.0              /**< semi-major axis, m */
#define CHUTE_WGS84_F (1.0 / 298.257223563)  /**< flattening */

/**
 * WGS84 radii of curvature at geodetic latitude lat_deg (in [-90, 90]): meridian M and prime
 * vertical N, m (either output may be NULL).
 */
CHUTE_API int chute_wgs84_radii(double lat_deg, double *meridian_m, double *prime_vertical_m);

/**
 * The point reached from (lat_deg, lon_deg) by moving east_m east and north_m north along a
 * straight chord of the local frame, at height_m above the ellipsoid: the integral of the
 * equations above along the chord (fourth-order Runge-Kutta in the chord's parameter; its
 * error is below 1e-9 of the displacement for chords up to 10 km below 85 deg). Longitude
 * in [-180, 180]. CHUTE_E_INVALID_ARG for a latitude outside [-90, 90], a non-finite input,
 * a chord longer than 100 km, or one that passes within 1 m of the axis.
 */
CHUTE_API int chute_geo_move(double lat_deg, double lon_deg, double height_m, double east_m, double north_m,
                             double *lat_out_deg, double *lon_out_deg);

/**
 * The simulation's geographic origin: the local point (x0_m, y0_m) is at latitude lat_deg in
 * (-90, 90), longitude lon_deg in [-180, 180]; height_m (|h| <= 100 km: the ground's) is
 * added to the radii. The payload's track starts at the next run (or step) from its
 * position then, placed by chute_geo_move from the origin. Without one (the default) nothing
 * geographic is computed.
 */
CHUTE_API int chute_sim_set_geo_origin(chute_sim *s, double lat_deg, double lon_deg, double x0_m, double y0_m,
                                       double height_m);
/** Removes the geographic origin. */
CHUTE_API int chute_sim_clear_geo_origin(chute_sim *s);
/** The origin as set (any output may be NULL); CHUTE_E_STATE when there is none. */
CHUTE_API int chute_sim_get_geo_origin(const chute_sim *s, double *lat_deg, double *lon_deg, double *x0_m,
                                       double *y0_m, double *height_m);
/**
 * The payload mass centre's latitude and longitude at the current state (degrees; inside a
 * recorder callback, at the recorded row). CHUTE_E_STATE without an origin, or after the
 * track stopped near a pole (the message says where).
 */
CHUTE_API int chute_sim_get_geo_position(const chute_sim *s, double *lat_deg, double *lon_deg);
/** The same at the landing of the last run (CHUTE_E_STATE also when it did not land). */
CHUTE_API int chute_sim_get_landing_geo(const chute_sim *s, double *lat_deg, double *lon_deg);
/**
 * Whether the track stopped near a pole since the state was set: *stopped 0 or 1, and then
 * the time and latitude of its last point (either may be NULL). CHUTE_E_STATE without an origin.
 */
CHUTE_API int chute_sim_get_geo_stop(const chute_sim *s, int *stopped, double *t_s, double *lat_deg);

#ifdef __cplusplus
}
#endif
#endif
