/*
 * Radiosonde readers: the University of Wyoming TEXT:LIST sounding and IGRA 2 station
 * files (include/chute/weather.h). Every error names file:line (and the column where one
 * field is at fault); a malformed file never leaves the profile half-changed.
 *
 * University of Wyoming TEXT:LIST (weather.uwyo.edu, "Description of Sounding Columns"): a
 * table with a header line of column names (PRES HGHT TEMP DWPT RELH MIXR DRCT SKNT THTA
 * THTE THTV), a line of their units (hPa m C C % g/kg deg knot K K K), dashed rules, then
 * one level per line in fixed-width columns of 7 characters where the number is right-aligned
 * under its name and a blank field is missing. After the table, "Station information and
 * sounding indices" has lines "Name: value", of which "Station elevation: 2.0" (m) is used.
 * The column extents are taken from the header line itself (each field ends where its name
 * ends), so a table whose columns are all 7 wide and one with other widths both read right.
 *
 * IGRA 2 (NOAA NCEI, "IGRA v2 Format Description: Sounding Data"): per sounding a header
 *   col 1 '#', ID 2-12, YEAR 14-17, MONTH 19-20, DAY 22-23, HOUR 25-26, RELTIME 28-31,
 *   NUMLEV 33-36, P_SRC 38-45, NP_SRC 47-54, LAT 56-62, LON 64-71
 * followed by NUMLEV data records
 *   LVLTYP1 1, LVLTYP2 2 (1 = surface), ETIME 4-8, PRESS 10-15 (Pa), PFLAG 16, GPH 17-21
 *   (geopotential m above sea level), ZFLAG 22, TEMP 23-27 (0.1 C), TFLAG 28, RH 29-33
 *   (0.1 %), DPDP 35-39 (dewpoint depression, 0.1 C), WDIR 41-45 (deg, from), WSPD 47-51 (0.1 m/s)
 * with -9999 (missing) and -8888 (removed by quality assurance) as missing values.
 * Pressure levels often have no GPH: their altitude is interpolated linearly in ln(pressure)
 * between the nearest levels that have both (the hypsometric equation with a temperature
 * linear in ln p between them); a level that cannot be bracketed so is left out.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include "chute/weather.h"
#include "levels.h"

#define LINE_MAX_CHARS 1024

static int open_file(chute_profile *p, const char *path, const char *what, FILE **f)
{
    if (!path) return chute_i_fail(&p->err, CHUTE_E_INVALID_ARG, "%s: path must not be NULL", what);
    /* A regular file only: a FIFO would block fopen for ever, /dev/zero never ends. */
    return chute_i_open_regular(&p->err, path, what, f);
}

/* ------------------------------------------------------------------------------------------ */
/* University of Wyoming TEXT:LIST                                                             */
/* ------------------------------------------------------------------------------------------ */

enum { W_PRES, W_HGHT, W_TEMP, W_DWPT, W_RELH, W_DRCT, W_SKNT, W_NUSED };
static const char *const w_names[W_NUSED] = {"PRES", "HGHT", "TEMP", "DWPT", "RELH", "DRCT", "SKNT"};
static const char *const w_units[W_NUSED] = {"hPa", "m", "C", "C", "%", "deg", "knot"};

#define W_MAXCOLS 32
typedef struct wy_table {
    int ncols;
    size_t start[W_MAXCOLS], end[W_MAXCOLS];  /* field k is line[start, end) */
    int col[W_NUSED];                          /* column of each used name, -1 if absent */
} wy_table;

/* Splits a line into whitespace-separated tokens: their starts and ends. */
static int tokens(const char *s, size_t *start, size_t *end, int max)
{
    int n = 0;
    size_t i = 0;
    while (s[i]) {
        while (s[i] == ' ' || s[i] == '\t') i++;
        if (!s[i]) break;
        if (n == max) return -1;
        start[n] = i;
        while (s[i] && s[i] != ' ' && s[i] != '\t') i++;
        end[n++] = i;
    }
    return n;
}

