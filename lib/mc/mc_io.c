/*
 * The Monte Carlo handle's settings (mc.h): samples, seed, threads, step, time limit,
 * progress, the wind hook, the uncertain inputs and the result bindings, each validated with
 * a message naming the parameter and its value; the getters write nothing into the handle.
 * The run itself is mc.c.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "mc_internal.h"
#include "numlocale.h"


/* Every non-const call starts by clearing the message, as on the other handles: "" after a
 * success, never the previous call's failure. A run then explains its lowest failed
 * sample there even when it returns CHUTE_OK. */
#define MC_CHECK(mc)                                                                       \
    do {                                                                                   \
        if (!(mc)) return CHUTE_E_INVALID_ARG;                                             \
        chute_i_clear(&(mc)->err);                                                         \
    } while (0)

static const char *dist_name(int dist)
{
    switch (dist) {
    case CHUTE_DIST_NONE: return "none";
    case CHUTE_DIST_NORMAL: return "normal";
    case CHUTE_DIST_UNIFORM: return "uniform";
    default: return "unknown";
    }
}

int chute_mc_set_samples(chute_mc *mc, size_t samples)
{
    MC_CHECK(mc);
    CH_TRY(chute_i_check_param(&mc->err, CHUTE_PARAM_MC_SAMPLES, "samples", (double)samples));
    mc->samples = samples;
    return CHUTE_OK;
}

int chute_mc_get_samples(const chute_mc *mc, size_t *samples)
{
    if (!mc || !samples) return CHUTE_E_INVALID_ARG;
    *samples = mc->samples;
    return CHUTE_OK;
}

int chute_mc_set_seed(chute_mc *mc, uint64_t seed)
{
    MC_CHECK(mc);
    /* Every 64-bit value is a seed; checked against the registry all the same, so that a
     * narrower bound there would be honoured here. */
    CH_TRY(chute_i_check_param(&mc->err, CHUTE_PARAM_MC_SEED, "seed", (double)seed));
    mc->seed = seed;
    return CHUTE_OK;
}

int chute_mc_get_seed(const chute_mc *mc, uint64_t *seed)
{
    if (!mc || !seed) return CHUTE_E_INVALID_ARG;
    *seed = mc->seed;
    return CHUTE_OK;
}

int chute_mc_set_threads(chute_mc *mc, int threads)
{
    MC_CHECK(mc);
    CH_TRY(chute_i_check_param(&mc->err, CHUTE_PARAM_MC_THREADS, "threads (0 = online processors)", threads));
    mc->threads = threads;
    return CHUTE_OK;
}

int chute_mc_get_threads(const chute_mc *mc, int *threads)
{
    if (!mc || !threads) return CHUTE_E_INVALID_ARG;
    *threads = mc->threads;
    return CHUTE_OK;
}

int chute_mc_get_effective_threads(const chute_mc *mc, int *threads)
{
    if (!mc || !threads) return CHUTE_E_INVALID_ARG;
    /* A run with fewer samples than this starts one thread per sample. */
    *threads = mc->threads > 0 ? mc->threads : chute_i_mc_online_processors();
    return CHUTE_OK;
}

int chute_mc_set_step(chute_mc *mc, double dt_s)
{
    MC_CHECK(mc);
    CH_TRY(chute_i_check_param(&mc->err, CHUTE_PARAM_SIM_STEP, "step dt_s", dt_s));
    mc->dt = dt_s;
    return CHUTE_OK;
}

int chute_mc_get_step(const chute_mc *mc, double *dt_s)
{
    if (!mc || !dt_s) return CHUTE_E_INVALID_ARG;
    *dt_s = mc->dt;
    return CHUTE_OK;
}

int chute_mc_set_time_limit(chute_mc *mc, double t_max_s)
{
    MC_CHECK(mc);
    CH_TRY(chute_i_check_param(&mc->err, CHUTE_PARAM_SIM_TIME_LIMIT, "time limit t_max_s", t_max_s));
    mc->t_max = t_max_s;
    return CHUTE_OK;
}

