/*
 * Wind: mean profile V_m(z) plus zoned random gusts (paper Eqs. 23-30, zones as fixed by
 * docs/reference-cases.md). The mean wind is a constant, a table in altitude, or a user
 * field of position and time; the gusts are steady and depend on altitude only.
 */
#include <stdlib.h>
#include <string.h>
#include "model.h"
#include "random.h"
#include "vec3.h"

int chute_wind_create(chute_wind **out, char *errbuf, size_t errbuf_size)
{
    if (!out) return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG, "chute_wind_create: out must not be NULL");
    *out = NULL;
    chute_wind *w = calloc(1, sizeof *w);
    if (!w) return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory creating a wind");
    w->mean_mode = CHUTE_MEAN_WIND_CONSTANT;
    w->mean_scale = 1.0;
    w->speed_factor = 1.0;
    w->d_l = 50.0;
    w->z_top = 1100.0;
    w->azimuth_deg = 90.0;
    chute_i_wind_turbulence_defaults(w);
    *out = w;
    return CHUTE_OK;
}

int chute_wind_clone(const chute_wind *src, chute_wind **out, char *errbuf, size_t errbuf_size)
{
    if (out) *out = NULL;
    if (!src || !out)
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG, "chute_wind_clone: %s must not be NULL",
                                   !src ? "src" : "out");
    *out = NULL;
    chute_wind *w = malloc(sizeof *w);
    if (!w) return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory copying a wind");
    *w = *src;
    w->zones = NULL;
    w->pert = NULL;
    w->turb = NULL;
    if (src->turb_n) {
        w->turb = malloc(3 * src->turb_n * sizeof *w->turb);
        if (!w->turb) {
            free(w);
            return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory copying a wind");
        }
        memcpy(w->turb, src->turb, 3 * src->turb_n * sizeof *w->turb);
    }
    if (src->pert_n) {
        w->pert = malloc(2 * src->pert_n * sizeof *w->pert);
        if (!w->pert) {
            free(w->turb);
            free(w);
            return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory copying a wind");
        }
        memcpy(w->pert, src->pert, 2 * src->pert_n * sizeof *w->pert);
    }
    if (src->nzones) {
        w->zones = malloc(2 * src->nzones * sizeof *w->zones);
        if (!w->zones) {
            free(w->pert);
            free(w->turb);
            free(w);
            return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory copying a wind");
        }
        memcpy(w->zones, src->zones, 2 * src->nzones * sizeof *w->zones);
    }
    if (chute_i_table_copy(&w->mean_table, &src->mean_table) != CHUTE_OK) {
        free(w->pert);
        free(w->zones);
        free(w->turb);
        free(w);
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory copying a wind");
    }
    *out = w;
    return CHUTE_OK;
}

void chute_wind_destroy(chute_wind *w)
{
    if (!w) return;
    chute_i_table_free(&w->mean_table);
    free(w->zones);
    free(w->pert);
    free(w->turb);
    free(w);
}

const char *chute_wind_last_error(const chute_wind *w) { return w ? w->err.msg : "wind is NULL"; }

#define WIND_CHECK(w) do { if (!(w)) return CHUTE_E_INVALID_ARG; chute_i_clear(&(w)->err); } while (0)

int chute_wind_set_mean_constant(chute_wind *w, const double v[3])
{
    WIND_CHECK(w);
    CH_TRY(chute_i_check_vec3(&w->err, "wind mean velocity_m_s", v));
    CH_TRY(chute_i_check_vec3_magnitude(&w->err, "wind mean velocity_m_s", v, CH_SPEED_MAX_M_S, "m/s"));
    v3_copy(w->mean, v);
    chute_i_table_free(&w->mean_table);
    w->field = NULL;
    w->field_user = NULL;
    w->field_reason = NULL;
    w->field_geo = NULL;
    w->mean_mode = CHUTE_MEAN_WIND_CONSTANT;
    return CHUTE_OK;
}

int chute_wind_get_mean_constant(const chute_wind *w, double v[3])
{
    if (!w || !v) return CHUTE_E_INVALID_ARG;
    if (w->mean_mode != CHUTE_MEAN_WIND_CONSTANT) return CHUTE_E_STATE;
    v3_copy(v, w->mean);
    return CHUTE_OK;
}

