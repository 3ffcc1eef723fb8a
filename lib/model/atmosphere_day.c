/*
 * Atmosphere of the day from measured or forecast levels (docs/model.md, "Atmosphere of the day").
 *
 * Between levels z_i <= z <= z_{i+1}: T and the vapour pressure e linear in z, ln p linear in
 * z (pressure falls nearly exponentially: half-way between levels 1 km apart, linear p is off
 * by about 0.2 %; ln p linear is exact in an isothermal layer and off by about 0.03 % in a
 * layer of the standard lapse rate), and the density of moist air from them:
 *     rho = p / (R_d T_v),   T_v = T / (1 - (e / p) (1 - eps)),   eps = 0.622,
 * R_d = R* / M0 of U.S. 1976 (so that dry air at the standard's T and p gives its density).
 * Above the top level z_n: the U.S. 1976 atmosphere shifted to meet the sounding there,
 *     T = T76(z) + (T_n - T76(z_n)),   p = p_n p76(z) / p76(z_n),   e = e_n p / p_n
 * (continuous at z_n; constant e / p, i.e. constant specific humidity); U.S. 1976 ends at
 * 86 km, and so does this model. Below the lowest level: its values held (a sounding starts
 * at the station, so this only matters below the ground).
 */
#include <stdlib.h>
#include <string.h>
#include "atmosphere_day.h"
#include "profile.h"

enum { DAY_T = 0, DAY_LNP = 1, DAY_E = 2, DAY_N = 3 };

int chute_i_atm_day_set(chute_i_atm_day *day, const struct chute_profile *p)
{
    const size_t n = p->thermo.n;
    if (n == 0) return CHUTE_E_STATE;
    double *lnp = malloc(n * sizeof *lnp);
    if (!lnp) return CHUTE_E_NOMEM;
    const double *y = p->thermo.y;
    for (size_t i = 0; i < n; i++) lnp[i] = log(y[PROF_P * n + i]);
    const double *cols[DAY_N] = {y + PROF_T * n, lnp, y + PROF_E * n};
    chute_i_table t = {0, 0, NULL, NULL};
    int rc = chute_i_table_set(&t, n, DAY_N, p->thermo.x, cols);
    free(lnp);
    if (rc != CHUTE_OK) return CHUTE_E_NOMEM;
    double ztop = p->thermo.x[n - 1], t76, p76;
    chute_i_us76(ztop, NULL, &p76, &t76);
    chute_i_table_free(&day->levels);
    day->levels = t;
    day->dt_top = y[PROF_T * n + n - 1] - t76;
    day->p76_top = p76;
    return CHUTE_OK;
}

int chute_i_atm_day_copy(chute_i_atm_day *dst, const chute_i_atm_day *src)
{
    *dst = *src;
    dst->levels.x = dst->levels.y = NULL;
    dst->levels.n = 0;
    return chute_i_table_copy(&dst->levels, &src->levels);
}

void chute_i_atm_day_free(chute_i_atm_day *day) { chute_i_table_free(&day->levels); }

int chute_i_atm_day_eval(const chute_i_atm_day *day, double z, double *rho, double *p, double *t)
{
    const chute_i_table *tb = &day->levels;
    const size_t n = tb->n;
    double tk, pa, e;
    if (z > tb->x[n - 1]) {
        if (z > 86000.0) return CHUTE_E_INVALID_ARG;
        double t76, p76;
        chute_i_us76(z, NULL, &p76, &t76);
        double p_top = exp(tb->y[DAY_LNP * n + n - 1]);
        tk = t76 + day->dt_top;
        pa = p_top * p76 / day->p76_top;
        e = tb->y[DAY_E * n + n - 1] * pa / p_top;
        if (!(tk > 0.0)) return CHUTE_E_INVALID_ARG;
    } else {
        tk = chute_i_table_eval_hold(tb, DAY_T, z);
        pa = exp(chute_i_table_eval_hold(tb, DAY_LNP, z));
        e = chute_i_table_eval_hold(tb, DAY_E, z);
    }
    if (rho) *rho = chute_i_moist_density(pa, tk, e);
    if (p) *p = pa;
    if (t) *t = tk;
    return CHUTE_OK;
}
