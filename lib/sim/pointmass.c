/*
 * The 3-DOF point-mass model (docs/model.md, "3-DOF point-mass model", Eqs. 3D.1-3D.5) and
 * its integrator, for chute_sim_run_to_landing when the simulation's model is
 * CHUTE_MODEL_3DOF.
 *
 * The system is one point mass at the payload's mass centre: the payload, the canopy and a
 * massive confluence point. Two drag points: the canopy's C_T(0) S0 acts at the canopy's
 * height above the payload (fixed at the run's start; it decides when the canopy meets each
 * gust zone, which the 6-DOF model shows), the payload's C_D A at the payload. The ODE is
 * smooth and not stiff, so an embedded Dormand-Prince 5(4) pair sets the step by accuracy.
 * The wind is discontinuous at gust-zone boundaries: as in the 6-DOF stepper each drag point
 * is locked in its zone during a step, a step is cut where a point is predicted to reach its
 * zone's boundary, the point is put on it (a Taylor step, or Newton on re-integrated steps
 * when the prediction missed by more than PM_TAYLOR_REACH) and then moves to the next zone.
 * The landing (payload at the ground altitude) is located the same way. Record rows fall on the 6-DOF model's grid (intervals rounded to whole dt):
 * steps are cut at those instants. A stage sequence (Eq. 3D.5) runs on the 6-DOF model's
 * stage state (s->st) and fill schedule (inflation.c): time triggers and fill ends cut the
 * step, altitude triggers are events like zone boundaries, speed and dynamic-pressure
 * triggers are located inside the step that crosses them; the triggers themselves and what
 * firing a stage does are stages.c's, the same functions as the 6-DOF model's, on this
 * model's view of its state.
 *
 * Calls: pointmass_ode.c (the evaluation, the Dormand-Prince step), pointmass_peaks.c,
 * stages.c (the triggers, the firing, the sequence's checks), inflation.c (the fills),
 * sim_events.c (the terrain's gap), sim_run.c (the watchers), sim_state.c and sim.c (a
 * copy at the level release: the canopy's height), peaks.c. Called through its table
 * (chute_i_model_3dof, chosen by chute_sim_set_model in sim_dispatch.c).
 */
#include <string.h>
#include "pointmass_internal.h"

typedef chute_i_pm pm;

/* A step that ends on an event (a zone boundary, the ground, a stage's altitude) is cut
 * where the event is predicted (quadratic in time from the step's start). If its point then
 * ends within PM_TAYLOR_REACH (100 position tolerances, 10 cm at the default) of the target,
 * a Taylor step puts it there; farther, Newton on re-integrated steps first. A point past a
 * boundary by more than PM_EVENT_TOL at a step's end crossed it unpredicted, and is located
 * the same way. A point is moved to the zone of its altitude when it is past its locked zone
 * by more than PM_ZONE_SLACK position tolerances (what every check missed).
 * PM_EVENT_TOL is 1e-4 of the position tolerance (0.1 um at the default), not the tolerance
 * itself: a body thrown level (v_z = 0) stays within a band tol of a boundary for
 * sqrt(2 tol / g), and at 1 mm that is 14 ms, 0.7 m of a 50 m/s throw in the wrong zone's
 * wind: the thrown examples landed up to 10 cm from their converged points (airdrop-dz),
 * now within 5 mm, at no cost to case P (same steps). */
#define PM_EVENT_TOL (1e-4 * s->pm_atol)
#define PM_TAYLOR_REACH (100.0 * s->pm_atol)
#define PM_ZONE_SLACK 10.0
/* First trial step, s: the controller adapts it within a few steps (at most 5-fold a step:
 * a 100-fold first growth saved case P two steps but moved a thrown release's landing,
 * examples/airdrop-dz.yaml, 27 cm from its converged one instead of 10). */
#define PM_H0 0.01

/* ---------------------------------------------------------------- the run */

/* e^(-1/5) for the step factor (e > 0; beyond 1e+-250 a value past the factor's bounds): the
 * exponent's fifth from the bits (within 6 %), then three Newton steps on y^-5 = e (error
 * 3 d^2 each: ~1e-6), a third of pow's cost. The controller's factor needs no more. */
