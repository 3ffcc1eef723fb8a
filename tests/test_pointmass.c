/*
 * The 3-DOF point-mass model (lib/sim/pointmass.c, docs/model.md Eqs. 3D.1-3D.4) against closed
 * forms and against the 6-DOF model: terminal velocity in a constant and in the 1976
 * atmosphere, drift in a constant wind, convergence of the adaptive integrator, the
 * perfect-drift bound of the gust study, and landings of case P T1 sample by sample.
 */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "mc_fixture.h"
#include "sim_internal.h"

#define PI 3.14159265358979323846
#define G0 9.80665

/* Case P's lumped constants, read from the simulation (not copied from the library). */
typedef struct lumped {
    double m, cda_c, cda_p, h;
} lumped;

static lumped lumped_of(const chute_sim *s)
{
    const chute_canopy *c;
    const chute_payload *p;
    const chute_network *n;
    assert_ok(chute_sim_get_canopy(s, &c));
    assert_ok(chute_sim_get_payload(s, &p));
    assert_ok(chute_sim_get_network(s, &n));
    lumped L;
    double mc, mp, mx, D0, ct, cn, cd, A;
    assert_ok(chute_canopy_get_mass(c, &mc));
    assert_ok(chute_payload_get_mass(p, &mp));
    assert_ok(chute_network_get_confluence_mass(n, &mx));
    assert_ok(chute_canopy_get_diameter(c, &D0));
    assert_ok(chute_canopy_coefficients_at(c, 0.0, &ct, &cn));
    assert_ok(chute_payload_get_drag(p, &cd, &A));
    L.m = mp + mc + mx;
    L.cda_c = ct * PI * D0 * D0 / 4.0;
    L.cda_p = cd * A;
    double pp[3], pc[3];
    assert_ok(chute_sim_get_payload_state(s, pp, NULL, NULL, NULL));
    assert_ok(chute_sim_get_canopy_state(s, pc, NULL, NULL, NULL));
    L.h = pc[2] - pp[2];
    return L;
}

static double rho_at(const chute_sim *s, double z)
{
    const chute_atmosphere *a;
    double rho;
    assert_ok(chute_sim_get_atmosphere(s, &a));
    assert_ok(chute_atmosphere_at(a, z, &rho, NULL, NULL, NULL));
    return rho;
}

static chute_sim *case_p_3dof(const chute_wind *w)
{
    chute_sim *s;
    assert_ok(chute_case_p_create(1, w, &s, NULL, 0));
    assert_ok(chute_sim_set_model(s, CHUTE_MODEL_3DOF));
    return s;
}

static void land(chute_sim *s, double *t, double pos[3], double vel[3])
{
    int rc = chute_sim_run_to_landing(s, DT_TEST, 1000.0);
    if (rc != CHUTE_OK) print_error("%s\n", chute_sim_last_error(s));
    assert_ok(rc);
    assert_ok(chute_sim_get_landing(s, t, pos, vel));
}

/*
 * A uniform updraft, by Galilean invariance: in air of constant density a body released at
 * its terminal velocity relative to the air stays at it, so it descends over the ground at
 * v_t - w exactly and lands after (z0 - ground) / (v_t - w). v_t is measured first, from a
 * long calm descent released at v_t's estimate (its landing speed settles to rounding);
 * the updraft comes as the uncertain input's setter, chute_wind_set_mean_vertical_offset.
 */
