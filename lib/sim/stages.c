/*
 * The stage sequence of a descent (docs/model.md, "Stages"): its settings, its triggers,
 * what each stage does, and the stepping of a staged simulation.
 *
 * A sequence is [drogue] [deploy] [line_stretch [disreef ...]]. It begins (the release)
 * at the first step, run or update after the state was set: the canopy is packed on the
 * payload (its block of the state moves with the payload, its mass rides with it: the
 * equations are sim_rhs.c's packed form), and every stage whose trigger already holds fires
 * at once. Then each stage fires at the first instant its trigger holds:
 *   - time triggers (time since release, since the previous stage) are known instants: the
 *     step is cut there, so the stage fires at that time to round-off, whatever the step;
 *   - state triggers (altitude, height, dynamic pressure, speed falling to a value) are
 *     events of sim_events.c: the sub-step that crosses one is re-integrated from its start
 *     to the crossing (Newton on the sub-step length, safeguarded by bisection), and the
 *     stage fires there; the rest of the step follows, so the time grid is kept.
 * The ends of the drag-area fills (inflation.c) are cut the same way, as instants where the
 * equations of motion have a kink.
 *
 * A stage's action: the drogue opens; the deployment releases the drogue; the line stretch
 * creates the canopy body at the end of the lines (below) and starts its first fill; a
 * disreef starts the next fill. Stage times and altitudes are kept for the results.
 *
 * Line stretch geometry: the lines lie along u = -v_air / |v_air| from the payload (the
 * canopy trails behind it in the air; straight up in still air at rest). The confluence
 * point is at p + h u with h the largest distance at which every bridle still reaches it
 * (the tightest bridle just taut, as in the level release: h = min_i d_i.u + sqrt((d_i.u)^2
 * - |d_i|^2 + L_i^2), d_i from the payload's mass centre to attach point i); the riser runs on
 * along u, unstretched, to the canopy's attach point; the canopy's axis +z_b is along u and
 * its mass centre follows from its attach point; it moves with the payload's velocity,
 * without rotation. A bridle too short to reach the line p + s u is taken at its closest
 * approach (it starts stretched).
 *
 * The triggers and firing serve both models through a view of the state at one instant
 * (chute_i_stage_view: time, payload state, how the model gets the wind and density, its
 * part of a firing): the 6-DOF view below reads the simulation, pointmass.c has its own.
 *
 * Calls: sim_step.c (the sub-steps between stage instants, k1), sim_events.c (a state
 * trigger located inside a sub-step, re-integrated with sim_step.c's plain advance),
 * sim_state.c (the sub-step's snapshot), stable_step.c (is the step control due? If so the
 * rest of the step goes back to sim_dispatch.c, which cuts it), inflation.c (the fills),
 * peaks.c. Called by sim_dispatch.c (the 6-DOF step), pointmass.c (the 3-DOF model's
 * stages), sim_run.c (the stage column).
 */
#include <stdio.h>
#include <string.h>
#include "sim_internal.h"
#include "vec3.h"

#define SIM_CHECK(s) do { if (!(s)) return CHUTE_E_INVALID_ARG; chute_i_clear(&(s)->err); } while (0)

#define NKINDS (CHUTE_STAGE_DISREEF + 1)
#define NTRIGGERS (CHUTE_TRIGGER_SPEED + 1)

static const char *const kind_names[NKINDS] = {"drogue", "deploy", "line_stretch", "disreef"};
static const char *const trigger_names[NTRIGGERS] = {"time_s", "after_previous_s", "altitude_m",
                                                     "height_m", "dynamic_pressure_Pa", "speed_m_s"};

int chute_stage_kind_count(void) { return NKINDS; }
const char *chute_stage_kind_name(int k) { return k >= 0 && k < NKINDS ? kind_names[k] : NULL; }
int chute_stage_kind_find(const char *name, int *k) { return chute_i_find_name(kind_names, NKINDS, name, k); }
int chute_trigger_kind_count(void) { return NTRIGGERS; }
const char *chute_trigger_kind_name(int k) { return k >= 0 && k < NTRIGGERS ? trigger_names[k] : NULL; }
int chute_trigger_kind_find(const char *name, int *k) { return chute_i_find_name(trigger_names, NTRIGGERS, name, k); }

