/*
 * The 3-DOF point mass's peaks (chute_peak, peaks.c): the canopy's drag (its riser
 * tension), the g-load, the dynamic pressure at the payload. Step ends and stage instants
 * are sampled (an instant opening's peak is the instant the canopy opens); inside a step of
 * an opening (a fill, and CH_PM_OPENING_SETTLE_S after it) each quantity is screened at
 * seven interior points of the cubic Hermite interpolant of the step and, when the largest
 * is inside the step, located by golden-section search on re-integrated Dormand-Prince
 * steps from the step's start to 1e-7 of the step. Its estimated error is the difference
 * between the value reached by one re-integrated step and by two half steps, plus the
 * spread of the search's last bracket. The evaluations work on a copy of the integrator's
 * state: the run's steps, landing and counters do not change.
 *
 * Calls: pointmass_ode.c (the re-integrated steps), peaks.c (the samples). Called by
 * pointmass.c.
 */
#include <string.h>
#include "pointmass_internal.h"

typedef chute_i_pm pm;

#define CH_PM_OPENING_SETTLE_S 1.0
#define CH_PM_SCREEN 8

/* The quantities at (t, y), on a copy of p (the density anchors and diagnostics of the run
 * stay as they are); 0 on success. */
static int values(const pm *p, double t, const double *y, double v[CH_NPEAKS])
{
    pm q = *p;
    chute_sim *s = p->s;
    uint64_t evals = s->counter[CHUTE_COUNTER_RHS_EVALUATIONS];
    double dy[6], rho, w[3];
    int rc = chute_i_pm_rhs(&q, t, y, dy);
    if (rc == CHUTE_OK) rc = chute_i_pm_density(&q, 0, y[2], &rho);
    if (rc == CHUTE_OK) rc = chute_i_pm_wind(&q, 0, y, t, w);
    s->counter[CHUTE_COUNTER_RHS_EVALUATIONS] = evals;
    if (rc != CHUTE_OK) return rc;
    double f[3] = {dy[3], dy[4], dy[5] + s->g}, r[3] = {y[3] - w[0], y[4] - w[1], y[5] - w[2]};
    v[CHUTE_PEAK_RISER_TENSION] = q.drag_c;
    v[CHUTE_PEAK_G_LOAD] = v3_norm(f) / s->g;
    v[CHUTE_PEAK_DYNAMIC_PRESSURE] = 0.5 * rho * v3_dot(r, r);
    v[CHUTE_PEAK_ALPHA] = 0.0;
    return CHUTE_OK;
}

/* Mirrors the riser's peak into the fields chute_sim_get_max_riser_tension reads. */
static void mirror(chute_sim *s)
{
    s->max_riser = s->pk.v[CHUTE_PEAK_RISER_TENSION];
    s->max_riser_t = s->pk.t[CHUTE_PEAK_RISER_TENSION];
}

void chute_i_pm_peaks_sample(pm *p, double t, const double *y)
{
    double v[CH_NPEAKS];
    if (values(p, t, y, v) != CHUTE_OK) return;
    chute_i_peaks_sample(&p->s->pk, t, v);
    mirror(p->s);
}

void chute_i_pm_peaks_sample_at(pm *p, double t, const double *y, const double *k)
{
    /* The run's last evaluation was f(t, y) = k: its drag and payload wind are this state's. */
    chute_sim *s = p->s;
    const chute_i_rho_anchor *a = &p->rho_anchor[0];
    double rho;
    if (p->fast && y[2] >= a->zlo && y[2] < a->zhi) {
        rho = chute_i_pm_rho_poly(a, y[2]);
    } else {
        pm q = *p;
        if (chute_i_pm_density(&q, 0, y[2], &rho) != CHUTE_OK) return;
    }
    const double *w = p->fast ? p->wz[0] : p->wind_p;
    double v[CH_NPEAKS], f[3] = {k[3], k[4], k[5] + s->g}, r[3] = {y[3] - w[0], y[4] - w[1], y[5] - w[2]};
    v[CHUTE_PEAK_RISER_TENSION] = p->drag_c;
    v[CHUTE_PEAK_G_LOAD] = v3_norm(f) / s->g;
    v[CHUTE_PEAK_DYNAMIC_PRESSURE] = 0.5 * rho * v3_dot(r, r);
    v[CHUTE_PEAK_ALPHA] = 0.0;
    chute_i_peaks_sample(&s->pk, t, v);
    mirror(s);
}