static void test_updraft_galilean(void **state)
{
    (void)state;
    chute_canopy *c = NULL;
    chute_payload *pl = NULL;
    chute_network *net = NULL;
    chute_atmosphere *atm = NULL;
    chute_wind *calm = NULL, *up = NULL;
    assert_ok(chute_case_p_canopy_create(2, &c, NULL, 0));
    assert_ok(chute_case_p_payload_create(&pl, NULL, 0));
    assert_ok(chute_case_p_network_create(&net, NULL, 0));
    assert_ok(chute_atmosphere_create(&atm, NULL, 0));
    assert_ok(chute_atmosphere_set_constant(atm, 1.1, 288.15, 101325.0));
    assert_ok(chute_wind_create(&calm, NULL, 0));
    assert_ok(chute_wind_create(&up, NULL, 0));
    const double w = 1.5;
    assert_ok(chute_wind_set_mean_vertical_offset(up, w));
    chute_sim *s = NULL, *u = NULL;
    assert_ok(chute_sim_create(c, pl, net, atm, calm, &s, NULL, 0));
    assert_ok(chute_sim_set_model(s, CHUTE_MODEL_3DOF));
    double t, pos[3], vel[3];
    assert_ok(chute_sim_set_level_release(s, (const double[3]){0, 0, 3000.0}, (const double[3]){0, 0, -6.0}));
    land(s, &t, pos, vel);
    const double vt = -vel[2];
    assert_true(vt > 10.0 && vt < 30.0); /* case P under T2: about 19 m/s */
    assert_ok(chute_sim_set_level_release(s, (const double[3]){0, 0, 800.0}, (const double[3]){0, 0, -vt}));
    land(s, &t, pos, vel);
    /* Calm: at v_t all the way, to 5e-5 of t (measured 1.3e-5: about 1 cm of the 800 m is not
     * flown at exactly v_t). */
    assert_near(t, 800.0 / vt, 5e-5 * t);
    const double t_calm = t;
    assert_ok(chute_sim_create(c, pl, net, atm, up, &u, NULL, 0));
    assert_ok(chute_sim_set_model(u, CHUTE_MODEL_3DOF));
    assert_ok(chute_sim_set_level_release(u, (const double[3]){0, 0, 800.0}, (const double[3]){0, 0, -vt + w}));
    land(u, &t, pos, vel);
    /* The same motion through the air, over the ground at v_t - w: the calm time stretched by
     * v_t / (v_t - w) (the 1 cm above with it), to 1e-5. */
    assert_near(t, t_calm * vt / (vt - w), 1e-5 * t);
    assert_near(vel[2], -(vt - w), 1e-6 * vt);
    chute_sim_destroy(u);
    chute_sim_destroy(s);
    chute_wind_destroy(up);
    chute_wind_destroy(calm);
    chute_atmosphere_destroy(atm);
    chute_network_destroy(net);
    chute_payload_destroy(pl);
    chute_canopy_destroy(c);
}

/* ---------------------------------------------------------------- the API */

/*
 * Step auto for the 3-DOF model: it has no lines, so the retry run takes the default step as
 * its record grid, not the line-mode estimate (which a 60 kg payload on case P's lines puts
 * below it), and lands exactly as the run at that fixed step.
 */
static void test_auto_step_is_the_default(void **state)
{
    (void)state;
    double t_a, t_f, pa[3], pf[3], va[3], dt_auto_6dof, def = 0.0, used = 0.0;
    int param = -1;
    assert_ok(chute_param_find("sim.step_s", &param));
    assert_ok(chute_param_get_info(param, &def, NULL, NULL, NULL));
    chute_sim *s = case_p_3dof(NULL);
    assert_ok(chute_sim_set_payload_mass(s, 60.0));
    assert_ok(chute_sim_get_auto_step(s, &dt_auto_6dof));
    assert_true(dt_auto_6dof < def); /* the 6-DOF model would take less */
    assert_ok(chute_sim_run_to_landing_retry(s, CHUTE_STEP_AUTO, 1000.0, 3, &used));
    assert_true(used == def);
    assert_ok(chute_sim_get_landing(s, &t_a, pa, va));
    chute_sim_destroy(s);
    s = case_p_3dof(NULL);
    assert_ok(chute_sim_set_payload_mass(s, 60.0));
    assert_ok(chute_sim_run_to_landing(s, def, 1000.0));
    assert_ok(chute_sim_get_landing(s, &t_f, pf, va));
    chute_sim_destroy(s);
    assert_true(t_a == t_f && pa[0] == pf[0] && pa[1] == pf[1] && pa[2] == pf[2]);
}

static int stop_at_third(void *user, double t, double height)
{
    (void)t;
    (void)height;
    return ++*(int *)user >= 3;
}

