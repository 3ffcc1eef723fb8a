/*
 * Runs that stop on convergence (include/chute/plan.h): blocks of chute_mc_run_range until
 * the standard error of a statistic of the landings so far is below a target, or the cap.
 *
 * Blocks: the first of first_block samples (100), then a tenth of those run so far once that
 * is more, so the final N is at most ~10 % past the first check that meets the target and a
 * run of N samples makes O(log N) checks. The blocks depend only on the cap and the check
 * results, and sample i only on (seed, i): the same criterion gives the same final N on any
 * thread count, and the run is the fixed-N run of that N to the bit.
 *
 * Standard errors, on the landed samples of 0 .. N-1 (chute_stats_summarize):
 *   mean  s / sqrt(n) per axis ("mean": the larger of x and y);
 *   std   normal theory, s / sqrt(2 (n - 1)) (an underestimate for heavy tails);
 *   cep   from the order-statistic (binomial) 95 % interval of the median radial distance:
 *         half its width / 1.96 (about the mean: cep; about the target point: cep_target).
 *   p_zone  P(in zone) of the landed samples: the binomial sqrt(p (1 - p) / n); none (never
 *         met) while all or none of them are inside. p_any: their union.
 */
#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "internal.h"
#include "mc_internal.h"
#include "numlocale.h"
#include <chute/plan.h>

#define UNTIL_FIRST_BLOCK 100
#define UNTIL_ZONE_CONFIDENCE 0.95

struct chute_until {
    chute_i_error err;
    int stat;
    double target;
    int inclusive;
    char zone_name[96];       /* p_zone[NAME] as parsed ("" if none) */
    double tx, ty;            /* the point of cep_target */
    size_t nzones, zone;      /* zone: an index, or CHUTE_ZONE_ANY */
    chute_zone *zones;        /* copies: vertices in verts */
    double *verts;
    size_t first_block;
    /* the outcome of the last run */
    int met;
    size_t n, prev_n, blocks;
    double value, se, prev_se;
};

static const struct until_stat {
    const char *name, *unit, *what;
} stats[] = {
    {"mean", "m", "mean landing point (the axis with the larger se)"},
    {"mean_x", "m", "mean landing x"},
    {"mean_y", "m", "mean landing y"},
    {"std", "m", "standard deviation (the axis with the larger se)"},
    {"std_x", "m", "standard deviation of x"},
    {"std_y", "m", "standard deviation of y"},
    {"cep", "m", "CEP about the mean"},
    {"cep_target", "m", "CEP about the target"},
    {"p_zone", "", "P(in the first zone; p_zone[NAME]: the zone NAME)"},
    {"p_any", "", "P(in any zone)"},
};
enum { NSTATS = sizeof stats / sizeof stats[0] };

int chute_until_statistic_count(void) { return NSTATS; }
const char *chute_until_statistic_name(int s) { return s >= 0 && s < NSTATS ? stats[s].name : NULL; }
int chute_until_statistic_find(const char *name, int *s)
{
    if (!name || !s) return CHUTE_E_INVALID_ARG;
    for (int k = 0; k < NSTATS; k++)
        if (strcmp(stats[k].name, name) == 0) {
            *s = k;
            return CHUTE_OK;
        }
    return CHUTE_E_INVALID_ARG;
}

static void clear_outcome(chute_until *u)
{
    u->met = 0;
    u->n = u->prev_n = u->blocks = 0;
    u->value = u->se = u->prev_se = NAN;
}

int chute_until_create(chute_until **out, char *errbuf, size_t size)
{
    if (!out) return chute_i_create_fail(errbuf, size, CHUTE_E_INVALID_ARG, "chute_until_create: out is NULL");
    *out = NULL;
    chute_until *u = calloc(1, sizeof *u);
    if (!u) return chute_i_create_fail(errbuf, size, CHUTE_E_NOMEM, "chute_until_create: out of memory");
    u->stat = CHUTE_UNTIL_CEP;
    u->target = 1.0;
    u->first_block = UNTIL_FIRST_BLOCK;
    u->zone = 0;
    clear_outcome(u);
    *out = u;
    return CHUTE_OK;
}

void chute_until_destroy(chute_until *u)
{
    if (!u) return;
    free(u->zones);
    free(u->verts);
    free(u);
}

const char *chute_until_last_error(const chute_until *u) { return u ? u->err.msg : "chute_until is NULL"; }

