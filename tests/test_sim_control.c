/*
 * Controlling a simulation: chute_sim_interrupt (from another thread, from inside a run,
 * before a run; never sticky), the progress callback (calls, rounding to whole steps,
 * cancel), the run's argument checks (t_max, a step too small to advance time, the step
 * limit), a failed step putting back everything it changed, user wind fields (reproducing
 * the built-in mean winds to the bit, seeing the real position and time, failing), and the
 * level release (errors, fixed anchor, massive confluence point).
 */
#define _POSIX_C_SOURCE 200809L
#define CHUTE_EXPERIMENTAL /* the reference cases */
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "test_util.h"
#include "sim_internal.h" /* the event interface, for a trigger of the test's own */

static chute_sim *case_p(int variant, const chute_wind *w)
{
    chute_sim *s = NULL;
    char err[256] = "";
    int rc = chute_case_p_create(variant, w, &s, err, sizeof err);
    if (rc) print_error("%s\n", err);
    assert_ok(rc);
    return s;
}

static double sim_time(const chute_sim *s)
{
    double t = NAN;
    assert_ok(chute_sim_get_time(s, &t));
    return t;
}

static uint64_t steps(const chute_sim *s)
{
    uint64_t v = 0;
    assert_ok(chute_sim_get_counter(s, CHUTE_COUNTER_STEPS, &v));
    return v;
}

static void state_of(const chute_sim *s, double y[32], size_t *n)
{
    assert_ok(chute_sim_get_state_vector(s, y, 32, n));
}

/* ---------------------------------------------------------------- interrupt */

typedef struct runner {
    chute_sim *sim;
    double dt;
    atomic_int started;
    int rc;
} runner;

static int note_started(void *user, double t, double h)
{
    (void)t;
    (void)h;
    atomic_store(&((runner *)user)->started, 1);
    return 0;
}

static void *run_thread(void *p)
{
    runner *r = p;
    r->rc = chute_sim_run_to_landing(r->sim, r->dt, 600.0);
    return NULL;
}

/*
 * A landing run on another thread (dt 1e-4 s: half a million steps, about a second), once
 * it has taken steps, interrupted from this thread: it returns CHUTE_E_CANCELLED with the
 * state at a step's end before the ground, and the next run on the same simulation is not
 * cancelled (it lands).
 */
static void test_interrupt_from_thread(void **state)
{
    (void)state;
    runner r = {case_p(1, NULL), 1e-4, 0, -1};
    assert_ok(chute_sim_set_progress(r.sim, note_started, &r, 1e-4));
    pthread_t th;
    assert_int_equal(pthread_create(&th, NULL, run_thread, &r), 0);
    while (!atomic_load(&r.started)) {
        struct timespec ts = {0, 100000};
        nanosleep(&ts, NULL);
    }
    chute_sim_interrupt(r.sim);
    assert_int_equal(pthread_join(th, NULL), 0);
    assert_status(r.rc, CHUTE_E_CANCELLED);
    assert_contains(chute_sim_last_error(r.sim), "interrupt");
    double t = sim_time(r.sim), p[3];
    assert_ok(chute_sim_get_payload_state(r.sim, p, NULL, NULL, NULL));
    print_message("interrupted at t = %.4f s, %.1f m above the ground\n", t, p[2]);
    assert_true(t > 0.0 && p[2] > 0.0);
    assert_near(t / 1e-4, (double)steps(r.sim), 1e-6); /* at a step's end */
    assert_status(chute_sim_get_landing(r.sim, NULL, NULL, NULL), CHUTE_E_STATE);
    assert_ok(chute_sim_set_progress(r.sim, NULL, NULL, 0.0));
    assert_ok(chute_sim_run_to_landing(r.sim, 0.01, 600.0)); /* not sticky */
    assert_ok(chute_sim_get_landing(r.sim, NULL, p, NULL));
    assert_near(p[2], 0.0, 1e-9);
    chute_sim_destroy(r.sim);
}

/* Holds the run at its first progress report until released (the overlap is then certain). */
typedef struct held {
    atomic_int entered, released;
} held;

