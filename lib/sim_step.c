/*
 * Integration: the classical RK4 step, the step-start snapshot a failed step returns to,
 * the splitting of steps at gust-zone crossings, and chute_sim_step.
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
    if (s->t > s->pk.until) { /* an opening's window has its located peaks (peaks.c) */
        if (s->alpha_deg > s->max_alpha_deg) s->max_alpha_deg = s->alpha_deg;
        if (s->tension[s->nlines - 1] > s->max_riser) {
            s->max_riser = s->tension[s->nlines - 1];
            s->max_riser_t = s->t;
        }
        double pv[CH_NPEAKS];
        chute_i_sim_peak_values(s, pv);
        chute_i_peaks_sample(&s->pk, s->t, pv);
    }
    return CHUTE_OK;
}

/* ---------------------------------------------------------------- snapshots */

void chute_i_sim_save_to(chute_sim *s, chute_i_snapshot *p)
{
    size_t n = s->nlines;
    memcpy(p->y, s->y, sizeof p->y);
    memcpy(p->k1, s->k1, sizeof p->k1);
    v3_copy(p->node, s->node);
    v3_copy(p->centroid, s->ends_centroid);
    p->t = s->t;
    p->zone[0] = s->zone[0];
    p->zone[1] = s->zone[1];
    p->zones_valid = s->zones_valid;
    p->k1_valid = s->k1_valid;
    p->centroid_valid = s->centroid_valid;
    p->geo = s->geo;
    p->alpha_deg = s->alpha_deg;
    p->max_alpha_deg = s->max_alpha_deg;
    p->max_riser = s->max_riser;
    p->max_riser_t = s->max_riser_t;
    p->pk = s->pk;
    p->canopy_force2 = s->canopy_force2;
    if (s->staged) p->st = s->st;
    v3_copy(p->wind_payload, s->wind_payload);
    p->cache_valid = s->cache.valid;
    memcpy(p->cache_H, s->cache.H, sizeof p->cache_H);
    memcpy(p->cache_LD, s->cache.LD, sizeof p->cache_LD);
    memcpy(p->cache_lin, s->cache.lin, 5 * n * sizeof *p->cache_lin);
    memcpy(p->cache_ends, s->cache.ends, 3 * n * sizeof *p->cache_ends);
    memcpy(p->tension, s->tension, n * sizeof *p->tension);
}

void chute_i_sim_save(chute_sim *s) { chute_i_sim_save_to(s, &s->snap); }

void chute_i_sim_restore_from(chute_sim *s, const chute_i_snapshot *p, int exact)
{
    size_t n = s->nlines;
    memcpy(s->y, p->y, sizeof p->y);
    memcpy(s->k1, p->k1, sizeof p->k1);
    v3_copy(s->node, p->node);
    v3_copy(s->ends_centroid, p->centroid);
    s->t = p->t;
    s->zone[0] = p->zone[0];
    s->zone[1] = p->zone[1];
    s->zones_valid = p->zones_valid;
    s->k1_valid = p->k1_valid;
    s->geo = p->geo;
    if (s->staged) s->st = p->st; /* where the sequence was is part of the state */
    if (!exact) {
        /* Restart: the solver starts from the saved node with the centroid predictor, as the
         * landing search always has (its landings are pinned to the bit; the cached
         * linearisation would serve as well but would change the Newton warm starts). */
        s->cache.valid = 0;
        return;
    }
    s->centroid_valid = p->centroid_valid;
    s->alpha_deg = p->alpha_deg;
    s->max_alpha_deg = p->max_alpha_deg;
    s->max_riser = p->max_riser;
    s->max_riser_t = p->max_riser_t;
    s->pk = p->pk;
    s->canopy_force2 = p->canopy_force2;
    v3_copy(s->wind_payload, p->wind_payload);
    s->cache.valid = p->cache_valid;
    memcpy(s->cache.H, p->cache_H, sizeof p->cache_H);
    memcpy(s->cache.LD, p->cache_LD, sizeof p->cache_LD);
    memcpy(s->cache.lin, p->cache_lin, 5 * n * sizeof *s->cache.lin);
    memcpy(s->cache.ends, p->cache_ends, 3 * n * sizeof *s->cache.ends);
    memcpy(s->tension, p->tension, n * sizeof *s->tension);
}

void chute_i_sim_restore(chute_sim *s, int exact) { chute_i_sim_restore_from(s, &s->snap, exact); }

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
    if (!s->split_zones || !s->wind || !chute_i_wind_has_zones(s->wind)) return chute_i_sim_rk4_step(s, dt);
    size_t nbodies = s->canopy ? 2 : 1;
    double remaining = dt;
    while (remaining > 0.0) {
        CH_TRY(chute_i_sim_ensure_k1(s));
        size_t body = 0;
        int dir = 0;
        double h = remaining, tau = chute_i_events_predict(s, chute_i_zone_events, nbodies, h, &body, &dir);
        int cross = tau < remaining - 1e-9 * dt;
        if (cross) h = tau;
        CH_TRY(chute_i_sim_rk4_step(s, h));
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

/* A staged simulation also cuts its steps at stage instants and fires the stages (stages.c). */
int chute_i_sim_advance(chute_sim *s, double dt)
{
    if (s->step_control) {
        CH_TRY(chute_i_sim_ensure_k1(s)); /* the load at this state */
        if (chute_i_step_control_due(s)) return chute_i_step_control_advance(s, dt);
    }
    if (s->staged) return chute_i_stages_advance(s, dt);
    return chute_i_sim_advance_plain(s, dt);
}

int chute_i_sim_advance_staged(chute_sim *s, double dt)
{
    if (s->staged) return chute_i_stages_advance(s, dt);
    return chute_i_sim_advance_plain(s, dt);
}

int chute_sim_step(chute_sim *s, double dt)
{
    if (!s) return CHUTE_E_INVALID_ARG;
    chute_i_clear(&s->err);
    CH_TRY(chute_i_check_positive(&s->err, "dt_s", dt));
    if (s->model == CHUTE_MODEL_3DOF)
        return chute_i_fail(&s->err, CHUTE_E_STATE,
                            "chute_sim_step integrates the 6-DOF model: this simulation's model is 3dof "
                            "(chute_sim_run_to_landing runs it)");
    chute_i_sim_keep_release(s);
    chute_i_geo_begin(s);
    if (s->staged) {
        CH_TRY(chute_i_stages_check(s, HUGE_VAL));
        int rc = chute_i_stages_begin(s);
        if (rc) return chute_i_sim_step_failed(s, rc, dt);
    }
    chute_i_sim_save(s);
    int rc = chute_i_sim_advance(s, dt);
    if (rc == CHUTE_OK) {
        chute_i_geo_step(s, s->y, s->t);
        return CHUTE_OK;
    }
    chute_i_sim_restore(s, 1);
    return chute_i_sim_step_failed(s, rc, dt);
}