int chute_sim_get_stage_limit(size_t *max_stages)
{
    if (!max_stages) return CHUTE_E_INVALID_ARG;
    *max_stages = CH_MAX_STAGES;
    return CHUTE_OK;
}

/* ---------------------------------------------------------------- the sequence's settings */


/* A trigger value that can never be met, whatever the descent. */
static int check_trigger_value(chute_sim *s, size_t i, int kind, int trigger, double value)
{
    const char *kn = kind_names[kind], *tn = trigger_names[trigger];
    if (!isfinite(value))
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "stage %zu (%s): trigger %s must be finite, got %g", i, kn, tn,
                            value);
    switch (trigger) {
    case CHUTE_TRIGGER_TIME:
    case CHUTE_TRIGGER_AFTER_PREVIOUS:
        if (value < 0.0)
            return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                                "stage %zu (%s): trigger %s = %g s is before the %s: it can never fire", i, kn, tn, value,
                                trigger == CHUTE_TRIGGER_TIME ? "release" : "previous stage");
        break;
    case CHUTE_TRIGGER_HEIGHT:
        if (!(value > 0.0))
            return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                                "stage %zu (%s): trigger %s = %g m is not above the ground: the payload lands first, it "
                                "can never fire",
                                i, kn, tn, value);
        break;
    case CHUTE_TRIGGER_DYNAMIC_PRESSURE:
    case CHUTE_TRIGGER_SPEED:
        if (!(value > 0.0))
            return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                                "stage %zu (%s): trigger %s = %g must be > 0: it never falls below 0, the trigger can "
                                "never fire",
                                i, kn, tn, value);
        break;
    default: break;
    }
    return CHUTE_OK;
}

/* The order rules of chute_sim_add_stage against the stages already there. */
static int check_order(chute_sim *s, int kind, int trigger, double value)
{
    size_t i = s->nstages;
    const char *kn = kind_names[kind];
    if (i == CH_MAX_STAGES)
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "stage %zu (%s): a sequence has at most %d stages", i, kn,
                            CH_MAX_STAGES);
    size_t disreefs = 0;
    int have_ls = 0;
    for (size_t j = 0; j < i; j++) {
        const chute_i_stage *p = &s->stages[j];
        if (p->kind == CHUTE_STAGE_DISREEF) disreefs++;
        if (p->kind == CHUTE_STAGE_LINE_STRETCH) have_ls = 1;
        if (p->kind == kind && kind != CHUTE_STAGE_DISREEF)
            return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "stage %zu (%s): a second %s stage (stage %zu is one)", i,
                                kn, kn, j);
        if (p->kind > kind)
            return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                                "stage %zu (%s) comes after stage %zu (%s): stages out of order (drogue, deploy, "
                                "line_stretch, disreef)",
                                i, kn, j, kind_names[p->kind]);
        if (trigger == CHUTE_TRIGGER_TIME && p->trigger == CHUTE_TRIGGER_TIME && value < p->value)
            return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                                "stage %zu (%s): trigger time_s = %g s is before stage %zu's time_s = %g s: stages out of "
                                "order",
                                i, kn, value, j, p->value);
        if ((trigger == CHUTE_TRIGGER_ALTITUDE || trigger == CHUTE_TRIGGER_HEIGHT) && p->trigger == trigger &&
            value > p->value)
            return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                                "stage %zu (%s): trigger %s = %g m is above stage %zu's %s = %g m: the payload descends "
                                "through it first (stages out of order)",
                                i, kn, trigger_names[trigger], value, j, trigger_names[trigger], p->value);
    }
    if (kind == CHUTE_STAGE_DISREEF && !have_ls)
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                            "stage %zu (disreef): a disreef needs a line_stretch stage before it (stages out of order)", i);
    if (kind == CHUTE_STAGE_DISREEF && disreefs == CH_MAX_REEF)
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "stage %zu (disreef): at most %d disreef stages", i,
                            CH_MAX_REEF);
    return CHUTE_OK;
}

