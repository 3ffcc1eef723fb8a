/*
 * The 3-DOF point-mass model (docs/model.md, "3-DOF point-mass model", Eqs. 3D.1-3D.4) and
 * its integrator, for chute_sim_run_to_landing when the simulation's model is
 * CHUTE_MODEL_3DOF.
 *
 * The system is one point mass at the payload's mass centre: the payload, the canopy and a
 * massive confluence point. Two drag points: the canopy's C_T(0) S0 acts at the canopy's
 * height above the payload (fixed at the run's start; it decides when the canopy meets each
 * gust zone, which the 6-DOF model shows), the payload's C_D A at the payload. The ODE is
 * smooth and not stiff, so an embedded Dormand-Prince 5(4) pair sets the step by accuracy.
 * The wind is discontinuous at gust-zone boundaries: as in the 6-DOF stepper each drag point
 * is locked in its zone during a step, and a step whose end has a point outside its zone is
 * cut to the crossing, located by Newton on re-integrated steps from the step's start; the
 * point then moves to the next zone. The landing (payload at the ground altitude) is located
 * the same way. Record rows fall on the 6-DOF model's grid (intervals rounded to whole dt):
 * steps are cut at those instants.
 */
#include <string.h>
#include "atmosphere_density.h"
#include "sim_internal.h"
#include "vec3.h"

/* A step that ends on an event (a zone boundary, the ground) is cut where the event is
 * predicted (quadratic in time from the step's start). If its point then ends within
 * PM_TAYLOR_REACH (100 position tolerances, 10 cm at the default) of the target, a Taylor
 * step puts it there; farther, Newton on re-integrated steps first. A point past a boundary
 * by more than PM_EVENT_TOL at a step's end crossed it unpredicted. A point is moved to the zone of its altitude only when it is past its locked zone by
 * more than PM_ZONE_SLACK times that (the predictor and the check at the step's end missed). */
#define PM_EVENT_TOL (s->pm_atol)
#define PM_TAYLOR_REACH (100.0 * s->pm_atol)
#define PM_ZONE_SLACK 10.0
#define PM_H0 0.01 /* first trial step, s: the controller adapts it within a few steps */

typedef struct pm {
    chute_sim *s;
    double m;             /* true mass: payload + canopy (+ massive confluence point) */
    double ma_geo;        /* pi D0^3 / 12: the canopy's enclosed air per unit density (Eq. 3) */
    double k_lat, k_ax;   /* the canopy's added-mass factors */
    double cda_c, cda_p;  /* drag areas: canopy C_T(0) S0 (scaled), payload C_D A */
    double h;             /* height of the canopy's drag point above the payload */
    int zoned;
    size_t zone[2];       /* gust zone each drag point (payload, canopy) is locked in */
    double drag_c, wind_p[3]; /* diagnostics of the last evaluation */
    chute_i_rho_anchor rho_anchor[2]; /* density near each drag point (atmosphere_density.h) */
} pm;

static int density(pm *p, int b, double z, double *rho)
{
    if (chute_i_atmosphere_density_near(p->s->atm, z, &p->rho_anchor[b], rho) != CHUTE_OK)
        return chute_i_fail(&p->s->err, CHUTE_E_DIVERGED, "altitude %g m is outside the atmosphere model", z);
    return CHUTE_OK;
}

static int wind(pm *p, int b, const double pos[3], double t, double w[3])
{
    const chute_wind *wd = p->s->wind;
    if (!wd) {
        v3_set(w, 0, 0, 0);
        return CHUTE_OK;
    }
    int rc = p->zoned ? chute_i_wind_eval_zone(wd, pos, t, p->zone[b], w) : chute_i_wind_eval(wd, pos, t, w);
    if (rc != CHUTE_OK)
        return chute_i_fail(&p->s->err, rc, "the wind field failed for the %s at (%.6g, %.6g, %.6g) m, t = %.6g s",
                            b ? "canopy" : "payload", pos[0], pos[1], pos[2], t);
    return CHUTE_OK;
}

