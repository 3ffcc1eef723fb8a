/*
 * Event location (sim_internal.h, chute_i_event): the instant inside a step where a scalar
 * function g of the state crosses zero. Two ways, one interface:
 *   - predicted before the step (chute_i_events_predict), for crossings where the equations
 *     of motion jump: the gust-zone boundaries; the stepper cuts the step there;
 *   - located after the step (chute_i_event_locate) by re-integrating sub-steps from the
 *     step's start until g is zero: the landing, and the state triggers of stages
 *     (altitude, height, dynamic pressure, speed; stages.c), located inside a sub-step from
 *     their own snapshot.
 *
 * The arithmetic of both is exactly that of the landing search and of the zone-crossing
 * prediction before they shared this interface (landings are pinned to the bit): the
 * locator's Newton step, bracket and tolerances are the old landing search's, written for
 * either direction with operations that are exact for direction -1 (negations, g0 - g1 in
 * place of h0 - h1); the zone predictor is the old per-body prediction unchanged.
 *
 * Calls: sim_state.c (the snapshot a search restarts from); the re-integration is the
 * caller's (an argument, or the model's advance in s->ops). Called by sim_dispatch.c (the
 * landing), sim_step.c (zone crossings), stages.c (state triggers), pointmass.c (the
 * terrain's gap).
 */
#include <stdio.h>
#include "sim_internal.h"

double chute_i_events_predict(const chute_sim *s, const chute_i_event *ev, size_t n, double h, size_t *which,
                              int *outcome)
{
    double tau = HUGE_VAL;
    for (size_t i = 0; i < n; i++) {
        if (!ev[i].predict) continue;
        int o = 0;
        double t = ev[i].predict(s, ev[i].ctx, h, &o);
        if (t < tau) {
            tau = t;
            *which = i;
            *outcome = o;
        }
    }
    return tau;
}

int chute_i_event_crossed(const chute_i_event *ev, double g0, double g1)
{
    return ev->direction < 0 ? g0 > 0.0 && g1 <= 0.0 : g0 < 0.0 && g1 >= 0.0;
}

/*
 * g crossed zero during the step of length dt from s->snap (where it was g0) to the current
 * state. Find the sub-step tau in (0, dt] whose re-integration from the snapshot ends on
 * g = 0 (within ev->tol): Newton on tau with dg/dtau from the value function, safeguarded by
 * bisection on the bracket [lo, hi] (lo: not crossed yet, hi: crossed).
 */
int chute_i_event_locate_from(chute_sim *s, const chute_i_event *ev, double g0, double dt,
                              const chute_i_snapshot *p, int (*adv)(chute_sim *, double))
{
    int d = ev->direction;
    double lo = 0.0, hi = dt;
    double g1 = ev->value(s, ev->ctx, NULL);
    double span = d < 0 ? g0 - g1 : g1 - g0; /* > 0: g moved toward the crossing */
    double tau = span > 0.0 ? dt * g0 / (g0 - g1) : dt;
    if (g1 == 0.0) return CHUTE_OK;
    for (int it = 0; it < 60; it++) {
        chute_i_sim_restore_from(s, p, 0);
        if (tau > 0.0) CH_TRY(adv(s, tau));
        double rate, g = ev->value(s, ev->ctx, &rate);
        if (fabs(g) <= ev->tol) return CHUTE_OK;
        int before = d < 0 ? g > 0.0 : g < 0.0;
        if (before) lo = tau;
        else hi = tau;
        double next = d * rate > 0.0 ? tau - g / rate : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (hi - lo <= 1e-15 * dt) return CHUTE_OK;
        tau = next;
    }
    return CHUTE_OK;
}

int chute_i_event_locate(chute_sim *s, const chute_i_event *ev, double g0, double dt)
{
    return chute_i_event_locate_from(s, ev, g0, dt, &s->snap, s->ops->advance);
}

/* ---------------------------------------------------------------- landing */

/* Height of the payload mass centre above the ground; its rate is the vertical velocity. */
static double landing_value(const chute_sim *s, const void *ctx, double *rate)
{
    (void)ctx;
    if (rate) *rate = s->y[5];
    return s->y[2] - s->ground;
}

const chute_i_event chute_i_landing_event = {"landing", -1, 1e-9, landing_value, NULL, NULL};

