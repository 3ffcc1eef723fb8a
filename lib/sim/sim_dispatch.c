/*
 * The dispatcher of the time step: the public calls that advance a simulation
 * (chute_sim_step, chute_sim_update, chute_sim_run_to_landing and its retry at half the
 * step), the model chosen once (chute_sim_set_model sets s->ops, the model's table of
 * functions), and the 6-DOF model's table: its run loop and its choice of what one step of
 * dt is (cut into stable sub-steps at a high line load, staged, or plain RK4 with gust-zone
 * splitting).
 *
 * Calls: the models' entries through s->ops (the 3-DOF model is pointmass.c's table);
 * stages.c (the sequence: its check, begin and staged stepping, which hands the rest of a
 * step back here when the step control is due), stable_step.c (the auto step, the step
 * control's plan), sim_step.c (RK4), sim_events.c (the landing), peaks_opening.c (an
 * opening integrated again) and peaks.c, sim_state.c (the release, the snapshots),
 * sim_run.c (the watchers). Nothing below calls back into this file except through s->ops
 * or a function it passes down (sim_internal.h draws the graph).
 *
 * A new integrator of a model is one more table (its advance, or its own run) and one line
 * in model_ops below; a new model is a table and a name.
 */
#include <stdio.h>
#include <string.h>
#include "sim_internal.h"
#include "vec3.h"

#define SIM_CHECK(s) do { if (!(s)) return CHUTE_E_INVALID_ARG; chute_i_clear(&(s)->err); } while (0)

/* ---------------------------------------------------------------- the 6-DOF step */

/* A step of dt cut into the sub-steps stable at the current line load (stable_step.c). */
static int control_advance(chute_sim *s, double dt)
{
    long m;
    double h;
    CH_TRY(chute_i_step_control_plan(s, dt, &m, &h));
    double done = 0.0;
    for (long j = 0; j < m; j++) {
        double hj = j + 1 == m ? dt - done : h; /* the last sub-step ends the step on its grid */
        CH_TRY(chute_i_sim_advance_staged(s, hj));
        done += hj;
    }
    return CHUTE_OK;
}

/* A staged simulation also cuts its steps at stage instants and fires the stages (stages.c). */
int chute_i_sim_advance_staged(chute_sim *s, double dt)
{
    if (!s->staged) return chute_i_sim_advance_plain(s, dt);
    int handoff;
    double rest;
    CH_TRY(chute_i_stages_advance(s, dt, &handoff, &rest));
    return handoff ? control_advance(s, rest) : CHUTE_OK;
}

int chute_i_sim_advance(chute_sim *s, double dt)
{
    if (s->step_control) {
        CH_TRY(chute_i_sim_ensure_k1(s)); /* the load at this state */
        if (chute_i_step_control_due(s)) return control_advance(s, dt);
    }
    return chute_i_sim_advance_staged(s, dt);
}

int chute_sim_step(chute_sim *s, double dt)
{
    if (!s) return CHUTE_E_INVALID_ARG;
    chute_i_clear(&s->err);
    CH_TRY(chute_i_check_positive(&s->err, "dt_s", dt));
    if (!s->ops->advance)
        return chute_i_fail(&s->err, CHUTE_E_STATE,
                            "chute_sim_step integrates the 6-DOF model: this simulation's model is %s "
                            "(chute_sim_run_to_landing runs it)",
                            chute_model_name(s->model));
    chute_i_sim_keep_release(s);
    chute_i_geo_begin(s);
    if (s->staged) {
        CH_TRY(chute_i_stages_check(s, HUGE_VAL));
        int rc = chute_i_stages_begin(s);
        if (rc) return chute_i_sim_step_failed(s, rc, dt);
    }
    chute_i_sim_save(s);
    int rc = s->ops->advance(s, dt);
    if (rc == CHUTE_OK) {
        chute_i_geo_step(s, s->y, s->t); /* the accepted step's end: the geographic track follows */
        return CHUTE_OK;
    }
    chute_i_sim_restore(s, 1);
    return chute_i_sim_step_failed(s, rc, dt);
}

int chute_sim_update(chute_sim *s)
{
    SIM_CHECK(s);
    s->k1_valid = 0;
    CH_TRY(chute_i_stages_begin(s));
    return chute_i_sim_ensure_k1(s);
}

/* ---------------------------------------------------------------- the 6-DOF run */

/* Something done every `every` steps: intervals of simulated time rounded to whole steps. */
typedef struct schedule {
    long every, since;
} schedule;