static double inv_root5(double e)
{
    if (!(e > 1e-250)) return 1e50; /* any factor's cap */
    if (!(e < 1e250)) return 0.0;
    uint64_t b;
    memcpy(&b, &e, sizeof b);
    b = 0x3FF0000000000000u / 5u * 6u - b / 5u;
    double y;
    memcpy(&y, &b, sizeof y);
    for (int i = 0; i < 3; i++) {
        double y2 = y * y;
        y *= 1.2 - 0.2 * e * (y2 * y2 * y);
    }
    return y;
}

/* The point mass's state as the simulation's (6-DOF layout: both bodies move with it). */
static void put_state(pm *p, double t, const double *y)
{
    chute_sim *s = p->s;
    s->t = t;
    memcpy(s->y, y, 6 * sizeof *y);
    double *c = s->y + s->oc;
    c[0] = y[0];
    c[1] = y[1];
    c[2] = y[2] + p->h;
    memcpy(c + 3, y + 3, 3 * sizeof *y);
    if (s->massive_node) {
        memcpy(s->y + s->on, y, 6 * sizeof *y);
    }
    v3_copy(s->node, y);
    for (size_t i = 0; i < s->nlines; i++) s->tension[i] = 0.0;
    s->tension[s->nlines - 1] = p->drag_c; /* the riser holds the canopy's drag (quasi-static) */
    s->alpha_deg = 0.0;
    v3_copy(s->wind_payload, p->fast ? p->wz[0] : p->wind_p); /* the last evaluation's */
    s->k1_valid = 0;
    s->zones_valid = 0;
    s->centroid_valid = 0;
    s->cache.valid = 0;
}

/* Steps of interval rounded to whole dt (at least one), as the 6-DOF run's schedules. */
static double grid_interval(double interval, double dt)
{
    double r = floor(interval / dt + 0.5);
    return (r < 1.0 ? 1.0 : (r > 1e9 ? 1e9 : r)) * dt;
}

static int setup(pm *p, chute_sim *s)
{
    memset(p, 0, sizeof *p);
    p->s = s;
    const chute_canopy *cp = s->canopy;
    const chute_payload *pl = s->payload;
    p->m = pl->mass + cp->mass + (s->massive_node ? s->net->confluence_mass : 0.0);
    p->ma_geo = 3.14159265358979323846 * cp->D0 * cp->D0 * cp->D0 / 12.0;
    p->k_lat = cp->am_lateral;
    p->k_ax = cp->am_axial;
    double ct, cn;
    chute_i_canopy_coefficients(cp, 0.0, &ct, &cn);
    p->cda_c = ct * cp->S0;
    p->cda_p = pl->coef.n ? chute_i_table_eval_hold(&pl->coef, 0, 0.0) * pl->area : pl->c_d * pl->area;
    double h = s->y[s->oc + 2] - s->y[2];
    p->staged = s->staged;
    if (p->staged) {
        /* The packed canopy sits on the payload: its drag point, once open, is where a level
         * release of this system hangs it (the lines' length above the payload). */
        chute_sim *c = NULL;
        static const double o[3] = {0.0, 0.0, 0.0};
        h = 0.0;
        if (chute_sim_clone(s, &c, NULL, 0) == CHUTE_OK && chute_sim_set_level_release(c, o, o) == CHUTE_OK)
            h = c->y[c->oc + 2] - c->y[2];
        chute_sim_destroy(c);
    }
    p->h = h > 0.0 ? h : 0.0;
    p->zoned = s->wind && chute_i_wind_has_zones(s->wind);
    const chute_wind *w = s->wind;
    if (w && w->mean_mode == CHUTE_MEAN_WIND_CONSTANT && w->pert_n == 0 && w->turb_n == 0) {
        /* the mean part of chute_i_wind_eval_zone (wind.c), once */
        p->mean_fixed = 1;
        v3_copy(p->mean, w->mean);
        if (w->mean_scale != 1.0) v3_scale(p->mean, p->mean, w->mean_scale);
        if (w->dir_offset_deg != 0.0 || w->speed_factor != 1.0) chute_i_wind_turn(w, p->mean);
        if (w->up_offset != 0.0) p->mean[2] += w->up_offset;
    }
    p->wconst = !w || p->mean_fixed;
    p->fast = p->wconst && !p->staged;
    p->kc = 0.5 * p->cda_c;
    p->kp = 0.5 * p->cda_p;
    p->mg = p->m * s->g;
    for (int b = 0; b < 2; b++) {
        chute_i_pm_set_zone(p, b, p->zoned ? chute_i_wind_zone_of(w, s->y[2] + (b ? p->h : 0.0)) : 0);
        /* A point on a boundary (case P's payload at 1000 m) starts in the zone it moves
         * into: locked in the other one, it would cross at once (a located step back to t). */
        double z = s->y[2] + (b ? p->h : 0.0);
        if (!p->zoned) continue;
        if (s->y[5] < 0.0 && z - p->zlo[b] <= PM_EVENT_TOL && p->zone[b] + 1 < w->nzones)
            chute_i_pm_set_zone(p, b, p->zone[b] + 1);
        else if (s->y[5] > 0.0 && p->zhi[b] - z <= PM_EVENT_TOL && p->zone[b] > 0)
            chute_i_pm_set_zone(p, b, p->zone[b] - 1);
    }
    return CHUTE_OK;
}

