/*
 * A GRIB2 forecast kept as a 3-D wind field (chute/grib.h, chute_grib_field_*): the wind
 * varies with the body's position, through chute_wind_set_mean_field.
 *
 * Position to latitude/longitude: chute_grib_field_wind_geo is given them (a simulation with a
 * geographic origin: the body's own, on its track). chute_grib_field_wind, given x and y only,
 * uses a local tangent plane at the origin (lat0, lon0), which is the simulation's point
 * (x0, y0), with the WGS84 radii of curvature there:
 *   lat = lat0 + (y - y0) / M,   lon = lon0 + (x - x0) / (N cos lat0)   (radians),
 *   M = a (1 - e^2) / (1 - e^2 sin^2 lat0)^(3/2),   N = a / sqrt(1 - e^2 sin^2 lat0).
 * At that point, level by level, u, v and the geometric height of the isobaric surface are
 * bilinear between the four grid nodes around it (grib.c); in the vertical, u and v are
 * linear in height between the two levels around z, held below the lowest and above the
 * highest.
 *
 * Forecast times: one file is one time and gives a steady wind. Several files (a series, all
 * on the same grid) are several validity times, and the wind is linear in time between the
 * two around the body's time T = T_release + t (t the simulation time):
 *   w(x, y, z, T) = (1 - r) w_k(x, y, z) + r w_k+1(x, y, z),   r = (T - T_k) / (T_k+1 - T_k),
 * each w_k interpolated in space on its own levels as above. Outside [T_first, T_last] the
 * wind is unknown and the simulation stops, as it does outside the grid.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "chute/grib.h"
#include "grib_internal.h"

/* One validity time: nlev grids of ni * nj each, levels in increasing height. */
typedef struct field_time {
    double valid_s; /* validity time, seconds since 1970-01-01 00:00 UTC */
    size_t nlev;
    double *u, *v, *z;
} field_time;

struct chute_grib_field {
    grib_grid g;
    size_t ntimes;   /* 1: a steady wind */
    field_time *tm;  /* increasing valid_s */
    double release_s; /* the validity time of simulation time 0 */
    double lat0, lon0, x0, y0;
    double m_per_rad_north, m_per_rad_east;
    char path[256];           /* the file, for messages */
};

typedef struct flevel {
    long hpa;
    double *u, *v, *gh;
} flevel;

static void free_levels(flevel *l, size_t n)
{
    for (size_t i = 0; i < n; i++) free(l[i].u), free(l[i].v), free(l[i].gh);
    free(l);
}

static int by_pressure_desc(const void *a, const void *b)
{
    long pa = ((const flevel *)a)->hpa, pb = ((const flevel *)b)->hpa;
    return pa < pb ? 1 : pa > pb ? -1 : 0;
}

/* Days from 1970-01-01 to the proleptic Gregorian date y-m-d (Howard Hinnant's days_from_civil). */
static long days_from_civil(long y, long m, long d)
{
    y -= m <= 2;
    const long era = (y >= 0 ? y : y - 399) / 400;
    const long yoe = y - era * 400;
    const long doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
    const long doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return era * 146097 + doe - 719468;
}

/*
 * The validity time of message h, in s since 1970 UTC: the reference time (dataDate
 * YYYYMMDD, dataTime HHMM) plus the forecast step (forecastTime in the units of
 * indicatorOfUnitOfTimeRange, GRIB2 code table 4.4), computed here from those raw keys:
 * ecCodes' own validityDate walks the calendar step by step, and a damaged step can hold it
 * for seconds (found by tests/fuzz/fuzz_grib2).
 */
