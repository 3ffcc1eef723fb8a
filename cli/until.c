/*
 * Convergence-controlled Monte Carlo runs (until.h; docs/cli.md, "--until").
 *
 * Blocks: the first has 100 samples; each next one max(100, N / 10) for the N run so far,
 * so the final N is at most ~10 % beyond the first check that meets the target, and a run of
 * N samples makes O(log N) checks. The schedule depends only on the results, which depend
 * only on (seed, i): the same config gives the same final N on any thread count.
 *
 * Standard errors, on the landed samples of 0 .. N-1 (chute_stats_summarize):
 *   mean  s / sqrt(n) per axis ("mean": the larger of x and y);
 *   std   normal theory, s / sqrt(2 (n - 1)) (an underestimate for heavy tails);
 *   cep   from the order-statistic (binomial) 95 % interval of the median radial distance:
 *         half its width / 1.96 (about the mean: cep; about the target: cep_target).
 *   p_zone  P(in zone) of the landed samples (zone.c, as summary.json's): the binomial
 *         sqrt(p (1 - p) / n); none (never met) while all or none of them are inside.
 *         p_zone is the config's first zone, p_zone[NAME] the zone NAME (or index), p_any
 *         their union.
 */
#include "until.h"
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "interrupt.h"
#include "plan_rules.h"
#include "progress.h"
#include "zone.h"

#define UNTIL_FIRST_BLOCK 100

typedef struct until_ctx {
    const chute_stats_summary *s;
    const cli_config *cfg;
    size_t n;                 /* landed samples, at okx, oky */
    const double *okx, *oky;
    int zone;                 /* the bound zone (-1: any) */
} until_ctx;

typedef int (*until_eval)(const until_ctx *c, int arg, double *value, double *se);

static int eval_mean(const until_ctx *c, int axis, double *v, double *se)
{
    if (axis < 0) axis = c->s->se_mean[1] > c->s->se_mean[0];
    *v = c->s->mean[axis], *se = c->s->se_mean[axis];
    return 0;
}
static int eval_std(const until_ctx *c, int axis, double *v, double *se)
{
    if (axis < 0) axis = c->s->se_std[1] > c->s->se_std[0];
    *v = c->s->std[axis], *se = c->s->se_std[axis];
    return 0;
}
static int eval_cep(const until_ctx *c, int about_target, double *v, double *se)
{
    *v = about_target ? c->s->cep_target : c->s->cep_mean;
    *se = about_target ? c->s->se_cep_target : c->s->se_cep_mean;
    return 0;
}

static int eval_zone(const until_ctx *c, int arg, double *v, double *se)
{
    (void)arg;
    zone_p q;
    int rc = c->zone < 0 ? zone_probability_any(c->cfg, c->n, c->okx, c->oky, &q)
                         : zone_probability(c->cfg, (size_t)c->zone, c->n, c->okx, c->oky, 0, 0, &q);
    if (rc != 0 || q.n == 0) return -1;
    *v = q.p;
    /* The binomial standard error of a proportion. It is 0 when every sample so far is in
     * (or none is), which says nothing about the next ones: no se then (NaN, never met). */
    *se = q.k == 0 || q.k == q.n ? NAN : sqrt(q.p * (1 - q.p) / (double)q.n);
    return 0;
}

static const struct until_stat {
    const char *name, *unit, *what;
    until_eval eval;  /* NULL: not available in this build (the message is `what`) */
    int arg;
} stats[] = {
    {"mean", "m", "mean landing point (the axis with the larger se)", eval_mean, -1},
    {"mean_x", "m", "mean landing x", eval_mean, 0},
    {"mean_y", "m", "mean landing y", eval_mean, 1},
    {"std", "m", "standard deviation (the axis with the larger se)", eval_std, -1},
    {"std_x", "m", "standard deviation of x", eval_std, 0},
    {"std_y", "m", "standard deviation of y", eval_std, 1},
    {"cep", "m", "CEP about the mean", eval_cep, 0},
    {"cep_target", "m", "CEP about the target", eval_cep, 1},
    {"p_zone", "", "P(in the first zone; p_zone[NAME]: the zone NAME)", eval_zone, 0},
    {"p_any", "", "P(in any zone)", eval_zone, -1},
};
enum { STAT_P_ZONE = 8, STAT_P_ANY = 9 };
enum { NSTATS = sizeof stats / sizeof stats[0] };

static const char *skip_space(const char *p)
{
    while (*p && isspace((unsigned char)*p)) p++;
    return p;
}