int chute_mc_get_time_limit(const chute_mc *mc, double *t_max_s)
{
    if (!mc || !t_max_s) return CHUTE_E_INVALID_ARG;
    *t_max_s = mc->t_max;
    return CHUTE_OK;
}

int chute_mc_set_progress(chute_mc *mc, chute_mc_progress_fn fn, void *user, double min_interval_s)
{
    MC_CHECK(mc);
    CH_TRY(chute_i_check_param(&mc->err, CHUTE_PARAM_MC_PROGRESS_INTERVAL, "progress min_interval_s",
                               min_interval_s));
    mc->progress = fn;
    mc->progress_user = user;
    mc->progress_interval = min_interval_s;
    return CHUTE_OK;
}

int chute_mc_set_wind_hook(chute_mc *mc, chute_mc_wind_hook_fn fn, void *user)
{
    MC_CHECK(mc);
    mc->hook = fn;
    mc->hook_user = fn ? user : NULL;
    return CHUTE_OK;
}

int chute_mc_set_input(chute_mc *mc, int input, int distribution, double a, double b)
{
    MC_CHECK(mc);
    if (input < 0 || input >= MC_NINPUTS)
        return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG, "input must be in 0 .. %d (chute_mc_input), got %d",
                            MC_NINPUTS - 1, input);
    const char *name = chute_i_mc_input_names[input];
    if (distribution == CHUTE_DIST_NONE) {
        mc->inputs[input].dist = CHUTE_DIST_NONE;
        mc->inputs[input].a = mc->inputs[input].b = 0.0;
        return CHUTE_OK;
    }
    if (distribution != CHUTE_DIST_NORMAL && distribution != CHUTE_DIST_UNIFORM)
        return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG,
                            "%s: distribution must be CHUTE_DIST_NONE (0), _NORMAL (1) or _UNIFORM (2), got %d", name,
                            distribution);
    const char *an = distribution == CHUTE_DIST_NORMAL ? "mean" : "lower bound";
    const char *bn = distribution == CHUTE_DIST_NORMAL ? "standard deviation" : "upper bound";
    if (!isfinite(a))
        return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG, "%s: %s %s (a) must be finite, got %g", name,
                            dist_name(distribution), an, a);
    if (!isfinite(b))
        return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG, "%s: %s %s (b) must be finite, got %g", name,
                            dist_name(distribution), bn, b);
    if (distribution == CHUTE_DIST_NORMAL && b < 0.0)
        return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG, "%s: normal standard deviation (b) must be >= 0, got %g",
                            name, b);
    if (distribution == CHUTE_DIST_UNIFORM && a > b)
        return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG,
                            "%s: uniform lower bound (a = %g) must not exceed the upper bound (b = %g)", name, a, b);
    if (distribution == CHUTE_DIST_UNIFORM && !isfinite(b - a))
        return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG, "%s: uniform range b - a overflows (a = %g, b = %g)", name,
                            a, b);
    if (!mc->has_wind && (input == CHUTE_INPUT_WIND_SCALE || input == CHUTE_INPUT_WIND_DIRECTION_OFFSET_DEG ||
                          input == CHUTE_INPUT_WIND_SPEED_FACTOR || input == CHUTE_INPUT_TURBULENCE_FACTOR ||
                          input == CHUTE_INPUT_WIND_VERTICAL))
        return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG, "%s: the run has no wind (it was created calm)", name);
    if (input == CHUTE_INPUT_TURBULENCE_FACTOR) {
        const chute_wind *bw = NULL;
        int tm = CHUTE_TURBULENCE_NONE;
        chute_sim_get_wind(mc->base, &bw);
        if (bw) chute_wind_get_turbulence(bw, &tm, NULL, NULL, NULL);
        if (tm == CHUTE_TURBULENCE_NONE)
            return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG,
                                "%s: the run's wind has no turbulence (chute_wind_set_turbulence)", name);
    }
    if (!mc->has_canopy && (input == CHUTE_INPUT_CT_SCALE || input == CHUTE_INPUT_CN_SCALE ||
                            input == CHUTE_INPUT_DRAG_AREA_SCALE || input == CHUTE_INPUT_TILT_X_DEG ||
                            input == CHUTE_INPUT_TILT_Y_DEG))
        return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG, "%s: the base simulation has no canopy", name);
    /* A support that lies entirely outside the input's domain is an error now; a normal
     * tail that reaches outside makes single samples CHUTE_SAMPLE_INVALID_INPUT. */
    if (input == CHUTE_INPUT_PAYLOAD_MASS || input == CHUTE_INPUT_CT_SCALE || input == CHUTE_INPUT_CN_SCALE ||
        input == CHUTE_INPUT_WIND_SPEED_FACTOR || input == CHUTE_INPUT_DRAG_AREA_SCALE ||
        input == CHUTE_INPUT_TURBULENCE_FACTOR) {
        double hi = distribution == CHUTE_DIST_NORMAL ? a : b;
        int strict = input != CHUTE_INPUT_CN_SCALE && input != CHUTE_INPUT_WIND_SPEED_FACTOR &&
                     input != CHUTE_INPUT_TURBULENCE_FACTOR;
        if (strict ? !(hi > 0.0) : !(hi >= 0.0))
            return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG,
                                "%s must be %s 0: a %s distribution with a = %g, b = %g "
                                "would make at least half the samples invalid",
                                name, strict ? ">" : ">=", dist_name(distribution), a, b);
    }
    mc->inputs[input].dist = distribution;
    mc->inputs[input].a = a;
    mc->inputs[input].b = b;
    return CHUTE_OK;
}