static int valid_time(codes_handle *h, const char *path, int msg, double *t_s, char *err, size_t esize)
{
    long date = 0, hhmm = 0, step = 0, unit = 1;
    if (codes_get_long(h, "dataDate", &date) != 0 || codes_get_long(h, "dataTime", &hhmm) != 0 ||
        codes_get_long(h, "forecastTime", &step) != 0 || codes_get_long(h, "indicatorOfUnitOfTimeRange", &unit) != 0)
        return chute_grib_i_fail(err, esize, CHUTE_E_PARSE,
                                 "%s: message %d: no reference time and forecast step (dataDate, dataTime, "
                                 "forecastTime)", path, msg);
    const long y = date / 10000, mo = date / 100 % 100, d = date % 100, hh = hhmm / 100, mi = hhmm % 100;
    if (y < 1900 || y > 9999 || mo < 1 || mo > 12 || d < 1 || d > 31 || hh < 0 || hh > 23 || mi < 0 || mi > 59)
        return chute_grib_i_fail(err, esize, CHUTE_E_PARSE, "%s: message %d: reference %ld %04ld is not a date and time",
                                 path, msg, date, hhmm);
    /* Code table 4.4: 0 minute, 1 hour, 2 day, 10 3 hours, 11 6 hours, 12 12 hours, 13 second. */
    const double unit_s = unit == 0 ? 60.0 : unit == 1 ? 3600.0 : unit == 2 ? 86400.0 : unit == 10 ? 10800.0
                        : unit == 11 ? 21600.0 : unit == 12 ? 43200.0 : unit == 13 ? 1.0 : 0.0;
    if (unit_s == 0.0 || labs(step) > 100000000L || fabs((double)step * unit_s) > 1e9)
        return chute_grib_i_fail(err, esize, CHUTE_E_PARSE,
                                 "%s: message %d: a forecast step of %ld in time unit %ld is not one this reader takes "
                                 "(minutes, hours, days, seconds; at most 30 years)", path, msg, step, unit);
    *t_s = (double)days_from_civil(y, mo, d) * 86400.0 + (double)(hh * 3600 + mi * 60) + (double)step * unit_s;
    return CHUTE_OK;
}

/* Every isobaric u, v, gh grid of the file (one grid for all); valid_s non-NULL: also the
 * file's one validity time (a series needs it; a single file's wind is steady). */
