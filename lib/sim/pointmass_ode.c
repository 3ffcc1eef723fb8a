/*
 * The 3-DOF point mass's evaluation in the general case (stages, a wind field, any
 * atmosphere: chute_i_pm_rhs in pointmass_internal.h is the common case's) and its
 * integrator's step: the Dormand-Prince 5(4) pair, and the re-integration that puts a drag
 * point on an altitude (docs/model.md, "3-DOF point-mass model"; pointmass.c runs them).
 *
 * Calls: inflation.c (the drag areas), the atmosphere and wind models. Called by pointmass.c
 * and pointmass_peaks.c.
 */
#include "pointmass_internal.h"

typedef chute_i_pm pm;

static int density_failed(pm *p, double z)
{
    return chute_i_fail(&p->s->err, CHUTE_E_DIVERGED, "altitude %g m is outside the atmosphere model", z);
}

int chute_i_pm_density(pm *p, int b, double z, double *rho)
{
    return chute_i_rho_near(p->s->atm, z, &p->rho_anchor[b], rho) == CHUTE_OK ? CHUTE_OK : density_failed(p, z);
}

/* Locks drag point b in gust zone j (or, unzoned, sets its wind): its bounds and, when the
 * wind there is one vector (wconst), that vector, chute_i_wind_eval_zone's arithmetic with
 * the mean evaluated once (setup). */
void chute_i_pm_set_zone(pm *p, int b, size_t j)
{
    const chute_wind *wd = p->s->wind;
    p->zone[b] = j;
    if (p->zoned) chute_i_wind_zone_bounds(wd, j, &p->zlo[b], &p->zhi[b]);
    else p->zlo[b] = -HUGE_VAL, p->zhi[b] = HUGE_VAL;
    if (!p->wconst) return;
    double *w = p->wz[b];
    if (!wd) {
        v3_set(w, 0, 0, 0);
        return;
    }
    v3_copy(w, p->mean);
    if (p->zoned) {
        w[0] += wd->zones[2 * j];
        w[1] += wd->zones[2 * j + 1];
    }
}

int chute_i_pm_wind(pm *p, int b, const double pos[3], double t, double w[3])
{
    const chute_wind *wd = p->s->wind;
    if (p->wconst) {
        v3_copy(w, p->wz[b]);
        return CHUTE_OK;
    }
    int rc = chute_i_sim_wind_eval(p->s, wd, pos, t, p->zoned ? p->zone[b] : (size_t)-1, w);
    if (rc != CHUTE_OK) {
        char why[256];
        chute_i_wind_failure_reason(wd, pos, t, why, sizeof why);
        return chute_i_fail(&p->s->err, rc, "the wind field failed for the %s at (%.6g, %.6g, %.6g) m, t = %.6g s%s",
                            b ? "canopy" : "payload", pos[0], pos[1], pos[2], t, why);
    }
    return CHUTE_OK;
}

/* Eqs. 3D.1-3D.3: y = (r, v) of the payload's mass centre. With stages (Eq. 3D.5) the
 * canopy's drag area and enclosed air follow its fill, f and f^1.5 (0 while packed), and a
 * deployed drogue adds its drag at the payload. */
#if defined(__GNUC__)
__attribute__((noinline)) /* off rhs's path: rhs then saves no registers */
#endif
int chute_i_pm_rhs_general(pm *p, double t, const double *y, double *dy)
{
    chute_sim *s = p->s;
    s->counter[CHUTE_COUNTER_RHS_EVALUATIONS]++;
    double f = 1.0, cdd = 0.0;
    if (p->staged) {
        f = chute_i_area_fraction(s, t);
        cdd = chute_i_drogue_area(s, t);
    }
    double rho_p, rho_c, wbuf[2][3];
    const double *wp = p->wz[0], *wc = p->wz[1];
    CH_TRY(chute_i_pm_density(p, 0, y[2], &rho_p));
    if (!p->wconst) {
        CH_TRY(chute_i_pm_wind(p, 0, y, t, wbuf[0]));
        wp = wbuf[0];
    }
    double vp[3], vc[3] = {0, 0, 0}, Vc = 0.0;
    v3_sub(vp, y + 3, wp);
    double fc = 0.0, F[3];
    if (f > 0.0) {
        if (p->h > 0.0) CH_TRY(chute_i_pm_density(p, 1, y[2] + p->h, &rho_c));
        else rho_c = rho_p;
        if (!p->wconst) {
            const double pc[3] = {y[0], y[1], y[2] + p->h};
            CH_TRY(chute_i_pm_wind(p, 1, pc, t, wbuf[1]));
            wc = wbuf[1];
        }
        v3_sub(vc, y + 3, wc);
        Vc = v3_norm(vc);
        fc = 0.5 * rho_c * f * p->cda_c * Vc;
    } else {
        rho_c = rho_p;
    }
    double fp = 0.5 * rho_p * (p->cda_p + cdd) * v3_norm(vp);
    for (int k = 0; k < 3; k++) F[k] = -fc * vc[k] - fp * vp[k];
    F[2] -= p->m * s->g;
    double ma = p->ma_geo * rho_c;
    if (f != 1.0) ma *= f * sqrt(f);
    chute_i_pm_accelerate(p, y, F, ma, dy);
    p->drag_c = fc * Vc;
    v3_copy(p->wind_p, wp);
    return CHUTE_OK;
}

