/* atmosphere.c: the density alone, cheaper than chute_atmosphere_at for US1976 (a few ulp
 * from it): the 3-DOF model's hot path (pointmass.c). Internal. */
#ifndef CHUTE_ATMOSPHERE_DENSITY_H
#define CHUTE_ATMOSPHERE_DENSITY_H
#include "chute/atmosphere.h"
int chute_i_atmosphere_density(const chute_atmosphere *atm, double z, double *rho);
#endif
