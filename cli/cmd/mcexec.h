/*
 * Running a Monte Carlo study with a progress bar and Ctrl-C handling, into result arrays.
 */
#ifndef CLI_MCEXEC_H
#define CLI_MCEXEC_H
#include <chute/chute.h>
#include "results.h"

/*
 * Runs every sample of mc straight into r's arrays (allocated for chute_mc_get_samples(mc)
 * samples, bound to the run's columns), times it and takes the library's counts. Returns
 * chute_mc_run's status (CHUTE_OK, CHUTE_E_CANCELLED after Ctrl-C, or an error, printed).
 * label prefixes the progress bar.
 */
int mcexec_run(chute_mc *mc, mc_results *r, int quiet, const char *label);

/*
 * A run in blocks of samples (chute_mc_run_range: the same bits as a whole run),
 * so that finished samples can be saved as they come (checkpoints) and only part of a run is
 * done (shards, resumed runs). r's element i is sample base + i.
 */
typedef int (*mcexec_sink)(void *user, const mc_results *r, size_t from, size_t count);
typedef struct mcexec_plan {
    size_t base;               /* sample of r's element 0 */
    size_t from, count;        /* r's elements to run: from .. from+count-1 */
    const unsigned char *skip; /* r-indexed, 1 = already done: not run again (NULL: none) */
    size_t block;              /* samples a block (0: about 1 % of count, at least 4 a thread) */
    mcexec_sink sink;          /* called after each block (NULL: none); non-zero stops the run */
    void *sink_user;
} mcexec_plan;

/* Samples per block for count samples on threads threads (the default of mcexec_plan.block). */
size_t mcexec_block_size(size_t count, int threads);

/*
 * Runs the plan's samples into r (bound block by block), calling the sink after each
 * block; the progress bar counts the whole plan. Sets r->wall_s, r->cancelled and the
 * counts over all of r (results_count_status). Returns CHUTE_OK, CHUTE_E_CANCELLED (a
 * signal: the block's finished samples went to the sink), or an error (printed; -1 for a
 * sink that failed).
 */
int mcexec_run_plan(chute_mc *mc, mc_results *r, const mcexec_plan *p, int quiet, const char *label);

#endif