/* ---------------------------------------------------------------- stages (Eq. 3D.5) */

/* The triggers and the firing are stages.c's, for both models: this is the point mass's view
 * of them (chute_i_stage_view) at (t, y), its own state vector and drag points. */

/* The next stage, or NULL when none is left. */
static const chute_i_stage *next_stage(const pm *p) { return p->staged ? chute_i_stages_next(p->s) : NULL; }

/* The payload's air velocity from its drag point's wind; the density through its anchor. */
static int view_air(const chute_i_stage_view *v, double va[3], double *rho)
{
    pm *p = v->ctx;
    double w[3];
    CH_TRY(chute_i_pm_wind(p, 0, v->y, v->t, w));
    v3_sub(va, v->y + 3, w);
    if (rho) CH_TRY(chute_i_pm_density(p, 0, v->y[2], rho));
    return CHUTE_OK;
}

/* Before a stage fires: the state put in the simulation's (the fill reads it: an instant
 * fill's altitude). */
static void view_fire_before(const chute_i_stage_view *v, size_t i, const double va[3], double V)
{
    (void)i, (void)va, (void)V;
    put_state(v->ctx, v->t, v->y);
}

/* After it: at line stretch the canopy's drag point, the lines' length above the payload,
 * takes its zone. */
static void view_fire_after(const chute_i_stage_view *v, size_t i)
{
    pm *p = v->ctx;
    chute_sim *s = p->s;
    if (s->stages[i].kind == CHUTE_STAGE_LINE_STRETCH && p->zoned)
        chute_i_pm_set_zone(p, 1, chute_i_wind_zone_of(s->wind, v->y[2] + p->h));
}

/* (t, y) as the triggers see it: a time within 1e-9 s, an altitude met by a located event
 * (the point is put on it) hold. */
static chute_i_stage_view stage_view(pm *p, double t, const double *y)
{
    chute_i_stage_view v = {.t = t, .y = y, .acc = NULL, .time_slack = 1e-9, .z_exact = 1, .air = view_air,
                            .refresh = NULL, .fire_before = view_fire_before, .fire_after = view_fire_after, .ctx = p};
    return v;
}

/* g of the next stage's dynamic-pressure or speed trigger at (t, y): > 0 before it holds. */
static int trigger_g(pm *p, double t, const double *y, double *g)
{
    chute_i_stage_view v = stage_view(p, t, y);
    return chute_i_stage_trigger_g(p->s, p->s->st.next, &v, g, NULL);
}

/* Fires every stage in turn whose trigger holds at (t, y); k1 = f(t, y) afterwards. */
static int fire_ready(pm *p, double t, const double *y, double *k1, int *fired)
{
    chute_i_stage_view v = stage_view(p, t, y);
    CH_TRY(chute_i_stages_fire_ready(p->s, &v, fired));
    return *fired ? chute_i_pm_rhs(p, t, y, k1) : CHUTE_OK;
}

/* Begins the sequence at the run's start (chute_i_stages_begin for the point mass). */
static int stages_begin(pm *p, double t, const double *y, double *k1)
{
    chute_i_stages_start(p->s, t);
    int fired;
    return fire_ready(p, t, y, k1, &fired);
}

/*
 * An event function along a step: g at (t, y1), the state the step re-integrated from its
 * start reached. A stage's dynamic-pressure or speed trigger, or the terrain's gap.
 */
typedef int (*pm_event_fn)(pm *p, const void *ctx, double t, const double *y1, double *g);

/*
 * g went from g0 > 0 at the step's start to g1 <= 0 at its end (y1 after h): the sub-step
 * tau where g = 0, by the Illinois variant of regula falsi on steps re-integrated from the
 * start (the Dormand-Prince solution's own path), in at most max_it tries. Accepted within
 * tol on the crossed side only (g in [-tol, 0]: a trigger must have fired) or, two_sided,
 * on either (|g| <= tol: a surface). y1, k7, *tau get that sub-step.
 */
