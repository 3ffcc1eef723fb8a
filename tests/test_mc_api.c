/*
 * Tests of the Monte Carlo handle's API (include/chute/mc.h): names and runtime counts,
 * defaults and bounds from the settings registry, getters, result columns (capacity,
 * stride, unbound columns), sample ranges, per-status counts, the uncertain inputs and the
 * failure classes of samples. The threaded behaviour (reproducibility, thread contract,
 * cancellation, wind hook) is tests/test_mc.c, which also runs under ThreadSanitizer.
 */
#define _POSIX_C_SOURCE 200809L
#define CHUTE_EXPERIMENTAL
#include <pthread.h>
#include <stdatomic.h>
#include <stdint.h>
#include <unistd.h>

#include "mc_fixture.h"

#define NINPUTS 17 /* inputs the tests know of (12 in 1.0, + the wind direction offset and speed factor of 1.1, + the drag area scale, the turbulence factor and the vertical wind of 1.3) */

static double param_default(int param)
{
    double v = NAN;
    assert_ok(chute_param_get_info(param, &v, NULL, NULL, NULL));
    return v;
}

static double param_max(int param)
{
    double v = NAN;
    assert_ok(chute_param_get_info(param, NULL, NULL, &v, NULL));
    return v;
}

/* ------------------------------------------------------------------------------------ */
/* Names, defaults                                                                        */

static void test_names_round_trip(void **state)
{
    (void)state;
    static const char *const cols[] = {"x_m", "y_m", "t_land_s", "impact_speed_m_s", "max_alpha_deg",
                                       /* 1.1 (issue 10) */
                                       "step_s", "t_drogue_s", "t_deploy_s", "t_line_stretch_s", "t_full_open_s",
                                       "max_riser_tension_N",
                                       /* 1.3 (issue 20) */
                                       "max_g_load", "t_max_g_load_s", "max_dynamic_pressure_Pa",
                                       "max_riser_tension_error_N",
                                       /* 1.3: terrain */
                                       "land_z_m", "land_slope_deg",
                                       /* 1.3: geodesy */
                                       "land_lat_deg", "land_lon_deg"};
    assert_int_equal(chute_mc_column_count(), 19);
    for (int c = 0; c < chute_mc_column_count(); c++) {
        assert_string_equal(chute_mc_column_name(c), cols[c]);
        int back = -1;
        assert_ok(chute_mc_column_find(cols[c], &back));
        assert_int_equal(back, c);
    }
    int k = 77;
    assert_null(chute_mc_column_name(-1));
    assert_null(chute_mc_column_name(chute_mc_column_count()));
    assert_status(chute_mc_column_find("x", &k), CHUTE_E_INVALID_ARG);
    assert_status(chute_mc_column_find(NULL, &k), CHUTE_E_INVALID_ARG);
    assert_status(chute_mc_column_find("x_m", NULL), CHUTE_E_INVALID_ARG);
    assert_int_equal(k, 77);   /* a failed find writes nothing */

    static const char *const sts[] = {"ok", "diverged", "solver_failed", "time_limit", "not_run", "invalid_input",
                                      "callback_failed", "off_terrain"};
    assert_int_equal(chute_sample_status_count(), 8);
    assert_int_equal(CHUTE_SAMPLE_OFF_TERRAIN, 7);
    assert_int_equal(CHUTE_SAMPLE_CALLBACK_FAILED, 6);
    for (int s = 0; s < chute_sample_status_count(); s++) {
        assert_string_equal(chute_sample_status_name(s), sts[s]);
        int back = -1;
        assert_ok(chute_sample_status_find(sts[s], &back));
        assert_int_equal(back, s);
    }
    assert_null(chute_sample_status_name(99));
    assert_null(chute_sample_status_name(-1));
    assert_status(chute_sample_status_find("unknown", &k), CHUTE_E_INVALID_ARG);

    assert_int_equal(chute_mc_input_count(), NINPUTS);
    assert_string_equal(chute_mc_input_name(CHUTE_INPUT_PAYLOAD_MASS), "payload_mass_kg");
    assert_string_equal(chute_mc_input_name(CHUTE_INPUT_CT_SCALE), "ct_scale");
    assert_string_equal(chute_mc_input_name(CHUTE_INPUT_TILT_Y_DEG), "tilt_y_deg");
    assert_string_equal(chute_mc_input_name(CHUTE_INPUT_WIND_SCALE), "wind_scale");
    assert_string_equal(chute_mc_input_name(CHUTE_INPUT_DRAG_AREA_SCALE), "drag_area_scale");
    assert_null(chute_mc_input_name(chute_mc_input_count()));
    assert_null(chute_mc_input_name(-1));
    for (int i = 0; i < chute_mc_input_count(); i++) {
        const char *name = chute_mc_input_name(i);
        assert_non_null(name);
        int back = -1;
        assert_ok(chute_mc_input_find(name, &back));
        assert_int_equal(back, i);
    }
    assert_status(chute_mc_input_find("mass", &k), CHUTE_E_INVALID_ARG);
}