static int is_header(const char *s)
{
    size_t st[4], en[4];
    int n = tokens(s, st, en, 4);
    if (n < 2 && n != -1) return 0;
    return strncmp(s + st[0], "PRES", 4) == 0 && en[0] - st[0] == 4 && strncmp(s + st[1], "HGHT", 4) == 0 &&
           en[1] - st[1] == 4;
}

static int is_rule(const char *s)
{
    while (*s == ' ') s++;
    if (*s != '-') return 0;
    while (*s == '-' || *s == ' ') s++;
    return *s == '\0';
}

/* The header and units lines: column extents and the used columns, units checked. */
static int wy_columns(chute_profile *p, const char *path, int line_no, const char *head, const char *unit_line,
                      wy_table *t)
{
    size_t hs[W_MAXCOLS], he[W_MAXCOLS], us[W_MAXCOLS], ue[W_MAXCOLS];
    int n = tokens(head, hs, he, W_MAXCOLS);
    if (n < 0) return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d: more than %d columns", path, line_no, W_MAXCOLS);
    int nu = tokens(unit_line, us, ue, W_MAXCOLS);
    if (nu != n)
        return chute_i_fail(&p->err, CHUTE_E_PARSE,
                            "%s:%d: the units line has %d entries for the %d columns of the header above it", path,
                            line_no + 1, nu < 0 ? W_MAXCOLS + 1 : nu, n);
    t->ncols = n;
    for (int k = 0; k < n; k++) {
        t->start[k] = k == 0 ? 0 : he[k - 1];
        t->end[k] = he[k];
    }
    for (int u = 0; u < W_NUSED; u++) t->col[u] = -1;
    for (int k = 0; k < n; k++) {
        for (int u = 0; u < W_NUSED; u++) {
            size_t len = he[k] - hs[k];
            if (len != strlen(w_names[u]) || strncmp(head + hs[k], w_names[u], len) != 0) continue;
            size_t ul = ue[k] - us[k];
            if (ul != strlen(w_units[u]) || strncmp(unit_line + us[k], w_units[u], ul) != 0)
                return chute_i_fail(&p->err, CHUTE_E_PARSE,
                                    "%s:%d:%zu: %s is in \"%.*s\", not the %s of the TEXT:LIST format: unknown unit",
                                    path, line_no + 1, us[k] + 1, w_names[u], (int)(ul > 20 ? 20 : ul),
                                    unit_line + us[k], w_units[u]);
            t->col[u] = k;
        }
    }
    if (t->col[W_HGHT] < 0 || t->col[W_PRES] < 0)
        return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d: the header has no PRES and HGHT columns", path, line_no);
    return CHUTE_OK;
}

