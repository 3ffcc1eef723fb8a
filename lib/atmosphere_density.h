/*
 * atmosphere.c: the density alone for the 3-DOF model's hot path (pointmass.c), where it is
 * evaluated a dozen times per step at altitudes a few metres apart. Internal.
 *
 * chute_i_atmosphere_density: US1976 (no temperature offset) with eq. 33a as exp(e log x)
 * instead of pow, a few ulp from chute_atmosphere_at; every other case is that function.
 *
 * chute_i_atmosphere_density_near: the same through an anchor, a full evaluation kept for
 * later calls within CH_RHO_REACH geopotential metres of it in the same layer: there the
 * density is the anchor's times the binomial series of (T/T_anchor)^n (gradient layers,
 * n = -(1 + g0 M0 / (R* L))) or the Taylor series of exp(-c dh) (isothermal), to the 5th
 * power of L dh / T ~ 2e-3: within 1e-13 relative of the exact value, a tenth of the cost.
 */
#ifndef CHUTE_ATMOSPHERE_DENSITY_H
#define CHUTE_ATMOSPHERE_DENSITY_H
#include "chute/atmosphere.h"

#define CH_RHO_REACH 100.0

typedef struct chute_i_rho_anchor {
    int valid;
    double h0, rho0;      /* geopotential height and density of the anchor */
    double lo, hi;        /* where the series holds */
    /* rho = rho0 (1 + u (k1 + u (k2 + u (k3 + u (k4 + u k5))))), u = u_per_h dh: gradient
     * layer u = (L / T_anchor) dh and k the binomial coefficients of n; isothermal u = -c dh
     * and k = 1, 1/2, 1/6, 1/24, 1/120. */
    double u_per_h, k[5];
    double zlo, zhi;      /* lo, hi as geometric altitudes */
} chute_i_rho_anchor;

int chute_i_atmosphere_density(const chute_atmosphere *atm, double z, double *rho);
/* Geometric altitude range where the anchor's series holds (a->lo, a->hi in geopotential
 * height mapped back), so that a hit needs no call: chute_i_rho_near. */
/* The density of chute_atmosphere_at to the bit, without its other outputs (sim_rhs.c). */
int chute_i_atmosphere_density_exact(const chute_atmosphere *atm, double z, double *rho);
int chute_i_atmosphere_density_near(const chute_atmosphere *atm, double z, chute_i_rho_anchor *a, double *rho);

/* Eq. 18's geopotential height (atmosphere.c's US76_R0) and the anchor's series when it
 * holds; else the call (which may set a new anchor). */
static inline int chute_i_rho_near(const chute_atmosphere *atm, double z, chute_i_rho_anchor *a, double *rho)
{
    if (a->valid && z >= a->zlo && z < a->zhi) {
        const double h = 6356766.0 * z / (6356766.0 + z);
        if (h >= a->lo && h < a->hi) {
            const double u = a->u_per_h * (h - a->h0), *k = a->k;
            *rho = a->rho0 * (1.0 + u * (k[0] + u * (k[1] + u * (k[2] + u * (k[3] + u * k[4])))));
            return 0;
        }
    }
    return chute_i_atmosphere_density_near(atm, z, a, rho);
}
#endif