int chute_wind_set_mean_table(chute_wind *w, size_t n, const double *z, const double *east, const double *north,
                              const double *up)
{
    WIND_CHECK(w);
    const double vmax = CH_SPEED_MAX_M_S;
    /* The range first: 1e200 + 1 == 1e200 would otherwise read as "not increasing". */
    CH_TRY(chute_i_check_array_range(&w->err, "wind mean altitude_m", n, z, CH_ALTITUDE_MIN_M, CH_ALTITUDE_MAX_M, "m"));
    CH_TRY(chute_i_check_table_x(&w->err, "wind mean altitude_m", n, z, 1));
    CH_TRY(chute_i_check_array_range(&w->err, "wind mean east_m_s", n, east, -vmax, vmax, "m/s"));
    CH_TRY(chute_i_check_array_range(&w->err, "wind mean north_m_s", n, north, -vmax, vmax, "m/s"));
    if (up) CH_TRY(chute_i_check_array_range(&w->err, "wind mean up_m_s", n, up, -vmax, vmax, "m/s"));
    const double *cols[3] = {east, north, up};
    if (chute_i_table_set(&w->mean_table, n, 3, z, cols) != CHUTE_OK)
        return chute_i_fail(&w->err, CHUTE_E_NOMEM, "out of memory for the mean wind table");
    w->field = NULL;
    w->field_user = NULL;
    w->field_reason = NULL;
    w->field_geo = NULL;
    w->mean_mode = CHUTE_MEAN_WIND_TABLE;
    return CHUTE_OK;
}

int chute_wind_get_mean_table(const chute_wind *w, size_t capacity, double *z, double *east, double *north,
                              double *up, size_t *n)
{
    if (!w || !n) return CHUTE_E_INVALID_ARG;
    if (w->mean_mode != CHUTE_MEAN_WIND_TABLE) return CHUTE_E_STATE;
    double *cols[3] = {east, north, up};
    return chute_i_table_get(&w->mean_table, capacity, z, cols, n);
}

int chute_wind_set_mean_field(chute_wind *w, chute_wind_field_fn fn, void *user)
{
    WIND_CHECK(w);
    if (!fn) return chute_i_fail(&w->err, CHUTE_E_INVALID_ARG, "wind mean field function must not be NULL");
    chute_i_table_free(&w->mean_table);
    w->field = fn;
    w->field_user = user;
    w->field_reason = NULL; /* a reason belongs to its field */
    w->field_geo = NULL;
    w->mean_mode = CHUTE_MEAN_WIND_FIELD;
    return CHUTE_OK;
}

int chute_wind_set_mean_field_reason(chute_wind *w, chute_wind_field_reason_fn fn)
{
    WIND_CHECK(w);
    if (w->mean_mode != CHUTE_MEAN_WIND_FIELD)
        return chute_i_fail(&w->err, CHUTE_E_STATE, "wind mean field reason: the mean wind is not a field "
                                                    "(chute_wind_set_mean_field first)");
    w->field_reason = fn;
    return CHUTE_OK;
}

int chute_wind_set_mean_field_geo(chute_wind *w, chute_wind_field_geo_fn fn)
{
    WIND_CHECK(w);
    if (w->mean_mode != CHUTE_MEAN_WIND_FIELD)
        return chute_i_fail(&w->err, CHUTE_E_STATE, "wind mean field geo: the mean wind is not a field "
                                                    "(chute_wind_set_mean_field first)");
    w->field_geo = fn;
    return CHUTE_OK;
}

int chute_wind_get_mean_field_geo(const chute_wind *w, chute_wind_field_geo_fn *fn)
{
    if (!w) return CHUTE_E_INVALID_ARG;
    if (w->mean_mode != CHUTE_MEAN_WIND_FIELD) return CHUTE_E_STATE;
    if (fn) *fn = w->field_geo;
    return CHUTE_OK;
}

int chute_i_wind_has_geo(const chute_wind *w)
{
    return w && w->mean_mode == CHUTE_MEAN_WIND_FIELD && w->field_geo;
}

void chute_i_wind_failure_reason(const chute_wind *w, const double pos[3], double t, char *buf, size_t size)
{
    if (size) buf[0] = '\0';
    if (!w || size < 2 || w->mean_mode != CHUTE_MEAN_WIND_FIELD || !w->field_reason) return;
    buf[0] = ':';
    buf[1] = ' ';
    if (size > 2) buf[2] = '\0';
    w->field_reason(w->field_user, pos[0], pos[1], pos[2], t, buf + 2, size - 2);
    buf[size - 1] = '\0';
    if (!buf[2]) buf[0] = '\0'; /* nothing said */
}

