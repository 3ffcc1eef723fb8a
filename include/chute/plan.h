/*
 * libchute - planning (since 1.3): drop zones and P(landing in a zone) with its Wilson
 * interval, the computed air release point (CARP) and the release window along a track,
 * runs that stop once a statistic has converged, and the statistics of a landing set too
 * large to hold in memory (streamed through a callback).
 *
 * Drop zones are caller arrays: a chute_zone names a polygon's vertices (local metres, x
 * east, y north, any orientation, concave allowed, even-odd rule) and owns nothing. The
 * handle-free functions return CHUTE_E_INVALID_ARG with no message for a bad argument, as
 * the chute_stats_* do; the chute_until handle keeps a message naming the parameter and value.
 * Nothing here prints.
 */
#ifndef CHUTE_PLAN_H
#define CHUTE_PLAN_H
#include "common.h"
#include "mc.h"
#include "stats.h"
#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------------------------------ */
/* Drop zones and P(in zone)                                                             */

/** A drop zone: n >= 3 vertices at (x[i], y[i]), m. The arrays stay the caller's. */
typedef struct chute_zone {
    size_t n;
    const double *x;
    const double *y;
} chute_zone;

/** The zone argument that means "in any of the zones" (their union). */
#define CHUTE_ZONE_ANY ((size_t)-1)

/**
 * P(in zone): inside of n points, p = inside / n, and its Wilson score interval [lo, hi] at
 * the confidence asked (docs/model.md, Eq. 40). With n = 0, p, lo and hi are NaN. This
 * struct never grows (it is used in arrays).
 */
typedef struct chute_zone_p {
    size_t inside;
    size_t n;
    double p, lo, hi;
} chute_zone_p;

/** *out from a count: inside <= n, confidence in (0, 1). */
CHUTE_API int chute_zone_p_from_count(size_t inside, size_t n, double confidence, chute_zone_p *out);
/**
 * P(in zone `zone`) of the n points (x_i + dx, y_i + dy) (a cloud moved rigidly, e.g. a
 * release moved along the track), or with zone = CHUTE_ZONE_ANY P(in any of the nzones).
 * n may be 0. CHUTE_E_INVALID_ARG for a non-finite point or vertex, a zone index out of
 * range or a zone with fewer than 3 vertices.
 */
CHUTE_API int chute_zone_probability(const chute_zone *zones, size_t nzones, size_t zone, size_t n, const double *x,
                                     const double *y, double dx, double dy, double confidence, chute_zone_p *out);
/**
 * Adds the point (x, y) to counts[0 .. nzones]: counts[i] += inside zone i, then
 * counts[nzones] += inside any. For counting a landing set as it streams past.
 */
CHUTE_API int chute_zone_count_point(const chute_zone *zones, size_t nzones, double x, double y, size_t *counts);
/**
 * P(in zone) of a finished Monte Carlo run's landings: the samples 0 .. samples-1 whose
 * bound status is CHUTE_SAMPLE_OK, at the bound CHUTE_MC_LAND_X and CHUTE_MC_LAND_Y columns
 * (failed samples are not in n). CHUTE_E_STATE when those columns or the status are not
 * bound for every sample. Writes nothing into mc.
 */
CHUTE_API int chute_mc_zone_probability(const chute_mc *mc, const chute_zone *zones, size_t nzones, size_t zone,
                                        double confidence, chute_zone_p *out);

/* ------------------------------------------------------------------------------------ */
/* CARP and the release window                                                           */

/** Unit vector (east, north) of the track heading_deg (true, clockwise from north). */
CHUTE_API int chute_carp_track(double heading_deg, double u[2]);
/**
 * One step of the CARP fixed point (docs/model.md, Eq. 41): a run released at `release`
 * whose mean landing is `mean` gives next = release + (aim - mean). With a wind that
 * depends only on altitude the landings move rigidly with the release, so one step is the
 * CARP; with a 3-D field it is iterated until |aim - mean| is small.
 */
CHUTE_API int chute_carp_next_release(const double release[2], const double mean[2], const double aim[2],
                                      double next[2]);
/**
 * One Monte Carlo run of a CARP solve released at `release` (run 0, 1, ...): its mean landing
 * into mean. 0 on success; anything else stops the solve (CHUTE_E_CALLBACK).
 */