static int read_grids(const char *path, grib_grid *grid, flevel **out, size_t *nout, double *valid_s, char *err,
                      size_t esize)
{
    int rc0 = chute_grib_i_check_file(path, err, esize); /* before ecCodes sees a byte */
    if (rc0 != CHUTE_OK) return rc0;
    FILE *f = fopen(path, "rb");
    if (!f) return chute_grib_i_fail(err, esize, CHUTE_E_IO, "cannot open the GRIB2 file %s", path);
    flevel *lv = NULL;
    size_t n = 0, cap = 0;
    int rc = CHUTE_OK, e = 0, msg = 0, have_grid = 0, first_msg = 0;
    codes_handle *h;
    while (rc == CHUTE_OK && (h = codes_handle_new_from_file(NULL, f, PRODUCT_GRIB, &e)) != NULL) {
        msg++;
        char name[32], type[64];
        size_t ln = sizeof name, lt = sizeof type;
        long hpa = 0;
        int field = -1;
        if (codes_get_string(h, "shortName", name, &ln) == 0 && codes_get_string(h, "typeOfLevel", type, &lt) == 0 &&
            strcmp(type, "isobaricInhPa") == 0 && codes_get_long(h, "level", &hpa) == 0)
            field = strcmp(name, "u") == 0 ? 0 : strcmp(name, "v") == 0 ? 1 : strcmp(name, "gh") == 0 ? 2 : -1;
        if (field >= 0) {
            grib_grid g;
            double *vals = NULL;
            rc = chute_grib_i_grid(h, path, msg, &g, err, esize);
            if (rc == CHUTE_OK && have_grid && !chute_grib_i_same_grid(&g, grid))
                rc = chute_grib_i_fail(err, esize, CHUTE_E_PARSE, "%s: message %d: a grid other than the first's", path,
                                       msg);
            double t_s = 0.0;
            if (rc == CHUTE_OK && valid_s) rc = valid_time(h, path, msg, &t_s, err, esize);
            if (rc == CHUTE_OK && valid_s && have_grid && t_s != *valid_s)
                rc = chute_grib_i_fail(err, esize, CHUTE_E_PARSE,
                                       "%s: message %d is valid %+.0f s from message %d: one file is one forecast "
                                       "time (give the others as their own files)",
                                       path, msg, t_s - *valid_s, first_msg);
            if (rc == CHUTE_OK) rc = chute_grib_i_values(h, path, msg, &g, &vals, err, esize);
            if (rc == CHUTE_OK) {
                if (!have_grid && valid_s) *valid_s = t_s, first_msg = msg;
                *grid = g;
                have_grid = 1;
                size_t k = 0;
                while (k < n && lv[k].hpa != hpa) k++;
                if (k == n) {
                    if (n == cap) {
                        size_t nc = cap ? 2 * cap : 32;
                        flevel *nl = realloc(lv, nc * sizeof *nl);
                        if (!nl) rc = chute_grib_i_fail(err, esize, CHUTE_E_NOMEM, "%s: out of memory", path);
                        else lv = nl, cap = nc;
                    }
                    if (rc == CHUTE_OK) memset(&lv[n++], 0, sizeof *lv), lv[k].hpa = hpa;
                }
                double **slot = rc == CHUTE_OK ? (field == 0 ? &lv[k].u : field == 1 ? &lv[k].v : &lv[k].gh) : NULL;
                if (rc == CHUTE_OK && *slot)
                    rc = chute_grib_i_fail(err, esize, CHUTE_E_PARSE, "%s: message %d: a second %s at %ld hPa", path,
                                           msg, name, hpa);
                if (rc == CHUTE_OK) *slot = vals, vals = NULL;
            }
            free(vals);
        }
        codes_handle_delete(h);
    }
    fclose(f);
    if (rc == CHUTE_OK && e != 0 && e != CODES_END_OF_FILE)
        rc = chute_grib_i_fail(err, esize, CHUTE_E_PARSE, "%s: after %d messages: %s", path, msg,
                               codes_get_error_message(e));
    if (rc != CHUTE_OK) {
        free_levels(lv, n);
        return rc;
    }
    /* Complete levels only; u, v and gh must each be somewhere. */
    size_t m = 0;
    int any[3] = {0, 0, 0};
    for (size_t i = 0; i < n; i++) {
        any[0] |= lv[i].u != NULL, any[1] |= lv[i].v != NULL, any[2] |= lv[i].gh != NULL;
        if (lv[i].u && lv[i].v && lv[i].gh) lv[m++] = lv[i];
        else free(lv[i].u), free(lv[i].v), free(lv[i].gh);
    }
    static const char *const what[3] = {"UGRD (shortName u)", "VGRD (shortName v)", "HGT (shortName gh)"};
    for (int k = 0; rc == CHUTE_OK && k < 3; k++)
        if (!any[k]) rc = chute_grib_i_fail(err, esize, CHUTE_E_PARSE, "%s: no %s on isobaric levels", path, what[k]);
    if (rc == CHUTE_OK && msg == 0) rc = chute_grib_i_fail(err, esize, CHUTE_E_PARSE, "%s: no GRIB message in the file", path);
    if (rc != CHUTE_OK) {
        free_levels(lv, m);
        return rc;
    }
    qsort(lv, m, sizeof *lv, by_pressure_desc);
    *out = lv;
    *nout = m;
    return CHUTE_OK;
}

/* One file into one time of the field (its grid into *g, or checked against it when have_grid). */
static int load_time(const char *path, grib_grid *g, int have_grid, int timed, field_time *out, char *err,
                     size_t esize)
{
    grib_grid gf;
    flevel *lv = NULL;
    size_t n = 0;
    out->valid_s = NAN; /* a single file's time is not read */
    int rc = read_grids(path, &gf, &lv, &n, timed ? &out->valid_s : NULL, err, esize);
    if (rc != CHUTE_OK) return rc;
    if (n == 0) {
        free_levels(lv, n); /* the array, with no level in it (found by tests/fuzz/fuzz_grib2) */
        return chute_grib_i_fail(err, esize, CHUTE_E_PARSE, "%s: no isobaric level has u, v and gh", path);
    }
    if (have_grid && !chute_grib_i_same_grid(&gf, g)) {
        free_levels(lv, n);
        return chute_grib_i_fail(err, esize, CHUTE_E_PARSE,
                                 "%s: a grid other than the first file's (a series must share one grid)", path);
    }
    *g = gf;
    const size_t cells = (size_t)gf.ni * (size_t)gf.nj;
    out->u = malloc(n * cells * sizeof *out->u);
    out->v = malloc(n * cells * sizeof *out->v);
    out->z = malloc(n * cells * sizeof *out->z);
    if (!out->u || !out->v || !out->z) {
        free_levels(lv, n);
        return chute_grib_i_fail(err, esize, CHUTE_E_NOMEM, "%s: out of memory for %zu levels", path, n);
    }
    const double r0 = 6356766.0;
    for (size_t k = 0; k < n; k++)
        for (size_t c = 0; c < cells; c++) {
            out->u[k * cells + c] = lv[k].u[c];
            out->v[k * cells + c] = lv[k].v[c];
            out->z[k * cells + c] = r0 * lv[k].gh[c] / (r0 - lv[k].gh[c]);
            if (k > 0 && rc == CHUTE_OK && !(out->z[k * cells + c] > out->z[(k - 1) * cells + c]))
                rc = chute_grib_i_fail(err, esize, CHUTE_E_PARSE,
                                       "%s: at grid node %zu the %ld hPa surface is not above the %ld hPa one", path, c,
                                       lv[k].hpa, lv[k - 1].hpa);
        }
    free_levels(lv, n);
    out->nlev = n;
    return rc;
}

