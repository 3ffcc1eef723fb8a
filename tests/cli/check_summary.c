/*
 * Independent check of a `chute mc` run: re-reads landings.csv, recounts every sample status
 * and recomputes every statistic with the library (chute_stats_*), and compares with the
 * numbers in summary.json (and convergence.csv) to the bit. Numbers are written with %.17g,
 * so they read back exactly; any difference means the summary does not describe the
 * landings it sits next to. The counts are checked status by status for every status the
 * library has (chute_sample_status_count), so a status the tool forgets is caught.
 *
 *   check_summary DIR            checks DIR/landings.csv, DIR/summary.json, DIR/convergence.csv
 *   check_summary --json FILE    only checks that FILE is well-formed JSON
 *   check_summary --param NAME   prints the library setting NAME: default, min, max, flags
 *
 * Exit 0 when everything matches, 1 otherwise (with the differences on stderr).
 */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <chute/chute.h>

/* ------------------------------------------------------------ minimal JSON reader */

/* Skips whitespace. */
static const char *ws(const char *p)
{
    while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') p++;
    return p;
}

static const char *skip_value(const char *p, int depth);

static const char *skip_string(const char *p)
{
    if (*p != '"') return NULL;
    for (p++; *p && *p != '"'; p++) {
        if ((unsigned char)*p < 0x20) return NULL;
        if (*p == '\\') {
            p++;
            if (*p == 'u') {
                for (int i = 1; i <= 4; i++)
                    if (!isxdigit((unsigned char)p[i])) return NULL;
                p += 4;
            } else if (!strchr("\"\\/bfnrt", *p) || !*p) return NULL;
        }
    }
    return *p == '"' ? p + 1 : NULL;
}

static const char *skip_number(const char *p)
{
    const char *s = p;
    if (*p == '-') p++;
    if (*p == '0') p++;
    else if (isdigit((unsigned char)*p)) while (isdigit((unsigned char)*p)) p++;
    else return NULL;
    if (*p == '.') {
        p++;
        if (!isdigit((unsigned char)*p)) return NULL;
        while (isdigit((unsigned char)*p)) p++;
    }
    if (*p == 'e' || *p == 'E') {
        p++;
        if (*p == '+' || *p == '-') p++;
        if (!isdigit((unsigned char)*p)) return NULL;
        while (isdigit((unsigned char)*p)) p++;
    }
    return p > s ? p : NULL;
}

/* Skips one complete value (validating it); NULL if malformed. */
static const char *skip_value(const char *p, int depth)
{
    if (depth > 64) return NULL;
    p = ws(p);
    if (*p == '"') return skip_string(p);
    if (*p == '{' || *p == '[') {
        char close = *p == '{' ? '}' : ']';
        p = ws(p + 1);
        if (*p == close) return p + 1;
        for (;;) {
            if (close == '}') {
                p = skip_string(ws(p));
                if (!p) return NULL;
                p = ws(p);
                if (*p != ':') return NULL;
                p++;
            }
            p = skip_value(p, depth + 1);
            if (!p) return NULL;
            p = ws(p);
            if (*p == ',') {
                p++;
                continue;
            }
            return *p == close ? p + 1 : NULL;
        }
    }
    if (strncmp(p, "true", 4) == 0) return p + 4;
    if (strncmp(p, "false", 5) == 0) return p + 5;
    if (strncmp(p, "null", 4) == 0) return p + 4;
    return skip_number(p);
}

/*
 * Finds the value at a path such as "stats.mean[1]" or "ellipses[2].semi_major_m".
 * Keys are matched literally (no escapes in the names this tool writes). NULL if absent.
 */
static const char *json_at(const char *doc, const char *path)
{
    const char *p = ws(doc);
    while (*path) {
        if (*path == '.') path++;
        if (*path == '[') {
            long idx = strtol(path + 1, (char **)&path, 10);
            if (*path++ != ']' || *p != '[') return NULL;
            p = ws(p + 1);
            for (long i = 0; i < idx; i++) {
                p = skip_value(p, 0);
                if (!p) return NULL;
                p = ws(p);
                if (*p != ',') return NULL;
                p = ws(p + 1);
            }
            if (*p == ']') return NULL;
            continue;
        }
        size_t len = strcspn(path, ".[");
        if (*p != '{') return NULL;
        p = ws(p + 1);
        for (;;) {
            if (*p != '"') return NULL;
            const char *k = p + 1, *end = skip_string(p);
            if (!end) return NULL;
            int match = (size_t)(end - 1 - k) == len && strncmp(k, path, len) == 0;
            p = ws(end);
            if (*p != ':') return NULL;
            p = ws(p + 1);
            if (match) break;
            p = skip_value(p, 0);
            if (!p) return NULL;
            p = ws(p);
            if (*p != ',') return NULL;
            p = ws(p + 1);
        }
        path += len;
    }
    return p;
}