int chute_until_set_criterion(chute_until *u, int statistic, double target, int inclusive)
{
    if (!u) return CHUTE_E_INVALID_ARG;
    if (statistic < 0 || statistic >= NSTATS)
        return chute_i_fail(&u->err, CHUTE_E_INVALID_ARG, "until statistic must be 0 .. %d, got %d", NSTATS - 1,
                            statistic);
    if (!(target > 0) || !isfinite(target))
        return chute_i_fail(&u->err, CHUTE_E_INVALID_ARG, "until target must be finite and > 0, got %g", target);
    u->stat = statistic, u->target = target, u->inclusive = inclusive != 0;
    u->zone_name[0] = '\0';
    return CHUTE_OK;
}

int chute_until_get_criterion(const chute_until *u, int *statistic, double *target, int *inclusive)
{
    if (!u) return CHUTE_E_INVALID_ARG;
    if (statistic) *statistic = u->stat;
    if (target) *target = u->target;
    if (inclusive) *inclusive = u->inclusive;
    return CHUTE_OK;
}

static const char *skip_space(const char *p)
{
    while (*p && isspace((unsigned char)*p)) p++;
    return p;
}

#define PARSE_FAIL(...) return chute_i_fail(&u->err, CHUTE_E_PARSE, __VA_ARGS__)

int chute_until_parse(chute_until *u, const char *text)
{
    if (!u) return CHUTE_E_INVALID_ARG;
    if (!text) return chute_i_fail(&u->err, CHUTE_E_INVALID_ARG, "until text is NULL");
    char names[160] = "";
    for (int k = 0; k < NSTATS; k++)
        snprintf(names + strlen(names), sizeof names - strlen(names), "%s%s", k ? ", " : "", stats[k].name);
    const char *p = skip_space(text);
    if (strncmp(p, "se", 2) != 0 || *(p = skip_space(p + 2)) != '(')
        PARSE_FAIL("expected se(STAT) < VALUE [m] with STAT one of %s, got '%s'", names, text);
    p = skip_space(p + 1);
    size_t len = 0;
    while (isalnum((unsigned char)p[len]) || p[len] == '_') len++;
    int k = 0;
    while (k < NSTATS && !(strlen(stats[k].name) == len && strncmp(stats[k].name, p, len) == 0)) k++;
    if (k == NSTATS) PARSE_FAIL("unknown statistic '%.*s' in '%s' (one of %s)", (int)len, p, text, names);
    p = skip_space(p + len);
    char zone_name[sizeof u->zone_name] = "";
    if (k == CHUTE_UNTIL_P_ZONE && *p == '[') {
        const char *close = strchr(p, ']');
        size_t nl = close ? (size_t)(close - p - 1) : 0;
        if (!close || nl == 0 || nl >= sizeof zone_name)
            PARSE_FAIL("expected p_zone[NAME] (a zone's name or index, closed by ']') in '%s'", text);
        memcpy(zone_name, p + 1, nl);
        zone_name[nl] = '\0';
        p = skip_space(close + 1);
    }
    if (*p != ')') PARSE_FAIL("expected ')' after se(%s in '%s'", stats[k].name, text);
    p = skip_space(p + 1);
    int inclusive = 0;
    if (p[0] == '<' && p[1] == '=') inclusive = 1, p += 2;
    else if (p[0] == '<') p++;
    else
        PARSE_FAIL("expected '<' or '<=' after se(%s) in '%s' (a standard error is brought below a target)",
                   stats[k].name, text);
    p = skip_space(p);
    char *end = NULL;
    double v = (isdigit((unsigned char)p[0]) || p[0] == '.') ? chute_i_strtod(p, &end) : NAN;
    if (!end || end == p || !(v > 0) || !isfinite(v)) PARSE_FAIL("expected a target > 0 after '<' in '%s'", text);
    p = skip_space(end);
    if (*p) {
        size_t ul = strlen(p);
        while (ul > 0 && isspace((unsigned char)p[ul - 1])) ul--;
        if (!(stats[k].unit[0] && strlen(stats[k].unit) == ul && strncmp(p, stats[k].unit, ul) == 0))
            PARSE_FAIL("unexpected '%s' after the target in '%s' (%s%s%s)", p, text,
                       stats[k].unit[0] ? "the unit of se(" : "se(", stats[k].name,
                       stats[k].unit[0] ? ") is m, and may be left out" : ") has no unit");
    }
    u->stat = k, u->target = v, u->inclusive = inclusive;
    memcpy(u->zone_name, zone_name, sizeof zone_name);
    return CHUTE_OK;
}

