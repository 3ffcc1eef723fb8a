/*
 * `chute mc --stream`, a Monte Carlo run in memory flat in N (docs/cli.md, "Large
 * runs"; docs/performance.md, "Memory").
 *
 * The samples run in blocks in index order (chute_mc_run_range into block-sized arrays: the
 * same bits as a whole run); each block's rows go straight to landings.csv (the same bytes
 * as the in-memory run's file), its landed x, y to a scratch file (16 bytes a sample, in the
 * output directory, unlinked at once), its statuses and steps into counts. The statistics
 * are then computed from the scratch file by the library's own arithmetic in the same order
 * (stream_stats.c): mean, covariance, convergence, fractions within radii and the CEPs with
 * their order-statistic standard errors are equal to the in-memory run's to the bit. The
 * scatter plot and the geo files show a subsample: the first K samples by index (samples are
 * independent draws of (seed, index), so the first K are as random as any K), said in the
 * plot's title and in summary.json's "stream" object.
 */
#ifndef CLI_STREAM_H
#define CLI_STREAM_H
#include <stdio.h>
#include "args.h"
#include "build.h"
#include "json.h"
#include "report.h"
#include "results.h"

/* The default K of --subsample: the plot and geo files' samples in a streamed run. */
#define STREAM_SUBSAMPLE_DEFAULT 20000
/* The default --stream-block: samples a block (block arrays of 108 bytes a sample: 1.8 MB). */
#define STREAM_BLOCK_DEFAULT 16384


/* stream_info (results.h) and stream_json (report.h) belong to the outputs. */

/*
 * `chute mc --stream`: runs cfg's samples with the model m into dir. Returns the exit code.
 * Refused (EXIT_USAGE) with --until, --shard or MPI ranks. With --checkpoint each block is
 * appended to the checkpoint before it is passed on (so the file's records are in index
 * order), and --resume reads them back in order before running the rest.
 */
int stream_run(const cli_opts *o, cli_config *cfg, cli_model *m, const char *dir);

/*
 * The writer of a streamed run, for any source of samples in index order (`chute mc --stream`
 * runs them, `chute merge --stream` reads them from shard files): opened on the output
 * directory (landings.csv begun, a scratch file for the landed points), fed blocks of
 * samples base .. base + n - 1 in index order through its block arrays, finished into every
 * file. The block holds stream_writer_block_size() samples (--stream-block, at most the run's).
 */
typedef struct stream_writer stream_writer;
/* 0, or -1 (printed; *out NULL). o gives --stream-block and --subsample. */
int stream_writer_open(stream_writer **out, const cli_opts *o, const cli_config *cfg, const char *dir);
mc_results *stream_writer_block(stream_writer *w);
size_t stream_writer_block_size(const stream_writer *w);
/* Entries 0 .. n-1 of the block as not run, with no values: before a block is filled. */
void stream_writer_reset_block(stream_writer *w, size_t n);
/* The block's entries 0 .. n-1 are samples base .. base + n - 1. 0, or -1 (printed). */
int stream_writer_take(stream_writer *w, size_t base, size_t n);
/*
 * The statistics and every file after landings.csv, the text summary on stdout. The samples
 * not taken are not run; cancelled: the run was interrupted; mc explains a run without
 * statistics by its samples; resumed of the samples were read from a checkpoint, not run
 * (the rate is of the others). Returns the exit code.
 */
int stream_writer_finish(stream_writer *w, const chute_mc *mc, const run_info *info, int cancelled, double wall_s,
                         size_t resumed);
/* Frees w (NULL: nothing); a landings.csv not finished is dropped. */
void stream_writer_close(stream_writer *w);

/*
 * The statistics of the landed points in the scratch file f (nok pairs of doubles x, y, in
 * index order) into r (sum, ell, within, convergence; have_stats), the library's arithmetic
 * in the library's order. sx, sy: the plain sums of x and y in that order (the first pass
 * of the mean, taken as the points were written). 0, or -1 (printed).
 */
int stream_stats(FILE *f, size_t nok, double sx, double sy, mc_results *r, const cli_config *cfg);

#endif