static void test_model_api(void **state)
{
    (void)state;
    assert_int_equal(chute_model_count(), 2);
    assert_string_equal(chute_model_name(CHUTE_MODEL_6DOF), "6dof");
    assert_string_equal(chute_model_name(CHUTE_MODEL_3DOF), "3dof");
    assert_null(chute_model_name(2));
    assert_null(chute_model_name(-1));
    int m = -1;
    assert_ok(chute_model_find("3dof", &m));
    assert_int_equal(m, CHUTE_MODEL_3DOF);
    assert_status(chute_model_find("2dof", &m), CHUTE_E_INVALID_ARG);

    chute_sim *s;
    assert_ok(chute_case_p_create(1, NULL, &s, NULL, 0));
    assert_ok(chute_sim_get_model(s, &m));
    assert_int_equal(m, CHUTE_MODEL_6DOF); /* the default */
    assert_status(chute_sim_set_model(s, 7), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "7");
    assert_ok(chute_sim_set_model(s, CHUTE_MODEL_3DOF));
    /* A clone (and so a Monte Carlo run's copy of its base) keeps the model. */
    chute_sim *c;
    assert_ok(chute_sim_clone(s, &c, NULL, 0));
    assert_ok(chute_sim_get_model(c, &m));
    assert_int_equal(m, CHUTE_MODEL_3DOF);
    chute_sim_destroy(c);
    /* chute_sim_step is the 6-DOF stepper: refused rather than silently 6-DOF. */
    assert_status(chute_sim_step(s, 0.01), CHUTE_E_STATE);
    assert_contains(chute_sim_last_error(s), "3dof");
    /* A stage sequence that cannot run is refused as in 6-DOF (no disreef for the reefing). */
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_LINE_STRETCH, CHUTE_TRIGGER_TIME, 1.0));
    assert_ok(chute_sim_set_reefing(s, 1, (const double[1]){0.3}, (const double[1]){1.0}));
    assert_status(chute_sim_run_to_landing(s, 0.01, 100.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "disreef");
    chute_sim_destroy(s);

    /* The time limit stops the run there, with the state at it. */
    s = case_p_3dof(NULL);
    assert_status(chute_sim_run_to_landing(s, 0.01, 10.0), CHUTE_E_TIME_LIMIT);
    double t;
    assert_ok(chute_sim_get_time(s, &t));
    assert_near(t, 10.0, 1e-12);
    assert_status(chute_sim_get_landing(s, NULL, NULL, NULL), CHUTE_E_STATE);
    chute_sim_destroy(s);

    /* The watchers: a progress callback that asks to stop, and the interrupt, cancel a run. */
    s = case_p_3dof(NULL);
    int calls = 0;
    assert_ok(chute_sim_set_progress(s, stop_at_third, &calls, 1.0));
    assert_status(chute_sim_run_to_landing(s, 0.01, 1000.0), CHUTE_E_CANCELLED);
    assert_int_equal(calls, 3);
    assert_ok(chute_sim_get_time(s, &t));
    assert_true(t >= 3.0 && t < 50.0); /* at the first step end past 3 s: the state where it stopped */
    assert_ok(chute_sim_set_progress(s, NULL, NULL, 1.0));
    chute_sim_interrupt(s);
    assert_ok(chute_case_p_set_initial_state(s));
    assert_status(chute_sim_run_to_landing(s, 0.01, 1000.0), CHUTE_E_CANCELLED);
    assert_ok(chute_sim_run_to_landing(s, 0.01, 1000.0)); /* the request is not sticky */
    chute_sim_destroy(s);

    /* Case S has no canopy: nothing to be a point mass with. */
    assert_ok(chute_case_s_create(0.0, &s, NULL, 0));
    assert_status(chute_sim_set_model(s, CHUTE_MODEL_3DOF), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "canopy");
    chute_sim_destroy(s);
}

/* ---------------------------------------------------------------- closed forms */

/*
 * A constant atmosphere: after 50 s the transient (time constant v_t / 2g ~ 1 s) is gone and
 * the landing speed is sqrt(2 m g / (rho (C_T S0 + C_D A))): to 1e-9 at tolerances 1e-6 of
 * the default ones, within the tolerance of one step (atol + rtol |v|, 3e-3 m/s) at the
 * default (the controller lets the step grow while the state sits at the equilibrium, until
 * the error estimate stops it).
 */
static void test_terminal_velocity_constant_air(void **state)
{
    (void)state;
    chute_sim *s = case_p_3dof(NULL);
    const chute_atmosphere *a0;
    assert_ok(chute_sim_get_atmosphere(s, &a0));
    chute_atmosphere *a;
    assert_ok(chute_atmosphere_clone(a0, &a, NULL, 0));
    assert_ok(chute_atmosphere_set_constant(a, 0.9, 260.0, 70000.0));
    chute_canopy *cp;
    chute_payload *pl;
    chute_network *nw;
    assert_ok(chute_case_p_canopy_create(1, &cp, NULL, 0));
    assert_ok(chute_case_p_payload_create(&pl, NULL, 0));
    assert_ok(chute_case_p_network_create(&nw, NULL, 0));
    chute_sim_destroy(s);
    assert_ok(chute_sim_create(cp, pl, nw, a, NULL, &s, NULL, 0));
    assert_ok(chute_case_p_set_initial_state(s));
    assert_ok(chute_sim_set_model(s, CHUTE_MODEL_3DOF));
    lumped L = lumped_of(s);
    double vt = sqrt(2.0 * L.m * G0 / (0.9 * (L.cda_c + L.cda_p)));
    for (int tight = 0; tight < 2; tight++) {
        chute_sim *c;
        assert_ok(chute_sim_clone(s, &c, NULL, 0));
        if (tight) assert_ok(chute_i_pm_set_tolerance(c, CH_PM_RTOL * 1e-6, CH_PM_ATOL * 1e-6));
        double t, p[3], v[3];
        land(c, &t, p, v);
        print_message("3-DOF constant air%s: |v| = %.9f m/s, closed form %.9f m/s\n", tight ? " (tight)" : "", -v[2],
                      vt);
        assert_near(-v[2], vt, tight ? 1e-9 * vt : CH_PM_ATOL + CH_PM_RTOL * vt);
        assert_near(p[0], 0.0, 1e-9);
        assert_near(p[1], 0.0, 1e-9);
        assert_near(p[2], 0.0, 1e-12); /* the landing is located at the ground */
        chute_sim_destroy(c);
    }
    chute_sim_destroy(s);
    chute_atmosphere_destroy(a);
    chute_canopy_destroy(cp);
    chute_payload_destroy(pl);
    chute_network_destroy(nw);
}

