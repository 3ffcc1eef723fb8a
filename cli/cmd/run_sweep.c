/*
 * `chute study [CONFIG] --sweep key=v1,v2,... [--sweep key2=...]`: the config's Monte Carlo
 * study at every point of a one- or two-key grid. Each point is the
 * config (file, then --set) with the swept keys set through config_set, exactly as
 * `chute mc CONFIG --set key=value` would run it, so a row's statistics are that run's to the
 * bit. Every point is checked (and its handles built) before anything runs: a bad key or
 * value is refused up front, named as a --set would be ("--sweep k=v: k: ...").
 * Writes study.csv, study.json and study.svg (std x, std y and CEP against the first key;
 * with two keys one line per value of the second). With drop zones in the config, each point
 * also has P(in zone) with its 95 % Wilson interval per zone (and in any zone, with several),
 * computed by zone.c as summary.json's are, and study.svg a second panel of P against the key.
 */
#include "sweep.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "build.h"
#include "config_value.h"
#include "interrupt.h"
#include "json.h"
#include "limits.h"
#include "mcexec.h"
#include "outfile.h"
#include "plot.h"
#include "progress.h"
#include "plan_rules.h"
#include "report.h"
#include "zone.h"

#define SWEEP_MAX_VALUES 1000  /* per key */
#define SWEEP_MAX_POINTS 10000 /* the whole grid */

typedef struct sweep_axis {
    char key[CV_KEY_MAX];
    size_t n;
    char **values;  /* YAML flow text of each value */
    double *num;    /* the values as numbers when all are (numeric), else 0, 1, 2 ... */
    int numeric;
} sweep_axis;

typedef struct sweep_point {
    size_t i, j;    /* value index on each axis */
    int done;
    size_t samples, finished, ok, failed;
    double mean[2], std[2], cep, wall_s;
    size_t nz;      /* zones of this point's config */
    zone_p *zp;     /* P(in zone) per zone, then P(in any zone) when nz > 1 */
} sweep_point;

/* The zone columns: as many as the point with the most zones, named by the first point having each. */
typedef struct sweep_zones {
    size_t n;
    char (*name)[96];
} sweep_zones;

/* Records a point config's zone names; 0 or -1 (out of memory). */
static int zones_note(sweep_zones *z, const cli_config *cfg)
{
    size_t n = cfg->plan.nzones;
    if (n <= z->n) return 0;
    char (*nm)[96] = realloc(z->name, n * sizeof *nm);
    if (!nm) return -1;
    for (size_t i = z->n; i < n; i++) plan_zone_name(cfg, i, nm[i], sizeof nm[i]);
    z->name = nm, z->n = n;
    return 0;
}

/* A point's P(zone i) (i == z->n: in any zone), or NULL when its config has no such zone. */
static const zone_p *point_zone(const sweep_point *s, const sweep_zones *z, size_t i)
{
    if (i < z->n) return i < s->nz ? &s->zp[i] : NULL;
    return s->nz > 1 ? &s->zp[s->nz] : NULL;
}

/* The zone statistics of a finished run, as zone_json computes them for summary.json. */
static int point_zones(sweep_point *pt, const mc_results *r, const cli_config *cfg)
{
    size_t nz = cfg->plan.nzones;
    if (nz == 0) return 0;
    pt->zp = calloc(nz + 1, sizeof *pt->zp);
    if (!pt->zp) return -1;
    pt->nz = nz;
    for (size_t i = 0; i < nz; i++)
        if (zone_probability(cfg, i, r->nok, r->okx, r->oky, 0, 0, &pt->zp[i]) != 0) return -1;
    return nz > 1 ? zone_probability_any(cfg, r->nok, r->okx, r->oky, &pt->zp[nz]) : 0;
}

static void axis_free(sweep_axis *a)
{
    for (size_t i = 0; i < a->n; i++) free(a->values[i]);
    free(a->values);
    free(a->num);
    memset(a, 0, sizeof *a);
}

static int add_value(sweep_axis *a, const char *s, size_t len)
{
    while (len && (*s == ' ' || *s == '\t')) s++, len--;
    while (len && (s[len - 1] == ' ' || s[len - 1] == '\t')) len--;
    if (len == 0 || a->n == SWEEP_MAX_VALUES) return -1;
    char *v = malloc(len + 1);
    if (!v) return -1;
    memcpy(v, s, len);
    v[len] = '\0';
    a->values[a->n++] = v;
    return 0;
}