/* Number at path: NaN for null; *found = 0 when the path is missing or not a number. */
static double json_number(const char *doc, const char *path, int *found)
{
    const char *p = json_at(doc, path);
    *found = 0;
    if (!p) return NAN;
    if (strncmp(p, "null", 4) == 0) {
        *found = 1;
        return NAN;
    }
    char *end;
    double v = strtod(p, &end);
    if (end == p) return NAN;
    *found = 1;
    return v;
}

static char *read_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        fprintf(stderr, "check_summary: cannot open %s\n", path);
        return NULL;
    }
    size_t cap = 1 << 16, n = 0;
    char *buf = malloc(cap);
    for (;;) {
        if (!buf) break;
        n += fread(buf + n, 1, cap - n - 1, f);
        if (n < cap - 1) break;
        cap *= 2;
        char *nb = realloc(buf, cap);
        if (!nb) {
            free(buf);
            buf = NULL;
        } else buf = nb;
    }
    fclose(f);
    if (buf) buf[n] = '\0';
    return buf;
}

static int json_valid(const char *doc)
{
    const char *end = skip_value(doc, 0);
    return end && *ws(end) == '\0';
}

/* ------------------------------------------------------------ comparisons */

static int failures;

static void same(const char *doc, const char *path, double expect)
{
    int found;
    double got = json_number(doc, path, &found);
    if (!found) {
        fprintf(stderr, "summary.json: %s missing\n", path);
        failures++;
    } else if (!(got == expect) && !(isnan(got) && isnan(expect))) {
        fprintf(stderr, "summary.json: %s = %.17g, recomputed %.17g\n", path, got, expect);
        failures++;
    }
}

/* Calls fn(key, value) for every member of the object at path; -1 if there is no object. */
static int json_members(const char *doc, const char *path, void (*fn)(void *, const char *, size_t, const char *),
                        void *user)
{
    const char *p = json_at(doc, path);
    if (!p || *p != '{') return -1;
    p = ws(p + 1);
    if (*p == '}') return 0;
    for (;;) {
        const char *k = p + 1, *end = skip_string(p);
        if (!end) return -1;
        p = ws(end);
        if (*p != ':') return -1;
        p = ws(p + 1);
        fn(user, k, (size_t)(end - 1 - k), p);
        p = skip_value(p, 0);
        if (!p) return -1;
        p = ws(p);
        if (*p == '}') return 0;
        if (*p != ',') return -1;
        p = ws(p + 1);
    }
}

/* ------------------------------------------------------------ landings.csv */
typedef struct points points;
static void check_shock(const char *doc, const points *pt);

#define MAX_NAMES 64

/* The opening-shock columns of landings.csv (summary.json's opening_shock recomputed). */
#define NSHOCK 3
static const char *const shock_names[NSHOCK] = {"max_riser_tension_N", "max_g_load", "max_dynamic_pressure_Pa"};

struct points {
    size_t n, rows, cap;
    double *x, *y;
    double *lx, *ly; /* x_m, y_m as written: the local frame (what --until evaluates) */
    /* A geographic release: the landings' lat_deg, lon_deg mapped by the release's tangent
     * plane (the statistics of a geographic run are of these; docs/cli.md "Geographic outputs"). */
    int geo;
    double lat0, lon0, x0, y0, north, east;
    double *shock[NSHOCK]; /* per ok row (NaN: no value) */
    int have_shock;
    /* Rows per status name, as written in the file. */
    size_t nnames, count[MAX_NAMES];
    char name[MAX_NAMES][32];
};

static size_t *status_slot(points *pt, const char *name)
{
    for (size_t i = 0; i < pt->nnames; i++)
        if (strcmp(pt->name[i], name) == 0) return &pt->count[i];
    if (pt->nnames == MAX_NAMES) return NULL;
    snprintf(pt->name[pt->nnames], sizeof pt->name[0], "%s", name);
    pt->count[pt->nnames] = 0;
    return &pt->count[pt->nnames++];
}