/* Defaults are the registry's (lib/base/params.c), the getters report the settings. */
static void test_defaults_and_getters(void **state)
{
    (void)state;
    fixture f;
    fixture_make(&f, 1, CHUTE_GUST_2D, 8.0, 10);
    assert_int_equal(mc_samples(f.mc), 10);
    assert_true(mc_step(f.mc) == DT_TEST);
    uint64_t seed = 0;
    assert_ok(chute_mc_get_seed(f.mc, &seed));
    assert_int_equal(seed, 20240611);

    chute_mc *fresh = NULL;
    assert_ok(chute_mc_create(f.sim, NULL, &fresh, NULL, 0));
    assert_true(mc_step(fresh) == param_default(CHUTE_PARAM_SIM_STEP));
    assert_true(mc_step(fresh) == 0.01);
    assert_true(mc_time_limit(fresh) == param_default(CHUTE_PARAM_SIM_TIME_LIMIT));
    assert_true(mc_time_limit(fresh) == 3600.0);
    assert_int_equal(mc_samples(fresh), (size_t)param_default(CHUTE_PARAM_MC_SAMPLES));
    assert_int_equal(mc_samples(fresh), 1000);
    assert_ok(chute_mc_get_seed(fresh, &seed));
    assert_int_equal(seed, (uint64_t)param_default(CHUTE_PARAM_MC_SEED));
    int threads = -1, eff = -1;
    assert_ok(chute_mc_get_threads(fresh, &threads));
    assert_int_equal(threads, (int)param_default(CHUTE_PARAM_MC_THREADS));
    assert_int_equal(threads, 0);
    /* 0 = the online processors, which a run starts */
    assert_ok(chute_mc_get_effective_threads(fresh, &eff));
    long online = sysconf(_SC_NPROCESSORS_ONLN);
    assert_int_equal(eff, online < 1 ? 1 : online);
    assert_ok(chute_mc_set_threads(fresh, 3));
    assert_ok(chute_mc_get_threads(fresh, &threads));
    assert_ok(chute_mc_get_effective_threads(fresh, &eff));
    assert_int_equal(threads, 3);
    assert_int_equal(eff, 3);

    /* The bounds are the registry's: its maximum is accepted, one more is not. */
    const int max_threads = (int)param_max(CHUTE_PARAM_MC_THREADS);
    assert_ok(chute_mc_set_threads(fresh, max_threads));
    assert_status(chute_mc_set_threads(fresh, max_threads + 1), CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(fresh), "threads");
    assert_ok(chute_mc_get_threads(fresh, &threads));
    assert_int_equal(threads, max_threads);
    const size_t max_samples = (size_t)param_max(CHUTE_PARAM_MC_SAMPLES);
    assert_ok(chute_mc_set_samples(fresh, max_samples));
    assert_status(chute_mc_set_samples(fresh, max_samples + 1), CHUTE_E_INVALID_ARG);
    assert_status(chute_mc_set_step(fresh, param_max(CHUTE_PARAM_SIM_STEP) * 2.0), CHUTE_E_INVALID_ARG);
    assert_status(chute_mc_set_progress(fresh, NULL, NULL, param_max(CHUTE_PARAM_MC_PROGRESS_INTERVAL) * 2.0),
                  CHUTE_E_INVALID_ARG);
    assert_ok(chute_mc_set_seed(fresh, UINT64_MAX));
    assert_ok(chute_mc_get_seed(fresh, &seed));
    assert_true(seed == UINT64_MAX);

    /* Getters: a status, NULL handle or output refused. */
    size_t n;
    double d;
    assert_status(chute_mc_get_samples(NULL, &n), CHUTE_E_INVALID_ARG);
    assert_status(chute_mc_get_samples(fresh, NULL), CHUTE_E_INVALID_ARG);
    assert_status(chute_mc_get_seed(fresh, NULL), CHUTE_E_INVALID_ARG);
    assert_status(chute_mc_get_threads(NULL, &threads), CHUTE_E_INVALID_ARG);
    assert_status(chute_mc_get_effective_threads(fresh, NULL), CHUTE_E_INVALID_ARG);
    assert_status(chute_mc_get_step(fresh, NULL), CHUTE_E_INVALID_ARG);
    assert_status(chute_mc_get_time_limit(NULL, &d), CHUTE_E_INVALID_ARG);
    assert_status(chute_mc_get_counts(NULL, &n, NULL, NULL), CHUTE_E_INVALID_ARG);
    assert_status(chute_mc_get_status_count(fresh, CHUTE_SAMPLE_OK, NULL), CHUTE_E_INVALID_ARG);
    assert_status(chute_mc_get_status_count(fresh, -1, &n), CHUTE_E_INVALID_ARG);
    assert_status(chute_mc_get_status_count(fresh, chute_sample_status_count(), &n), CHUTE_E_INVALID_ARG);
    /* Before any run every count is 0. */
    for (int s = 0; s < chute_sample_status_count(); s++) {
        assert_ok(chute_mc_get_status_count(fresh, s, &n));
        assert_int_equal(n, 0);
    }
    chute_mc_destroy(fresh);
    fixture_free(&f);
}

/* ------------------------------------------------------------------------------------ */
/* Arguments                                                                              */

static int no_progress(void *user, size_t done, size_t total)
{
    (void)user, (void)done, (void)total;
    return 0;
}

