/*
 * Stages and triggers (issue 10): the stage sequence's order rules and the triggers that
 * cannot fire are refused with a message naming the stage and the key; time triggers fire
 * at their instant to 1e-9 s whatever the step, state triggers where their value is reached
 * (an altitude to 1e-6 m); before line stretch the payload flies alone with the packed
 * canopy's mass; the line stretch lays the lines out just unstretched behind the payload;
 * a dynamic-pressure trigger fires at the same instant in both models (one set of trigger
 * functions, two views of the state); a drogue then main recovery lands with its stage
 * times in the trajectory; a sequence
 * cleared again gives the fully open system's landing to the bit.
 */
#define CHUTE_EXPERIMENTAL
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "sim_internal.h"

static chute_sim *case_p(void)
{
    chute_sim *s = NULL;
    char err[256];
    assert_ok(chute_case_p_create(1, NULL, &s, err, sizeof err));
    return s;
}

/* Case P released like an airdrop: 60 m/s horizontal at 1500 m. */
static chute_sim *airdrop(void)
{
    chute_sim *s = case_p();
    assert_ok(chute_sim_set_level_release(s, (const double[3]){0, 0, 1500}, (const double[3]){60, 0, 0}));
    return s;
}

static void expect_refused(chute_sim *s, int kind, int trigger, double value, const char *needle)
{
    assert_status(chute_sim_add_stage(s, kind, trigger, value), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), needle);
}

/* ---------------------------------------------------------------- settings */

static void test_names(void **state)
{
    (void)state;
    static const char *const kinds[] = {"drogue", "deploy", "line_stretch", "disreef"};
    static const char *const trig[] = {"time_s", "after_previous_s", "altitude_m", "height_m", "dynamic_pressure_Pa",
                                       "speed_m_s"};
    assert_int_equal(chute_stage_kind_count(), 4);
    assert_int_equal(chute_trigger_kind_count(), 6);
    for (int k = 0; k < 4; k++) {
        int back = -1;
        assert_string_equal(chute_stage_kind_name(k), kinds[k]);
        assert_ok(chute_stage_kind_find(kinds[k], &back));
        assert_int_equal(back, k);
    }
    for (int k = 0; k < 6; k++) {
        int back = -1;
        assert_string_equal(chute_trigger_kind_name(k), trig[k]);
        assert_ok(chute_trigger_kind_find(trig[k], &back));
        assert_int_equal(back, k);
    }
    assert_null(chute_stage_kind_name(4));
    assert_null(chute_trigger_kind_name(-1));
    int k;
    assert_status(chute_stage_kind_find("main", &k), CHUTE_E_INVALID_ARG);
}

