/*
 * The atmosphere of the day from a profile's thermodynamic levels (internal; model
 * CHUTE_ATMOSPHERE_PROFILE of atmosphere.c, formulas in atmosphere_day.c and docs/model.md).
 */
#ifndef CHUTE_ATMOSPHERE_DAY_H
#define CHUTE_ATMOSPHERE_DAY_H
#include "table.h"

typedef struct chute_i_atm_day {
    chute_i_table levels;   /* x = altitude MSL; columns T (K), ln p (p in Pa), e (Pa) */
    double dt_top;          /* T(top) - T76(top): the offset of the U.S. 1976 atmosphere above */
    double p76_top;         /* U.S. 1976 pressure at the top level */
} chute_i_atm_day;

struct chute_profile;
/* Builds day from the profile's levels (n >= 1). CHUTE_OK, CHUTE_E_STATE without levels, CHUTE_E_NOMEM. */
int chute_i_atm_day_set(chute_i_atm_day *day, const struct chute_profile *p);
int chute_i_atm_day_copy(chute_i_atm_day *dst, const chute_i_atm_day *src);
void chute_i_atm_day_free(chute_i_atm_day *day);
/* Density, pressure, temperature at z; CHUTE_E_INVALID_ARG above 86 km (where U.S. 1976 ends). */
int chute_i_atm_day_eval(const chute_i_atm_day *day, double z, double *rho, double *p, double *t);
#endif