static int locate_root(pm *p, pm_event_fn fn, const void *ctx, double t, const double *y, const double *k1, double h,
                       double g0, double g1, double tol, int two_sided, int max_it, double *y1, double *k7,
                       double *tau_out)
{
    double lo = 0.0, hi = h, glo = g0, ghi = g1, tau = h;
    int side = 0;
    for (int it = 0; it < max_it && ghi < -tol; it++) {
        tau = (lo * ghi - hi * glo) / (ghi - glo);
        if (!(tau > lo && tau < hi)) tau = 0.5 * (lo + hi);
        double err, gv;
        CH_TRY(chute_i_pm_dp5(p, t, y, k1, tau, y1, k7, &err));
        CH_TRY(fn(p, ctx, t + tau, y1, &gv));
        if (two_sided ? fabs(gv) <= tol : gv <= 0.0 && gv >= -tol) break;
        if (gv > 0.0) {
            lo = tau, glo = gv;
            if (side > 0) ghi *= 0.5;
            side = 1;
        } else {
            hi = tau, ghi = gv;
            if (side < 0) glo *= 0.5;
            side = -1;
        }
        if (hi - lo <= 1e-15 * (1.0 + fabs(t))) {
            /* the bracket closed: its far end has crossed */
            if (tau != hi) CH_TRY(chute_i_pm_dp5(p, t, y, k1, hi, y1, k7, &err));
            tau = hi;
            break;
        }
    }
    *tau_out = tau;
    return CHUTE_OK;
}

static int trigger_event(pm *p, const void *ctx, double t, const double *y1, double *g)
{
    (void)ctx;
    return trigger_g(p, t, y1, g);
}

/* An event a step may end on: the landing (b = -1), drag point b (0, 1) reaching its zone's
 * boundary zb in direction dir, or the payload reaching the next stage's trigger altitude
 * (b = 2). */
typedef struct pm_event {
    int b, dir;
    double zb;
} pm_event;

/* Altitude of the event's point past its target (> 0: crossed). */
static double past(const pm *p, const pm_event *e, const double *y)
{
    double z = y[2] + (e->b == 1 ? p->h : 0.0);
    return e->dir < 0 ? e->zb - z : z - e->zb;
}

/* The events of the next step from y (k1 its derivative): the earliest predicted within h. */
static double predict(const pm *p, const double *y, const double *k1, double h, pm_event *ev)
{
    const chute_sim *s = p->s;
    double best = HUGE_VAL;
    pm_event e = {-1, -1, s->ground};
    double tau;
    if (!s->terrain) { /* a terrain's crossing is found after the step (locate_terrain) */
        tau = chute_i_crossing_time(y[2], y[5], k1[5], s->ground, -1, h);
        if (tau < best) {
            best = tau;
            *ev = e;
        }
    }
    const chute_i_stage *g = next_stage(p);
    if (g && chute_i_trigger_is_z(g->trigger)) {
        double zb = chute_i_stage_trigger_z(s, s->st.next);
        tau = chute_i_crossing_time(y[2], y[5], k1[5], zb, -1, h);
        if (tau < best) {
            best = tau;
            *ev = (pm_event){2, -1, zb};
        }
    }
    for (int b = 0; p->zoned && b < 2; b++) {
        if (b == 1 && p->staged && s->st.phase == CH_PHASE_PACKED) continue; /* no canopy drag yet */
        double z = y[2] + (b ? p->h : 0.0);
        int dir = y[5] < 0.0 ? -1 : 1;
        double zb = dir < 0 ? p->zlo[b] : p->zhi[b];
        if (!isfinite(zb)) continue;
        tau = chute_i_crossing_time(z, y[5], k1[5], zb, dir, h);
        if (tau < best) {
            best = tau;
            e.b = b;
            e.dir = dir;
            e.zb = zb;
            *ev = e;
        }
    }
    return best;
}

/*
 * Landing on a terrain: g = z - h(x, y) of the payload (chute_i_terrain_gap), located by
 * locate_root to |g| <= PM_TERRAIN_TOL.
 */
#define PM_TERRAIN_TOL 1e-9
static int terrain_event(pm *p, const void *ctx, double t, const double *y1, double *g)
{
    (void)ctx, (void)t;
    return chute_i_terrain_gap(p->s, y1, g, NULL);
}

