/*
 * Physics unchanged to the bit (issue 7, "Done when"): a few landings of the code before
 * the API 1.0 pass, reproduced through the library API.
 *
 * The numbers below were written by the old command-line tool (`chute mc`, %.17g, which
 * round-trips doubles exactly) and are copied here as hexadecimal floating-point literals,
 * so the test reads nothing at run time:
 *   default  `chute mc` without a configuration: case P, canopy T1, 3-D gusts psi 8 m/s in
 *            50 m zones from 1100 m down, reference release (chute_case_p_create), seed 1,
 *            step 0.01 s, 1000 samples;
 *   quick    examples/quick.yaml run with --samples 60: case P, canopy T1, level release at
 *            150 m moving at case P's -19.2 m/s, 3-D gusts psi 8 m/s in 50 m zones from
 *            200 m down to the ground, seed 7, step 0.01 s.
 * Each pinned sample is compared with memcmp, so any change of a floating-point operation
 * on the way (model, integrator, landing search, random draws, Monte Carlo driver) fails
 * here and must be a deliberate decision that updates these numbers.
 */
#define CHUTE_EXPERIMENTAL
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"

#define NCOL 5

typedef struct pinned {
    size_t sample;
    double col[NCOL];   /* x_m, y_m, t_land_s, impact_speed_m_s, max_alpha_deg */
} pinned;

/* /tmp/golden/default/landings.csv of the old code, all "ok". */
static const pinned default_rows[] = {
    {0, {-0x1.e37ca7b00a6adp+4, 0x1.5f2867e618de1p-1, 0x1.aa3a578941ba1p+5, 0x1.269bf5f7a6e53p+4,
         0x1.4de4085150ee7p+4}},   /* -30.217933356913523, 0.68585514720728835 */
    {1, {0x1.9d91f27470467p+4, -0x1.cc8bcde511a65p+3, 0x1.a9db157bbe50cp+5, 0x1.2480922d64089p+4,
         0x1.7de8640ac4c75p+3}},   /* 25.848131613577063, -14.392065951729089 */
    {17, {-0x1.9bc3c6728a5e0p+1, 0x1.f96401d4521ebp+3, 0x1.a9f062fbc85bap+5, 0x1.24ab591339626p+4,
          0x1.39bd5b9c44d6ep+4}},  /* -3.2169120845107813, 15.793457903565431 */
    {999, {-0x1.896a55cea08b0p+3, 0x1.b3da6574bc5cap+4, 0x1.aa2ffede94fb3p+5, 0x1.25d21cb0ff802p+4,
           0x1.f7f5296be84f9p+3}}, /* -12.294230369156452, 27.240819412230657 */
};

/* /tmp/golden/quick/landings.csv of the old code, all "ok". */
static const pinned quick_rows[] = {
    {0, {-0x1.a72dc98746cb4p+1, -0x1.b07bab1bb53d8p+2, 0x1.0402be4a22dc5p+3, 0x1.2464c536a625bp+4,
         0x1.9408c86a2b41ep+3}},   /* -3.3060848150758719, -6.757548119600834 */
    {1, {0x1.a2eeaa8d34609p-3, 0x1.8371f0c1dd285p-2, 0x1.0443f2ce8a655p+3, 0x1.2a42186e5e85fp+4,
         0x1.4cdfd6fdbee81p+4}},   /* 0.20455678218290554, 0.37836433585406609 */
    {17, {0x1.1ebdead18f53fp+3, -0x1.76b9bb2e2e290p+0, 0x1.038b399822898p+3, 0x1.25694814426f2p+4,
          0x1.f3411bdbf837ep+2}},  /* 8.9606832592932033, -1.4637715327973275 */
    {59, {-0x1.5e3e08fcf2633p+2, -0x1.3da83981e99dbp+1, 0x1.0380bd3b25f8ap+3, 0x1.26b5a5a77b524p+4,
          0x1.95a5ca6778d0ep+3}},  /* -5.472536322611222, -2.4816963085497554 */
};

#define NROWS(a) (sizeof(a) / sizeof((a)[0]))

static void expect_row(const char *name, const pinned *p, const double got[NCOL], int32_t status)
{
    static const char *const cols[NCOL] = {"x_m", "y_m", "t_land_s", "impact_speed_m_s", "max_alpha_deg"};
    assert_int_equal(status, CHUTE_SAMPLE_OK);
    for (int c = 0; c < NCOL; c++) {
        if (memcmp(&got[c], &p->col[c], sizeof(double)) != 0) {
            print_error("%s sample %zu %s = %.17g (%a), pinned %.17g (%a)\n", name, p->sample, cols[c], got[c],
                        got[c], p->col[c], p->col[c]);
            fail();
        }
    }
}

