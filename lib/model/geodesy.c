/*
 * The local frame on WGS84 (chute/geodesy.h, docs/model.md "Geographic frame"): the radii of
 * curvature, the chord quadrature that carries a latitude and longitude along local east and
 * north displacements, and the simulation's geographic origin and track.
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
#include "sim_internal.h"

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

static double wrap180(double lon)
{
    if (!(fabs(lon) <= 540.0)) lon = fmod(lon, 360.0);
    while (lon > 180.0) lon -= 360.0;
    while (lon < -180.0) lon += 360.0;
    return lon;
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
    *lon_out_deg = wrap180(lo / CH_GEO_DEG);
    return CHUTE_OK;
}

/* ---------------------------------------------------------------- the simulation's track */

#define SIM_CHECK(s) do { if (!(s)) return CHUTE_E_INVALID_ARG; chute_i_clear(&(s)->err); } while (0)

int chute_sim_set_geo_origin(chute_sim *s, double lat_deg, double lon_deg, double x0_m, double y0_m, double height_m)
{
    SIM_CHECK(s);
    if (!(fabs(lat_deg) < 90.0))
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                            "geographic origin latitude_deg = %g must be in (-90, 90) (east and north are not "
                            "defined at a pole)",
                            lat_deg);
    if (!(fabs(lon_deg) <= 180.0))
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "geographic origin longitude_deg = %g must be in [-180, 180]",
                            lon_deg);
    CH_TRY(chute_i_check_finite(&s->err, "geographic origin x_m", x0_m));
    CH_TRY(chute_i_check_finite(&s->err, "geographic origin y_m", y0_m));
    if (!(fabs(height_m) <= 1e5))
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                            "geographic origin height_m = %g must be within 100 km of the ellipsoid", height_m);
    double m, n;
    chute_i_wgs84_radii_sin(sin(lat_deg * CH_GEO_DEG), &m, &n);
    if (!((n + height_m) * cos(lat_deg * CH_GEO_DEG) >= CH_GEO_AXIS_MIN_M))
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                            "geographic origin latitude_deg = %.17g is within %g m of the Earth's axis, where east "
                            "and north are not defined",
                            lat_deg, CH_GEO_AXIS_MIN_M);
    s->geo_set = 1;
    s->geo_lat0 = lat_deg;
    s->geo_lon0 = lon_deg;
    s->geo_x0 = x0_m;
    s->geo_y0 = y0_m;
    s->geo_h = height_m;
    s->geo.on = 0;
    s->land_geo_ok = 0;
    return CHUTE_OK;
}

int chute_sim_clear_geo_origin(chute_sim *s)
{
    SIM_CHECK(s);
    s->geo_set = 0;
    s->geo.on = 0;
    s->land_geo_ok = 0;
    return CHUTE_OK;
}

int chute_sim_get_geo_origin(const chute_sim *s, double *lat_deg, double *lon_deg, double *x0_m, double *y0_m,
                             double *height_m)
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (!s->geo_set) return CHUTE_E_STATE;
    if (lat_deg) *lat_deg = s->geo_lat0;
    if (lon_deg) *lon_deg = s->geo_lon0;
    if (x0_m) *x0_m = s->geo_x0;
    if (y0_m) *y0_m = s->geo_y0;
    if (height_m) *height_m = s->geo_h;
    return CHUTE_OK;
}

/* The track's start: the origin moved along the chord to the payload's position. */
static void begin_at(chute_sim *s, double x, double y)
{
    chute_i_geo_track *g = &s->geo;
    g->lat = s->geo_lat0 * CH_GEO_DEG;
    g->lon = s->geo_lon0 * CH_GEO_DEG;
    g->x = x;
    g->y = y;
    g->stop_t = NAN;
    g->on = chute_i_geo_move(&g->lat, &g->lon, s->geo_h, x - s->geo_x0, y - s->geo_y0) == 0 ? 1 : 2;
    if (g->on == 2) g->stop_t = s->t;
}

void chute_i_geo_begin(chute_sim *s)
{
    if (!s->geo_set || s->geo.on) return;
    begin_at(s, s->y[0], s->y[1]);
}

void chute_i_geo_step(chute_sim *s, const double *pos, double t)
{
    chute_i_geo_track *g = &s->geo;
    if (!s->geo_set || g->on != 1) return;
    double de = pos[0] - g->x, dn = pos[1] - g->y;
    if (de == 0.0 && dn == 0.0) return;
    if (chute_i_geo_move(&g->lat, &g->lon, s->geo_h, de, dn) != 0) {
        g->on = 2;
        g->stop_t = t;
        return;
    }
    g->x = pos[0];
    g->y = pos[1];
}

static void out_deg(const chute_i_geo_track *g, double *lat, double *lon)
{
    if (lat) *lat = g->lat / CH_GEO_DEG;
    if (lon) *lon = wrap180(g->lon / CH_GEO_DEG);
}

int chute_sim_get_geo_position(const chute_sim *s, double *lat_deg, double *lon_deg)
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (!s->geo_set || s->geo.on == 2) return CHUTE_E_STATE;
    if (s->geo.on == 0) {
        /* Not begun since the state was set: where it will begin. */
        chute_i_geo_track g;
        g.lat = s->geo_lat0 * CH_GEO_DEG;
        g.lon = s->geo_lon0 * CH_GEO_DEG;
        if (chute_i_geo_move(&g.lat, &g.lon, s->geo_h, s->y[0] - s->geo_x0, s->y[1] - s->geo_y0) != 0)
            return CHUTE_E_STATE;
        out_deg(&g, lat_deg, lon_deg);
        return CHUTE_OK;
    }
    out_deg(&s->geo, lat_deg, lon_deg);
    return CHUTE_OK;
}

int chute_sim_get_landing_geo(const chute_sim *s, double *lat_deg, double *lon_deg)
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (!s->geo_set || !s->landed || !s->land_geo_ok) return CHUTE_E_STATE;
    if (lat_deg) *lat_deg = s->land_lat / CH_GEO_DEG;
    if (lon_deg) *lon_deg = wrap180(s->land_lon / CH_GEO_DEG);
    return CHUTE_OK;
}

int chute_sim_get_geo_stop(const chute_sim *s, int *stopped, double *t_s, double *lat_deg)
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (!s->geo_set) return CHUTE_E_STATE;
    int st = s->geo.on == 2;
    if (stopped) *stopped = st;
    if (t_s) *t_s = st ? s->geo.stop_t : NAN;
    if (lat_deg) *lat_deg = st ? s->geo.lat / CH_GEO_DEG : NAN;
    return CHUTE_OK;
}

void chute_i_geo_at(const chute_sim *s, double x, double y, double *lat_deg, double *lon_deg)
{
    *lat_deg = *lon_deg = NAN;
    const chute_i_geo_track *g = &s->geo;
    if (!s->geo_set || g->on != 1) return;
    double la = g->lat, lo = g->lon;
    if (chute_i_geo_move(&la, &lo, s->geo_h, x - g->x, y - g->y) != 0) return;
    *lat_deg = la / CH_GEO_DEG;
    *lon_deg = wrap180(lo / CH_GEO_DEG);
}

void chute_i_geo_landed(chute_sim *s)
{
    chute_i_geo_step(s, s->land_pos, s->land_t);
    s->land_geo_ok = s->geo_set && s->geo.on == 1;
    s->land_lat = s->geo.lat;
    s->land_lon = s->geo.lon;
}