static void test_bad_arguments(void **state)
{
    (void)state;
    fixture f;
    fixture_make(&f, 1, CHUTE_GUST_2D, 8.0, 4);
    chute_mc *mc = f.mc;
    assert_status(chute_mc_set_samples(mc, 0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(mc), "samples");
    assert_int_equal(mc_samples(mc), 4);
    assert_status(chute_mc_set_input(mc, CHUTE_INPUT_CT_SCALE, CHUTE_DIST_NORMAL, NAN, 0.1), CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(mc), "ct_scale");
    assert_contains(chute_mc_last_error(mc), "nan");
    assert_status(chute_mc_set_input(mc, CHUTE_INPUT_RELEASE_X, CHUTE_DIST_UNIFORM, 0.0, INFINITY),
                  CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(mc), "release_x_m");
    assert_status(chute_mc_set_input(mc, CHUTE_INPUT_RELEASE_Y, CHUTE_DIST_NORMAL, 0.0, -1.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(mc), "standard deviation");
    assert_contains(chute_mc_last_error(mc), "-1");
    assert_status(chute_mc_set_input(mc, CHUTE_INPUT_TILT_X_DEG, CHUTE_DIST_UNIFORM, 5.0, 1.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(mc), "tilt_x_deg");
    assert_status(chute_mc_set_input(mc, chute_mc_input_count(), CHUTE_DIST_NORMAL, 0.0, 1.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(mc), "input");
    assert_status(chute_mc_set_input(mc, CHUTE_INPUT_WIND_SCALE, 7, 0.0, 1.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(mc), "distribution");
    assert_status(chute_mc_set_input(mc, CHUTE_INPUT_PAYLOAD_MASS, CHUTE_DIST_UNIFORM, -10.0, 0.0),
                  CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(mc), "payload_mass_kg");
    int dist;
    double a, b;
    assert_ok(chute_mc_get_input(mc, CHUTE_INPUT_TILT_X_DEG, &dist, &a, &b));
    assert_int_equal(dist, CHUTE_DIST_NONE);   /* failed calls change nothing */
    /* A const getter's failure is its status only: the handle's message stays. */
    assert_status(chute_mc_get_input(mc, -1, &dist, &a, &b), CHUTE_E_INVALID_ARG);
    assert_status(chute_mc_get_input(mc, chute_mc_input_count(), &dist, &a, &b), CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(mc), "payload_mass_kg");

    assert_status(chute_mc_set_step(mc, 0.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(mc), "dt");
    assert_status(chute_mc_set_step(mc, NAN), CHUTE_E_INVALID_ARG);
    assert_true(mc_step(mc) == DT_TEST);
    assert_status(chute_mc_set_time_limit(mc, -1.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(mc), "t_max");
    assert_status(chute_mc_set_threads(mc, -2), CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(mc), "-2");
    assert_status(chute_mc_set_progress(mc, no_progress, NULL, -0.5), CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(mc), "interval");

    double v[NINPUTS];
    assert_status(chute_mc_sample_inputs(mc, 0, NULL, NINPUTS, NULL), CHUTE_E_INVALID_ARG);
    assert_status(chute_mc_sample_inputs(NULL, 0, v, NINPUTS, NULL), CHUTE_E_INVALID_ARG);
    char err[128] = "";
    assert_status(chute_mc_sample_sim(mc, 0, NULL, err, sizeof err), CHUTE_E_INVALID_ARG);
    assert_contains(err, "out");
    double row[NCOL];
    assert_status(chute_mc_run_sample(mc, 0, NULL, NCOL, NULL, err, sizeof err), CHUTE_E_INVALID_ARG);
    assert_contains(err, "row");
    assert_status(chute_mc_run_sample(NULL, 0, row, NCOL, NULL, NULL, 0), CHUTE_E_INVALID_ARG);
    /* Samples use streams 2 i and 2 i + 1: an index from 2^63 on would wrap around. */
    chute_sim *sim = (chute_sim *)1;
    assert_status(chute_mc_sample_sim(mc, (size_t)1 << 63, &sim, err, sizeof err), CHUTE_E_INVALID_ARG);
    assert_null(sim);
    assert_contains(err, "2^63");

    chute_mc *none = (chute_mc *)1;
    assert_status(chute_mc_create(NULL, NULL, &none, err, sizeof err), CHUTE_E_INVALID_ARG);
    assert_null(none);
    assert_contains(err, "base");
    chute_mc_destroy(NULL);
    chute_mc_cancel(NULL);
    assert_status(chute_mc_run(NULL), CHUTE_E_INVALID_ARG);
    assert_status(chute_mc_set_wind_hook(NULL, NULL, NULL), CHUTE_E_INVALID_ARG);
    fixture_free(&f);
}

/* ------------------------------------------------------------------------------------ */
/* Result columns and ranges                                                              */

/* Binding: bad column, stride, capacity; a run larger than an array names its column and
 * writes nothing. */
static void test_bind_errors(void **state)
{
    (void)state;
    fixture f;
    fixture_make_short(&f, 8.0, 4);
    chute_mc *mc = f.mc;
    double buf[8];
    int32_t st[8];
    assert_status(chute_mc_bind_column(mc, -1, buf, 8, 1), CHUTE_E_INVALID_ARG);
    assert_status(chute_mc_bind_column(mc, chute_mc_column_count(), buf, 8, 1), CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(mc), "column");
    assert_status(chute_mc_bind_column(mc, CHUTE_MC_LAND_X, buf, 8, 0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(mc), "stride");
    assert_status(chute_mc_bind_column(mc, CHUTE_MC_LAND_X, buf, 0, 1), CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(mc), "capacity");
    assert_status(chute_mc_bind_column(mc, CHUTE_MC_LAND_Y, buf, SIZE_MAX / 4, 8), CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(mc), "y_m");
    assert_status(chute_mc_bind_status(mc, st, 8, 0), CHUTE_E_INVALID_ARG);
    assert_status(chute_mc_bind_status(mc, st, 0, 1), CHUTE_E_INVALID_ARG);
    assert_status(chute_mc_bind_column(NULL, 0, buf, 8, 1), CHUTE_E_INVALID_ARG);
    assert_status(chute_mc_bind_status(NULL, st, 8, 1), CHUTE_E_INVALID_ARG);

    /* 4 samples into an impact-speed array of 3: refused, naming the column. */
    for (int k = 0; k < 8; k++) buf[k] = -1.0, st[k] = -1;
    assert_ok(chute_mc_bind_column(mc, CHUTE_MC_LAND_X, buf + 4, 4, 1));
    assert_ok(chute_mc_bind_column(mc, CHUTE_MC_IMPACT_SPEED, buf, 3, 1));
    assert_ok(chute_mc_bind_status(mc, st, 4, 1));
    assert_status(chute_mc_run(mc), CHUTE_E_BUFFER);
    assert_contains(chute_mc_last_error(mc), "impact_speed_m_s");
    assert_contains(chute_mc_last_error(mc), "3");
    assert_contains(chute_mc_last_error(mc), "4");
    for (int k = 0; k < 8; k++) assert_true(buf[k] == -1.0 && st[k] == -1);
    /* ... and a status array of 3 */
    assert_ok(chute_mc_bind_column(mc, CHUTE_MC_IMPACT_SPEED, NULL, 0, 0));   /* unbind */
    assert_ok(chute_mc_bind_status(mc, st, 3, 1));
    assert_status(chute_mc_run(mc), CHUTE_E_BUFFER);
    assert_contains(chute_mc_last_error(mc), "status");
    for (int k = 0; k < 8; k++) assert_true(buf[k] == -1.0 && st[k] == -1);
    /* A range of 3 fits both. */
    assert_ok(chute_mc_run_range(mc, 1, 3));
    for (int k = 0; k < 3; k++) assert_int_equal(st[k], CHUTE_SAMPLE_OK);
    assert_true(st[3] == -1);
    assert_true(isfinite(buf[4]) && isfinite(buf[6]) && buf[7] == -1.0);
    assert_true(buf[0] == -1.0);   /* the unbound array stayed as it was */
    fixture_free(&f);
}

/*
 * Strided, partial binding: the columns of a caller's row-major table (5 doubles per
 * sample, 2 of them bound) and the status in an int32 table of stride 2. Unbound columns are
 * not stored and the gaps between the strided entries are not written; the bound entries
 * equal a full run's.
 */
static void test_strided_and_unbound_columns(void **state)
{
    (void)state;
    const size_t n = 5, stride = 5;
    fixture f;
    fixture_make_short(&f, 8.0, n);
    assert_ok(chute_mc_set_threads(f.mc, 2));
    results *full = results_new(n);
    assert_ok(run_into(f.mc, full));
    for (int c = 0; c < NCOL; c++) assert_ok(chute_mc_bind_column(f.mc, c, NULL, 0, 0));

    double table[5 * 5];
    int32_t sts[5 * 2];
    for (size_t k = 0; k < n * stride; k++) table[k] = 12345.0;
    for (size_t k = 0; k < n * 2; k++) sts[k] = 99;
    assert_ok(chute_mc_bind_column(f.mc, CHUTE_MC_LAND_Y, table + 1, n, stride));
    assert_ok(chute_mc_bind_column(f.mc, CHUTE_MC_MAX_ALPHA, table + 4, n, stride));
    assert_ok(chute_mc_bind_status(f.mc, sts, n, 2));
    assert_ok(chute_mc_run(f.mc));
    for (size_t i = 0; i < n; i++) {
        assert_true(same_bits(table[i * stride + 1], full->y[i]));
        assert_true(same_bits(table[i * stride + 4], full->a[i]));
        assert_true(table[i * stride + 0] == 12345.0 && table[i * stride + 2] == 12345.0 &&
                    table[i * stride + 3] == 12345.0);
        assert_int_equal(sts[2 * i], full->st[i]);
        assert_int_equal(sts[2 * i + 1], 99);
    }

    /* Nothing bound at all: the run still counts its samples. */
    assert_ok(chute_mc_bind_column(f.mc, CHUTE_MC_LAND_Y, NULL, 0, 0));
    assert_ok(chute_mc_bind_column(f.mc, CHUTE_MC_MAX_ALPHA, NULL, 0, 0));
    assert_ok(chute_mc_bind_status(f.mc, NULL, 0, 0));
    assert_ok(chute_mc_run(f.mc));
    size_t ok;
    assert_ok(chute_mc_get_counts(f.mc, NULL, &ok, NULL));
    assert_int_equal(ok, n);
    results_free(full);
    fixture_free(&f);
}

/* A range gives, at index k, the whole run's sample first + k, to the bit, whatever the
 * thread count; its counts are those of the range. */
static void test_run_range_matches_whole_run(void **state)
{
    (void)state;
    const size_t n = 10;
    fixture f;
    fixture_make_short(&f, 8.0, n);
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_RELEASE_X, CHUTE_DIST_NORMAL, 0.0, 30.0));
    assert_ok(chute_mc_set_threads(f.mc, 2));
    results *whole = results_new(n), *part = results_new(4);
    assert_ok(run_into(f.mc, whole));
    const size_t firsts[3] = {0, 3, 6};
    for (int k = 0; k < 3; k++) {
        assert_ok(chute_mc_set_threads(f.mc, 1 + k % 2));
        bind_results(f.mc, part);
        assert_ok(chute_mc_run_range(f.mc, firsts[k], 4));
        for (size_t j = 0; j < 4; j++) {
            double row[NCOL] = {whole->x[firsts[k] + j], whole->y[firsts[k] + j], whole->t[firsts[k] + j],
                                whole->v[firsts[k] + j], whole->a[firsts[k] + j]};
            assert_true(row_equal(part, j, row, whole->st[firsts[k] + j]));
        }
        size_t fin, ok;
        assert_ok(chute_mc_get_counts(f.mc, &fin, &ok, NULL));
        assert_int_equal(fin, 4);
        assert_int_equal(ok, 4);
    }
    /* Beyond the sample count is fine (samples are a pure function of the index): a later
     * range extends a run. */
    assert_ok(chute_mc_run_range(f.mc, 1000, 2));
    double row[NCOL];
    int32_t st;
    assert_ok(chute_mc_run_sample(f.mc, 1001, row, NCOL, &st, NULL, 0));
    assert_true(row_equal(part, 1, row, st));

    assert_status(chute_mc_run_range(f.mc, 0, 0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(f.mc), "count");
    assert_status(chute_mc_run_range(f.mc, ((size_t)1 << 63) - 1, 2), CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(f.mc), "2^63");
    results_free(whole), results_free(part);
    fixture_free(&f);
}

/*
 * A Monte Carlo run created from a simulation that has been run to the ground (or stepped)
 * starts its samples from the base's release, not from where the base is: every sample
 * used to start on the ground and "land" at once, 0 scatter, status ok. The samples of a run
 * made from the flown base are those of one made from a fresh base, to the bit.
 */
static void test_base_taken_at_its_release(void **state)
{
    (void)state;
    const size_t n = 4;
    fixture fresh;
    fixture_make_short(&fresh, 8.0, n);
    results *want = results_new(n), *got = results_new(n);
    assert_ok(run_into(fresh.mc, want));
    double sx = 0.0;
    for (size_t i = 0; i < n; i++) {
        assert_int_equal(want->st[i], CHUTE_SAMPLE_OK);
        assert_true(want->t[i] > 5.0); /* a real descent: about 8 s from 150 m */
        sx += fabs(want->x[i] - want->x[0]);
    }
    assert_true(sx > 0.0); /* gusts psi 8: the samples scatter */

    /* Run to the ground, then stepped from a state set again and stepped: both bases are
     * taken at their releases. */
    for (int how = 0; how < 3; how++) {
        fixture f;
        fixture_make_short(&f, 8.0, n);
        chute_mc_destroy(f.mc);
        f.mc = NULL;
        double t = 0.0, p0[3], q0[4], v0[3], w0[3], p1[3], q1[4], v1[3], w1[3];
        assert_ok(chute_sim_get_payload_state(f.sim, p0, q0, v0, w0));
        if (how == 0) {
            assert_ok(chute_sim_run_to_landing(f.sim, DT_TEST, 100.0));
        } else {
            for (int k = 0; k < 50; k++) assert_ok(chute_sim_step(f.sim, DT_TEST));
        }
        if (how == 2) {
            /* A state set after flying is the new release: here the original one again. */
            const double pos[3] = {0.0, 0.0, 150.0}, vel[3] = {0.0, 0.0, -19.2};
            assert_ok(chute_sim_set_level_release(f.sim, pos, vel));
            for (int k = 0; k < 10; k++) assert_ok(chute_sim_step(f.sim, DT_TEST));
        }
        assert_ok(chute_sim_get_time(f.sim, &t));
        assert_true(t > 0.05);
        fixture_wrap(&f, n);
        assert_ok(run_into(f.mc, got));
        assert_true(results_equal(want, got));
        /* The base itself is left where it was. */
        double t_after = 0.0;
        assert_ok(chute_sim_get_time(f.sim, &t_after));
        assert_true(same_bits(t, t_after));
        assert_ok(chute_sim_get_payload_state(f.sim, p1, q1, v1, w1));
        assert_true(p1[2] < p0[2] - 1.0);
        fixture_free(&f);
    }
    results_free(want), results_free(got);
    fixture_free(&fresh);
}

/* ------------------------------------------------------------------------------------ */
/* Per-sample outcomes and their counts                                                   */

/* The counts of every status agree with the status column and add up to the run. */
static void check_status_counts(const chute_mc *mc, const results *r, size_t n)
{
    size_t total = 0, fin, ok, failed;
    for (int s = 0; s < chute_sample_status_count(); s++) {
        size_t count, seen = 0;
        assert_ok(chute_mc_get_status_count(mc, s, &count));
        for (size_t i = 0; i < n; i++) seen += r->st[i] == s;
        assert_int_equal(count, seen);
        total += count;
    }
    assert_int_equal(total, n);
    assert_ok(chute_mc_get_counts(mc, &fin, &ok, &failed));
    size_t not_run;
    assert_ok(chute_mc_get_status_count(mc, CHUTE_SAMPLE_NOT_RUN, &not_run));
    assert_int_equal(fin, ok + failed);
    assert_int_equal(fin + not_run, n);
}

/*
 * Issue 7, item 9: a normal payload mass of mean 1000 kg and sd 2000 kg draws about a third
 * of the masses <= 0 (invalid_input, not run), and some positive ones too light or too
 * heavy for the step and the lines (diverged or solver_failed). Every status is counted, in the same classes as the
 * status column, and invalid_input counts as failed.
 */
static void test_status_counts_add_up(void **state)
{
    (void)state;
    const size_t n = 40;
    fixture f;
    fixture_make_short(&f, 8.0, n);
    assert_ok(chute_mc_set_threads(f.mc, 2));
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_PAYLOAD_MASS, CHUTE_DIST_NORMAL, 1000.0, 2000.0));
    results *r = results_new(n);
    assert_ok(run_into(f.mc, r));
    check_status_counts(f.mc, r, n);
    size_t invalid, ok, failed, expect_invalid = 0;
    double v[NINPUTS];
    for (size_t i = 0; i < n; i++) {
        assert_ok(chute_mc_sample_inputs(f.mc, i, v, NINPUTS, NULL));
        int bad = !(v[CHUTE_INPUT_PAYLOAD_MASS] > 0.0);
        expect_invalid += bad;
        assert_int_equal(r->st[i] == CHUTE_SAMPLE_INVALID_INPUT, bad);
    }
    assert_ok(chute_mc_get_status_count(f.mc, CHUTE_SAMPLE_INVALID_INPUT, &invalid));
    assert_ok(chute_mc_get_counts(f.mc, NULL, &ok, &failed));
    printf("  payload mass N(1000, 2000) kg, %zu samples: %zu ok, %zu failed, %zu of them invalid_input\n", n, ok,
           failed, invalid);
    assert_int_equal(invalid, expect_invalid);
    assert_true(invalid >= 1);   /* P(m <= 0) = 0.31; with this seed 20 of the 40 */
    assert_true(failed >= invalid);
    assert_true(ok >= 1);
    /* The run's message names the lowest failed sample. */
    size_t lowest = 0;
    while (r->st[lowest] == CHUTE_SAMPLE_OK) lowest++;
    char want[32];
    snprintf(want, sizeof want, "sample %zu:", lowest);
    assert_contains(chute_mc_last_error(f.mc), want);

    /* A time limit fails every sample with its own status, counted as well. */
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_PAYLOAD_MASS, CHUTE_DIST_NONE, 0.0, 0.0));
    assert_ok(chute_mc_set_time_limit(f.mc, 2.0));
    assert_ok(run_into(f.mc, r));
    check_status_counts(f.mc, r, n);
    size_t tl;
    assert_ok(chute_mc_get_status_count(f.mc, CHUTE_SAMPLE_TIME_LIMIT, &tl));
    assert_int_equal(tl, n);
    results_free(r);
    fixture_free(&f);
}

/*
 * A payload mass uniform on [10, 400) kg: at dt = 0.01 s the payloads lighter than about
 * 140 kg make the system blow up (the step is too large for the 1e6 N/m lines with so
 * light a payload: case P at 0.005 s goes down to about 60 kg), so about a third of the
 * samples diverge (or the confluence solver fails) while the others land.
 */
static void test_diverging_samples_are_counted(void **state)
{
    (void)state;
    const size_t n = 16;
    fixture f;
    fixture_make(&f, 1, CHUTE_GUST_2D, 8.0, n);
    assert_ok(chute_mc_set_threads(f.mc, 2));
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_PAYLOAD_MASS, CHUTE_DIST_UNIFORM, 10.0, 400.0));
    results *r = results_new(n);
    assert_ok(run_into(f.mc, r));
    size_t fin, ok, failed, n_fail = 0, n_ok = 0;
    assert_ok(chute_mc_get_counts(f.mc, &fin, &ok, &failed));
    for (size_t i = 0; i < n; i++) {
        if (r->st[i] == CHUTE_SAMPLE_OK) {
            n_ok++;
            assert_true(isfinite(r->x[i]) && isfinite(r->t[i]));
        } else {
            n_fail++;
            assert_true(r->st[i] == CHUTE_SAMPLE_DIVERGED || r->st[i] == CHUTE_SAMPLE_SOLVER_FAILED);
            assert_true(isnan(r->x[i]) && isnan(r->y[i]) && isnan(r->t[i]) && isnan(r->v[i]));
            /* run alone, the failed sample says why */
            double row[NCOL];
            int32_t st;
            char err[256] = "";
            assert_ok(chute_mc_run_sample(f.mc, i, row, NCOL, &st, err, sizeof err));
            assert_int_equal(st, r->st[i]);
            assert_contains(err, chute_sample_status_name(st));
        }
    }
    printf("  payload mass U[10, 400) kg: %zu of %zu samples failed\n", n_fail, n);
    assert_int_equal(fin, n);
    assert_int_equal(ok, n_ok);
    assert_int_equal(failed, n_fail);
    assert_true(n_fail >= 1);
    assert_true(n_ok >= 1);
    check_status_counts(f.mc, r, n);
    results_free(r);
    fixture_free(&f);
}

static void test_time_limit_status(void **state)
{
    (void)state;
    const size_t n = 3;
    fixture f;
    fixture_make(&f, 1, CHUTE_GUST_2D, 8.0, n);
    assert_ok(chute_mc_set_time_limit(f.mc, 2.0));
    results *r = results_new(n);
    assert_ok(run_into(f.mc, r));
    size_t fin, ok, failed;
    assert_ok(chute_mc_get_counts(f.mc, &fin, &ok, &failed));
    assert_int_equal(fin, n);
    assert_int_equal(ok, 0);
    assert_int_equal(failed, n);
    for (size_t i = 0; i < n; i++) {
        assert_int_equal(r->st[i], CHUTE_SAMPLE_TIME_LIMIT);
        assert_true(isnan(r->x[i]));
        assert_true(isfinite(r->a[i]));   /* the largest alpha seen is still reported */
    }
    results_free(r);
    fixture_free(&f);
}

/*
 * A failure that is no sample's own stops the whole run with its status: here a step so
 * small that a sample would need more steps than the simulation allows (sim.max_steps), which
 * every sample would hit. Nothing ran: every sample is not_run, the message says why.
 */
static void test_run_stopped_by_a_failure_of_its_own(void **state)
{
    (void)state;
    fixture f;
    fixture_make_short(&f, 8.0, 6);
    assert_ok(chute_mc_set_threads(f.mc, 2));
    assert_ok(chute_mc_set_step(f.mc, 1e-6));   /* 3600 s / 1e-6 s = 3.6e9 steps > 1e8 */
    results *r = results_new(6);
    int rc = run_into(f.mc, r);
    assert_status(rc, CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(f.mc), "could not be run");
    size_t fin, not_run;
    assert_ok(chute_mc_get_counts(f.mc, &fin, NULL, NULL));
    assert_ok(chute_mc_get_status_count(f.mc, CHUTE_SAMPLE_NOT_RUN, &not_run));
    assert_int_equal(fin, 0);
    assert_int_equal(not_run, 6);
    for (size_t i = 0; i < 6; i++) assert_int_equal(r->st[i], CHUTE_SAMPLE_NOT_RUN);
    double row[NCOL];
    int32_t st;
    char err[256] = "";
    assert_status(chute_mc_run_sample(f.mc, 0, row, NCOL, &st, err, sizeof err), CHUTE_E_INVALID_ARG);
    assert_int_equal(st, CHUTE_SAMPLE_NOT_RUN);
    assert_contains(err, "could not be run");
    /* and a usable step runs again */
    assert_ok(chute_mc_set_step(f.mc, DT_TEST));
    assert_ok(run_into(f.mc, r));
    results_free(r);
    fixture_free(&f);
}

/* A normal payload mass can be drawn <= 0: that sample is invalid_input, the others run.
 * The reason goes to the caller's buffer; the const handle is not written. */
static void test_invalid_drawn_input(void **state)
{
    (void)state;
    fixture f;
    fixture_make(&f, 1, CHUTE_GUST_2D, 8.0, 1);
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_PAYLOAD_MASS, CHUTE_DIST_NORMAL, 1000.0, 2000.0));
    /* find one sample with a negative mass */
    double v[NINPUTS];
    size_t bad = SIZE_MAX;
    for (size_t i = 0; i < 100 && bad == SIZE_MAX; i++) {
        assert_ok(chute_mc_sample_inputs(f.mc, i, v, NINPUTS, NULL));
        if (v[CHUTE_INPUT_PAYLOAD_MASS] <= 0.0) bad = i;
    }
    assert_true(bad != SIZE_MAX);
    assert_status(chute_mc_set_samples(f.mc, 0), CHUTE_E_INVALID_ARG);   /* leaves a message */
    char before[256];
    snprintf(before, sizeof before, "%s", chute_mc_last_error(f.mc));
    double x;
    int32_t st;
    char err[256] = "";
    assert_ok(chute_mc_run_sample(f.mc, bad, &x, 1, &st, err, sizeof err));
    assert_int_equal(st, CHUTE_SAMPLE_INVALID_INPUT);
    assert_true(isnan(x));
    assert_contains(err, "payload_mass_kg");
    chute_sim *sim = (chute_sim *)1;
    err[0] = '\0';
    assert_status(chute_mc_sample_sim(f.mc, bad, &sim, err, sizeof err), CHUTE_E_INVALID_ARG);
    assert_null(sim);
    assert_contains(err, "payload_mass_kg");
    assert_string_equal(chute_mc_last_error(f.mc), before);
    fixture_free(&f);
}

