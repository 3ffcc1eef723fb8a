/*
 * The state of one `chute carp` solve, shared by the command (run_carp.c) and its outputs
 * (carp_out.c).
 */
#ifndef CLI_CARP_RUN_H
#define CLI_CARP_RUN_H
#include <stdio.h>
#include "carp.h"
#include "config.h"
#include "geo.h"
#include "results.h"

#define CARP_MAX_RUNS 100

typedef struct carp_iter {
    double release[2];   /* where that run released */
    double mean[2];      /* its mean landing */
    double se[2];        /* standard error of that mean */
    double residual_m;   /* |aim point - mean| */
} carp_iter;

typedef struct carp_solution {
    int rigid;                 /* the wind depends only on altitude: the cloud shifts rigidly */
    double heading_deg, speed_m_s, u[2];
    double aim[2];             /* the point the mean landing is put on */
    const char *aim_source;    /* "target", "zone centroid" */
    int have_zone;
    size_t zone;
    double threshold;
    size_t niter;
    carp_iter iter[CARP_MAX_RUNS];
    int converged;
    double carp_mean[2];       /* the release point putting the mean landing on aim (the last run's) */
    double drift[2];           /* mean landing - release of the last run */
    double carp[2];            /* the point reported: carp_mean, or the max-P point along the track */
    double best_offset_m;      /* carp - carp_mean along u */
    carp_curve curve;          /* P against s about carp_mean (offsets of the curve are from carp_mean) */
    double along_m;            /* (carp - aim) . u: negative = before the point abeam the aim point */
    double cross_m;            /* (carp - aim) x u: the track's offset from the aim point (right +) */
    const mc_results *cloud;   /* the last run: released at carp_mean */
    const geo_origin *geo;     /* NULL without a geographic release */
} carp_solution;

void carp_write_json(FILE *f, const carp_solution *s, const cli_config *cfg);
void carp_write_csv(FILE *f, const carp_solution *s);
void carp_write_svg(FILE *f, const carp_solution *s, const cli_config *cfg);
void carp_write_geojson(FILE *f, const carp_solution *s, const cli_config *cfg);
void carp_write_kml(FILE *f, const carp_solution *s, const cli_config *cfg);
void carp_write_text(FILE *f, const carp_solution *s, const cli_config *cfg);

#endif
