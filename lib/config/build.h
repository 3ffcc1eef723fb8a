/*
 * From a resolved configuration to library handles: the base simulation (system,
 * atmosphere, mean wind, initial state), the wind sampler (mean wind + gust model) and,
 * when asked, the Monte Carlo run. Every library error is reported with the config key
 * that fed the failing setter. The numerical settings (solver, max stretch, max steps,
 * gravity) are the simulation's; the Monte Carlo run copies them from it.
 */
#ifndef CLI_BUILD_H
#define CLI_BUILD_H
#include <chute/chute.h>
#include "config.h"

typedef struct cli_model {
    chute_sim *sim;     /* base simulation: mean wind only, initial state set */
    chute_wind *wind;   /* wind sampler: mean wind + gusts */
    chute_mc *mc;       /* Monte Carlo run (NULL unless asked for) */
    void *grib_field;   /* a GRIB2 3-D wind field the winds point to (profile.grib_3d), or NULL */
} cli_model;

/* Builds the handles. 0, or -1 after printing a message naming the key (a config error). */
int build_model(const cli_config *cfg, int with_mc, cli_model *out);
void model_free(cli_model *m);

#endif