int chute_sim_add_stage(chute_sim *s, int kind, int trigger, double value)
{
    SIM_CHECK(s);
    if (!s->canopy)
        return chute_i_fail(&s->err, CHUTE_E_STATE, "stages need a canopy: this simulation's riser ends at a fixed anchor");
    if (kind < 0 || kind >= NKINDS)
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "stage kind must be in 0 .. %d (chute_stage_kind), got %d",
                            NKINDS - 1, kind);
    if (trigger < 0 || trigger >= NTRIGGERS)
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                            "stage %zu (%s): trigger must be in 0 .. %d (chute_trigger_kind), got %d", s->nstages,
                            kind_names[kind], NTRIGGERS - 1, trigger);
    CH_TRY(check_trigger_value(s, s->nstages, kind, trigger, value));
    CH_TRY(check_order(s, kind, trigger, value));
    chute_i_stage *st = &s->stages[s->nstages++];
    st->kind = kind;
    st->trigger = trigger;
    st->value = value;
    s->staged = 1;
    s->st.started = 0;
    s->k1_valid = 0;
    return CHUTE_OK;
}

int chute_sim_clear_stages(chute_sim *s)
{
    SIM_CHECK(s);
    s->nstages = 0;
    s->staged = 0;
    memset(&s->st, 0, sizeof s->st);
    s->k1_valid = 0;
    return CHUTE_OK;
}

int chute_sim_get_stage_count(const chute_sim *s, size_t *count)
{
    if (!s || !count) return CHUTE_E_INVALID_ARG;
    *count = s->nstages;
    return CHUTE_OK;
}

int chute_sim_get_stage(const chute_sim *s, size_t i, int *kind, int *trigger, double *value)
{
    if (!s || i >= s->nstages) return CHUTE_E_INVALID_ARG;
    if (kind) *kind = s->stages[i].kind;
    if (trigger) *trigger = s->stages[i].trigger;
    if (value) *value = s->stages[i].value;
    return CHUTE_OK;
}

int chute_i_stages_check(chute_sim *s, double t_max)
{
    if (!s->staged) return CHUTE_OK;
    size_t disreefs = 0;
    for (size_t i = 0; i < s->nstages; i++) {
        const chute_i_stage *p = &s->stages[i];
        const char *kn = kind_names[p->kind];
        if (p->kind == CHUTE_STAGE_DISREEF) disreefs++;
        if (p->kind == CHUTE_STAGE_DROGUE && !(s->drogue_area > 0.0))
            return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                                "stage %zu (drogue): the drogue has no drag area (chute_sim_set_drogue cd_area_m2 = 0)", i);
        if (p->trigger == CHUTE_TRIGGER_ALTITUDE && !(p->value > s->ground))
            return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                                "stage %zu (%s): trigger altitude_m = %g m is not above the ground altitude %g m: the "
                                "payload lands first, it can never fire",
                                i, kn, p->value, s->ground);
        if (isfinite(t_max) && p->trigger == CHUTE_TRIGGER_TIME && !(s->t + p->value < t_max))
            return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                                "stage %zu (%s): trigger time_s = %g s is not before the time limit (%g s from t = %g s): "
                                "it can never fire",
                                i, kn, p->value, t_max - s->t, s->t);
    }
    if (disreefs != s->nreef)
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                            "the sequence has %zu disreef stage%s but the reefing %zu reefed fraction%s: one disreef "
                            "per reefed fraction",
                            disreefs, disreefs == 1 ? "" : "s", s->nreef, s->nreef == 1 ? "" : "s");
    return CHUTE_OK;
}

/* ---------------------------------------------------------------- results */

int chute_sim_get_stage_time(const chute_sim *s, size_t i, double *t, double *z)
{
    if (!s || i >= s->nstages) return CHUTE_E_INVALID_ARG;
    if (!s->st.started || i >= s->st.next) return CHUTE_E_STATE;
    if (t) *t = s->st.t_fired[i];
    if (z) *z = s->st.z_fired[i];
    return CHUTE_OK;
}