int until_parse(const char *text, until_target *t, char *err, size_t size)
{
    char names[160] = "";
    for (int k = 0; k < NSTATS; k++)
        if (stats[k].eval) snprintf(names + strlen(names), sizeof names - strlen(names), "%s%s", k ? ", " : "", stats[k].name);
    const char *p = skip_space(text);
    if (strncmp(p, "se", 2) != 0 || *(p = skip_space(p + 2)) != '(') {
        snprintf(err, size, "expected se(STAT) < VALUE [m] with STAT one of %s, got '%s'", names, text);
        return -1;
    }
    p = skip_space(p + 1);
    size_t len = 0;
    while (isalnum((unsigned char)p[len]) || p[len] == '_') len++;
    int k = 0;
    while (k < NSTATS && !(strlen(stats[k].name) == len && strncmp(stats[k].name, p, len) == 0)) k++;
    if (k == NSTATS) {
        snprintf(err, size, "unknown statistic '%.*s' in '%s' (one of %s)", (int)len, p, text, names);
        return -1;
    }
    if (!stats[k].eval) {
        snprintf(err, size, "se(%s): %s", stats[k].name, stats[k].what);
        return -1;
    }
    p = skip_space(p + len);
    t->zone_name[0] = '\0';
    if (k == STAT_P_ZONE && *p == '[') {
        const char *close = strchr(p, ']');
        size_t nl = close ? (size_t)(close - p - 1) : 0;
        if (!close || nl == 0 || nl >= sizeof t->zone_name) {
            snprintf(err, size, "expected p_zone[NAME] (a zone's name or index, closed by ']') in '%s'", text);
            return -1;
        }
        memcpy(t->zone_name, p + 1, nl);
        t->zone_name[nl] = '\0';
        p = skip_space(close + 1);
    }
    if (*p != ')') {
        snprintf(err, size, "expected ')' after se(%s in '%s'", stats[k].name, text);
        return -1;
    }
    p = skip_space(p + 1);
    int inclusive = 0;
    if (p[0] == '<' && p[1] == '=') inclusive = 1, p += 2;
    else if (p[0] == '<') p++;
    else {
        snprintf(err, size, "expected '<' or '<=' after se(%s) in '%s' (a standard error is brought below a target)",
                 stats[k].name, text);
        return -1;
    }
    p = skip_space(p);
    char *end = NULL;
    double v = (isdigit((unsigned char)p[0]) || p[0] == '.') ? strtod(p, &end) : NAN;
    if (!end || end == p || !(v > 0) || !isfinite(v)) {
        snprintf(err, size, "expected a target > 0 after '<' in '%s'", text);
        return -1;
    }
    p = skip_space(end);
    if (*p) {
        size_t ul = strlen(p);
        while (ul > 0 && isspace((unsigned char)p[ul - 1])) ul--;
        if (!(stats[k].unit[0] && strlen(stats[k].unit) == ul && strncmp(p, stats[k].unit, ul) == 0)) {
            snprintf(err, size, "unexpected '%s' after the target in '%s' (%s%s%s)", p, text,
                     stats[k].unit[0] ? "the unit of se(" : "se(", stats[k].name,
                     stats[k].unit[0] ? ") is m, and may be left out" : ") has no unit");
            return -1;
        }
    }
    t->stat = k, t->target = v, t->inclusive = inclusive;
    t->zone = 0, t->bound = 0;
    return 0;
}

const char *until_stat_name(const until_target *t) { return stats[t->stat].name; }
int until_is_zone(const until_target *t) { return stats[t->stat].eval == eval_zone; }

int until_bind(until_target *t, const cli_config *cfg)
{
    t->bound = 1;
    if (!until_is_zone(t)) return 0;
    char d[160];
    until_describe(t, d, sizeof d);
    const size_t nz = cfg->plan.nzones;
    if (nz == 0) {
        fprintf(stderr, "chute mc: --until: %s: the config has no drop zone (give one under zones:)\n", d);
        return -1;
    }
    if (t->stat == STAT_P_ANY) {
        t->zone = -1;
        snprintf(t->zone_label, sizeof t->zone_label, "any");
        return 0;
    }
    char name[96];
    int found = -1;
    for (size_t i = 0; i < nz && found < 0; i++)
        if (!t->zone_name[0] || strcmp(plan_zone_name(cfg, i, name, sizeof name), t->zone_name) == 0) found = (int)i;
    char *end = NULL;
    unsigned long idx = isdigit((unsigned char)t->zone_name[0]) ? strtoul(t->zone_name, &end, 10) : nz;
    if (found < 0 && idx < nz && *end == '\0') found = (int)idx;
    if (found >= 0) {
        t->zone = found;
        plan_zone_name(cfg, (size_t)found, t->zone_label, sizeof t->zone_label);
        return 0;
    }
    fprintf(stderr, "chute mc: --until: %s: no zone '%s' in the config (its zones:", d, t->zone_name);
    for (size_t i = 0; i < nz; i++) fprintf(stderr, "%s '%s'", i ? "," : "", plan_zone_name(cfg, i, name, sizeof name));
    fprintf(stderr, "; or an index 0 .. %zu)\n", nz - 1);
    return -1;
}

