/*
 * Per-group seeds of the Monte Carlo driver (1.2: pick-freeze sensitivity). Sample
 * i draws input k from (seed of input k, stream 2 i + 1, counters 2 k, 2 k + 1) and its wind
 * (gust zones, wind perturbation, ensemble member) from (wind seed, streams 2 i, 2 i + 1 at
 * counter 2^32): see mc_sample.c. By default every group follows the run's seed
 * (chute_mc_set_seed), which leaves every number as it was before 1.2. With the seed of group
 * g set to s', sample i has exactly the value of g that sample i of a run with seed s' has,
 * and the others of the run's seed: the matrix AB_g of Saltelli's scheme (docs/model.md,
 * "Sensitivity").
 */
#include "mc_internal.h"

static int check_input(chute_mc *mc, int input, const char *fn)
{
    if (input < 0 || input >= MC_NINPUTS)
        return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG, "%s: input must be in 0 .. %d, got %d", fn,
                            MC_NINPUTS - 1, input);
    return CHUTE_OK;
}

int chute_mc_set_input_seed(chute_mc *mc, int input, uint64_t seed)
{
    if (!mc) return CHUTE_E_INVALID_ARG;
    chute_i_clear(&mc->err);
    CH_TRY(check_input(mc, input, "chute_mc_set_input_seed"));
    mc->input_seed[input] = seed;
    mc->input_seed_set[input] = 1;
    return CHUTE_OK;
}

int chute_mc_clear_input_seed(chute_mc *mc, int input)
{
    if (!mc) return CHUTE_E_INVALID_ARG;
    chute_i_clear(&mc->err);
    if (input == -1) {
        for (int k = 0; k < MC_NINPUTS; k++) mc->input_seed_set[k] = 0;
        return CHUTE_OK;
    }
    CH_TRY(check_input(mc, input, "chute_mc_clear_input_seed"));
    mc->input_seed_set[input] = 0;
    return CHUTE_OK;
}

int chute_mc_get_input_seed(const chute_mc *mc, int input, int *own, uint64_t *seed)
{
    if (!mc || input < 0 || input >= MC_NINPUTS || (!own && !seed)) return CHUTE_E_INVALID_ARG;
    if (own) *own = mc->input_seed_set[input];
    if (seed) *seed = chute_i_mc_input_seed(mc, input);
    return CHUTE_OK;
}

int chute_mc_set_wind_seed(chute_mc *mc, uint64_t seed)
{
    if (!mc) return CHUTE_E_INVALID_ARG;
    chute_i_clear(&mc->err);
    mc->wind_seed = seed;
    mc->wind_seed_set = 1;
    return CHUTE_OK;
}

int chute_mc_clear_wind_seed(chute_mc *mc)
{
    if (!mc) return CHUTE_E_INVALID_ARG;
    chute_i_clear(&mc->err);
    mc->wind_seed_set = 0;
    return CHUTE_OK;
}

int chute_mc_get_wind_seed(const chute_mc *mc, int *own, uint64_t *seed)
{
    if (!mc || (!own && !seed)) return CHUTE_E_INVALID_ARG;
    if (own) *own = mc->wind_seed_set;
    if (seed) *seed = chute_i_mc_wind_seed(mc);
    return CHUTE_OK;
}
