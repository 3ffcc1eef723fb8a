/*
 * The perfect-drift estimate of `chute study` (cli/cmd/drift.c) reads the system it describes:
 * the canopy's own C_T(0) and reference area, not a fixed 0.83 (issue 7). The estimate is
 * proportional to sqrt(C_T(0) S0 + C_D A) exactly (every fall time t_j scales with it), so
 * changing the canopy's C_T or its diameter must change it by that factor.
 */
#include <math.h>
#include "drift.h"
#include "test_util.h"

/* Case P canopy T2 as the study builds it: C_T(0) = 0.83, D0 = 8.43 m, payload C_D A = 1.05 * 2 m^2. */
#define CT0 0.83
#define D0 8.43
#define CDA (1.05 * 2.0)
#define PI 3.14159265358979323846

static double area(double c_t0, double d0) { return c_t0 * PI * d0 * d0 / 4 + CDA; }

typedef struct fixture {
    chute_sim *sim;
    chute_wind *gusts;
} fixture;

static int setup(void **state)
{
    static fixture f;
    char err[256];
    assert_ok(chute_case_p_create(2, NULL, &f.sim, err, sizeof err));
    assert_ok(chute_case_p_wind_create(CHUTE_GUST_2D, 8.0, &f.gusts, err, sizeof err));
    *state = &f;
    return 0;
}

static int teardown(void **state)
{
    fixture *f = *state;
    chute_sim_destroy(f->sim);
    chute_wind_destroy(f->gusts);
    return 0;
}

/* Case P: 3.44 psi (docs/cli.md, rounded to 3 digits, hence the 0.005 tolerance). */
static void case_p_value(void **state)
{
    fixture *f = *state;
    double d = 0;
    assert_ok(drift_std_x(f->sim, f->gusts, 8.0, &d));
    assert_near(d / 8.0, 3.44, 0.005);
    /* Linear in psi (the zones' times do not depend on it). */
    double d4 = 0;
    assert_ok(drift_std_x(f->sim, f->gusts, 4.0, &d4));
    assert_near(d4, d / 2, 1e-12 * d);
}

/* Halving the canopy's C_T halves its share of the drag area: the estimate follows. */
static void follows_canopy_c_t(void **state)
{
    fixture *f = *state;
    double d1 = 0, d2 = 0;
    assert_ok(drift_std_x(f->sim, f->gusts, 8.0, &d1));
    assert_ok(chute_sim_set_canopy_coefficient_scales(f->sim, 0.5, 1.0));
    assert_ok(drift_std_x(f->sim, f->gusts, 8.0, &d2));
    assert_ok(chute_sim_set_canopy_coefficient_scales(f->sim, 1.0, 1.0));
    /* Round-off of ~20 terms of a sum of squares: 1e-12 relative is far above it. */
    assert_near(d2 / d1, sqrt(area(0.5 * CT0, D0) / area(CT0, D0)), 1e-12);
}

/* A larger canopy (the same table) has a larger S0 = pi D0^2 / 4. */
static void follows_canopy_diameter(void **state)
{
    fixture *f = *state;
    char err[256];
    chute_canopy *canopy = NULL;
    chute_payload *payload = NULL;
    chute_network *net = NULL;
    chute_atmosphere *atm = NULL;
    chute_sim *big = NULL;
    assert_ok(chute_case_p_canopy_create(2, &canopy, err, sizeof err));
    assert_ok(chute_canopy_set_diameter(canopy, 12.0));
    assert_ok(chute_case_p_payload_create(&payload, err, sizeof err));
    assert_ok(chute_case_p_network_create(&net, err, sizeof err));
    assert_ok(chute_atmosphere_create(&atm, err, sizeof err));
    assert_ok(chute_sim_create(canopy, payload, net, atm, NULL, &big, err, sizeof err));
    assert_ok(chute_case_p_set_initial_state(big));
    double d1 = 0, d2 = 0;
    assert_ok(drift_std_x(f->sim, f->gusts, 8.0, &d1));
    assert_ok(drift_std_x(big, f->gusts, 8.0, &d2));
    assert_near(d2 / d1, sqrt(area(CT0, 12.0) / area(CT0, D0)), 1e-12);
    chute_sim_destroy(big);
    chute_canopy_destroy(canopy);
    chute_payload_destroy(payload);
    chute_network_destroy(net);
    chute_atmosphere_destroy(atm);
}

/* Without a canopy (case S) there is no descent rate: a status, no number. */
static void needs_a_canopy(void **state)
{
    fixture *f = *state;
    char err[256];
    chute_sim *s = NULL;
    assert_ok(chute_case_s_create(0.0, &s, err, sizeof err));
    double d = -1;
    assert_status(drift_std_x(s, f->gusts, 8.0, &d), CHUTE_E_STATE);
    assert_true(d == -1);
    chute_sim_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(case_p_value),
        cmocka_unit_test(follows_canopy_c_t),
        cmocka_unit_test(follows_canopy_diameter),
        cmocka_unit_test(needs_a_canopy),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