/* ---------------------------------------------------------------- Dormand-Prince 5(4) */

/*
 * One step of h from (t, y) with k1 = f(t, y): the 5th-order solution y1, k7 = f(t + h, y1)
 * (the next step's k1: first same as last) and the error estimate's norm (<= 1 accepted).
 */
int chute_i_pm_dp5(pm *p, double t, const double *restrict y, const double *restrict k1, double h,
                   double *restrict y1, double *restrict k7, double *err)
{
    /* the tableau's coefficients times h, once per step */
    const double a21 = h * (1.0 / 5.0), a31 = h * (3.0 / 40.0), a32 = h * (9.0 / 40.0);
    const double a41 = h * (44.0 / 45.0), a42 = h * (-56.0 / 15.0), a43 = h * (32.0 / 9.0);
    const double a51 = h * (19372.0 / 6561.0), a52 = h * (-25360.0 / 2187.0), a53 = h * (64448.0 / 6561.0),
                 a54 = h * (-212.0 / 729.0);
    const double a61 = h * (9017.0 / 3168.0), a62 = h * (-355.0 / 33.0), a63 = h * (46732.0 / 5247.0),
                 a64 = h * (49.0 / 176.0), a65 = h * (-5103.0 / 18656.0);
    const double b1 = h * (35.0 / 384.0), b3 = h * (500.0 / 1113.0), b4 = h * (125.0 / 192.0),
                 b5 = h * (-2187.0 / 6784.0), b6 = h * (11.0 / 84.0);
    const double e1 = h * (71.0 / 57600.0), e3 = h * (-71.0 / 16695.0), e4 = h * (71.0 / 1920.0),
                 e5 = h * (-17253.0 / 339200.0), e6 = h * (22.0 / 525.0), e7 = h * (-1.0 / 40.0);
    double k2[6], k3[6], k4[6], k5[6], k6[6], yt[6];
    for (int i = 0; i < 6; i++) yt[i] = y[i] + a21 * k1[i];
    CH_TRY(chute_i_pm_rhs(p, t + h / 5.0, yt, k2));
    for (int i = 0; i < 6; i++) yt[i] = y[i] + (a31 * k1[i] + a32 * k2[i]);
    CH_TRY(chute_i_pm_rhs(p, t + 3.0 * h / 10.0, yt, k3));
    for (int i = 0; i < 6; i++) yt[i] = y[i] + (a41 * k1[i] + a42 * k2[i] + a43 * k3[i]);
    CH_TRY(chute_i_pm_rhs(p, t + 4.0 * h / 5.0, yt, k4));
    for (int i = 0; i < 6; i++) yt[i] = y[i] + (a51 * k1[i] + a52 * k2[i] + a53 * k3[i] + a54 * k4[i]);
    CH_TRY(chute_i_pm_rhs(p, t + 8.0 * h / 9.0, yt, k5));
    for (int i = 0; i < 6; i++) yt[i] = y[i] + (a61 * k1[i] + a62 * k2[i] + a63 * k3[i] + a64 * k4[i] + a65 * k5[i]);
    CH_TRY(chute_i_pm_rhs(p, t + h, yt, k6));
    for (int i = 0; i < 6; i++) y1[i] = y[i] + (b1 * k1[i] + b3 * k3[i] + b4 * k4[i] + b5 * k5[i] + b6 * k6[i]);
    CH_TRY(chute_i_pm_rhs(p, t + h, y1, k7));
    const chute_sim *s = p->s;
    double e = 0.0;
    for (int i = 0; i < 6; i++) {
        double d = e1 * k1[i] + e3 * k3[i] + e4 * k4[i] + e5 * k5[i] + e6 * k6[i] + e7 * k7[i];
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
int chute_i_pm_locate(pm *p, double t, const double *y, const double *k1, double h, double zoff, double target,
                      int dir, double tol, double *y1, double *k7, double *tau_out)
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
        CH_TRY(chute_i_pm_dp5(p, t, y, k1, tau, y1, k7, &err));
    }
    *tau_out = tau;
    return CHUTE_OK;
}
