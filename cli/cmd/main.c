/*
 * chute: the command-line front end of libchute. Dispatches to the subcommands; see
 * docs/cli.md for the manual.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <chute/chute.h>
#include "args.h"
#include "commands.h"
#include "interrupt.h"
#include "mpi_env.h"
#include "results.h"
#ifdef CHUTE_WITH_MPI
#include "mpi_run.h"
#endif

static void usage(FILE *f)
{
    fputs("usage: chute COMMAND [OPTIONS]\n"
          "\n"
          "Landing point and dispersion of an unguided parachute-payload system under random gusts.\n"
          "\n"
          "commands:\n"
          "  mc [CONFIG]          Monte Carlo dispersion study (default: case P, T1, 3-D gust psi 8)\n"
          "  sim [CONFIG]         one trajectory (nominal, or Monte Carlo sample i with --sample i)\n"
          "  carp CONFIG          release point (CARP) and release window for a drop zone\n"
          "  study                the paper's Table 3 grid (T1-T3, psi 4..12) beside the paper's numbers\n"
          "  sensitivity [CONFIG] which uncertain input drives the scatter (Sobol indices, or SRC)\n"
          "  atmosphere [CONFIG]  the atmosphere table as CSV\n"
          "  wind [CONFIG]        the wind profile as CSV (mean, or sample i with --sample i)\n"
          "  config-keys          every config key: type, default, bounds, description\n"
          "  merge SHARD...       the outputs of a whole run from the shard files of `mc --shard K/N`\n"
          "  report DIR           DIR/report.html (map, landings, zones, summary) from a run's files\n"
          "\n"
          "  chute COMMAND --help   options of a command (also: man chute-COMMAND; every command takes --quiet)\n"
          "  -h, --help             this text\n"
          "  -V, --version          program and library versions (also: chute COMMAND --version)\n"
          "\n"
          "Exit status: 0 success, 1 the run failed (or was interrupted), 2 bad usage or config.\n",
          f);
}

int main(int argc, char **argv)
{
    results_set_stop_check(interrupt_requested); /* the outputs stop filling arrays on a signal */
    if (argc < 2) {
        usage(stderr);
        return EXIT_USAGE;
    }
    const char *cmd = argv[1];
    /* --help and --version, or an unambiguous prefix of them (--he, --vers), as getopt_long takes them. */
    size_t len = strlen(cmd);
    int help = strcmp(cmd, "-h") == 0 || strcmp(cmd, "help") == 0 || (len > 2 && strncmp(cmd, "--help", len) == 0);
    int version = strcmp(cmd, "-V") == 0 || (len > 2 && strncmp(cmd, "--version", len) == 0);
    if (help) {
        usage(stdout);
        return EXIT_OK;
    }
    if (version) {
        args_print_version(stdout);
        return EXIT_OK;
    }
    /* Under mpirun / srun: only `chute mc` runs over the ranks, and only when built with MPI. */
    int world = mpi_env_size();
    if (world > 1) {
#ifdef CHUTE_WITH_MPI
        if (strcmp(cmd, "mc") == 0) return mpi_main(argc - 1, argv + 1, cmd_mc);
        if (getenv("OMPI_COMM_WORLD_RANK") == NULL || strcmp(getenv("OMPI_COMM_WORLD_RANK"), "0") == 0)
            fprintf(stderr, "chute: started by an MPI launcher as one of %d processes: only `chute mc` runs over MPI "
                            "ranks; run `chute %s` without mpirun\n", world, cmd);
#else
        if (getenv("OMPI_COMM_WORLD_RANK") == NULL || strcmp(getenv("OMPI_COMM_WORLD_RANK"), "0") == 0)
            fprintf(stderr, "chute: started by an MPI launcher as one of %d processes, but this chute was built "
                            "without MPI: each process would run the whole study into the same directory. "
                            "Rebuild with libopenmpi-dev installed (cmake -DCHUTE_WITH_MPI=ON), or run it "
                            "without mpirun, or use `chute mc --shard K/N` + `chute merge` (docs/cli.md)\n",
                    world);
#endif
        return EXIT_USAGE;
    }
    static const struct { const char *name; int (*fn)(int, char **); } commands[] = {
        {"mc", cmd_mc}, {"sim", cmd_sim}, {"study", cmd_study}, {"atmosphere", cmd_atmosphere}, {"wind", cmd_wind},
        {"config-keys", cmd_config_keys}, {"sensitivity", cmd_sensitivity}, {"carp", cmd_carp},
        {"merge", cmd_merge}, {"report", cmd_report},
    };
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        if (strcmp(cmd, commands[i].name) == 0) return commands[i].fn(argc - 1, argv + 1);
    fprintf(stderr, "chute: unknown command '%s' (commands: mc, sim, carp, study, sensitivity, atmosphere, wind, "
                    "config-keys, merge, report; see chute --help)\n", cmd);
    return EXIT_USAGE;
}
