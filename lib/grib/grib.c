/*
 * libchute_grib: pressure-level GRIB2 forecasts into a chute_profile, read with ecCodes
 * (chute/grib.h). Only the public libchute API is used, so this component links against the
 * shared library like any other program.
 *
 * Grid: regular_ll only (GFS 0.25 / 0.5 / 1 deg), values row by row (jPointsAreConsecutive
 * = 0), either scanning direction. Node (i, j) is at latitude lat1 -+ j dj, longitude
 * lon1 +- i di; a grid spanning 360 deg wraps in longitude. Bilinear at (lat, lon):
 *   x = (lon - lon1) / di (mod 360), y = (lat1 - lat) / dj (or (lat - lat1) / dj),
 *   i = floor(x), j = floor(y), fx = x - i, fy = y - j,
 *   f = (1-fx)(1-fy) f[i,j] + fx (1-fy) f[i+1,j] + (1-fx) fy f[i,j+1] + fx fy f[i+1,j+1].
 */
#include "chute/grib.h"
#include "grib_internal.h"
#include "numlocale.h"
#include <eccodes.h>
#include <eccodes_version.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { F_U = 1, F_V = 2, F_GH = 4, F_T = 8, F_ALL = 15, F_W = 16 /* optional: vertical velocity, Pa/s */ };

typedef struct glevel {
    long hpa;
    int have;
    double u, v, gh, t, w;
    int msg[4];      /* the messages of u, v, gh, t, for the messages about this level */
} glevel;

typedef struct glevels {
    size_t n, cap;
    glevel *v;
} glevels;

#define fail chute_grib_i_fail

int chute_grib_i_fail(char *errbuf, size_t size, int status, const char *fmt, ...)
{
    if (errbuf && size) {
        va_list ap;
        va_start(ap, fmt);
        chute_i_vsnprintf(errbuf, size, fmt, ap); /* numbers with a '.' whatever the caller's locale */
        va_end(ap);
    }
    return status;
}

int chute_grib_i_grid(codes_handle *h, const char *path, int msg, grib_grid *g, char *err, size_t esize)
{
    char type[64];
    size_t len = sizeof type;
    if (codes_get_string(h, "gridType", type, &len) != 0 || strcmp(type, "regular_ll") != 0)
        return fail(err, esize, CHUTE_E_PARSE, "%s: message %d: grid %s is not a regular latitude/longitude grid",
                    path, msg, len ? type : "?");
    long jcons;
    if (codes_get_long(h, "Ni", &g->ni) || codes_get_long(h, "Nj", &g->nj) ||
        codes_get_long(h, "iScansNegatively", &g->ineg) || codes_get_long(h, "jScansPositively", &g->jpos) ||
        codes_get_long(h, "jPointsAreConsecutive", &jcons) ||
        codes_get_double(h, "latitudeOfFirstGridPointInDegrees", &g->lat1) ||
        codes_get_double(h, "longitudeOfFirstGridPointInDegrees", &g->lon1) ||
        codes_get_double(h, "iDirectionIncrementInDegrees", &g->di) ||
        codes_get_double(h, "jDirectionIncrementInDegrees", &g->dj))
        return fail(err, esize, CHUTE_E_PARSE, "%s: message %d: incomplete grid description", path, msg);
    if (g->ni < 1 || g->nj < 1 || !(g->di > 0.0) || !(g->dj > 0.0) || jcons || g->ni > 100000 || g->nj > 100000)
        return fail(err, esize, CHUTE_E_PARSE, "%s: message %d: unsupported grid (Ni %ld, Nj %ld, di %g, dj %g)", path,
                    msg, g->ni, g->nj, g->di, g->dj);
    g->global = fabs((double)g->ni * g->di - 360.0) < 1e-6;
    return CHUTE_OK;
}

int chute_grib_i_same_grid(const grib_grid *a, const grib_grid *b)
{
    return a->ni == b->ni && a->nj == b->nj && a->ineg == b->ineg && a->jpos == b->jpos && a->lat1 == b->lat1 &&
           a->lon1 == b->lon1 && a->di == b->di && a->dj == b->dj;
}