static void test_order_and_impossible_triggers_refused(void **state)
{
    (void)state;
    chute_sim *s = case_p();
    /* triggers that can never fire */
    expect_refused(s, CHUTE_STAGE_DROGUE, CHUTE_TRIGGER_TIME, -1.0, "can never fire");
    expect_refused(s, CHUTE_STAGE_DROGUE, CHUTE_TRIGGER_HEIGHT, 0.0, "can never fire");
    expect_refused(s, CHUTE_STAGE_DROGUE, CHUTE_TRIGGER_SPEED, 0.0, "speed_m_s");
    expect_refused(s, CHUTE_STAGE_DROGUE, CHUTE_TRIGGER_DYNAMIC_PRESSURE, -5.0, "dynamic_pressure_Pa");
    expect_refused(s, CHUTE_STAGE_DROGUE, CHUTE_TRIGGER_TIME, NAN, "finite");
    expect_refused(s, 9, CHUTE_TRIGGER_TIME, 1.0, "chute_stage_kind");
    expect_refused(s, CHUTE_STAGE_DROGUE, 17, 1.0, "chute_trigger_kind");
    size_t n = 99;
    assert_ok(chute_sim_get_stage_count(s, &n));
    assert_int_equal(n, 0); /* nothing was added */

    /* out of order */
    expect_refused(s, CHUTE_STAGE_DISREEF, CHUTE_TRIGGER_TIME, 1.0, "needs a line_stretch");
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_DROGUE, CHUTE_TRIGGER_TIME, 2.0));
    expect_refused(s, CHUTE_STAGE_DROGUE, CHUTE_TRIGGER_TIME, 3.0, "a second drogue");
    expect_refused(s, CHUTE_STAGE_DEPLOY, CHUTE_TRIGGER_TIME, 1.0, "stages out of order");
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_LINE_STRETCH, CHUTE_TRIGGER_HEIGHT, 500.0));
    expect_refused(s, CHUTE_STAGE_DEPLOY, CHUTE_TRIGGER_TIME, 5.0, "comes after stage 1 (line_stretch)");
    expect_refused(s, CHUTE_STAGE_DISREEF, CHUTE_TRIGGER_HEIGHT, 600.0, "above stage 1's height_m");
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_DISREEF, CHUTE_TRIGGER_AFTER_PREVIOUS, 2.0));
    assert_ok(chute_sim_get_stage_count(s, &n));
    assert_int_equal(n, 3);
    int kind, trig;
    double v;
    assert_ok(chute_sim_get_stage(s, 1, &kind, &trig, &v));
    assert_int_equal(kind, CHUTE_STAGE_LINE_STRETCH);
    assert_int_equal(trig, CHUTE_TRIGGER_HEIGHT);
    assert_true(v == 500.0);
    assert_status(chute_sim_get_stage(s, 3, &kind, &trig, &v), CHUTE_E_INVALID_ARG);

    /* Settings checked against each other when a run starts, named in its message. */
    assert_status(chute_sim_run_to_landing(s, 0.01, 600.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "drogue has no drag area");
    assert_ok(chute_sim_set_drogue(s, 2.0, 0.5, (const double[3]){0, 0, 0.5}));
    assert_status(chute_sim_run_to_landing(s, 0.01, 600.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "1 disreef stage but the reefing 0 reefed fractions");
    assert_ok(chute_sim_clear_stages(s));
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_LINE_STRETCH, CHUTE_TRIGGER_ALTITUDE, 100.0));
    assert_ok(chute_sim_set_ground_altitude(s, 200.0));
    assert_status(chute_sim_run_to_landing(s, 0.01, 600.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "not above the ground altitude 200 m");
    assert_ok(chute_sim_set_ground_altitude(s, 0.0));
    assert_ok(chute_sim_clear_stages(s));
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_LINE_STRETCH, CHUTE_TRIGGER_TIME, 700.0));
    assert_status(chute_sim_run_to_landing(s, 0.01, 600.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "not before the time limit");
    /* Without a canopy there is nothing to deploy. */
    chute_sim *cs;
    assert_ok(chute_case_s_create(0.0, &cs, NULL, 0));
    assert_status(chute_sim_add_stage(cs, CHUTE_STAGE_LINE_STRETCH, CHUTE_TRIGGER_TIME, 1.0), CHUTE_E_STATE);
    assert_contains(chute_sim_last_error(cs), "need a canopy");
    chute_sim_destroy(cs);
    chute_sim_destroy(s);
}

/* ---------------------------------------------------------------- the default is unchanged */