int chute_sim_get_full_inflation_time(const chute_sim *s, double *t, double *z)
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (!s->staged || !s->st.started || !isfinite(s->st.z_full)) return CHUTE_E_STATE;
    if (t) *t = s->st.t_full;
    if (z) *z = s->st.z_full;
    return CHUTE_OK;
}

double chute_i_stages_fired(const chute_sim *s) { return s->staged && s->st.started ? (double)s->st.next : 0.0; }

int chute_sim_get_stage_state(const chute_sim *s, size_t *fired, double *area_fraction)
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (fired) *fired = s->staged && s->st.started ? s->st.next : 0;
    if (area_fraction) *area_fraction = s->staged && !s->st.started ? 0.0 : chute_i_area_fraction(s, s->t);
    return CHUTE_OK;
}

int chute_sim_get_max_riser_tension(const chute_sim *s, double *T, double *t)
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (T) *T = s->max_riser;
    if (t) *t = s->max_riser_t;
    return CHUTE_OK;
}

/* ---------------------------------------------------------------- triggers (both models) */

const chute_i_stage *chute_i_stages_next(const chute_sim *s)
{
    return s->st.next < s->nstages ? &s->stages[s->st.next] : NULL;
}

/* Time of the previous stage (the release for the first). */
static double previous_time(const chute_sim *s, size_t i)
{
    return i == 0 ? s->st.t_release : s->st.t_fired[i - 1];
}

double chute_i_stage_trigger_time(const chute_sim *s, size_t i)
{
    const chute_i_stage *p = &s->stages[i];
    return (p->trigger == CHUTE_TRIGGER_TIME ? s->st.t_release : previous_time(s, i)) + p->value;
}

double chute_i_stage_trigger_z(const chute_sim *s, size_t i)
{
    const chute_i_stage *p = &s->stages[i];
    return p->trigger == CHUTE_TRIGGER_HEIGHT ? s->ground + p->value : p->value;
}

int chute_i_stage_trigger_g(const chute_sim *s, size_t i, const chute_i_stage_view *v, double *g, double *rate)
{
    const chute_i_stage *p = &s->stages[i];
    const double *y = v->y;
    double va[3], V, rho = 0.0;
    switch (p->trigger) {
    case CHUTE_TRIGGER_ALTITUDE:
        if (rate) *rate = y[5];
        *g = y[2] - p->value;
        return CHUTE_OK;
    case CHUTE_TRIGGER_HEIGHT:
        if (rate) *rate = y[5];
        *g = y[2] - s->ground - p->value;
        return CHUTE_OK;
    case CHUTE_TRIGGER_DYNAMIC_PRESSURE:
        CH_TRY(v->air(v, va, &rho));
        V = v3_norm(va);
        if (rate) *rate = rho * v3_dot(va, v->acc); /* d(rho V^2 / 2)/dt, density change left out */
        *g = 0.5 * rho * V * V - p->value;
        return CHUTE_OK;
    default: /* CHUTE_TRIGGER_SPEED */
        CH_TRY(v->air(v, va, NULL));
        V = v3_norm(va);
        if (rate) *rate = V > 0.0 ? v3_dot(va, v->acc) / V : 0.0;
        *g = V - p->value;
        return CHUTE_OK;
    }
}

int chute_i_stage_holds(const chute_sim *s, size_t i, const chute_i_stage_view *v, int *holds)
{
    int trigger = s->stages[i].trigger;
    if (chute_i_trigger_is_time(trigger)) {
        *holds = v->t >= chute_i_stage_trigger_time(s, i) - v->time_slack;
    } else if (v->z_exact && chute_i_trigger_is_z(trigger)) {
        *holds = v->y[2] <= chute_i_stage_trigger_z(s, i);
    } else {
        double g;
        CH_TRY(chute_i_stage_trigger_g(s, i, v, &g, NULL));
        *holds = g <= 0.0;
    }
    return CHUTE_OK;
}

/* ---------------------------------------------------------------- stage actions */

