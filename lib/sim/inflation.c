/*
 * Drag-area schedules of a staged descent (docs/model.md, "Inflation"): the canopy's, from
 * line stretch through its reefing stages to full, and the drogue's.
 *
 * A fill takes the area fraction f = S/S0 from f_from to f_to over t_f:
 *     f(t) = f_from + (f_to - f_from) ((t - t0) / t_f)^n,   t0 <= t <= t0 + t_f,
 * with the shape exponent n (1 linear, 2 quadratic growth of the drag area, as the
 * "openness" laws of simple inflation models; any n > 0). The first fill starts at line
 * stretch from f = 0 (the canopy's mouth closed, no drag) and goes to the first reefed
 * fraction, or to 1 unreefed; each disreef starts the next from where the area is. The fill
 * time is given, or follows from a fill distance (Knacke, Parachute Recovery Systems Design
 * Manual, 1992, Sec. 5.5: the canopy fills while the air travels a fixed number of
 * diameters, t_f = n_fill D0 / v, v the speed at line stretch). The drogue fills linearly
 * over its own fill time from its stage.
 *
 * A schedule is an explicit function of time, evaluated at every RK4 stage; its kinks (the
 * end of a fill) are instants where the stepper cuts the step (stages.c), so that no RK4
 * step straddles one and the integration keeps its order.
 *
 * Calls: nothing of the stepping (the schedules read the stage state only). Called by
 * sim_rhs.c and pointmass_ode.c (the areas), stages.c (a fill's start, the kinks),
 * sim_dispatch.c and pointmass.c (the kinks), sim_run.c (the area column).
 */
#include <string.h>
#include "sim_internal.h"

#define SIM_CHECK(s) do { if (!(s)) return CHUTE_E_INVALID_ARG; chute_i_clear(&(s)->err); } while (0)

/* Fill times and distances: positive and at most a day / 1e6 diameters (a typo guard). */
#define FILL_MAX 86400.0
/* The fill distance at a speed below this (m/s) takes this speed: a canopy at rest would
 * otherwise never fill. */
#define FILL_MIN_SPEED 1e-3

static double fill_at(double f0, double f1, double t0, double tf, double n, double t)
{
    if (!(tf > 0.0) || t >= t0 + tf) return f1;
    if (t <= t0) return f0;
    double x = (t - t0) / tf;
    double p = n == 1.0 ? x : (n == 2.0 ? x * x : pow(x, n));
    return f0 + (f1 - f0) * p;
}

double chute_i_area_fraction(const chute_sim *s, double t)
{
    if (!s->staged) return 1.0;
    const chute_i_stage_state *st = &s->st;
    if (st->phase == CH_PHASE_PACKED) return 0.0;
    return fill_at(st->f_from, st->f_to, st->fill_t0, st->fill_tf, s->fill_exponent, t);
}

double chute_i_drogue_area(const chute_sim *s, double t)
{
    if (!s->st.drogue_on) return 0.0;
    return s->drogue_area * fill_at(0.0, 1.0, s->st.drogue_t0, s->drogue_fill_s, 1.0, t);
}

void chute_i_fill_start(chute_sim *s, double t, double v_air)
{
    chute_i_stage_state *st = &s->st;
    size_t k = st->fills;
    double from = k == 0 ? 0.0 : chute_i_area_fraction(s, t);
    double tf;
    if (k == 0) {
        if (s->fill_kind == CHUTE_FILL_TIME) tf = s->fill_value;
        else if (s->fill_kind == CHUTE_FILL_DISTANCE)
            tf = s->fill_value * s->canopy->D0 / (v_air > FILL_MIN_SPEED ? v_air : FILL_MIN_SPEED);
        else tf = 0.0;
    } else {
        tf = s->reef_fill_s[k - 1];
    }
    st->f_from = from;
    st->f_to = k < s->nreef ? s->reef_fraction[k] : 1.0;
    st->fill_t0 = t;
    st->fill_tf = tf;
    st->fills = k + 1;
    if (k == s->nreef) {
        st->t_full = t + tf;
        if (!(tf > 0.0)) st->z_full = s->y[2];
    }
}

double chute_i_fill_next_kink(const chute_sim *s, double t)
{
    const chute_i_stage_state *st = &s->st;
    double next = HUGE_VAL;
    if (st->phase == CH_PHASE_OPEN && st->fill_tf > 0.0) {
        double end = st->fill_t0 + st->fill_tf;
        if (end > t) next = end;
    }
    if (st->drogue_on && s->drogue_fill_s > 0.0) {
        double end = st->drogue_t0 + s->drogue_fill_s;
        if (end > t && end < next) next = end;
    }
    return next;
}

/* ---------------------------------------------------------------- settings */

/* A schedule changed: a descent in progress would mix two; the next run begins afresh. */
static void schedule_changed(chute_sim *s)
{
    s->st.started = 0;
    s->k1_valid = 0;
}