static void test_cleared_sequence_is_the_fully_open_system(void **state)
{
    (void)state;
    chute_wind *w;
    assert_ok(chute_case_p_wind_create(CHUTE_GUST_3D, 8.0, &w, NULL, 0));
    assert_ok(chute_wind_draw(w, 3, 0));
    chute_sim *a, *b;
    assert_ok(chute_case_p_create(1, w, &a, NULL, 0));
    assert_ok(chute_case_p_create(1, w, &b, NULL, 0));
    assert_ok(chute_sim_add_stage(b, CHUTE_STAGE_LINE_STRETCH, CHUTE_TRIGGER_TIME, 1.0));
    assert_ok(chute_sim_set_inflation(b, CHUTE_FILL_TIME, 2.0, 2.0));
    assert_ok(chute_sim_clear_stages(b));
    size_t fired = 9;
    double f = 0.0;
    assert_ok(chute_sim_get_stage_state(b, &fired, &f));
    assert_int_equal(fired, 0);
    assert_true(f == 1.0);
    assert_ok(chute_sim_run_to_landing(a, 0.01, 600.0));
    assert_ok(chute_sim_run_to_landing(b, 0.01, 600.0));
    double ta, tb, pa[3], pb[3];
    assert_ok(chute_sim_get_landing(a, &ta, pa, NULL));
    assert_ok(chute_sim_get_landing(b, &tb, pb, NULL));
    assert_memory_equal(pa, pb, sizeof pa);
    assert_memory_equal(&ta, &tb, sizeof ta);
    assert_status(chute_sim_get_full_inflation_time(a, NULL, NULL), CHUTE_E_STATE);
    chute_sim_destroy(a);
    chute_sim_destroy(b);
    chute_wind_destroy(w);
}

/* ---------------------------------------------------------------- trigger location */

/*
 * A time trigger fires at its instant whatever the step: the step is cut there. The drogue
 * alone (no lines) takes any step; the line stretch at steps case P's lines take. Both
 * through chute_sim_run_to_landing and through single chute_sim_step calls.
 */
static void test_time_trigger_exact(void **state)
{
    (void)state;
    const double steps[] = {0.1, 0.01, 0.007, 0.0031};
    for (size_t k = 0; k < 4; k++) {
        chute_sim *s = airdrop();
        assert_ok(chute_sim_set_drogue(s, 2.0, 0.0, (const double[3]){0, 0, 0.5}));
        assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_DROGUE, CHUTE_TRIGGER_TIME, 3.217));
        assert_ok(chute_sim_run_to_landing(s, steps[k], 3600.0));
        double t;
        assert_ok(chute_sim_get_stage_time(s, 0, &t, NULL));
        assert_near(t, 3.217, 1e-9);
        chute_sim_destroy(s);
    }
    for (size_t k = 1; k < 4; k++) {
        chute_sim *s = airdrop();
        assert_ok(chute_sim_set_inflation(s, CHUTE_FILL_TIME, 1.5, 1.0));
        assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_DEPLOY, CHUTE_TRIGGER_TIME, 1.5));
        assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_LINE_STRETCH, CHUTE_TRIGGER_AFTER_PREVIOUS, 1.717));
        double t = 0.0, dt = steps[k] < 0.005 ? steps[k] : 0.005;
        int nsteps = 0;
        while (t < 5.0) {
            assert_ok(chute_sim_step(s, dt));
            assert_ok(chute_sim_get_time(s, &t));
            nsteps++;
        }
        double t_dep, t_ls, t_full;
        assert_ok(chute_sim_get_stage_time(s, 0, &t_dep, NULL));
        assert_ok(chute_sim_get_stage_time(s, 1, &t_ls, NULL));
        assert_ok(chute_sim_get_full_inflation_time(s, &t_full, NULL));
        assert_near(t_dep, 1.5, 1e-9);
        assert_near(t_ls, 3.217, 1e-9);
        assert_near(t_full, 3.217 + 1.5, 1e-9);
        /* the time grid is kept: the step ends where whole steps put it */
        assert_near(t, dt * nsteps, 1e-9);
        chute_sim_destroy(s);
    }
}