/*
 * Height of the payload mass centre above the terrain below it, g = z - h(x, y), and its rate
 * dg/dt = v_z - grad h . v_h. Outside the terrain's data the payload is accepted while it is
 * above the highest sample (g = z - z_max > 0, a lower bound that keeps the sign); below it
 * the run stops (the landing would be unknown).
 */
int chute_i_sim_off_terrain(const chute_sim *s) { return s->off_terrain; }

int chute_i_terrain_gap(chute_sim *s, const double *y, double *g, double *rate)
{
    double h, grad[2];
    int outside = 0;
    double la, lo; /* the body's latitude/longitude on its track (NaN without one) */
    chute_i_geo_at(s, y[0], y[1], &la, &lo);
    int rc = chute_i_terrain_eval_geo(s->terrain, &s->err, y[0], y[1], la, lo, &h, grad, &outside);
    if (rc == CHUTE_OK) {
        *g = y[2] - h;
        if (rate) *rate = y[5] - grad[0] * y[3] - grad[1] * y[4];
        return CHUTE_OK;
    }
    if (outside && y[2] > h) {
        chute_i_clear(&s->err);
        *g = y[2] - h;
        if (rate) *rate = y[5];
        return CHUTE_OK;
    }
    if (outside) {
        s->off_terrain = 1;
        char msg[CH_ERRMSG_SIZE];
        snprintf(msg, sizeof msg, "%s", s->err.msg);
        chute_i_fail(&s->err, rc, "%s, and the payload at z = %.6g m is below its highest sample %.6g m", msg, y[2], h);
    }
    return rc;
}

/* An event's value cannot fail: a failure is kept in s->terrain_rc (the run checks it) and g
 * is NaN, which crosses nothing. */
static double terrain_value(const chute_sim *cs, const void *ctx, double *rate)
{
    (void)ctx;
    chute_sim *s = (chute_sim *)cs;
    double g;
    if (s->terrain_rc) return NAN;
    int rc = chute_i_terrain_gap(s, s->y, &g, rate);
    if (rc) {
        s->terrain_rc = rc;
        if (rate) *rate = NAN;
        return NAN;
    }
    return g;
}

const chute_i_event chute_i_terrain_landing_event = {"landing on the terrain", -1, 1e-9, terrain_value, NULL, NULL};

/* ---------------------------------------------------------------- gust zones */

static size_t body_offset(const chute_sim *s, const void *ctx) { return *(const int *)ctx ? s->oc : 0; }

/* Distance of the body's altitude to the nearer boundary of its locked zone (> 0 inside). */
static double zone_value(const chute_sim *s, const void *ctx, double *rate)
{
    size_t o = body_offset(s, ctx);
    double z = s->y[o + 2], below, above;
    chute_i_wind_zone_bounds(s->wind, s->zone[*(const int *)ctx], &below, &above);
    double up = above - z, down = z - below;
    if (rate) *rate = up < down ? -s->y[o + 5] : s->y[o + 5];
    return up < down ? up : down;
}

/*
 * Earliest time within (0, h] at which the body is predicted to leave its locked gust zone,
 * from its altitude, vertical velocity and acceleration at the step start (k1): HUGE_VAL if
 * none. *outcome: +1 down to the next zone, -1 up. On a tie the lower boundary wins.
 */
static double zone_predict(const chute_sim *s, const void *ctx, double h, int *outcome)
{
    size_t o = body_offset(s, ctx);
    double z = s->y[o + 2], v = s->k1[o + 2], a = s->k1[o + 5], below, above;
    chute_i_wind_zone_bounds(s->wind, s->zone[*(const int *)ctx], &below, &above);
    double reach = (fabs(v) + 0.5 * fabs(a) * h) * h; /* the farthest the body can get in h */
    if (z - below > reach && above - z > reach) return HUGE_VAL;
    double tau = HUGE_VAL;
    double t = isfinite(below) ? chute_i_crossing_time(z, v, a, below, -1, h) : HUGE_VAL;
    if (t < tau) {
        tau = t;
        *outcome = 1;
    }
    t = isfinite(above) ? chute_i_crossing_time(z, v, a, above, 1, h) : HUGE_VAL;
    if (t < tau) {
        tau = t;
        *outcome = -1;
    }
    return tau;
}

static const int zone_bodies[2] = {0, 1};

const chute_i_event chute_i_zone_events[2] = {
    {"payload leaves its gust zone", -1, 0.0, zone_value, zone_predict, &zone_bodies[0]},
    {"canopy leaves its gust zone", -1, 0.0, zone_value, zone_predict, &zone_bodies[1]},
};
