/*
 * Canopy inflation (issue 10): the drag-area schedule from line stretch (fill time or fill
 * distance, shape exponent), reefing stages, and the settings' validation.
 *
 * The closed form: a payload of mass m without drag or gravity, in air of constant density,
 * pulling a drag-only canopy whose area grows as S = S0 t / t_f from line stretch at v0,
 * decelerates as m dv/dt = -rho C S0 t v^2 / (2 t_f), so
 *     1/v = 1/v0 + rho C S0 t^2 / (4 m t_f).
 * The 6-DOF system differs from that point mass by
 *   - the canopy's own mass m_c, decelerated with the payload: m becomes m + m_c, a
 *     relative change m_c / m of the growth of 1/v (1e-3 here);
 *   - the lines' elasticity: while the load T grows the lines stretch, so the canopy, where
 *     the drag acts, is slower than the payload by de/dt = (dT/dt) / k_eff and its drag
 *     smaller by 2 (dT/dt) / (k_eff v). Here dT/dt <= rho C S0 v0^2 / (2 t_f) = 3.5e4 N/s,
 *     k_eff = 6.5e7 N/m (the riser in series with the two taut bridles of 1e8 N/m) and
 *     v >= 21 m/s: at most 5e-5 of the drag, and of the growth of 1/v;
 *   - the line mode the growing load excites: it starts from zero load (S = 0 at line
 *     stretch), so its velocity amplitude is of the same (dT/dt) / k_eff order.
 * So against the formula with m + m_c the growth of 1/v must agree within 5e-5 (asserted),
 * and against the formula with the payload's m alone it is m_c / (m + m_c) low.
 * (There is no stand-alone 3-DOF mode in the library to compare to round-off.)
 */
#define CHUTE_EXPERIMENTAL
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

#include "inflation_fixture.h"

static void test_closed_form_point_mass_limit(void **state)
{
    (void)state;
    chute_sim *s = closed_form_system();
    double dt;
    assert_ok(chute_sim_get_auto_step(s, &dt));
    const double S0 = 3.14159265358979323846 * D0 * D0 / 4.0;
    double worst_sys = 0.0, worst_payload = 0.0, t = 0.0;
    for (int k = 1; k <= 4; k++) {
        double t_check = 0.5 * k;
        while (t < t_check - 1e-12) {
            double h = t_check - t < dt ? t_check - t : dt;
            assert_ok(chute_sim_step(s, h));
            assert_ok(chute_sim_get_time(s, &t));
        }
        double v[3];
        assert_ok(chute_sim_get_payload_state(s, NULL, NULL, v, NULL));
        double got = 1.0 / sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) - 1.0 / V0;
        double want_sys = RHO * CD * S0 * t * t / (4.0 * (MP + MC) * TF);
        double want_payload = RHO * CD * S0 * t * t / (4.0 * MP * TF);
        double e_sys = fabs(got / want_sys - 1.0), e_pl = fabs(got / want_payload - 1.0);
        if (e_sys > worst_sys) worst_sys = e_sys;
        if (e_pl > worst_payload) worst_payload = e_pl;
    }
    printf("  inflation S0 t/t_f from %g m/s, dt %.3g s: growth of 1/v against m + m_c %.2e, against m %.2e "
           "(m_c/m = %.0e)\n",
           V0, dt, worst_sys, worst_payload, MC / MP);
    assert_true(worst_sys < 5e-5);
    assert_near(worst_payload, MC / (MP + MC), 5e-5);
    double f;
    assert_ok(chute_sim_get_stage_state(s, NULL, &f));
    assert_true(f == 1.0); /* t = t_f */
    chute_sim_destroy(s);
}

static chute_sim *airdrop(void)
{
    chute_sim *s;
    assert_ok(chute_case_p_create(1, NULL, &s, NULL, 0));
    assert_ok(chute_sim_set_level_release(s, (const double[3]){0, 0, 1500}, (const double[3]){60, 0, 0}));
    return s;
}

