/*
 * libchute - the simulation: canopy + payload + bridle-riser network + atmosphere + wind,
 * integrated over the whole state: the 6-DOF model by classical RK4 at a fixed step (the
 * default and the reference) or by the Rosenbrock-W method ROS34PW2 with error control, the
 * 3-DOF point mass by Dormand-Prince with error control.
 *
 * This header declares the handle, its parts, its settings, the model and the 6-DOF
 * integrator (the geographic origin is in geodesy.h); it includes the rest of the
 * simulation's API, by concept: sim_state.h (release state, state vector, diagnostics,
 * landing), sim_run.h (stepping, runs to landing, retries, interrupt, progress, recording,
 * counters, step control), sim_stages.h (stages, triggers, inflation, reefing, drogue) and
 * sim_peaks.h (peak loads). Each of them may be included alone.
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

/* The rest of the simulation's API, by concept (each includes this header first). */
#include "sim_state.h"
#include "sim_run.h"
#include "sim_stages.h"
#include "sim_peaks.h"
#endif