/*
 * The 1976 atmosphere: at every recorded row after the transient the speed is the terminal
 * speed at that altitude, the canopy's drag at the canopy's density and the payload's at the
 * payload's: sqrt(2 m g / (rho(z + h) C_T S0 + rho(z) C_D A)). The fall is not quite steady:
 * the air thickens at ~1/8500 per metre, so the body decelerates by v^2 / 17000 ~ 0.02 m/s^2
 * and its drag falls short of its weight by that, 0.2 %, half of it in speed: bound 0.25 %,
 * and the deficit must have that sign (the body is faster than the local terminal speed).
 */
static void test_terminal_velocity_at_altitude(void **state)
{
    (void)state;
    chute_sim *s = case_p_3dof(NULL);
    lumped L = lumped_of(s);
    const size_t cap = 200;
    size_t ncol = (size_t)chute_record_column_count();
    double *rows = malloc(cap * ncol * sizeof *rows);
    assert_non_null(rows);
    assert_ok(chute_sim_record_into(s, 1.0, rows, cap, ncol));
    double t, p[3], v[3];
    land(s, &t, p, v);
    size_t n;
    assert_ok(chute_sim_get_recorded_rows(s, &n));
    /* A row at the start, one a second, one at the landing. */
    assert_int_equal(n, (size_t)floor(t) + 2);
    assert_near(rows[(n - 1) * ncol + CHUTE_REC_PAYLOAD_Z], 0.0, 1e-12);
    assert_near(rows[(n - 1) * ncol + CHUTE_REC_TIME], t, 0.0);
    double worst = 0.0;
    for (size_t r = 10; r + 1 < n; r++) {
        const double *row = rows + r * ncol;
        assert_near(row[CHUTE_REC_TIME], (double)r, 1e-9);
        double z = row[CHUTE_REC_PAYLOAD_Z];
        double vt = sqrt(2.0 * L.m * G0 / (rho_at(s, z + L.h) * L.cda_c + rho_at(s, z) * L.cda_p));
        double rel = -row[CHUTE_REC_PAYLOAD_VZ] / vt - 1.0;
        assert_true(rel > 0.0);
        if (rel > worst) worst = rel;
        assert_near(row[CHUTE_REC_CANOPY_Z] - z, L.h, 1e-9);
    }
    print_message("3-DOF 1976 air: speed above the local terminal speed by at most %.3f %%\n", 100.0 * worst);
    assert_true(worst < 0.0025);
    free(rows);
    chute_sim_destroy(s);
}

/*
 * A steady 5 m/s east wind: once the horizontal lag has died out the body moves with the
 * wind. Its time constant is m_h / (rho C S V) = (1015 + 172 kg of lateral added mass) /
 * (0.5 1.1 kg/m^3 49 m^2 18 m/s) ~ 2.5 s, so at t = 40 s what is left of the lag is
 * W tau e^-16 ~ 1e-6 m: from then on the drift is W (t_land - 40 s) and the landing's
 * horizontal velocity is W, to 1e-5 m at tolerances 1e-6 of the default ones, within 1 cm
 * (the landing accuracy aimed at) at the default. Over the whole descent the drift lies
 * between W (t_land - 3 s) and W t_land (the lag costs W tau ~ 12 m).
 */