/* "lo:hi:n": n evenly spaced numbers from lo to hi (both included), shortest exact text. */
static int parse_range(sweep_axis *a, const char *text)
{
    char lo_s[64], hi_s[64], n_s[32];
    const char *c1 = strchr(text, ':'), *c2 = c1 ? strchr(c1 + 1, ':') : NULL;
    if (!c2 || strchr(c2 + 1, ':') || (size_t)(c1 - text) >= sizeof lo_s || (size_t)(c2 - c1 - 1) >= sizeof hi_s ||
        strlen(c2 + 1) >= sizeof n_s)
        return -1;
    snprintf(lo_s, sizeof lo_s, "%.*s", (int)(c1 - text), text);
    snprintf(hi_s, sizeof hi_s, "%.*s", (int)(c2 - c1 - 1), c1 + 1);
    snprintf(n_s, sizeof n_s, "%s", c2 + 1);
    double lo, hi;
    char *end;
    unsigned long n = n_s[0] >= '0' && n_s[0] <= '9' ? strtoul(n_s, &end, 10) : 0;
    if (cv_decimal(lo_s, &lo) != 0 || cv_decimal(hi_s, &hi) != 0 || n < 2 || n > SWEEP_MAX_VALUES || *end) return -1;
    for (unsigned long k = 0; k < n; k++) {
        double v = k == n - 1 ? hi : lo + (hi - lo) * (double)k / (double)(n - 1);
        char buf[40];
        snprintf(buf, sizeof buf, "%.15g", v);
        if (strtod(buf, NULL) != v) snprintf(buf, sizeof buf, "%.17g", v);
        if (add_value(a, buf, strlen(buf)) != 0) return -1;
    }
    return 0;
}

/* "key=v1,v2,..." (commas inside [..] or {..} belong to the value) or "key=lo:hi:n". */
static int parse_axis(const char *spec, sweep_axis *a)
{
    memset(a, 0, sizeof *a);
    const char *eq = strchr(spec, '=');
    if (!eq || eq == spec || (size_t)(eq - spec) >= sizeof a->key) return -1;
    snprintf(a->key, sizeof a->key, "%.*s", (int)(eq - spec), spec);
    const char *text = eq + 1;
    a->values = calloc(SWEEP_MAX_VALUES, sizeof *a->values);
    if (!a->values) return -1;
    if (strchr(text, ':') && !strpbrk(text, "[{,\"'")) {
        if (parse_range(a, text) != 0) return -1;
    } else {
        int depth = 0;
        const char *start = text;
        for (const char *p = text;; p++) {
            if (*p == '[' || *p == '{') depth++;
            if ((*p == ']' || *p == '}') && depth > 0) depth--;
            if (*p == '\0' || (*p == ',' && depth == 0)) {
                if (add_value(a, start, (size_t)(p - start)) != 0) return -1;
                if (*p == '\0') break;
                start = p + 1;
            }
        }
    }
    a->num = calloc(a->n, sizeof *a->num);
    if (!a->num) return -1;
    a->numeric = 1;
    for (size_t i = 0; i < a->n; i++)
        if (cv_decimal(a->values[i], &a->num[i]) != 0) a->numeric = 0;
    if (!a->numeric)
        for (size_t i = 0; i < a->n; i++) a->num[i] = (double)i;
    return 0;
}

/* The config of one grid point: file, --set, then the swept keys. 0 or -1 (printed). */
static int point_config(const cli_opts *o, const sweep_axis *ax, size_t nax, const sweep_point *pt, cli_config *cfg)
{
    if (args_load_config(o, cfg) != 0) return -1;
    for (size_t k = 0; k < nax; k++) {
        const char *v = ax[k].values[k == 0 ? pt->i : pt->j];
        char label[1024];
        snprintf(label, sizeof label, "--sweep %s=%s", ax[k].key, v);
        if (config_set(cfg, ax[k].key, v, label) != 0) return -1;
    }
    if (config_overrides_done(cfg) != 0) return -1;
    if (cfg->samples < 2) {
        fprintf(stderr, "chute study: samples = %zu: a sweep needs at least 2 samples per point (each row is a "
                        "standard deviation)\n", cfg->samples);
        return -1;
    }
    return 0;
}