/* Knacke's fill distance: t_f = n D0 / v at line stretch. */
static void test_fill_distance(void **state)
{
    (void)state;
    chute_sim *s = airdrop();
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_LINE_STRETCH, CHUTE_TRIGGER_TIME, 0.0));
    assert_ok(chute_sim_set_inflation(s, CHUTE_FILL_DISTANCE, 8.0, 2.0));
    assert_ok(chute_sim_update(s));
    double t_full = -1.0;
    /* known at line stretch, reached later */
    assert_status(chute_sim_get_full_inflation_time(s, &t_full, NULL), CHUTE_E_STATE);
    for (int i = 0; i < 300; i++) assert_ok(chute_sim_step(s, 0.005));
    double z;
    assert_ok(chute_sim_get_full_inflation_time(s, &t_full, &z));
    assert_near(t_full, 8.0 * D0 / 60.0, 1e-12);
    assert_true(z < 1500.0);
    int kind;
    double value, n;
    assert_ok(chute_sim_get_inflation(s, &kind, &value, &n));
    assert_int_equal(kind, CHUTE_FILL_DISTANCE);
    assert_true(value == 8.0 && n == 2.0);
    chute_sim_destroy(s);
}

/* The schedule of a reefed canopy, S/S0 against time (line stretch at 1 s, first fill 0.6 s
 * quadratic to 0.1, disreefs at 3 s and 4.5 s filling over 0.5 s and 0.8 s). */
static double schedule(double t)
{
    if (t <= 1.0) return 0.0;
    if (t < 1.6) return 0.1 * ((t - 1.0) / 0.6) * ((t - 1.0) / 0.6);
    if (t <= 3.0) return 0.1;
    if (t < 3.5) return 0.1 + 0.3 * ((t - 3.0) / 0.5) * ((t - 3.0) / 0.5);
    if (t <= 4.5) return 0.4;
    if (t < 5.3) return 0.4 + 0.6 * ((t - 4.5) / 0.8) * ((t - 4.5) / 0.8);
    return 1.0;
}

static void test_reefing_schedule(void **state)
{
    (void)state;
    chute_sim *s = airdrop();
    assert_ok(chute_sim_set_inflation(s, CHUTE_FILL_TIME, 0.6, 2.0));
    assert_ok(chute_sim_set_reefing(s, 2, (const double[]){0.1, 0.4}, (const double[]){0.5, 0.8}));
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_LINE_STRETCH, CHUTE_TRIGGER_TIME, 1.0));
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_DISREEF, CHUTE_TRIGGER_AFTER_PREVIOUS, 2.0));
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_DISREEF, CHUTE_TRIGGER_AFTER_PREVIOUS, 1.5));
    const int nc = chute_record_column_count();
    enum { CAP = 9000 };
    double *rows = malloc((size_t)CAP * (size_t)nc * sizeof *rows);
    assert_non_null(rows);
    assert_ok(chute_sim_record_into(s, 0.01, rows, CAP, (size_t)nc));
    double dt;
    assert_ok(chute_sim_run_to_landing_retry(s, CHUTE_STEP_AUTO, 3600.0, 0, &dt));
    size_t n;
    assert_ok(chute_sim_get_recorded_rows(s, &n));
    assert_true(n > 600 && n <= CAP);
    double worst = 0.0;
    for (size_t r = 0; r < n; r++) {
        const double *row = rows + r * (size_t)nc;
        double e = fabs(row[CHUTE_REC_AREA_FRACTION] - schedule(row[CHUTE_REC_TIME]));
        if (e > worst) worst = e;
    }
    assert_true(worst < 1e-12);
    double t_full, t3;
    assert_ok(chute_sim_get_full_inflation_time(s, &t_full, NULL));
    assert_ok(chute_sim_get_stage_time(s, 2, &t3, NULL));
    assert_near(t3, 4.5, 1e-9);
    assert_near(t_full, 5.3, 1e-9);
    double peak_reefed;
    assert_ok(chute_sim_get_max_riser_tension(s, &peak_reefed, NULL));
    chute_sim_destroy(s);
    free(rows);

    /* Reefing is what it is for: the same canopy filled once over the same first 0.6 s
     * pulls far harder. */
    s = airdrop();
    assert_ok(chute_sim_set_inflation(s, CHUTE_FILL_TIME, 0.6, 2.0));
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_LINE_STRETCH, CHUTE_TRIGGER_TIME, 1.0));
    assert_ok(chute_sim_run_to_landing_retry(s, CHUTE_STEP_AUTO, 3600.0, 0, &dt));
    double peak_once;
    assert_ok(chute_sim_get_max_riser_tension(s, &peak_once, NULL));
    printf("  peak riser tension from 60 m/s: reefed 0.1, 0.4 %.0f N, unreefed %.0f N\n", peak_reefed, peak_once);
    assert_true(peak_once > 2.0 * peak_reefed);
    chute_sim_destroy(s);
}