static void test_constant_wind_drift(void **state)
{
    (void)state;
    chute_wind *w;
    assert_ok(chute_wind_create(&w, NULL, 0));
    const double east[3] = {5.0, 0.0, 0.0};
    assert_ok(chute_wind_set_mean_constant(w, east));
    const size_t cap = 100;
    size_t ncol = (size_t)chute_record_column_count();
    double *rows = malloc(cap * ncol * sizeof *rows);
    assert_non_null(rows);
    for (int tight = 0; tight < 2; tight++) {
        chute_sim *s = case_p_3dof(w);
        if (tight) assert_ok(chute_i_pm_set_tolerance(s, CH_PM_RTOL * 1e-6, CH_PM_ATOL * 1e-6));
        assert_ok(chute_sim_record_into(s, 40.0, rows, cap, ncol));
        double t, p[3], v[3];
        land(s, &t, p, v);
        const double *r20 = rows + ncol;
        assert_near(r20[CHUTE_REC_TIME], 40.0, 1e-12);
        double settled = 5.0 * (t - 40.0);
        print_message("3-DOF constant wind%s: drift after 40 s %.6f m, W (t_land - 40) = %.6f m; total %.4f m in "
                      "%.4f s\n", tight ? " (tight)" : "", p[0] - r20[CHUTE_REC_PAYLOAD_X], settled, p[0], t);
        assert_near(p[0] - r20[CHUTE_REC_PAYLOAD_X], settled, tight ? 1e-5 : 0.01);
        assert_near(v[0], 5.0, tight ? 1e-7 : CH_PM_ATOL);
        assert_near(p[1], 0.0, 1e-9);
        assert_true(p[0] > 5.0 * (t - 3.0) && p[0] < 5.0 * t);
        chute_sim_destroy(s);
    }
    free(rows);
    chute_wind_destroy(w);
}

/* ---------------------------------------------------------------- the integrator */

/*
 * The adaptive step is set by accuracy: in case P's gusts (3-D and 2-D, 12 draws each) the
 * landing at the default tolerances is within 1 cm of the run at tolerances 10^6 times
 * tighter (the converged solution; measured at most 1.3 mm over 100 draws,
 * docs/performance.md), with a small fraction of the 6-DOF model's ~5300 steps.
 */
/* Case P's 3-DOF landing in the drawn wind w, released as case P (v NULL) or level from 1000 m
 * at velocity v, against the run at tolerances 10^-6 times tighter: the horizontal distance,
 * the landing times (t[0] at the default tolerances) and the default run's steps. */
static double from_converged(const chute_wind *w, const double *v, double t[2], uint64_t *steps)
{
    double p[2][3], vel[3];
    for (int k = 0; k < 2; k++) {
        chute_sim *s = case_p_3dof(w);
        if (v) assert_ok(chute_sim_set_level_release(s, (const double[3]){0, 0, 1000}, v));
        if (k) assert_ok(chute_i_pm_set_tolerance(s, CH_PM_RTOL * 1e-6, CH_PM_ATOL * 1e-6));
        land(s, &t[k], p[k], vel);
        if (!k) assert_ok(chute_sim_get_counter(s, CHUTE_COUNTER_STEPS, steps));
        chute_sim_destroy(s);
    }
    return hypot(p[0][0] - p[1][0], p[0][1] - p[1][1]);
}

static void test_converged(void **state)
{
    (void)state;
    double worst = 0.0;
    for (int mode = 0; mode < 2; mode++) {
        chute_wind *w;
        assert_ok(chute_case_p_wind_create(mode ? CHUTE_GUST_2D : CHUTE_GUST_3D, 8.0, &w, NULL, 0));
        for (uint64_t seed = 1; seed <= 12; seed++) {
            assert_ok(chute_wind_draw(w, seed, 0));
            double t[2];
            uint64_t steps = 0;
            double d = from_converged(w, NULL, t, &steps);
            print_message("%s gust, seed %llu: %llu steps, landing %.3g m from the converged one, time %.2g s\n",
                          mode ? "2-D" : "3-D", (unsigned long long)seed, (unsigned long long)steps, d, t[0] - t[1]);
            assert_true(steps < 500);
            assert_near(t[0], t[1], 1e-3);
            if (d > worst) worst = d;
        }
        chute_wind_destroy(w);
    }
    print_message("worst landing distance from the converged one: %.3g m\n", worst);
    assert_true(worst < 0.01);
}

/*
 * A level throw (50 m/s east, the aircraft's speed) from case P's 1000 m, where the payload
 * sits on a gust-zone boundary with v_z = 0: the landing stays within 1 cm of the converged
 * one. (Event positions were once located to the step tolerance, 1 mm, and a body thrown
 * level stays that close to the boundary for 14 ms, 0.7 m of its track in the wrong zone's
 * wind: such throws landed up to 10 cm off.)
 */