/* One table row into a level; CHUTE_OK or a file:line:col message. */
static int wy_row(chute_profile *p, const char *path, int line_no, const char *s, const wy_table *t, chute_i_level *lv)
{
    size_t len = strlen(s);
    double v[W_NUSED];
    int have[W_NUSED];
    if (len > t->end[t->ncols - 1])
        return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d:%zu: text beyond the last column", path, line_no,
                            t->end[t->ncols - 1] + 1);
    for (int u = 0; u < W_NUSED; u++) {
        have[u] = 0;
        v[u] = NAN;
        int k = t->col[u];
        if (k < 0 || t->start[k] >= len) continue;
        size_t e = t->end[k] < len ? t->end[k] : len;
        int r = chute_i_parse_field(s + t->start[k], e - t->start[k], &v[u]);
        if (r < 0)
            return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d:%zu: %s: expected a number or a blank, got \"%.*s\"", path,
                                line_no, t->start[k] + 1, w_names[u], (int)(e - t->start[k]), s + t->start[k]);
        have[u] = r == 1;
    }
    /* Fields of columns this reader does not use must still be numbers or blanks. */
    for (int k = 0; k < t->ncols && t->start[k] < len; k++) {
        size_t e = t->end[k] < len ? t->end[k] : len;
        double x;
        if (chute_i_parse_field(s + t->start[k], e - t->start[k], &x) < 0)
            return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d:%zu: expected a number or a blank, got \"%.*s\"", path,
                                line_no, t->start[k] + 1, (int)(e - t->start[k]), s + t->start[k]);
    }
    lv->line = line_no;
    if (!have[W_HGHT]) return CHUTE_OK; /* a level without height cannot be placed: left out */
    lv->z = chute_i_geometric_from_geopotential(v[W_HGHT]);
    if (have[W_PRES]) {
        if (!(v[W_PRES] > 0.0))
            return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d: PRES must be > 0 hPa, got %g", path, line_no, v[W_PRES]);
        lv->p = v[W_PRES] * 100.0;
    }
    if (have[W_TEMP]) {
        lv->t = v[W_TEMP] + 273.15;
        if (!(lv->t > 0.0))
            return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d: TEMP %g C is below absolute zero", path, line_no, v[W_TEMP]);
        if (have[W_DWPT]) {
            double td = v[W_DWPT] + 273.15;
            if (!(td > 0.0) || td > lv->t + 0.5)
                return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d: DWPT %g C is not at or below TEMP %g C", path, line_no,
                                    v[W_DWPT], v[W_TEMP]);
            lv->e = chute_i_saturation_vapour_pressure(td < lv->t ? td : lv->t);
        } else if (have[W_RELH]) {
            if (v[W_RELH] < 0.0 || v[W_RELH] > 100.0)
                return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d: RELH must be in [0, 100] %%, got %g", path, line_no,
                                    v[W_RELH]);
            lv->e = v[W_RELH] / 100.0 * chute_i_saturation_vapour_pressure(lv->t);
        }
    }
    if (have[W_DRCT] && have[W_SKNT]) {
        if (v[W_SKNT] < 0.0 || v[W_DRCT] < 0.0 || v[W_DRCT] > 360.0)
            return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d: DRCT must be in [0, 360] deg and SKNT >= 0, got %g, %g",
                                path, line_no, v[W_DRCT], v[W_SKNT]);
        chute_i_wind_components(CHUTE_I_FROM, v[W_DRCT], chute_i_to_si(CHUTE_I_Q_SPEED, CHUTE_I_KT, v[W_SKNT]), &lv->east,
                                &lv->north);
    }
    return CHUTE_OK;
}

/* A data row has only digits, signs, points and blanks. */
static int is_data(const char *s)
{
    int digits = 0;
    for (; *s; s++) {
        if (*s >= '0' && *s <= '9') digits = 1;
        else if (!strchr(" \t.-+", *s)) return 0;
    }
    return digits;
}