static int hold_first_report(void *user, double t, double h)
{
    (void)t;
    (void)h;
    held *k = user;
    atomic_store(&k->entered, 1);
    for (int i = 0; i < 300000 && !atomic_load(&k->released); i++) { /* 30 s at most */
        struct timespec ts = {0, 100000};
        nanosleep(&ts, NULL);
    }
    return 0;
}

/*
 * chute_sim_run_to_landing (or _retry) of a simulation whose run is in progress on another
 * thread is refused with CHUTE_E_STATE, touching nothing (under TSan: only the atomic flag);
 * the first run lands where a run alone lands, to the bit.
 */
static void test_second_run_of_one_simulation_is_refused(void **state)
{
    (void)state;
    chute_sim *alone = case_p(1, NULL);
    assert_ok(chute_sim_run_to_landing(alone, 0.01, 600.0));
    double want[3], got[3];
    assert_ok(chute_sim_get_landing(alone, NULL, want, NULL));

    runner r = {case_p(1, NULL), 0.01, 0, -1};
    held k;
    atomic_init(&k.entered, 0);
    atomic_init(&k.released, 0);
    assert_ok(chute_sim_set_progress(r.sim, hold_first_report, &k, 0.5));
    pthread_t th;
    assert_int_equal(pthread_create(&th, NULL, run_thread, &r), 0);
    while (!atomic_load(&k.entered)) {
        struct timespec ts = {0, 100000};
        nanosleep(&ts, NULL);
    }
    assert_status(chute_sim_run_to_landing(r.sim, 0.01, 600.0), CHUTE_E_STATE);
    double used = 0.0;
    assert_status(chute_sim_run_to_landing_retry(r.sim, 0.01, 600.0, 2, &used), CHUTE_E_STATE);
    assert_true(used == 0.0); /* refused before anything of it was touched */
    assert_contains(chute_sim_last_error(r.sim), "in progress");
    atomic_store(&k.released, 1);
    assert_int_equal(pthread_join(th, NULL), 0);
    assert_ok(r.rc);
    assert_ok(chute_sim_get_landing(r.sim, NULL, got, NULL));
    for (int i = 0; i < 3; i++) assert_true(got[i] == want[i]);
    chute_sim_destroy(r.sim);
    chute_sim_destroy(alone);
}

typedef struct stopper {
    chute_sim *sim;
    double at, t_seen;
    uint64_t steps_seen;
    int calls;
} stopper;

/* Interrupts its own run (as a signal handler would) once the time reaches `at`. */
static int interrupt_at(void *user, double t, double h)
{
    (void)h;
    stopper *st = user;
    st->calls++;
    if (t >= st->at && st->t_seen < 0.0) {
        st->t_seen = t;
        st->steps_seen = steps(st->sim);
        chute_sim_interrupt(st->sim);
    }
    return 0;
}

/* An interrupt stops the run before its next step: the state is the one the callback saw. */
static void test_interrupt_within_a_step(void **state)
{
    (void)state;
    stopper st = {case_p(1, NULL), 2.0, -1.0, 0, 0};
    assert_ok(chute_sim_set_progress(st.sim, interrupt_at, &st, 0.01));
    assert_status(chute_sim_run_to_landing(st.sim, 0.01, 600.0), CHUTE_E_CANCELLED);
    assert_true(sim_time(st.sim) == st.t_seen);
    assert_int_equal(steps(st.sim), st.steps_seen);
    chute_sim_destroy(st.sim);
}

/* A request made while no run is in progress stops the next run at its start, and only it. */
static void test_interrupt_before_run(void **state)
{
    (void)state;
    chute_sim *s = case_p(2, NULL);
    double y0[32], y[32];
    size_t n0, n;
    state_of(s, y0, &n0);
    chute_sim_interrupt(s);
    chute_sim_interrupt(NULL); /* accepted, does nothing */
    assert_status(chute_sim_run_to_landing(s, 0.01, 600.0), CHUTE_E_CANCELLED);
    assert_int_equal(steps(s), 0);
    state_of(s, y, &n);
    assert_memory_equal(y, y0, n0 * sizeof *y);
    assert_ok(chute_sim_run_to_landing(s, 0.01, 600.0));
    /* a clone does not inherit a pending request */
    chute_sim *c = NULL;
    assert_ok(chute_case_p_set_initial_state(s));
    chute_sim_interrupt(s);
    assert_ok(chute_sim_clone(s, &c, NULL, 0));
    assert_ok(chute_sim_run_to_landing(c, 0.01, 600.0));
    chute_sim_destroy(c);
    chute_sim_destroy(s);
}

