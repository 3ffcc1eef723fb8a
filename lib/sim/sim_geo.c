/*
 * The simulation's geographic origin and track (chute/geodesy.h, docs/model.md "Geographic
 * frame"): the payload's latitude and longitude carried along the chords of its accepted
 * steps by the quadrature of lib/model/geodesy.c. Called by the dispatcher (run start,
 * chute_sim_step), both models' step loops (an accepted step), the landing (its partial
 * step) and the terrain (the body's latitude/longitude where tiles are sampled).
 */
#include <math.h>
#include <string.h>
#include "sim_internal.h"
#include "geodesy.h"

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
    if (lon) *lon = chute_i_geo_wrap180(g->lon / CH_GEO_DEG);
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
    if (lon_deg) *lon_deg = chute_i_geo_wrap180(s->land_lon / CH_GEO_DEG);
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
    *lon_deg = chute_i_geo_wrap180(lo / CH_GEO_DEG);
}

void chute_i_geo_landed(chute_sim *s)
{
    chute_i_geo_step(s, s->land_pos, s->land_t);
    s->land_geo_ok = s->geo_set && s->geo.on == 1;
    s->land_lat = s->geo.lat;
    s->land_lon = s->geo.lon;
}

int chute_i_sim_wind_eval(const chute_sim *s, const chute_wind *w, const double pos[3], double t, size_t zone,
                          double out[3])
{
    double ll[2];
    const double *at = NULL;
    if (s->geo_set && s->geo.on != 2 && chute_i_wind_has_geo(w)) {
        if (s->geo.on == 1) {
            chute_i_geo_at(s, pos[0], pos[1], &ll[0], &ll[1]);
        } else {
            /* Before the track begins (a state just set): where it will begin, from the origin. */
            double la = s->geo_lat0 * CH_GEO_DEG, lo = s->geo_lon0 * CH_GEO_DEG;
            ll[0] = ll[1] = NAN;
            if (chute_i_geo_move(&la, &lo, s->geo_h, pos[0] - s->geo_x0, pos[1] - s->geo_y0) == 0) {
                ll[0] = la / CH_GEO_DEG;
                ll[1] = chute_i_geo_wrap180(lo / CH_GEO_DEG);
            }
        }
        /* A point the chord cannot reach (within 1 m of the axis): the field at x, y. */
        if (isfinite(ll[0]) && isfinite(ll[1])) at = ll;
    }
    return chute_i_wind_eval_ll(w, pos, t, zone, at, out);
}