/* Air speed of the payload in calm air. */
static double speed(const chute_sim *s)
{
    double v[3];
    assert_ok(chute_sim_get_payload_state(s, NULL, NULL, v, NULL));
    return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

/* Steps s by dt until stage i has fired (inside a step: asserted), and returns a copy of the
 * state at that step's start advanced by one step to the stage's instant *t_fire. */
static chute_sim *reached_again(chute_sim *s, double dt, size_t i, double *t_fire)
{
    chute_sim *before = NULL;
    size_t fired = 0;
    double t_before = 0.0;
    while (fired < i + 1) {
        chute_sim_destroy(before);
        assert_ok(chute_sim_clone(s, &before, NULL, 0));
        assert_ok(chute_sim_get_time(s, &t_before));
        assert_ok(chute_sim_step(s, dt));
        assert_ok(chute_sim_get_stage_state(s, &fired, NULL));
    }
    assert_ok(chute_sim_get_stage_time(s, i, t_fire, NULL));
    assert_true(*t_fire > t_before && *t_fire < t_before + dt);
    assert_ok(chute_sim_step(before, *t_fire - t_before));
    return before;
}

/*
 * State triggers are located inside the step that crosses them: an altitude (above MSL) and
 * a height (above the ground) to 1e-6 m whatever the step; a speed: the state of the
 * located instant, reached again by one step of that length from the step's start, has the
 * trigger's speed.
 */
static void test_state_triggers_located(void **state)
{
    (void)state;
    const double steps[] = {0.1, 0.01, 0.0037};
    for (size_t k = 0; k < 3; k++) {
        chute_sim *s = airdrop();
        assert_ok(chute_sim_set_ground_altitude(s, 100.0));
        assert_ok(chute_sim_set_drogue(s, 1.0, 0.0, (const double[3]){0, 0, 0.5}));
        assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_DROGUE, CHUTE_TRIGGER_ALTITUDE, 1234.5678));
        assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_DEPLOY, CHUTE_TRIGGER_HEIGHT, 876.54321));
        assert_ok(chute_sim_run_to_landing(s, steps[k], 3600.0));
        double z0, z1, t0, t1;
        assert_ok(chute_sim_get_stage_time(s, 0, &t0, &z0));
        assert_ok(chute_sim_get_stage_time(s, 1, &t1, &z1));
        assert_near(z0, 1234.5678, 1e-6);
        assert_near(z1 - 100.0, 876.54321, 1e-6);
        assert_true(t1 > t0);
        chute_sim_destroy(s);
    }
    /* A 12 m^2 drogue slows the 60 m/s release toward its 34 m/s terminal speed; the deployment
     * fires when the speed falls to 45 m/s. */
    const double dt = 0.01;
    chute_sim *s = airdrop();
    assert_ok(chute_sim_set_drogue(s, 12.0, 0.2, (const double[3]){0, 0, 0.5}));
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_DROGUE, CHUTE_TRIGGER_TIME, 0.0));
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_DEPLOY, CHUTE_TRIGGER_SPEED, 45.0));
    double t_dep;
    chute_sim *before = reached_again(s, dt, 1, &t_dep);
    assert_near(speed(before), 45.0, 1e-6);
    printf("  drogue from 60 m/s: the speed falls to 45 m/s at t = %.9f s\n", t_dep);
    chute_sim_destroy(before);
    chute_sim_destroy(s);
}

/* The payload's dynamic pressure rho(z) |v - w|^2 / 2 in the constant wind w, from its
 * state and the atmosphere's exact density (chute_atmosphere_at): an independent reading of
 * what the trigger computes. */