/* Eqs. 3D.1-3D.3: y = (r, v) of the payload's mass centre. */
static int rhs(pm *p, double t, const double *y, double *dy)
{
    chute_sim *s = p->s;
    s->counter[CHUTE_COUNTER_RHS_EVALUATIONS]++;
    double pc[3] = {y[0], y[1], y[2] + p->h};
    double rho_p, rho_c, wp[3], wc[3];
    CH_TRY(density(p, 0, y[2], &rho_p));
    if (p->h > 0.0) CH_TRY(density(p, 1, pc[2], &rho_c));
    else rho_c = rho_p;
    CH_TRY(wind(p, 0, y, t, wp));
    CH_TRY(wind(p, 1, pc, t, wc));
    double vp[3], vc[3];
    v3_sub(vp, y + 3, wp);
    v3_sub(vc, y + 3, wc);
    double fc = 0.5 * rho_c * p->cda_c * v3_norm(vc), fp = 0.5 * rho_p * p->cda_p * v3_norm(vp);
    double F[3];
    for (int k = 0; k < 3; k++) F[k] = -fc * vc[k] - fp * vp[k];
    F[2] -= p->m * s->g;
    double ma = p->ma_geo * rho_c;
    v3_copy(dy, y + 3);
    dy[3] = F[0] / (p->m + p->k_lat * ma);
    dy[4] = F[1] / (p->m + p->k_lat * ma);
    dy[5] = F[2] / (p->m + p->k_ax * ma);
    p->drag_c = fc * v3_norm(vc);
    v3_copy(p->wind_p, wp);
    return CHUTE_OK;
}

/* ---------------------------------------------------------------- Dormand-Prince 5(4) */

/*
 * One step of h from (t, y) with k1 = f(t, y): the 5th-order solution y1, k7 = f(t + h, y1)
 * (the next step's k1: first same as last) and the error estimate's norm (<= 1 accepted).
 */
static int dp5(pm *p, double t, const double *y, const double *k1, double h, double *y1, double *k7, double *err)
{
    double k2[6], k3[6], k4[6], k5[6], k6[6], yt[6];
    for (int i = 0; i < 6; i++) yt[i] = y[i] + h * (1.0 / 5.0) * k1[i];
    CH_TRY(rhs(p, t + h / 5.0, yt, k2));
    for (int i = 0; i < 6; i++) yt[i] = y[i] + h * (3.0 / 40.0 * k1[i] + 9.0 / 40.0 * k2[i]);
    CH_TRY(rhs(p, t + 3.0 * h / 10.0, yt, k3));
    for (int i = 0; i < 6; i++) yt[i] = y[i] + h * (44.0 / 45.0 * k1[i] - 56.0 / 15.0 * k2[i] + 32.0 / 9.0 * k3[i]);
    CH_TRY(rhs(p, t + 4.0 * h / 5.0, yt, k4));
    for (int i = 0; i < 6; i++)
        yt[i] = y[i] + h * (19372.0 / 6561.0 * k1[i] - 25360.0 / 2187.0 * k2[i] + 64448.0 / 6561.0 * k3[i] -
                            212.0 / 729.0 * k4[i]);
    CH_TRY(rhs(p, t + 8.0 * h / 9.0, yt, k5));
    for (int i = 0; i < 6; i++)
        yt[i] = y[i] + h * (9017.0 / 3168.0 * k1[i] - 355.0 / 33.0 * k2[i] + 46732.0 / 5247.0 * k3[i] +
                            49.0 / 176.0 * k4[i] - 5103.0 / 18656.0 * k5[i]);
    CH_TRY(rhs(p, t + h, yt, k6));
    for (int i = 0; i < 6; i++)
        y1[i] = y[i] + h * (35.0 / 384.0 * k1[i] + 500.0 / 1113.0 * k3[i] + 125.0 / 192.0 * k4[i] -
                            2187.0 / 6784.0 * k5[i] + 11.0 / 84.0 * k6[i]);
    CH_TRY(rhs(p, t + h, y1, k7));
    const chute_sim *s = p->s;
    double e = 0.0;
    for (int i = 0; i < 6; i++) {
        double d = h * (71.0 / 57600.0 * k1[i] - 71.0 / 16695.0 * k3[i] + 71.0 / 1920.0 * k4[i] -
                        17253.0 / 339200.0 * k5[i] + 22.0 / 525.0 * k6[i] - 1.0 / 40.0 * k7[i]);
        double a = fabs(y[i]) > fabs(y1[i]) ? fabs(y[i]) : fabs(y1[i]);
        double r = fabs(d) / (s->pm_atol + s->pm_rtol * a);
        if (!(r <= e)) e = r; /* a NaN propagates */
    }
    *err = e;
    return CHUTE_OK;
}

/*
 * The step of h from (t, y, k1) ended at y1 with drag point zoff above the payload short of
 * or past altitude target (moving in direction dir) by more than tol: re-integrate from the
 * step's start to the sub-step tau whose end is within tol of it (Newton on tau, dz/dtau =
 * v_z, safeguarded by bisection once the crossing is bracketed). y1, k7 and *tau get that
 * sub-step's result.
 */