/* Rotation taking +z to the unit vector u (the shortest one), as a quaternion. */
static void quat_z_to(const double u[3], double q[4])
{
    if (u[2] < -1.0 + 1e-12) {
        q[0] = 0.0, q[1] = 1.0, q[2] = 0.0, q[3] = 0.0; /* straight down: half a turn about x */
        return;
    }
    q[0] = 1.0 + u[2];
    q[1] = -u[1];
    q[2] = u[0];
    q[3] = 0.0;
    quat_normalize(q);
}

/* Line stretch: the canopy body at the end of the lines (geometry at the top of the file). */
static void stretch_lines(chute_sim *s, const double vair[3], double V)
{
    double *P = s->y, Rp[9], u[3];
    quat_to_matrix(Rp, P + 6);
    if (V > 1e-9) v3_scale(u, vair, -1.0 / V);
    else v3_set(u, 0.0, 0.0, 1.0);
    double h = HUGE_VAL;
    for (size_t i = 0; i < s->net->nbridles; i++) {
        const chute_i_line *b = &s->net->bridles[i];
        double d[3];
        m3_mul_v(d, Rp, s->payload->attach + 3 * b->attach);
        double du = v3_dot(d, u), disc = du * du - v3_dot(d, d) + b->L0 * b->L0;
        double hi = du + sqrt(disc > 0.0 ? disc : 0.0);
        if (hi < h) h = hi;
    }
    double node[3], A[3], q[4], Rc[9], ra[3];
    v3_copy(node, P);
    v3_axpy(node, h, u);
    v3_copy(A, node);
    v3_axpy(A, s->net->riser.L0, u);
    quat_z_to(u, q);
    quat_to_matrix(Rc, q);
    m3_mul_v(ra, Rc, s->canopy->attach);
    double *C = s->y + s->oc;
    v3_sub(C, A, ra);
    v3_copy(C + 3, P + 3);
    memcpy(C + 6, q, sizeof q);
    v3_set(C + 10, 0.0, 0.0, 0.0);
    v3_copy(s->node, node);
    if (s->massive_node) {
        v3_copy(s->y + s->on, node);
        v3_copy(s->y + s->on + 3, P + 3);
    }
    /* A new geometry: the solver starts from the placed point, the zones are re-locked. */
    s->node_given = 1;
    s->centroid_valid = 0;
    s->cache.valid = 0;
    s->zones_valid = 0;
}

/* The canopy (and a massive confluence point) packed on the payload: they move with it. */
static void pack(chute_sim *s)
{
    double *C = s->y + s->oc;
    v3_copy(C, s->y);
    v3_copy(C + 3, s->y + 3);
    v3_set(C + 10, 0.0, 0.0, 0.0);
    v3_copy(s->node, s->y);
    if (s->massive_node) {
        v3_copy(s->y + s->on, s->y);
        v3_copy(s->y + s->on + 3, s->y + 3);
    }
    s->centroid_valid = 0;
    s->cache.valid = 0;
    s->zones_valid = 0;
}

static void stage_fired(chute_sim *s, size_t i, double t, double z, double V)
{
    chute_i_stage_state *st = &s->st;
    st->t_fired[i] = t;
    st->z_fired[i] = z;
    st->next = i + 1;
    switch (s->stages[i].kind) {
    case CHUTE_STAGE_DROGUE:
        st->drogue_on = 1;
        st->drogue_t0 = t;
        break;
    case CHUTE_STAGE_DEPLOY:
        st->drogue_on = 0;
        break;
    case CHUTE_STAGE_LINE_STRETCH:
        st->drogue_on = 0;
        st->phase = CH_PHASE_OPEN;
        chute_i_fill_start(s, t, V);
        break;
    default: /* CHUTE_STAGE_DISREEF */
        chute_i_fill_start(s, t, V);
        break;
    }
}

/* Fires stage i at the view's instant: the model lays out what it needs (the 6-DOF canopy
 * body at line stretch, the 3-DOF state put in the simulation's), then the stage state
 * changes; the model's part after it. The stage state does not read the canopy body, nor
 * the canopy body the stage state. */
