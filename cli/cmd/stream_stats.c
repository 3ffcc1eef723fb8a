/*
 * The statistics of a streamed run from its scratch file of landed points (stream.h): the
 * library's chute_stats_summarize_stream (include/chute/plan.h), which reads the file in
 * passes through the callback below and computes every figure with chute_stats_summarize's
 * own arithmetic in the same (index) order, so it is the in-memory run's to the bit
 * (tests/cli/test_stream.sh compares summary.json's numbers): mean, covariance, the CEPs
 * and their standard errors, convergence.csv, the fractions within radii with their Wilson
 * intervals (as chute_stats_fraction_in_circle).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <chute/plan.h>
#include "stream.h"

typedef struct scratch_reader {
    FILE *f;
    size_t pos; /* the point the file is at */
} scratch_reader;

static int read_points(void *user, size_t first, size_t count, double *xy)
{
    scratch_reader *rd = user;
    if (first != rd->pos) {
        if (fflush(rd->f) != 0 || fseek(rd->f, (long)(first * 2 * sizeof(double)), SEEK_SET) != 0) {
            perror("chute mc: the streamed run's scratch file");
            return -1;
        }
        rd->pos = first;
    }
    if (fread(xy, 2 * sizeof(double), count, rd->f) != count) {
        fprintf(stderr, "chute mc: the streamed run's scratch file ended early (a read error)\n");
        return -1;
    }
    rd->pos += count;
    return 0;
}

int stream_stats(FILE *f, size_t nok, double sx, double sy, mc_results *r, const cli_config *cfg)
{
    (void)sx, (void)sy; /* the library takes its own first pass (the same sums, in the same order) */
    r->nok = nok;
    r->have_stats = nok >= 2;
    if (!r->have_stats) return 0;
    /* Convergence counts (results_compute's). */
    size_t m = cfg->outputs.convergence_points + 1;
    if (results_alloc_convergence(r, m) != 0) return -1;
    r->nconv = results_convergence_counts(nok, cfg->outputs.convergence_points, r->conv_n);

    scratch_reader rd = {f, (size_t)-1};
    const size_t nwithin = cfg->outputs.radii_m.n;
    double frac[CFG_MAX_NUMBERS], lo[CFG_MAX_NUMBERS], hi[CFG_MAX_NUMBERS];
    const double target[2] = {cfg->target.x_m, cfg->target.y_m};
    chute_stats_summary *s = &r->sum;
    *s = (chute_stats_summary)CHUTE_STATS_SUMMARY_INIT;
    int rc = chute_stats_summarize_stream(nok, read_points, &rd, target, nwithin, cfg->outputs.radii_m.v, frac, lo, hi,
                                          r->nconv, r->conv_n, r->conv_mean_x, r->conv_mean_y, r->conv_std_x,
                                          r->conv_std_y, s);
    if (rc == CHUTE_E_INVALID_ARG)
        fprintf(stderr, "chute mc: the landings' mean or covariance overflows a double: a streamed run does not "
                        "rescale (run it in memory, without --stream)\n");
    else if (rc == CHUTE_E_NOMEM)
        fprintf(stderr, "chute mc: out of memory for the CEP selection\n");
    if (rc != CHUTE_OK) return -1;

    for (int k = 0; k < RES_NELLIPSES; k++) {
        res_ellipse *e = &r->ell[k];
        e->p = results_ellipse_p[k];
        rc = chute_stats_ellipse(s->cov, e->p, &e->semi_major_m, &e->semi_minor_m, &e->angle_rad);
        if (rc != CHUTE_OK) {
            fprintf(stderr, "chute: chute_stats_ellipse failed: %s (%s)\n", chute_status_message(rc),
                    chute_status_name(rc));
            return -1;
        }
    }
    r->nwithin = nwithin;
    for (size_t k = 0; k < nwithin; k++) {
        res_within *w = &r->within[k];
        w->radius_m = cfg->outputs.radii_m.v[k];
        w->fraction = frac[k], w->lo = lo[k], w->hi = hi[k];
    }
    return results_check_finite(r);
}