static int by_valid_time(const void *a, const void *b)
{
    const double ta = ((const field_time *)a)->valid_s, tb = ((const field_time *)b)->valid_s;
    return ta < tb ? -1 : ta > tb ? 1 : 0;
}

/* "2026-06-01 12:00 UTC" for messages (t_s whole minutes since 1970). */
static void format_utc(double t_s, char *buf, size_t size)
{
    if (!(fabs(t_s) < 1e11)) { /* beyond year 5000: not a forecast time, say it as it is */
        snprintf(buf, size, "%g s since 1970", t_s);
        return;
    }
    long long s = (long long)floor(t_s / 60.0) * 60;
    long long days = s >= 0 ? s / 86400 : -((-s + 86399) / 86400), rem = s - days * 86400;
    /* civil_from_days (Howard Hinnant) */
    long long z = days + 719468, era = (z >= 0 ? z : z - 146096) / 146097, doe = z - era * 146097;
    long long yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365, y = yoe + era * 400;
    long long doy = doe - (365 * yoe + yoe / 4 - yoe / 100), mp = (5 * doy + 2) / 153;
    long long d = doy - (153 * mp + 2) / 5 + 1, m = mp + (mp < 10 ? 3 : -9);
    y += m <= 2;
    snprintf(buf, size, "%04d-%02d-%02d %02d:%02d UTC", (int)y, (int)m, (int)d, (int)(rem / 3600), (int)(rem / 60 % 60));
}

int chute_grib_valid_time(const char *path, double *valid_s, char *err, size_t esize)
{
    if (err && esize) err[0] = '\0';
    if (!path || !valid_s)
        return chute_grib_i_fail(err, esize, CHUTE_E_INVALID_ARG, "chute_grib_valid_time: %s must not be NULL",
                                 !path ? "path" : "valid_s");
    int rc0 = chute_grib_i_check_file(path, err, esize); /* before ecCodes sees a byte */
    if (rc0 != CHUTE_OK) return rc0;
    FILE *f = fopen(path, "rb");
    if (!f) return chute_grib_i_fail(err, esize, CHUTE_E_IO, "cannot open the GRIB2 file %s", path);
    int e = 0;
    codes_handle *h = codes_handle_new_from_file(NULL, f, PRODUCT_GRIB, &e);
    int rc = h ? valid_time(h, path, 1, valid_s, err, esize)
               : chute_grib_i_fail(err, esize, CHUTE_E_PARSE, "%s: no GRIB message in the file", path);
    if (h) codes_handle_delete(h);
    fclose(f);
    return rc;
}