int chute_sim_set_inflation(chute_sim *s, int kind, double value, double exponent)
{
    SIM_CHECK(s);
    if (kind < CHUTE_FILL_INSTANT || kind > CHUTE_FILL_DISTANCE)
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                            "inflation fill_kind must be CHUTE_FILL_INSTANT (0), _TIME (1) or _DISTANCE (2), got %d",
                            kind);
    const char *name = kind == CHUTE_FILL_TIME ? "inflation fill_time_s" : "inflation fill_distance (n_fill)";
    if (kind != CHUTE_FILL_INSTANT && !(value > 0.0 && value <= FILL_MAX))
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "%s must be > 0 and at most %g, got %g", name, FILL_MAX,
                            value);
    if (!(exponent > 0.0 && exponent <= 100.0))
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "inflation exponent must be in (0, 100], got %g", exponent);
    s->fill_kind = kind;
    s->fill_value = kind == CHUTE_FILL_INSTANT ? 0.0 : value;
    s->fill_exponent = exponent;
    schedule_changed(s);
    return CHUTE_OK;
}

int chute_sim_get_inflation(const chute_sim *s, int *kind, double *value, double *exponent)
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (kind) *kind = s->fill_kind;
    if (value) *value = s->fill_value;
    if (exponent) *exponent = s->fill_exponent;
    return CHUTE_OK;
}

int chute_sim_set_reefing(chute_sim *s, size_t n, const double *fraction, const double *fill_time_s)
{
    SIM_CHECK(s);
    if (n > CH_MAX_REEF)
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "reefing: at most %d stages, got %zu", CH_MAX_REEF, n);
    if (n && (!fraction || !fill_time_s))
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "reefing: %s must not be NULL with %zu stages",
                            !fraction ? "fraction" : "fill_time_s", n);
    for (size_t k = 0; k < n; k++) {
        if (!(fraction[k] > 0.0 && fraction[k] <= 1.0))
            return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "reefing fraction[%zu] must be in (0, 1], got %g", k,
                                fraction[k]);
        if (k && fraction[k] < fraction[k - 1])
            return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                                "reefing fraction[%zu] = %g is below fraction[%zu] = %g: a disreef only opens the canopy "
                                "further (stages out of order)",
                                k, fraction[k], k - 1, fraction[k - 1]);
        if (!(fill_time_s[k] > 0.0 && fill_time_s[k] <= FILL_MAX))
            return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "reefing fill_time_s[%zu] must be > 0 and at most %g, got %g",
                                k, FILL_MAX, fill_time_s[k]);
    }
    s->nreef = n;
    if (n) {
        memcpy(s->reef_fraction, fraction, n * sizeof *fraction);
        memcpy(s->reef_fill_s, fill_time_s, n * sizeof *fill_time_s);
    }
    schedule_changed(s);
    return CHUTE_OK;
}

int chute_sim_get_reefing(const chute_sim *s, size_t capacity, double *fraction, double *fill_time_s, size_t *n)
{
    if (!s || !n) return CHUTE_E_INVALID_ARG;
    *n = s->nreef;
    if (!fraction && !fill_time_s) return CHUTE_OK;
    if (capacity < s->nreef) return CHUTE_E_BUFFER;
    if (fraction && s->nreef) memcpy(fraction, s->reef_fraction, s->nreef * sizeof *fraction);
    if (fill_time_s && s->nreef) memcpy(fill_time_s, s->reef_fill_s, s->nreef * sizeof *fill_time_s);
    return CHUTE_OK;
}

int chute_sim_set_drogue(chute_sim *s, double area, double fill_s, const double attach[3])
{
    SIM_CHECK(s);
    CH_TRY(chute_i_check_range_or_zero(&s->err, "drogue cd_area_m2", area, CH_AREA_MIN_M2, CH_AREA_MAX_M2, "m^2"));
    if (!(fill_s >= 0.0 && fill_s <= FILL_MAX))
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "drogue fill_time_s must be in [0, %g] s, got %g", FILL_MAX,
                            fill_s);
    CH_TRY(chute_i_check_vec3(&s->err, "drogue attach_m", attach));
    CH_TRY(chute_i_check_vec3_magnitude(&s->err, "drogue attach_m", attach, CH_LENGTH_MAX_M, "m"));
    s->drogue_area = area;
    s->drogue_fill_s = fill_s;
    memcpy(s->drogue_attach, attach, sizeof s->drogue_attach);
    schedule_changed(s);
    return CHUTE_OK;
}

int chute_sim_get_drogue(const chute_sim *s, double *area, double *fill_s, double attach[3])
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (area) *area = s->drogue_area;
    if (fill_s) *fill_s = s->drogue_fill_s;
    if (attach) memcpy(attach, s->drogue_attach, sizeof s->drogue_attach);
    return CHUTE_OK;
}