int chute_until_get_zone_name(const chute_until *u, char *buf, size_t size)
{
    if (!u || !buf || size == 0) return CHUTE_E_INVALID_ARG;
    if (strlen(u->zone_name) >= size) return CHUTE_E_BUFFER;
    strcpy(buf, u->zone_name);
    return CHUTE_OK;
}

int chute_until_describe(const chute_until *u, char *buf, size_t size)
{
    if (!u || !buf || size == 0) return CHUTE_E_INVALID_ARG;
    char zn[100] = "";
    if (u->zone_name[0]) snprintf(zn, sizeof zn, "[%s]", u->zone_name);
    int w = chute_i_snprintf(buf, size, "se(%s%s) %s %g%s%s", stats[u->stat].name, zn, u->inclusive ? "<=" : "<",
                             u->target, stats[u->stat].unit[0] ? " " : "", stats[u->stat].unit);
    return w >= 0 && (size_t)w < size ? CHUTE_OK : CHUTE_E_BUFFER;
}

int chute_until_set_target_point(chute_until *u, double x_m, double y_m)
{
    if (!u) return CHUTE_E_INVALID_ARG;
    CH_TRY(chute_i_check_finite(&u->err, "until target point x_m", x_m));
    CH_TRY(chute_i_check_finite(&u->err, "until target point y_m", y_m));
    u->tx = x_m, u->ty = y_m;
    return CHUTE_OK;
}

int chute_until_get_target_point(const chute_until *u, double *x_m, double *y_m)
{
    if (!u) return CHUTE_E_INVALID_ARG;
    if (x_m) *x_m = u->tx;
    if (y_m) *y_m = u->ty;
    return CHUTE_OK;
}

int chute_until_set_zones(chute_until *u, const chute_zone *zones, size_t nzones, size_t zone)
{
    if (!u) return CHUTE_E_INVALID_ARG;
    if (nzones > 0 && !zones) return chute_i_fail(&u->err, CHUTE_E_INVALID_ARG, "until zones is NULL with nzones %zu", nzones);
    if (zone != CHUTE_ZONE_ANY && nzones > 0 && zone >= nzones)
        return chute_i_fail(&u->err, CHUTE_E_INVALID_ARG, "until zone must be 0 .. %zu or CHUTE_ZONE_ANY, got %zu",
                            nzones - 1, zone);
    size_t nv = 0;
    for (size_t i = 0; i < nzones; i++) {
        if (zones[i].n < 3 || !zones[i].x || !zones[i].y)
            return chute_i_fail(&u->err, CHUTE_E_INVALID_ARG, "until zone %zu: needs >= 3 vertices, got %zu", i,
                                zones[i].n);
        char name[48];
        snprintf(name, sizeof name, "until zone %zu x", i);
        CH_TRY(chute_i_check_array_finite(&u->err, name, zones[i].n, zones[i].x));
        snprintf(name, sizeof name, "until zone %zu y", i);
        CH_TRY(chute_i_check_array_finite(&u->err, name, zones[i].n, zones[i].y));
        nv += zones[i].n;
    }
    chute_zone *z = nzones ? malloc(nzones * sizeof *z) : NULL;
    double *v = nv ? malloc(2 * nv * sizeof *v) : NULL;
    if ((nzones && !z) || (nv && !v)) {
        free(z), free(v);
        return chute_i_fail(&u->err, CHUTE_E_NOMEM, "until zones: out of memory");
    }
    double *q = v;
    for (size_t i = 0; i < nzones; i++) {
        memcpy(q, zones[i].x, zones[i].n * sizeof *q);
        memcpy(q + zones[i].n, zones[i].y, zones[i].n * sizeof *q);
        z[i].n = zones[i].n, z[i].x = q, z[i].y = q + zones[i].n;
        q += 2 * zones[i].n;
    }
    free(u->zones), free(u->verts);
    u->zones = z, u->verts = v, u->nzones = nzones, u->zone = zone;
    return CHUTE_OK;
}

int chute_until_get_zone(const chute_until *u, size_t *nzones, size_t *zone)
{
    if (!u) return CHUTE_E_INVALID_ARG;
    if (nzones) *nzones = u->nzones;
    if (zone) *zone = u->zone;
    return CHUTE_OK;
}

int chute_until_set_first_block(chute_until *u, size_t samples)
{
    if (!u) return CHUTE_E_INVALID_ARG;
    if (samples < 1 || samples > 1000000000)
        return chute_i_fail(&u->err, CHUTE_E_INVALID_ARG, "until first block must be 1 .. 1e9 samples, got %zu", samples);
    u->first_block = samples;
    return CHUTE_OK;
}