int chute_profile_read_wyoming(chute_profile *p, const char *path)
{
    if (!p) return CHUTE_E_INVALID_ARG;
    chute_i_clear(&p->err);
    FILE *f;
    CH_TRY(open_file(p, path, "Wyoming sounding", &f));
    char line[LINE_MAX_CHARS], units_line[LINE_MAX_CHARS];
    chute_i_levels lv = {0, 0, NULL};
    wy_table t;
    memset(&t, 0, sizeof t);
    int rc = CHUTE_OK, line_no = 0, state = 0; /* 0 before the header, 1 in the table, 2 after it */
    int have_elev = 0;
    double elev = 0.0;
    int r;
    while (rc == CHUTE_OK && (r = chute_i_read_line(f, line, sizeof line)) != 0) {
        line_no++;
        if (r < 0) {
            rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d: line longer than %d characters or with a NUL byte", path,
                              line_no, LINE_MAX_CHARS - 2);
            break;
        }
        if (state == 0) {
            if (!is_header(line)) continue;
            int head_line = line_no;
            r = chute_i_read_line(f, units_line, sizeof units_line);
            line_no++;
            if (r <= 0) {
                rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d: expected the units line under the column header", path,
                                  line_no);
                break;
            }
            rc = wy_columns(p, path, head_line, line, units_line, &t);
            state = 1;
            continue;
        }
        if (state == 1) {
            if (is_rule(line)) continue;
            if (line[strspn(line, " \t")] == '\0') {
                if (lv.n) state = 2;
                continue;
            }
            if (!is_data(line)) {
                /* The end of the table ("</PRE>", "Station information ..."), unless it is a
                 * garbled row: a row starts with a number under PRES. */
                const char *s = line + strspn(line, " \t");
                if (lv.n == 0 || (*s >= '0' && *s <= '9') || *s == '-' || *s == '.') {
                    rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d: expected a row of numbers, got \"%.40s\"", path,
                                      line_no, line);
                    break;
                }
                state = 2;
            } else {
                if (lv.n == CHUTE_I_TABLE_MAX_ROWS) {
                    rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d: more than %d rows", path, line_no,
                                      CHUTE_I_TABLE_MAX_ROWS);
                    break;
                }
                chute_i_level *x = chute_i_levels_push(&lv);
                if (!x) rc = chute_i_fail(&p->err, CHUTE_E_NOMEM, "%s: out of memory", path);
                else rc = wy_row(p, path, line_no, line, &t, x);
                continue;
            }
        }
        /* state 2: the station information lines. */
        const char *key = strstr(line, "Station elevation:");
        if (key) {
            double v;
            const char *val = key + strlen("Station elevation:");
            if (chute_i_parse_field(val, strlen(val), &v) != 1) {
                rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d:%zu: Station elevation: expected a number of metres", path,
                                  line_no, (size_t)(val - line) + 1);
                break;
            }
            elev = v;
            have_elev = 1;
        }
    }
    if (rc == CHUTE_OK && ferror(f)) rc = chute_i_fail(&p->err, CHUTE_E_IO, "%s: read error", path);
    fclose(f);
    if (rc == CHUTE_OK && state == 0)
        rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s: no column header \"PRES HGHT TEMP ...\" (TEXT:LIST format)", path);
    if (rc == CHUTE_OK) rc = chute_i_levels_install(p, &lv, path);
    if (rc == CHUTE_OK && have_elev) {
        p->ground_m = elev;
        p->ground_from_data = 1;
    }
    chute_i_levels_free(&lv);
    return rc;
}

/* ------------------------------------------------------------------------------------------ */
/* IGRA 2                                                                                      */
/* ------------------------------------------------------------------------------------------ */

/* Integer field of columns a..b (1-based, inclusive); 0 blank, 1 ok, -1 garbage. */
static int igra_int(const char *s, size_t len, int a, int b, long *v)
{
    if ((size_t)b > len) return -1;
    double x;
    int r = chute_i_parse_field(s + a - 1, (size_t)(b - a + 1), &x);
    /* A whole number that a long holds: a 6-column field may still read "-8e88" (found by
     * tests/fuzz), and converting that to long is undefined behaviour. */
    if (r == 1 && (x != floor(x) || fabs(x) > 1e15)) return -1;
    if (r == 1) *v = (long)x;
    return r;
}

typedef struct igra_raw {
    long lt1, lt2, press, gph, temp, rh, dpdp, wdir, wspd;
    int line;
} igra_raw;

static int igra_missing(long v) { return v == -9999 || v == -8888; }

/* Parses one data record; a message naming the column on failure. */
static int igra_record(chute_profile *p, const char *path, int line_no, const char *s, igra_raw *r)
{
    size_t len = strlen(s);
    if (len < 51)
        return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d: an IGRA 2 data record has 51 characters, this line %zu", path,
                            line_no, len);
    static const struct { const char *name; int a, b; size_t off; } f[] = {
        {"LVLTYP1", 1, 1, offsetof(igra_raw, lt1)},  {"LVLTYP2", 2, 2, offsetof(igra_raw, lt2)},
        {"PRESS", 10, 15, offsetof(igra_raw, press)}, {"GPH", 17, 21, offsetof(igra_raw, gph)},
        {"TEMP", 23, 27, offsetof(igra_raw, temp)},   {"RH", 29, 33, offsetof(igra_raw, rh)},
        {"DPDP", 35, 39, offsetof(igra_raw, dpdp)},   {"WDIR", 41, 45, offsetof(igra_raw, wdir)},
        {"WSPD", 47, 51, offsetof(igra_raw, wspd)},
    };
    for (size_t k = 0; k < sizeof f / sizeof f[0]; k++) {
        long *v = (long *)((char *)r + f[k].off);
        int q = igra_int(s, len, f[k].a, f[k].b, v);
        if (q != 1)
            return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d:%d: %s (columns %d-%d): expected an integer, got \"%.*s\"",
                                path, line_no, f[k].a, f[k].name, f[k].a, f[k].b, f[k].b - f[k].a + 1, s + f[k].a - 1);
    }
    if (r->lt1 < 1 || r->lt1 > 3 || r->lt2 < 0 || r->lt2 > 2)
        return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d:1: level type %ld%ld is not 1-3 followed by 0-2", path, line_no,
                            r->lt1, r->lt2);
    r->line = line_no;
    return CHUTE_OK;
}

