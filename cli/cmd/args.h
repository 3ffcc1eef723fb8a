/*
 * Command-line options shared by the subcommands, and how they override the config.
 * Each subcommand says which options it accepts; anything else is a usage error (exit 2).
 * An option that sets a config key (--samples, --seed, --threads) takes the key's range
 * from the schema, i.e. the library's.
 */
#ifndef CLI_ARGS_H
#define CLI_ARGS_H
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include "config.h"

enum {
    OPT_CONFIG = 1 << 0,   /* positional CONFIG */
    OPT_OUT = 1 << 1,      /* --out DIR */
    OPT_SAMPLES = 1 << 2,  /* --samples N */
    OPT_SEED = 1 << 3,     /* --seed S */
    OPT_THREADS = 1 << 4,  /* --threads T */
    OPT_QUIET = 1 << 5,    /* --quiet */
    OPT_SAMPLE = 1 << 6,   /* --sample i */
    OPT_STEP = 1 << 7,     /* --step M */
    OPT_RANGE = 1 << 8,    /* --from M --to M */
    OPT_MEMORY = 1 << 9,   /* --memory-limit SIZE */
    OPT_METHOD = 1 << 10,  /* --method NAME (sensitivity: sobol or src; checked by the command) */
    OPT_UNTIL = 1 << 11,   /* --until EXPR (mc: a convergence target; parsed by until.c) */
    OPT_SET = 1 << 12,     /* --set key=value, repeatable (allowed wherever CONFIG is) */
    OPT_SWEEP = 1 << 13,   /* --sweep key=v1,v2,... (chute study), up to ARGS_MAX_SWEEPS */
    OPT_SHARD = 1 << 14,   /* --shard K/N */
    OPT_CHECKPOINT = 1 << 15, /* --checkpoint FILE, --resume */
    OPT_STREAM = 1 << 16,  /* --stream, --stream-block B, --subsample K (cli/cmd/stream.h) */
    OPT_CONFIG_FILE = 1 << 17, /* --config FILE (chute merge: the config named by an option) */
    OPT_FILES = 1 << 18    /* any number of positional files (args_parse_files) */
};
/* Every command also takes --help (-h) and --version (-V); OPT_QUIET brings --progress MODE and
 * --progress-interval S with it. Short options: -o (--out), -n (--samples), -j (--threads), -q (--quiet). */

#define ARGS_MAX_SETS 64
#define ARGS_MAX_SWEEPS 2

/* Exit codes. */
enum { EXIT_OK = 0, EXIT_RUN_FAILED = 1, EXIT_USAGE = 2 };

typedef struct cli_opts {
    const char *config, *out;
    int has_samples, has_seed, has_threads, has_sample, has_step, has_from, has_to, quiet;
    size_t samples, sample;
    uint64_t seed;
    int threads;
    double step, from, to;
    uint64_t memory_limit;  /* bytes; 0 = the default (limits.h) */
    const char *method, *until;  /* --method, --until as given; NULL without */
    size_t nsets, nsweeps;
    const char *sets[ARGS_MAX_SETS];     /* "key=value" as given, in order */
    const char *sweeps[ARGS_MAX_SWEEPS]; /* "key=v1,v2,..." as given */
    /* Run shard K of N (1-based K; has_shard 0: the whole run), keep finished
     * samples in a checkpoint file, continue from it. */
    int has_shard, resume;
    size_t shard_k, shard_n;
    const char *checkpoint;
    /* A streamed run (stream.h): its block size and plot subsample (0 / has_subsample 0: defaults). */
    int stream, has_subsample;
    size_t stream_block, subsample;
    const char *config_option; /* --config FILE (OPT_CONFIG_FILE) */
    int progress;              /* --progress as given (progress.h PROGRESS_*; 0 = auto) */
} cli_opts;

typedef void (*usage_fn)(FILE *f);

/*
 * Parses argv[1..] (argv[0] is the subcommand) with getopt_long: abbreviations of the long
 * names, clustered short options, `--` before positional arguments that start with '-'.
 * Returns -1 to go on, or an exit code: EXIT_OK after printing --help or --version,
 * EXIT_USAGE after printing the error. --quiet and --progress also set the progress mode
 * (progress_set_mode).
 */
int args_parse(const char *cmd, int argc, char **argv, unsigned allowed, usage_fn usage, cli_opts *o);
/* The same, for a command of many positional files (OPT_FILES): they go in order into files[]
 * (room for argc of them), their count into *nfiles. */
int args_parse_files(const char *cmd, int argc, char **argv, unsigned allowed, usage_fn usage, cli_opts *o,
                     const char **files, size_t *nfiles);
/* "chute 1.2.0 (libchute 1.2.0)": what --version prints, for every command. */
void args_print_version(FILE *f);

/* Default config, the file (if any), then the command-line overrides. -1 on error (printed). */
int args_load_config(const cli_opts *o, cli_config *cfg);
/* One "key=value" override onto cfg as --set gives it (messages "--set key=value: key: ..."). 0 or -1. */
int args_apply_set(cli_config *cfg, const char *key_value);

/* Default and range of a config key that is a library setting ("samples"), for --help texts. */
void args_key_default(const char *key, char *buf, size_t size);
void args_key_bounds(const char *key, char *buf, size_t size);

/* Output directory: --out, else the config's outputs.dir, else "chute-out". */
const char *args_out_dir(const cli_opts *o, const cli_config *cfg);

#endif
