/*
 * chute_sim_run_to_landing and what watches a run: trajectory recording (a callback, a
 * caller buffer), the progress callback and the interrupt flag.
 *
 * Each watcher has its own interval, rounded to whole steps (at least one). The recorder and
 * the buffer get a row at the start, every interval and at the landing; the progress
 * callback every interval and once when the run ends by landing or at the time limit (its
 * answer to that last call no longer matters). chute_sim_get_recorded_rows counts the
 * buffer's rows when a buffer is set, else the recorder's. The interrupt flag is read once
 * per step, before it: an interrupted run stops with the state at a step's end.
 */
#include <stdio.h>
#include <string.h>
#include "sim_internal.h"
#include "vec3.h"

#define SIM_CHECK(s) do { if (!(s)) return CHUTE_E_INVALID_ARG; chute_i_clear(&(s)->err); } while (0)

/* One lock-free store: async-signal-safe, and it may come from any thread. */
_Static_assert(ATOMIC_INT_LOCK_FREE == 2, "chute_sim_interrupt needs a lock-free atomic_int");

void chute_sim_interrupt(chute_sim *s)
{
    if (s) atomic_store_explicit(&s->interrupt, 1, memory_order_relaxed);
}

int chute_sim_set_progress(chute_sim *s, chute_sim_progress_fn fn, void *user, double interval)
{
    SIM_CHECK(s);
    if (fn) CH_TRY(chute_i_check_positive(&s->err, "progress interval_s", interval));
    s->prog_fn = fn;
    s->prog_user = user;
    if (fn) s->prog_interval = interval;
    return CHUTE_OK;
}

int chute_sim_set_recorder(chute_sim *s, double interval, chute_record_fn fn, void *user)
{
    SIM_CHECK(s);
    if (fn) CH_TRY(chute_i_check_positive(&s->err, "record interval_s", interval));
    s->rec_fn = fn;
    s->rec_user = user;
    if (fn) s->rec_interval = interval;
    return CHUTE_OK;
}

int chute_sim_record_into(chute_sim *s, double interval, double *buffer, size_t capacity_rows, size_t stride)
{
    SIM_CHECK(s);
    if (buffer) {
        CH_TRY(chute_i_check_positive(&s->err, "record interval_s", interval));
        if (stride < 1)
            return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "record stride must be at least 1 double, got %zu",
                                stride);
        if (capacity_rows > SIZE_MAX / stride)
            return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                                "record capacity of %zu rows of %zu doubles does not fit in memory", capacity_rows,
                                stride);
    }
    s->buf = buffer;
    s->buf_cap = buffer ? capacity_rows : 0;
    s->buf_stride = buffer ? stride : 0;
    if (buffer) s->buf_interval = interval;
    return CHUTE_OK;
}

int chute_sim_get_recorded_rows(const chute_sim *s, size_t *rows)
{
    if (!s || !rows) return CHUTE_E_INVALID_ARG;
    *rows = s->rec_rows;
    return CHUTE_OK;
}

/* The ground at the landing just recorded (s->land_pos). */
int chute_i_sim_landing_ground(chute_sim *s)
{
    chute_i_geo_landed(s);
    s->land_ground[0] = s->ground;
    s->land_ground[1] = s->land_ground[2] = 0.0;
    if (!s->terrain) return CHUTE_OK;
    double h, grad[2];
    double la, lo;
    chute_i_geo_at(s, s->land_pos[0], s->land_pos[1], &la, &lo);
    CH_TRY(chute_i_terrain_eval_geo(s->terrain, &s->err, s->land_pos[0], s->land_pos[1], la, lo, &h, grad, NULL));
    s->land_ground[0] = h;
    s->land_ground[1] = grad[0];
    s->land_ground[2] = grad[1];
    return CHUTE_OK;
}

int chute_sim_get_landing_ground(const chute_sim *s, double *height_m, double gradient[2], double *slope_deg)
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (!s->landed) return CHUTE_E_STATE;
    if (height_m) *height_m = s->land_ground[0];
    if (gradient) gradient[0] = s->land_ground[1], gradient[1] = s->land_ground[2];
    if (slope_deg)
        *slope_deg = atan(hypot(s->land_ground[1], s->land_ground[2])) * (180.0 / 3.14159265358979323846);
    return CHUTE_OK;
}

int chute_sim_get_landing(const chute_sim *s, double *t, double pos[3], double vel[3])
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (!s->landed) return CHUTE_E_STATE;
    if (t) *t = s->land_t;
    if (pos) v3_copy(pos, s->land_pos);
    if (vel) v3_copy(vel, s->land_vel);
    return CHUTE_OK;
}

/* ---------------------------------------------------------------- recording */