int chute_mc_get_input(const chute_mc *mc, int input, int *distribution, double *a, double *b)
{
    if (!mc || input < 0 || input >= MC_NINPUTS) return CHUTE_E_INVALID_ARG;
    if (distribution) *distribution = mc->inputs[input].dist;
    if (a) *a = mc->inputs[input].a;
    if (b) *b = mc->inputs[input].b;
    return CHUTE_OK;
}

/* ------------------------------------------------------------------------------------ */
/* Result columns                                                                         */

/* capacity entries at a stride must be addressable: (capacity - 1) * stride + 1 elements. */
static int check_binding(chute_mc *mc, const char *what, size_t capacity, size_t stride, size_t elem)
{
    if (stride < 1)
        return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG, "%s: stride must be >= 1 element, got 0", what);
    if (capacity < 1)
        return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG, "%s: capacity must be >= 1 sample, got 0", what);
    if (capacity - 1 > (SIZE_MAX / elem - 1) / stride)
        return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG,
                            "%s: capacity %zu at stride %zu exceeds the address space", what, capacity, stride);
    return CHUTE_OK;
}

int chute_mc_bind_column(chute_mc *mc, int column, double *buffer, size_t capacity, size_t stride)
{
    MC_CHECK(mc);
    if (column < 0 || column >= MC_NCOLUMNS)
        return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG, "column must be in 0 .. %d (chute_mc_column), got %d",
                            MC_NCOLUMNS - 1, column);
    mc_binding *b = &mc->col[column];
    if (!buffer) {
        memset(b, 0, sizeof *b);
        return CHUTE_OK;
    }
    CH_TRY(check_binding(mc, chute_mc_column_name(column), capacity, stride, sizeof(double)));
    b->buf = buffer;
    b->cap = capacity;
    b->stride = stride;
    return CHUTE_OK;
}

int chute_mc_bind_status(chute_mc *mc, int32_t *buffer, size_t capacity, size_t stride)
{
    MC_CHECK(mc);
    if (!buffer) {
        mc->status_buf = NULL;
        mc->status_cap = mc->status_stride = 0;
        return CHUTE_OK;
    }
    CH_TRY(check_binding(mc, "status", capacity, stride, sizeof(int32_t)));
    mc->status_buf = buffer;
    mc->status_cap = capacity;
    mc->status_stride = stride;
    return CHUTE_OK;
}