int chute_grib_field_create_series(const char *const *paths, size_t n_paths, double release_time_s, double lat0_deg,
                                   double lon0_deg, double x0_m, double y0_m, chute_grib_field **out, char *err,
                                   size_t esize)
{
    if (err && esize) err[0] = '\0';
    if (out) *out = NULL;
    if (!paths || !out)
        return chute_grib_i_fail(err, esize, CHUTE_E_INVALID_ARG, "chute_grib_field_create_series: %s must not be NULL",
                                 !paths ? "paths" : "out");
    if (n_paths < 1 || n_paths > 1000)
        return chute_grib_i_fail(err, esize, CHUTE_E_INVALID_ARG,
                                 "chute_grib_field_create_series: n_paths %zu must be within [1, 1000]", n_paths);
    for (size_t i = 0; i < n_paths; i++)
        if (!paths[i])
            return chute_grib_i_fail(err, esize, CHUTE_E_INVALID_ARG,
                                     "chute_grib_field_create_series: paths[%zu] must not be NULL", i);
    if (!isfinite(lat0_deg) || fabs(lat0_deg) >= 89.0 || !isfinite(lon0_deg) || !isfinite(x0_m) || !isfinite(y0_m))
        return chute_grib_i_fail(err, esize, CHUTE_E_INVALID_ARG,
                                 "GRIB2 field origin (%g, %g) at (%g, %g) m: latitude must be within (-89, 89), all finite",
                                 lat0_deg, lon0_deg, x0_m, y0_m);
    if (n_paths > 1 && !isfinite(release_time_s))
        return chute_grib_i_fail(err, esize, CHUTE_E_INVALID_ARG,
                                 "chute_grib_field_create_series: release_time_s %g must be finite", release_time_s);
    chute_grib_field *fd = calloc(1, sizeof *fd);
    if (fd) fd->tm = calloc(n_paths, sizeof *fd->tm);
    if (!fd || !fd->tm) {
        free(fd);
        return chute_grib_i_fail(err, esize, CHUTE_E_NOMEM, "out of memory for a GRIB2 field of %zu files", n_paths);
    }
    int rc = CHUTE_OK;
    for (size_t i = 0; rc == CHUTE_OK && i < n_paths; i++) {
        rc = load_time(paths[i], &fd->g, i > 0, n_paths > 1, &fd->tm[i], err, esize);
        fd->ntimes = i + 1;
    }
    if (rc == CHUTE_OK && n_paths > 1) {
        qsort(fd->tm, fd->ntimes, sizeof *fd->tm, by_valid_time);
        for (size_t i = 1; rc == CHUTE_OK && i < fd->ntimes; i++)
            if (fd->tm[i].valid_s == fd->tm[i - 1].valid_s) {
                char when[64];
                format_utc(fd->tm[i].valid_s, when, sizeof when);
                rc = chute_grib_i_fail(err, esize, CHUTE_E_PARSE, "two files of the series are valid at %s", when);
            }
        if (rc == CHUTE_OK && !(release_time_s >= fd->tm[0].valid_s && release_time_s <= fd->tm[fd->ntimes - 1].valid_s)) {
            char when[64], lo[64], hi[64];
            format_utc(release_time_s, when, sizeof when);
            format_utc(fd->tm[0].valid_s, lo, sizeof lo);
            format_utc(fd->tm[fd->ntimes - 1].valid_s, hi, sizeof hi);
            rc = chute_grib_i_fail(err, esize, CHUTE_E_INVALID_ARG,
                                   "the release time %s is outside the forecasts' validity times %s .. %s", when, lo, hi);
        }
    }
    if (rc != CHUTE_OK) {
        chute_grib_field_destroy(fd);
        return rc;
    }
    fd->release_s = n_paths > 1 ? release_time_s : fd->tm[0].valid_s;
    fd->lat0 = lat0_deg, fd->lon0 = lon0_deg, fd->x0 = x0_m, fd->y0 = y0_m;
    if (n_paths > 1) snprintf(fd->path, sizeof fd->path, "%s and %zu more", paths[0], n_paths - 1);
    else snprintf(fd->path, sizeof fd->path, "%s", paths[0]);
    const double a = 6378137.0, e2 = 6.69437999014e-3, deg = 3.14159265358979323846 / 180.0;
    const double s = sin(lat0_deg * deg), w = 1.0 - e2 * s * s;
    fd->m_per_rad_north = a * (1.0 - e2) / (w * sqrt(w));
    fd->m_per_rad_east = a / sqrt(w) * cos(lat0_deg * deg);
    *out = fd;
    return CHUTE_OK;
}

int chute_grib_field_create(const char *path, double lat0_deg, double lon0_deg, double x0_m, double y0_m,
                            chute_grib_field **out, char *err, size_t esize)
{
    if (err && esize) err[0] = '\0';
    if (out) *out = NULL;
    if (!path || !out)
        return chute_grib_i_fail(err, esize, CHUTE_E_INVALID_ARG, "chute_grib_field_create: %s must not be NULL",
                                 !path ? "path" : "out");
    return chute_grib_field_create_series(&path, 1, 0.0, lat0_deg, lon0_deg, x0_m, y0_m, out, err, esize);
}

