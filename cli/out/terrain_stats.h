/*
 * Terrain statistics of a Monte Carlo run on a DEM, for summary.json and the printed
 * summary: the landed samples' ground height (mean, standard deviation, least, greatest) and
 * slope (mean, greatest), over all of them and inside each drop zone. Accumulated sample by
 * sample in index order (Welford's update), so a streamed run, which sees its samples in
 * blocks, gives the in-memory run's figures to the bit. terrain_stats.c.
 */
#ifndef CLI_TERRAIN_STATS_H
#define CLI_TERRAIN_STATS_H
#include <stdio.h>
#include "config.h"
#include "json.h"
#include "results.h"

typedef struct terrain_acc {
    size_t n;
    double mean, m2, min, max; /* ground height at the landing, m: Welford's running mean and sum of squares */
    double slope_sum, slope_max; /* ground slope at the landing, degrees */
} terrain_acc;

/* Accumulators for all landings and each of the config's zones (1 + nzones), zeroed. NULL: out of memory. */
terrain_acc *terrain_acc_new(const cli_config *cfg);
/* Adds a landed sample at (x, y) with ground height z and slope to accs (all, then the zones it is in). 0 or -1. */
int terrain_acc_add(const cli_config *cfg, terrain_acc *accs, double x, double y, double z, double slope);
/* "terrain": {...} when the run has the terrain columns (nothing otherwise). */
void terrain_stats_json(json_w *w, const mc_results *r, const cli_config *cfg);
/* "  terrain       ..." lines of the printed summary. */
void terrain_stats_text(FILE *f, const mc_results *r, const cli_config *cfg);
#endif