static void test_converged_thrown(void **state)
{
    (void)state;
    double worst = 0.0;
    chute_wind *w;
    assert_ok(chute_case_p_wind_create(CHUTE_GUST_3D, 8.0, &w, NULL, 0));
    for (uint64_t seed = 1; seed <= 8; seed++) {
        assert_ok(chute_wind_draw(w, seed, 0));
        double t[2];
        uint64_t steps = 0;
        double d = from_converged(w, (const double[3]){50, 0, 0}, t, &steps);
        print_message("thrown, 3-D gust, seed %llu: landing %.3g m from the converged one\n", (unsigned long long)seed, d);
        if (d > worst) worst = d;
    }
    chute_wind_destroy(w);
    print_message("thrown: worst landing distance from the converged one: %.3g m\n", worst);
    assert_true(worst < 0.01);
}

static void test_gust_std_below_perfect_drift(void **state)
{
    (void)state;
    const size_t n = 4000;
    const double psi = 8.0;
    fixture f;
    assert_ok(chute_case_p_wind_create(CHUTE_GUST_2D, psi, &f.wind, NULL, 0));
    f.sim = case_p_3dof(f.wind);
    fixture_wrap(&f, n);
    assert_ok(chute_mc_set_threads(f.mc, 2));
    results *r = results_new(n);
    assert_ok(run_into(f.mc, r));
    double sx = 0.0, sxx = 0.0;
    for (size_t i = 0; i < n; i++) {
        assert_int_equal(r->st[i], CHUTE_SAMPLE_OK);
        sx += r->x[i];
        sxx += r->x[i] * r->x[i];
    }
    double mean = sx / (double)n, sd = sqrt((sxx - sx * mean) / (double)(n - 1));
    lumped L = lumped_of(f.sim);
    double sum = 0.0;
    for (int j = 0; j < 20; j++) {
        double z = 1000.0 - 50.0 * (j + 0.5);
        double v = sqrt(2.0 * L.m * G0 / (rho_at(f.sim, z + L.h) * L.cda_c + rho_at(f.sim, z) * L.cda_p));
        sum += (50.0 / v) * (50.0 / v);
    }
    double pd = psi / sqrt(12.0) * sqrt(sum);
    print_message("3-DOF 2-D gust psi 8: std(x) = %.3f m, perfect drift %.3f m (ratio %.4f), mean %.3f m\n", sd, pd,
                  sd / pd, mean);
    assert_true(sd < pd);
    assert_true(sd > 0.88 * pd);
    results_free(r);
    fixture_free(&f);
}

/* ---------------------------------------------------------------- against the 6-DOF model */

/*
 * Case P T1 (a stable canopy, hanging straight under the gusts) in 3-D gusts, psi = 8:
 * landings of the two models sample by sample. The 6-DOF system swings a little and its
 * canopy sits ~lines' length above the payload, as the point mass's canopy drag point does;
 * measured differences are about 1 m (docs/validation.md): bound 3 m per sample and 1.5 m
 * rms over 16 samples.
 */
static void test_against_6dof(void **state)
{
    (void)state;
    const size_t n = 16;
    fixture f[2];
    results *r[2];
    for (int k = 0; k < 2; k++) {
        fixture_make(&f[k], 1, CHUTE_GUST_3D, 8.0, n);
        /* the base sim was copied by chute_mc_create: set the model on a new run's base */
        if (k) {
            chute_mc_destroy(f[k].mc);
            assert_ok(chute_sim_set_model(f[k].sim, CHUTE_MODEL_3DOF));
            fixture_wrap(&f[k], n);
        }
        assert_ok(chute_mc_set_threads(f[k].mc, 2));
        r[k] = results_new(n);
        assert_ok(run_into(f[k].mc, r[k]));
    }
    double worst = 0.0, ss = 0.0;
    for (size_t i = 0; i < n; i++) {
        assert_int_equal(r[0]->st[i], CHUTE_SAMPLE_OK);
        assert_int_equal(r[1]->st[i], CHUTE_SAMPLE_OK);
        double d = hypot(r[1]->x[i] - r[0]->x[i], r[1]->y[i] - r[0]->y[i]);
        ss += d * d;
        if (d > worst) worst = d;
        assert_near(r[1]->t[i], r[0]->t[i], 0.5);
    }
    double rms = sqrt(ss / (double)n);
    print_message("3-DOF vs 6-DOF, T1, 3-D gust psi 8, %zu samples: rms %.3f m, max %.3f m\n", n, rms, worst);
    assert_true(worst < 3.0);
    assert_true(rms < 1.5);
    for (int k = 0; k < 2; k++) {
        results_free(r[k]);
        fixture_free(&f[k]);
    }
}

/* ---------------------------------------------------------------- stages (Eq. 3D.5) */

#include "inflation_fixture.h"

/* test_inflation's closed-form system, as one point mass. */
static chute_sim *closed_form_point_mass(void)
{
    chute_sim *s = closed_form_system();
    assert_ok(chute_sim_set_model(s, CHUTE_MODEL_3DOF));
    return s;
}