void chute_grib_field_destroy(chute_grib_field *f)
{
    if (!f) return;
    for (size_t i = 0; f->tm && i < f->ntimes; i++) {
        free(f->tm[i].u);
        free(f->tm[i].v);
        free(f->tm[i].z);
    }
    free(f->tm);
    free(f);
}

int chute_grib_field_get_times(const chute_grib_field *f, size_t capacity, double *valid_s, size_t *count,
                               double *release_s)
{
    if (!f || !count) return CHUTE_E_INVALID_ARG;
    *count = f->ntimes;
    if (release_s) *release_s = f->release_s;
    if (!valid_s) return CHUTE_OK;
    if (capacity < f->ntimes) return CHUTE_E_BUFFER;
    for (size_t i = 0; i < f->ntimes; i++) valid_s[i] = f->tm[i].valid_s;
    return CHUTE_OK;
}

/* The wind of one forecast time at the grid point (corners c, weights w) and height z. */
static void wind_at_time(const field_time *t, size_t cells, const size_t c[4], const double w[4], double z_m,
                         double out[2])
{
#define BIL(arr, k) (w[0] * (arr)[(k) * cells + c[0]] + w[1] * (arr)[(k) * cells + c[1]] + \
                     w[2] * (arr)[(k) * cells + c[2]] + w[3] * (arr)[(k) * cells + c[3]])
    size_t k = 0;
    double zk = BIL(t->z, 0);
    if (z_m <= zk || t->nlev == 1) {
        out[0] = BIL(t->u, 0);
        out[1] = BIL(t->v, 0);
        return;
    }
    double zprev = zk;
    for (k = 1; k < t->nlev; k++) {
        zk = BIL(t->z, k);
        if (z_m <= zk) break;
        zprev = zk;
    }
    if (k == t->nlev) {
        out[0] = BIL(t->u, t->nlev - 1);
        out[1] = BIL(t->v, t->nlev - 1);
    } else {
        const double r = (z_m - zprev) / (zk - zprev);
        out[0] = (1.0 - r) * BIL(t->u, k - 1) + r * BIL(t->u, k);
        out[1] = (1.0 - r) * BIL(t->v, k - 1) + r * BIL(t->v, k);
    }
#undef BIL
}

/* The wind at a latitude and longitude (degrees), height z_m, simulation time t_s. */
static int wind_at_ll(const chute_grib_field *f, double lat, double lon, double z_m, double t_s, double wind_m_s[3])
{
    long i0, i1, j0, j1;
    double fx, fy;
    /* Outside the grid: the wind is unknown there, and the simulation stops (CHUTE_E_CALLBACK). */
    if (chute_grib_i_locate(&f->g, "", 0, lat, lon, &i0, &i1, &j0, &j1, &fx, &fy, NULL, 0) != CHUTE_OK) return 1;
    /* Which two forecast times: outside the series the wind is unknown too. */
    size_t k = 0;
    double r = 0.0;
    if (f->ntimes > 1) {
        const double when = f->release_s + t_s;
        if (!(when >= f->tm[0].valid_s && when <= f->tm[f->ntimes - 1].valid_s)) return 1;
        while (k + 2 < f->ntimes && when > f->tm[k + 1].valid_s) k++;
        r = (when - f->tm[k].valid_s) / (f->tm[k + 1].valid_s - f->tm[k].valid_s);
    }
    const size_t cells = (size_t)f->g.ni * (size_t)f->g.nj, ni = (size_t)f->g.ni;
    const size_t c[4] = {(size_t)j0 * ni + (size_t)i0, (size_t)j0 * ni + (size_t)i1, (size_t)j1 * ni + (size_t)i0,
                         (size_t)j1 * ni + (size_t)i1};
    const double w[4] = {(1.0 - fx) * (1.0 - fy), fx * (1.0 - fy), (1.0 - fx) * fy, fx * fy};
    double a[2];
    wind_at_time(&f->tm[k], cells, c, w, z_m, a);
    if (r > 0.0) {
        double b[2];
        wind_at_time(&f->tm[k + 1], cells, c, w, z_m, b);
        a[0] = (1.0 - r) * a[0] + r * b[0];
        a[1] = (1.0 - r) * a[1] + r * b[1];
    }
    wind_m_s[0] = a[0];
    wind_m_s[1] = a[1];
    wind_m_s[2] = 0.0;
    return 0;
}