/* Levels of one sounding's records. */
static int igra_levels(chute_profile *p, const char *path, igra_raw *raw, size_t n, chute_i_levels *lv, double *ground,
                       int *have_ground)
{
    for (size_t i = 0; i < n; i++) {
        const igra_raw *r = &raw[i];
        chute_i_level *x = chute_i_levels_push(lv);
        if (!x) return chute_i_fail(&p->err, CHUTE_E_NOMEM, "%s: out of memory", path);
        x->line = r->line;
        double press = igra_missing(r->press) ? NAN : (double)r->press;
        if (isfinite(press) && !(press > 0.0))
            return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d:10: PRESS must be > 0 Pa, got %ld", path, r->line, r->press);
        if (!igra_missing(r->gph)) x->z = chute_i_geometric_from_geopotential((double)r->gph);
        else if (isfinite(press)) {
            /* Bracket by the nearest levels with pressure and height: z linear in ln p. */
            const igra_raw *lo = NULL, *hi = NULL;
            for (size_t j = i; j-- > 0;)
                if (!igra_missing(raw[j].gph) && !igra_missing(raw[j].press) && raw[j].press > r->press) { lo = &raw[j]; break; }
            for (size_t j = i + 1; j < n; j++)
                if (!igra_missing(raw[j].gph) && !igra_missing(raw[j].press) && raw[j].press < r->press) { hi = &raw[j]; break; }
            if (lo && hi) {
                double w = log((double)lo->press / press) / log((double)lo->press / (double)hi->press);
                x->z = chute_i_geometric_from_geopotential((double)lo->gph + w * (double)(hi->gph - lo->gph));
            }
        }
        if (r->lt2 == 1 && !igra_missing(r->gph)) {
            *ground = x->z;
            *have_ground = 1;
        }
        x->p = press;
        if (!igra_missing(r->temp)) {
            x->t = (double)r->temp / 10.0 + 273.15;
            if (!(x->t > 0.0))
                return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d:23: TEMP %g C is below absolute zero", path, r->line,
                                    (double)r->temp / 10.0);
            if (!igra_missing(r->dpdp)) {
                if (r->dpdp < 0)
                    return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d:35: DPDP must be >= 0, got %ld", path, r->line,
                                        r->dpdp);
                double td = x->t - (double)r->dpdp / 10.0;
                if (td > 0.0) x->e = chute_i_saturation_vapour_pressure(td);
            } else if (!igra_missing(r->rh)) {
                if (r->rh < 0 || r->rh > 1000)
                    return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d:29: RH must be in [0, 1000] tenths of %%, got %ld",
                                        path, r->line, r->rh);
                x->e = (double)r->rh / 1000.0 * chute_i_saturation_vapour_pressure(x->t);
            }
        }
        if (!igra_missing(r->wdir) && !igra_missing(r->wspd)) {
            if (r->wdir < 0 || r->wdir > 360 || r->wspd < 0)
                return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d:41: WDIR must be in [0, 360] and WSPD >= 0, got %ld, %ld",
                                    path, r->line, r->wdir, r->wspd);
            chute_i_wind_components(CHUTE_I_FROM, (double)r->wdir, (double)r->wspd / 10.0, &x->east, &x->north);
        }
    }
    return CHUTE_OK;
}