static size_t status_rows(const points *pt, const char *name)
{
    for (size_t i = 0; i < pt->nnames; i++)
        if (strcmp(pt->name[i], name) == 0) return pt->count[i];
    return 0;
}

/* Collects x_m, y_m of the rows whose status is "ok", in file order. */
static int read_landings(const char *path, points *pt)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        fprintf(stderr, "check_summary: cannot open %s\n", path);
        return -1;
    }
    char line[4096];
    int cx = -1, cy = -1, cs = -1, csh[NSHOCK] = {-1, -1, -1}, cla = -1, clo = -1;
    if (!fgets(line, sizeof line, f)) {
        fclose(f);
        return -1;
    }
    line[strcspn(line, "\r\n")] = '\0';
    int col = 0;
    for (char *tok = strtok(line, ","); tok; tok = strtok(NULL, ","), col++) {
        if (strcmp(tok, "x_m") == 0) cx = col;
        if (strcmp(tok, "y_m") == 0) cy = col;
        if (strcmp(tok, "status") == 0) cs = col;
        if (strcmp(tok, "lat_deg") == 0) cla = col;
        if (strcmp(tok, "lon_deg") == 0) clo = col;
        for (int q = 0; q < NSHOCK; q++)
            if (strcmp(tok, shock_names[q]) == 0) csh[q] = col;
    }
    pt->have_shock = csh[0] >= 0 && csh[1] >= 0 && csh[2] >= 0;
    if (cx < 0 || cy < 0 || cs < 0) {
        fprintf(stderr, "%s: header lacks x_m, y_m or status\n", path);
        fclose(f);
        return -1;
    }
    while (fgets(line, sizeof line, f)) {
        line[strcspn(line, "\r\n")] = '\0';
        char *field[32];
        int nf = 0;
        for (char *p = line; nf < 32;) {
            field[nf++] = p;
            char *c = strchr(p, ',');
            if (!c) break;
            *c = '\0';
            p = c + 1;
        }
        if (nf <= cx || nf <= cy || nf <= cs) {
            fprintf(stderr, "%s: short row\n", path);
            fclose(f);
            return -1;
        }
        pt->rows++;
        size_t *slot = status_slot(pt, field[cs]);
        if (!slot) {
            fprintf(stderr, "%s: more than %d status names\n", path, MAX_NAMES);
            fclose(f);
            return -1;
        }
        (*slot)++;
        if (strcmp(field[cs], "ok") != 0) continue;
        if (pt->n == pt->cap) {
            pt->cap = pt->cap ? 2 * pt->cap : 1024;
            pt->x = realloc(pt->x, pt->cap * sizeof *pt->x);
            pt->y = realloc(pt->y, pt->cap * sizeof *pt->y);
            pt->lx = realloc(pt->lx, pt->cap * sizeof *pt->lx);
            pt->ly = realloc(pt->ly, pt->cap * sizeof *pt->ly);
            for (int q = 0; q < NSHOCK; q++) pt->shock[q] = realloc(pt->shock[q], pt->cap * sizeof(double));
            if (!pt->x || !pt->y || !pt->lx || !pt->ly || !pt->shock[0] || !pt->shock[1] || !pt->shock[2]) {
                fclose(f);
                return -1;
            }
        }
        pt->x[pt->n] = strtod(field[cx], NULL);
        pt->y[pt->n] = strtod(field[cy], NULL);
        pt->lx[pt->n] = pt->x[pt->n], pt->ly[pt->n] = pt->y[pt->n];
        if (pt->geo && cla >= 0 && clo >= 0 && cla < nf && clo < nf) {
            /* lib/config/geo.c's geo_from_latlon, arithmetic for arithmetic (the longitude difference
             * needs no wrap here: the test runs stay far from the antimeridian) */
            const double deg = 3.14159265358979323846 / 180.0;
            double la = strtod(field[cla], NULL), lo = strtod(field[clo], NULL);
            if (isfinite(la) && isfinite(lo)) {
                pt->y[pt->n] = pt->y0 + (la - pt->lat0) * deg * pt->north;
                pt->x[pt->n] = pt->x0 + (lo - pt->lon0) * deg * pt->east;
            }
        }
        for (int q = 0; q < NSHOCK; q++)
            pt->shock[q][pt->n] = pt->have_shock && csh[q] < nf && *field[csh[q]] ? strtod(field[csh[q]], NULL) : NAN;
        pt->n++;
    }
    fclose(f);
    return 0;
}

