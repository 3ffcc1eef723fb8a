/*
 * Monte Carlo wind ensembles (include/chute/weather.h, chute_mc_set_wind_ensemble): sample i
 * takes member m(i) as its mean wind, a pure function of (seed, i):
 *
 *   u = chute_random_uniform(seed, 2 i + 1, 2^32)
 *   m(i) = the first m with u W < C_m,  C_m = w_0 + ... + w_m,  W = C_{n-1}
 *
 * (equal weights: m(i) = floor(u n)). Stream 2 i + 1 is the one of the other uncertain
 * inputs, whose counters are 2 k, 2 k + 1 for input k < 2^31: counter 2^32 is nobody's, so an
 * ensemble changes none of the numbers drawn for the inputs or the gusts, and a run without
 * one is what it was, to the bit. The seed is the wind's (chute_mc_set_wind_seed, 1.2): the
 * member is part of the sample's wind.
 */
#include <stdlib.h>
#include <string.h>
#include "chute/weather.h"
#include "mc_internal.h"
#include "profile.h"
#include "random.h"

#define MEMBER_COUNTER (UINT64_C(1) << 32)

size_t chute_i_mc_member(const chute_mc *mc, size_t i)
{
    double u = chute_i_uniform(chute_i_mc_wind_seed(mc), 2 * (uint64_t)i + 1, MEMBER_COUNTER);
    const double total = mc->member_cum[mc->nmembers - 1], x = u * total;
    for (size_t m = 0; m + 1 < mc->nmembers; m++)
        if (x < mc->member_cum[m]) return m;
    return mc->nmembers - 1;
}

void chute_i_mc_ensemble_free(chute_mc *mc)
{
    for (size_t m = 0; m < mc->nmembers; m++) chute_i_table_free(&mc->members[m]);
    free(mc->members);
    free(mc->member_cum);
    mc->members = NULL;
    mc->member_cum = NULL;
    mc->nmembers = 0;
}

int chute_mc_set_wind_ensemble(chute_mc *mc, size_t n, const chute_profile *const *members, const double *weights)
{
    if (!mc) return CHUTE_E_INVALID_ARG;
    chute_i_clear(&mc->err);
    if (n == 0) {
        chute_i_mc_ensemble_free(mc);
        return CHUTE_OK;
    }
    if (!members) return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG, "wind ensemble: members must not be NULL");
    if (n > 100000) return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG, "wind ensemble: %zu members is too many", n);
    double total = 0.0;
    for (size_t m = 0; m < n; m++) {
        if (!members[m]) return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG, "wind ensemble: member %zu is NULL", m);
        if (members[m]->wind.n == 0)
            return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG, "wind ensemble: member %zu has no wind levels", m);
        double wgt = weights ? weights[m] : 1.0;
        if (!isfinite(wgt) || wgt < 0.0)
            return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG, "wind ensemble: weight %zu must be finite and >= 0, got %g",
                                m, wgt);
        total += wgt;
    }
    if (!(total > 0.0) || !isfinite(total))
        return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG, "wind ensemble: the weights must not all be 0 (sum %g)", total);
    chute_i_table *tabs = calloc(n, sizeof *tabs);
    double *cum = malloc(n * sizeof *cum);
    int rc = tabs && cum ? CHUTE_OK : CHUTE_E_NOMEM;
    double c = 0.0;
    for (size_t m = 0; m < n && rc == CHUTE_OK; m++) {
        rc = chute_i_table_copy(&tabs[m], &members[m]->wind);
        c += weights ? weights[m] : 1.0;
        cum[m] = c;
    }
    if (rc != CHUTE_OK) {
        for (size_t m = 0; tabs && m < n; m++) chute_i_table_free(&tabs[m]);
        free(tabs);
        free(cum);
        return chute_i_fail(&mc->err, CHUTE_E_NOMEM, "out of memory for a %zu-member wind ensemble", n);
    }
    chute_i_mc_ensemble_free(mc);
    mc->members = tabs;
    mc->member_cum = cum;
    mc->nmembers = n;
    return CHUTE_OK;
}

int chute_mc_get_ensemble_size(const chute_mc *mc, size_t *n)
{
    if (!mc || !n) return CHUTE_E_INVALID_ARG;
    *n = mc->nmembers;
    return CHUTE_OK;
}

int chute_mc_sample_member(const chute_mc *mc, size_t sample, size_t *member)
{
    if (!mc || !member) return CHUTE_E_INVALID_ARG;
    if (mc->nmembers == 0) return CHUTE_E_STATE;
    *member = chute_i_mc_member(mc, sample);
    return CHUTE_OK;
}