/* ---------------------------------------------------------------- progress */

typedef struct calls {
    int n;
    double t[128], h[128];
    double stop_at; /* return 1 from this time on (HUGE_VAL: never) */
} calls;

static int collect_progress(void *user, double t, double h)
{
    calls *c = user;
    if (c->n < 128) {
        c->t[c->n] = t;
        c->h[c->n] = h;
    }
    c->n++;
    return t >= c->stop_at - 1e-9;
}

/*
 * Every interval of simulated time (whole steps) and once at the end: a landing at t_land
 * with a 1 s interval gives floor(t_land) + 1 calls, at 1, 2, ... s and at the landing with
 * height 0 (the ground is at 100 m here: heights are above it).
 */
static void test_progress_calls(void **state)
{
    (void)state;
    chute_sim *s = case_p(1, NULL);
    assert_ok(chute_sim_set_ground_altitude(s, 100.0));
    calls c = {0, {0}, {0}, HUGE_VAL};
    assert_ok(chute_sim_set_progress(s, collect_progress, &c, 1.0));
    assert_ok(chute_sim_run_to_landing(s, 0.01, 600.0));
    double t_land, p[3];
    assert_ok(chute_sim_get_landing(s, &t_land, p, NULL));
    assert_int_equal(c.n, (int)floor(t_land) + 1);
    for (int k = 0; k + 1 < c.n; k++) {
        assert_near(c.t[k], k + 1.0, 1e-9);
        assert_true(c.h[k] > 0.0 && c.h[k] < 900.0);
    }
    assert_true(c.t[c.n - 1] == t_land);
    assert_near(c.h[c.n - 1], 0.0, 1e-9);
    /* rounded to whole steps: 0.026 s is 3 steps of 0.01; less than a step is every step */
    const double intervals[2] = {0.026, 0.004}, expect[2] = {0.03, 0.01};
    for (int k = 0; k < 2; k++) {
        assert_ok(chute_case_p_set_initial_state(s));
        c.n = 0;
        c.stop_at = 0.5;
        assert_ok(chute_sim_set_progress(s, collect_progress, &c, intervals[k]));
        assert_status(chute_sim_run_to_landing(s, 0.01, 600.0), CHUTE_E_CANCELLED);
        for (int i = 0; i < c.n; i++) assert_near(c.t[i], (i + 1) * expect[k], 1e-9);
    }
    /* bad intervals are refused; NULL removes the callback whatever the interval */
    assert_status(chute_sim_set_progress(s, collect_progress, &c, 0.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "interval_s");
    assert_status(chute_sim_set_progress(s, collect_progress, &c, NAN), CHUTE_E_INVALID_ARG);
    assert_ok(chute_sim_set_progress(s, NULL, NULL, -1.0));
    assert_ok(chute_case_p_set_initial_state(s));
    c.n = 0;
    assert_ok(chute_sim_run_to_landing(s, 0.01, 600.0));
    assert_int_equal(c.n, 0);
    assert_status(chute_sim_set_progress(NULL, NULL, NULL, 1.0), CHUTE_E_INVALID_ARG);
    chute_sim_destroy(s);
}

/* A progress callback that returns non-zero stops the run there; the next run is not stopped. */
static void test_progress_cancel(void **state)
{
    (void)state;
    chute_sim *s = case_p(1, NULL);
    calls c = {0, {0}, {0}, 5.0};
    assert_ok(chute_sim_set_progress(s, collect_progress, &c, 0.5));
    assert_status(chute_sim_run_to_landing(s, 0.01, 600.0), CHUTE_E_CANCELLED);
    assert_contains(chute_sim_last_error(s), "progress");
    assert_near(sim_time(s), 5.0, 1e-9);
    assert_int_equal(c.n, 10); /* 0.5, 1.0, ..., 5.0: no call after the one that stopped it */
    c.stop_at = HUGE_VAL;
    assert_ok(chute_sim_run_to_landing(s, 0.01, 600.0));
    chute_sim_destroy(s);
}

/* ---------------------------------------------------------------- run arguments */

/* Refused before any step: t_max not after t, a step too small to advance the time (it used
 * to loop forever), more steps than sim.max_steps. The state is left alone. */
static void test_run_arguments(void **state)
{
    (void)state;
    chute_sim *s = case_p(1, NULL);
    double y0[32], y[32];
    size_t n0, n;
    state_of(s, y0, &n0);
    assert_status(chute_sim_run_to_landing(s, 0.01, 0.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "t_max_s");
    assert_status(chute_sim_run_to_landing(s, 0.01, -5.0), CHUTE_E_INVALID_ARG);
    assert_status(chute_sim_run_to_landing(s, 1e-300, 600.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "sim.max_steps");
    assert_contains(chute_sim_last_error(s), "1e-300");
    assert_ok(chute_sim_set_time(s, 1e6));
    assert_status(chute_sim_run_to_landing(s, 1e-11, 1e6 + 600.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "t + dt == t");
    assert_ok(chute_sim_set_time(s, 0.0));
    assert_ok(chute_sim_set_max_steps(s, 1000));
    assert_status(chute_sim_run_to_landing(s, 0.01, 600.0), CHUTE_E_INVALID_ARG); /* 60000 steps */
    assert_contains(chute_sim_last_error(s), "1000");
    assert_int_equal(steps(s), 0);
    state_of(s, y, &n);
    assert_memory_equal(y, y0, n0 * sizeof *y);
    assert_status(chute_sim_run_to_landing(s, 0.01, 5.0), CHUTE_E_TIME_LIMIT); /* 500 steps: allowed */
    chute_sim_destroy(s);
}

/* ---------------------------------------------------------------- failed steps */

/* Everything a step may change, compared bit for bit. */
typedef struct snapshot {
    double y[32], conf[3], T[5], t, alpha;
    size_t n;
} snapshot;

static void snap(const chute_sim *s, snapshot *p)
{
    memset(p, 0, sizeof *p);
    state_of(s, p->y, &p->n);
    assert_ok(chute_sim_get_confluence_state(s, p->conf, NULL));
    assert_ok(chute_sim_get_line_tensions(s, 5, p->T, NULL));
    assert_ok(chute_sim_get_canopy_alpha(s, &p->alpha));
    p->t = sim_time(s);
}

/*
 * A step that diverges leaves the state, the confluence point, its solver cache and the
 * diagnostics as they were: bit for bit, and the simulation continues exactly as a copy made
 * before the failed step does (a stale warm start or cache would change the next solves).
 */
static void test_failed_step_restores(void **state)
{
    (void)state;
    chute_sim *s = case_p(1, NULL), *copy = NULL;
    snapshot before, after;
    int rc = CHUTE_OK, taken = 0;
    /* 0.05 s is 4 times the stable step: the riser mode grows until a step fails */
    while (rc == CHUTE_OK && taken < 2000) {
        chute_sim_destroy(copy);
        assert_ok(chute_sim_clone(s, &copy, NULL, 0));
        snap(s, &before);
        rc = chute_sim_step(s, 0.05);
        taken++;
    }
    print_message("the step %d of 0.05 s failed: %s\n", taken, chute_sim_last_error(s));
    assert_true(rc == CHUTE_E_DIVERGED || rc == CHUTE_E_SOLVER);
    snap(s, &after);
    assert_memory_equal(&after, &before, sizeof before);
    for (int i = 0; i < 50; i++) {
        int ra = chute_sim_step(s, 0.002), rb = chute_sim_step(copy, 0.002);
        assert_int_equal(ra, rb);
        snap(s, &after);
        snap(copy, &before);
        assert_memory_equal(&after, &before, sizeof before);
    }
    chute_sim_destroy(s);
    chute_sim_destroy(copy);
}

typedef struct field_ctl {
    double fail_after; /* the field fails for t > fail_after */
    int calls;
} field_ctl;

static int calm_until(void *user, double x, double y, double z, double t, double w[3])
{
    (void)x;
    (void)y;
    (void)z;
    field_ctl *c = user;
    c->calls++;
    w[0] = w[1] = w[2] = 0.0;
    return t > c->fail_after;
}

/*
 * A step split at a gust-zone crossing whose second part fails (the wind field refuses the
 * later stages): the first sub-step had moved the payload to the next zone and advanced the
 * time; the failed step puts all of it back, and stepping on gives the same bits as a copy.
 */
static void test_failed_split_step_restores(void **state)
{
    (void)state;
    field_ctl ctl = {HUGE_VAL, 0};
    chute_wind *w = NULL;
    assert_ok(chute_case_p_wind_create(CHUTE_GUST_3D, 8.0, &w, NULL, 0));
    assert_ok(chute_wind_draw(w, 4, 0));
    assert_ok(chute_wind_set_mean_field(w, calm_until, &ctl));
    chute_sim *s = case_p(1, w);
    /* 0.1 m above the 1000 m boundary at -19.2 m/s: crossed 5.2 ms into a 10 ms step */
    assert_ok(chute_sim_set_level_release(s, (const double[3]){0, 0, 1000.1}, (const double[3]){0, 0, -19.2}));
    chute_sim *copy = NULL;
    assert_ok(chute_sim_clone(s, &copy, NULL, 0));
    snapshot before, after;
    assert_ok(chute_sim_update(s));
    assert_ok(chute_sim_update(copy));
    snap(s, &before);
    ctl.fail_after = 0.007;
    uint64_t st0 = steps(s);
    assert_status(chute_sim_step(s, 0.01), CHUTE_E_CALLBACK);
    assert_int_equal(steps(s), st0 + 1); /* the first sub-step was taken, then undone */
    assert_contains(chute_sim_last_error(s), "wind field");
    snap(s, &after);
    assert_memory_equal(&after, &before, sizeof before);
    ctl.fail_after = HUGE_VAL;
    for (int i = 0; i < 100; i++) {
        assert_ok(chute_sim_step(s, 0.01));
        assert_ok(chute_sim_step(copy, 0.01));
    }
    snap(s, &after);
    snap(copy, &before);
    assert_memory_equal(&after, &before, sizeof before);
    chute_sim_destroy(s);
    chute_sim_destroy(copy);
    chute_wind_destroy(w);
}

/* ---------------------------------------------------------------- wind fields */

/* The mean wind table of lib/base/table.c (chute_i_table_eval_hold) re-implemented, same arithmetic. */
typedef struct table_field {
    size_t n;
    const double *z, *col[3];
} table_field;

static double hold(const table_field *f, int c, double v)
{
    const double *x = f->z, *y = f->col[c];
    if (f->n == 1 || v <= x[0]) return y[0];
    if (v >= x[f->n - 1]) return y[f->n - 1];
    size_t i = 0;
    while (i + 2 < f->n && v >= x[i + 1]) i++; /* x[i] <= v < x[i + 1] */
    double s = (v - x[i]) / (x[i + 1] - x[i]);
    return y[i] + s * (y[i + 1] - y[i]);
}

static int table_wind(void *user, double x, double y, double z, double t, double w[3])
{
    (void)x;
    (void)y;
    (void)t;
    for (int c = 0; c < 3; c++) w[c] = hold(user, c, z);
    return 0;
}

static int constant_wind(void *user, double x, double y, double z, double t, double w[3])
{
    (void)x;
    (void)y;
    (void)z;
    (void)t;
    memcpy(w, user, 3 * sizeof *w);
    return 0;
}

/* Landing time, position, velocity and the recorded trajectory of a case P run in wind w. */
static void land_in(const chute_wind *w, double out[7], double *rows, size_t cap)
{
    chute_sim *s = case_p(1, w);
    assert_ok(chute_sim_record_into(s, 0.5, rows, cap, 20));
    assert_ok(chute_sim_run_to_landing(s, 0.01, 600.0));
    assert_ok(chute_sim_get_landing(s, &out[0], out + 1, out + 4));
    chute_sim_destroy(s);
}

/*
 * A user field that computes what the built-in mean wind computes gives the same landing to
 * the bit: the table (with its scale, under 3-D gusts) and the constant. The equations of
 * motion pass the field what they pass the table: the same altitude, every stage.
 */
static void test_field_reproduces_builtin(void **state)
{
    (void)state;
    static const double z[4] = {0, 300, 700, 1200}, e[4] = {1, 4, 7, 9}, nn[4] = {0, -1, -3, 2},
                        u[4] = {0, 0.1, -0.2, 0};
    table_field tf = {4, z, {e, nn, u}};
    chute_wind *a = NULL, *b = NULL;
    assert_ok(chute_case_p_wind_create(CHUTE_GUST_3D, 6.0, &a, NULL, 0));
    assert_ok(chute_wind_set_mean_table(a, 4, z, e, nn, u));
    assert_ok(chute_wind_set_mean_scale(a, 0.7));
    assert_ok(chute_wind_draw(a, 5, 3));
    assert_ok(chute_wind_clone(a, &b, NULL, 0));
    assert_ok(chute_wind_set_mean_field(b, table_wind, &tf));
    static double ra[140 * 20], rb[140 * 20];
    double la[7], lb[7];
    land_in(a, la, ra, 140);
    land_in(b, lb, rb, 140);
    print_message("table vs field: landing (%.6f, %.6f) m at %.6f s\n", la[1], la[2], la[0]);
    assert_true(hypot(la[1], la[2]) > 50.0); /* the wind did blow */
    assert_memory_equal(la, lb, sizeof la);
    assert_memory_equal(ra, rb, sizeof ra);
    /* a constant */
    const double c[3] = {3.0, -2.0, 0.5};
    assert_ok(chute_wind_set_mean_constant(a, c));
    assert_ok(chute_wind_set_mean_field(b, constant_wind, (void *)c));
    land_in(a, la, ra, 140);
    land_in(b, lb, rb, 140);
    assert_memory_equal(la, lb, sizeof la);
    assert_memory_equal(ra, rb, sizeof ra);
    chute_wind_destroy(a);
    chute_wind_destroy(b);
}

typedef struct probe {
    int n;
    double x[16][4];
} probe;

static int record_calls(void *user, double x, double y, double z, double t, double w[3])
{
    probe *p = user;
    if (p->n < 16) {
        p->x[p->n][0] = x;
        p->x[p->n][1] = y;
        p->x[p->n][2] = z;
        p->x[p->n][3] = t;
    }
    p->n++;
    w[0] = w[1] = w[2] = 0.0;
    return 0;
}

/*
 * The field is called with each body's real position (x and y too, not just the altitude)
 * and the real time: one RK4 step from t0 evaluates payload then canopy at t0 (the first
 * stage, at the step's start state), t0 + dt/2 twice, t0 + dt twice (the last stage and the
 * next step's first, at the step's end state).
 */
static void test_field_sees_position_and_time(void **state)
{
    (void)state;
    probe pr = {0, {{0}}};
    chute_wind *w = NULL;
    assert_ok(chute_wind_create(&w, NULL, 0));
    assert_ok(chute_wind_set_mean_field(w, record_calls, &pr));
    chute_sim *s = case_p(1, w);
    assert_ok(chute_sim_set_level_release(s, (const double[3]){120.0, -35.0, 800.0}, (const double[3]){2, 1, -19}));
    assert_ok(chute_sim_set_time(s, 7.5));
    double p0[3], c0[3], p1[3], c1[3];
    assert_ok(chute_sim_get_payload_state(s, p0, NULL, NULL, NULL));
    assert_ok(chute_sim_get_canopy_state(s, c0, NULL, NULL, NULL));
    assert_ok(chute_sim_step(s, 0.02));
    assert_ok(chute_sim_get_payload_state(s, p1, NULL, NULL, NULL));
    assert_ok(chute_sim_get_canopy_state(s, c1, NULL, NULL, NULL));
    assert_int_equal(pr.n, 10);
    const double times[5] = {7.5, 7.51, 7.51, 7.52, 7.52};
    for (int k = 0; k < 10; k++) assert_near(pr.x[k][3], times[k / 2], 1e-12);
    assert_memory_equal(pr.x[0], p0, sizeof p0);
    assert_memory_equal(pr.x[1], c0, sizeof c0);
    assert_memory_equal(pr.x[8], p1, sizeof p1);
    assert_memory_equal(pr.x[9], c1, sizeof c1);
    chute_sim_destroy(s);
    chute_wind_destroy(w);
}

static int fail_below(void *user, double x, double y, double z, double t, double w[3])
{
    (void)x;
    (void)y;
    (void)t;
    w[0] = w[1] = w[2] = 0.0;
    if (*(int *)user) w[0] = NAN; /* not finite: refused as a failure too */
    return *(int *)user ? 0 : z < 900.0;
}

/* A field that fails stops the run with CHUTE_E_CALLBACK and a message, at a step's start;
 * one that writes a non-finite wind does too. */
static void test_failing_field(void **state)
{
    (void)state;
    int nan_mode = 0;
    chute_wind *w = NULL;
    assert_ok(chute_wind_create(&w, NULL, 0));
    assert_ok(chute_wind_set_mean_field(w, fail_below, &nan_mode));
    chute_sim *s = case_p(1, w);
    assert_status(chute_sim_run_to_landing(s, 0.01, 600.0), CHUTE_E_CALLBACK);
    const char *msg = chute_sim_last_error(s);
    assert_contains(msg, "wind field");
    assert_contains(msg, "payload");
    double p[3];
    assert_ok(chute_sim_get_payload_state(s, p, NULL, NULL, NULL));
    assert_true(p[2] >= 900.0 && p[2] < 900.3); /* the last step that succeeded */
    nan_mode = 1;
    assert_ok(chute_case_p_set_initial_state(s));
    assert_status(chute_sim_run_to_landing(s, 0.01, 600.0), CHUTE_E_CALLBACK);
    assert_status(chute_sim_update(s), CHUTE_E_CALLBACK);
    assert_status(chute_sim_step(s, 0.01), CHUTE_E_CALLBACK);
    chute_sim_destroy(s);
    chute_wind_destroy(w);
}

/* ---------------------------------------------------------------- level release */

/* A bridle too short to reach above the payload's mass centre is named, and nothing changes. */
static void test_level_release_errors(void **state)
{
    (void)state;
    chute_canopy *c = NULL;
    chute_payload *p = NULL;
    chute_network *n = NULL;
    chute_atmosphere *a = NULL;
    assert_ok(chute_case_p_canopy_create(1, &c, NULL, 0));
    assert_ok(chute_case_p_payload_create(&p, NULL, 0));
    assert_ok(chute_network_create(&n, NULL, 0));
    assert_ok(chute_atmosphere_create(&a, NULL, 0));
    assert_ok(chute_network_add_bridle(n, 0, 2.06155, 1e6, 0.0, NULL));
    assert_ok(chute_network_add_bridle(n, 3, 1.1, 1e6, 0.0, NULL)); /* attach 3 is 1.118 m off the axis */
    chute_sim *s = NULL;
    assert_ok(chute_sim_create(c, p, n, a, NULL, &s, NULL, 0));
    double y0[32], y[32];
    size_t n0, n1;
    state_of(s, y0, &n0);
    const double pos[3] = {0, 0, 500}, vel[3] = {0, 0, -10};
    assert_status(chute_sim_set_level_release(s, pos, vel), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "bridle 1");
    assert_contains(chute_sim_last_error(s), "too short");
    state_of(s, y, &n1);
    assert_memory_equal(y, y0, n0 * sizeof *y);
    assert_status(chute_sim_set_level_release(s, NULL, vel), CHUTE_E_INVALID_ARG);
    assert_status(chute_sim_set_level_release(s, pos, (const double[3]){0, NAN, 0}), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "velocity");
    assert_status(chute_sim_set_level_release(NULL, pos, vel), CHUTE_E_INVALID_ARG);
    chute_sim_destroy(s);
    chute_canopy_destroy(c);
    chute_payload_destroy(p);
    chute_network_destroy(n);
    chute_atmosphere_destroy(a);
}

/*
 * Without a canopy (case S, fixed anchor) only the payload and the confluence point are
 * placed: the point at the height where the bridles are just unstretched; a massive point
 * gets the release velocity, and the time is 0.
 */
static void test_level_release_fixed_anchor(void **state)
{
    (void)state;
    for (int massive = 0; massive < 2; massive++) {
        chute_sim *s = NULL;
        assert_ok(chute_case_s_create(massive ? 0.01 : 0.0, &s, NULL, 0));
        assert_ok(chute_sim_set_time(s, 3.0));
        const double pos[3] = {0.5, -0.25, 0.1}, vel[3] = {1.0, 2.0, -0.5};
        assert_ok(chute_sim_set_level_release(s, pos, vel));
        double r[3], q[4], v[3], w[3], cr[3], cv[3];
        assert_ok(chute_sim_get_payload_state(s, r, q, v, w));
        assert_memory_equal(r, pos, sizeof r);
        assert_memory_equal(v, vel, sizeof v);
        assert_true(q[0] == 1.0 && q[1] == 0.0 && q[2] == 0.0 && q[3] == 0.0);
        assert_true(w[0] == 0.0 && w[1] == 0.0 && w[2] == 0.0);
        assert_status(chute_sim_get_canopy_state(s, r, NULL, NULL, NULL), CHUTE_E_STATE);
        assert_ok(chute_sim_get_confluence_state(s, cr, cv));
        assert_near(cr[2], 0.1 + sqrt(4.75071 * 4.75071 - (2.432 * 2.432 + 1.0287 * 1.0287)), 1e-12);
        assert_true(cr[0] == 0.5 && cr[1] == -0.25);
        assert_memory_equal(cv, vel, sizeof cv);
        assert_true(sim_time(s) == 0.0);
        chute_sim_destroy(s);
    }
}

/* ---------------------------------------------------------------- event location */

/* Two triggers of the kind a later stage model adds: an altitude (falling through 600 m)
 * and a time (rising through 12.345 s). */
static double altitude_value(const chute_sim *s, const void *ctx, double *rate)
{
    if (rate) *rate = s->y[5];
    return s->y[2] - *(const double *)ctx;
}

static double time_value(const chute_sim *s, const void *ctx, double *rate)
{
    if (rate) *rate = 1.0;
    return s->t - *(const double *)ctx;
}

/*
 * The event mechanism the landing uses locates any scalar trigger, in either direction:
 * stepping on, the step in which g changes sign is re-integrated from its start to the
 * instant g = 0, here in a 3-D gust (steps also split at zone crossings).
 */
static void test_event_location(void **state)
{
    (void)state;
    const double z_trigger = 600.0, t_trigger = 12.345;
    const chute_i_event events[2] = {{"altitude", -1, 1e-9, altitude_value, NULL, &z_trigger},
                                     {"time", +1, 1e-9, time_value, NULL, &t_trigger}};
    for (int k = 0; k < 2; k++) {
        chute_wind *w = NULL;
        assert_ok(chute_case_p_wind_create(CHUTE_GUST_3D, 8.0, &w, NULL, 0));
        assert_ok(chute_wind_draw(w, 9, 0));
        chute_sim *s = case_p(1, w);
        assert_ok(chute_sim_update(s));
        const chute_i_event *ev = &events[k];
        int found = 0;
        for (int i = 0; i < 5000 && !found; i++) {
            double g0 = ev->value(s, ev->ctx, NULL);
            chute_i_sim_save(s);
            assert_ok(chute_i_sim_advance(s, 0.01));
            if (chute_i_event_crossed(ev, g0, ev->value(s, ev->ctx, NULL))) {
                assert_ok(chute_i_event_locate(s, ev, g0, 0.01));
                found = 1;
            }
        }
        assert_true(found);
        double p[3];
        assert_ok(chute_sim_get_payload_state(s, p, NULL, NULL, NULL));
        if (k == 0) assert_near(p[2], z_trigger, 1e-9);
        else assert_near(sim_time(s), t_trigger, 1e-9);
        print_message("%s trigger: t = %.9f s, z = %.9f m\n", ev->name, sim_time(s), p[2]);
        chute_sim_destroy(s);
        chute_wind_destroy(w);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_interrupt_from_thread),
        cmocka_unit_test(test_second_run_of_one_simulation_is_refused),
        cmocka_unit_test(test_interrupt_within_a_step),
        cmocka_unit_test(test_interrupt_before_run),
        cmocka_unit_test(test_progress_calls),
        cmocka_unit_test(test_progress_cancel),
        cmocka_unit_test(test_run_arguments),
        cmocka_unit_test(test_failed_step_restores),
        cmocka_unit_test(test_failed_split_step_restores),
        cmocka_unit_test(test_field_reproduces_builtin),
        cmocka_unit_test(test_field_sees_position_and_time),
        cmocka_unit_test(test_failing_field),
        cmocka_unit_test(test_level_release_errors),
        cmocka_unit_test(test_level_release_fixed_anchor),
        cmocka_unit_test(test_event_location),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
