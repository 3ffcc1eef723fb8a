/*
 * The 6-DOF model's integrator: the classical RK4 step, the first stage k1 kept between
 * steps, and the splitting of steps at gust-zone crossings (a step cut where a body is
 * predicted to leave its zone). What to advance and when (step control, stages) is
 * sim_dispatch.c's; the snapshot a failed step returns to is sim_state.c's.
 *
 * Calls: sim_rhs.c (the equations), sim_events.c (the zone crossings' prediction), peaks.c
 * (a step end's sample). Called by sim_dispatch.c, stages.c, peaks_opening.c.
 */
#include <stdio.h>
#include <string.h>
#include "sim_internal.h"
#include "vec3.h"

static int state_finite(const double *y, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(y[i])) return 0;
    return 1;
}

int chute_i_sim_ensure_k1(chute_sim *s)
{
    if (!s->zones_valid) {
        chute_i_sim_sync_zones(s);
        s->k1_valid = 0;
    }
    if (s->k1_valid) return CHUTE_OK;
    CH_TRY(chute_i_sim_rhs(s, s->t, s->y, s->k1));
    s->k1_valid = 1;
    return CHUTE_OK;
}

/*
 * One classical RK4 step. The last evaluation, at the new state, is kept as the next
 * step's first stage (it is the same f(t, y)), so a step costs four evaluations and the
 * diagnostics (tensions, alpha, confluence) always describe the current state.
 */
int chute_i_sim_rk4_step(chute_sim *s, double dt)
{
    CH_TRY(chute_i_sim_ensure_k1(s));
    size_t n = s->ny;
    double k2[CH_MAX_STATE], k3[CH_MAX_STATE], k4[CH_MAX_STATE], k1n[CH_MAX_STATE];
    double yt[CH_MAX_STATE] = {0}; /* only the first ny entries are used */
    const double *y = s->y, *k1 = s->k1;
    double t = s->t, h2 = 0.5 * dt;
    for (size_t i = 0; i < n; i++) yt[i] = y[i] + h2 * k1[i];
    CH_TRY(chute_i_sim_rhs(s, t + h2, yt, k2));
    for (size_t i = 0; i < n; i++) yt[i] = y[i] + h2 * k2[i];
    CH_TRY(chute_i_sim_rhs(s, t + h2, yt, k3));
    for (size_t i = 0; i < n; i++) yt[i] = y[i] + dt * k3[i];
    CH_TRY(chute_i_sim_rhs(s, t + dt, yt, k4));
    double h6 = dt / 6.0;
    for (size_t i = 0; i < n; i++) yt[i] = y[i] + h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
    if (quat_normalize(yt + 6) != 0 || (s->canopy && quat_normalize(yt + s->oc + 6) != 0) || !state_finite(yt, n))
        return chute_i_fail(&s->err, CHUTE_E_DIVERGED, "the state became non-finite at t = %.6g s", t + dt);
    CH_TRY(chute_i_sim_rhs(s, t + dt, yt, k1n));
    memcpy(s->y, yt, n * sizeof *yt);
    memcpy(s->k1, k1n, n * sizeof *k1n);
    s->t = t + dt;
    s->counter[CHUTE_COUNTER_STEPS]++;
    chute_i_sim_sample_peaks(s);
    return CHUTE_OK;
}

void chute_i_sim_sample_peaks(chute_sim *s)
{
    if (!(s->t > s->pk.until)) return; /* an opening's window has its located peaks (peaks.c) */
    if (s->alpha_deg > s->max_alpha_deg) s->max_alpha_deg = s->alpha_deg;
    if (s->tension[s->nlines - 1] > s->max_riser) {
        s->max_riser = s->tension[s->nlines - 1];
        s->max_riser_t = s->t;
    }
    double pv[CH_NPEAKS];
    chute_i_sim_peak_values(s, pv);
    chute_i_peaks_sample(&s->pk, s->t, pv);
}

int chute_i_sim_step_failed(chute_sim *s, int rc, double dt)
{
    if (rc == CHUTE_E_DIVERGED || rc == CHUTE_E_SOLVER) {
        char msg[CH_ERRMSG_SIZE];
        snprintf(msg, sizeof msg, "%s", s->err.msg);
        chute_i_fail(&s->err, rc, "%s; the step dt = %g s may be too large for the line stiffness", msg, dt);
    }
    return rc;
}

/* ---------------------------------------------------------------- gust-zone splitting */

/*
 * Advances by dt. The gusts are piecewise constant in altitude, so the equations of motion
 * jump where a body crosses a zone boundary, and an RK4 step whose stages straddle a jump is
 * only first-order accurate. With splitting on (the default) each body is locked in its
 * zone for the length of a sub-step, so that every stage sees the same wind; a step is cut
 * at the crossing predicted by the zone events (sim_events.c) from the body's altitude,
 * vertical velocity and acceleration, the body then moves to the next zone, and the rest of
 * dt follows, keeping the time grid. A crossing the prediction missed by more than 1e-4 of
 * a zone (none in practice: the prediction is exact to third order in the step) is caught
 * after the step by re-locking.
 */
int chute_i_sim_advance_plain(chute_sim *s, double dt)
{
    if (!s->split_zones || !s->wind || !chute_i_wind_has_zones(s->wind) || s->integrator) return chute_i_sim_base_step(s, dt);
    size_t nbodies = s->canopy ? 2 : 1;
    double remaining = dt;
    while (remaining > 0.0) {
        CH_TRY(chute_i_sim_ensure_k1(s));
        size_t body = 0;
        int dir = 0;
        double h = remaining, tau = chute_i_events_predict(s, chute_i_zone_events, nbodies, h, &body, &dir);
        int cross = tau < remaining - 1e-9 * dt;
        if (cross) h = tau;
        CH_TRY(chute_i_sim_base_step(s, h));
        remaining -= h;
        if (cross) {
            s->zone[body] = dir > 0 ? s->zone[body] + 1 : s->zone[body] - 1;
            s->k1_valid = 0; /* the next stage sees the new zone's wind */
        }
        for (size_t b = 0; b < nbodies; b++) {
            /* The test is on the altitude against the bounds, not on the zone event's value
             * (min of the two distances), whose rounding differs: this arithmetic is pinned. */
            double z = s->y[b ? s->oc + 2 : 2], below, above, slack = 1e-4 * s->wind->d_l;
            chute_i_wind_zone_bounds(s->wind, s->zone[b], &below, &above);
            if (z < below - slack || z > above + slack) s->zones_valid = 0; /* missed: re-lock */
        }
    }
    return CHUTE_OK;
}