static double dynamic_pressure(const chute_sim *s, const double w[3])
{
    double r[3], v[3], rho;
    assert_ok(chute_sim_get_payload_state(s, r, NULL, v, NULL));
    assert_ok(chute_atmosphere_at(s->atm, r[2], &rho, NULL, NULL, NULL));
    double a[3] = {v[0] - w[0], v[1] - w[1], v[2] - w[2]};
    return 0.5 * rho * (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

/*
 * A dynamic-pressure trigger, in both models (one set of trigger functions, each model's
 * view of its state): a 12 m^2 drogue at the payload's mass centre slows the 60 m/s release
 * into a 15 m/s headwind (75 m/s through the air: q = 3.0 kPa) toward q = m g / (C_D S)
 * ~ 0.8 kPa, and the line stretch fires where q, of the air-relative speed, falls to
 * 1500 Pa. The state at the located instant, reached again from the start of the step that
 * crossed it (6-DOF: a step of that length; 3-DOF: a run cut there), has that q to 2e-6 Pa
 * (the 6-DOF search stops within 1e-9 Pa, the 3-DOF one within 1.5e-6 Pa on the crossed
 * side, its density anchor adds 5e-12 relative: 1e-8 Pa). Until line stretch both
 * models fly the same body: the payload alone with the canopy's mass under a drogue pulling
 * through its mass centre (no torque: the 6-DOF payload does not turn), so the two instants
 * agree to the integrators' error. With the 3-DOF tolerances 1e-6 of their defaults (as the
 * convergence tests) measured 1.3e-10 s apart (RK4 at 0.01 s); asserted 1e-8 s. The 3-DOF
 * instant converges onto the 6-DOF one as its tolerance tightens: 3.4e-6 s apart at the
 * defaults, 8.7e-8 s at rtol = atol = 1e-6, 8e-10 s at 1e-8. (With the drogue's line 0.5 m from the mass
 * centre the 6-DOF payload pitches, and in calm air the instants differ by 12 ms: physics,
 * not the triggers.)
 */
static void test_dynamic_pressure_trigger_both_models(void **state)
{
    (void)state;
    const double q_fire = 1500.0, dt = 0.01, w[3] = {-15.0, 0.0, 0.0};
    double t_fire[2];
    chute_wind *wind;
    assert_ok(chute_wind_create(&wind, NULL, 0));
    assert_ok(chute_wind_set_mean_constant(wind, w));
    for (int model = 0; model < 2; model++) {
        chute_sim *s = airdrop();
        assert_ok(chute_sim_set_wind(s, wind));
        assert_ok(chute_sim_set_model(s, model));
        /* tight 3-DOF tolerances: its default rtol 1e-4 puts the instant 3.4 us late */
        if (model == CHUTE_MODEL_3DOF) assert_ok(chute_i_pm_set_tolerance(s, CH_PM_RTOL * 1e-6, CH_PM_ATOL * 1e-6));
        assert_ok(chute_sim_set_drogue(s, 12.0, 0.2, (const double[3]){0, 0, 0}));
        assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_DROGUE, CHUTE_TRIGGER_TIME, 0.0));
        assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_LINE_STRETCH, CHUTE_TRIGGER_DYNAMIC_PRESSURE, q_fire));
        assert_true(dynamic_pressure(s, w) > q_fire + 1000.0);
        chute_sim *c;
        assert_ok(chute_sim_clone(s, &c, NULL, 0));
        double q;
        if (model == CHUTE_MODEL_6DOF) {
            chute_sim *before = reached_again(s, dt, 1, &t_fire[model]);
            q = dynamic_pressure(before, w);
            chute_sim_destroy(before);
        } else {
            double t, p[3], v[3];
            assert_ok(chute_sim_run_to_landing(s, dt, 3600.0));
            assert_ok(chute_sim_get_landing(s, &t, p, v));
            assert_ok(chute_sim_get_stage_time(s, 1, &t_fire[model], NULL));
            assert_status(chute_sim_run_to_landing(c, dt, t_fire[model]), CHUTE_E_TIME_LIMIT);
            q = dynamic_pressure(c, w);
        }
        printf("  %s: q falls to %.0f Pa at t = %.12f s (q there %.9f Pa)\n", chute_model_name(model), q_fire,
               t_fire[model], q);
        assert_near(q, q_fire, 2e-6);
        chute_sim_destroy(c);
        chute_sim_destroy(s);
    }
    assert_near(t_fire[1], t_fire[0], 1e-8);
    chute_wind_destroy(wind);
}

/* ---------------------------------------------------------------- phases */

