/*
 * chute_sim_linear_modes on the light pure-drag canopy of tests/data/light-drag-canopy.yaml
 * (docs/validation.md, "A light pure-drag canopy"), loaded through libchute_config as the
 * tool loads it: its settled nominal descent has a canopy mode near 189 rad/s that grows at
 * about 0.073 /s (the Jacobian's eigenvalues computed independently with numpy by
 * tools/linear_modes on the branch that found it), the growth of a tilt integrated at the
 * file's 0.000625 s step is the eigenvalue's, and with the centre of pressure at the mass
 * centre (cp_offset_m: 0) nothing grows (the mechanism the validation page gives).
 * Built only with the config component.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "chute/config.h"
#include "test_util.h"

#define LIGHT CHUTE_SOURCE_DIR "/tests/data/light-drag-canopy.yaml"

static chute_sim *settled(const char *cp_offset)
{
    chute_config *cfg = NULL;
    char err[512] = "";
    assert_ok(chute_config_load(LIGHT, &cfg, err, sizeof err));
    if (cp_offset) assert_ok(chute_config_set(cfg, "canopy.cp_offset_m", cp_offset));
    chute_sim *nominal = NULL, *s = NULL;
    assert_ok(chute_config_get_sim(cfg, &nominal)); /* the mean wind only */
    assert_ok(chute_sim_clone(nominal, &s, err, sizeof err));
    chute_config_destroy(cfg);
    /* 30 s at the auto step (0.01 s, cut into stable sub-steps while the lines snatch): RK4
     * damps the fast mode there, the descent settles (as the tool's check settles it). */
    assert_status(chute_sim_run_to_landing_retry(s, CHUTE_STEP_AUTO, 30.0, 3, NULL), CHUTE_E_TIME_LIMIT);
    return s;
}

static void test_light_canopy_grows(void **state)
{
    (void)state;
    chute_sim *s = settled(NULL);
    double re[32], im[32], growth = NAN;
    size_t n = 0;
    assert_ok(chute_sim_linear_modes(s, 32, re, im, &n, &growth));
    print_message("light canopy: fastest mode %+.5f /s at %.2f rad/s\n", re[0], im[0]);
    /* 0.073 /s at 189 rad/s in the independent computation: 5 % in the growth (the settled
     * state is taken after 30 s here and 40 s there, 50 m apart in altitude), 1 % in the
     * frequency. */
    assert_true(growth == re[0]);
    assert_near(re[0], 0.073, 0.05 * 0.073);
    assert_near(fabs(im[0]), 189.0, 0.01 * 189.0);
    assert_true(re[0] > CHUTE_MODES_GROWTH_WARNING_PER_S);

    /* A tilt of 1e-4 rad integrated at the file's 0.000625 s: the canopy's angular rate grows
     * from the window 25-30 s to 35-40 s by exp(growth x 10 s), to 20 %: earlier, the slower
     * modes the tilt excites (the pendulum's, decaying at 0.02 /s) still hold part of the
     * windows' maxima (the growth per 2.5 s rises from 0.04 /s in the first windows to
     * 0.068 /s here), and the descent moves 200 m lower meanwhile. */
    const double ax[3] = {0.0, 1.0, 0.0};
    assert_ok(chute_sim_tilt_canopy(s, ax, 1e-4));
    const double h = 0.000625;
    double w1 = 0.0, w2 = 0.0;
    for (long k = 1; k * h <= 40.0 + 1e-9; k++) {
        assert_ok(chute_sim_step(s, h));
        double p[3], q[4], v[3], w[3];
        assert_ok(chute_sim_get_canopy_state(s, p, q, v, w));
        double t = k * h, wn = hypot(w[0], w[1]);
        if (t > 25.0 && t <= 30.0 && wn > w1) w1 = wn;
        if (t > 35.0 && t <= 40.0 && wn > w2) w2 = wn;
    }
    double measured = log(w2 / w1) / 10.0;
    print_message("light canopy: a tilt's growth at 0.000625 s %+.4f /s\n", measured);
    assert_near(measured, re[0], 0.2 * re[0]);
    chute_sim_destroy(s);
}

static void test_light_canopy_without_cp_offset(void **state)
{
    (void)state;
    chute_sim *s = settled("0");
    double re[32], im[32];
    size_t n = 0;
    assert_ok(chute_sim_linear_modes(s, 32, re, im, &n, NULL));
    print_message("light canopy, cp_offset_m 0: largest real part %+.3e /s (%+.2f i)\n", re[0], im[0]);
    /* Nothing grows beyond the neutral directions' round-off. */
    assert_true(re[0] < 1e-4);
    chute_sim_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_light_canopy_grows),
        cmocka_unit_test(test_light_canopy_without_cp_offset),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
