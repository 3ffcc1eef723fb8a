/*
 * libchute - the Monte Carlo driver (paper Section 2, Eqs. 26-27): one random wind
 * profile (and other uncertain inputs) per sample, many samples, a landing-site
 * distribution.
 *
 * Sample i draws every random input from the counter-based generator keyed by
 * (master seed, i) only, so results are bit-identical whatever the thread count,
 * scheduling or sample range, and any sample can be re-run alone. Memory does not grow
 * with the sample count beyond the caller's result arrays.
 *
 * Results go straight into caller arrays bound per column before a run (zero copy): the
 * double columns of chute_mc_column and the int32 status column. A column nobody bound is
 * not stored. New columns are added at the end of chute_mc_column.
 */
#ifndef CHUTE_MC_H
#define CHUTE_MC_H
#include "sim.h"
#ifdef __cplusplus
extern "C" {
#endif

typedef struct chute_mc chute_mc;

/** Per-sample status (values of the status column). New statuses are added at the end. */
typedef enum chute_sample_status {
    CHUTE_SAMPLE_OK = 0,
    CHUTE_SAMPLE_DIVERGED = 1,
    CHUTE_SAMPLE_SOLVER_FAILED = 2,
    CHUTE_SAMPLE_TIME_LIMIT = 3,
    CHUTE_SAMPLE_NOT_RUN = 4,        /**< not run: the run was cancelled first */
    CHUTE_SAMPLE_INVALID_INPUT = 5,  /**< a drawn input is outside the model's domain (e.g. a normal
                                          payload mass <= 0); not run, counted as failed */
    CHUTE_SAMPLE_CALLBACK_FAILED = 6, /**< the wind field or the per-sample wind hook failed */
    CHUTE_SAMPLE_OFF_TERRAIN = 7     /**< 1.3: the payload came down outside the terrain's tiles, rasters or
                                          grid (below its highest sample, where its landing is unknown);
                                          counted as failed, the run goes on */
} chute_sample_status;
/** Number of sample statuses of this library. */
CHUTE_API int chute_sample_status_count(void);
/** "ok", "diverged", "solver_failed", "time_limit", "not_run", "invalid_input", "callback_failed",
 *  "off_terrain" (1.3); NULL otherwise. */
CHUTE_API const char *chute_sample_status_name(int sample_status);
CHUTE_API int chute_sample_status_find(const char *name, int *sample_status);

/** Uncertain inputs besides the gusts. Offsets are added to the base value; the rest replace it. */
typedef enum chute_mc_input {
    CHUTE_INPUT_PAYLOAD_MASS = 0,   /**< payload mass, kg (value) */
    CHUTE_INPUT_CT_SCALE,           /**< factor on the canopy C_T (value) */
    CHUTE_INPUT_CN_SCALE,           /**< factor on the canopy C_N (value) */
    CHUTE_INPUT_RELEASE_X,          /**< release position offset east, m (added to both bodies) */
    CHUTE_INPUT_RELEASE_Y,          /**< release position offset north, m */
    CHUTE_INPUT_RELEASE_Z,          /**< release position offset up, m */
    CHUTE_INPUT_RELEASE_VX,         /**< release velocity offset east, m/s */
    CHUTE_INPUT_RELEASE_VY,         /**< release velocity offset north, m/s */
    CHUTE_INPUT_RELEASE_VZ,         /**< release velocity offset up, m/s */
    CHUTE_INPUT_TILT_X_DEG,         /**< canopy tilt about +x through its riser attach, degrees */
    CHUTE_INPUT_TILT_Y_DEG,         /**< canopy tilt about +y through its riser attach, degrees */
    CHUTE_INPUT_WIND_SCALE,         /**< factor on the mean wind (value) */
    CHUTE_INPUT_WIND_DIRECTION_OFFSET_DEG, /**< mean wind turned clockwise, degrees (value; chute_wind_set_mean_direction_offset) */
    CHUTE_INPUT_WIND_SPEED_FACTOR,  /**< factor on the horizontal mean wind speed (value; chute_wind_set_mean_speed_factor) */
    CHUTE_INPUT_DRAG_AREA_SCALE,    /**< 1.3: factor on the canopy's drag area C_D S, i.e. on both C_T and C_N (value, base 1) */
    CHUTE_INPUT_TURBULENCE_FACTOR,  /**< 1.3: factor on the turbulence intensities (value; chute_wind_set_turbulence_factor) */
    CHUTE_INPUT_WIND_VERTICAL       /**< 1.3: vertical wind added to the mean, m/s up (value, base 0; chute_wind_set_mean_vertical_offset) */
} chute_mc_input;
/** Number of uncertain inputs of this library. */
CHUTE_API int chute_mc_input_count(void);
/** "payload_mass_kg", "ct_scale", ..., "tilt_y_deg", "wind_scale", "wind_direction_offset_deg",
 *  "wind_speed_factor", "drag_area_scale", "turbulence_factor", "wind_vertical_m_s"; NULL for an invalid index. */
CHUTE_API const char *chute_mc_input_name(int input);
CHUTE_API int chute_mc_input_find(const char *name, int *input);

typedef enum chute_distribution {
    CHUTE_DIST_NONE = 0,     /**< input not varied */
    CHUTE_DIST_NORMAL = 1,   /**< a = mean, b = standard deviation >= 0 */
    CHUTE_DIST_UNIFORM = 2   /**< on [a, b), a <= b */
} chute_distribution;

/** Per-sample result columns (doubles; NaN where the sample did not land). */
typedef enum chute_mc_column {
    CHUTE_MC_LAND_X = 0,       /**< landing x (east), m */
    CHUTE_MC_LAND_Y,           /**< landing y (north), m */
    CHUTE_MC_LAND_TIME,        /**< landing time, s */
    CHUTE_MC_IMPACT_SPEED,     /**< payload speed at landing, m/s */
    CHUTE_MC_MAX_ALPHA,        /**< largest canopy angle of attack, degrees */
    CHUTE_MC_STEP,             /**< 1.1: the step the sample was finally run with, s (also when it failed) */
    CHUTE_MC_T_DROGUE,         /**< 1.1: time the drogue stage fired, s (NaN: none, or not reached) */
    CHUTE_MC_T_DEPLOY,         /**< 1.1: deployment: the deploy stage, else the line stretch, s */
    CHUTE_MC_T_LINE_STRETCH,   /**< 1.1: line stretch, s */
    CHUTE_MC_T_FULL_OPEN,      /**< 1.1: the canopy reached its full area, s */
    CHUTE_MC_MAX_RISER_TENSION, /**< 1.1: largest riser tension, N (also when it failed; 1.3: an opening
                                     under step auto located, chute_sim_get_peak) */
    CHUTE_MC_MAX_G_LOAD,        /**< 1.3: the payload's peak g-load (chute_sim_get_peak), g */
    CHUTE_MC_T_MAX_G_LOAD,      /**< 1.3: its time, s */
    CHUTE_MC_MAX_DYNAMIC_PRESSURE, /**< 1.3: the peak dynamic pressure at the payload, Pa */
    CHUTE_MC_MAX_RISER_TENSION_ERROR, /**< 1.3: the peak riser tension's estimated error, N */
    CHUTE_MC_LAND_Z,           /**< 1.3: ground height at the landing, m (the terrain's, else the ground altitude) */
    CHUTE_MC_LAND_SLOPE,       /**< 1.3: terrain slope at the landing, degrees from level (0 without a terrain) */
    CHUTE_MC_LAND_LAT,         /**< 1.3: landing latitude, deg (NaN without a geographic origin: chute/geodesy.h) */
    CHUTE_MC_LAND_LON          /**< 1.3: landing longitude, deg in [-180, 180] (likewise) */
} chute_mc_column;
/** Number of result columns of this library. */
CHUTE_API int chute_mc_column_count(void);
/** "x_m", "y_m", "t_land_s", "impact_speed_m_s", "max_alpha_deg", "step_s", "t_drogue_s",
 *  "t_deploy_s", "t_line_stretch_s", "t_full_open_s", "max_riser_tension_N", (1.3) "max_g_load",
 *  "t_max_g_load_s", "max_dynamic_pressure_Pa", "max_riser_tension_error_N", "land_z_m",
 *  "land_slope_deg", "land_lat_deg", "land_lon_deg"; NULL for an invalid index. */
CHUTE_API const char *chute_mc_column_name(int column);
CHUTE_API int chute_mc_column_find(const char *name, int *column);

/**
 * Progress callback, called on the thread that called chute_mc_run, at most every
 * progress interval and once at the end. Return non-zero to cancel the run. It must not
 * change the run's settings (the workers read them); it may call chute_mc_cancel.
 */
typedef int (*chute_mc_progress_fn)(void *user, size_t done, size_t total);

/**
 * Per-sample wind hook: called for every sample on the thread that runs it (a worker, or the
 * calling thread in a run of one thread), after
 * the sample's gusts are drawn and before it starts, with that sample's own wind (which it
 * may change, e.g. chute_wind_set_mean_field to the sample's forecast member). Non-zero
 * makes the sample CHUTE_SAMPLE_CALLBACK_FAILED. Thread contract: it is called from several
 * threads at once, each with a different wind; it must be a function of (user, sample) only
 * for the results to stay reproducible.
 */
typedef int (*chute_mc_wind_hook_fn)(void *user, size_t sample, chute_wind *wind);

/**
 * New run on copies of a base simulation (system, atmosphere, settings and initial state;
 * its wind, if any, is replaced) and a wind sampler (mean wind + gust model; NULL = calm).
 * Defaults and bounds are those of the "mc.*" and "sim.*" settings (chute_param_get_info).
 * With gusts, a base whose highest body starts above the top of the gust zones is refused
 * (CHUTE_E_INVALID_ARG, the message says which z_top_m covers it): zone 0 would otherwise
 * hold at every height above them (since 1.1).
 * The samples start from the base's release state: the state as last set (the body and
 * confluence setters, chute_sim_set_level_release, chute_sim_set_time), even when the base
 * has been stepped or run since (since 1.3; before, every sample started from the base's
 * current state, e.g. on the ground after a run). The base itself is not changed.
 */
CHUTE_API int chute_mc_create(const chute_sim *base, const chute_wind *wind, chute_mc **out,
                              char *errbuf, size_t errbuf_size);
CHUTE_API void chute_mc_destroy(chute_mc *mc);
CHUTE_API const char *chute_mc_last_error(const chute_mc *mc);

CHUTE_API int chute_mc_set_samples(chute_mc *mc, size_t samples);
CHUTE_API int chute_mc_get_samples(const chute_mc *mc, size_t *samples);
CHUTE_API int chute_mc_set_seed(chute_mc *mc, uint64_t seed);
CHUTE_API int chute_mc_get_seed(const chute_mc *mc, uint64_t *seed);
/** Worker threads, >= 1; 0 = the number of online processors. A run of one thread starts
 *  none: the calling thread runs its samples, so every callback of it (wind field, terrain,
 *  wind hook, progress) runs there (docs/api.md, Threads); the results are the same bits. */
CHUTE_API int chute_mc_set_threads(chute_mc *mc, int threads);
/** The setting as given (0 = online processors). */
CHUTE_API int chute_mc_get_threads(const chute_mc *mc, int *threads);
/** Threads a run will use: the setting, or the online processors for 0 (a run of 1 uses the
 *  calling thread and starts none). */
CHUTE_API int chute_mc_get_effective_threads(const chute_mc *mc, int *threads);
CHUTE_API int chute_mc_set_step(chute_mc *mc, double dt_s);
CHUTE_API int chute_mc_get_step(const chute_mc *mc, double *dt_s);
CHUTE_API int chute_mc_set_time_limit(chute_mc *mc, double t_max_s);
CHUTE_API int chute_mc_get_time_limit(const chute_mc *mc, double *t_max_s);
CHUTE_API int chute_mc_set_progress(chute_mc *mc, chute_mc_progress_fn fn, void *user, double min_interval_s);
/** Per-sample wind hook (fn NULL removes it). */
CHUTE_API int chute_mc_set_wind_hook(chute_mc *mc, chute_mc_wind_hook_fn fn, void *user);
/** Sets how one input varies (CHUTE_DIST_NONE clears it). Parameters must be finite. */
CHUTE_API int chute_mc_set_input(chute_mc *mc, int input, int distribution, double a, double b);
CHUTE_API int chute_mc_get_input(const chute_mc *mc, int input, int *distribution, double *a, double *b);
/**
 * Values of the inputs for sample i (base values where not varied), in chute_mc_input
 * order: the first min(capacity, chute_mc_input_count()) go into values; *count (may be
 * NULL) gets chute_mc_input_count().
 */
CHUTE_API int chute_mc_sample_inputs(const chute_mc *mc, size_t sample, double *values, size_t capacity,
                                     size_t *count);

/**
 * Binds a caller array to a result column: the result of the run's k-th sample goes to
 * buffer[k * stride] (stride >= 1; k counts from the range's first sample). capacity is the
 * number of samples the array holds (a run needing more fails with CHUTE_E_BUFFER). buffer
 * NULL unbinds. Bindings stay until changed; the arrays must live until the run returns.
 */
CHUTE_API int chute_mc_bind_column(chute_mc *mc, int column, double *buffer, size_t capacity, size_t stride);
/** The same for the status column (chute_sample_status values). */
CHUTE_API int chute_mc_bind_status(chute_mc *mc, int32_t *buffer, size_t capacity, size_t stride);

/**
 * Runs samples 0 .. samples-1 into the bound columns. Every bound entry of the range is
 * written: NaN and CHUTE_SAMPLE_NOT_RUN for samples not run. Returns CHUTE_OK when all
 * samples ran (some may have failed: see their status), CHUTE_E_CANCELLED when cancelled
 * (finished samples are kept).
 *
 * One run at a time per handle (since 1.3): chute_mc_run or chute_mc_run_range while a run
 * of this handle is in progress on another thread returns CHUTE_E_STATE at once and touches
 * nothing (no binding, no count, no message: the run in progress owns them; while it lasts
 * chute_mc_last_error says "a run of this handle is in progress"). One atomic
 * compare-and-swap decides, so two threads racing for an idle handle get one run and one
 * refusal. Only the run entry is guarded: the settings, the bindings and chute_mc_destroy
 * must still not be called during a run (docs/api.md, Threads); chute_mc_cancel may.
 */
CHUTE_API int chute_mc_run(chute_mc *mc);
/**
 * Runs samples first .. first+count-1 (count >= 1) into the bound columns, sample first+k at
 * index k: the same numbers as a whole run gives for those samples, to the bit.
 */
CHUTE_API int chute_mc_run_range(chute_mc *mc, size_t first, size_t count);
/**
 * Asks a running chute_mc_run to stop (samples in flight stop too, and are NOT_RUN); safe to
 * call from any thread or a signal handler. A request made while no run is in progress
 * stops the next run at its start. Each run clears the request when it returns.
 */
CHUTE_API void chute_mc_cancel(chute_mc *mc);
/**
 * Counts of the last run (any may be NULL): finished, ok, failed; finished = ok + failed,
 * the NOT_RUN samples are the rest.
 */
CHUTE_API int chute_mc_get_counts(const chute_mc *mc, size_t *finished, size_t *ok, size_t *failed);
/** Samples of the last run with a given sample status (every status, NOT_RUN included). */
CHUTE_API int chute_mc_get_status_count(const chute_mc *mc, int sample_status, size_t *count);

/**
 * Sample i as a ready-to-run simulation (wind drawn and hooked, inputs applied, initial
 * state set): chute_sim_run_to_landing(sim, step, time limit) lands where the run said, to
 * the bit. The caller destroys it. Any index is valid, also beyond the sample count.
 */
CHUTE_API int chute_mc_sample_sim(const chute_mc *mc, size_t sample, chute_sim **out, char *errbuf,
                                  size_t errbuf_size);
/**
 * Runs sample i alone. row gets the first min(capacity, chute_mc_column_count()) result
 * columns, *status (may be NULL) its chute_sample_status; errbuf why a sample failed. A
 * query on a const handle: several threads may run samples of one handle at once.
 */
CHUTE_API int chute_mc_run_sample(const chute_mc *mc, size_t sample, double *row, size_t capacity, int32_t *status,
                                  char *errbuf, size_t errbuf_size);

/**
 * 1.1, step control (sim.h). on: each sample takes the auto step of its own system
 * (chute_sim_get_auto_step: its payload mass may differ) with the cut of high-tension steps,
 * instead of the fixed step of chute_mc_set_step. Default off.
 */
CHUTE_API int chute_mc_set_auto_step(chute_mc *mc, int on);
CHUTE_API int chute_mc_get_auto_step(const chute_mc *mc, int *on);
/**
 * 1.1: a sample that diverges (diverged, solver_failed) is run again from its start with
 * half the step, up to retries times (0 .. 30; default 0, as in 1.0). Only a sample that
 * still fails counts as failed; CHUTE_MC_STEP reports the step each sample finally used,
 * and chute_mc_sample_sim's simulation lands where the run said when run with
 * chute_sim_run_to_landing_retry(sim, CHUTE_STEP_AUTO or the step, time limit, retries).
 */
CHUTE_API int chute_mc_set_retries(chute_mc *mc, int retries);
CHUTE_API int chute_mc_get_retries(const chute_mc *mc, int *retries);

/**
 * 1.2, per-group seeds (pick-freeze sensitivity, sensitivity.h). Input k of every sample is
 * drawn from its own seed instead of the run's (chute_mc_set_seed): sample i then has the
 * value of input k that sample i of a run with that seed has, and everything else of the
 * run's seed. The wind group (gust zones, wind perturbation, ensemble member) likewise with
 * chute_mc_set_wind_seed; the per-sample wind hook is the caller's and follows no seed. Unset
 * (the default, and after a clear), a group follows the run's seed, so runs are what they were
 * before 1.2, to the bit. chute_mc_clear_input_seed(mc, -1) clears every input.
 * chute_mc_get_input_seed: *own (may be NULL) whether it has its own seed, *seed (may be NULL)
 * the seed it is drawn from (the run's when not own).
 */
CHUTE_API int chute_mc_set_input_seed(chute_mc *mc, int input, uint64_t seed);
CHUTE_API int chute_mc_clear_input_seed(chute_mc *mc, int input);
CHUTE_API int chute_mc_get_input_seed(const chute_mc *mc, int input, int *own, uint64_t *seed);
CHUTE_API int chute_mc_set_wind_seed(chute_mc *mc, uint64_t seed);
CHUTE_API int chute_mc_clear_wind_seed(chute_mc *mc);
CHUTE_API int chute_mc_get_wind_seed(const chute_mc *mc, int *own, uint64_t *seed);

/* Weather ensembles: one profile per sample (chute_profile: weather.h). */
/**
 * Monte Carlo ensemble: sample i uses member m(i) as its mean wind (chute_wind_set_mean_profile),
 * drawn from (seed, i) on a counter no other input uses, with the given weights (NULL: equal;
 * else finite, >= 0, not all 0). n = 0 removes the ensemble. The members are copied.
 */
CHUTE_API int chute_mc_set_wind_ensemble(chute_mc *mc, size_t n, const chute_profile *const *members,
                                         const double *weights);
/** Number of ensemble members (0: none). */
CHUTE_API int chute_mc_get_ensemble_size(const chute_mc *mc, size_t *n);
/** The member sample i uses (CHUTE_E_STATE without an ensemble). A pure function of (seed, i). */
CHUTE_API int chute_mc_sample_member(const chute_mc *mc, size_t sample, size_t *member);

#ifdef __cplusplus
}
#endif
#endif