int chute_wind_get_mean_field(const chute_wind *w, chute_wind_field_fn *fn, void **user)
{
    if (!w) return CHUTE_E_INVALID_ARG;
    if (w->mean_mode != CHUTE_MEAN_WIND_FIELD) return CHUTE_E_STATE;
    if (fn) *fn = w->field;
    if (user) *user = w->field_user;
    return CHUTE_OK;
}

int chute_wind_get_mean_kind(const chute_wind *w, int *kind)
{
    if (!w || !kind) return CHUTE_E_INVALID_ARG;
    *kind = w->mean_mode;
    return CHUTE_OK;
}

int chute_wind_set_mean_scale(chute_wind *w, double s)
{
    WIND_CHECK(w);
    CH_TRY(chute_i_check_magnitude(&w->err, "wind mean_scale", s, CH_WIND_SCALE_MAX, ""));
    w->mean_scale = s;
    return CHUTE_OK;
}
int chute_wind_set_mean_vertical_offset(chute_wind *w, double up_m_s)
{
    if (!w) return CHUTE_E_INVALID_ARG;
    chute_i_clear(&w->err);
    CH_TRY(chute_i_check_magnitude(&w->err, "wind mean vertical offset (m/s)", up_m_s, CH_WIND_VERTICAL_MAX, ""));
    w->up_offset = up_m_s;
    return CHUTE_OK;
}

int chute_wind_get_mean_vertical_offset(const chute_wind *w, double *up_m_s)
{
    if (!w || !up_m_s) return CHUTE_E_INVALID_ARG;
    *up_m_s = w->up_offset;
    return CHUTE_OK;
}

int chute_wind_get_mean_scale(const chute_wind *w, double *scale)
{
    if (!w || !scale) return CHUTE_E_INVALID_ARG;
    *scale = w->mean_scale;
    return CHUTE_OK;
}

/* Most gust zones of one wind: 1e7 zones (160 MB of drawn velocities) are a zone every 0.1 m
 * over the whole 1000 km altitude range, far finer than any gust model. */
#define WIND_GUST_ZONES_MAX 1e7

int chute_wind_set_gust(chute_wind *w, int mode, double psi, double d_l, double z_top, double z_bottom)
{
    WIND_CHECK(w);
    if (mode != CHUTE_GUST_NONE && mode != CHUTE_GUST_2D && mode != CHUTE_GUST_3D)
        return chute_i_fail(&w->err, CHUTE_E_INVALID_ARG, "wind gust mode must be 0 (none), 2 or 3, got %d", mode);
    CH_TRY(chute_i_check_range(&w->err, "wind gust psi_m_s", psi, 0.0, CH_PSI_MAX_M_S, "m/s"));
    /* Zones thinner than a millimetre are no model of turbulence; the zone count is capped below. */
    CH_TRY(chute_i_check_range(&w->err, "wind gust zone_thickness_m (of the gust zones)", d_l, 1e-3,
                               CH_ALTITUDE_MAX_M - CH_ALTITUDE_MIN_M, "m"));
    CH_TRY(chute_i_check_range(&w->err, "wind gust z_top_m", z_top, CH_ALTITUDE_MIN_M, CH_ALTITUDE_MAX_M, "m"));
    CH_TRY(chute_i_check_range(&w->err, "wind gust z_bottom_m", z_bottom, CH_ALTITUDE_MIN_M, CH_ALTITUDE_MAX_M, "m"));
    if (!(z_bottom < z_top))
        return chute_i_fail(&w->err, CHUTE_E_INVALID_ARG, "wind gust z_bottom_m (%g) must be below z_top_m (%g)",
                       z_bottom, z_top);
    double nz = ceil((z_top - z_bottom) / d_l);
    if (nz > WIND_GUST_ZONES_MAX)
        return chute_i_fail(&w->err, CHUTE_E_INVALID_ARG,
                            "wind gust: %.0f zones of %g m from z_bottom_m %g to z_top_m %g m: more than the %.0f zones "
                            "allowed (16 bytes each); zone_thickness_m must be at least %g m for that span",
                            nz, d_l, z_bottom, z_top, WIND_GUST_ZONES_MAX, (z_top - z_bottom) / WIND_GUST_ZONES_MAX);
    size_t n = (size_t)nz;
    double *z = calloc(2 * n, sizeof *z);
    if (!z) return chute_i_fail(&w->err, CHUTE_E_NOMEM, "out of memory for %zu gust zones", n);
    free(w->zones);
    w->zones = z;
    w->nzones = n;
    w->gust_mode = mode;
    w->psi = psi;
    w->d_l = d_l;
    w->z_top = z_top;
    w->z_bottom = z_bottom;
    return CHUTE_OK;
}