int chute_profile_read_igra2(chute_profile *p, const char *path, int year, int month, int day, int hour)
{
    if (!p) return CHUTE_E_INVALID_ARG;
    chute_i_clear(&p->err);
    if (year != 0 && (year < 1800 || year > 9999 || month < 1 || month > 12 || day < 1 || day > 31 || hour < 0 || hour > 23))
        return chute_i_fail(&p->err, CHUTE_E_INVALID_ARG,
                            "IGRA 2 sounding date %04d-%02d-%02d %02d UTC is not a date (year 0 = the first sounding)", year,
                            month, day, hour);
    FILE *f;
    CH_TRY(open_file(p, path, "IGRA 2 file", &f));
    char line[LINE_MAX_CHARS];
    int rc = CHUTE_OK, line_no = 0, found = 0, r;
    igra_raw *raw = NULL;
    size_t nraw = 0;
    while (rc == CHUTE_OK && !found && (r = chute_i_read_line(f, line, sizeof line)) != 0) {
        line_no++;
        if (r < 0) {
            rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d: line longer than %d characters or with a NUL byte", path,
                              line_no, LINE_MAX_CHARS - 2);
            break;
        }
        if (line[0] != '#') {
            rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d:1: expected a sounding header starting with '#'", path, line_no);
            break;
        }
        size_t len = strlen(line);
        long y, mo, d, h, nlev;
        static const struct { const char *name; int a, b; } hf[] = {
            {"YEAR", 14, 17}, {"MONTH", 19, 20}, {"DAY", 22, 23}, {"HOUR", 25, 26}, {"NUMLEV", 33, 36}};
        long *hv[5] = {&y, &mo, &d, &h, &nlev};
        for (int k = 0; k < 5 && rc == CHUTE_OK; k++)
            if (igra_int(line, len, hf[k].a, hf[k].b, hv[k]) != 1)
                rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d:%d: header %s (columns %d-%d): expected an integer", path,
                                  line_no, hf[k].a, hf[k].name, hf[k].a, hf[k].b);
        if (rc != CHUTE_OK) break;
        if (nlev < 0 || nlev > 100000) {
            rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d:33: NUMLEV %ld is out of range", path, line_no, nlev);
            break;
        }
        int want = year == 0 || (y == year && mo == month && d == day && h == hour);
        if (want) {
            raw = nlev ? malloc((size_t)nlev * sizeof *raw) : NULL;
            if (nlev && !raw) {
                rc = chute_i_fail(&p->err, CHUTE_E_NOMEM, "%s: out of memory", path);
                break;
            }
        }
        for (long k = 0; k < nlev && rc == CHUTE_OK; k++) {
            r = chute_i_read_line(f, line, sizeof line);
            line_no++;
            if (r == 0)
                rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d: the file ends after %ld of the %ld levels of the sounding",
                                  path, line_no, k, nlev);
            else if (r < 0 || line[0] == '#')
                rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d: expected data record %ld of %ld", path, line_no, k + 1,
                                  nlev);
            else if (want) rc = igra_record(p, path, line_no, line, &raw[nraw++]);
        }
        found = want && rc == CHUTE_OK;
    }
    if (rc == CHUTE_OK && ferror(f)) rc = chute_i_fail(&p->err, CHUTE_E_IO, "%s: read error", path);
    fclose(f);
    if (rc == CHUTE_OK && !found) {
        if (year == 0) rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s: no sounding in the file", path);
        else
            rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s: no sounding of %04d-%02d-%02d %02d UTC", path, year, month, day,
                              hour);
    }
    chute_i_levels lv = {0, 0, NULL};
    double ground = 0.0;
    int have_ground = 0;
    if (rc == CHUTE_OK) rc = igra_levels(p, path, raw, nraw, &lv, &ground, &have_ground);
    if (rc == CHUTE_OK) {
        chute_i_levels_sort(&lv);
        rc = chute_i_levels_install(p, &lv, path);
    }
    if (rc == CHUTE_OK && have_ground) {
        p->ground_m = ground;
        p->ground_from_data = 1;
    }
    chute_i_levels_free(&lv);
    free(raw);
    return rc;
}