typedef int (*chute_carp_run_fn)(void *user, size_t run, const double release[2], double mean[2]);
/**
 * The CARP by the fixed point of Eq. 41: run 0 released at `release`, each next one moved by
 * the miss of the last one's mean landing (chute_carp_next_release), until the mean lands
 * within tolerance_m of aim, or, with rigid (a wind that depends only on altitude: the cloud
 * moves rigidly with the release), after the second run (the check), or after max_runs
 * (>= 1). *runs: the runs made; *converged: the last one's miss <= tolerance_m; carp: the
 * last run's release, or when not converged the next step from it (the best estimate).
 * Any of runs and converged may be NULL.
 */
CHUTE_API int chute_carp_solve(chute_carp_run_fn run, void *user, const double release[2], const double aim[2],
                               int rigid, double tolerance_m, size_t max_runs, size_t *runs, int *converged,
                               double carp[2]);
/** Grid points of a window search: 2 floor(half_length_m / step_m) + 1 (1 .. 1e6 each side). */
CHUTE_API int chute_carp_grid_points(double half_length_m, double step_m, size_t *npoints);

/** The release window found by chute_carp_window (indices into the caller's arrays). Extensible like chute_stats_summary. */
typedef struct chute_carp_window {
    size_t struct_size;  /**< set by the caller: sizeof(chute_carp_window) */
    size_t npoints;      /**< grid points written */
    size_t best;         /**< the highest P (the middle of its plateau; the centre when it is on it) */
    int have_window;     /**< P at best reaches the threshold */
    size_t lo, hi;       /**< the window: grid points lo .. hi all >= threshold, around best */
    int clipped;         /**< the window reaches an end of the grid */
} chute_carp_window;
#define CHUTE_CARP_WINDOW_INIT {sizeof(chute_carp_window), 0, 0, 0, 0, 0, 0}

/**
 * The release window (Eq. 42) from one landing cloud (x, y) released at the grid's centre:
 * released at centre + s u the cloud is the same one moved by s u (exact when nothing in
 * the model depends on the horizontal position), so offset_m[j] = s_j (a symmetric grid
 * of step_m, 0 on it) and p[j] = P(in zone | released at s_j). capacity: the length of
 * offset_m and p (chute_carp_grid_points; CHUTE_E_BUFFER if smaller). threshold: the P
 * the window needs; confidence: of the intervals.
 */
CHUTE_API int chute_carp_window_compute(const chute_zone *zone, size_t n, const double *x, const double *y,
                                        const double u[2], double half_length_m, double step_m, double threshold,
                                        double confidence, size_t capacity, double *offset_m, chute_zone_p *p,
                                        chute_carp_window *out);

/* ------------------------------------------------------------------------------------ */
/* Runs that stop on convergence                                                         */

/** The statistics a chute_until criterion can bring below a standard error. */
typedef enum chute_until_statistic {
    CHUTE_UNTIL_MEAN = 0,    /**< mean landing, the axis with the larger se: s / sqrt(n) */
    CHUTE_UNTIL_MEAN_X,
    CHUTE_UNTIL_MEAN_Y,
    CHUTE_UNTIL_STD,         /**< standard deviation, the axis with the larger se: s / sqrt(2 (n - 1)) */
    CHUTE_UNTIL_STD_X,
    CHUTE_UNTIL_STD_Y,
    CHUTE_UNTIL_CEP,         /**< CEP about the mean: the summary's se_cep_mean */
    CHUTE_UNTIL_CEP_TARGET,  /**< CEP about the target point */
    CHUTE_UNTIL_P_ZONE,      /**< P(in zone): binomial sqrt(p (1 - p) / n), none while p is 0 or 1 */
    CHUTE_UNTIL_P_ANY        /**< P(in any zone) */
} chute_until_statistic;

CHUTE_API int chute_until_statistic_count(void);
/** "mean", "mean_x", ..., "p_any"; NULL out of range. */
CHUTE_API const char *chute_until_statistic_name(int statistic);
CHUTE_API int chute_until_statistic_find(const char *name, int *statistic);

/**
 * A stop-on-convergence criterion "se(STAT) < target" and the outcome of its last run.
 * Defaults: se(cep) < 1, strict, target point (0, 0), no zones, first block 100 samples.
 */
typedef struct chute_until chute_until;
CHUTE_API int chute_until_create(chute_until **out, char *errbuf, size_t errbuf_size);
CHUTE_API void chute_until_destroy(chute_until *u);
CHUTE_API const char *chute_until_last_error(const chute_until *u);
/** The criterion: statistic, target > 0 (finite), inclusive (<=) or not (<). */
CHUTE_API int chute_until_set_criterion(chute_until *u, int statistic, double target, int inclusive);
CHUTE_API int chute_until_get_criterion(const chute_until *u, int *statistic, double *target, int *inclusive);
/**
 * The criterion from text: "se(STAT) < VALUE [m]" (or "<="), STAT a statistic name,
 * p_zone[NAME] naming a zone (chute_until_get_zone_name gives NAME back; the caller binds
 * it with chute_until_set_zones). CHUTE_E_PARSE with the reason in the message.
 */