int chute_until_get_first_block(const chute_until *u, size_t *samples)
{
    if (!u || !samples) return CHUTE_E_INVALID_ARG;
    *samples = u->first_block;
    return CHUTE_OK;
}

int chute_until_get_outcome(const chute_until *u, int *met, size_t *samples, double *value, double *se)
{
    if (!u) return CHUTE_E_INVALID_ARG;
    if (met) *met = u->met;
    if (samples) *samples = u->n;
    if (value) *value = u->value;
    if (se) *se = u->se;
    return CHUTE_OK;
}

int chute_until_get_previous(const chute_until *u, size_t *samples, double *se, size_t *blocks)
{
    if (!u) return CHUTE_E_INVALID_ARG;
    if (samples) *samples = u->prev_n;
    if (se) *se = u->prev_se;
    if (blocks) *blocks = u->blocks;
    return CHUTE_OK;
}

/* ------------------------------------------------------------------------------------ */
/* The run                                                                               */

/* The statistic of the m landed points (okx, oky); -1 with fewer than 2 (or a failure). */
static int evaluate(const chute_until *u, size_t m, const double *okx, const double *oky, double *v, double *se)
{
    *v = NAN, *se = NAN;
    if (m < 2) return -1;
    if (u->stat == CHUTE_UNTIL_P_ZONE || u->stat == CHUTE_UNTIL_P_ANY) {
        chute_zone_p q;
        const size_t zone = u->stat == CHUTE_UNTIL_P_ANY ? CHUTE_ZONE_ANY : u->zone;
        if (chute_zone_probability(u->zones, u->nzones, zone, m, okx, oky, 0, 0, UNTIL_ZONE_CONFIDENCE, &q) != CHUTE_OK ||
            q.n == 0)
            return -1;
        *v = q.p;
        /* The binomial standard error of a proportion. It is 0 when every sample so far is in
         * (or none is), which says nothing about the next ones: no se then (NaN, never met). */
        *se = q.inside == 0 || q.inside == q.n ? NAN : sqrt(q.p * (1 - q.p) / (double)q.n);
        return 0;
    }
    chute_stats_summary s = CHUTE_STATS_SUMMARY_INIT;
    const double target[2] = {u->tx, u->ty};
    if (chute_stats_summarize(m, okx, oky, target, &s) != CHUTE_OK) return -1;
    int axis;
    switch (u->stat) {
    case CHUTE_UNTIL_MEAN: case CHUTE_UNTIL_MEAN_X: case CHUTE_UNTIL_MEAN_Y:
        axis = u->stat == CHUTE_UNTIL_MEAN ? s.se_mean[1] > s.se_mean[0] : u->stat - CHUTE_UNTIL_MEAN_X;
        *v = s.mean[axis], *se = s.se_mean[axis];
        break;
    case CHUTE_UNTIL_STD: case CHUTE_UNTIL_STD_X: case CHUTE_UNTIL_STD_Y:
        axis = u->stat == CHUTE_UNTIL_STD ? s.se_std[1] > s.se_std[0] : u->stat - CHUTE_UNTIL_STD_X;
        *v = s.std[axis], *se = s.se_std[axis];
        break;
    case CHUTE_UNTIL_CEP: *v = s.cep_mean, *se = s.se_cep_mean; break;
    default: *v = s.cep_target, *se = s.se_cep_target; break;
    }
    return 0;
}

/* The caller's progress callback, seeing the whole cap through the blocks. */
typedef struct block_progress {
    chute_mc_progress_fn fn;
    void *user;
    size_t offset, cap;
} block_progress;

static int block_update(void *user, size_t done, size_t total)
{
    (void)total;
    const block_progress *b = user;
    return b->fn(b->user, b->offset + done, b->cap);
}