/*
 * The Taylor step onto a zone boundary or a stage altitude (at most PM_TAYLOR_REACH) took the
 * payload below the terrain: back along that same quadratic motion (k1 = f at y) to g = 0,
 * by Newton in the time offset. *t, y move there.
 */
static int land_back(pm *p, double *t, double *y, const double *k1)
{
    double y0[6], dtc = 0.0, g, rate;
    memcpy(y0, y, sizeof y0);
    for (int it = 0; it < 50; it++) {
        CH_TRY(chute_i_terrain_gap(p->s, y, &g, &rate));
        if (fabs(g) <= PM_TERRAIN_TOL || !(rate < 0.0)) break;
        dtc -= g / rate;
        for (int k = 0; k < 3; k++) {
            y[k] = y0[k] + (y0[3 + k] + 0.5 * k1[3 + k] * dtc) * dtc;
            y[3 + k] = y0[3 + k] + k1[3 + k] * dtc;
        }
    }
    *t += dtc;
    return CHUTE_OK;
}

/* Moves each drag point into the zone of its altitude if it is outside its locked one by
 * more than PM_ZONE_SLACK (a crossing the predictor missed, or the run's start). */
static int resync_zones(pm *p, const double *y)
{
    if (!p->zoned) return 0;
    const chute_wind *w = p->s->wind;
    int changed = 0;
    for (int b = 0; b < 2; b++) {
        double z = y[2] + (b ? p->h : 0.0), slack = PM_ZONE_SLACK * p->s->pm_atol;
        for (;;) {
            if (z < p->zlo[b] - slack && p->zone[b] + 1 < w->nzones) chute_i_pm_set_zone(p, b, p->zone[b] + 1);
            else if (z > p->zhi[b] + slack && p->zone[b] > 0) chute_i_pm_set_zone(p, b, p->zone[b] - 1);
            else break;
            changed = 1;
        }
    }
    return changed;
}

