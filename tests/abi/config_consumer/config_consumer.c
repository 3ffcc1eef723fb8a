/* An installed libchute_config used as a program would: load a config, run 3 samples of its
 * Monte Carlo study, print the first landing; a bad override must come back as a message. */
#include <stdio.h>
#include <string.h>
#include <chute/config.h>

int main(int argc, char **argv)
{
    chute_config *cfg = NULL;
    char err[512];
    if (argc < 2 || chute_config_load(argv[1], &cfg, err, sizeof err) != CHUTE_OK) {
        fprintf(stderr, "load: %s\n", argc < 2 ? "usage: config_consumer CONFIG" : err);
        return 1;
    }
    chute_mc *mc = NULL;
    double x[3], y[3];
    if (chute_config_set(cfg, "samples", "3") != CHUTE_OK || chute_config_get_mc(cfg, &mc) != CHUTE_OK ||
        chute_mc_bind_column(mc, CHUTE_MC_LAND_X, x, 3, 1) != CHUTE_OK ||
        chute_mc_bind_column(mc, CHUTE_MC_LAND_Y, y, 3, 1) != CHUTE_OK || chute_mc_run(mc) != CHUTE_OK) {
        fprintf(stderr, "run: %s\n", chute_config_last_error(cfg));
        return 1;
    }
    if (chute_config_set(cfg, "samples", "0") == CHUTE_OK || !strstr(chute_config_last_error(cfg), "--set samples=0")) {
        fprintf(stderr, "a bad override was not refused with its message\n");
        return 1;
    }
    printf("config consumer: sample 0 of %s lands at x = %.17g, y = %.17g\n", argv[1], x[0], y[0]);
    chute_config_destroy(cfg);
    return 0;
}