static int locate(pm *p, double t, const double *y, const double *k1, double h, double zoff, double target, int dir,
                  double tol, double *y1, double *k7, double *tau_out)
{
    double lo = 0.0, hi = HUGE_VAL, tau = h;
    for (int it = 0; it < 40; it++) {
        double g = y1[2] + zoff - target, gd = dir < 0 ? -g : g; /* gd > 0: past the target */
        if (fabs(g) <= tol) break;
        if (gd > 0.0) hi = tau;
        else lo = tau;
        double nt = y1[5] != 0.0 ? tau - g / y1[5] : -1.0;
        if (!(nt > lo && nt < hi)) nt = isfinite(hi) ? 0.5 * (lo + hi) : 2.0 * tau;
        if (isfinite(hi) && hi - lo <= 1e-15 * (1.0 + fabs(t))) break;
        tau = nt;
        double err;
        CH_TRY(dp5(p, t, y, k1, tau, y1, k7, &err));
    }
    *tau_out = tau;
    return CHUTE_OK;
}

/* ---------------------------------------------------------------- the run */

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
    v3_copy(s->wind_payload, p->wind_p);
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
    p->h = h > 0.0 ? h : 0.0;
    p->zoned = s->wind && chute_i_wind_has_zones(s->wind);
    if (p->zoned) {
        p->zone[0] = chute_i_wind_zone_of(s->wind, s->y[2]);
        p->zone[1] = chute_i_wind_zone_of(s->wind, s->y[2] + p->h);
    }
    return CHUTE_OK;
}

/*
 * Smallest tau in (0, h] at which z0 + v tau + a tau^2 / 2 reaches zb moving in direction
 * dir (-1 down, +1 up), or HUGE_VAL (the 6-DOF stepper's zone predictor, sim_events.c).
 */
static double crossing_time(double z0, double v, double a, double zb, int dir, double h)
{
    double c = z0 - zb;
    if (dir * c >= 0.0) return HUGE_VAL;
    double roots[2];
    int n = 0;
    if (fabs(a) * h < 1e-9 * fabs(v)) {
        if (v != 0.0) roots[n++] = -c / v;
    } else {
        double disc = v * v - 2.0 * a * c;
        if (disc < 0.0) return HUGE_VAL;
        double sq = sqrt(disc);
        roots[n++] = (-v - sq) / a;
        roots[n++] = (-v + sq) / a;
    }
    double best = HUGE_VAL;
    for (int i = 0; i < n; i++)
        if (roots[i] > 0.0 && roots[i] <= h && roots[i] < best && dir * (v + a * roots[i]) > 0.0) best = roots[i];
    return best;
}