static void check_convergence(const char *path, const points *pt)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        fprintf(stderr, "check_summary: cannot open %s\n", path);
        failures++;
        return;
    }
    char line[1024];
    size_t m = 0, counts[4096];
    double file[4096][4];
    if (!fgets(line, sizeof line, f)) m = 0;
    while (m < 4096 && fgets(line, sizeof line, f)) {
        counts[m] = (size_t)strtoull(line, NULL, 10);
        char *p = strchr(line, ',');
        for (int k = 0; k < 4 && p; k++) {
            file[m][k] = strtod(p + 1, NULL);
            p = strchr(p + 1, ',');
        }
        m++;
    }
    fclose(f);
    double mx[4096], my[4096], sx[4096], sy[4096];
    if (m == 0 || counts[m - 1] != pt->n ||
        chute_stats_convergence(pt->n, pt->x, pt->y, m, counts, mx, my, sx, sy) != CHUTE_OK) {
        fprintf(stderr, "convergence.csv: bad counts (%zu rows, last %zu, %zu points)\n", m, m ? counts[m - 1] : 0,
                pt->n);
        failures++;
        return;
    }
    for (size_t i = 0; i < m; i++) {
        const double want[4] = {mx[i], my[i], sx[i], sy[i]};
        for (int k = 0; k < 4; k++)
            if (file[i][k] != want[k]) {
                fprintf(stderr, "convergence.csv: row n=%zu column %d = %.17g, recomputed %.17g\n", counts[i], k + 1,
                        file[i][k], want[k]);
                failures++;
            }
    }
}

/* ------------------------------------------------------------ counts */

typedef struct failure_sum {
    const char *doc;
    const points *pt;
    double sum;
} failure_sum;

