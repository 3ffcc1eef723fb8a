/*
 * P(landing in a drop zone) for summary.json and the printed summary: the config's zones
 * handed to the library's chute_zone_probability (even-odd rule, 95 % Wilson score interval,
 * docs/model.md Eq. 40). Failed samples are not in n, as for the other statistics.
 */
#ifndef CLI_ZONE_H
#define CLI_ZONE_H
#include <stdio.h>
#include <chute/plan.h>
#include "config.h"
#include "json.h"
#include "results.h"

#define ZONE_CONFIDENCE 0.95

/* inside of n landed, p = inside / n and its Wilson interval: the library's chute_zone_p. */
typedef chute_zone_p zone_p;

/* P(in zone i) of the n points shifted by (dx, dy) (the release moved: rigid shift). 0 or -1. */
int zone_probability(const cli_config *cfg, size_t i, size_t n, const double *x, const double *y, double dx,
                     double dy, zone_p *out);
/* P(in any zone) (several zones: their union). 0 or -1. */
int zone_probability_any(const cli_config *cfg, size_t n, const double *x, const double *y, zone_p *out);
/* P(in zone i) of a run's landings, or (i = nzones) P(in any zone): from r's counts when it
 * has them (a streamed run), else from its landed points. 0 or -1. */
int zone_of_results(const cli_config *cfg, const mc_results *r, size_t i, zone_p *out);
/* Adds the landed point (x, y) to counts[nzones + 1] (each zone, then any zone). 0 or -1. */
int zone_count_point(const cli_config *cfg, double x, double y, size_t *counts);
/* "zones": [{name, vertices, area_m2, centroid, inside, n, p, lo, hi, confidence}], and "in_any_zone". */
void zone_json(json_w *w, const mc_results *r, const cli_config *cfg);
/* "  P(in zone)    DZ: 83.2 % (95 % interval 80.1 - 85.9 %)" lines. */
void zone_text(FILE *f, const mc_results *r, const cli_config *cfg);

#endif
