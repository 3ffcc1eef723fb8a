/*
 * `chute mc` beyond one plain run: a shard of the samples (--shard K/N), a run
 * that keeps its finished samples in a checkpoint (--checkpoint, --resume), and a run over
 * MPI ranks (the program under mpirun, built with CHUTE_WITH_MPI). All three run samples
 * in blocks (mcexec_run_plan, chute_mc_run_range) and end in the same writer as a plain
 * run (mc_write_all), so their outputs are the same bytes (docs/cli.md, "Byte-identical").
 */
#ifndef CLI_RUN_SCALE_H
#define CLI_RUN_SCALE_H
#include "args.h"
#include "build.h"
#include "config.h"
#include "mcexec.h"
#include "outfile.h"
#include "report.h"
#include "results.h"

/* The outputs of a finished (or interrupted) run: statistics, every file, the text summary.
 * info: the command, threads used, the run's status, the options (their --set list goes into
 * summary.json; NULL: none) and --until (NULL without). Exit code. */
int mc_write_all(out_dir *d, mc_results *r, const cli_config *cfg, const chute_mc *mc, const run_info *info);
/* Opens DIR for `chute mc`'s set of files. 0 or -1 (printed). */
int mc_open_outputs(out_dir *d, const char *dir);
/* landings.csv has the step and stage columns. */
int mc_extra_columns(const cli_config *cfg);

/* The sample-file header of this run (shard.h) for samples first .. first + count - 1: the
 * fingerprint fp, the config's path, --set options (borrowed from o), seed, sizes. */
struct shard_header;
void mc_fill_header(struct shard_header *h, const cli_config *cfg, const cli_opts *o, const char *fp, size_t first,
                    size_t count);

/* `chute mc` with --shard, --checkpoint or under MPI, after the model is built. Exit code. */
int mc_run_scaled(const cli_opts *o, cli_config *cfg, cli_model *m, const char *dir);

/*
 * MPI, when the program has it (mpi_run.c registers these at start under a launcher;
 * NULL otherwise). run_plan is rank 0's: it runs the plan with the other ranks (and its own
 * threads) into r; work is the others': blocks until rank 0 says stop. share_exit gives
 * every rank rank 0's exit code.
 */
typedef struct mc_mpi_ops {
    int rank, size;
    int (*run_plan)(chute_mc *mc, mc_results *r, const mcexec_plan *p, int quiet, const char *fingerprint);
    int (*work)(chute_mc *mc, const char *fingerprint);
    int (*share_exit)(int code);
    void (*enter)(void);       /* mc_run_scaled reached: it calls share_exit itself */
} mc_mpi_ops;
extern const mc_mpi_ops *mc_mpi;

#endif