int chute_i_pm_run(chute_sim *s, double dt, double t_max)
{
    CH_TRY(chute_i_stages_check(s, t_max));
    pm p;
    setup(&p, s);
    double t = s->t, y[6], k1[6], y1[6], k7[6];
    memcpy(y, s->y, sizeof y);
    s->max_alpha_deg = 0.0;
    int rc = p.staged ? stages_begin(&p, t, y, k1) : CHUTE_OK;
    if (rc == CHUTE_OK) rc = chute_i_pm_rhs(&p, t, y, k1);
    if (rc != CHUTE_OK) return rc;
    put_state(&p, t, y);
    chute_i_pm_peaks_sample(&p, t, y);
    CH_TRY(chute_i_sim_record(s, 1, 1));
    const double t0 = t;
    const double rec_dt = grid_interval(s->rec_interval, dt), buf_dt = grid_interval(s->buf_interval, dt);
    const double prog_dt = grid_interval(s->prog_interval, dt);
    double k_rec = 1.0, k_buf = 1.0, k_prog = 1.0;
    double h = PM_H0;
    uint64_t steps = 0;
    double gy = 0.0; /* with a terrain: g = z - h(x, y) at y */
    if (s->terrain) CH_TRY(chute_i_terrain_gap(s, y, &gy, NULL));
    int landed = s->terrain ? gy <= 0.0 : y[2] <= s->ground;
    while (!landed) {
        if (chute_i_sim_interrupted(s)) {
            put_state(&p, t, y);
            return CHUTE_E_CANCELLED;
        }
        if (!(t < t_max)) {
            put_state(&p, t, y);
            chute_i_sim_progress(s); /* the end of the run: its answer no longer matters */
            return chute_i_fail(&s->err, CHUTE_E_TIME_LIMIT,
                                "the payload had not landed at t_max = %g s (altitude %.6g m above ground)", t_max,
                                s->terrain ? gy : y[2] - s->ground);
        }
        if (++steps > s->max_steps) {
            put_state(&p, t, y);
            return chute_i_fail(&s->err, CHUTE_E_TIME_LIMIT,
                                "model 3dof: more than sim.max_steps = %llu steps at t = %.6g s",
                                (unsigned long long)s->max_steps, t);
        }
        if (resync_zones(&p, y)) {
            rc = chute_i_pm_rhs(&p, t, y, k1);
            if (rc != CHUTE_OK) {
                put_state(&p, t, y);
                return rc;
            }
        }
        /* Cut at the time limit, the next record instant, the next stage's time trigger, the
         * end of a fill and the predicted event. */
        double t_rec = s->rec_fn ? t0 + k_rec * rec_dt : HUGE_VAL, t_buf = s->buf ? t0 + k_buf * buf_dt : HUGE_VAL;
        const chute_i_stage *stg = next_stage(&p);
        int timed = stg && chute_i_trigger_is_time(stg->trigger);
        double t_trig = timed ? chute_i_stage_trigger_time(s, s->st.next) : HUGE_VAL;
        double t_kink = p.staged ? chute_i_fill_next_kink(s, t) : HUGE_VAL;
        double t_cut = t_max < t_rec ? t_max : t_rec;
        if (t_buf < t_cut) t_cut = t_buf;
        if (t_trig < t_cut) t_cut = t_trig;
        if (t_kink < t_cut) t_cut = t_kink;
        double g0 = 0.0;
        int state_trigger = stg && !chute_i_trigger_is_time(stg->trigger) && !chute_i_trigger_is_z(stg->trigger);
        if (state_trigger && (rc = trigger_g(&p, t, y, &g0)) != CHUTE_OK) {
            put_state(&p, t, y);
            return rc;
        }
        double hs = h;
        int cut = 0;
        if (t + hs >= t_cut) {
            hs = t_cut - t;
            cut = 1;
        }
        if (s->terrain) {
            /* Not over a crossing: g falls at most at |v_z| + S |v_h| (S: the terrain's slope
             * bound), so a step of g / that cannot reach the terrain; the body gets within one
             * cell's travel of it by such steps, and the step that lands is at least that. */
            double vh = hypot(y[3], y[4]) + hypot(k1[3], k1[4]) * hs, vz = fabs(y[5]) + fabs(k1[5]) * hs;
            double safe = gy / (vz + chute_i_terrain_slope_max(s->terrain) * vh);
            double floor_h = chute_i_terrain_cell(s->terrain) / (vh + vz);
            double hcap = safe > floor_h ? safe : floor_h;
            if (hs > hcap) {
                hs = hcap;
                cut = 0;
            }
        }
        pm_event ev = {-1, -1, 0.0};
        double tau = predict(&p, y, k1, hs, &ev);
        int has_ev = tau <= hs;
        if (has_ev) hs = tau;
        double err;
        rc = chute_i_pm_dp5(&p, t, y, k1, hs, y1, k7, &err);
        if (rc != CHUTE_OK) {
            put_state(&p, t, y);
            return rc;
        }
        if (!(err <= 1.0)) {
            steps--;
            double f = err > 0.0 ? 0.9 * inv_root5(err) : 0.2; /* NaN: the smallest factor */
            h = hs * (f < 0.2 ? 0.2 : f);
            if (!(h > 1e-12 * (1.0 + fabs(t)))) {
                put_state(&p, t, y);
                return chute_i_fail(&s->err, CHUTE_E_DIVERGED,
                                    "model 3dof: the step fell below %.3g s at t = %.6g s (non-finite or stiff state)",
                                    h, t);
            }
            continue;
        }
        /* Events at the step's end: any crossed (its point past the target by more than
         * PM_EVENT_TOL: the predictor missed it) and the predicted one; the earliest by a
         * linear estimate is the step's end, within PM_EVENT_TOL of its target: where it is
         * not, Newton on re-integrated steps from this step's start puts it there. */
        pm_event cand[4];
        int nc = 0;
        if (has_ev) cand[nc++] = ev;
        if (!s->terrain && y1[2] < s->ground - PM_EVENT_TOL) cand[nc++] = (pm_event){-1, -1, s->ground};
        for (int b = 0; p.zoned && b < 2; b++) {
            double z1 = y1[2] + (b ? p.h : 0.0);
            if (z1 < p.zlo[b] - PM_EVENT_TOL) cand[nc++] = (pm_event){b, -1, p.zlo[b]};
            else if (z1 > p.zhi[b] + PM_EVENT_TOL) cand[nc++] = (pm_event){b, 1, p.zhi[b]};
        }
        /* A dynamic-pressure or speed trigger crossed inside the step: the step ends there. */
        int fire_now = 0;
        double hstep = hs;
        if (state_trigger) {
            double g1;
            rc = trigger_g(&p, t + hs, y1, &g1);
            if (rc == CHUTE_OK && g0 > 0.0 && g1 <= 0.0) {
                rc = locate_root(&p, trigger_event, stg, t, y, k1, hs, g0, g1, 1e-9 * (1.0 + fabs(stg->value)), 0, 60,
                                 y1, k7, &hstep);
                fire_now = 1;
                nc = 0;
                cut = 0;
            }
            if (rc != CHUTE_OK) {
                put_state(&p, t, y);
                return rc;
            }
        }
        double best = HUGE_VAL;
        has_ev = 0;
        for (int i = 0; i < nc; i++) {
            double zoff = cand[i].b == 1 ? p.h : 0.0, z0 = y[2] + zoff, z1 = y1[2] + zoff;
            double est = z0 != z1 ? (z0 - cand[i].zb) / (z0 - z1) : 1.0;
            if (est < best) {
                best = est;
                ev = cand[i];
                has_ev = 1;
            }
        }
        if (has_ev && fabs(past(&p, &ev, y1)) > PM_TAYLOR_REACH) {
            rc = chute_i_pm_locate(&p, t, y, k1, hs, ev.b == 1 ? p.h : 0.0, ev.zb, ev.dir, PM_TAYLOR_REACH, y1, k7,
                                   &hstep);
            if (rc != CHUTE_OK) {
                put_state(&p, t, y);
                return rc;
            }
        }
        if (s->terrain) {
            /* The terrain crossed inside the (possibly shortened) step: the landing, first. */
            double g1;
            rc = chute_i_terrain_gap(s, y1, &g1, NULL);
            if (rc == CHUTE_OK && g1 <= 0.0) rc = locate_root(&p, terrain_event, NULL, t, y, k1, hstep, gy, g1, PM_TERRAIN_TOL, 1, 100, y1, k7,
                                                        &hstep);
            if (rc != CHUTE_OK) {
                put_state(&p, t, y);
                return rc;
            }
            if (g1 <= 0.0) {
                s->counter[CHUTE_COUNTER_STEPS]++;
                t += hstep;
                memcpy(y, y1, sizeof y);
                landed = 1;
                break;
            }
        }
        if (has_ev) cut = 0; /* the record instant was not reached */
        s->counter[CHUTE_COUNTER_STEPS]++;
        chute_i_pm_peaks_step(&p, t, y, k1, hstep, y1, k7); /* peaks inside an opening's step */
        t = cut ? t_cut : t + hstep; /* a cut instant exactly (t + h may miss it by an ulp) */
        memcpy(y, y1, sizeof y);
        memcpy(k1, k7, sizeof k1);
        /* Next step: the controller's answer to this step's error (a cut step keeps h). */
        double f = err > 0.0 ? 0.9 * inv_root5(err) : 5.0;
        if (!cut && !has_ev) h = hs * (f > 5.0 ? 5.0 : f);
        if (has_ev) {
            /* The last PM_TAYLOR_REACH or less to the event, forward or back, by a Taylor step
             * of the locked zone's motion (k1 = f at the step's end): its point ends on the
             * target. The step is ~1e-3 s, its error j dt^3 / 6 in position ~1e-10 m. */
            double g = y[2] + (ev.b == 1 ? p.h : 0.0) - ev.zb, dtc = -g / y[5];
            dtc = -g / (y[5] + 0.5 * k1[5] * dtc);
            t += dtc;
            for (int k = 0; k < 3; k++) {
                y[k] += (y[3 + k] + 0.5 * k1[3 + k] * dtc) * dtc;
                y[3 + k] += k1[3 + k] * dtc;
            }
            y[2] = ev.zb - (ev.b == 1 ? p.h : 0.0);
        }
        if (has_ev && ev.b < 0) {
            y[2] = s->ground;
            landed = 1;
            break;
        }
        if (has_ev && ev.b < 2) {
            /* The point moves to the next zone: the wind jumps, f(t, y) with it. */
            chute_i_pm_set_zone(&p, ev.b, ev.dir < 0 ? p.zone[ev.b] + 1 : p.zone[ev.b] - 1);
            rc = chute_i_pm_rhs(&p, t, y, k1);
            if (rc != CHUTE_OK) {
                put_state(&p, t, y);
                return rc;
            }
        }
        if (s->terrain && has_ev) {
            rc = chute_i_terrain_gap(s, y, &gy, NULL);
            if (rc == CHUTE_OK && gy <= 0.0) rc = land_back(&p, &t, y, k1);
            if (rc != CHUTE_OK) {
                put_state(&p, t, y);
                return rc;
            }
            if (gy <= 0.0) {
                landed = 1;
                break;
            }
        }
        size_t fired_before = s->st.next;
        if (p.staged) {
            /* A stage whose instant this is fires (and any after it that holds at once). */
            chute_i_stages_fill_end(s, t, y[2]);
            int fired = 0;
            if (fire_now || (has_ev && ev.b == 2) || (cut && t >= t_trig - 1e-9)) rc = fire_ready(&p, t, y, k1, &fired);
            if (rc != CHUTE_OK) {
                put_state(&p, t, y);
                return rc;
            }
            if (fired) chute_i_stages_fill_end(s, t, y[2]);
        }
        if (p.staged && s->st.next != fired_before) chute_i_peaks_break(&s->pk); /* the loads jumped */
        /* The step's end, after a stage that fired there. The last evaluation was f(t, y) = k1
         * (the step's own, a zone change's or the firing's) unless a stage's altitude was
         * reached without firing (the Taylor step moved y): then one evaluation of its own. */
        int fired_here = p.staged && s->st.next != fired_before;
        if (has_ev && ev.b == 2 && !fired_here) chute_i_pm_peaks_sample(&p, t, y);
        else chute_i_pm_peaks_sample_at(&p, t, y, k1);
        if (s->terrain && (rc = chute_i_terrain_gap(s, y, &gy, NULL)) != CHUTE_OK) {
            put_state(&p, t, y);
            return rc;
        }
        chute_i_geo_step(s, y, t); /* the accepted step's end: the geographic track follows */
        int to_fn = cut && s->rec_fn && t >= t_rec, to_buf = cut && s->buf && t >= t_buf;
        int prog_due = s->prog_fn && t >= t0 + k_prog * prog_dt;
        if (to_fn || to_buf || prog_due) {
            put_state(&p, t, y); /* what the watchers read */
            if (to_fn) k_rec += 1.0;
            if (to_buf) k_buf += 1.0;
            if (to_fn || to_buf) CH_TRY(chute_i_sim_record(s, to_buf, to_fn));
            if (prog_due) {
                while (t >= t0 + k_prog * prog_dt) k_prog += 1.0;
                CH_TRY(chute_i_sim_progress(s));
            }
        }
    }
    chute_i_pm_peaks_sample(&p, t, y);
    put_state(&p, t, y);
    s->landed = 1;
    s->land_t = t;
    v3_copy(s->land_pos, y);
    v3_copy(s->land_vel, y + 3);
    CH_TRY(chute_i_sim_landing_ground(s));
    rc = chute_i_sim_record(s, 1, 1);
    if (rc == CHUTE_OK) chute_i_sim_progress(s); /* the end of the run: its answer no longer matters */
    return rc;
}