static void stage_fire(chute_sim *s, size_t i, const chute_i_stage_view *v)
{
    double va[3];
    if (v->air(v, va, NULL) != CHUTE_OK) v3_copy(va, v->y + 3); /* it was just evaluated here: calm */
    double V = v3_norm(va);
    if (v->fire_before) v->fire_before(v, i, va, V);
    stage_fired(s, i, v->t, v->y[2], V);
    if (v->fire_after) v->fire_after(v, i);
}

/* Each firing may change the state; the next trigger is tested on the state it left (after
 * the model's refresh, so that a 6-DOF speed or dynamic pressure sees the new wind). */
int chute_i_stages_fire_ready(chute_sim *s, const chute_i_stage_view *v, int *fired)
{
    *fired = 0;
    while (s->st.next < s->nstages) {
        if (v->refresh) CH_TRY(v->refresh(v));
        int holds;
        CH_TRY(chute_i_stage_holds(s, s->st.next, v, &holds));
        if (!holds) break;
        stage_fire(s, s->st.next, v);
        *fired = 1;
    }
    return CHUTE_OK;
}

void chute_i_stages_start(chute_sim *s, double t)
{
    chute_i_stage_state *st = &s->st;
    memset(st, 0, sizeof *st);
    st->started = 1;
    st->phase = CH_PHASE_PACKED;
    st->t_release = t;
    st->t_full = st->z_full = NAN;
    for (size_t i = 0; i < CH_MAX_STAGES; i++) st->t_fired[i] = st->z_fired[i] = NAN;
}

/* Reaching the end of a fill: the full area is reached at the last one. */
void chute_i_stages_fill_end(chute_sim *s, double t, double z)
{
    chute_i_stage_state *st = &s->st;
    if (st->phase == CH_PHASE_OPEN && st->fills == s->nreef + 1 && t >= st->t_full && !isfinite(st->z_full))
        st->z_full = z;
}

/* ---------------------------------------------------------------- the 6-DOF model's view */

/* The payload's air velocity at the current state (wind of the last evaluation, which is at
 * this state: the stepper evaluates at every step's end); the density from the atmosphere. */
static int view6_air(const chute_i_stage_view *v, double va[3], double *rho)
{
    const chute_sim *s = v->ctx;
    v3_sub(va, s->y + 3, s->wind_payload);
    if (rho) chute_atmosphere_at(s->atm, s->y[2], rho, NULL, NULL, NULL);
    return CHUTE_OK;
}

static int view6_refresh(const chute_i_stage_view *v) { return chute_i_sim_ensure_k1(v->ctx); }

static void view6_before(const chute_i_stage_view *v, size_t i, const double va[3], double V)
{
    chute_sim *s = v->ctx;
    if (s->stages[i].kind == CHUTE_STAGE_LINE_STRETCH) stretch_lines(s, va, V);
}

static void view6_after(const chute_i_stage_view *v, size_t i)
{
    (void)i;
    chute_sim *s = v->ctx;
    s->k1_valid = 0; /* the equations of motion changed */
    chute_i_peaks_break(&s->pk); /* the loads may jump: no parabola through the instant */
}

/* The simulation's current state as the triggers see it (its time, its payload, k1's
 * acceleration). */
static chute_i_stage_view view6(const chute_sim *s)
{
    chute_i_stage_view v = {.t = s->t, .y = s->y, .acc = s->k1 + 3, .time_slack = 0.0, .z_exact = 0,
                            .air = view6_air, .refresh = view6_refresh, .fire_before = view6_before,
                            .fire_after = view6_after, .ctx = (void *)s};
    return v;
}

/* g of a state trigger at the current state, as an event's value (sim_events.c). */
static double trigger_value(const chute_sim *s, const void *ctx, double *rate)
{
    chute_i_stage_view v = view6(s);
    double g = 0.0;
    chute_i_stage_trigger_g(s, (size_t)((const chute_i_stage *)ctx - s->stages), &v, &g, rate); /* cannot fail */
    return g;
}