typedef struct step {
    const pm *p;
    double t0, H;
    const double *y0, *k0;
} step;

/* Quantity k at t0 + tau by n re-integrated steps from the step's start. */
static int at(const step *c, double tau, int n, double v[CH_NPEAKS])
{
    pm q = *c->p;
    chute_sim *s = q.s;
    uint64_t evals = s->counter[CHUTE_COUNTER_RHS_EVALUATIONS];
    double y[6], k[6], y1[6], k7[6], err, t = c->t0;
    memcpy(y, c->y0, sizeof y);
    memcpy(k, c->k0, sizeof k);
    int rc = CHUTE_OK;
    for (int i = 0; i < n && rc == CHUTE_OK; i++) {
        rc = chute_i_pm_dp5(&q, t, y, k, tau / n, y1, k7, &err);
        t += tau / n;
        memcpy(y, y1, sizeof y);
        memcpy(k, k7, sizeof k);
    }
    s->counter[CHUTE_COUNTER_RHS_EVALUATIONS] = evals;
    return rc == CHUTE_OK ? values(&q, c->t0 + tau, y, v) : rc;
}

/* The cubic Hermite interpolant of the step at fraction x. */
static void hermite(const step *c, const double *y1, const double *k1, double x, double *y)
{
    double h00 = (1 + 2 * x) * (1 - x) * (1 - x), h10 = x * (1 - x) * (1 - x), h01 = x * x * (3 - 2 * x),
           h11 = x * x * (x - 1);
    for (int i = 0; i < 6; i++) y[i] = h00 * c->y0[i] + h10 * c->H * c->k0[i] + h01 * y1[i] + h11 * c->H * k1[i];
}

static void locate(const step *c, int k, double a, double b)
{
    chute_i_peaks *pk = &c->p->s->pk;
    const double gr = 0.5 * (sqrt(5.0) - 1.0);
    double v[CH_NPEAKS], x1 = b - gr * (b - a), x2 = a + gr * (b - a), f1, f2;
    if (at(c, x1, 1, v)) return;
    f1 = v[k];
    if (at(c, x2, 1, v)) return;
    f2 = v[k];
    while (b - a > 1e-7 * c->H) {
        if (f1 > f2) {
            b = x2, x2 = x1, f2 = f1, x1 = b - gr * (b - a);
            if (at(c, x1, 1, v)) return;
            f1 = v[k];
        } else {
            a = x1, x1 = x2, f1 = f2, x2 = a + gr * (b - a);
            if (at(c, x2, 1, v)) return;
            f2 = v[k];
        }
    }
    double tau = f1 > f2 ? x1 : x2, best = f1 > f2 ? f1 : f2, two[CH_NPEAKS];
    if (!(best > pk->v[k]) || at(c, tau, 2, two)) return;
    pk->v[k] = best;
    pk->t[k] = c->t0 + tau;
    pk->err[k] = fabs(two[k] - best) + fabs(f1 - f2);
    pk->pending[k] = 0;
}

void chute_i_pm_peaks_step(pm *p, double t0, const double *y0, const double *k0, double H, const double *y1,
                           const double *k1)
{
    const chute_sim *s = p->s;
    const chute_i_stage_state *st = &s->st;
    int opening = p->staged && ((st->phase == CH_PHASE_OPEN && !(t0 > st->t_full + CH_PM_OPENING_SETTLE_S)) ||
                                (st->drogue_on && t0 < st->drogue_t0 + s->drogue_fill_s + CH_PM_OPENING_SETTLE_S));
    if (!opening || !(H > 0.0)) return;
    step c = {p, t0, H, y0, k0};
    double v[CH_PM_SCREEN + 1][CH_NPEAKS], y[6];
    for (int j = 0; j <= CH_PM_SCREEN; j++) {
        hermite(&c, y1, k1, (double)j / CH_PM_SCREEN, y);
        if (values(p, t0 + H * j / CH_PM_SCREEN, y, v[j])) return;
    }
    for (int k = 0; k < CHUTE_PEAK_ALPHA; k++) {
        int jm = 0;
        for (int j = 1; j <= CH_PM_SCREEN; j++)
            if (v[j][k] > v[jm][k]) jm = j;
        if (jm == 0 || jm == CH_PM_SCREEN || !(v[jm][k] > s->pk.v[k])) continue; /* at an end: a step end's sample */
        locate(&c, k, H * (jm - 1) / CH_PM_SCREEN, H * (jm + 1) / CH_PM_SCREEN);
    }
    mirror(p->s);
}