int chute_wind_get_gust(const chute_wind *w, int *mode, double *psi, double *d_l, double *z_top, double *z_bottom)
{
    if (!w) return CHUTE_E_INVALID_ARG;
    if (mode) *mode = w->gust_mode;
    if (psi) *psi = w->psi;
    if (d_l) *d_l = w->d_l;
    if (z_top) *z_top = w->z_top;
    if (z_bottom) *z_bottom = w->z_bottom;
    return CHUTE_OK;
}

int chute_wind_set_gust_azimuth(chute_wind *w, double az)
{
    WIND_CHECK(w);
    CH_TRY(chute_i_check_finite(&w->err, "wind gust azimuth_deg", az));
    w->azimuth_deg = az;
    return CHUTE_OK;
}

int chute_wind_get_gust_azimuth(const chute_wind *w, double *azimuth_deg)
{
    if (!w || !azimuth_deg) return CHUTE_E_INVALID_ARG;
    *azimuth_deg = w->azimuth_deg;
    return CHUTE_OK;
}

int chute_wind_get_zone_count(const chute_wind *w, size_t *count)
{
    if (!w || !count) return CHUTE_E_INVALID_ARG;
    *count = w->nzones;
    return CHUTE_OK;
}

int chute_wind_draw(chute_wind *w, uint64_t seed, uint64_t stream)
{
    WIND_CHECK(w);
    if (w->pert_n) chute_i_wind_draw_perturbation(w, seed, stream);
    if (w->turb_n) chute_i_wind_draw_turbulence(w, seed, stream);
    if (w->gust_mode == CHUTE_GUST_NONE || w->nzones == 0) return CHUTE_OK;
    const double two_pi = 6.283185307179586;
    /* Direction the 2-D gust blows toward, azimuth clockwise from north; exact on the
     * compass points, so that the paper's x-only gust has no 1e-17 north component. */
    double ex, ny, q = w->azimuth_deg / 90.0;
    if (q == floor(q) && fabs(q) < 1e15) {
        static const double sn[4] = {0, 1, 0, -1}, cs[4] = {1, 0, -1, 0};
        long k = (long)fmod(q, 4.0);
        if (k < 0) k += 4;
        ex = sn[k];
        ny = cs[k];
    } else {
        double az = w->azimuth_deg * (3.14159265358979323846 / 180.0);
        ex = sin(az);
        ny = cos(az);
    }
    for (size_t j = 0; j < w->nzones; j++) {
        /* phi_j at counter 2j, theta_j at 2j+1: the 2-D and 3-D gusts of one seed share phi. */
        double amp = w->psi * (chute_i_uniform(seed, stream, 2 * j) - 0.5);
        if (w->gust_mode == CHUTE_GUST_2D) {
            w->zones[2 * j] = amp * ex;
            w->zones[2 * j + 1] = amp * ny;
        } else {
            double th = two_pi * chute_i_uniform(seed, stream, 2 * j + 1);
            w->zones[2 * j] = amp * cos(th);
            w->zones[2 * j + 1] = amp * sin(th);
        }
    }
    return CHUTE_OK;
}

int chute_wind_set_zone(chute_wind *w, size_t zone, double east, double north)
{
    WIND_CHECK(w);
    if (zone >= w->nzones)
        return chute_i_fail(&w->err, CHUTE_E_INVALID_ARG, "wind zone %zu out of range (%zu zones)", zone, w->nzones);
    CH_TRY(chute_i_check_magnitude(&w->err, "wind zone east_m_s", east, CH_SPEED_MAX_M_S, "m/s"));
    CH_TRY(chute_i_check_magnitude(&w->err, "wind zone north_m_s", north, CH_SPEED_MAX_M_S, "m/s"));
    w->zones[2 * zone] = east;
    w->zones[2 * zone + 1] = north;
    return CHUTE_OK;
}

int chute_wind_get_zone(const chute_wind *w, size_t zone, double v[3])
{
    if (!w || !v || zone >= w->nzones) return CHUTE_E_INVALID_ARG;
    v3_set(v, w->zones[2 * zone], w->zones[2 * zone + 1], 0.0);
    return CHUTE_OK;
}

