/*
 * libchute - the simulation: canopy + payload + bridle-riser network + atmosphere + wind,
 * integrated by a fixed-step classical RK4 over the whole state.
 *
 * chute_sim_create copies the component handles: later changes to them, or destroying
 * them, do not affect the simulation. The canopy may be NULL if the network has a fixed
 * anchor (reference case S). The wind may be NULL (calm air).
 */
#ifndef CHUTE_SIM_H
#define CHUTE_SIM_H
#include "common.h"
#include "atmosphere.h"
#include "canopy.h"
#include "payload.h"
#include "network.h"
#include "wind.h"
#include "terrain.h"
#ifdef __cplusplus
extern "C" {
#endif

typedef struct chute_sim chute_sim;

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
 * Builds a simulation from copies of the handles. Validates that every bridle's attach
 * point exists on the payload, that a canopy or a fixed anchor ends the riser, and that
 * there is at least one bridle. The initial state is everything at rest at the origin:
 * set it (chute_sim_set_level_release, or the body states) before stepping.
 */
CHUTE_API int chute_sim_create(const chute_canopy *canopy, const chute_payload *payload,
                               const chute_network *network, const chute_atmosphere *atmosphere,
                               const chute_wind *wind, chute_sim **out, char *errbuf, size_t errbuf_size);
/** Exact copy (state, settings, caches), without the recorder, progress callback and buffers. */
CHUTE_API int chute_sim_clone(const chute_sim *src, chute_sim **out, char *errbuf, size_t errbuf_size);
CHUTE_API void chute_sim_destroy(chute_sim *sim);
CHUTE_API const char *chute_sim_last_error(const chute_sim *sim);

/*
 * Borrowed, read-only views of the simulation's own copies of its components. A borrowed
 * pointer is valid until the simulation is destroyed; the wind's also until the next
 * chute_sim_set_wind. The setters below change the copies in place (the pointers stay
 * valid). *out is NULL (status CHUTE_OK) for a simulation without a canopy or a wind.
 */
CHUTE_API int chute_sim_get_canopy(const chute_sim *sim, const chute_canopy **canopy);
CHUTE_API int chute_sim_get_payload(const chute_sim *sim, const chute_payload **payload);
CHUTE_API int chute_sim_get_network(const chute_sim *sim, const chute_network **network);
CHUTE_API int chute_sim_get_atmosphere(const chute_sim *sim, const chute_atmosphere **atmosphere);
CHUTE_API int chute_sim_get_wind(const chute_sim *sim, const chute_wind **wind);
/** Replaces the simulation's wind by a copy of wind (NULL = calm). */
CHUTE_API int chute_sim_set_wind(chute_sim *sim, const chute_wind *wind);
/** Draws the gust zones of the simulation's wind from (seed, stream), as chute_wind_draw. */
CHUTE_API int chute_sim_draw_wind(chute_sim *sim, uint64_t seed, uint64_t stream);
/** Sets the payload mass of the simulation's copy (uncertain inputs). */
CHUTE_API int chute_sim_set_payload_mass(chute_sim *sim, double mass_kg);
/** Sets the coefficient scale factors of the simulation's canopy copy. */
CHUTE_API int chute_sim_set_canopy_coefficient_scales(chute_sim *sim, double c_t_scale, double c_n_scale);

/** Gravity magnitude (acts along -z), m/s^2 (setting "sim.gravity_m_s2"). */
CHUTE_API int chute_sim_set_gravity(chute_sim *sim, double g_m_s2);
CHUTE_API int chute_sim_get_gravity(const chute_sim *sim, double *g_m_s2);
/** Ground altitude: landing is the payload mass centre reaching it. Default 0. */
CHUTE_API int chute_sim_set_ground_altitude(chute_sim *sim, double altitude_m);
CHUTE_API int chute_sim_get_ground_altitude(const chute_sim *sim, double *altitude_m);
/**
 * 1.3: Lands on a terrain (chute/terrain.h) instead: the payload mass centre reaching
 * z = h(x, y). The simulation shares the terrain (a reference: the caller may destroy its
 * handle; the terrain can no longer change); clones share it too. NULL: the constant ground
 * altitude again (the default). Heights given above the ground (AGL stage triggers, profile
 * heights, gust zones) stay above the ground altitude, not the terrain below the body.
 */
CHUTE_API int chute_sim_set_terrain(chute_sim *sim, const chute_terrain *terrain);
/** 1.3: The terrain in use (NULL: the constant ground altitude); borrowed. */
CHUTE_API int chute_sim_get_terrain(const chute_sim *sim, const chute_terrain **terrain);

/**
 * Newton solver of the massless confluence point: converged when |sum of forces on the
 * point| <= force_tol_N + 1e-12 (sum of tensions) + its round-off (16 eps sum k (L + |a|)
 * over taut lines), or when the last Newton correction is below 1e-8 of the shortest line.
 * Settings "sim.solver_force_tol_N" and "sim.solver_max_iterations" give the defaults and
 * bounds. A solve that fails is CHUTE_E_SOLVER; one accepted after an exhausted line search
 * is counted in CHUTE_COUNTER_INEXACT_SOLVES.
 */
CHUTE_API int chute_sim_set_solver(chute_sim *sim, double force_tol_N, int max_iterations);
CHUTE_API int chute_sim_get_solver(const chute_sim *sim, double *force_tol_N, int *max_iterations);
/** A line longer than max_stretch * L0 means the simulation diverged ("sim.max_stretch"). */
CHUTE_API int chute_sim_set_max_stretch(chute_sim *sim, double max_stretch);
CHUTE_API int chute_sim_get_max_stretch(const chute_sim *sim, double *max_stretch);
/** Most steps one chute_sim_run_to_landing may take ("sim.max_steps"); t_max / dt above it is refused. */
CHUTE_API int chute_sim_set_max_steps(chute_sim *sim, uint64_t max_steps);
CHUTE_API int chute_sim_get_max_steps(const chute_sim *sim, uint64_t *max_steps);
/**
 * Gust zones make the wind jump with altitude; an RK4 step across a jump is only first-order
 * accurate. With splitting on (default) each body keeps the gust of its zone for the length
 * of a sub-step, a step is cut where a body is predicted to leave its zone, the body then
 * moves to the next zone and the rest of the step follows, so the time grid is kept. 0
 * turns it off (the wind is then taken at each stage's altitude).
 */
CHUTE_API int chute_sim_set_zone_splitting(chute_sim *sim, int on);
CHUTE_API int chute_sim_get_zone_splitting(const chute_sim *sim, int *on);

/**
 * Level release, the initial state a drop starts from: the payload at payload_position_m,
 * level (identity attitude), the confluence point straight above it where the tightest
 * bridle is just unstretched, the canopy level above that with the riser unstretched; every
 * body (and a massive confluence point) moving at velocity_m_s, no rotation; time 0.
 * CHUTE_E_INVALID_ARG names a bridle too short to reach above the payload's mass centre.
 * With a fixed anchor and no canopy only the payload and the confluence point are placed.
 */
CHUTE_API int chute_sim_set_level_release(chute_sim *sim, const double payload_position_m[3],
                                          const double velocity_m_s[3]);

/**
 * Body states. position (m, inertial), quaternion (w,x,y,z, body to inertial; normalised on
 * entry, must not be zero), velocity (m/s, inertial, of the mass centre), angular velocity
 * (rad/s, body axes). Setting a state resets time to 0 (chute_sim_set_time sets it after).
 */
CHUTE_API int chute_sim_set_canopy_state(chute_sim *sim, const double position_m[3], const double quaternion[4],
                                         const double velocity_m_s[3], const double omega_body_rad_s[3]);
CHUTE_API int chute_sim_set_payload_state(chute_sim *sim, const double position_m[3], const double quaternion[4],
                                          const double velocity_m_s[3], const double omega_body_rad_s[3]);
/** Confluence point start (m) and, for a confluence mass > 0, velocity (m/s; may be NULL = 0). */
CHUTE_API int chute_sim_set_confluence_state(chute_sim *sim, const double position_m[3], const double velocity_m_s[3]);
/** Confluence point position and velocity (the payload's for a massless point); either may be NULL. */
CHUTE_API int chute_sim_get_confluence_state(const chute_sim *sim, double position_m[3], double velocity_m_s[3]);
CHUTE_API int chute_sim_set_time(chute_sim *sim, double time_s);
CHUTE_API int chute_sim_get_time(const chute_sim *sim, double *time_s);
/**
 * Rotates the canopy rigidly by angle_rad about axis (inertial, need not be unit) through
 * its riser attach point, so that no line changes length; its velocity is kept.
 * +5 deg about +y puts the apex toward +x.
 */
CHUTE_API int chute_sim_tilt_canopy(chute_sim *sim, const double axis[3], double angle_rad);
/** Any output may be NULL. CHUTE_E_STATE for the canopy of a simulation without one. */
CHUTE_API int chute_sim_get_canopy_state(const chute_sim *sim, double position_m[3], double quaternion[4],
                                         double velocity_m_s[3], double omega_body_rad_s[3]);
CHUTE_API int chute_sim_get_payload_state(const chute_sim *sim, double position_m[3], double quaternion[4],
                                          double velocity_m_s[3], double omega_body_rad_s[3]);

/**
 * Re-evaluates the equations of motion at the current state so that the diagnostics below
 * reflect it (they are otherwise those of the last evaluation at a step's end).
 */
CHUTE_API int chute_sim_update(chute_sim *sim);
/** Number of lines (bridles + riser). Line order as in network.h: bridles, then the riser. */
CHUTE_API int chute_sim_get_line_count(const chute_sim *sim, size_t *count);
/**
 * Tensions (N) and slack flags of every line into caller arrays (either may be NULL), which
 * hold capacity entries: CHUTE_E_BUFFER if fewer than the line count. A line is slack when
 * its tension is at most force_tol + 64 eps k L0 (round-off of a line at its unstretched length).
 */
CHUTE_API int chute_sim_get_line_tensions(const chute_sim *sim, size_t capacity, double *tension_N, int *slack);
/** Canopy angle of attack at the last evaluation, degrees (0 without a canopy). */
CHUTE_API int chute_sim_get_canopy_alpha(const chute_sim *sim, double *alpha_deg);
/** Largest canopy angle of attack seen at step ends since the state was last set, degrees. */
CHUTE_API int chute_sim_get_max_alpha(const chute_sim *sim, double *alpha_deg);
/**
 * Mechanical energy: translational + rotational kinetic energy of the true masses (added
 * mass excluded), gravitational potential relative to z = 0, elastic strain energy of the
 * lines. Any output may be NULL.
 */
CHUTE_API int chute_sim_get_energy(const chute_sim *sim, double *kinetic_J, double *gravity_J, double *strain_J);

/**
 * Copies the full state vector (layout in docs/api.md) into state (capacity entries);
 * *n gets its length. With state NULL only *n is set. CHUTE_E_BUFFER if capacity < *n.
 */
CHUTE_API int chute_sim_get_state_vector(const chute_sim *sim, double *state, size_t capacity, size_t *n);
CHUTE_API int chute_sim_set_state_vector(chute_sim *sim, const double *state, size_t n);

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
/** Landing found by the last successful chute_sim_run_to_landing (any output may be NULL). */
CHUTE_API int chute_sim_get_landing(const chute_sim *sim, double *time_s, double position_m[3], double velocity_m_s[3]);
/**
 * 1.3: The ground at the last landing: its height (m; the ground altitude without a terrain)
 * and slope: the gradient (dh/dx, dh/dy) and its angle from level, degrees (any output may
 * be NULL).
 */
CHUTE_API int chute_sim_get_landing_ground(const chute_sim *sim, double *height_m, double gradient[2],
                                           double *slope_deg);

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

/* ================================================================ 1.1: stages and step control
 *
 * A descent is a sequence of stages (docs/model.md, "Stages"). Without stages (the default,
 * and the paper's system) the canopy is fully open from the start, as in 1.0. With stages,
 * the descent starts with the canopy packed on the payload: the payload flies alone with
 * the canopy's mass added (and, once deployed, a drogue); at line stretch the canopy becomes
 * a body of its own at the end of the lines, behind the payload along its air-relative
 * velocity, and inflates; reefed canopies hold fractions of their area until disreefed.
 * Each stage fires when its trigger is met, at the instant it is met: time triggers cut
 * the step there, state triggers are located inside the step that crosses them.
 */

/** What a stage does. Order in a sequence: [drogue] [deploy] [line_stretch [disreef...]]. */
typedef enum chute_stage_kind {
    CHUTE_STAGE_DROGUE = 0,     /**< the drogue opens (chute_sim_set_drogue) */
    CHUTE_STAGE_DEPLOY,         /**< the main's deployment begins: the drogue is released */
    CHUTE_STAGE_LINE_STRETCH,   /**< the canopy body is created at the end of the lines and starts to fill */
    CHUTE_STAGE_DISREEF         /**< a reefing line is cut: the canopy fills to the next fraction */
} chute_stage_kind;
CHUTE_API int chute_stage_kind_count(void);
/** "drogue", "deploy", "line_stretch", "disreef"; NULL for an invalid value. */
CHUTE_API const char *chute_stage_kind_name(int kind);
CHUTE_API int chute_stage_kind_find(const char *name, int *kind);

/** When a stage fires: the first instant, after the previous stage, at which this holds. */
typedef enum chute_trigger_kind {
    CHUTE_TRIGGER_TIME = 0,           /**< time since release >= value, s (release: the run's start) */
    CHUTE_TRIGGER_AFTER_PREVIOUS,     /**< time since the previous stage (or release) >= value, s */
    CHUTE_TRIGGER_ALTITUDE,           /**< payload mass centre at or below value, m (above z = 0, MSL) */
    CHUTE_TRIGGER_HEIGHT,             /**< payload mass centre at or below value, m above the ground altitude */
    CHUTE_TRIGGER_DYNAMIC_PRESSURE,   /**< payload dynamic pressure at or below value, Pa */
    CHUTE_TRIGGER_SPEED               /**< payload air speed at or below value, m/s */
} chute_trigger_kind;
CHUTE_API int chute_trigger_kind_count(void);
/** "time_s", "after_previous_s", "altitude_m", "height_m", "dynamic_pressure_Pa", "speed_m_s". */
CHUTE_API const char *chute_trigger_kind_name(int trigger);
CHUTE_API int chute_trigger_kind_find(const char *name, int *trigger);

/**
 * Appends a stage. CHUTE_E_INVALID_ARG names what is wrong: a stage out of order (see
 * chute_stage_kind), a second drogue, deployment or line stretch, more disreefs than
 * chute_sim_get_stage_limit allows, a time trigger earlier than an earlier stage's, an
 * altitude or height trigger above an earlier stage's of the same kind, a trigger that can
 * never fire (a time < 0, a dynamic pressure or speed <= 0, a height <= 0). Changing the
 * stages resets the stage state (as setting a body state does).
 */
CHUTE_API int chute_sim_add_stage(chute_sim *sim, int kind, int trigger, double value);
CHUTE_API int chute_sim_clear_stages(chute_sim *sim);
CHUTE_API int chute_sim_get_stage_count(const chute_sim *sim, size_t *count);
/** Stage index (0 = first added): its kind, trigger and value (any output may be NULL). */
CHUTE_API int chute_sim_get_stage(const chute_sim *sim, size_t index, int *kind, int *trigger, double *value);
/** Most stages of a sequence (a drogue, a deployment, a line stretch and the disreefs). */
CHUTE_API int chute_sim_get_stage_limit(size_t *max_stages);

/** How the canopy fills after line stretch (and after each disreef). */
typedef enum chute_fill_kind {
    CHUTE_FILL_INSTANT = 0,   /**< the area jumps to its target at line stretch (no inflation) */
    CHUTE_FILL_TIME,          /**< over a fill time t_f = value, s */
    CHUTE_FILL_DISTANCE       /**< over t_f = value D0 / v (Knacke's fill distance; v = payload air speed then) */
} chute_fill_kind;
/**
 * The first fill, from line stretch: S/S0 = f ((t - t_ls) / t_f)^n up to the first reefed
 * fraction f (1 unreefed), n = exponent > 0 (1 linear, 2 quadratic, ...). Added mass grows
 * as (S/S0)^1.5 (~ D^3), the coefficient forces as S. Default: CHUTE_FILL_INSTANT.
 * value must be > 0 for a fill time or distance (and is ignored for instant).
 */
CHUTE_API int chute_sim_set_inflation(chute_sim *sim, int fill_kind, double value, double exponent);
CHUTE_API int chute_sim_get_inflation(const chute_sim *sim, int *fill_kind, double *value, double *exponent);
/**
 * Reefing: n stages (0 = none, at most the disreef part of the stage limit). The canopy
 * fills to fraction[0] and holds it until the first disreef stage, then fills from there to
 * fraction[1] (1 after the last) over fill_time_s[0] with the same exponent; and so on.
 * Fractions in (0, 1], non-decreasing; fill times > 0. The number of disreef stages must
 * equal n when a run starts.
 */
CHUTE_API int chute_sim_set_reefing(chute_sim *sim, size_t n, const double *fraction, const double *fill_time_s);
/** Item arrays (docs/api.md): *n gets the count; either array may be NULL. */
CHUTE_API int chute_sim_get_reefing(const chute_sim *sim, size_t capacity, double *fraction, double *fill_time_s,
                                    size_t *n);
/**
 * The drogue: a drag area C_D S (m^2) that fills linearly over fill_time_s (0 = at once)
 * from the drogue stage to the deployment (or line stretch), acting as a point force along
 * the relative wind at attach_m (payload body frame): the quasi-static pull of a massless
 * drogue on a tension-only line. Default: none (area 0).
 */
CHUTE_API int chute_sim_set_drogue(chute_sim *sim, double cd_area_m2, double fill_time_s, const double attach_m[3]);
CHUTE_API int chute_sim_get_drogue(const chute_sim *sim, double *cd_area_m2, double *fill_time_s, double attach_m[3]);

/**
 * When stage index fired in the last run (or since the state was set): time and payload
 * altitude. CHUTE_E_STATE if it has not fired.
 */
CHUTE_API int chute_sim_get_stage_time(const chute_sim *sim, size_t index, double *time_s, double *altitude_m);
/** When the canopy reached its full area (after line stretch and the last disreef); CHUTE_E_STATE before. */
CHUTE_API int chute_sim_get_full_inflation_time(const chute_sim *sim, double *time_s, double *altitude_m);
/** Stages fired so far and the canopy's area fraction S/S0 now (1 without stages). */
CHUTE_API int chute_sim_get_stage_state(const chute_sim *sim, size_t *fired, double *area_fraction);
/** Largest riser tension at step ends since the state was last set (N) and when (s). */
CHUTE_API int chute_sim_get_max_riser_tension(const chute_sim *sim, double *tension_N, double *time_s);

/**
 * 1.3: the opening shock as a planner reads it. The peaks of the last run (or of the steps
 * since the state was last set), in this order; new ones are added at the end.
 */
typedef enum chute_peak {
    CHUTE_PEAK_RISER_TENSION = 0, /**< riser tension, N (3-DOF: the canopy's drag) */
    CHUTE_PEAK_G_LOAD,            /**< the payload's specific force |a - g| over g (what an accelerometer
                                       on it reads; 1 in a steady descent), g */
    CHUTE_PEAK_DYNAMIC_PRESSURE,  /**< 1/2 rho |v - w|^2 at the payload, Pa */
    CHUTE_PEAK_ALPHA              /**< canopy angle of attack, degrees (0 in 3-DOF) */
} chute_peak;
/** 1.3: number of peak quantities of this library. */
CHUTE_API int chute_peak_count(void);
/** 1.3: "riser_tension_N", "g_load", "dynamic_pressure_Pa", "alpha_deg"; NULL for an invalid index. */
CHUTE_API const char *chute_peak_name(int peak);
/**
 * 1.3: a peak (value, time of it and its estimated error, each may be NULL). Step ends sample
 * the peaks and a sampled peak's error is the distance to the parabola's vertex through it
 * and its neighbours; under step auto an opening (from the step in which a stage fired until
 * the loads have settled) is integrated again beside the run with steps chosen by step
 * doubling, and its peaks are located on those steps (the run's trajectory is not changed).
 * The 3-DOF model locates its peaks inside its steps. docs/model.md, "Opening loads".
 * CHUTE_E_INVALID_ARG for an unknown peak.
 */
CHUTE_API int chute_sim_get_peak(const chute_sim *sim, int peak, double *value, double *time_s, double *est_error);

/**
 * 1.3: the linearised modes of the 6-DOF equations of motion about the simulation's current
 * state and time (docs/api.md, "Linearised modes"): the eigenvalues lambda = re + i im
 * (1/s) of the Jacobian d(dy/dt)/dy, written by central differences of the equations (a
 * relative perturbation of 1e-6 of each state entry, at least 1e-6 absolute) on a copy of
 * the simulation, so that the state, the solver's cache and the diagnostics are not changed.
 * A mode grows as exp(re t) and oscillates at |im| rad/s; re > 0 is a linear instability
 * that grows by e every 1 / re seconds. With a canopy the other bodies' positions are taken
 * relative to the payload's and the payload's position is left out (the modes at a frozen
 * altitude), so there are ny - 3 modes, ny the state length; anchored (no canopy) ny.
 *
 * Meaningful about a steady motion only: pass the state of a settled descent (after the
 * release and opening transients, e.g. a few tens of seconds of the nominal descent in the
 * mean wind); during an opening or a gust the growth rates are those of the frozen state.
 * The Jacobian holds the directions without dynamics, whose eigenvalues are zero (to about
 * 1e-5 /s): each quaternion's norm and the spin of a body about an axis that nothing
 * resists. Whatever model chute_sim_set_model selected, the equations are the
 * 6-DOF ones (the 3-DOF model has no attitude to be unstable).
 *
 * re and im (both NULL, or both of capacity entries) get the eigenvalues sorted by
 * decreasing real part (a complex pair: the positive imaginary part first); *n (may be
 * NULL) gets their number; *max_growth_per_s (may be NULL) the largest real part.
 * CHUTE_E_BUFFER if re is given with capacity < *n; CHUTE_E_INVALID_ARG for re without im
 * (or im without re); a failure
 * of the equations at the state (an altitude outside the atmosphere, the confluence solver)
 * is returned with its message; CHUTE_E_SOLVER if the QR iteration does not converge.
 */
CHUTE_API int chute_sim_linear_modes(chute_sim *sim, size_t capacity, double *re, double *im, size_t *n,
                                     double *max_growth_per_s);
/** 1.3: the growth rate (1/s) above which the command-line tool warns that a configuration's
 * settled descent has a growing mode (e-folding in under 100 s: within a typical descent). */
#define CHUTE_MODES_GROWTH_WARNING_PER_S 0.01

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


/* ================================================================ 1.2: the 3-DOF point-mass model
 *
 * The same system as one point mass (docs/model.md, "3-DOF point-mass model", Eqs. 3D.1-3D.5):
 * mass m_p + m_c (+ a massive confluence point), the canopy's enclosed air added laterally
 * and axially with the canopy's factors (its axis taken vertical), drag C_T(0) S0 (scaled)
 * at the canopy's height above the payload plus the payload's C_D A at the payload, in the
 * same atmosphere and wind; with stages the canopy's drag area and enclosed air follow the
 * inflation schedule and a drogue pulls at the payload (Eq. 3D.5), triggers as in 6-DOF.
 * Integrated by an adaptive Dormand-Prince 5(4) pair whose step is set by accuracy; gust-zone
 * boundaries, stage triggers and the landing are located. Used by chute_sim_run_to_landing
 * (and _retry, and so the Monte Carlo run, which copies it from its base); the landing, the
 * stage results and the record rows have the layout of the 6-DOF model. chute_sim_step
 * integrates the 6-DOF equations and is refused (CHUTE_E_STATE) in 3-DOF.
 */
typedef enum chute_model {
    CHUTE_MODEL_6DOF = 0,   /**< the two rigid bodies and the line network (default) */
    CHUTE_MODEL_3DOF        /**< one point mass (needs a canopy) */
} chute_model;
CHUTE_API int chute_model_count(void);
/** "6dof", "3dof"; NULL for an invalid value. */
CHUTE_API const char *chute_model_name(int model);
CHUTE_API int chute_model_find(const char *name, int *model);
/** Selects the model of chute_sim_run_to_landing. CHUTE_E_INVALID_ARG for 3-DOF without a canopy. */
CHUTE_API int chute_sim_set_model(chute_sim *sim, int model);
CHUTE_API int chute_sim_get_model(const chute_sim *sim, int *model);


/* ================================================================ 1.3: the 6-DOF integrator
 *
 * The 6-DOF equations are integrated by classical RK4 at the run's step (the default, the
 * reference: every pinned result is RK4's), or by ROS34PW2 (Rang and Angermann 2005), an
 * L-stable Rosenbrock-W method of order 3 with an embedded order-2 estimate, whose internal
 * steps are set by accuracy (docs/model.md, "Rosenbrock-W integrator"). With rosenbrock the
 * run's dt is the grid (records, progress, landing check; steps never cross a grid point, so
 * it also caps the internal step) as the 3-DOF model's; step auto gives it a grid of
 * CHUTE_ROSENBROCK_AUTO_GRID_S. chute_sim_step(sim, dt) advances by dt either way.
 */
typedef enum chute_integrator {
    CHUTE_INTEGRATOR_RK4 = 0,     /**< classical RK4 at the run's step (default) */
    CHUTE_INTEGRATOR_ROSENBROCK   /**< ROS34PW2 with error control and an analytic Jacobian */
} chute_integrator;
#define CHUTE_ROSENBROCK_AUTO_GRID_S 0.05
CHUTE_API int chute_integrator_count(void);
/** "rk4", "rosenbrock"; NULL for an invalid value. */
CHUTE_API const char *chute_integrator_name(int integrator);
CHUTE_API int chute_integrator_find(const char *name, int *integrator);
/** Selects the 6-DOF integrator (chute_integrator). The 3-DOF model keeps its own. */
CHUTE_API int chute_sim_set_integrator(chute_sim *sim, int integrator);
CHUTE_API int chute_sim_get_integrator(const chute_sim *sim, int *integrator);
/**
 * The Rosenbrock integrator's error tolerances: an internal step is accepted when the RMS over
 * the state of e_i / (atol_b + rtol |y_i|) is at most 1, with atol per block b of
 * atol[0] positions (m; no relative part: a position is a coordinate, not a size), atol[1]
 * velocities (m/s), atol[2] quaternion components, atol[3] angular rates (rad/s). rtol in
 * (0, 0.1], each atol > 0 and finite. Defaults: rtol 1e-5, atol {1e-5, 1e-4, 1e-3, 0.1}
 * (docs/model.md, "Rosenbrock-W integrator").
 */
CHUTE_API int chute_sim_set_rosenbrock_tolerance(chute_sim *sim, double rtol, const double atol[4]);
CHUTE_API int chute_sim_get_rosenbrock_tolerance(const chute_sim *sim, double *rtol, double atol[4]);
/**
 * Smallest and largest internal step, s (0 < min < max; defaults 1e-7 and 1): a step the error
 * control would cut below min fails with CHUTE_E_DIVERGED. The run's dt caps the step as well.
 */
CHUTE_API int chute_sim_set_rosenbrock_step_limits(chute_sim *sim, double min_s, double max_s);
CHUTE_API int chute_sim_get_rosenbrock_step_limits(const chute_sim *sim, double *min_s, double *max_s);
/** Rosenbrock steps rejected by the error control and Jacobians built since the simulation
 * was created or its counters reset (chute_sim_reset_counters); either output may be NULL. */
CHUTE_API int chute_sim_get_rosenbrock_stats(const chute_sim *sim, uint64_t *rejected, uint64_t *jacobians);

#ifdef __cplusplus
}
#endif
#endif