/* ------------------------------------------------------------------------------------ */
/* Uncertain inputs                                                                       */

/* chute_mc_sample_inputs writes min(capacity, count) values and reports the count. */
static void test_sample_inputs_capacity(void **state)
{
    (void)state;
    fixture f;
    fixture_make_short(&f, 8.0, 2);
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_CT_SCALE, CHUTE_DIST_UNIFORM, 0.9, 1.1));
    double all[NINPUTS], v[NINPUTS + 4];
    size_t count = 0;
    assert_ok(chute_mc_sample_inputs(f.mc, 1, all, NINPUTS, &count));
    assert_int_equal(count, chute_mc_input_count());
    /* fewer */
    for (int k = 0; k < NINPUTS + 4; k++) v[k] = -7.0;
    count = 0;
    assert_ok(chute_mc_sample_inputs(f.mc, 1, v, 3, &count));
    assert_int_equal(count, NINPUTS);
    assert_memory_equal(v, all, 3 * sizeof *v);
    for (int k = 3; k < NINPUTS + 4; k++) assert_true(v[k] == -7.0);
    /* more: only the count is written */
    assert_ok(chute_mc_sample_inputs(f.mc, 1, v, NINPUTS + 4, &count));
    assert_memory_equal(v, all, NINPUTS * sizeof *v);
    for (int k = NINPUTS; k < NINPUTS + 4; k++) assert_true(v[k] == -7.0);
    /* count only */
    count = 0;
    assert_ok(chute_mc_sample_inputs(f.mc, 1, NULL, 0, &count));
    assert_int_equal(count, NINPUTS);
    assert_true(all[CHUTE_INPUT_CT_SCALE] >= 0.9 && all[CHUTE_INPUT_CT_SCALE] < 1.1);

    /* run_sample's row: likewise the first min(capacity, columns) */
    enum { MAXC = 64 };
    const int nc = chute_mc_column_count();
    assert_true(nc + 2 <= MAXC);
    double row[MAXC], full[MAXC];
    int32_t st;
    assert_ok(chute_mc_run_sample(f.mc, 1, full, (size_t)nc, &st, NULL, 0));
    for (int k = 0; k < nc + 2; k++) row[k] = -7.0;
    assert_ok(chute_mc_run_sample(f.mc, 1, row, 2, NULL, NULL, 0));
    assert_memory_equal(row, full, 2 * sizeof *row);
    for (int k = 2; k < nc + 2; k++) assert_true(row[k] == -7.0);
    for (int k = 0; k < nc + 2; k++) row[k] = -7.0;
    assert_ok(chute_mc_run_sample(f.mc, 1, row, (size_t)nc + 2, NULL, NULL, 0));
    for (int k = 0; k < nc; k++) assert_true(row[k] == full[k] || (isnan(row[k]) && isnan(full[k])));
    assert_true(row[nc] == -7.0 && row[nc + 1] == -7.0);
    assert_ok(chute_mc_run_sample(f.mc, 1, NULL, 0, &st, NULL, 0));
    assert_int_equal(st, CHUTE_SAMPLE_OK);
    fixture_free(&f);
}

