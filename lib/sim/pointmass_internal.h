/*
 * The 3-DOF point-mass model's state and evaluation (pointmass.c: the run, setup, stages,
 * events; pointmass_ode.c: the evaluation's general path and the Dormand-Prince step).
 * Internal.
 */
#ifndef CHUTE_POINTMASS_INTERNAL_H
#define CHUTE_POINTMASS_INTERNAL_H
#include "atmosphere_density.h"
#include "sim_internal.h"
#include "vec3.h"

typedef struct chute_i_pm {
    chute_sim *s;
    double m;             /* true mass: payload + canopy (+ massive confluence point) */
    double ma_geo;        /* pi D0^3 / 12: the canopy's enclosed air per unit density (Eq. 3) */
    double k_lat, k_ax;   /* the canopy's added-mass factors */
    double cda_c, cda_p;  /* drag areas: canopy C_T(0) S0 (scaled), payload C_D A */
    double h;             /* height of the canopy's drag point above the payload */
    int zoned;
    size_t zone[2];       /* gust zone each drag point (payload, canopy) is locked in */
    double zlo[2], zhi[2]; /* ...its bounds (chute_i_wind_zone_bounds), kept with it */
    int wconst;           /* no wind, or a fixed mean: each point's wind is wz while its zone holds */
    double wz[2][3];
    double drag_c, wind_p[3]; /* diagnostics of the last evaluation */
    chute_i_rho_anchor rho_anchor[2]; /* density near each drag point (atmosphere_density.h) */
    int staged;           /* a stage sequence runs (s->st is its state, as in 6-DOF) */
    int mean_fixed;       /* the mean wind is one vector everywhere (constant, no perturbation) */
    double mean[3];       /* ...this one, scaled and turned */
    int fast;             /* chute_i_pm_rhs's own path: no stages, wconst */
    double kc, kp, mg;    /* 0.5 cda_c, 0.5 cda_p, m g (the fast path's) */
} chute_i_pm;

/* Drag point b's density at altitude z through its anchor (CHUTE_E_DIVERGED outside the
 * atmosphere), its wind at pos and t, and its lock in gust zone j (pointmass_ode.c). */
int chute_i_pm_density(chute_i_pm *p, int b, double z, double *rho);
int chute_i_pm_wind(chute_i_pm *p, int b, const double pos[3], double t, double w[3]);
void chute_i_pm_set_zone(chute_i_pm *p, int b, size_t j);
/* Eqs. 3D.1-3D.5 in every case (stages, any wind and atmosphere). */
int chute_i_pm_rhs_general(chute_i_pm *p, double t, const double *y, double *dy);
/* One Dormand-Prince 5(4) step and the re-integration onto an altitude (pointmass_ode.c). */
int chute_i_pm_dp5(chute_i_pm *p, double t, const double *restrict y, const double *restrict k1, double h,
                   double *restrict y1, double *restrict k7, double *err);
int chute_i_pm_locate(chute_i_pm *p, double t, const double *y, const double *k1, double h, double zoff, double target,
                      int dir, double tol, double *y1, double *k7, double *tau_out);

/* The anchor's polynomial (chute_i_rho_near's arithmetic). Estrin's scheme (half the
 * dependent operations) was measured no faster. */
/* pointmass_peaks.c: a step end's (or stage instant's) sample, and the located peaks inside
 * a step of an opening from (t0, y0, k0) over H to (y1, k1). */
void chute_i_pm_peaks_sample(chute_i_pm *p, double t, const double *y);
/* The same when the run's last evaluation was k = f(t, y) (no evaluation of its own). */
void chute_i_pm_peaks_sample_at(chute_i_pm *p, double t, const double *y, const double *k);
void chute_i_pm_peaks_step(chute_i_pm *p, double t0, const double *y0, const double *k0, double H, const double *y1,
                           const double *k1);

static inline double chute_i_pm_rho_poly(const chute_i_rho_anchor *a, double z)
{
    const double d = z - a->z0, *c = a->c;
    return c[0] + d * (c[1] + d * (c[2] + d * (c[3] + d * (c[4] + d * c[5]))));
}

/* chute_i_pm_rhs_general's arithmetic when nothing varies but the state: no stages, each
 * drag point's wind one vector while its zone holds (wconst); the density from the anchors
 * inline. kc, kp, mg are 0.5 cda_c, 0.5 cda_p, m g (0.5 scales exactly: the same bits). No
 * call on this path, so nothing to save and restore. */
#if defined(__GNUC__)
__attribute__((always_inline)) /* into the Dormand-Prince stages: no call, the state stays in registers */
#endif
/* Eq. 3D.4: dy = (v, F / (m + k m_a)), the enclosed air m_a laterally on the horizontal
 * motion and axially on the vertical (the canopy's axis vertical, as in a settled descent);
 * both evaluations, the fast one here and chute_i_pm_rhs_general, end with it. */
static inline void chute_i_pm_accelerate(const chute_i_pm *p, const double *y, const double F[3], double ma, double *dy)
{
    v3_copy(dy, y + 3);
    double ih = 1.0 / (p->m + p->k_lat * ma);
    dy[3] = F[0] * ih;
    dy[4] = F[1] * ih;
    dy[5] = F[2] / (p->m + p->k_ax * ma);
}

static inline int chute_i_pm_rhs(chute_i_pm *p, double t, const double *y, double *dy)
{
    const double zp = y[2], zc = y[2] + p->h;
    const chute_i_rho_anchor *ap = &p->rho_anchor[0], *ac = &p->rho_anchor[1];
    /* anything else (a new anchor, another atmosphere): the general path asks for the density */
    if (!p->fast || !(zp >= ap->zlo && zp < ap->zhi) || (p->h > 0.0 && !(zc >= ac->zlo && zc < ac->zhi)))
        return chute_i_pm_rhs_general(p, t, y, dy);
    p->s->counter[CHUTE_COUNTER_RHS_EVALUATIONS]++;
    const double rho_p = chute_i_pm_rho_poly(ap, zp), rho_c = p->h > 0.0 ? chute_i_pm_rho_poly(ac, zc) : rho_p;
    const double *wp = p->wz[0], *wc = p->wz[1];
    double vp[3], vc[3];
    v3_sub(vp, y + 3, wp);
    v3_sub(vc, y + 3, wc);
    double Vc = v3_norm(vc), fc = rho_c * p->kc * Vc, fp = rho_p * p->kp * v3_norm(vp), F[3];
    for (int k = 0; k < 3; k++) F[k] = -fc * vc[k] - fp * vp[k];
    F[2] -= p->mg;
    chute_i_pm_accelerate(p, y, F, p->ma_geo * rho_c, dy);
    p->drag_c = fc * Vc;
    return CHUTE_OK;
}
#endif