static int run_until_held(chute_mc *mc, chute_until *u)
{
    if (!u) return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG, "chute_mc_run_until: until is NULL");
    clear_outcome(u);
    const size_t cap = mc->samples;
    mc_binding *bx = &mc->col[CHUTE_MC_LAND_X], *by = &mc->col[CHUTE_MC_LAND_Y];
    if (!bx->buf || !by->buf || !mc->status_buf || bx->cap < cap || by->cap < cap || mc->status_cap < cap)
        return chute_i_fail(&mc->err, CHUTE_E_STATE,
                            "chute_mc_run_until: bind land_x_m, land_y_m and the status for all %zu samples first", cap);
    const int zonal = u->stat == CHUTE_UNTIL_P_ZONE || u->stat == CHUTE_UNTIL_P_ANY;
    if (zonal && (u->nzones == 0 || (u->stat == CHUTE_UNTIL_P_ZONE && u->zone == CHUTE_ZONE_ANY)))
        return chute_i_fail(&u->err, CHUTE_E_STATE, "se(%s): no drop zone set (chute_until_set_zones)",
                            stats[u->stat].name);
    double *okx = malloc((cap ? cap : 1) * sizeof *okx), *oky = malloc((cap ? cap : 1) * sizeof *oky);
    if (!okx || !oky) {
        free(okx), free(oky);
        return chute_i_fail(&mc->err, CHUTE_E_NOMEM, "chute_mc_run_until: out of memory for %zu samples", cap);
    }
    /* The bindings as the caller gave them, restored at the end; each block is bound from its first sample. */
    mc_binding saved[MC_NCOLUMNS];
    memcpy(saved, mc->col, sizeof saved);
    int32_t *status0 = mc->status_buf;
    const size_t status_cap0 = mc->status_cap;
    block_progress bp = {mc->progress, mc->progress_user, 0, cap};
    if (bp.fn) mc->progress = block_update, mc->progress_user = &bp;
    size_t n = 0, block = cap < u->first_block ? cap : u->first_block, counts[MC_NSTATUS] = {0};
    int rc = CHUTE_OK;
    while (n < cap) {
        const size_t next = cap - n < block ? cap : n + block;
        bp.offset = n;
        for (int c = 0; c < MC_NCOLUMNS; c++)
            if (saved[c].buf) mc->col[c].buf = saved[c].buf + n * saved[c].stride, mc->col[c].cap = saved[c].cap - n;
        mc->status_buf = status0 + n * mc->status_stride, mc->status_cap = status_cap0 - n;
        rc = chute_i_mc_run_range_held(mc, n, next - n);
        for (int s = 0; s < MC_NSTATUS; s++) counts[s] += mc->last_count[s];
        n = next;
        u->blocks++;
        if (rc != CHUTE_OK) break;
        size_t m = 0;
        for (size_t i = 0; i < n; i++)
            if (status0[i * mc->status_stride] == CHUTE_SAMPLE_OK)
                okx[m] = saved[CHUTE_MC_LAND_X].buf[i * saved[CHUTE_MC_LAND_X].stride],
                oky[m] = saved[CHUTE_MC_LAND_Y].buf[i * saved[CHUTE_MC_LAND_Y].stride], m++;
        double v, se;
        u->prev_n = u->n, u->prev_se = u->se;
        int have = evaluate(u, m, okx, oky, &v, &se) == 0;
        u->n = n, u->value = v, u->se = have ? se : NAN;
        if (have && (u->inclusive ? se <= u->target : se < u->target)) {
            u->met = 1;
            break;
        }
        block = n / 10 > u->first_block ? n / 10 : u->first_block;
    }
    u->n = n;
    memcpy(mc->col, saved, sizeof saved);
    mc->status_buf = status0, mc->status_cap = status_cap0;
    if (bp.fn) mc->progress = bp.fn, mc->progress_user = bp.user;
    free(okx), free(oky);
    if (rc != CHUTE_OK && rc != CHUTE_E_CANCELLED) return rc;
    /* The run is now the fixed-N run of the final N: its sample count and its counts. */
    mc->samples = n;
    memcpy(mc->last_count, counts, sizeof counts);
    mc->last_count[CHUTE_SAMPLE_NOT_RUN] = 0;
    for (size_t i = 0; i < n; i++)
        if (status0[i * mc->status_stride] == CHUTE_SAMPLE_NOT_RUN) mc->last_count[CHUTE_SAMPLE_NOT_RUN]++;
    return rc;
}

/* The handle's run flag is held for the whole call, not only inside each block: a run of
 * the same handle started between two blocks would see the blocks' bindings and sample count
 * half changed. A call while another run is in progress touches nothing (as chute_mc_run). */
int chute_mc_run_until(chute_mc *mc, chute_until *u)
{
    if (!mc) return CHUTE_E_INVALID_ARG;
    if (chute_i_mc_claim(mc) != CHUTE_OK) return CHUTE_E_STATE;
    int rc = run_until_held(mc, u);
    chute_i_mc_release(mc);
    return rc;
}