/*
 * Every pinned sample three ways: run alone (chute_mc_run_sample), as a one-sample range
 * of a run (chute_mc_run_range, 2 threads requested), and, when full is given, from a run of
 * samples 0 .. full - 1 into bound columns.
 */
static void check_pinned(const char *name, chute_mc *mc, const pinned *rows, size_t nrows, size_t full)
{
    assert_ok(chute_mc_set_threads(mc, 2));
    for (size_t k = 0; k < nrows; k++) {
        double row[NCOL];
        int32_t st = -1;
        char err[256] = "";
        int rc = chute_mc_run_sample(mc, rows[k].sample, row, NCOL, &st, err, sizeof err);
        if (rc != CHUTE_OK) print_error("%s sample %zu: %s\n", name, rows[k].sample, err);
        assert_ok(rc);
        expect_row(name, &rows[k], row, st);

        double one[NCOL];
        int32_t one_st = -1;
        for (int c = 0; c < NCOL; c++) assert_ok(chute_mc_bind_column(mc, c, &one[c], 1, 1));
        assert_ok(chute_mc_bind_status(mc, &one_st, 1, 1));
        assert_ok(chute_mc_run_range(mc, rows[k].sample, 1));
        expect_row(name, &rows[k], one, one_st);
    }
    if (full == 0) return;
    double *cols = malloc(NCOL * full * sizeof *cols);
    int32_t *st = malloc(full * sizeof *st);
    assert_true(cols && st);
    for (int c = 0; c < NCOL; c++) assert_ok(chute_mc_bind_column(mc, c, cols + c, full, NCOL)); /* row-major */
    assert_ok(chute_mc_bind_status(mc, st, full, 1));
    assert_ok(chute_mc_set_samples(mc, full));
    assert_ok(chute_mc_run(mc));
    size_t ok;
    assert_ok(chute_mc_get_counts(mc, NULL, &ok, NULL));
    assert_int_equal(ok, full);
    for (size_t k = 0; k < nrows; k++) expect_row(name, &rows[k], cols + NCOL * rows[k].sample, st[rows[k].sample]);
    free(cols);
    free(st);
}

static void test_default_case(void **state)
{
    (void)state;
    chute_wind *wind = NULL;
    chute_sim *sim = NULL;
    chute_mc *mc = NULL;
    assert_ok(chute_case_p_wind_create(CHUTE_GUST_3D, 8.0, &wind, NULL, 0));
    assert_ok(chute_case_p_create(1, wind, &sim, NULL, 0));
    assert_ok(chute_mc_create(sim, wind, &mc, NULL, 0));
    /* the defaults of the old tool: seed 1, step 0.01 s (also the library's defaults) */
    assert_ok(chute_mc_set_seed(mc, 1));
    assert_ok(chute_mc_set_step(mc, 0.01));
    assert_ok(chute_mc_set_time_limit(mc, 3600.0));
    check_pinned("default", mc, default_rows, NROWS(default_rows), 0);
    chute_mc_destroy(mc);
    chute_sim_destroy(sim);
    chute_wind_destroy(wind);
}

static void test_quick_example(void **state)
{
    (void)state;
    /* examples/quick.yaml as the old lib/config/build.c built it: the case P components, the
     * U.S. 1976 atmosphere, a calm mean wind, the level release of the payload at the
     * release point (confluence where the tightest bridle is just unstretched, canopy above
     * with the riser unstretched), now chute_sim_set_level_release. */
    chute_wind *wind = NULL;
    chute_sim *sim = NULL;
    chute_mc *mc = NULL;
    assert_ok(chute_wind_create(&wind, NULL, 0));
    assert_ok(chute_wind_set_gust(wind, CHUTE_GUST_3D, 8.0, 50.0, 200.0, 0.0));
    assert_ok(chute_case_p_create(1, NULL, &sim, NULL, 0));
    const double pos[3] = {0.0, 0.0, 150.0}, vel[3] = {0.0, 0.0, -19.2};
    assert_ok(chute_sim_set_level_release(sim, pos, vel));
    assert_ok(chute_mc_create(sim, wind, &mc, NULL, 0));
    assert_ok(chute_mc_set_seed(mc, 7));
    assert_ok(chute_mc_set_step(mc, 0.01));
    assert_ok(chute_mc_set_time_limit(mc, 3600.0));
    check_pinned("quick", mc, quick_rows, NROWS(quick_rows), 60);
    chute_mc_destroy(mc);
    chute_sim_destroy(sim);
    chute_wind_destroy(wind);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_default_case),
        cmocka_unit_test(test_quick_example),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