int chute_i_pm_set_tolerance(chute_sim *s, double rtol, double atol)
{
    if (!s || !(rtol > 0.0 && rtol < 1.0) || !(atol > 0.0 && isfinite(atol))) return CHUTE_E_INVALID_ARG;
    s->pm_rtol = rtol;
    s->pm_atol = atol;
    return CHUTE_OK;
}

/* ---------------------------------------------------------------- the model's table */

/* The point mass needs the canopy's drag and added mass. */
static int check3(chute_sim *s)
{
    if (!s->canopy)
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                            "model 3dof needs a canopy: this simulation's riser ends at a fixed anchor");
    return CHUTE_OK;
}

static int run3(chute_sim *s, double dt, double t_max)
{
    CH_TRY(chute_i_sim_run_start(s));
    return chute_i_pm_run(s, dt, t_max);
}

/* No lines, no line mode to keep stable: the auto step's analysis (half the cost of a 3-DOF
 * Monte Carlo sample) would only set the record grid; the default sets it. */
static int auto_step3(chute_sim *s, double *dt)
{
    (void)s;
    *dt = chute_i_param_default(CHUTE_PARAM_SIM_STEP);
    return CHUTE_OK;
}

/* Dormand-Prince sets its own steps by accuracy (dt is the grid of the record rows): no
 * chute_sim_step, no halving. A step is about a second of flight and a fraction of a
 * microsecond: a Monte Carlo cancel polled at the 6-DOF's interval would be polled every
 * step (3 % of a sample); every 30 s of flight keeps a cancel within microseconds. */
const chute_i_model_ops chute_i_model_3dof = {
    .check = check3, .run = run3, .advance = NULL, .auto_step = auto_step3, .halves = 0, .min_poll_s = 30.0,
};