/*
 * Before line stretch the payload flies alone with the packed canopy's mass: its vertical
 * velocity follows m dv/dt = -m g - D(v) with m = m_p + m_c (an independent RK4 on the same
 * grid agrees to round-off), and the canopy's state sits on the payload. At line stretch
 * (here at release) the riser is exactly unstretched, the tightest bridle exactly taut and
 * the others slack, the canopy's axis along -v_air, its velocity the payload's.
 */
static void test_packed_flight_and_line_stretch(void **state)
{
    (void)state;
    chute_sim *s = case_p();
    assert_ok(chute_sim_set_level_release(s, (const double[3]){0, 0, 1000}, (const double[3]){0, 0, 0}));
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_LINE_STRETCH, CHUTE_TRIGGER_TIME, 2.0));
    const double dt = 0.01, m = 1015.0, cda = 1.05 * 2.0;
    const chute_atmosphere *atm;
    assert_ok(chute_sim_get_atmosphere(s, &atm));
    double z = 1000.0, v = 0.0;
    for (int i = 0; i < 150; i++) {
        assert_ok(chute_sim_step(s, dt));
        /* the same RK4 by hand on (z, v) */
        double k[4][2], zz = z, vv = v;
        for (int st = 0; st < 4; st++) {
            double rho;
            assert_ok(chute_atmosphere_at(atm, zz, &rho, NULL, NULL, NULL));
            k[st][0] = vv;
            k[st][1] = -9.80665 + 0.5 * rho * cda * fabs(vv) * (-vv) / m;
            double h = st < 2 ? 0.5 * dt : dt;
            if (st < 3) zz = z + h * k[st][0], vv = v + h * k[st][1];
        }
        z += dt / 6.0 * (k[0][0] + 2.0 * (k[1][0] + k[2][0]) + k[3][0]);
        v += dt / 6.0 * (k[0][1] + 2.0 * (k[1][1] + k[2][1]) + k[3][1]);
    }
    double pp[3], pv[3], cp[3], cv[3];
    assert_ok(chute_sim_get_payload_state(s, pp, NULL, pv, NULL));
    assert_ok(chute_sim_get_canopy_state(s, cp, NULL, cv, NULL));
    assert_near(pv[2], v, 1e-9 * fabs(v));
    assert_near(pp[2], z, 1e-9 * z);
    assert_memory_equal(cp, pp, sizeof cp);
    assert_memory_equal(cv, pv, sizeof cv);
    size_t nl;
    assert_ok(chute_sim_get_line_count(s, &nl));
    double T[8];
    assert_ok(chute_sim_get_line_tensions(s, nl, T, NULL));
    for (size_t i = 0; i < nl; i++) assert_true(T[i] == 0.0);
    chute_sim_destroy(s);

    /* Line stretch at release, in a side wind: the lines lie along -v_air. */
    s = airdrop();
    chute_wind *w;
    assert_ok(chute_wind_create(&w, NULL, 0));
    assert_ok(chute_wind_set_mean_constant(w, (const double[3]){0, 10, 0}));
    assert_ok(chute_sim_set_wind(s, w));
    chute_wind_destroy(w);
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_LINE_STRETCH, CHUTE_TRIGGER_TIME, 0.0));
    assert_ok(chute_sim_update(s)); /* the sequence begins: the stage fires at once */
    size_t fired;
    assert_ok(chute_sim_get_stage_state(s, &fired, NULL));
    assert_int_equal(fired, 1);
    double q[4], node[3];
    assert_ok(chute_sim_get_payload_state(s, pp, NULL, pv, NULL));
    assert_ok(chute_sim_get_canopy_state(s, cp, q, cv, NULL));
    assert_ok(chute_sim_get_confluence_state(s, node, NULL));
    assert_memory_equal(cv, pv, sizeof cv);
    const double vair[3] = {60, -10, 0}, V = sqrt(3700.0);
    /* canopy axis +z_b = R e_z = -v_air / |v_air| */
    double zb[3] = {2 * (q[1] * q[3] + q[0] * q[2]), 2 * (q[2] * q[3] - q[0] * q[1]),
                    1 - 2 * (q[1] * q[1] + q[2] * q[2])};
    for (int c = 0; c < 3; c++) assert_near(zb[c], -vair[c] / V, 1e-12);
    /* riser end: canopy attach (0, 0, -18.9) in body axes */
    double A[3];
    for (int c = 0; c < 3; c++) A[c] = cp[c] - 18.9 * zb[c];
    double dr = sqrt((A[0] - node[0]) * (A[0] - node[0]) + (A[1] - node[1]) * (A[1] - node[1]) +
                     (A[2] - node[2]) * (A[2] - node[2]));
    assert_near(dr, 2.0, 1e-12);
    double longest = 0.0;
    for (int b = 0; b < 4; b++) {
        double a[3] = {pp[0] + (b < 2 ? 1.0 : -1.0), pp[1] + (b % 2 ? -0.5 : 0.5), pp[2]};
        double d = sqrt((a[0] - node[0]) * (a[0] - node[0]) + (a[1] - node[1]) * (a[1] - node[1]) +
                        (a[2] - node[2]) * (a[2] - node[2]));
        assert_true(d <= 2.06155 * (1 + 1e-12));
        if (d > longest) longest = d;
    }
    assert_near(longest, 2.06155, 1e-12);
    chute_sim_destroy(s);
}

