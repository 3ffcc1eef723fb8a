/*
 * chute: the command-line front end of libchute. Dispatches to the subcommands; see
 * docs/cli.md for the manual.
 */
#include <stdio.h>
#include <string.h>
#include <chute/chute.h>
#include "args.h"
#include "commands.h"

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
          "\n"
          "  chute COMMAND --help   options of a command\n"
          "  chute --version        program and library versions\n"
          "\n"
          "Exit status: 0 success, 1 the run failed (or was interrupted), 2 bad usage or config.\n",
          f);
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        usage(stderr);
        return EXIT_USAGE;
    }
    const char *cmd = argv[1];
    if (strcmp(cmd, "--help") == 0 || strcmp(cmd, "-h") == 0 || strcmp(cmd, "help") == 0) {
        usage(stdout);
        return EXIT_OK;
    }
    if (strcmp(cmd, "--version") == 0) {
        printf("chute %s (libchute %s)\n", CHUTE_VERSION_STRING, chute_version());
        return EXIT_OK;
    }
    static const struct { const char *name; int (*fn)(int, char **); } commands[] = {
        {"mc", cmd_mc}, {"sim", cmd_sim}, {"study", cmd_study}, {"atmosphere", cmd_atmosphere}, {"wind", cmd_wind},
        {"config-keys", cmd_config_keys}, {"sensitivity", cmd_sensitivity}, {"carp", cmd_carp},
    };
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        if (strcmp(cmd, commands[i].name) == 0) return commands[i].fn(argc - 1, argv + 1);
    fprintf(stderr, "chute: unknown command '%s' (commands: mc, sim, carp, study, sensitivity, atmosphere, wind, config-keys; see chute --help)\n", cmd);
    return EXIT_USAGE;
}