/* An event a step may end on: the landing (b = -1) or drag point b reaching its zone's
 * boundary zb in direction dir. */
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
    double tau = crossing_time(y[2], y[5], k1[5], s->ground, -1, h);
    if (tau < best) {
        best = tau;
        *ev = e;
    }
    for (int b = 0; p->zoned && b < 2; b++) {
        double z = y[2] + (b ? p->h : 0.0), below, above;
        chute_i_wind_zone_bounds(s->wind, p->zone[b], &below, &above);
        int dir = y[5] < 0.0 ? -1 : 1;
        double zb = dir < 0 ? below : above;
        if (!isfinite(zb)) continue;
        tau = crossing_time(z, y[5], k1[5], zb, dir, h);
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

/* Moves each drag point into the zone of its altitude if it is outside its locked one by
 * more than PM_ZONE_SLACK (a crossing the predictor missed, or the run's start). */
static int resync_zones(pm *p, const double *y)
{
    if (!p->zoned) return 0;
    const chute_wind *w = p->s->wind;
    int changed = 0;
    for (int b = 0; b < 2; b++) {
        double z = y[2] + (b ? p->h : 0.0), below, above;
        for (;;) {
            chute_i_wind_zone_bounds(w, p->zone[b], &below, &above);
            double slack = PM_ZONE_SLACK * p->s->pm_atol;
            if (z < below - slack && p->zone[b] + 1 < w->nzones) p->zone[b]++;
            else if (z > above + slack && p->zone[b] > 0) p->zone[b]--;
            else break;
            changed = 1;
        }
    }
    return changed;
}

int chute_i_pm_run(chute_sim *s, double dt, double t_max)
{
    if (s->staged)
        return chute_i_fail(&s->err, CHUTE_E_UNSUPPORTED,
                            "model 3dof does not support deployment stages (%zu set): use model 6dof, or clear the "
                            "stages",
                            s->nstages);
    pm p;
    setup(&p, s);
    double t = s->t, y[6], k1[6], y1[6], k7[6];
    memcpy(y, s->y, sizeof y);
    s->max_alpha_deg = 0.0;
    int rc = rhs(&p, t, y, k1);
    if (rc != CHUTE_OK) return rc;
    put_state(&p, t, y);
    CH_TRY(chute_i_sim_record(s, 1, 1));
    const double t0 = t;
    const double rec_dt = grid_interval(s->rec_interval, dt), buf_dt = grid_interval(s->buf_interval, dt);
    const double prog_dt = grid_interval(s->prog_interval, dt);
    double k_rec = 1.0, k_buf = 1.0, k_prog = 1.0;
    double h = PM_H0;
    uint64_t steps = 0;
    int landed = y[2] <= s->ground;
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
                                y[2] - s->ground);
        }
        if (++steps > s->max_steps) {
            put_state(&p, t, y);
            return chute_i_fail(&s->err, CHUTE_E_TIME_LIMIT,
                                "model 3dof: more than sim.max_steps = %llu steps at t = %.6g s",
                                (unsigned long long)s->max_steps, t);
        }
        if (resync_zones(&p, y)) {
            rc = rhs(&p, t, y, k1);
            if (rc != CHUTE_OK) {
                put_state(&p, t, y);
                return rc;
            }
        }
        /* Cut at the time limit, the next record instant and the predicted event. */
        double t_rec = s->rec_fn ? t0 + k_rec * rec_dt : HUGE_VAL, t_buf = s->buf ? t0 + k_buf * buf_dt : HUGE_VAL;
        double t_cut = t_max < t_rec ? t_max : t_rec;
        if (t_buf < t_cut) t_cut = t_buf;
        double hs = h;
        int cut = 0;
        if (t + hs >= t_cut) {
            hs = t_cut - t;
            cut = 1;
        }
        pm_event ev = {-1, -1, 0.0};
        double tau = predict(&p, y, k1, hs, &ev);
        int has_ev = tau <= hs;
        if (has_ev) hs = tau;
        double err;
        rc = dp5(&p, t, y, k1, hs, y1, k7, &err);
        if (rc != CHUTE_OK) {
            put_state(&p, t, y);
            return rc;
        }
        if (!(err <= 1.0)) {
            steps--;
            double f = err > 0.0 ? 0.9 * pow(err, -0.2) : 0.2; /* NaN: the smallest factor */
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
        if (y1[2] < s->ground - PM_EVENT_TOL) cand[nc++] = (pm_event){-1, -1, s->ground};
        for (int b = 0; p.zoned && b < 2; b++) {
            double z1 = y1[2] + (b ? p.h : 0.0), below, above;
            chute_i_wind_zone_bounds(s->wind, p.zone[b], &below, &above);
            if (z1 < below - PM_EVENT_TOL) cand[nc++] = (pm_event){b, -1, below};
            else if (z1 > above + PM_EVENT_TOL) cand[nc++] = (pm_event){b, 1, above};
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
        double hstep = hs;
        if (has_ev && fabs(past(&p, &ev, y1)) > PM_TAYLOR_REACH) {
            rc = locate(&p, t, y, k1, hs, ev.b == 1 ? p.h : 0.0, ev.zb, ev.dir, PM_TAYLOR_REACH, y1, k7, &hstep);
            if (rc != CHUTE_OK) {
                put_state(&p, t, y);
                return rc;
            }
        }
        if (has_ev) cut = 0; /* the record instant was not reached */
        s->counter[CHUTE_COUNTER_STEPS]++;
        t += hstep;
        memcpy(y, y1, sizeof y);
        memcpy(k1, k7, sizeof k1);
        if (p.drag_c > s->max_riser) {
            s->max_riser = p.drag_c;
            s->max_riser_t = t;
        }
        /* Next step: the controller's answer to this step's error (a cut step keeps h). */
        double f = err > 0.0 ? 0.9 * pow(err, -0.2) : 5.0;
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
        if (has_ev) {
            /* The point moves to the next zone: the wind jumps, f(t, y) with it. */
            p.zone[ev.b] = ev.dir < 0 ? p.zone[ev.b] + 1 : p.zone[ev.b] - 1;
            rc = rhs(&p, t, y, k1);
            if (rc != CHUTE_OK) {
                put_state(&p, t, y);
                return rc;
            }
        }
        if (cut || s->prog_fn) {
            put_state(&p, t, y);
            if (cut) {
                int to_fn = s->rec_fn && t >= t_rec, to_buf = s->buf && t >= t_buf;
                if (to_fn) k_rec += 1.0;
                if (to_buf) k_buf += 1.0;
                CH_TRY(chute_i_sim_record(s, to_buf, to_fn));
            }
            if (s->prog_fn && t >= t0 + k_prog * prog_dt) {
                while (t >= t0 + k_prog * prog_dt) k_prog += 1.0;
                CH_TRY(chute_i_sim_progress(s));
            }
        }
    }
    put_state(&p, t, y);
    s->landed = 1;
    s->land_t = t;
    v3_copy(s->land_pos, y);
    v3_copy(s->land_vel, y + 3);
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
