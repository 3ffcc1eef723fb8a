/*
 * The local frame on WGS84 (chute/geodesy.h, docs/model.md "Geographic frame"): the radii of
 * curvature, the chord quadrature that carries a latitude and longitude along local east and
 * north displacements (the simulation's geographic origin and track: lib/sim/sim_geo.c).
 *
 * The quadrature. Along a chord of the local frame, P(u) = P0 + u (de, dn), u in [0, 1], the
 * body moves east and north at the rates de and dn (per unit u), so
 *     dlat/du = dn / (M(lat) + h),   dlon/du = de / ((N(lat) + h) cos lat).
 * The right-hand side depends on the latitude alone; classical RK4 in u integrates it with a
 * local error of order (dlat)^5 times the derivatives of 1/M and 1/(N cos lat), which grow as
 * tan(lat)^4 towards a pole: at 85 deg a 5 km piece errs by about 1e-12 of its length, so
 * chords are cut into pieces of at most 5 km. A straight chord of constant direction is a
 * rhumb line; a curved path is followed by the chords of the accepted steps (the 6-DOF's are
 * centimetres, the 3-DOF's at most a few hundred metres), whose midpoint-of-chord error
 * against the curved path is of order (step)^3 of its curvature.
 */
#include <string.h>
#include "internal.h"
#include "geodesy.h"

#define PIECE_MAX_M 5000.0
#define LAT_EDGE (0.5 * 3.14159265358979323846)

int chute_wgs84_radii(double lat_deg, double *meridian_m, double *prime_vertical_m)
{
    if (!(fabs(lat_deg) <= 90.0)) return CHUTE_E_INVALID_ARG;
    double m, n;
    chute_i_wgs84_radii_sin(sin(lat_deg * CH_GEO_DEG), &m, &n);
    if (meridian_m) *meridian_m = m;
    if (prime_vertical_m) *prime_vertical_m = n;
    return CHUTE_OK;
}

/* The rates at latitude lat: dlat and dlon per unit chord parameter; -1 near the axis. */
static int rates(double lat, double h, double de, double dn, double *rl, double *ro)
{
    if (!(fabs(lat) < LAT_EDGE)) return -1;
    double m, n;
    chute_i_wgs84_radii_sin(sin(lat), &m, &n);
    double r = (n + h) * cos(lat);
    if (!(r >= CH_GEO_AXIS_MIN_M)) return -1;
    *rl = dn / (m + h);
    *ro = de / r;
    return 0;
}

int chute_i_geo_move(double *lat, double *lon, double h, double de, double dn)
{
    double len = hypot(de, dn);
    if (len == 0.0) return 0;
    double pieces = ceil(len / PIECE_MAX_M);
    int np = pieces > 1.0 ? (int)pieces : 1;
    double pe = de / np, pn = dn / np, la = *lat, lo = *lon;
    for (int i = 0; i < np; i++) {
        double a1, b1, a2, b2, a3, b3, a4, b4, ae, be;
        if (rates(la, h, pe, pn, &a1, &b1) || rates(la + 0.5 * a1, h, pe, pn, &a2, &b2) ||
            rates(la + 0.5 * a2, h, pe, pn, &a3, &b3) || rates(la + a3, h, pe, pn, &a4, &b4))
            return -1;
        double nla = la + (a1 + 2.0 * (a2 + a3) + a4) / 6.0;
        if (rates(nla, h, pe, pn, &ae, &be)) return -1; /* the piece's end too stays off the axis */
        lo += (b1 + 2.0 * (b2 + b3) + b4) / 6.0;
        la = nla;
    }
    *lat = la;
    *lon = lo;
    return 0;
}


int chute_geo_move(double lat_deg, double lon_deg, double height_m, double east_m, double north_m,
                   double *lat_out_deg, double *lon_out_deg)
{
    if (!lat_out_deg || !lon_out_deg) return CHUTE_E_INVALID_ARG;
    if (!(fabs(lat_deg) <= 90.0) || !isfinite(lon_deg) || !(fabs(height_m) <= 1e5) || !isfinite(east_m) ||
        !isfinite(north_m) || !(hypot(east_m, north_m) <= 1e7))
        return CHUTE_E_INVALID_ARG;
    double la = lat_deg * CH_GEO_DEG, lo = lon_deg * CH_GEO_DEG;
    if (chute_i_geo_move(&la, &lo, height_m, east_m, north_m) != 0) return CHUTE_E_INVALID_ARG;
    *lat_out_deg = la / CH_GEO_DEG;
    *lon_out_deg = chute_i_geo_wrap180(lo / CH_GEO_DEG);
    return CHUTE_OK;
}