/* ---------------------------------------------------------------- drogue then main */

/* A rocket's recovery: 30 kg at apogee, 3000 m, nearly at rest; a drogue of 0.3 m^2 at
 * once, the main (3 m) deployed at 500 m above the ground, its lines stretched 0.8 s later,
 * filling over 6 diameters. Lines: a 1 m bridle and a 2 m riser of 2e4 N/m (shock cord). */
static chute_sim *rocket(void)
{
    chute_canopy *c;
    chute_payload *p;
    chute_network *n;
    chute_atmosphere *a;
    assert_ok(chute_canopy_create(&c, NULL, 0));
    assert_ok(chute_canopy_set_mass(c, 1.5));
    assert_ok(chute_canopy_set_inertia(c, (const double[9]){0.5, 0, 0, 0, 0.5, 0, 0, 0, 0.8}));
    assert_ok(chute_canopy_set_diameter(c, 3.0));
    assert_ok(chute_canopy_set_cp_offset(c, 0.3));
    assert_ok(chute_canopy_set_riser_attach(c, (const double[3]){0, 0, -3.0}));
    assert_ok(chute_payload_create(&p, NULL, 0));
    assert_ok(chute_payload_set_mass(p, 30.0));
    assert_ok(chute_payload_set_inertia(p, (const double[9]){4, 0, 0, 0, 4, 0, 0, 0, 0.3}));
    assert_ok(chute_payload_set_drag(p, 0.5, 0.02));
    assert_ok(chute_payload_add_attach_point(p, (const double[3]){0, 0, 0.5}, NULL));
    assert_ok(chute_network_create(&n, NULL, 0));
    assert_ok(chute_network_add_bridle(n, 0, 1.0, 2e4, 0.0, NULL));
    assert_ok(chute_network_set_riser(n, 2.0, 2e4, 0.0));
    assert_ok(chute_atmosphere_create(&a, NULL, 0));
    chute_sim *s;
    assert_ok(chute_sim_create(c, p, n, a, NULL, &s, NULL, 0));
    chute_canopy_destroy(c);
    chute_payload_destroy(p);
    chute_network_destroy(n);
    chute_atmosphere_destroy(a);
    assert_ok(chute_sim_set_level_release(s, (const double[3]){0, 0, 3000}, (const double[3]){2, 0, 0.5}));
    assert_ok(chute_sim_set_ground_altitude(s, 120.0));
    assert_ok(chute_sim_set_drogue(s, 0.3, 0.3, (const double[3]){0, 0, 0.5}));
    assert_ok(chute_sim_set_inflation(s, CHUTE_FILL_DISTANCE, 6.0, 2.0));
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_DROGUE, CHUTE_TRIGGER_TIME, 0.0));
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_DEPLOY, CHUTE_TRIGGER_HEIGHT, 500.0));
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_LINE_STRETCH, CHUTE_TRIGGER_AFTER_PREVIOUS, 0.8));
    return s;
}

