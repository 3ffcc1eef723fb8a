/* Monte Carlo execution with progress and Ctrl-C: see mcexec.h. */
#include "mcexec.h"
#include <stdio.h>
#include "interrupt.h"
#include "progress.h"

int mcexec_run(chute_mc *mc, mc_results *r, int quiet, const char *label)
{
    if (results_bind(r, mc) != 0) return CHUTE_E_INVALID_ARG;
    progress prog;
    progress_init(&prog, quiet, label);
    chute_mc_set_progress(mc, progress_update, &prog, 0.2);
    interrupt_install();
    interrupt_watch(mc);
    double t0 = now_s();
    int rc = chute_mc_run(mc);
    r->wall_s = now_s() - t0;
    interrupt_watch(NULL);
    progress_finish(&prog);
    chute_mc_set_progress(mc, NULL, NULL, 0.2);
    r->cancelled = rc == CHUTE_E_CANCELLED;
    if (rc != CHUTE_OK && rc != CHUTE_E_CANCELLED) {
        fprintf(stderr, "chute: the Monte Carlo run failed: %s\n", chute_mc_last_error(mc));
        return rc;
    }
    if (results_count(r, mc) != 0) return CHUTE_E_INVALID_ARG;
    return rc;
}

size_t mcexec_block_size(size_t count, int threads)
{
    size_t b = (count + 99) / 100, lo = 4 * (size_t)(threads > 0 ? threads : 1);
    if (b < lo) b = lo;
    if (b > 16384) b = 16384;
    return b;
}

int mcexec_run_plan(chute_mc *mc, mc_results *r, const mcexec_plan *p, int quiet, const char *label)
{
    int threads = 1;
    chute_mc_get_effective_threads(mc, &threads);
    size_t block = p->block ? p->block : mcexec_block_size(p->count, threads);
    size_t todo = 0;
    for (size_t i = p->from; i < p->from + p->count; i++) todo += !(p->skip && p->skip[i]);
    progress prog;
    progress_init(&prog, quiet, label);
    progress_offset pp = {&prog, 0, todo};
    chute_mc_set_progress(mc, progress_offset_update, &pp, 0.2);
    interrupt_install();
    interrupt_watch(mc);
    double t0 = now_s();
    int rc = CHUTE_OK;
    size_t i = p->from, end = p->from + p->count;
    while (i < end && rc == CHUTE_OK) {
        /* The next block: up to `block` samples in a row that are not done yet. */
        while (i < end && p->skip && p->skip[i]) i++;
        if (i == end) break;
        size_t n = 0;
        while (i + n < end && n < block && !(p->skip && p->skip[i + n])) n++;
        if (interrupt_requested()) {
            rc = CHUTE_E_CANCELLED;
            break;
        }
        if (results_bind_range(r, mc, i, n) != 0) {
            rc = CHUTE_E_INVALID_ARG;
            break;
        }
        rc = chute_mc_run_range(mc, p->base + i, n);
        if (rc != CHUTE_OK && rc != CHUTE_E_CANCELLED) {
            fprintf(stderr, "chute: the Monte Carlo run failed: %s\n", chute_mc_last_error(mc));
            break;
        }
        if (p->sink && p->sink(p->sink_user, r, i, n) != 0) {
            rc = -1;
            break;
        }
        pp.before += n;
        i += n;
    }
    r->wall_s = now_s() - t0;
    interrupt_watch(NULL);
    progress_finish(&prog);
    chute_mc_set_progress(mc, NULL, NULL, 0.2);
    r->cancelled = rc == CHUTE_E_CANCELLED;
    results_count_status(r);
    return rc;
}