static schedule every_interval(double interval, double dt)
{
    double r = floor(interval / dt + 0.5);
    schedule c = {r < 1.0 ? 1 : (r > 1e9 ? 1000000000L : (long)r), 0};
    return c;
}

/* Counts one step; true when the thing is due. */
static int due(schedule *c)
{
    if (++c->since < c->every) return 0;
    c->since = 0;
    return 1;
}

/* The 6-DOF table's run: steps of dt on the grid (each the table's advance), the landing
 * located inside the step that crosses the ground, the watchers served at step ends. */
static int run6(chute_sim *s, double dt, double t_max)
{
    CH_TRY(chute_i_stages_check(s, t_max));
    CH_TRY(chute_i_sim_run_start(s));
    chute_i_sim_save(s);
    int rc = chute_i_stages_begin(s);
    if (rc == CHUTE_OK) rc = chute_i_sim_ensure_k1(s);
    if (rc) {
        chute_i_sim_restore(s, 1);
        return rc;
    }
    if (s->alpha_deg > s->max_alpha_deg) s->max_alpha_deg = s->alpha_deg;
    double pv[CH_NPEAKS];
    chute_i_sim_peak_values(s, pv);
    pv[CHUTE_PEAK_RISER_TENSION] = -HUGE_VAL; /* the riser's peak is one of step ends */
    chute_i_peaks_sample(&s->pk, s->t, pv);
    CH_TRY(chute_i_sim_record(s, 1, 1));
    schedule rec = every_interval(s->rec_interval, dt), buf = every_interval(s->buf_interval, dt);
    schedule prog = every_interval(s->prog_interval, dt);
    /* Without a terrain: the constant ground, the event and the loop as they always were. */
    const chute_i_event *land = s->terrain ? &chute_i_terrain_landing_event : &chute_i_landing_event;
    double gt = 0.0; /* with a terrain: g = z - h(x, y) of the current state */
    s->terrain_rc = 0;
    if (s->terrain) CH_TRY(chute_i_terrain_gap(s, s->y, &gt, NULL));
    while (s->terrain ? gt > 0.0 : s->y[2] > s->ground) {
        if (chute_i_sim_interrupted(s)) return CHUTE_E_CANCELLED;
        if (s->t + dt > t_max * (1.0 + 1e-15) + 1e-12) {
            chute_i_sim_progress(s); /* the end of the run: its answer no longer matters */
            return chute_i_fail(&s->err, CHUTE_E_TIME_LIMIT,
                                "the payload had not landed at t_max = %g s (altitude %.6g m above ground)", t_max,
                                s->terrain ? gt : s->y[2] - s->ground);
        }
        double g0 = s->terrain ? gt : land->value(s, land->ctx, NULL);
        chute_i_sim_save(s);
        rc = s->ops->advance(s, dt);
        /* An opening under step auto: its peaks located beside the run (peaks_opening.c). */
        if (rc == CHUTE_OK && s->staged && s->step_control && s->st.next > s->snap.st.next &&
            s->st.t_fired[s->st.next - 1] > s->pk.until)
            chute_i_peaks_opening(s, dt, chute_i_sim_advance_staged);
        double g1 = rc == CHUTE_OK ? land->value(s, land->ctx, NULL) : 0.0;
        if (rc == CHUTE_OK && chute_i_event_crossed(land, g0, g1)) {
            rc = chute_i_event_locate(s, land, g0, dt);
            if (rc == CHUTE_OK && s->terrain_rc) rc = s->terrain_rc;
            if (rc == CHUTE_OK) break;
        }
        if (rc == CHUTE_OK && s->terrain_rc) {
            /* the terrain failed (outside its data, below its top): the state stays where it was */
            chute_i_sim_restore(s, 1);
            return s->terrain_rc;
        }
        gt = g1;
        if (rc) {
            chute_i_sim_restore(s, 1);
            return chute_i_sim_step_failed(s, rc, dt);
        }
        chute_i_geo_step(s, s->y, s->t);
        int rec_due = due(&rec), buf_due = due(&buf);
        CH_TRY(chute_i_sim_record(s, buf_due, rec_due));
        if (due(&prog)) CH_TRY(chute_i_sim_progress(s));
    }
    s->landed = 1;
    s->land_t = s->t;
    v3_copy(s->land_pos, s->y);
    v3_copy(s->land_vel, s->y + 3);
    CH_TRY(chute_i_sim_landing_ground(s));
    rc = chute_i_sim_record(s, 1, 1);
    if (rc == CHUTE_OK) chute_i_sim_progress(s); /* the end of the run: its answer no longer matters */
    return rc;
}

