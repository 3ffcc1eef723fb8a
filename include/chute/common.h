/*
 * libchute - parachute-payload descent and landing-dispersion library.
 * Common definitions: export macro, status codes, version query, the library's numerical
 * settings (defaults and bounds) and the conventions every header follows.
 *
 * Conventions (docs/api.md, "Conventions", gives an example of each):
 *   - SI units: metres, seconds, kilograms, newtons, radians unless a name ends in _deg.
 *   - Inertial frame: x east, y north, z up, flat ground at z = ground altitude.
 *   - Quaternions are (w, x, y, z), unit, rotating body axes into inertial axes.
 *   - Angular velocities are given in body axes.
 *   - Constructors: int chute_X_create(inputs..., chute_X **out, char *errbuf, size_t errbuf_size)
 *     and int chute_X_clone(const chute_X *src, chute_X **out, char *errbuf, size_t errbuf_size):
 *     a status, the new handle in *out (NULL on failure), the reason in errbuf (may be NULL).
 *   - Getters: int chute_X_get_Y(const chute_X *h, T *out...): a status, the value through
 *     pointers. Getters write nothing into the handle, not even a message.
 *   - Setters: int chute_X_set_Y(chute_X *h, ...) validate; on failure the handle is unchanged
 *     and chute_X_last_error(h) names the parameter and its value.
 *   - Caller buffers always come with a capacity; rows with a stride. Enumerations that may
 *     grow (inputs, record columns, Monte Carlo columns, sample statuses, counters,
 *     parameters) have a runtime count and names: chute_<enum>_count(), _name(), _find().
 *   - Threads: a handle is used by one thread at a time, except that functions taking a
 *     const handle may be called from several threads at once (they write nothing to it).
 *     Distinct handles are independent. POSIX only (pthreads).
 */
#ifndef CHUTE_COMMON_H
#define CHUTE_COMMON_H

#include <stddef.h>
#include <stdint.h>

#if defined(__GNUC__) && __GNUC__ >= 4
#  define CHUTE_API __attribute__((visibility("default")))
#else
#  define CHUTE_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/**
 * A measured or forecast weather profile (weather.h has its functions). Declared here because
 * wind.h, atmosphere.h and mc.h each take one in a setter, and a typedef may appear only once
 * in C99 and C++98 code that includes several of them.
 */
typedef struct chute_profile chute_profile;

/** Status codes returned by every fallible function. Stable values: never renumbered. */
typedef enum chute_status {
    CHUTE_OK = 0,
    CHUTE_E_INVALID_ARG = 1,  /**< a parameter is out of range, NaN, infinite or NULL */
    CHUTE_E_NOMEM = 2,        /**< memory allocation failed */
    CHUTE_E_IO = 3,           /**< a file could not be opened or read */
    CHUTE_E_PARSE = 4,        /**< a file could be read but its content is malformed */
    CHUTE_E_STATE = 5,        /**< the call is not valid in the handle's current state */
    CHUTE_E_DIVERGED = 6,     /**< the simulation produced a non-finite or absurd state */
    CHUTE_E_SOLVER = 7,       /**< the confluence-point Newton solver did not converge */
    CHUTE_E_TIME_LIMIT = 8,   /**< the payload did not land before the time limit */
    CHUTE_E_CANCELLED = 9,    /**< a run was cancelled or interrupted; finished results are kept */
    CHUTE_E_BUFFER = 10,      /**< a caller-owned buffer is too small */
    CHUTE_E_THREAD = 11,      /**< a worker thread could not be started */
    CHUTE_E_CALLBACK = 12,    /**< a user callback (wind field, hook) reported a failure */
    CHUTE_E_UNSUPPORTED = 13  /**< the feature is in an optional component this build lacks */
} chute_status;
/** Number of status codes (one more than the largest); grows with new codes. */
CHUTE_API int chute_status_count(void);
/** Short constant name of a status code, e.g. "CHUTE_E_INVALID_ARG"; "CHUTE_E_UNKNOWN" otherwise. Never NULL. */
CHUTE_API const char *chute_status_name(int status);
/** One-line human description of a status code. Never NULL. */
CHUTE_API const char *chute_status_message(int status);

/** Library version string "MAJOR.MINOR.PATCH" of the library actually linked. */
CHUTE_API const char *chute_version(void);
/** Library version as CHUTE_VERSION_ENCODE(MAJOR, MINOR, PATCH), to compare with CHUTE_VERSION_NUMBER. */
CHUTE_API uint32_t chute_version_number(void);

/** Standard gravity, m/s^2: the default of chute_sim_set_gravity. */
#define CHUTE_STANDARD_GRAVITY 9.80665

/**
 * The library's numerical settings with their defaults and bounds, so that a tool asks the
 * library instead of copying them. Each has a dotted name ("mc.threads") and an id below.
 * New settings get new ids at the end.
 */
typedef enum chute_param {
    CHUTE_PARAM_SIM_SOLVER_FORCE_TOL = 0,   /**< "sim.solver_force_tol_N": Newton force tolerance, N */
    CHUTE_PARAM_SIM_SOLVER_MAX_ITERATIONS,  /**< "sim.solver_max_iterations" */
    CHUTE_PARAM_SIM_MAX_STRETCH,            /**< "sim.max_stretch": a line longer than this times L0 = diverged */
    CHUTE_PARAM_SIM_GRAVITY,                /**< "sim.gravity_m_s2" */
    CHUTE_PARAM_SIM_STEP,                   /**< "sim.step_s": RK4 step */
    CHUTE_PARAM_SIM_TIME_LIMIT,             /**< "sim.time_limit_s" */
    CHUTE_PARAM_SIM_MAX_STEPS,              /**< "sim.max_steps": steps one run may take */
    CHUTE_PARAM_MC_SAMPLES,                 /**< "mc.samples" */
    CHUTE_PARAM_MC_THREADS,                 /**< "mc.threads" (0 = online processors) */
    CHUTE_PARAM_MC_PROGRESS_INTERVAL,       /**< "mc.progress_interval_s" */
    CHUTE_PARAM_MC_SEED                     /**< "mc.seed" */
} chute_param;

/** Flags of chute_param_get_info. */
enum {
    CHUTE_PARAM_INTEGER = 1,        /**< takes whole numbers only */
    CHUTE_PARAM_MIN_EXCLUSIVE = 2,  /**< value must be > min (else >= min) */
    CHUTE_PARAM_MAX_EXCLUSIVE = 4   /**< value must be < max (else <= max) */
};

/** Number of settings. */
CHUTE_API int chute_param_count(void);
/** Dotted name of a setting, e.g. "mc.threads"; NULL for an invalid id. */
CHUTE_API const char *chute_param_name(int param);
/** Id of a setting by its dotted name; CHUTE_E_INVALID_ARG if there is none. */
CHUTE_API int chute_param_find(const char *name, int *param);
/** Default, bounds and flags of a setting (any output may be NULL). */
CHUTE_API int chute_param_get_info(int param, double *default_value, double *min, double *max, int *flags);

#ifdef __cplusplus
}
#endif
#endif