CHUTE_API int chute_until_parse(chute_until *u, const char *text);
/** The NAME of p_zone[NAME] in the text parsed last ("" if none). CHUTE_E_BUFFER if it does not fit. */
CHUTE_API int chute_until_get_zone_name(const chute_until *u, char *buf, size_t size);
/** "se(cep) < 0.3 m": the criterion as text (CHUTE_E_BUFFER if it does not fit). */
CHUTE_API int chute_until_describe(const chute_until *u, char *buf, size_t size);
/** The point cep_target is about, m. */
CHUTE_API int chute_until_set_target_point(chute_until *u, double x_m, double y_m);
CHUTE_API int chute_until_get_target_point(const chute_until *u, double *x_m, double *y_m);
/** The zones of p_zone / p_any (copied) and the one p_zone means (an index, or CHUTE_ZONE_ANY). */
CHUTE_API int chute_until_set_zones(chute_until *u, const chute_zone *zones, size_t nzones, size_t zone);
CHUTE_API int chute_until_get_zone(const chute_until *u, size_t *nzones, size_t *zone);
/** Samples of the first block (1 .. 1e9); the next blocks are a tenth of those run so far when more. */
CHUTE_API int chute_until_set_first_block(chute_until *u, size_t samples);
CHUTE_API int chute_until_get_first_block(const chute_until *u, size_t *samples);

/**
 * Runs mc's samples (chute_mc_set_samples: the cap) in blocks of chute_mc_run_range until
 * the criterion is met after a block, or the cap. Needs CHUTE_MC_LAND_X, CHUTE_MC_LAND_Y
 * and the status bound for the whole cap (CHUTE_E_STATE otherwise); the other bound
 * columns are filled too. Sample i depends only on (seed, i), so the run is the fixed run
 * of its final N to the bit: at the end mc's samples are N and its counts those of the N.
 * The progress callback sees the whole cap. Returns the run's status (CHUTE_E_CANCELLED:
 * stopped by chute_mc_cancel, the samples run so far kept). One run at a time per handle,
 * for the whole call (between blocks too): a chute_mc_run, _run_range or _run_until of mc
 * while it lasts returns CHUTE_E_STATE, as does this call while another run of mc lasts.
 */
CHUTE_API int chute_mc_run_until(chute_mc *mc, chute_until *u);
/**
 * The outcome of the last chute_mc_run_until: met, the final N, the statistic and its se
 * at N (NaN with fewer than 2 landings, or for P at 0 or 1). Any output may be NULL.
 */
CHUTE_API int chute_until_get_outcome(const chute_until *u, int *met, size_t *samples, double *value, double *se);
/** The check before the last: its N (0 if none) and se; and the blocks run. */
CHUTE_API int chute_until_get_previous(const chute_until *u, size_t *samples, double *se, size_t *blocks);

/* ------------------------------------------------------------------------------------ */
/* Statistics of a streamed landing set                                                  */

/**
 * Reads points first .. first + count - 1 of the set into xy (x0, y0, x1, y1, ...); 0 on
 * success. Called in passes from 0 upwards, each pass in index order.
 */
typedef int (*chute_stats_read_fn)(void *user, size_t first, size_t count, double *xy);

/**
 * chute_stats_summarize of n >= 2 points read through `read` (memory flat in n: 4 MB of
 * histograms, the points read 7 times), equal to it to the bit: the same arithmetic in the
 * same order, the CEPs' order statistics found exactly by radix selection. Also, when
 * asked: fraction[k], lo[k], hi[k] of chute_stats_fraction_in_circle about the target with
 * radius radii[k] (k < nradii; any of the three may be NULL), and the convergence history of chute_stats_convergence at counts[0 .. nconv-1]
 * (any of mean_x .. std_y may be NULL). CHUTE_E_CALLBACK when read fails;
 * CHUTE_E_INVALID_ARG for a non-finite point or a mean or covariance beyond the double range
 * (chute_stats_summarize rescales those; a streamed set does not).
 */
CHUTE_API int chute_stats_summarize_stream(size_t n, chute_stats_read_fn read, void *user, const double target[2],
                                           size_t nradii, const double *radii, double *fraction, double *lo, double *hi, size_t nconv,
                                           const size_t *counts, double *mean_x, double *mean_y, double *std_x,
                                           double *std_y, chute_stats_summary *out);

#ifdef __cplusplus
}
#endif
#endif