int chute_grib_i_locate(const grib_grid *g, const char *path, int msg, double lat, double lon, long *i0, long *i1,
                        long *j0, long *j1, double *fx, double *fy, char *err, size_t esize)
{
    double dl = fmod(g->ineg ? g->lon1 - lon : lon - g->lon1, 360.0);
    if (dl < 0.0) dl += 360.0;
    if (dl > 360.0 - 1e-9) dl = 0.0;
    double x = dl / g->di, y = g->jpos ? (lat - g->lat1) / g->dj : (g->lat1 - lat) / g->dj;
    const double tol = 1e-9, last_i = (double)(g->ni - 1), last_j = (double)(g->nj - 1);
    if (!g->global && x > last_i + tol)
        return fail(err, esize, CHUTE_E_PARSE, "%s: message %d: longitude %g is outside the grid (%g .. %g deg)", path,
                    msg, lon, g->lon1, g->ineg ? g->lon1 - last_i * g->di : g->lon1 + last_i * g->di);
    if (!(y >= -tol) || y > last_j + tol)
        return fail(err, esize, CHUTE_E_PARSE, "%s: message %d: latitude %g is outside the grid (%g .. %g deg)", path,
                    msg, lat, g->lat1, g->jpos ? g->lat1 + last_j * g->dj : g->lat1 - last_j * g->dj);
    if (y < 0.0) y = 0.0;
    if (y > last_j) y = last_j;
    if (x > last_i && !g->global) x = last_i;
    *i0 = (long)floor(x);
    *j0 = (long)floor(y);
    *fx = x - (double)*i0;
    *fy = y - (double)*j0;
    *i1 = *i0 + 1;
    *j1 = *j0 + 1;
    if (*i1 >= g->ni) *i1 = g->global ? 0 : *i0;
    if (*j1 >= g->nj) *j1 = *j0;
    return CHUTE_OK;
}

int chute_grib_i_values(codes_handle *h, const char *path, int msg, const grib_grid *g, double **out, char *err,
                        size_t esize)
{
    size_t n = 0;
    *out = NULL;
    if (codes_get_size(h, "values", &n) != 0 || n != (size_t)g->ni * (size_t)g->nj)
        return fail(err, esize, CHUTE_E_PARSE, "%s: message %d: %zu values for a %ld x %ld grid", path, msg, n, g->ni,
                    g->nj);
    double *v = malloc(n * sizeof *v);
    if (!v) return fail(err, esize, CHUTE_E_NOMEM, "%s: out of memory for %zu values", path, n);
    int rc = codes_get_double_array(h, "values", v, &n);
    if (rc != 0) {
        free(v);
        return fail(err, esize, CHUTE_E_PARSE, "%s: message %d: cannot decode the values: %s", path, msg,
                    codes_get_error_message(rc));
    }
    long bitmap = 0;
    double missing = 9999.0;
    codes_get_long(h, "bitmapPresent", &bitmap);
    codes_get_double(h, "missingValue", &missing);
    for (size_t k = 0; k < n; k++)
        if (!isfinite(v[k]) || (bitmap && v[k] == missing)) {
            free(v);
            return fail(err, esize, CHUTE_E_PARSE, "%s: message %d: grid node %zu has no value (a bitmap with gaps)",
                        path, msg, k);
        }
    *out = v;
    return CHUTE_OK;
}

/* The value of one field at (lat, lon), bilinear between the four nodes around it. */
static int at_point(codes_handle *h, const char *path, int msg, double lat, double lon, double *out, char *err,
                    size_t esize)
{
    grib_grid g;
    long i0, i1, j0, j1;
    double fx, fy, *v = NULL;
    int rc = chute_grib_i_grid(h, path, msg, &g, err, esize);
    if (rc == CHUTE_OK) rc = chute_grib_i_locate(&g, path, msg, lat, lon, &i0, &i1, &j0, &j1, &fx, &fy, err, esize);
    if (rc == CHUTE_OK) rc = chute_grib_i_values(h, path, msg, &g, &v, err, esize);
    if (rc != CHUTE_OK) return rc;
    const long ni = g.ni;
    *out = (1.0 - fx) * (1.0 - fy) * v[j0 * ni + i0] + fx * (1.0 - fy) * v[j0 * ni + i1] +
           (1.0 - fx) * fy * v[j1 * ni + i0] + fx * fy * v[j1 * ni + i1];
    free(v);
    return CHUTE_OK;
}