/*
 * The drag area follows the fill S = S0 t / t_f: the point mass of m_p + m_c decelerates as
 * 1/v = 1/v0 + rho C S0 t^2 / (4 (m_p + m_c) t_f) exactly (the 6-DOF system matches it to
 * 5e-5, its lines' stretch). Rows every 0.5 s up to t_f, where the time limit stops it:
 * the growth of 1/v within 1e-9 at tight tolerances, 1e-4 at the default (1e-4 m/s of v).
 */
static void test_stages_inflation_closed_form(void **state)
{
    (void)state;
    const double S0 = PI * D0 * D0 / 4.0;
    size_t ncol = (size_t)chute_record_column_count();
    double rows[8 * 32];
    assert_true(ncol <= 32);
    for (int tight = 0; tight < 2; tight++) {
        chute_sim *s = closed_form_point_mass();
        if (tight) assert_ok(chute_i_pm_set_tolerance(s, CH_PM_RTOL * 1e-6, CH_PM_ATOL * 1e-6));
        assert_ok(chute_sim_record_into(s, 0.5, rows, 8, 32));
        assert_status(chute_sim_run_to_landing(s, 0.01, TF), CHUTE_E_TIME_LIMIT);
        size_t n;
        assert_ok(chute_sim_get_recorded_rows(s, &n));
        assert_int_equal(n, 5); /* 0, 0.5, ..., 2 s */
        double worst = 0.0;
        for (size_t r = 1; r < n; r++) {
            const double *row = rows + 32 * r, t = row[CHUTE_REC_TIME];
            assert_near(t, 0.5 * (double)r, 1e-12);
            double v = hypot(row[CHUTE_REC_PAYLOAD_VX], row[CHUTE_REC_PAYLOAD_VZ]);
            double want = RHO * CD * S0 * t * t / (4.0 * (MP + MC) * TF), got = 1.0 / v - 1.0 / V0;
            if (fabs(got / want - 1.0) > worst) worst = fabs(got / want - 1.0);
            assert_near(row[CHUTE_REC_AREA_FRACTION], t / TF, 1e-12);
            assert_true(row[CHUTE_REC_STAGE] == 1.0);
        }
        print_message("3-DOF inflation S0 t/t_f%s: growth of 1/v against the closed form %.2e\n",
                      tight ? " (tight)" : "", worst);
        assert_true(worst < (tight ? 1e-9 : 1e-4));
        double t_full, f;
        assert_ok(chute_sim_get_full_inflation_time(s, &t_full, NULL));
        assert_near(t_full, TF, 1e-12);
        assert_ok(chute_sim_get_stage_state(s, NULL, &f));
        assert_true(f == 1.0);
        chute_sim_destroy(s);
    }
}

/*
 * Triggers located as in 6-DOF: a drogue (12 m^2) at release slows case P's payload from
 * 60 m/s; the deployment fires where its air speed has fallen to 45 m/s (a run stopped at
 * that instant by its time limit has 45 m/s to 1e-6), the line stretch 1 s later to 1e-9 s,
 * a disreef at 1234.5678 m to 1e-6 m; the full area at the end of the last fill.
 */
static void test_stage_triggers(void **state)
{
    (void)state;
    chute_sim *s = case_p_3dof(NULL);
    assert_ok(chute_sim_set_level_release(s, (const double[3]){0, 0, 1500}, (const double[3]){60, 0, 0}));
    assert_ok(chute_sim_set_drogue(s, 12.0, 0.0, (const double[3]){0, 0, 0.5}));
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_DROGUE, CHUTE_TRIGGER_TIME, 0.0));
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_DEPLOY, CHUTE_TRIGGER_SPEED, 45.0));
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_LINE_STRETCH, CHUTE_TRIGGER_AFTER_PREVIOUS, 1.0));
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_DISREEF, CHUTE_TRIGGER_ALTITUDE, 1234.5678));
    assert_ok(chute_sim_set_reefing(s, 1, (const double[1]){0.2}, (const double[1]){1.5}));
    assert_ok(chute_sim_set_inflation(s, CHUTE_FILL_TIME, 0.8, 2.0));
    chute_sim *c;
    assert_ok(chute_sim_clone(s, &c, NULL, 0));
    double t, p[3], v[3];
    land(s, &t, p, v);
    double tt[4], zz[4];
    for (size_t i = 0; i < 4; i++) assert_ok(chute_sim_get_stage_time(s, i, &tt[i], &zz[i]));
    print_message("3-DOF stages: drogue %.3f s, deploy %.6f s, line stretch %.6f s, disreef %.6f s at %.7f m; "
                  "lands at %.3f s, (%.2f, %.2f) m\n", tt[0], tt[1], tt[2], tt[3], zz[3], t, p[0], p[1]);
    assert_true(tt[0] == 0.0);
    assert_near(tt[2] - tt[1], 1.0, 1e-9);
    assert_near(zz[3], 1234.5678, 1e-6);
    double t_full, z_full;
    assert_ok(chute_sim_get_full_inflation_time(s, &t_full, &z_full));
    assert_near(t_full, tt[3] + 1.5, 1e-9);
    assert_true(z_full < zz[3]);
    /* The speed at the deployment instant. */
    assert_status(chute_sim_run_to_landing(c, 0.01, tt[1]), CHUTE_E_TIME_LIMIT);
    double vd[3];
    assert_ok(chute_sim_get_payload_state(c, NULL, NULL, vd, NULL));
    assert_near(sqrt(vd[0] * vd[0] + vd[1] * vd[1] + vd[2] * vd[2]), 45.0, 1e-6);
    chute_sim_destroy(c);
    chute_sim_destroy(s);
}

