/*
 * libchute - running a simulation: one step, the run to landing and its retry, interrupt,
 * progress, trajectory recording and its columns, work counters, and step control (the
 * stable step and the auto step).
 * Part of the simulation's API (sim.h includes it; it includes sim.h for the handle).
 */
#ifndef CHUTE_SIM_RUN_H
#define CHUTE_SIM_RUN_H
#include "sim.h"
#ifdef __cplusplus
extern "C" {
#endif

/**
 * Columns of one recorded trajectory row (chute_sim_set_recorder / chute_sim_record_into).
 * New columns are added at the end; chute_record_column_count() says how many there are.
 */
typedef enum chute_record_column {
    CHUTE_REC_TIME = 0,
    CHUTE_REC_PAYLOAD_X, CHUTE_REC_PAYLOAD_Y, CHUTE_REC_PAYLOAD_Z,
    CHUTE_REC_PAYLOAD_VX, CHUTE_REC_PAYLOAD_VY, CHUTE_REC_PAYLOAD_VZ,
    CHUTE_REC_CANOPY_X, CHUTE_REC_CANOPY_Y, CHUTE_REC_CANOPY_Z,
    CHUTE_REC_CANOPY_VX, CHUTE_REC_CANOPY_VY, CHUTE_REC_CANOPY_VZ,
    CHUTE_REC_CANOPY_ALPHA_DEG,
    CHUTE_REC_CONFLUENCE_X, CHUTE_REC_CONFLUENCE_Y, CHUTE_REC_CONFLUENCE_Z,
    CHUTE_REC_RISER_TENSION,
    CHUTE_REC_WIND_X, CHUTE_REC_WIND_Y,  /* wind at the payload */
    CHUTE_REC_STAGE,                     /**< 1.1: stages fired so far (0 without stages) */
    CHUTE_REC_AREA_FRACTION              /**< 1.1: canopy drag area over the full one, S/S0 (0 packed) */
} chute_record_column;
/** Number of record columns of this library. */
CHUTE_API int chute_record_column_count(void);
/** Name of a record column, e.g. "payload_x_m"; NULL for an invalid index. */
CHUTE_API const char *chute_record_column_name(int column);
/** Index of a record column by name; CHUTE_E_INVALID_ARG if there is none. */
CHUTE_API int chute_record_column_find(const char *name, int *column);

/** Work counters of a simulation (chute_sim_get_counter). New ones are added at the end. */
typedef enum chute_counter {
    CHUTE_COUNTER_STEPS = 0,          /**< RK4 steps and sub-steps taken */
    CHUTE_COUNTER_RHS_EVALUATIONS,    /**< evaluations of the equations of motion */
    CHUTE_COUNTER_NEWTON_ITERATIONS,  /**< confluence-point Newton iterations */
    CHUTE_COUNTER_INEXACT_SOLVES      /**< confluence solves accepted above the tolerance (line search exhausted) */
} chute_counter;
CHUTE_API int chute_counter_count(void);
/** "steps", "rhs_evaluations", "newton_iterations", "inexact_solves"; NULL for an invalid index. */
CHUTE_API const char *chute_counter_name(int counter);

/**
 * Called with one row of ncolumns doubles (columns of chute_record_column). Return 0 to go
 * on, non-zero to stop the run (the run then returns CHUTE_E_CANCELLED).
 */
typedef int (*chute_record_fn)(void *user, const double *row, size_t ncolumns);
/**
 * Progress of one run: simulated time and the payload's height above the ground. Return 0
 * to go on, non-zero to stop the run (it returns CHUTE_E_CANCELLED).
 */
typedef int (*chute_sim_progress_fn)(void *user, double time_s, double height_m);

/**
 * One classical RK4 step of dt seconds (> 0). Returns CHUTE_E_DIVERGED (non-finite state,
 * a line stretched beyond max_stretch), CHUTE_E_SOLVER (confluence Newton failed) or
 * CHUTE_E_CALLBACK (the wind field failed) and leaves the whole state (bodies, confluence
 * point, solver cache) as it was at the step's start.
 */
CHUTE_API int chute_sim_step(chute_sim *sim, double dt_s);

/**
 * Steps with dt until the payload mass centre reaches the ground altitude, then locates
 * the crossing inside the last step and leaves the state there. CHUTE_E_TIME_LIMIT when
 * the time reaches t_max_s; CHUTE_E_INVALID_ARG when t_max_s is not after the current time
 * or (t_max - t) / dt exceeds the step limit; CHUTE_E_CANCELLED when interrupted or when a
 * recorder or progress callback asked to stop. One run at a time per handle (since 1.3): a
 * call while a run of this simulation (this function or _retry) is in progress on another
 * thread returns CHUTE_E_STATE at once and touches nothing of the handle (the run owns its
 * message buffer: chute_sim_last_error says "a run of this simulation is in progress" while
 * the run lasts). The check is one atomic compare-and-swap; it is not a licence to call the
 * simulation's other non-const functions during a run (docs/api.md, Threads).
 */
CHUTE_API int chute_sim_run_to_landing(chute_sim *sim, double dt_s, double t_max_s);
/**
 * Asks a running chute_sim_run_to_landing to stop within a step: it returns
 * CHUTE_E_CANCELLED with the state at a step's end. Safe from another thread and from a
 * signal handler (one atomic store). A request made while no run is in progress stops the
 * next run at its start; every run clears the request when it returns, so an interrupt
 * never outlives the run it stopped.
 */
CHUTE_API void chute_sim_interrupt(chute_sim *sim);
/**
 * Progress callback of chute_sim_run_to_landing, called on the running thread every
 * interval_s of simulated time (rounded to whole steps, at least one step) and at the end.
 * fn NULL removes it.
 */
CHUTE_API int chute_sim_set_progress(chute_sim *sim, chute_sim_progress_fn fn, void *user, double interval_s);

/**
 * Trajectory recording during chute_sim_run_to_landing: a row at start, every interval_s
 * (rounded to whole steps, >= one step), and at landing. fn NULL disables it.
 */
CHUTE_API int chute_sim_set_recorder(chute_sim *sim, double interval_s, chute_record_fn fn, void *user);
/**
 * Recording into caller storage: at most capacity_rows rows, row r at buffer + r * stride;
 * each row gets the first min(stride, chute_record_column_count()) columns. Rows beyond the
 * capacity are counted but not stored. buffer NULL disables it; stride >= 1.
 */
CHUTE_API int chute_sim_record_into(chute_sim *sim, double interval_s, double *buffer, size_t capacity_rows,
                                    size_t stride);
/** Rows produced by the last run (may exceed the capacity given to chute_sim_record_into). */
CHUTE_API int chute_sim_get_recorded_rows(const chute_sim *sim, size_t *rows);

/** A work counter (chute_counter) since creation or the last reset. */
CHUTE_API int chute_sim_get_counter(const chute_sim *sim, int counter, uint64_t *value);
CHUTE_API int chute_sim_reset_counters(chute_sim *sim);

/**
 * Step control. The stable step of classical RK4 on the stiffest line mode: 2 sqrt(2) /
 * omega_max, omega_max^2 the largest eigenvalue of K v = omega^2 M v for the two bodies with
 * every line taut at its stiffness (a line law: its steepest segment) plus the lines'
 * geometric stiffness with the riser holding the payload's weight (the massless confluence
 * point condensed out), in the hanging geometry of a level release, added mass left out (it
 * only lowers the modes). docs/model.md, "Step control".
 */
CHUTE_API int chute_sim_estimate_stable_step(const chute_sim *sim, double *dt_s);
/** The step `auto` means: min(the "sim.step_s" default, CHUTE_AUTO_STEP_FRACTION x the stable step). */
CHUTE_API int chute_sim_get_auto_step(const chute_sim *sim, double *dt_s);
#define CHUTE_AUTO_STEP_FRACTION 0.8
/** dt_s value asking chute_sim_run_to_landing_retry and chute_mc_set_step_mode for the auto step. */
#define CHUTE_STEP_AUTO 0.0
/**
 * chute_sim_run_to_landing with a retry: a run that diverges (CHUTE_E_DIVERGED or
 * CHUTE_E_SOLVER) is run again from the same initial state, exactly, with half the step, up
 * to max_retries times (0 .. 30), as long as the time limit fits sim.max_steps at the halved
 * step. dt_s = CHUTE_STEP_AUTO takes chute_sim_get_auto_step and cuts the steps that start
 * with the riser loaded beyond what the step keeps stable (an opening) into stable sub-steps;
 * a 3-DOF simulation (CHUTE_MODEL_3DOF, no line modes, its own adaptive step) takes the
 * "sim.step_s" default as its record grid instead, and runs once. *dt_used_s (may be NULL) gets the step of the last attempt. The status is the last
 * attempt's; its message says how many halvings were tried. With a fixed step and a first
 * attempt that lands, the landing is chute_sim_run_to_landing's to the bit. Refused with
 * CHUTE_E_STATE, *dt_used_s untouched, while a run of this simulation is in progress on
 * another thread, as chute_sim_run_to_landing.
 */
CHUTE_API int chute_sim_run_to_landing_retry(chute_sim *sim, double dt_s, double t_max_s, int max_retries,
                                             double *dt_used_s);
/**
 * What the last chute_sim_run_to_landing_retry retried (since 1.3): *retries (may be NULL)
 * the halvings of the step it made (0: the first attempt stood), and for the first attempt
 * that failed (when *retries > 0): the time it stopped at (the start of the step that
 * failed), its step, its status (CHUTE_E_DIVERGED or CHUTE_E_SOLVER) and its message (into
 * msg, size bytes, NUL-terminated; NULL/0 to skip). Any out-pointer may be NULL. A recorder
 * sees every attempt from its first row: a new attempt starts again at the release time.
 * Setting the state or a new run clears it (0 retries, NaN, CHUTE_OK, "").
 */
CHUTE_API int chute_sim_get_retry(const chute_sim *sim, int *retries, double *t_failed_s, double *dt_failed_s,
                                  int *status, char *msg, size_t size);

#ifdef __cplusplus
}
#endif
#endif