static void fill_row(const chute_sim *s, double *row)
{
    memset(row, 0, CH_REC_COLUMNS * sizeof *row);
    row[CHUTE_REC_TIME] = s->t;
    memcpy(row + CHUTE_REC_PAYLOAD_X, s->y, 3 * sizeof *row);
    memcpy(row + CHUTE_REC_PAYLOAD_VX, s->y + 3, 3 * sizeof *row);
    if (s->canopy) {
        memcpy(row + CHUTE_REC_CANOPY_X, s->y + s->oc, 3 * sizeof *row);
        memcpy(row + CHUTE_REC_CANOPY_VX, s->y + s->oc + 3, 3 * sizeof *row);
    }
    row[CHUTE_REC_CANOPY_ALPHA_DEG] = s->alpha_deg;
    memcpy(row + CHUTE_REC_CONFLUENCE_X, s->node, 3 * sizeof *row);
    row[CHUTE_REC_RISER_TENSION] = s->tension[s->nlines - 1];
    row[CHUTE_REC_WIND_X] = s->wind_payload[0];
    row[CHUTE_REC_WIND_Y] = s->wind_payload[1];
    row[CHUTE_REC_STAGE] = chute_i_stages_fired(s);
    row[CHUTE_REC_AREA_FRACTION] = chute_i_area_fraction(s, s->t);
}

/* A row of the current state to the buffer and/or the callback (each when set and due). */
int chute_i_sim_record(chute_sim *s, int to_buf, int to_fn)
{
    to_buf = to_buf && s->buf;
    to_fn = to_fn && s->rec_fn;
    if (!to_buf && !to_fn) return CHUTE_OK;
    double row[CH_REC_COLUMNS];
    fill_row(s, row);
    if (to_buf) {
        if (s->buf_rows < s->buf_cap) {
            size_t ncol = s->buf_stride < CH_REC_COLUMNS ? s->buf_stride : CH_REC_COLUMNS;
            memcpy(s->buf + s->buf_rows * s->buf_stride, row, ncol * sizeof *row);
        }
        s->buf_rows++;
    }
    if (to_fn) s->fn_rows++;
    s->rec_rows = s->buf ? s->buf_rows : s->fn_rows;
    if (to_fn && s->rec_fn(s->rec_user, row, CH_REC_COLUMNS) != 0)
        return chute_i_fail(&s->err, CHUTE_E_CANCELLED, "the trajectory recorder asked to stop at t = %.6g s", s->t);
    return CHUTE_OK;
}

/* ---------------------------------------------------------------- the run */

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

int chute_i_sim_interrupted(chute_sim *s)
{
    if (!atomic_load_explicit(&s->interrupt, memory_order_relaxed)) return 0;
    chute_i_fail(&s->err, CHUTE_E_CANCELLED, "interrupted (chute_sim_interrupt) at t = %.6g s", s->t);
    return 1;
}

int chute_i_sim_progress(chute_sim *s)
{
    if (s->prog_fn && s->prog_fn(s->prog_user, s->t, s->y[2] - s->ground) != 0)
        return chute_i_fail(&s->err, CHUTE_E_CANCELLED, "the progress callback asked to stop at t = %.6g s", s->t);
    return CHUTE_OK;
}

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
    chute_i_geo_begin(s);
    if (s->model == CHUTE_MODEL_3DOF) {
        s->landed = 0;
        s->buf_rows = s->fn_rows = s->rec_rows = 0;
        if (chute_i_sim_interrupted(s)) return CHUTE_E_CANCELLED;
        return chute_i_pm_run(s, dt, t_max);
    }
    CH_TRY(chute_i_stages_check(s, t_max));
    s->landed = 0;
    s->buf_rows = s->fn_rows = s->rec_rows = 0;
    if (chute_i_sim_interrupted(s)) return CHUTE_E_CANCELLED;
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
        rc = chute_i_sim_advance(s, dt);
        /* An opening under step auto: its peaks located beside the run (peaks.c). */
        if (rc == CHUTE_OK && s->staged && s->step_control && s->st.next > s->snap.st.next &&
            s->st.t_fired[s->st.next - 1] > s->pk.until)
            chute_i_peaks_opening(s, dt);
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
    if (autostep && s->model == CHUTE_MODEL_3DOF) {
        /* No lines, no line mode to keep stable: the auto step's analysis (half the cost of a
         * 3-DOF Monte Carlo sample) would only set the record grid; the default sets it. */
        dt = chute_i_param_default(CHUTE_PARAM_SIM_STEP);
    } else if (autostep) {
        int rc = chute_sim_get_auto_step(s, &dt);
        if (rc != CHUTE_OK)
            return chute_i_fail(&s->err, rc, "step auto: no stable step could be estimated for this system");
    } else {
        CH_TRY(chute_i_check_positive(&s->err, "dt_s", dt));
    }
    if (s->model == CHUTE_MODEL_3DOF) {
        /* One attempt: the point-mass integrator sets its own step by accuracy (dt is the
         * grid of the record rows), so halving dt would change nothing. */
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
        rc = autostep ? chute_i_step_control_prepare(s, dt) : CHUTE_OK;
        if (rc != CHUTE_OK) {
            chute_i_fail(&s->err, rc, "step auto: no stable step could be estimated for this system");
            break;
        }
        s->step_control = autostep;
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