int chute_i_wind_has_zones(const chute_wind *w)
{
    return w->gust_mode != CHUTE_GUST_NONE && w->nzones > 0;
}

size_t chute_i_wind_zone_of(const chute_wind *w, double z)
{
    double s = ceil((w->z_top - z) / w->d_l) - 1.0;
    return s <= 0.0 ? 0 : (s >= (double)(w->nzones - 1) ? w->nzones - 1 : (size_t)s);
}

void chute_i_wind_zone_bounds(const chute_wind *w, size_t j, double *below, double *above)
{
    *below = j + 1 < w->nzones ? w->z_top - (double)(j + 1) * w->d_l : -HUGE_VAL;
    *above = j > 0 ? w->z_top - (double)j * w->d_l : HUGE_VAL;
}

/*
 * Mean wind x scale at pos and t. A user field that fails, or returns a non-finite wind, is
 * CHUTE_E_CALLBACK: a silent NaN would only show up as a diverged simulation much later.
 */
static int mean_at(const chute_wind *w, const double pos[3], double t, const double *ll, double out[3])
{
    if (w->mean_mode == CHUTE_MEAN_WIND_TABLE) {
        double z = pos[2];
        out[0] = chute_i_table_eval_hold(&w->mean_table, 0, z);
        out[1] = chute_i_table_eval_hold(&w->mean_table, 1, z);
        out[2] = chute_i_table_eval_hold(&w->mean_table, 2, z);
    } else if (w->mean_mode == CHUTE_MEAN_WIND_FIELD) {
        int frc = ll && w->field_geo && isfinite(ll[0]) && isfinite(ll[1])
                      ? w->field_geo(w->field_user, ll[0], ll[1], pos[0], pos[1], pos[2], t, out)
                      : w->field(w->field_user, pos[0], pos[1], pos[2], t, out);
        if (frc != 0 || !isfinite(out[0]) || !isfinite(out[1]) || !isfinite(out[2])) {
            v3_set(out, 0, 0, 0);
            return CHUTE_E_CALLBACK;
        }
    } else {
        v3_copy(out, w->mean);
    }
    if (w->mean_scale != 1.0) v3_scale(out, out, w->mean_scale);
    if (w->dir_offset_deg != 0.0 || w->speed_factor != 1.0) chute_i_wind_turn(w, out);
    if (w->up_offset != 0.0) out[2] += w->up_offset;
    if (w->pert_n) chute_i_wind_add_perturbation(w, pos[2], out);
    if (w->turb_n) chute_i_wind_add_turbulence(w, pos[2], out);
    return CHUTE_OK;
}

int chute_i_wind_eval_zone(const chute_wind *w, const double pos[3], double t, size_t zone, double out[3])
{
    int rc = mean_at(w, pos, t, NULL, out);
    if (chute_i_wind_has_zones(w)) {
        out[0] += w->zones[2 * zone];
        out[1] += w->zones[2 * zone + 1];
    }
    return rc;
}

int chute_i_wind_eval(const chute_wind *w, const double pos[3], double t, double out[3])
{
    int rc = mean_at(w, pos, t, NULL, out);
    if (chute_i_wind_has_zones(w)) {
        size_t j = chute_i_wind_zone_of(w, pos[2]);
        out[0] += w->zones[2 * j];
        out[1] += w->zones[2 * j + 1];
    }
    return rc;
}

int chute_i_wind_eval_ll(const chute_wind *w, const double pos[3], double t, size_t zone, const double *ll,
                         double out[3])
{
    int rc = mean_at(w, pos, t, ll, out);
    if (chute_i_wind_has_zones(w)) {
        size_t j = zone == (size_t)-1 ? chute_i_wind_zone_of(w, pos[2]) : zone;
        out[0] += w->zones[2 * j];
        out[1] += w->zones[2 * j + 1];
    }
    return rc;
}

int chute_wind_at(const chute_wind *w, const double pos[3], double t, double v[3])
{
    /* A query on a const handle: it reports by status only, so that concurrent readers never write. */
    if (!w || !v || !pos || !isfinite(pos[0]) || !isfinite(pos[1]) || !isfinite(pos[2]) || !isfinite(t))
        return CHUTE_E_INVALID_ARG;
    return chute_i_wind_eval(w, pos, t, v);
}
