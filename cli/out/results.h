/*
 * The results of a Monte Carlo run and the statistics the tool reports on them: the
 * summary of include/chute/stats.h over the samples that landed (status ok), confidence
 * ellipses, fractions within radii of the target, and the running mean/std against N.
 */
#ifndef CLI_RESULTS_H
#define CLI_RESULTS_H
#include <stddef.h>
#include <stdint.h>
#include <chute/chute.h>
#include "config.h"
#include "geo.h"

#define RES_NELLIPSES 4

typedef struct res_ellipse { double p, semi_major_m, semi_minor_m, angle_rad; } res_ellipse;
typedef struct res_within { double radius_m, fraction, lo, hi; } res_within;
/* The distribution of a peak over the landed samples (opening.c). */
typedef struct res_opening { size_t n; double mean, p95, p99, max; } res_opening;

/* What a streamed run (stream.h) did: blocks and the subsample of its plots (summary.json's
 * "stream" object, report.h stream_json). */
typedef struct stream_info {
    size_t block;                   /* samples a block */
    size_t subsample;               /* K: the plots and geo files have samples 0 .. K-1 */
    size_t sub_landed;              /* of those, landed */
    double step_lo, step_hi;        /* the steps the finished samples used (report.c's step_stats) */
    size_t step_retried;            /* finished at less than a fixed step_s */
} stream_info;

typedef struct mc_results {
    size_t n;                       /* samples asked for (array length) */
    double *x, *y, *t, *speed, *alpha;
    int32_t *status;
    /* Step control and stages: the step each sample finally used, its stage times
     * (NaN: none or not reached) and its largest riser tension. */
    double *step, *t_drogue, *t_deploy, *t_ls, *t_full, *riser;
    /* The opening shock (1.3, chute_sim_get_peak): peak g-load and its time, peak dynamic
     * pressure, the peak riser tension's estimated error. */
    double *g_load, *t_g_load, *q_max, *riser_err;
    int extra_columns;              /* landings.csv has them (a deployment table or step_retries given) */
    /* On a terrain: the ground height and slope at each landing (landings.csv has them when
     * terrain_columns is set: terrain.hgt given). */
    double *land_z, *land_slope;
    int terrain_columns;
    /* With a geographic release: each landing's latitude and longitude as the library's
     * track integrated them (NaN where not known: a file of samples written without them). */
    double *lat, *lon;
    /* The projection of a geographic run's statistics and zones (NULL: the config's release):
     * the tangent plane of results_compute, which chute carp keeps at the first release. */
    const geo_origin *proj;
    /* Counts of the run, from the library (chute_mc_get_counts, chute_mc_get_status_count). */
    size_t nstatus;                 /* chute_sample_status_count() */
    size_t *by_status;              /* samples of each status, not_run included */
    size_t finished, ok, failed;    /* finished = ok + failed; the rest were not run */
    size_t resumed;                 /* of finished: read from a checkpoint (--resume), not run now */
    int cancelled;
    double wall_s;

    size_t nok;                     /* landed samples, in index order */
    double *okx, *oky;
    int have_stats;                 /* nok >= 2 */
    chute_stats_summary sum;
    res_ellipse ell[RES_NELLIPSES];
    size_t nwithin;
    res_within within[CFG_MAX_NUMBERS];

    size_t nconv;                   /* convergence: running statistics after conv_n[k] points */
    size_t *conv_n;
    double *conv_mean_x, *conv_mean_y, *conv_std_x, *conv_std_y;
    /* A streamed run (stream.h) has no per-sample arrays of the whole run, only
     * this; NULL otherwise. */
    const struct stream_info *stream;
    /* A streamed run's opening shock (opening.c, from its scratch file): set when have_opening. */
    int have_opening;
    res_opening opening[3];
    /* A streamed run's drop-zone counts (zone.h): landed samples inside zone i, and last inside
     * any zone, of zone_n landed (borrowed, not freed here); NULL: counted from okx, oky. */
    const size_t *zone_inside;
    size_t zone_n;
    /* A streamed run's terrain statistics (terrain_stats.h, borrowed); NULL: from the arrays. */
    const struct terrain_acc *terrain_acc;
} mc_results;

/* Bytes results_alloc takes per sample: 19 result columns, the status, the landed x, y. */
#define RESULTS_BYTES_PER_SAMPLE (21 * sizeof(double) + sizeof(int32_t))

/*
 * Arrays for n samples (check their size first: limit_check_memory). 0, or -1 (out of
 * memory, printed; or interrupted by a signal while they were filled, silent: the function
 * given to results_set_stop_check said so).
 */
int results_alloc(mc_results *r, size_t n);
/* How results_alloc learns that a signal asked the tool to stop while it fills gigabytes: the
 * command layer's interrupt_requested (cmd/interrupt.h), set once by main; NULL: never. The
 * outputs do not see the command layer, so it is handed down here. */
void results_set_stop_check(int (*requested)(void));
/*
 * Latitude and longitude of sample i's landing: the library's track when it gave them, else
 * the tangent plane g's conversion of its x, y (NaN, NaN when it has neither).
 */
void results_latlon(const mc_results *r, const geo_origin *g, size_t i, double *lat, double *lon);
/* The plane of a geographic run's statistics and zones: r->proj, else the config's release
 * (in own); NULL for a run without a geographic release. */
const geo_origin *results_projection(const mc_results *r, const cli_config *cfg, geo_origin *own);
/* Sample i's landing in that plane: its latitude/longitude mapped by g when known, else x, y. */
void results_plane_xy(const mc_results *r, const geo_origin *g, size_t i, double *x, double *y);
/* Binds the arrays to the run's result columns (zero copy). 0 or -1 (printed). */
int results_bind(mc_results *r, chute_mc *mc);
/*
 * Binds the arrays' entries from .. from+count-1 to the run's columns (a run of
 * count samples then fills them: chute_mc_run_range). 0 or -1 (printed).
 */
int results_bind_range(mc_results *r, chute_mc *mc, size_t from, size_t count);
/* The counts from the status column (runs in blocks, merged files): the library's
 * chute_mc_get_counts for a whole run, sample by sample. */
void results_count_status(mc_results *r);
/* Takes the counts of the last run from the library. 0 or -1 (printed). */
int results_count(mc_results *r, const chute_mc *mc);
/* A sample status is a failure: neither ok nor not run. */
int results_is_failure(int sample_status);
/*
 * Filters the landed samples and computes every statistic. 0, or -1 (library error, or a
 * statistic that is not finite, e.g. a target so far away that distances overflow: printed).
 */
/* The convergence arrays for m counts, freed first. 0 or -1 (printed). */
int results_alloc_convergence(mc_results *r, size_t m);
int results_compute(mc_results *r, const cli_config *cfg);
void results_free(mc_results *r);
/* An ellipse's major axis as a bearing: degrees clockwise from true north (the frame's +y), in
 * [0, 180) (an axis has two ends), from its angle counter-clockwise from east (+x), radians. */
double results_axis_bearing_deg(double angle_rad);
/* The probabilities of the confidence ellipses reported (0.5, 0.9, 0.95, 0.99). */
extern const double results_ellipse_p[RES_NELLIPSES];
/* 0, or -1 when a reported statistic of r is not finite (printed, naming it). */
int results_check_finite(const mc_results *r);

/* Sample counts at which convergence is reported: about m log-spaced values in [2, n], ending at n. */
size_t results_convergence_counts(size_t n, size_t m, size_t *counts);

#endif