void until_describe(const until_target *t, char *buf, size_t size)
{
    char zn[100] = "";
    if (t->zone_name[0]) snprintf(zn, sizeof zn, "[%s]", t->zone_name);
    snprintf(buf, size, "se(%s%s) %s %g%s%s", stats[t->stat].name, zn, t->inclusive ? "<=" : "<", t->target,
             stats[t->stat].unit[0] ? " " : "", stats[t->stat].unit);
}

/* The statistic of the landed samples among the first n; -1 with fewer than 2 (or a failure). */
static int evaluate(const mc_results *r, size_t n, const cli_config *cfg, const until_target *t, double *okx,
                    double *oky, double *v, double *se)
{
    size_t m = 0;
    geo_origin own; /* a geographic run: the plane of results_compute */
    const geo_origin *g = results_projection(r, cfg, &own);
    for (size_t i = 0; i < n; i++)
        if (r->status[i] == CHUTE_SAMPLE_OK) results_plane_xy(r, g, i, &okx[m], &oky[m]), m++;
    *v = NAN, *se = NAN;
    if (m < 2) return -1;
    chute_stats_summary s = CHUTE_STATS_SUMMARY_INIT;
    const double target[2] = {cfg->target.x_m, cfg->target.y_m};
    if (chute_stats_summarize(m, okx, oky, target, &s) != CHUTE_OK) return -1;
    until_ctx c = {&s, cfg, m, okx, oky, t->zone};
    return stats[t->stat].eval(&c, stats[t->stat].arg, v, se);
}

/* Every column of r bound from sample `first` on (index k of the range = sample first + k). */
static int bind_from(mc_results *r, chute_mc *mc, size_t first)
{
    struct { int column; double *buffer; } cols[] = {
        {CHUTE_MC_LAND_X, r->x}, {CHUTE_MC_LAND_Y, r->y}, {CHUTE_MC_LAND_TIME, r->t},
        {CHUTE_MC_IMPACT_SPEED, r->speed}, {CHUTE_MC_MAX_ALPHA, r->alpha},
        {CHUTE_MC_STEP, r->step}, {CHUTE_MC_T_DROGUE, r->t_drogue}, {CHUTE_MC_T_DEPLOY, r->t_deploy},
        {CHUTE_MC_T_LINE_STRETCH, r->t_ls}, {CHUTE_MC_T_FULL_OPEN, r->t_full}, {CHUTE_MC_MAX_RISER_TENSION, r->riser},
        {CHUTE_MC_LAND_Z, r->land_z}, {CHUTE_MC_LAND_SLOPE, r->land_slope},
        {CHUTE_MC_LAND_LAT, r->lat}, {CHUTE_MC_LAND_LON, r->lon},
    };
    const size_t cap = r->n - first;
    for (size_t i = 0; i < sizeof cols / sizeof cols[0]; i++)
        if (chute_mc_bind_column(mc, cols[i].column, cols[i].buffer + first, cap, 1) != CHUTE_OK) return -1;
    return chute_mc_bind_status(mc, r->status + first, cap, 1) == CHUTE_OK ? 0 : -1;
}

/* The progress bar over the whole cap, fed by each block's run. */
typedef struct block_progress {
    progress *p;
    size_t offset, cap;
} block_progress;

static int block_update(void *user, size_t done, size_t total)
{
    (void)total;
    const block_progress *b = user;
    return progress_update(b->p, b->offset + done, b->cap);
}

