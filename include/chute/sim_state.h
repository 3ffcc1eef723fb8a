/*
 * libchute - the simulation's state: the release and the body states, the state vector, the
 * diagnostics at the current state (line tensions, angle of attack, energy, the linearised
 * modes) and the landing of the last run.
 * Part of the simulation's API (sim.h includes it; it includes sim.h for the handle).
 */
#ifndef CHUTE_SIM_STATE_H
#define CHUTE_SIM_STATE_H
#include "sim.h"
#ifdef __cplusplus
extern "C" {
#endif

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

#ifdef __cplusplus
}
#endif
#endif
