/*
 * atmosphere.c: the density alone for the 3-DOF model's hot path (pointmass.c), where it is
 * evaluated a dozen times per step at altitudes a few metres apart. Internal.
 *
 * chute_i_atmosphere_density: US1976 (no temperature offset) with eq. 33a as exp(e log x)
 * instead of pow, a few ulp from chute_atmosphere_at; every other case is that function.
 *
 * chute_i_atmosphere_density_near: the same through an anchor, a full evaluation kept for
 * later calls within CH_RHO_REACH geopotential metres of it in the same layer: there the
 * density is the anchor's Taylor polynomial in the geometric altitude, of degree 5, whose
 * coefficients compose Eq. 18's dh/dz series with the binomial series of (T/T_anchor)^n
 * (gradient layers, n = -(1 + g0 M0 / (R* L))) or the series of exp(-c dh) (isothermal).
 * The first term left out is (dz / H)^6 / 720 of it, H >= 5.5 km the density's scale height
 * (9 km near the ground): within 5e-12 relative of the exact value (2e-13 below 11 km), a
 * tenth of the cost (no division).
 */
#ifndef CHUTE_ATMOSPHERE_DENSITY_H
#define CHUTE_ATMOSPHERE_DENSITY_H
#include "chute/atmosphere.h"

#define CH_RHO_REACH 200.0

typedef struct chute_i_rho_anchor {
    /* rho = c0 + d (c1 + d (c2 + d (c3 + d (c4 + d c5)))), d = z - z0, for zlo <= z < zhi
     * (geometric altitudes; a zeroed anchor holds nowhere). */
    double zlo, zhi, z0, c[6];
} chute_i_rho_anchor;

int chute_i_atmosphere_density(const chute_atmosphere *atm, double z, double *rho);
/* The density of chute_atmosphere_at to the bit, without its other outputs (sim_rhs.c). */
int chute_i_atmosphere_density_exact(const chute_atmosphere *atm, double z, double *rho);
int chute_i_atmosphere_density_near(const chute_atmosphere *atm, double z, chute_i_rho_anchor *a, double *rho);

/* The anchor's polynomial when it holds; else the call (which may set a new anchor). */
static inline int chute_i_rho_near(const chute_atmosphere *atm, double z, chute_i_rho_anchor *a, double *rho)
{
    if (z >= a->zlo && z < a->zhi) {
        const double d = z - a->z0, *c = a->c;
        *rho = c[0] + d * (c[1] + d * (c[2] + d * (c[3] + d * (c[4] + d * c[5]))));
        return 0;
    }
    return chute_i_atmosphere_density_near(atm, z, a, rho);
}
#endif