int until_run(chute_mc *mc, mc_results *r, cli_config *cfg, const until_target *t, int quiet, until_outcome *out)
{
    memset(out, 0, sizeof *out);
    out->se = out->value = out->prev_se = NAN;
    const size_t cap = r->n;
    out->cap = cap;
    until_target bound = *t; /* a caller that did not bind it: bound here (refused before any sample) */
    if (!bound.bound && until_bind(&bound, cfg) != 0) return CHUTE_E_INVALID_ARG;
    t = &bound;
    double *okx = malloc((cap ? cap : 1) * sizeof *okx), *oky = malloc((cap ? cap : 1) * sizeof *oky);
    if (!okx || !oky) {
        free(okx), free(oky);
        fprintf(stderr, "chute: out of memory for %zu samples\n", cap);
        return CHUTE_E_NOMEM;
    }
    progress prog;
    progress_init(&prog, quiet, "mc --until ");
    block_progress bp = {&prog, 0, cap};
    chute_mc_set_progress(mc, block_update, &bp, 0.2);
    interrupt_install();
    interrupt_watch(mc);
    const double t0 = now_s();
    size_t n = 0, block = cap < UNTIL_FIRST_BLOCK ? cap : UNTIL_FIRST_BLOCK;
    int rc = CHUTE_OK;
    while (n < cap) {
        const size_t next = cap - n < block ? cap : n + block;
        bp.offset = n;
        if (bind_from(r, mc, n) != 0) {
            fprintf(stderr, "chute: binding the result columns failed: %s\n", chute_mc_last_error(mc));
            rc = CHUTE_E_INVALID_ARG;
            break;
        }
        rc = chute_mc_run_range(mc, n, next - n);
        n = next;
        out->blocks++;
        if (rc != CHUTE_OK) break;
        double v, se;
        out->prev_n = out->n, out->prev_se = out->se;
        int have = evaluate(r, n, cfg, t, okx, oky, &v, &se) == 0;
        out->n = n, out->value = v, out->se = have ? se : NAN;
        if (have && (t->inclusive ? se <= t->target : se < t->target)) {
            out->met = 1;
            break;
        }
        block = n / 10 > UNTIL_FIRST_BLOCK ? n / 10 : UNTIL_FIRST_BLOCK;
    }
    out->n = n;
    r->wall_s = now_s() - t0;
    interrupt_watch(NULL);
    progress_finish(&prog);
    chute_mc_set_progress(mc, NULL, NULL, 0.2);
    free(okx), free(oky);
    r->cancelled = rc == CHUTE_E_CANCELLED;
    if (rc != CHUTE_OK && rc != CHUTE_E_CANCELLED) {
        fprintf(stderr, "chute: the Monte Carlo run failed: %s\n", chute_mc_last_error(mc));
        return rc;
    }
    /* The run is now the fixed-N run of the final N: its arrays, its counts, its settings. */
    r->n = n;
    cfg->samples = n;
    chute_mc_set_samples(mc, n);
    memset(r->by_status, 0, r->nstatus * sizeof *r->by_status);
    for (size_t i = 0; i < n; i++)
        if (r->status[i] >= 0 && (size_t)r->status[i] < r->nstatus) r->by_status[r->status[i]]++;
    r->ok = r->by_status[CHUTE_SAMPLE_OK];
    r->finished = n - r->by_status[CHUTE_SAMPLE_NOT_RUN];
    r->failed = r->finished - r->ok;
    return rc;
}

void until_json(json_w *w, const until_target *t, const until_outcome *o)
{
    char d[160];
    until_describe(t, d, sizeof d);
    json_object(w, "until");
    json_string(w, "expression", d);
    json_string(w, "statistic", stats[t->stat].name);
    if (until_is_zone(t)) {
        if (t->zone >= 0) json_int(w, "zone", t->zone);
        else json_null(w, "zone");
        json_string(w, "zone_name", t->zone_label);
    }
    json_number(w, "target", t->target);
    json_bool(w, "inclusive", t->inclusive);
    json_bool(w, "met", o->met);
    json_uint(w, "samples", o->n);
    json_uint(w, "cap", o->cap);
    json_number(w, "value", o->value);
    json_number(w, "se", o->se);
    if (o->prev_n > 0) json_uint(w, "previous_samples", o->prev_n), json_number(w, "previous_se", o->prev_se);
    else json_null(w, "previous_samples"), json_null(w, "previous_se");
    json_uint(w, "blocks", o->blocks);
    json_end(w);
}

void until_report(FILE *f, const until_target *t, const until_outcome *o)
{
    char d[160], u[8] = "";
    until_describe(t, d, sizeof d);
    if (stats[t->stat].unit[0]) snprintf(u, sizeof u, " %s", stats[t->stat].unit);
    if (o->met) fprintf(f, "until         %s met at N = %zu: %s = %.6g, se %.4g%s", d, o->n, stats[t->stat].name, o->value, o->se, u);
    else fprintf(f, "until         %s NOT met: stopped at N = %zu (the cap, --samples, or an interrupt): se %.4g%s", d,
                 o->n, o->se, u);
    if (o->prev_n > 0) fprintf(f, " (at N = %zu: se %.4g%s)", o->prev_n, o->prev_se, u);
    fprintf(f, ", %zu block%s\n", o->blocks, o->blocks == 1 ? "" : "s");
}