static void test_drogue_then_main(void **state)
{
    (void)state;
    chute_sim *s = rocket();
    enum { CAP = 4000 };
    const int nc = chute_record_column_count();
    double *rows = malloc((size_t)CAP * (size_t)nc * sizeof *rows);
    assert_non_null(rows);
    assert_ok(chute_sim_record_into(s, 0.1, rows, CAP, (size_t)nc));
    double dt_used;
    assert_ok(chute_sim_run_to_landing_retry(s, CHUTE_STEP_AUTO, 3600.0, 3, &dt_used));
    double t[3], z[3], t_full, z_full, t_land, v[3];
    for (size_t k = 0; k < 3; k++) assert_ok(chute_sim_get_stage_time(s, k, &t[k], &z[k]));
    assert_ok(chute_sim_get_full_inflation_time(s, &t_full, &z_full));
    assert_ok(chute_sim_get_landing(s, &t_land, NULL, v));
    assert_true(t[0] == 0.0 && z[0] == 3000.0);
    assert_near(z[1], 620.0, 1e-6);
    assert_near(t[2], t[1] + 0.8, 1e-9);
    assert_true(t_full > t[2] && t_full < t_land);
    /* Under the drogue the fall is near its terminal speed sqrt(2 m g / (rho C_D S)), 41 m/s
     * at 600 m with the canopy's mass packed: the payload reaches the main's altitude that fast. */
    double vz_land = fabs(v[2]);
    printf("  rocket: drogue at %.1f s, main at %.2f s (%.1f m), line stretch %.2f s, full %.2f s, lands at %.1f s "
           "at %.2f m/s (dt %.4g s)\n",
           t[0], t[1], z[1], t[2], t_full, t_land, vz_land, dt_used);
    /* Under the 3 m main: sqrt(2 (31.5 kg) g / (rho 0.83 S0 + payload)) ~ 9.3 m/s near the ground. */
    assert_true(vz_land > 8.0 && vz_land < 10.5);
    /* The trajectory carries the stage and the area fraction: 1 (drogue) .. 3 (line stretch). */
    size_t nrows;
    assert_ok(chute_sim_get_recorded_rows(s, &nrows));
    assert_true(nrows > 10 && nrows < CAP);
    int seen[4] = {0};
    double last_f = -1.0;
    for (size_t r = 0; r < nrows; r++) {
        const double *row = rows + r * (size_t)nc;
        int st = (int)row[CHUTE_REC_STAGE];
        assert_true(st >= 1 && st <= 3);
        seen[st] = 1;
        double f = row[CHUTE_REC_AREA_FRACTION];
        if (st < 3) assert_true(f == 0.0);
        if (st == 3) {
            assert_true(f >= last_f && f <= 1.0); /* the area only grows */
            last_f = f;
        }
    }
    assert_true(seen[1] && seen[2] && seen[3]);
    assert_true(last_f == 1.0);
    free(rows);
    chute_sim_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_names),
        cmocka_unit_test(test_order_and_impossible_triggers_refused),
        cmocka_unit_test(test_cleared_sequence_is_the_fully_open_system),
        cmocka_unit_test(test_time_trigger_exact),
        cmocka_unit_test(test_state_triggers_located),
        cmocka_unit_test(test_dynamic_pressure_trigger_both_models),
        cmocka_unit_test(test_packed_flight_and_line_stretch),
        cmocka_unit_test(test_drogue_then_main),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