/* Tolerance on g of a located state trigger: 1e-9 of its unit (m, Pa, m/s), as the landing. */
static chute_i_event trigger_event(const chute_sim *s, size_t i)
{
    chute_i_event ev = {kind_names[s->stages[i].kind], -1, 1e-9, trigger_value, NULL, &s->stages[i]};
    return ev;
}

/* Fires, at the current instant, every stage in turn whose trigger holds, each on its own
 * evaluation of the state the last one left; k1 at the end. */
static int fire_ready(chute_sim *s)
{
    if (s->st.next >= s->nstages) return chute_i_sim_ensure_k1(s); /* all fired (every step after the last) */
    chute_i_stage_view v = view6(s);
    int fired;
    CH_TRY(chute_i_stages_fire_ready(s, &v, &fired));
    return chute_i_sim_ensure_k1(s);
}

/* One stage fired by the stepping (a located trigger) at the current instant. */
static void fire(chute_sim *s, size_t i)
{
    chute_i_stage_view v = view6(s);
    stage_fire(s, i, &v);
}

int chute_i_stages_begin(chute_sim *s)
{
    if (!s->staged || s->st.started) return CHUTE_OK;
    chute_i_stages_start(s, s->t);
    pack(s);
    s->k1_valid = 0;
    return fire_ready(s);
}

/* ---------------------------------------------------------------- stepping (6-DOF) */

int chute_i_stages_advance(chute_sim *s, double dt, int *handoff, double *rest)
{
    double remaining = dt;
    *handoff = 0;
    while (remaining > 1e-12 * dt) {
        chute_i_stage_state *st = &s->st;
        size_t nx = st->next;
        int have_next = nx < s->nstages;
        int timed = have_next && chute_i_trigger_is_time(s->stages[nx].trigger);
        int located = have_next && !timed;
        /* The next instant the step must stop at: a time trigger or a fill's end. */
        double t_trig = timed ? chute_i_stage_trigger_time(s, nx) : HUGE_VAL, t_kink = chute_i_fill_next_kink(s, s->t);
        double t_ev = t_trig < t_kink ? t_trig : t_kink;
        double h = remaining;
        int cut = t_ev - s->t < remaining - 1e-9 * dt;
        if (cut) h = t_ev - s->t;
        double g0 = 0.0;
        chute_i_event ev;
        if (located) {
            ev = trigger_event(s, nx);
            CH_TRY(chute_i_sim_ensure_k1(s));
            chute_i_sim_save_to(s, &s->sub);
            g0 = ev.value(s, ev.ctx, NULL);
        }
        CH_TRY(chute_i_sim_advance_plain(s, h));
        if (located && chute_i_event_crossed(&ev, g0, ev.value(s, ev.ctx, NULL))) {
            CH_TRY(chute_i_event_locate_from(s, &ev, g0, h, &s->sub, chute_i_sim_advance_plain));
            remaining -= s->t - s->sub.t;
            fire(s, nx);
            CH_TRY(fire_ready(s));
            if (s->step_control && chute_i_step_control_due(s)) {
                *handoff = 1; /* the step control takes the rest */
                *rest = remaining;
                return CHUTE_OK;
            }
            continue;
        }
        remaining -= h;
        /* At a cut instant the time is set to it exactly (t + h may round off it by an ulp);
         * a step that ends within 1e-9 dt of a time trigger has reached it. */
        if (cut) s->t = t_ev;
        else if (t_trig - s->t <= 1e-9 * dt) s->t = s->t > t_trig ? s->t : t_trig;
        chute_i_stages_fill_end(s, s->t, s->y[2]);
        size_t fired = s->st.next;
        CH_TRY(fire_ready(s));
        /* A stage that just fired may load the riser at once (an instant inflation): the rest
         * of the step is cut as the step control would have cut it. */
        if (s->st.next != fired && s->step_control && remaining > 1e-12 * dt && chute_i_step_control_due(s)) {
            *handoff = 1;
            *rest = remaining;
            return CHUTE_OK;
        }
    }
    return CHUTE_OK;
}