static glevel *level_of(glevels *l, long hpa)
{
    for (size_t i = 0; i < l->n; i++)
        if (l->v[i].hpa == hpa) return &l->v[i];
    if (l->n == l->cap) {
        size_t cap = l->cap ? 2 * l->cap : 32;
        glevel *nv = realloc(l->v, cap * sizeof *nv);
        if (!nv) return NULL;
        l->v = nv;
        l->cap = cap;
    }
    glevel *x = &l->v[l->n++];
    memset(x, 0, sizeof *x);
    x->hpa = hpa;
    return x;
}

/* Every u, v, gh, t of the isobaric levels of one file at the point. */
static int read_file(const char *path, double lat, double lon, glevels *out, char *err, size_t esize)
{
    int rc0 = chute_grib_i_check_file(path, err, esize); /* before ecCodes sees a byte */
    if (rc0 != CHUTE_OK) return rc0;
    FILE *f = fopen(path, "rb");
    if (!f) return fail(err, esize, CHUTE_E_IO, "cannot open the GRIB2 file %s", path);
    int rc = CHUTE_OK, e = 0, msg = 0;
    codes_handle *h;
    while (rc == CHUTE_OK && (h = codes_handle_new_from_file(NULL, f, PRODUCT_GRIB, &e)) != NULL) {
        msg++;
        char name[32], type[64];
        size_t ln = sizeof name, lt = sizeof type;
        long hpa = 0;
        int field = 0;
        if (codes_get_string(h, "shortName", name, &ln) == 0 && codes_get_string(h, "typeOfLevel", type, &lt) == 0 &&
            strcmp(type, "isobaricInhPa") == 0 && codes_get_long(h, "level", &hpa) == 0) {
            field = strcmp(name, "u") == 0 ? F_U : strcmp(name, "v") == 0 ? F_V : strcmp(name, "gh") == 0 ? F_GH
                  : strcmp(name, "t") == 0 ? F_T : strcmp(name, "w") == 0 ? F_W : 0;
        }
        if (field) {
            double val = 0.0;
            rc = at_point(h, path, msg, lat, lon, &val, err, esize);
            glevel *lv = rc == CHUTE_OK ? level_of(out, hpa) : NULL;
            if (rc == CHUTE_OK && !lv) rc = fail(err, esize, CHUTE_E_NOMEM, "%s: out of memory", path);
            if (rc == CHUTE_OK && (lv->have & field))
                rc = fail(err, esize, CHUTE_E_PARSE, "%s: message %d: a second %s at %ld hPa", path, msg, name, hpa);
            if (rc == CHUTE_OK) {
                lv->have |= field;
                lv->msg[field == F_U ? 0 : field == F_V ? 1 : field == F_GH ? 2 : 3] = msg;
                if (field == F_U) lv->u = val;
                else if (field == F_V) lv->v = val;
                else if (field == F_GH) lv->gh = val;
                else if (field == F_W) lv->w = val;
                else lv->t = val;
            }
        }
        codes_handle_delete(h);
    }
    fclose(f);
    if (rc != CHUTE_OK) return rc;
    if (e != 0 && e != CODES_END_OF_FILE)
        return fail(err, esize, CHUTE_E_PARSE, "%s: after %d messages: %s", path, msg, codes_get_error_message(e));
    if (msg == 0) return fail(err, esize, CHUTE_E_PARSE, "%s: no GRIB message in the file", path);
    static const struct { int bit; const char *what; } need[4] = {
        {F_U, "UGRD (shortName u)"}, {F_V, "VGRD (shortName v)"}, {F_GH, "HGT (shortName gh)"}, {F_T, "TMP (shortName t)"}};
    for (int k = 0; k < 4; k++) {
        int any = 0;
        for (size_t i = 0; i < out->n; i++) any |= out->v[i].have & need[k].bit;
        if (!any) return fail(err, esize, CHUTE_E_PARSE, "%s: no %s on isobaric levels (isobaricInhPa)", path, need[k].what);
    }
    /* Only the complete levels. */
    size_t m = 0;
    for (size_t i = 0; i < out->n; i++)
        if ((out->v[i].have & F_ALL) == F_ALL) out->v[m++] = out->v[i];
    out->n = m;
    if (m == 0) return fail(err, esize, CHUTE_E_PARSE, "%s: no isobaric level has all of u, v, gh and t", path);
    return CHUTE_OK;
}