static void test_bad_settings_refused(void **state)
{
    (void)state;
    chute_sim *s = airdrop();
    assert_ok(chute_sim_set_inflation(s, CHUTE_FILL_TIME, 1.0, 2.0));
    struct { int kind; double value, n; const char *needle; } bad[] = {
        {CHUTE_FILL_TIME, 0.0, 1.0, "fill_time_s must be > 0"},
        {CHUTE_FILL_TIME, -1.0, 1.0, "got -1"},
        {CHUTE_FILL_TIME, NAN, 1.0, "fill_time_s"},
        {CHUTE_FILL_DISTANCE, 0.0, 1.0, "fill_distance"},
        {CHUTE_FILL_TIME, 1.0, 0.0, "exponent"},
        {CHUTE_FILL_TIME, 1.0, INFINITY, "exponent"},
        {7, 1.0, 1.0, "fill_kind"},
    };
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        assert_status(chute_sim_set_inflation(s, bad[k].kind, bad[k].value, bad[k].n), CHUTE_E_INVALID_ARG);
        assert_contains(chute_sim_last_error(s), bad[k].needle);
    }
    int kind;
    double v, n;
    assert_ok(chute_sim_get_inflation(s, &kind, &v, &n)); /* kept */
    assert_true(kind == CHUTE_FILL_TIME && v == 1.0 && n == 2.0);

    const double f_bad[][2] = {{0.0, 0.5}, {1.5, 1.0}, {0.5, 0.2}, {NAN, 1.0}};
    const char *needle[] = {"fraction[0] must be in (0, 1], got 0", "fraction[0] must be in (0, 1], got 1.5",
                            "fraction[1] = 0.2 is below fraction[0]", "fraction[0]"};
    for (int k = 0; k < 4; k++) {
        assert_status(chute_sim_set_reefing(s, 2, f_bad[k], (const double[]){1, 1}), CHUTE_E_INVALID_ARG);
        assert_contains(chute_sim_last_error(s), needle[k]);
    }
    assert_status(chute_sim_set_reefing(s, 2, (const double[]){0.2, 0.5}, (const double[]){1, 0}), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "fill_time_s[1] must be > 0");
    assert_status(chute_sim_set_reefing(s, 9, (const double[9]){0}, (const double[9]){0}), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "at most 8");
    assert_ok(chute_sim_set_reefing(s, 1, (const double[]){0.25}, (const double[]){2.0}));
    size_t count;
    double fr[4], ft[4];
    assert_ok(chute_sim_get_reefing(s, 0, NULL, NULL, &count));
    assert_int_equal(count, 1);
    assert_status(chute_sim_get_reefing(s, 0, fr, ft, &count), CHUTE_E_BUFFER);
    assert_ok(chute_sim_get_reefing(s, 4, fr, ft, &count));
    assert_true(fr[0] == 0.25 && ft[0] == 2.0);

    assert_status(chute_sim_set_drogue(s, -1.0, 0.0, (const double[3]){0, 0, 0}), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "drogue cd_area_m2");
    assert_status(chute_sim_set_drogue(s, 1.0, -0.5, (const double[3]){0, 0, 0}), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "drogue fill_time_s");
    assert_status(chute_sim_set_drogue(s, 1.0, 0.5, (const double[3]){0, NAN, 0}), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "drogue attach_m");
    double area = 7.0, fill = 7.0, at[3];
    assert_ok(chute_sim_get_drogue(s, &area, &fill, at));
    assert_true(area == 0.0 && fill == 0.0); /* the default: no drogue, kept */
    chute_sim_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_closed_form_point_mass_limit),
        cmocka_unit_test(test_fill_distance),
        cmocka_unit_test(test_reefing_schedule),
        cmocka_unit_test(test_bad_settings_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