/* A base without canopy (case S, riser on a fixed anchor) and a calm run: canopy and wind
 * inputs are refused, the rest works. Case S starts on the ground, so it "lands" at t = 0. */
static void test_base_without_canopy(void **state)
{
    (void)state;
    chute_sim *sim = NULL;
    assert_ok(chute_case_s_create(0.0, &sim, NULL, 0));
    chute_mc *mc = NULL;
    assert_ok(chute_mc_create(sim, NULL, &mc, NULL, 0));
    assert_status(chute_mc_set_input(mc, CHUTE_INPUT_TILT_X_DEG, CHUTE_DIST_NORMAL, 0.0, 1.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(mc), "no canopy");
    assert_status(chute_mc_set_input(mc, CHUTE_INPUT_CN_SCALE, CHUTE_DIST_NORMAL, 1.0, 0.1), CHUTE_E_INVALID_ARG);
    assert_status(chute_mc_set_input(mc, CHUTE_INPUT_WIND_SCALE, CHUTE_DIST_NORMAL, 1.0, 0.1), CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(mc), "wind");
    assert_ok(chute_mc_set_input(mc, CHUTE_INPUT_RELEASE_X, CHUTE_DIST_UNIFORM, 1.0, 2.0));
    assert_ok(chute_mc_set_samples(mc, 3));
    double x[3];
    int32_t st[3];
    assert_ok(chute_mc_bind_column(mc, CHUTE_MC_LAND_X, x, 3, 1));
    assert_ok(chute_mc_bind_status(mc, st, 3, 1));
    assert_ok(chute_mc_run(mc));
    double v[NINPUTS];
    for (size_t i = 0; i < 3; i++) {
        assert_int_equal(st[i], CHUTE_SAMPLE_OK);
        assert_ok(chute_mc_sample_inputs(mc, i, v, NINPUTS, NULL));
        assert_near(x[i], v[CHUTE_INPUT_RELEASE_X], 1e-12);
    }
    chute_mc_destroy(mc);
    chute_sim_destroy(sim);
}

/* Uncertain inputs: the values used are reported, they change the landings as they should. */
static void test_inputs_apply(void **state)
{
    (void)state;
    const size_t n = 4;
    fixture f;
    fixture_make(&f, 1, CHUTE_GUST_2D, 8.0, n);
    assert_ok(chute_mc_set_threads(f.mc, 2));
    results *plain = results_new(n), *shifted = results_new(n);
    assert_ok(run_into(f.mc, plain));

    double v[NINPUTS];
    assert_ok(chute_mc_sample_inputs(f.mc, 0, v, NINPUTS, NULL));
    assert_true(v[CHUTE_INPUT_PAYLOAD_MASS] == 1000.0);
    assert_true(v[CHUTE_INPUT_CT_SCALE] == 1.0 && v[CHUTE_INPUT_CN_SCALE] == 1.0);
    assert_true(v[CHUTE_INPUT_WIND_SCALE] == 1.0);
    for (int k = CHUTE_INPUT_RELEASE_X; k <= CHUTE_INPUT_TILT_Y_DEG; k++) assert_true(v[k] == 0.0);

    /* The wind depends on altitude only, so a horizontal release offset moves the landing
     * point by exactly that offset (to round-off). */
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_RELEASE_X, CHUTE_DIST_UNIFORM, -100.0, 100.0));
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_RELEASE_Y, CHUTE_DIST_NORMAL, 0.0, 50.0));
    int dist;
    double a, b;
    assert_ok(chute_mc_get_input(f.mc, CHUTE_INPUT_RELEASE_X, &dist, &a, &b));
    assert_int_equal(dist, CHUTE_DIST_UNIFORM);
    assert_true(a == -100.0 && b == 100.0);
    assert_ok(run_into(f.mc, shifted));
    double off_x[4], off_y[4];
    for (size_t i = 0; i < n; i++) {
        assert_ok(chute_mc_sample_inputs(f.mc, i, v, NINPUTS, NULL));
        off_x[i] = v[CHUTE_INPUT_RELEASE_X];
        off_y[i] = v[CHUTE_INPUT_RELEASE_Y];
        assert_true(off_x[i] >= -100.0 && off_x[i] < 100.0 && off_x[i] != 0.0);
        assert_true(v[CHUTE_INPUT_PAYLOAD_MASS] == 1000.0);
        assert_int_equal(shifted->st[i], CHUTE_SAMPLE_OK);
        assert_near(shifted->x[i] - plain->x[i], off_x[i], 1e-6);
        assert_near(shifted->y[i] - plain->y[i], off_y[i], 1e-6);
        assert_true(same_bits(shifted->t[i], plain->t[i]) || fabs(shifted->t[i] - plain->t[i]) < 1e-9);
    }
    assert_true(off_x[0] != off_x[1]);

    /* Another input leaves the values drawn for these untouched (each input has its own
     * counters of the sample's stream). */
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_CT_SCALE, CHUTE_DIST_UNIFORM, 0.9, 1.1));
    for (size_t i = 0; i < n; i++) {
        assert_ok(chute_mc_sample_inputs(f.mc, i, v, NINPUTS, NULL));
        assert_true(v[CHUTE_INPUT_RELEASE_X] == off_x[i] && v[CHUTE_INPUT_RELEASE_Y] == off_y[i]);
        assert_true(v[CHUTE_INPUT_CT_SCALE] >= 0.9 && v[CHUTE_INPUT_CT_SCALE] < 1.1);
    }

    /* A heavier payload falls faster and lands earlier. */
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_CT_SCALE, CHUTE_DIST_NONE, 0.0, 0.0));
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_PAYLOAD_MASS, CHUTE_DIST_UNIFORM, 1500.0, 1500.0));
    assert_ok(run_into(f.mc, shifted));
    for (size_t i = 0; i < n; i++) {
        assert_int_equal(shifted->st[i], CHUTE_SAMPLE_OK);
        assert_true(shifted->t[i] < plain->t[i] - 5.0);
        assert_true(shifted->v[i] > plain->v[i]);
    }

    /* A drag area scaled by 1.2 is both coefficients scaled by 1.2: the same landings to the
     * bit; the larger canopy falls slower and lands later. */
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_PAYLOAD_MASS, CHUTE_DIST_NONE, 0.0, 0.0));
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_DRAG_AREA_SCALE, CHUTE_DIST_UNIFORM, 1.2, 1.2));
    results *by_area = results_new(n), *by_coef = results_new(n);
    assert_ok(run_into(f.mc, by_area));
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_DRAG_AREA_SCALE, CHUTE_DIST_NONE, 0.0, 0.0));
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_CT_SCALE, CHUTE_DIST_UNIFORM, 1.2, 1.2));
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_CN_SCALE, CHUTE_DIST_UNIFORM, 1.2, 1.2));
    assert_ok(run_into(f.mc, by_coef));
    for (size_t i = 0; i < n; i++) {
        assert_int_equal(by_area->st[i], CHUTE_SAMPLE_OK);
        assert_true(same_bits(by_area->x[i], by_coef->x[i]) && same_bits(by_area->t[i], by_coef->t[i]));
        assert_true(by_area->t[i] > plain->t[i] + 1.0);
    }
    results_free(by_area), results_free(by_coef);
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_CT_SCALE, CHUTE_DIST_NONE, 0.0, 0.0));
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_CN_SCALE, CHUTE_DIST_NONE, 0.0, 0.0));
    assert_status(chute_mc_set_input(f.mc, CHUTE_INPUT_DRAG_AREA_SCALE, CHUTE_DIST_UNIFORM, -1.0, 0.0),
                  CHUTE_E_INVALID_ARG);

    /* A tilt turns the canopy about its riser attach point: its attitude changes, the
     * riser attach point stays where it was. */
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_PAYLOAD_MASS, CHUTE_DIST_NONE, 0.0, 0.0));
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_RELEASE_X, CHUTE_DIST_NONE, 0.0, 0.0));
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_RELEASE_Y, CHUTE_DIST_NONE, 0.0, 0.0));
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_TILT_Y_DEG, CHUTE_DIST_UNIFORM, 10.0, 10.0));
    chute_sim *sim = NULL;
    assert_ok(chute_mc_sample_sim(f.mc, 0, &sim, NULL, 0));
    double pos[3], q[4], pos0[3], q0[4];
    assert_ok(chute_sim_get_canopy_state(sim, pos, q, NULL, NULL));
    assert_ok(chute_sim_get_canopy_state(f.sim, pos0, q0, NULL, NULL));
    /* rotation by 10 deg about +y: q = (cos 5 deg, 0, sin 5 deg, 0) from the identity */
    assert_near(q[0], cos(5.0 * DEG), 1e-12);
    assert_near(q[2], sin(5.0 * DEG), 1e-12);
    /* +y tilt puts the apex (+z_b), and with it the mass centre above the attach, toward +x */
    assert_near(pos[0], pos0[0] + 18.9 * sin(10.0 * DEG), 1e-9);
    assert_near(pos[2], pos0[2] - 18.9 * (1.0 - cos(10.0 * DEG)), 1e-9);
    chute_sim_destroy(sim);
    results_free(plain), results_free(shifted);
    fixture_free(&f);
}