static void csv_text(FILE *f, const char *s)
{
    if (!strpbrk(s, ",\"\n")) {
        fputs(s, f);
        return;
    }
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"') fputc('"', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

/* The zone columns' count: each zone, and "any zone" with several. */
static size_t zone_columns(const sweep_zones *z) { return z->n + (z->n > 1); }

static void write_csv(FILE *f, const sweep_axis *ax, size_t nax, const sweep_point *pts, size_t np,
                      const sweep_zones *z)
{
    for (size_t k = 0; k < nax; k++) {
        csv_text(f, ax[k].key);
        fputc(',', f);
    }
    fputs("samples,ok,failed,fraction_ok,mean_x_m,mean_y_m,std_x_m,std_y_m,cep_m,wall_time_s", f);
    for (size_t i = 0; i < zone_columns(z); i++) {
        static const char *const part[3] = {"", "_lo", "_hi"};
        for (int c = 0; c < 3; c++) {
            char col[160];
            if (i < z->n) snprintf(col, sizeof col, "p_in_%s%s", z->name[i], part[c]);
            else snprintf(col, sizeof col, "p_in_any_zone%s", part[c]);
            fputc(',', f);
            csv_text(f, col);
        }
    }
    fputc('\n', f);
    for (size_t p = 0; p < np; p++) {
        const sweep_point *s = &pts[p];
        if (!s->done) continue;
        for (size_t k = 0; k < nax; k++) {
            csv_text(f, ax[k].values[k == 0 ? s->i : s->j]);
            fputc(',', f);
        }
        fprintf(f, "%zu,%zu,%zu,", s->samples, s->ok, s->failed);
        const double v[7] = {s->finished ? (double)s->ok / (double)s->finished : NAN, s->mean[0], s->mean[1],
                             s->std[0], s->std[1], s->cep, s->wall_s};
        for (int k = 0; k < 7; k++) {
            report_csv_number(f, v[k]);
            if (k < 6) fputc(',', f);
        }
        for (size_t i = 0; i < zone_columns(z); i++) {
            const zone_p *q = point_zone(s, z, i);
            const double pv[3] = {q ? q->p : NAN, q ? q->lo : NAN, q ? q->hi : NAN};
            for (int c = 0; c < 3; c++) {
                fputc(',', f);
                report_csv_number(f, pv[c]);
            }
        }
        fputc('\n', f);
    }
}

static void json_zone_p(json_w *w, const zone_p *q)
{
    json_uint(w, "inside", q->inside);
    json_uint(w, "n", q->n);
    json_number(w, "p", q->p);
    json_number(w, "lo", q->lo);
    json_number(w, "hi", q->hi);
}

static void write_json(FILE *f, const cli_opts *o, const sweep_axis *ax, size_t nax, const sweep_point *pts, size_t np,
                       const sweep_zones *z, double wall_s, int cancelled)
{
    json_w w;
    json_init(&w, f);
    json_object(&w, NULL);
    json_string(&w, "tool", "chute");
    json_string(&w, "command", "study");
    json_string(&w, "library_version", chute_version());
    json_string(&w, "config", o->config);
    json_array(&w, "sets");
    for (size_t i = 0; i < o->nsets; i++) json_string(&w, NULL, o->sets[i]);
    json_end(&w);
    json_array(&w, "keys");
    for (size_t k = 0; k < nax; k++) json_string(&w, NULL, ax[k].key);
    json_end(&w);
    json_number(&w, "wall_time_s", wall_s);
    json_bool(&w, "cancelled", cancelled);
    json_array(&w, "points");
    for (size_t p = 0; p < np; p++) {
        const sweep_point *s = &pts[p];
        if (!s->done) continue;
        json_object(&w, NULL);
        json_object(&w, "values");
        for (size_t k = 0; k < nax; k++) {
            size_t idx = k == 0 ? s->i : s->j;
            if (ax[k].numeric) json_number(&w, ax[k].key, ax[k].num[idx]);
            else json_string(&w, ax[k].key, ax[k].values[idx]);
        }
        json_end(&w);
        json_uint(&w, "samples", s->samples);
        json_uint(&w, "finished", s->finished);
        json_uint(&w, "ok", s->ok);
        json_uint(&w, "failed", s->failed);
        json_number(&w, "fraction_ok", s->finished ? (double)s->ok / (double)s->finished : NAN);
        json_numbers(&w, "mean", 2, s->mean);
        json_numbers(&w, "std", 2, s->std);
        json_number(&w, "cep_mean", s->cep);
        json_number(&w, "wall_time_s", s->wall_s);
        if (s->nz > 0) {
            /* As summary.json's "zones" and "in_any_zone" (the geometry is in the config). */
            json_array(&w, "zones");
            for (size_t i = 0; i < s->nz; i++) {
                json_object(&w, NULL);
                json_string(&w, "name", z->name[i]);
                json_zone_p(&w, &s->zp[i]);
                json_number(&w, "confidence", ZONE_CONFIDENCE);
                json_string(&w, "interval", "Wilson score");
                json_end(&w);
            }
            json_end(&w);
            if (s->nz > 1) {
                json_object(&w, "in_any_zone");
                json_zone_p(&w, &s->zp[s->nz]);
                json_end(&w);
            }
        }
        json_end(&w);
    }
    json_end(&w);
    json_end(&w);
    json_finish(&w);
}

/* The x of every point: the first key's value (or index); the label of the second key's value j. */
static void value_label(char *buf, size_t size, const sweep_axis *ax2, size_t j)
{
    /* Legend text stays short: the value alone, cut with "..." past 40 characters. */
    if (strlen(ax2->values[j]) > 40) snprintf(buf, size, "= %.37s...", ax2->values[j]);
    else snprintf(buf, size, "= %s", ax2->values[j]);
}

/* The legend column that fits every label of a panel. */
static double legend_width(size_t nlabels, char (*labels)[100])
{
    size_t m = 0;
    for (size_t i = 0; i < nlabels; i++) {
        size_t len = strnlen(labels[i], sizeof labels[i]);
        if (len > m) m = len;
    }
    return plot_legend_width_for(m);
}

/*
 * Panel 1: std x, std y and CEP against the first key; panel 2 (with zones): P(in zone) and
 * its 95 % interval (a bar at each point). One key: a colour per statistic (per zone);
 * two: a colour per value of the second key, a line style per statistic (per zone), and a
 * legend that names each once (so that labels stay short).
 */

/* Legend entry idx of a panel whose first nl labels (at most PLOT_MAX_LEGEND) are in leg: the
 * entries past them are counted by the plot and said as "+ N more" (plot_end). */
static void legend_entry(plot *p, char (*leg)[100], size_t nl, size_t idx, const char *color, int kind)
{
    plot_legend(p, idx < nl ? leg[idx] : "", color, kind);
}

static void write_svg(FILE *f, const sweep_axis *ax, size_t nax, const sweep_point *pts, size_t np,
                      const sweep_zones *z)
{
    size_t n1 = ax[0].n, n2 = nax > 1 ? ax[1].n : 1, nzc = zone_columns(z);
    double *x = malloc(n1 * sizeof *x), *y = malloc(n1 * sizeof *y);
    if (!x || !y) {
        free(x);
        free(y);
        return;
    }
    double xlo = INFINITY, xhi = -INFINITY, ylo = 0, yhi = -INFINITY;
    for (size_t p = 0; p < np; p++) {
        if (!pts[p].done) continue;
        plot_extend(&xlo, &xhi, ax[0].num[pts[p].i]);
        plot_extend(&ylo, &yhi, pts[p].std[0]);
        plot_extend(&ylo, &yhi, pts[p].std[1]);
        plot_extend(&ylo, &yhi, pts[p].cep);
    }
    if (!(xhi > xlo)) xlo -= 1, xhi += 1;
    if (!(yhi > ylo)) yhi = ylo + 1;
    char title[600], xlabel[300];
    snprintf(title, sizeof title, "Dispersion against %s%s%s", ax[0].key, nax > 1 ? " and " : "",
             nax > 1 ? ax[1].key : "");
    snprintf(xlabel, sizeof xlabel, "%s%s", ax[0].key, ax[0].numeric ? "" : " (value index)");
    static const char *const names[3] = {"std x", "std y", "CEP"};
    static const char *const dashes[3] = {NULL, "6,4", "2,3"};
    static const int kinds[3] = {LEG_LINE, LEG_DASH, LEG_DOT};

    /* The legends, built first: the column is as wide as its longest label. */
    char leg1[PLOT_MAX_LEGEND][100], leg2[PLOT_MAX_LEGEND][100];
    size_t nl1 = 0, nl2 = 0;
    for (int s = 0; s < 3; s++) snprintf(leg1[nl1++], sizeof leg1[0], "%s", names[s]);
    for (size_t i = 0; i < nzc && nl2 < PLOT_MAX_LEGEND; i++)
        snprintf(leg2[nl2++], sizeof leg2[0], "P(in %.90s)", i < z->n ? z->name[i] : "any zone");
    if (nax > 1) {
        snprintf(leg1[nl1++], sizeof leg1[0], "%.90s:", ax[1].key);
        if (nzc > 0 && nl2 == nzc && nl2 < PLOT_MAX_LEGEND) snprintf(leg2[nl2++], sizeof leg2[0], "%.90s:", ax[1].key);
        for (size_t j = 0; j < n2; j++) {
            if (nl1 < PLOT_MAX_LEGEND) value_label(leg1[nl1++], sizeof leg1[0], &ax[1], j);
            if (nzc > 0 && nl2 == nzc + 1 + j && nl2 < PLOT_MAX_LEGEND) value_label(leg2[nl2++], sizeof leg2[0], &ax[1], j);
        }
    }
    double lw1 = legend_width(nl1, leg1), lw2 = legend_width(nl2, leg2), lw = lw1 > lw2 ? lw1 : lw2;
    const double W = 860, H = 520;
    plot_document_begin(f, W + (lw > 230 ? lw : 230), nzc ? 2 * H : H);

    plot p;
    plot_spec spec = {title, xlabel, "metres", xlo, xhi, ylo, yhi, 0, 0, W, H};
    plot_begin_panel(&p, f, &spec, lw, 1, 0);
    for (size_t j = 0; j < n2; j++) {
        for (int s = 0; s < 3; s++) {
            size_t m = 0;
            for (size_t i = 0; i < n1; i++) {
                const sweep_point *pt = &pts[i * n2 + j];
                if (!pt->done) continue;
                x[m] = ax[0].num[i];
                y[m] = s == 0 ? pt->std[0] : s == 1 ? pt->std[1] : pt->cep;
                m++;
            }
            const char *color = plot_color(nax > 1 ? j : (size_t)s);
            plot_line(&p, m, x, y, color, 2, dashes[s]);
            plot_points(&p, m, x, y, color, 3);
        }
    }
    size_t l = 0;
    for (int s = 0; s < 3; s++, l++) legend_entry(&p, leg1, nl1, l, nax > 1 ? "black" : plot_color((size_t)s), kinds[s]);
    if (nax > 1) {
        legend_entry(&p, leg1, nl1, l++, "white", LEG_POINT);
        for (size_t j = 0; j < n2; j++, l++) legend_entry(&p, leg1, nl1, l, plot_color(j), LEG_LINE);
    }
    plot_end(&p);

    if (nzc > 0) {
        char title2[600];
        snprintf(title2, sizeof title2, "P(in zone), 95 %% Wilson interval, against %s", ax[0].key);
        plot_spec spec2 = {title2, xlabel, "P(in zone)", xlo, xhi, 0, 1, 0, 0, W, H};
        plot_begin_panel(&p, f, &spec2, lw, 2, H);
        static const char *const zdash[3] = {NULL, "6,4", "2,3"};
        static const int zkind[3] = {LEG_LINE, LEG_DASH, LEG_DOT};
        for (size_t j = 0; j < n2; j++) {
            for (size_t c = 0; c < nzc; c++) {
                const char *color = plot_color(nax > 1 ? j : c);
                size_t m = 0;
                for (size_t i = 0; i < n1; i++) {
                    const sweep_point *pt = &pts[i * n2 + j];
                    const zone_p *q = pt->done ? point_zone(pt, z, c) : NULL;
                    if (!q) continue;
                    x[m] = ax[0].num[i];
                    y[m] = q->p;
                    m++;
                    const double bx[2] = {ax[0].num[i], ax[0].num[i]}, by[2] = {q->lo, q->hi};
                    plot_line(&p, 2, bx, by, color, 1, NULL);
                }
                plot_line(&p, m, x, y, color, 2, nax > 1 ? zdash[c % 3] : NULL);
                plot_points(&p, m, x, y, color, 3);
            }
        }
        l = 0;
        for (size_t c = 0; c < nzc; c++, l++)
            legend_entry(&p, leg2, nl2, l, nax > 1 ? "black" : plot_color(c), nax > 1 ? zkind[c % 3] : LEG_LINE);
        if (nax > 1) {
            legend_entry(&p, leg2, nl2, l++, "white", LEG_POINT);
            for (size_t j = 0; j < n2; j++, l++) legend_entry(&p, leg2, nl2, l, plot_color(j), LEG_LINE);
        }
        plot_end(&p);
    }
    plot_document_end(f);
    free(x);
    free(y);
}

static const char *const sweep_set[] = {"study.csv", "study.json", "study.svg", "report.html", NULL};

int study_sweep(const cli_opts *o)
{
    sweep_axis ax[ARGS_MAX_SWEEPS];
    memset(ax, 0, sizeof ax);
    size_t nax = o->nsweeps;
    sweep_point *pts = NULL;
    size_t np_alloc = 0;
    int exit_code = EXIT_USAGE;
    out_dir d;
    memset(&d, 0, sizeof d);
    sweep_zones zones = {0, NULL};
    for (size_t k = 0; k < nax; k++) {
        if (parse_axis(o->sweeps[k], &ax[k]) != 0) {
            fprintf(stderr, "chute study: --sweep %s: expected key=v1,v2,... (YAML flow values, at most %d) or "
                            "key=lo:hi:n (n >= 2)\n", o->sweeps[k], SWEEP_MAX_VALUES);
            goto done;
        }
    }
    if (nax == 2 && strcmp(ax[0].key, ax[1].key) == 0) {
        fprintf(stderr, "chute study: --sweep %s given twice: a grid needs two different keys\n", ax[0].key);
        goto done;
    }
    size_t n2 = nax > 1 ? ax[1].n : 1, np = ax[0].n * n2;
    if (np > SWEEP_MAX_POINTS) {
        fprintf(stderr, "chute study: a grid of %zu points: at most %d\n", np, SWEEP_MAX_POINTS);
        goto done;
    }
    pts = calloc(np, sizeof *pts);
    if (!pts) {
        fprintf(stderr, "chute: out of memory\n");
        goto done;
    }
    np_alloc = np;
    /* Every point checked and built before any runs: a bad value costs no run. */
    for (size_t p = 0; p < np; p++) {
        pts[p].i = p / n2;
        pts[p].j = p % n2;
        cli_config cfg;
        cli_model m;
        int bad = point_config(o, ax, nax, &pts[p], &cfg) != 0 || build_model(&cfg, 1, &m) != 0;
        if (!bad && zones_note(&zones, &cfg) != 0) {
            fprintf(stderr, "chute: out of memory\n");
            model_free(&m);
            bad = 1;
        }
        else if (!bad) {
            model_free(&m);
            bad = limit_check_memory(&cfg, (double)RESULTS_BYTES_PER_SAMPLE, o->memory_limit) != 0;
        }
        config_free(&cfg);
        if (bad) goto done;
    }
    exit_code = EXIT_RUN_FAILED;
    if (interrupt_before_run("study") || out_dir_open(&d, o->out ? o->out : "chute-study", sweep_set) != 0) goto done;

    printf("chute study: %s, %zu point%s:", o->config ? o->config : "case P", np, np == 1 ? "" : "s");
    for (size_t k = 0; k < nax; k++) printf(" %s (%zu)", ax[k].key, ax[k].n);
    printf("\n");
    for (size_t k = 0; k < nax; k++) printf("%-16s ", ax[k].key);
    printf("%6s %6s %9s %9s %9s %9s %9s", "ok", "failed", "mean_x_m", "mean_y_m", "std_x_m", "std_y_m", "cep_m");
    for (size_t i = 0; i < zone_columns(&zones); i++) printf(" P(%s)", i < zones.n ? zones.name[i] : "any");
    printf("\n");
    int failed = 0, cancelled = 0;
    double t0 = now_s();
    for (size_t p = 0; p < np && !cancelled; p++) {
        sweep_point *pt = &pts[p];
        cli_config cfg;
        cli_model m;
        memset(&m, 0, sizeof m);
        mc_results r;
        memset(&r, 0, sizeof r);
        int ok = point_config(o, ax, nax, pt, &cfg) == 0 && build_model(&cfg, 1, &m) == 0;
        if (ok && results_alloc(&r, cfg.samples) != 0) {
            ok = 0;
            cancelled = interrupt_requested();
        }
        if (ok) {
            char label[80];
            snprintf(label, sizeof label, "point %zu/%zu ", p + 1, np);
            int rc = mcexec_run(m.mc, &r, o->quiet, label);
            cancelled = rc == CHUTE_E_CANCELLED;
            ok = (rc == CHUTE_OK || cancelled) && results_compute(&r, &cfg) == 0 && r.have_stats;
            if (ok && !cancelled && point_zones(pt, &r, &cfg) != 0) {
                fprintf(stderr, "chute study: point %zu: P(in zone) failed\n", p + 1);
                ok = 0;
            }
        }
        if (ok && !cancelled) {
            pt->done = 1;
            pt->samples = cfg.samples;
            pt->finished = r.finished;
            pt->ok = r.ok;
            pt->failed = r.failed;
            memcpy(pt->mean, r.sum.mean, sizeof pt->mean);
            memcpy(pt->std, r.sum.std, sizeof pt->std);
            pt->cep = r.sum.cep_mean;
            pt->wall_s = r.wall_s;
            for (size_t k = 0; k < nax; k++) printf("%-16s ", ax[k].values[k == 0 ? pt->i : pt->j]);
            printf("%6zu %6zu %9.3f %9.3f %9.3f %9.3f %9.3f", pt->ok, pt->failed, pt->mean[0], pt->mean[1],
                   pt->std[0], pt->std[1], pt->cep);
            for (size_t i = 0; i < zone_columns(&zones); i++) {
                const zone_p *q = point_zone(pt, &zones, i);
                char h[112];
                int wdt = snprintf(h, sizeof h, " P(%s)", i < zones.n ? zones.name[i] : "any");
                if (q) printf(" %*.4f", wdt - 1, q->p);
                else printf(" %*s", wdt - 1, "-");
            }
            printf("\n");
            fflush(stdout);
        } else if (!cancelled) {
            failed = 1;
            if (m.mc && !r.have_stats)
                fprintf(stderr, "chute study: point %zu: fewer than 2 samples landed (%zu ok, %zu failed): no "
                                "statistics\n", p + 1, r.ok, r.failed);
        }
        results_free(&r);
        model_free(&m);
        config_free(&cfg);
    }
    double wall = now_s() - t0;
    size_t ndone = 0;
    for (size_t p = 0; p < np; p++) ndone += pts[p].done != 0;
    if (ndone == 0) {
        if (cancelled) fprintf(stderr, "chute study: interrupted (%s) before any point finished: nothing written\n",
                               interrupt_name());
        goto done;
    }
    out_file of;
    FILE *f;
    int write_failed = 0;
    if ((f = out_begin(&d, &of, "study.csv"))) {
        write_csv(f, ax, nax, pts, np, &zones);
        write_failed |= out_end(&d, &of) != 0;
    } else write_failed = 1;
    if ((f = out_begin(&d, &of, "study.json"))) {
        write_json(f, o, ax, nax, pts, np, &zones, wall, cancelled);
        write_failed |= out_end(&d, &of) != 0;
    } else write_failed = 1;
    if ((f = out_begin(&d, &of, "study.svg"))) {
        write_svg(f, ax, nax, pts, np, &zones);
        write_failed |= out_end(&d, &of) != 0;
    } else write_failed = 1;
    if (out_commit(&d) != 0) write_failed = 1;
    printf("total %.1f s; files in %s/:", wall, d.path);
    for (size_t i = 0; i < d.nfiles; i++) printf(" %s", d.files[i]);
    printf("\n");
    if (!failed && !cancelled && !write_failed) exit_code = EXIT_OK;
done:
    out_dir_close(&d);
    for (size_t k = 0; k < nax; k++) axis_free(&ax[k]);
    if (pts)
        for (size_t p = 0; p < np_alloc; p++) free(pts[p].zp);
    free(pts);
    free(zones.name);
    return exit_code;
}