int chute_grib_field_wind(void *user, double x_m, double y_m, double z_m, double t_s, double wind_m_s[3])
{
    const chute_grib_field *f = user;
    const double deg = 3.14159265358979323846 / 180.0;
    double lat = f->lat0 + (y_m - f->y0) / f->m_per_rad_north / deg;
    double lon = f->lon0 + (x_m - f->x0) / f->m_per_rad_east / deg;
    return wind_at_ll(f, lat, lon, z_m, t_s, wind_m_s);
}

int chute_grib_field_wind_geo(void *user, double lat_deg, double lon_deg, double x_m, double y_m, double z_m,
                              double t_s, double wind_m_s[3])
{
    (void)x_m, (void)y_m;
    const chute_grib_field *f = user;
    if (!isfinite(lat_deg) || !isfinite(lon_deg)) return 1;
    return wind_at_ll(f, lat_deg, lon_deg, z_m, t_s, wind_m_s);
}

/* The latitudes and longitudes the grid spans, as the file's scan order gives them. */
static void grid_bounds(const grib_grid *g, double *lat_lo, double *lat_hi, double *lon_a, double *lon_b)
{
    double lat_end = g->jpos ? g->lat1 + (double)(g->nj - 1) * g->dj : g->lat1 - (double)(g->nj - 1) * g->dj;
    *lat_lo = fmin(g->lat1, lat_end);
    *lat_hi = fmax(g->lat1, lat_end);
    double lon_end = g->ineg ? g->lon1 - (double)(g->ni - 1) * g->di : g->lon1 + (double)(g->ni - 1) * g->di;
    *lon_a = fmin(g->lon1, lon_end);
    *lon_b = fmax(g->lon1, lon_end);
}

void chute_grib_field_reason(void *user, double x_m, double y_m, double z_m, double t_s, char *buf, size_t size)
{
    (void)z_m;
    const chute_grib_field *f = user;
    if (!f || !buf || size == 0) return;
    if (f->ntimes > 1) {
        const double when = f->release_s + t_s;
        if (!(when >= f->tm[0].valid_s && when <= f->tm[f->ntimes - 1].valid_s)) {
            char at[64], lo[64], hi[64];
            format_utc(when, at, sizeof at);
            format_utc(f->tm[0].valid_s, lo, sizeof lo);
            format_utc(f->tm[f->ntimes - 1].valid_s, hi, sizeof hi);
            snprintf(buf, size, "the body's time %s (t = %.6g s) is outside the validity times of the forecasts %s: "
                                "%s .. %s", at, t_s, f->path, lo, hi);
            return;
        }
    }
    const double deg = 3.14159265358979323846 / 180.0;
    double lat = f->lat0 + (y_m - f->y0) / f->m_per_rad_north / deg;
    double lon = f->lon0 + (x_m - f->x0) / f->m_per_rad_east / deg;
    long i0, i1, j0, j1;
    double fx, fy;
    if (chute_grib_i_locate(&f->g, "", 0, lat, lon, &i0, &i1, &j0, &j1, &fx, &fy, NULL, 0) == CHUTE_OK) {
        snprintf(buf, size, "the GRIB2 field of %s failed at latitude %.6f, longitude %.6f, inside its grid", f->path,
                 lat, lon);
        return;
    }
    double la, lb, oa, ob;
    grid_bounds(&f->g, &la, &lb, &oa, &ob);
    if (f->g.global)
        snprintf(buf, size, "the body left the GRIB2 grid of %s at latitude %.6f, longitude %.6f: the grid covers "
                            "latitudes %.6g to %.6g (all longitudes)", f->path, lat, lon, la, lb);
    else
        snprintf(buf, size, "the body left the GRIB2 grid of %s at latitude %.6f, longitude %.6f: the grid covers "
                            "latitudes %.6g to %.6g, longitudes %.6g to %.6g", f->path, lat, lon, la, lb, oa, ob);
}