/* ---------------------------------------------------------------- one run at a time */

/* A progress callback that holds the run at its first report until released: the second
 * call is then certain to overlap the first, whatever the scheduling. */
typedef struct held_run {
    chute_mc *mc;
    atomic_int entered, released;
    int rc;
} held_run;

static int hold_at_first_report(void *user, size_t done, size_t total)
{
    (void)done;
    (void)total;
    held_run *h = user;
    atomic_store(&h->entered, 1);
    for (int k = 0; k < 300000 && !atomic_load(&h->released); k++) { /* 30 s at most */
        struct timespec ts = {0, 100000};
        nanosleep(&ts, NULL);
    }
    return 0;
}

static void *held_run_thread(void *p)
{
    held_run *h = p;
    h->rc = chute_mc_run(h->mc);
    return NULL;
}

/*
 * chute_mc_run (or _run_range) on a handle whose run is in progress on another thread is
 * refused with CHUTE_E_STATE and changes nothing: the first run is whole (every sample, the
 * bits of a run alone) and the handle's message says why the second was refused while the
 * first lasts. Run under ThreadSanitizer by tools/test.sh: the refusal touches nothing but
 * the atomic flag.
 */
static void test_second_run_of_one_handle_is_refused(void **state)
{
    (void)state;
    const size_t n = 6;
    fixture f;
    fixture_make_short(&f, 8.0, n);
    assert_ok(chute_mc_set_threads(f.mc, 2));
    results *alone = results_new(n), *first = results_new(n), *second = results_new(n);
    assert_ok(run_into(f.mc, alone));

    held_run h = {.mc = f.mc, .rc = -1};
    atomic_init(&h.entered, 0);
    atomic_init(&h.released, 0);
    bind_results(f.mc, first);
    assert_ok(chute_mc_set_progress(f.mc, hold_at_first_report, &h, 0.0));
    pthread_t th;
    assert_int_equal(pthread_create(&th, NULL, held_run_thread, &h), 0);
    while (!atomic_load(&h.entered)) {
        struct timespec ts = {0, 100000};
        nanosleep(&ts, NULL);
    }
    assert_status(chute_mc_run(f.mc), CHUTE_E_STATE);
    assert_status(chute_mc_run_range(f.mc, 0, 2), CHUTE_E_STATE);
    assert_contains(chute_mc_last_error(f.mc), "in progress");
    atomic_store(&h.released, 1);
    assert_int_equal(pthread_join(th, NULL), 0);
    assert_ok(h.rc);
    assert_true(results_equal(first, alone));
    size_t fin, ok;
    assert_ok(chute_mc_get_counts(f.mc, &fin, &ok, NULL));
    assert_int_equal(fin, n);
    assert_int_equal(ok, n);
    assert_string_equal(chute_mc_last_error(f.mc), ""); /* the run's own message again */

    /* Once it returned, the handle runs again. */
    assert_ok(chute_mc_set_progress(f.mc, NULL, NULL, 0.0));
    assert_ok(run_into(f.mc, second));
    assert_true(results_equal(second, alone));
    results_free(alone), results_free(first), results_free(second);
    fixture_free(&f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_names_round_trip),
        cmocka_unit_test(test_defaults_and_getters),
        cmocka_unit_test(test_bad_arguments),
        cmocka_unit_test(test_bind_errors),
        cmocka_unit_test(test_strided_and_unbound_columns),
        cmocka_unit_test(test_run_range_matches_whole_run),
        cmocka_unit_test(test_base_taken_at_its_release),
        cmocka_unit_test(test_status_counts_add_up),
        cmocka_unit_test(test_diverging_samples_are_counted),
        cmocka_unit_test(test_time_limit_status),
        cmocka_unit_test(test_invalid_drawn_input),
        cmocka_unit_test(test_run_stopped_by_a_failure_of_its_own),
        cmocka_unit_test(test_sample_inputs_capacity),
        cmocka_unit_test(test_base_without_canopy),
        cmocka_unit_test(test_inputs_apply),
        cmocka_unit_test(test_second_run_of_one_handle_is_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