/*
 * Staged drops of case P from 1500 m in both models (line stretch at 1 s, Knacke fill over
 * 8 D0 / v, quadratic): until line stretch both fly the payload alone with the canopy's
 * mass, so the fill times agree; dropped straight down the two land at the same instant
 * (measured: the same to 1 ms; asserted 0.05 s). Thrown at 60 m/s the 6-DOF system carries
 * less far: after the opening its canopy swings behind the payload, and the drag of the
 * swinging canopy (|v| v averaged over the swing) exceeds the point mass's. Measured: 155 m
 * against 185 m (the point mass 19 % farther); asserted within 25 % of the 6-DOF throw, a
 * limit of the model docs/validation.md states.
 */
static void staged_drop(int model, double vx, double *t, double p[3], double *t_full)
{
    chute_sim *s;
    double v[3], dt_used;
    assert_ok(chute_case_p_create(1, NULL, &s, NULL, 0));
    assert_ok(chute_sim_set_level_release(s, (const double[3]){0, 0, 1500}, (const double[3]){vx, 0, 0}));
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_LINE_STRETCH, CHUTE_TRIGGER_TIME, 1.0));
    assert_ok(chute_sim_set_inflation(s, CHUTE_FILL_DISTANCE, 8.0, 2.0));
    assert_ok(chute_sim_set_model(s, model));
    int rc = chute_sim_run_to_landing_retry(s, CHUTE_STEP_AUTO, 1000.0, 3, &dt_used);
    if (rc) print_error("%s\n", chute_sim_last_error(s));
    assert_ok(rc);
    assert_ok(chute_sim_get_landing(s, t, p, v));
    assert_ok(chute_sim_get_full_inflation_time(s, t_full, NULL));
    chute_sim_destroy(s);
}

static void test_stages_against_6dof(void **state)
{
    (void)state;
    double t[2], p[2][3], tf[2];
    for (int m = 0; m < 2; m++) staged_drop(m, 0.0, &t[m], p[m], &tf[m]);
    print_message("staged drop straight down: 6-DOF lands at %.4f s, 3-DOF at %.4f s; full open %.4f / %.4f s\n",
                  t[0], t[1], tf[0], tf[1]);
    assert_near(t[1], t[0], 0.05);
    assert_near(tf[1], tf[0], 1e-4);
    for (int m = 0; m < 2; m++) staged_drop(m, 60.0, &t[m], p[m], &tf[m]);
    print_message("airdrop at 60 m/s: 6-DOF lands at %.3f s, %.2f m downrange; 3-DOF at %.3f s, %.2f m\n", t[0],
                  p[0][0], t[1], p[1][0]);
    assert_near(tf[1], tf[0], 1e-4);
    assert_near(t[1], t[0], 2.0);
    assert_near(p[1][0], p[0][0], 0.25 * p[0][0]);
    assert_near(p[1][1], 0.0, 1e-9);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_model_api),
        cmocka_unit_test(test_auto_step_is_the_default),
        cmocka_unit_test(test_terminal_velocity_constant_air),
        cmocka_unit_test(test_terminal_velocity_at_altitude),
        cmocka_unit_test(test_constant_wind_drift),
        cmocka_unit_test(test_updraft_galilean),
        cmocka_unit_test(test_converged),
        cmocka_unit_test(test_converged_thrown),
        cmocka_unit_test(test_gust_std_below_perfect_drift),
        cmocka_unit_test(test_against_6dof),
        cmocka_unit_test(test_stages_inflation_closed_form),
        cmocka_unit_test(test_stage_triggers),
        cmocka_unit_test(test_stages_against_6dof),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
