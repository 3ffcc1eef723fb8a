/*
 * The library's numerical settings: the one table of their names, defaults and bounds.
 * Setters validate against it (chute_i_check_param) and tools ask it (chute_param_get_info)
 * instead of copying numbers, so the two can never disagree.
 */
#include <stdio.h>
#include <string.h>
#include "internal.h"

typedef struct param_row {
    const char *name;
    double def, min, max;
    int flags;
    const char *why; /* where the default comes from */
} param_row;

#define INT CHUTE_PARAM_INTEGER
#define MINX CHUTE_PARAM_MIN_EXCLUSIVE

/* Indexed by chute_param. */
static const param_row params[] = {
    /* 1e-9 N: far below any line tension of interest, above the round-off of a 1e6 N/m line. */
    [CHUTE_PARAM_SIM_SOLVER_FORCE_TOL] = {"sim.solver_force_tol_N", 1e-9, 0.0, 1e6, MINX, "docs/model.md"},
    /* Newton converges in 1-3 iterations from the predictor; 100 leaves room for slack transitions. */
    [CHUTE_PARAM_SIM_SOLVER_MAX_ITERATIONS] = {"sim.solver_max_iterations", 100, 1, 10000, INT, "docs/model.md"},
    /* A line twice its unstretched length has left any physical regime: the step diverged. */
    [CHUTE_PARAM_SIM_MAX_STRETCH] = {"sim.max_stretch", 2.0, 1.0, 1000.0, MINX, "docs/model.md"},
    [CHUTE_PARAM_SIM_GRAVITY] = {"sim.gravity_m_s2", 9.80665, 0.0, 1000.0, 0, "standard gravity"},
    /* RK4 on case P in gusts is stable to 0.0126 s and lands within ~2 mm of converged at 0.01 s
     * (docs/performance.md); lighter payloads or stiffer lines need less. */
    [CHUTE_PARAM_SIM_STEP] = {"sim.step_s", 0.01, 0.0, 10.0, MINX, "docs/performance.md"},
    [CHUTE_PARAM_SIM_TIME_LIMIT] = {"sim.time_limit_s", 3600.0, 0.0, 1e9, MINX, "one hour of descent"},
    /* 1e8 steps is about 15 minutes of one core: a run that needs more is a mistake (dt far too
     * small), reported before it starts instead of hanging. */
    [CHUTE_PARAM_SIM_MAX_STEPS] = {"sim.max_steps", 1e8, 1.0, 1e15, INT, "bounded run time"},
    /* 2^40: streams 2 i and 2 i + 1 of the generator must not wrap around 2^64. */
    [CHUTE_PARAM_MC_SAMPLES] = {"mc.samples", 1000, 1, 1099511627776.0, INT, "docs/model.md"},
    [CHUTE_PARAM_MC_THREADS] = {"mc.threads", 0, 0, 1024, INT, "0 = online processors"},
    [CHUTE_PARAM_MC_PROGRESS_INTERVAL] = {"mc.progress_interval_s", 0.1, 0.0, 3600.0, 0, "10 reports a second"},
    /* Every uint64_t is a valid seed; as a double the bound is 2^64 - 1 rounded up. */
    [CHUTE_PARAM_MC_SEED] = {"mc.seed", 1, 0, 18446744073709551615.0, INT, "any 64-bit value"},
};
#undef INT
#undef MINX

#define NPARAMS ((int)(sizeof params / sizeof params[0]))

int chute_param_count(void) { return NPARAMS; }

const char *chute_param_name(int param) { return param >= 0 && param < NPARAMS ? params[param].name : NULL; }

int chute_param_find(const char *name, int *param)
{
    if (!name || !param) return CHUTE_E_INVALID_ARG;
    for (int i = 0; i < NPARAMS; i++)
        if (strcmp(params[i].name, name) == 0) {
            *param = i;
            return CHUTE_OK;
        }
    return CHUTE_E_INVALID_ARG;
}

int chute_param_get_info(int param, double *default_value, double *min, double *max, int *flags)
{
    if (param < 0 || param >= NPARAMS) return CHUTE_E_INVALID_ARG;
    const param_row *p = &params[param];
    if (default_value) *default_value = p->def;
    if (min) *min = p->min;
    if (max) *max = p->max;
    if (flags) *flags = p->flags;
    return CHUTE_OK;
}

double chute_i_param_default(int param) { return param >= 0 && param < NPARAMS ? params[param].def : NAN; }

int chute_i_check_param(chute_i_error *err, int param, const char *label, double v)
{
    if (param < 0 || param >= NPARAMS) return chute_i_fail(err, CHUTE_E_INVALID_ARG, "unknown setting %d", param);
    const param_row *p = &params[param];
    const char *name = label ? label : p->name;
    int lo_ok = (p->flags & CHUTE_PARAM_MIN_EXCLUSIVE) ? v > p->min : v >= p->min;
    int hi_ok = (p->flags & CHUTE_PARAM_MAX_EXCLUSIVE) ? v < p->max : v <= p->max;
    if (!isfinite(v) || !lo_ok || !hi_ok)
        return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s must be in %c%.15g, %.15g%c, got %.15g", name,
                            (p->flags & CHUTE_PARAM_MIN_EXCLUSIVE) ? '(' : '[', p->min, p->max,
                            (p->flags & CHUTE_PARAM_MAX_EXCLUSIVE) ? ')' : ']', v);
    if ((p->flags & CHUTE_PARAM_INTEGER) && v != floor(v))
        return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s must be a whole number, got %.15g", name, v);
    return CHUTE_OK;
}
