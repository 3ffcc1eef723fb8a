/* The tool's charts, as SVG documents written to an open stream (see plot.h). */
#ifndef CLI_FIGURES_H
#define CLI_FIGURES_H
#include <stddef.h>
#include <stdio.h>
#include "config.h"
#include "results.h"

/* Landing points, mean, CEP circle about the mean, 50/95/99 % ellipses, target; equal aspect. */
void figure_scatter(FILE *f, const mc_results *r, const char *title);
/* The same with the config's drop zones drawn under the points (cfg may be NULL). */
void figure_scatter_zones(FILE *f, const mc_results *r, const cli_config *cfg, const char *title);
/*
 * The scatter as the run's map: with geo (may be NULL) a latitude/longitude grid over the
 * metres, and each zone's P(in zone) with its 95 % interval in the legend, counted on zone_r
 * (the whole run when r is a subsample; NULL: r). The ellipses' legend gives their bearings.
 */
struct geo_origin;
void figure_scatter_map(FILE *f, const mc_results *r, const cli_config *cfg, const struct geo_origin *geo,
                        const mc_results *zone_r, const char *title);
/* Running mean and std of x and y against the sample count, log x. */
void figure_convergence(FILE *f, const mc_results *r, const char *title);
/* Ground track (x-y) of payload and canopy. */
void figure_track(FILE *f, size_t n, const double *px, const double *py, const double *cx, const double *cy,
                  const char *title);
/* Altitude of payload and canopy against time. */
void figure_altitude(FILE *f, size_t n, const double *t, const double *pz, const double *cz, const char *title);

/* Several point sets in one scatter, one colour each (the paper's Fig. 15). */
void figure_multi_scatter(FILE *f, size_t ngroups, const char *const *labels, const size_t *n,
                          const double *const *x, const double *const *y, const char *title);
/* Running mean and std of x against N with a reference std (the paper's Fig. 12). */
void figure_convergence_x(FILE *f, size_t m, const size_t *counts, const double *mean_x, const double *std_x,
                          double reference_std, const char *reference_label, const char *title);

#endif