/* The run's step under step auto: the stable step's fraction, at most the default. */
static int auto_step6(chute_sim *s, double *dt)
{
    int rc = chute_sim_get_auto_step(s, dt);
    if (rc != CHUTE_OK)
        return chute_i_fail(&s->err, rc, "step auto: no stable step could be estimated for this system");
    return CHUTE_OK;
}

/* RK4 on the step grid; a diverged run may be retried at half the step. */
const chute_i_model_ops chute_i_model_6dof = {
    .check = NULL, .run = run6, .advance = chute_i_sim_advance, .auto_step = auto_step6, .halves = 1,
    .min_poll_s = 0.0,
};

/* ---------------------------------------------------------------- the model, chosen once */

static const char *const model_names[] = {"6dof", "3dof"};
#define CH_MODELS ((int)(sizeof model_names / sizeof model_names[0]))
_Static_assert(CHUTE_MODEL_3DOF + 1 == (int)(sizeof model_names / sizeof model_names[0]),
               "model_names follows chute_model");

/* Each model's table (an integrator choice of a model would pick among its tables here). */
static const chute_i_model_ops *const model_ops[CH_MODELS] = {
    [CHUTE_MODEL_6DOF] = &chute_i_model_6dof,
    [CHUTE_MODEL_3DOF] = &chute_i_model_3dof,
};

int chute_model_count(void) { return CH_MODELS; }

const char *chute_model_name(int m) { return m >= 0 && m < CH_MODELS ? model_names[m] : NULL; }

int chute_model_find(const char *name, int *model) { return chute_i_find_name(model_names, CH_MODELS, name, model); }

int chute_sim_set_model(chute_sim *s, int model)
{
    SIM_CHECK(s);
    if (model < 0 || model >= CH_MODELS)
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "model must be 0 .. %d (chute_model), got %d",
                            CH_MODELS - 1, model);
    const chute_i_model_ops *ops = model_ops[model];
    if (ops->check) CH_TRY(ops->check(s));
    s->model = model;
    s->ops = ops;
    return CHUTE_OK;
}

int chute_sim_get_model(const chute_sim *s, int *model)
{
    if (!s || !model) return CHUTE_E_INVALID_ARG;
    *model = s->model;
    return CHUTE_OK;
}

/* ---------------------------------------------------------------- the runs */

static int check_run(chute_sim *s, double dt, double t_max)
{
    CH_TRY(chute_i_check_positive(&s->err, "dt_s", dt));
    CH_TRY(chute_i_check_finite(&s->err, "t_max_s", t_max));
    if (!(t_max > s->t))
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "t_max_s = %g s must be after the current time %g s", t_max,
                            s->t);
    if (s->t + dt == s->t)
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "dt_s = %g s is too small to advance the time %g s (t + dt == t)",
                            dt, s->t);
    double steps = (t_max - s->t) / dt;
    if (steps > (double)s->max_steps)
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                            "(t_max_s - t) / dt_s = (%g - %g) / %g = %.6g steps exceeds sim.max_steps = %llu", t_max,
                            s->t, dt, steps, (unsigned long long)s->max_steps);
    return CHUTE_OK;
}

static int run(chute_sim *s, double dt, double t_max)
{
    CH_TRY(check_run(s, dt, t_max));
    chute_i_sim_keep_release(s);
    chute_i_geo_begin(s); /* both models: the geographic track starts at the run's state */
    return s->ops->run(s, dt, t_max);
}

static int run_to_landing(chute_sim *s, double dt, double t_max)
{
    if (!s) return CHUTE_E_INVALID_ARG; /* never: the callers checked (GCC's -Wstringop-overflow cannot tell) */
    chute_i_clear(&s->err);
    int rc = run(s, dt, t_max);
    /* Not sticky: a request stops the run in progress (or the next one) and no other. */
    atomic_store_explicit(&s->interrupt, 0, memory_order_relaxed);
    return rc;
}

/* One run at a time per handle: the flag is taken before anything of the handle is touched
 * (its message included), so a refused call changes nothing the run in progress uses. */
static int take_run(chute_sim *s)
{
    int idle = 0;
    return atomic_compare_exchange_strong_explicit(&s->running, &idle, 1, memory_order_acquire, memory_order_relaxed);
}

static void end_run(chute_sim *s) { atomic_store_explicit(&s->running, 0, memory_order_release); }

