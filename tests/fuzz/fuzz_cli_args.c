/*
 * The chute tool's command-line parser (cli/cmd/args.c): the input is the argument list, NUL
 * separated; the first byte picks the subcommand and so the options it allows. A parse that
 * goes on is followed by the overrides of the default config (args_load_config, with no
 * config file: the fuzzer does not name files to read) and the output directory rule.
 */
#include <stdlib.h>
#include <string.h>
#include "args.h"
#include "config.h"
#include "fuzz_util.h"
#include "until.h"

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc, (void)argv;
    fuzz_quiet_stderr();
    return 0;
}

static void usage(FILE *f) { fputs("usage: chute fuzz [OPTIONS]\n", f); }

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 1) return 0;
    static const struct { const char *name; unsigned allowed; } cmds[] = {
        {"mc", OPT_CONFIG | OPT_OUT | OPT_SAMPLES | OPT_SEED | OPT_THREADS | OPT_QUIET | OPT_MEMORY | OPT_UNTIL |
                   OPT_SHARD | OPT_CHECKPOINT | OPT_STREAM},
        {"sim", OPT_CONFIG | OPT_OUT | OPT_SAMPLE | OPT_QUIET},
        {"study", OPT_OUT | OPT_SAMPLES | OPT_SEED | OPT_THREADS | OPT_QUIET},
        {"atmosphere", OPT_CONFIG | OPT_STEP | OPT_RANGE},
        {"wind", OPT_CONFIG | OPT_STEP | OPT_RANGE | OPT_SAMPLE},
        {"all", ~0u}, /* every option, new ones included */
    };
    const size_t k = data[0] % (sizeof cmds / sizeof cmds[0]);
    char *argv[66];
    argv[0] = (char *)cmds[k].name;
    int argc = 1 + fuzz_split_args(data + 1, size - 1, argv + 1, 64);
    argv[argc] = NULL;
    cli_opts o;
    memset(&o, 0, sizeof o);
    int rc = args_parse(cmds[k].name, argc, argv, cmds[k].allowed, usage, &o);
    if (rc != -1) return 0;
    if (o.until) { /* the --until expression's own parser (until.c) */
        until_target t;
        char err[256];
        (void)until_parse(o.until, &t, err, sizeof err);
    }
    o.config = NULL;
    cli_config cfg;
    /* As the commands do: the config is freed whether or not it loaded (a refused --set). */
    if (args_load_config(&o, &cfg) == 0) {
        const char *out = args_out_dir(&o, &cfg);
        if (!out || !*out) abort();
    }
    config_free(&cfg);
    return 0;
}