static int by_pressure_desc(const void *a, const void *b)
{
    long pa = ((const glevel *)a)->hpa, pb = ((const glevel *)b)->hpa;
    return pa < pb ? 1 : pa > pb ? -1 : 0;
}

int chute_grib_read_profile(chute_profile *p, const char *path, const char *path_next, double fraction, double lat,
                            double lon, char *err, size_t esize)
{
    if (err && esize) err[0] = '\0';
    if (!p || !path) return fail(err, esize, CHUTE_E_INVALID_ARG, "chute_grib_read_profile: %s must not be NULL",
                                 !p ? "profile" : "path");
    if (!isfinite(lat) || lat < -90.0 || lat > 90.0 || !isfinite(lon))
        return fail(err, esize, CHUTE_E_INVALID_ARG, "GRIB2 point (%g, %g) is not a latitude in [-90, 90] and a "
                                                     "finite longitude", lat, lon);
    if (path_next && (!isfinite(fraction) || fraction < 0.0 || fraction > 1.0))
        return fail(err, esize, CHUTE_E_INVALID_ARG, "GRIB2 time fraction must be in [0, 1], got %g", fraction);
    glevels a = {0, 0, NULL}, b = {0, 0, NULL};
    int rc = read_file(path, lat, lon, &a, err, esize);
    if (rc == CHUTE_OK && path_next) rc = read_file(path_next, lat, lon, &b, err, esize);
    if (rc == CHUTE_OK) qsort(a.v, a.n, sizeof *a.v, by_pressure_desc);
    if (rc == CHUTE_OK && path_next) {
        qsort(b.v, b.n, sizeof *b.v, by_pressure_desc);
        if (a.n != b.n) rc = fail(err, esize, CHUTE_E_PARSE, "%s has %zu complete levels, %s %zu: not the same forecast "
                                  "levels", path, a.n, path_next, b.n);
        for (size_t i = 0; rc == CHUTE_OK && i < a.n; i++) {
            if (a.v[i].hpa != b.v[i].hpa) {
                rc = fail(err, esize, CHUTE_E_PARSE, "%s and %s do not have the same levels (%ld vs %ld hPa)", path,
                          path_next, a.v[i].hpa, b.v[i].hpa);
                break;
            }
            /* Linear in time: (1 - f) first + f next. */
            a.v[i].u = (1.0 - fraction) * a.v[i].u + fraction * b.v[i].u;
            a.v[i].v = (1.0 - fraction) * a.v[i].v + fraction * b.v[i].v;
            a.v[i].gh = (1.0 - fraction) * a.v[i].gh + fraction * b.v[i].gh;
            a.v[i].t = (1.0 - fraction) * a.v[i].t + fraction * b.v[i].t;
            a.v[i].w = (1.0 - fraction) * a.v[i].w + fraction * b.v[i].w;
            if (!(b.v[i].have & F_W)) a.v[i].have &= ~F_W; /* a vertical velocity only where both have one */
        }
    }
    double *buf = rc == CHUTE_OK ? malloc(7 * (a.n ? a.n : 1) * sizeof *buf) : NULL;
    if (rc == CHUTE_OK && !buf) rc = fail(err, esize, CHUTE_E_NOMEM, "out of memory");
    if (rc == CHUTE_OK) {
        const size_t n = a.n;
        double *z = buf, *u = buf + n, *v = buf + 2 * n, *t = buf + 3 * n, *pr = buf + 4 * n;
        const double r0 = 6356766.0;
        for (size_t i = 0; i < n; i++) {
            z[i] = r0 * a.v[i].gh / (r0 - a.v[i].gh); /* geopotential to geometric, US 1976 eq. 18 */
            u[i] = a.v[i].u;
            v[i] = a.v[i].v;
            t[i] = a.v[i].t;
            pr[i] = (double)a.v[i].hpa * 100.0;
        }
        /* Weather the Earth cannot have is refused here, naming the level and its messages
         * (the profile's own check would name only an index). */
        int mode = CHUTE_PLAUSIBILITY_EARTH;
        chute_profile_get_plausibility(p, &mode);
        for (size_t i = 0; rc == CHUTE_OK && i < n; i++) {
            char why[400];
            const glevel *g = &a.v[i];
            if (i > 0 && mode == CHUTE_PLAUSIBILITY_EARTH && !(z[i] > z[i - 1]))
                rc = fail(err, esize, CHUTE_E_PARSE,
                          "%s: the %ld hPa level (HGT: message %d%s) is at %.6g m, not above the %ld hPa level at %.6g m: "
                          "heights must increase as pressure falls", path, g->hpa, g->msg[2],
                          path_next ? ", interpolated in time" : "", z[i], a.v[i - 1].hpa, z[i - 1]);
            else if (chute_weather_check_level(mode, z[i], t[i], pr[i], 0.0, u[i], v[i], why, sizeof why) != CHUTE_OK)
                rc = fail(err, esize, CHUTE_E_PARSE, "%s: the %ld hPa level (messages %d, %d, %d, %d: UGRD, VGRD, HGT, "
                          "TMP%s): %s", path, g->hpa, g->msg[0], g->msg[1], g->msg[2], g->msg[3],
                          path_next ? ", interpolated in time" : "", why);
        }
        static const char *const units[5][2] = {
            {"height", "m"}, {"height_reference", "msl"}, {"speed", "m/s"}, {"temperature", "K"}, {"pressure", "Pa"}};
        int prc = rc;
        for (int k = 0; prc == CHUTE_OK && k < 5; k++) prc = chute_profile_set_unit(p, units[k][0], units[k][1]);
        if (prc == CHUTE_OK) prc = chute_profile_set_wind_components(p, n, z, u, v);
        if (prc == CHUTE_OK) prc = chute_profile_set_thermo(p, n, z, t, pr, NULL, NULL);
        /* Vertical velocity (shortName w, omega in Pa/s, positive down the pressure gradient,
         * i.e. sinking): w = -omega / (rho g), rho = p / (R_d T) of the level (dry air: vapour
         * changes rho by under 1 %). Only on the levels that have it; none: no vertical wind. */
        double *wz = buf + 5 * n, *ww = buf + 6 * n;
        size_t nw = 0;
        for (size_t i = 0; i < n; i++)
            if (a.v[i].have & F_W) {
                const double rho = pr[i] / (287.053 * t[i]);
                wz[nw] = z[i];
                ww[nw++] = -a.v[i].w / (rho * 9.80665);
            }
        if (prc == CHUTE_OK) prc = chute_profile_set_vertical_wind(p, nw, wz, ww); /* nw 0: none */
        if (rc == CHUTE_OK && prc != CHUTE_OK) rc = fail(err, esize, CHUTE_E_PARSE, "%s: %s", path, chute_profile_last_error(p));
    }
    free(buf);
    free(a.v);
    free(b.v);
    return rc;
}

const char *chute_grib_decoder_version(void)
{
    /* The headers built against (a static string: no state). */
    return "ecCodes " ECCODES_VERSION_STR;
}