int chute_sim_run_to_landing(chute_sim *s, double dt, double t_max)
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (!take_run(s)) return CHUTE_E_STATE;
    s->off_terrain = 0;
    int rc = run_to_landing(s, dt, t_max);
    end_run(s);
    return rc;
}

static int run_retry(chute_sim *s, double dt, double t_max, int max_retries, double *dt_used);

int chute_sim_get_retry(const chute_sim *s, int *retries, double *t_failed, double *dt_failed, int *status, char *msg,
                        size_t size)
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (retries) *retries = s->retries;
    if (t_failed) *t_failed = s->retries ? s->retry_t : NAN;
    if (dt_failed) *dt_failed = s->retries ? s->retry_dt : NAN;
    if (status) *status = s->retries ? s->retry_status : CHUTE_OK;
    if (msg && size) snprintf(msg, size, "%s", s->retries ? s->retry_msg : "");
    return CHUTE_OK;
}

int chute_sim_run_to_landing_retry(chute_sim *s, double dt, double t_max, int max_retries, double *dt_used)
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (!take_run(s)) return CHUTE_E_STATE;
    s->off_terrain = 0;
    int rc = run_retry(s, dt, t_max, max_retries, dt_used);
    end_run(s);
    return rc;
}

/* ---------------------------------------------------------------- retry at half the step */

static int run_retry(chute_sim *s, double dt, double t_max, int max_retries, double *dt_used)
{
    chute_i_clear(&s->err);
    if (dt_used) *dt_used = NAN;
    s->retries = 0;
    s->retry_status = CHUTE_OK;
    s->retry_t = s->retry_dt = NAN;
    s->retry_msg[0] = '\0';
    if (max_retries < 0 || max_retries > 30)
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "max_retries must be in 0 .. 30, got %d", max_retries);
    int autostep = dt == CHUTE_STEP_AUTO;
    int control = autostep && s->integrator == CHUTE_INTEGRATOR_RK4; /* Rosenbrock controls its own steps */
    if (autostep) CH_TRY(s->ops->auto_step(s, &dt));
    else CH_TRY(chute_i_check_positive(&s->err, "dt_s", dt));
    if (!s->ops->halves) {
        /* One attempt: the model's integrator sets its own steps (dt is the grid of the
         * record rows), so halving dt would change nothing. */
        int rc = run_to_landing(s, dt, t_max);
        if (dt_used) *dt_used = dt;
        return rc;
    }
    /* The start of the run, exactly (the solver's warm start included), so that every attempt
     * begins from the same state as the first. */
    chute_i_sim_save_to(s, &s->start);
    int node_given = s->node_given;
    int rc, k = 0;
    for (;; k++) {
        /* Step auto also cuts the steps of high tension (an opening) into stable sub-steps. */
        rc = control ? chute_i_step_control_prepare(s, dt) : CHUTE_OK;
        if (rc != CHUTE_OK) {
            chute_i_fail(&s->err, rc, "step auto: no stable step could be estimated for this system");
            break;
        }
        s->step_control = control;
        rc = run_to_landing(s, dt, t_max);
        s->step_control = 0;
        if (dt_used) *dt_used = dt;
        if ((rc != CHUTE_E_DIVERGED && rc != CHUTE_E_SOLVER) || k == max_retries) break;
        if (k == 0) {
            /* The first failure, as it stands before the retry puts the start back. */
            s->retry_status = rc;
            s->retry_t = s->t;
            s->retry_dt = dt;
            snprintf(s->retry_msg, sizeof s->retry_msg, "%s", s->err.msg);
        }
        s->retries = k + 1;
        chute_i_sim_restore_from(s, &s->start, 1);
        s->node_given = node_given;
        s->landed = 0;
        if ((t_max - s->t) / (0.5 * dt) > (double)s->max_steps) {
            /* Half the step would not fit the step budget: the last failure stands. */
            char msg[CH_ERRMSG_SIZE];
            snprintf(msg, sizeof msg, "%s", s->err.msg);
            chute_i_fail(&s->err, rc, "%s (no halving below dt = %g s: sim.max_steps = %llu)", msg, dt,
                         (unsigned long long)s->max_steps);
            return rc;
        }
        dt *= 0.5;
    }
    if (rc != CHUTE_OK && k > 0) {
        char msg[CH_ERRMSG_SIZE];
        snprintf(msg, sizeof msg, "%s", s->err.msg);
        chute_i_fail(&s->err, rc, "%s (after %d halving%s of the step, down to dt = %g s)", msg, k, k == 1 ? "" : "s",
                     dt);
    }
    return rc;
}
