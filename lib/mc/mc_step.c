/*
 * Step control of the Monte Carlo driver (sim.h "Step control"): the auto step per
 * sample and the retries at half the step. The sample's run is in mc_sample.c
 * (chute_i_mc_run_one); the handle in mc_internal.h.
 */
#include "mc_internal.h"

#define MC_CHECK(mc)                                                                       \
    do {                                                                                   \
        if (!(mc)) return CHUTE_E_INVALID_ARG;                                             \
    } while (0)

int chute_mc_set_auto_step(chute_mc *mc, int on)
{
    MC_CHECK(mc);
    mc->auto_step = on != 0;
    return CHUTE_OK;
}

int chute_mc_get_auto_step(const chute_mc *mc, int *on)
{
    if (!mc || !on) return CHUTE_E_INVALID_ARG;
    *on = mc->auto_step;
    return CHUTE_OK;
}

int chute_mc_set_retries(chute_mc *mc, int retries)
{
    MC_CHECK(mc);
    if (retries < 0 || retries > 30)
        return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG, "retries must be in 0 .. 30 (halvings of the step), got %d",
                            retries);
    mc->retries = retries;
    return CHUTE_OK;
}

int chute_mc_get_retries(const chute_mc *mc, int *retries)
{
    if (!mc || !retries) return CHUTE_E_INVALID_ARG;
    *retries = mc->retries;
    return CHUTE_OK;
}