/* Each member of "failures" must be a failure class of the library, counted as in the file. */
static int cmp_d(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* opening_shock.<column>: n, mean, p95, p99 (linear between order statistics) and max of the
 * landed rows' values. */
static void check_shock(const char *doc, const points *pt)
{
    char key[128];
    int found;
    snprintf(key, sizeof key, "opening_shock.%s.n", shock_names[0]);
    json_number(doc, key, &found);
    if (!found) return; /* a run without the stage columns, or a streamed one (no arrays of the whole run) */
    for (int q = 0; q < NSHOCK; q++) {
        double *v = malloc((pt->n ? pt->n : 1) * sizeof *v), sum = 0.0;
        size_t n = 0;
        for (size_t i = 0; v && i < pt->n; i++)
            if (isfinite(pt->shock[q][i])) v[n++] = pt->shock[q][i], sum += pt->shock[q][i];
        snprintf(key, sizeof key, "opening_shock.%s.n", shock_names[q]), same(doc, key, (double)n);
        if (n > 0) {
            qsort(v, n, sizeof *v, cmp_d);
            const double ps[2] = {0.95, 0.99};
            const char *pn[2] = {"p95", "p99"};
            for (int k = 0; k < 2; k++) {
                double h = (double)(n - 1) * ps[k], lo = floor(h);
                size_t i = (size_t)lo;
                double want = i + 1 < n ? v[i] + (h - lo) * (v[i + 1] - v[i]) : v[n - 1];
                snprintf(key, sizeof key, "opening_shock.%s.%s", shock_names[q], pn[k]), same(doc, key, want);
            }
            snprintf(key, sizeof key, "opening_shock.%s.mean", shock_names[q]), same(doc, key, sum / (double)n);
            snprintf(key, sizeof key, "opening_shock.%s.max", shock_names[q]), same(doc, key, v[n - 1]);
        }
        free(v);
    }
}

static void check_failure_member(void *user, const char *key, size_t len, const char *value)
{
    failure_sum *fs = user;
    char name[64];
    snprintf(name, sizeof name, "%.*s", (int)len, key);
    int s = -1;
    if (chute_sample_status_find(name, &s) != CHUTE_OK || s == CHUTE_SAMPLE_OK || s == CHUTE_SAMPLE_NOT_RUN) {
        fprintf(stderr, "summary.json: failures.%s is not a failure status of the library\n", name);
        failures++;
    }
    double v = strtod(value, NULL);
    fs->sum += v;
}

/*
 * Every count against the rows of landings.csv (which leaves the not_run samples out):
 * ok + each failure class + not_run = requested, failed = the sum of the failure classes,
 * and each class and each status equal to its rows.
 */
static void check_counts(const char *doc, const points *pt)
{
    int found;
    double requested = json_number(doc, "counts.requested", &found);
    if (!found) {
        fprintf(stderr, "summary.json: counts.requested missing\n");
        failures++;
        return;
    }
    same(doc, "run.samples", requested);
    same(doc, "counts.finished", (double)pt->rows);
    same(doc, "counts.ok", (double)status_rows(pt, "ok"));
    same(doc, "counts.failed", (double)(pt->rows - status_rows(pt, "ok")));
    same(doc, "counts.not_run", requested - (double)pt->rows);
    if (status_rows(pt, "not_run") != 0) {
        fprintf(stderr, "landings.csv: not_run rows are written\n");
        failures++;
    }
    /* Status by status, for every status this library has. */
    char key[128];
    for (int s = 0; s < chute_sample_status_count(); s++) {
        const char *name = chute_sample_status_name(s);
        double rows = s == CHUTE_SAMPLE_NOT_RUN ? requested - (double)pt->rows : (double)status_rows(pt, name);
        snprintf(key, sizeof key, "counts.by_status.%s", name);
        same(doc, key, rows);
        if (s != CHUTE_SAMPLE_OK && s != CHUTE_SAMPLE_NOT_RUN) {
            snprintf(key, sizeof key, "failures.%s", name);
            same(doc, key, rows);
        }
    }
    /* Every status in the file is one of the library's. */
    for (size_t i = 0; i < pt->nnames; i++) {
        int s;
        if (chute_sample_status_find(pt->name[i], &s) != CHUTE_OK) {
            fprintf(stderr, "landings.csv: unknown status '%s'\n", pt->name[i]);
            failures++;
        }
    }
    failure_sum fs = {doc, pt, 0};
    if (json_members(doc, "failures", check_failure_member, &fs) != 0) {
        fprintf(stderr, "summary.json: no failures object\n");
        failures++;
    }
    same(doc, "counts.failed", fs.sum);
    double ok = json_number(doc, "counts.ok", &found), not_run = json_number(doc, "counts.not_run", &found);
    if (ok + fs.sum + not_run != requested) {
        fprintf(stderr, "summary.json: ok %g + failures %g + not_run %g != requested %g\n", ok, fs.sum, not_run,
                requested);
        failures++;
    }
}

static int print_param(const char *name)
{
    int p;
    double def, lo, hi;
    int flags;
    if (chute_param_find(name, &p) != CHUTE_OK || chute_param_get_info(p, &def, &lo, &hi, &flags) != CHUTE_OK) {
        fprintf(stderr, "check_summary: no library setting %s\n", name);
        return 1;
    }
    printf("%.17g %.17g %.17g %d\n", def, lo, hi, flags);
    return 0;
}


/* 1 when the value at path is the JSON string want (no escapes in the names compared). */
static int json_is_string(const char *doc, const char *path, const char *want)
{
    const char *p = json_at(doc, path);
    size_t n = strlen(want);
    return p && *p == '"' && strncmp(p + 1, want, n) == 0 && p[n + 1] == '"';
}

/*
 * "sets" is a list (the --set options); "until", when present, stopped at the run's own N,
 * and its se is the statistic's, recomputed here: from the landings for mean/std/CEP, from
 * the zone's count for P(in zone) (the binomial sqrt(p (1 - p) / n), none at p = 0 or 1);
 * met means below target.
 */
static void check_until(const char *doc, const chute_stats_summary *s)
{
    const char *sets = json_at(doc, "sets");
    if (!sets || *sets != '[') {
        fprintf(stderr, "summary.json: no \"sets\" list\n");
        failures++;
    }
    if (!json_at(doc, "until")) return;
    int found;
    same(doc, "until.samples", json_number(doc, "run.samples", &found));
    same(doc, "until.samples", json_number(doc, "counts.requested", &found));
    static const struct { const char *name; int which; } map[] = {
        {"mean_x", 0}, {"mean_y", 1}, {"std_x", 2}, {"std_y", 3}, {"cep", 4}, {"cep_target", 5},
        {"mean", 6}, {"std", 7}, {"p_zone", 8}, {"p_any", 9},
    };
    int which = -1;
    for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
        if (json_is_string(doc, "until.statistic", map[i].name)) which = map[i].which;
    double se = NAN;
    switch (which) {
    case 0: case 1: se = s->se_mean[which]; break;
    case 2: case 3: se = s->se_std[which - 2]; break;
    case 4: se = s->se_cep_mean; break;
    case 5: se = s->se_cep_target; break;
    case 6: se = s->se_mean[0] > s->se_mean[1] ? s->se_mean[0] : s->se_mean[1]; break;
    case 7: se = s->se_std[0] > s->se_std[1] ? s->se_std[0] : s->se_std[1]; break;
    case 8: case 9: {
        char key[64];
        double z = json_number(doc, "until.zone", &found);
        if (which == 8) snprintf(key, sizeof key, "zones[%d]", (int)z);
        else snprintf(key, sizeof key, "in_any_zone");
        char kk[80], kn[80];
        snprintf(kk, sizeof kk, "%s.inside", key);
        snprintf(kn, sizeof kn, "%s.n", key);
        double k = json_number(doc, kk, &found), n = json_number(doc, kn, &found);
        double p = k / n;
        se = k == 0 || k == n ? NAN : sqrt(p * (1 - p) / n); /* none while all or none are in */
        break;
    }
    default:
        fprintf(stderr, "summary.json: until.statistic is none this check knows\n");
        failures++;
        return;
    }
    same(doc, "until.se", se);
    const char *met = json_at(doc, "until.met");
    double target = json_number(doc, "until.target", &found);
    if (met && strncmp(met, "true", 4) == 0 && !(se <= target)) {
        fprintf(stderr, "summary.json: until.met but se %.17g is above the target %.17g\n", se, target);
        failures++;
    }
}

int main(int argc, char **argv)
{
    if (argc == 3 && strcmp(argv[1], "--param") == 0) return print_param(argv[2]);
    if (argc == 3 && strcmp(argv[1], "--json") == 0) {
        char *doc = read_file(argv[2]);
        int ok = doc && json_valid(doc);
        if (!ok) fprintf(stderr, "%s: not well-formed JSON\n", argv[2]);
        free(doc);
        return ok ? 0 : 1;
    }
    if (argc != 2) {
        fprintf(stderr, "usage: check_summary DIR | check_summary --json FILE | check_summary --param NAME\n");
        return 2;
    }
    char path[4096];
    snprintf(path, sizeof path, "%s/summary.json", argv[1]);
    char *doc = read_file(path);
    if (!doc) return 1;
    if (!json_valid(doc)) {
        fprintf(stderr, "%s: not well-formed JSON\n", path);
        free(doc);
        return 1;
    }
    points pt = {0};
    int fla, flo, fx, fy, fh;
    pt.lat0 = json_number(doc, "config.release.latitude_deg", &fla);
    pt.lon0 = json_number(doc, "config.release.longitude_deg", &flo);
    pt.x0 = json_number(doc, "config.release.position_m[0]", &fx);
    pt.y0 = json_number(doc, "config.release.position_m[1]", &fy);
    double h = json_number(doc, "config.release.ground_altitude_m", &fh);
    double m, n;
    pt.geo = fla && flo && fx && fy && fh && isfinite(pt.lat0) && chute_wgs84_radii(pt.lat0, &m, &n) == CHUTE_OK;
    if (pt.geo) {
        pt.north = m + h;
        pt.east = (n + h) * cos(pt.lat0 * (3.14159265358979323846 / 180.0));
    }
    snprintf(path, sizeof path, "%s/landings.csv", argv[1]);
    if (read_landings(path, &pt) != 0) {
        free(doc);
        return 1;
    }

    check_counts(doc, &pt);
    double target[2];
    int found0, found1;
    target[0] = json_number(doc, "stats.target[0]", &found0);
    target[1] = json_number(doc, "stats.target[1]", &found1);
    if (!found0 || !found1 || pt.n < 2) {
        fprintf(stderr, "summary.json: no stats.target (or fewer than 2 landings)\n");
        free(doc), free(pt.x), free(pt.y), free(pt.lx), free(pt.ly);
        return 1;
    }
    chute_stats_summary s = CHUTE_STATS_SUMMARY_INIT;
    if (chute_stats_summarize(pt.n, pt.x, pt.y, target, &s) != CHUTE_OK) {
        fprintf(stderr, "chute_stats_summarize failed\n");
        free(doc), free(pt.x), free(pt.y), free(pt.lx), free(pt.ly);
        return 1;
    }
    same(doc, "stats.n", (double)s.n);
    char key[128];
    for (int i = 0; i < 2; i++) {
        snprintf(key, sizeof key, "stats.mean[%d]", i), same(doc, key, s.mean[i]);
        snprintf(key, sizeof key, "stats.std[%d]", i), same(doc, key, s.std[i]);
        snprintf(key, sizeof key, "stats.se_mean[%d]", i), same(doc, key, s.se_mean[i]);
        snprintf(key, sizeof key, "stats.se_std[%d]", i), same(doc, key, s.se_std[i]);
    }
    for (int i = 0; i < 3; i++) snprintf(key, sizeof key, "stats.cov[%d]", i), same(doc, key, s.cov[i]);
    same(doc, "stats.cep_mean", s.cep_mean);
    same(doc, "stats.se_cep_mean", s.se_cep_mean);
    same(doc, "stats.cep_target", s.cep_target);
    same(doc, "stats.se_cep_target", s.se_cep_target);
    /* --until evaluates its criterion in the library on the landings' local frame (x_m, y_m),
     * not on the tangent-plane statistics of a geographic run (they differ by the geodesy
     * correction, parts in 1e6 here): recomputed from what it saw. */
    chute_stats_summary sl = CHUTE_STATS_SUMMARY_INIT;
    if (chute_stats_summarize(pt.n, pt.lx, pt.ly, target, &sl) != CHUTE_OK) {
        fprintf(stderr, "chute_stats_summarize (local frame) failed\n");
        failures++;
    }
    check_until(doc, &sl);

    /* Ellipses: whatever probabilities the summary lists, recomputed from the covariance. */
    int ne = 0;
    for (int k = 0;; k++, ne++) {
        snprintf(key, sizeof key, "ellipses[%d].p", k);
        int found;
        double p = json_number(doc, key, &found);
        if (!found) break;
        double a, b, ang;
        if (chute_stats_ellipse(s.cov, p, &a, &b, &ang) != CHUTE_OK) {
            fprintf(stderr, "chute_stats_ellipse(p = %g) failed\n", p);
            failures++;
            continue;
        }
        snprintf(key, sizeof key, "ellipses[%d].semi_major_m", k), same(doc, key, a);
        snprintf(key, sizeof key, "ellipses[%d].semi_minor_m", k), same(doc, key, b);
        snprintf(key, sizeof key, "ellipses[%d].angle_rad", k), same(doc, key, ang);
    }
    if (ne < 4) {
        fprintf(stderr, "summary.json: expected the 50/90/95/99 %% ellipses, found %d\n", ne);
        failures++;
    }
    for (int k = 0;; k++) {
        snprintf(key, sizeof key, "within_target[%d].radius_m", k);
        int found;
        double r = json_number(doc, key, &found);
        if (!found) break;
        double fr, lo, hi;
        if (chute_stats_fraction_in_circle(pt.n, pt.x, pt.y, target[0], target[1], r, &fr, &lo, &hi) != CHUTE_OK) {
            failures++;
            continue;
        }
        snprintf(key, sizeof key, "within_target[%d].fraction", k), same(doc, key, fr);
        snprintf(key, sizeof key, "within_target[%d].lo", k), same(doc, key, lo);
        snprintf(key, sizeof key, "within_target[%d].hi", k), same(doc, key, hi);
    }
    snprintf(path, sizeof path, "%s/convergence.csv", argv[1]);
    check_convergence(path, &pt);
    check_shock(doc, &pt);

    printf("check_summary: %zu landings, %d ellipses, %d mismatches\n", pt.n, ne, failures);
    free(doc);
    free(pt.x);
    free(pt.y);
    free(pt.lx);
    free(pt.ly);
    for (int q = 0; q < NSHOCK; q++) free(pt.shock[q]);
    return failures ? 1 : 0;
}
