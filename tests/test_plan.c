/*
 * Tests of the planning API (include/chute/plan.h): the Wilson interval of P(in zone)
 * against its closed form, P(in zone) of point sets with a count known by construction (and
 * of a Monte Carlo run's landings against a count made here), the release window of a cloud
 * whose answer is known, the CARP in a steady wind against the closed-form upwind offset
 * W T, the convergence stop against the criterion evaluated here at every check, and the
 * streamed statistics against the in-memory ones to the bit.
 */
#define _POSIX_C_SOURCE 200809L
#define CHUTE_EXPERIMENTAL
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include "mc_fixture.h"
#include "chute/chute.h"

/* The two-sided 95 % normal quantile, Phi^-1(0.975), to double precision. */
#define Z975 1.959963984540054

/* Uniform in (0, 1]. */
static double uni(rng *r) { return ((double)(rng_next(r) >> 11) + 1.0) * 0x1.0p-53; }

/*
 * The Wilson score interval (docs/model.md, Eq. 40) written out here:
 *   (p + z^2/2n -+ z sqrt(p (1 - p)/n + z^2/4n^2)) / (1 + z^2/n).
 * The library finds z by Newton's method to ~1e-15, so the bounds agree to ~1e-13.
 */
static void test_wilson_closed_form(void **state)
{
    (void)state;
    static const size_t kn[][2] = {{0, 10}, {5, 10}, {95, 100}, {81, 263}, {1, 1}, {999, 1000}};
    for (size_t c = 0; c < sizeof kn / sizeof kn[0]; c++) {
        const size_t k = kn[c][0], n = kn[c][1];
        const double nn = (double)n, p = (double)k / nn, z = Z975;
        const double mid = (p + z * z / (2 * nn)) / (1 + z * z / nn);
        const double half = z * sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn)) / (1 + z * z / nn);
        chute_zone_p q;
        assert_ok(chute_zone_p_from_count(k, n, 0.95, &q));
        assert_int_equal(q.inside, k);
        assert_int_equal(q.n, n);
        assert_true(q.p == p);
        assert_near(q.lo, k == 0 ? 0.0 : mid - half, 1e-13);
        assert_near(q.hi, k == n ? 1.0 : mid + half, 1e-13);
    }
    chute_zone_p q;
    assert_ok(chute_zone_p_from_count(0, 0, 0.95, &q));
    assert_true(isnan(q.p) && isnan(q.lo) && isnan(q.hi));
    assert_status(chute_zone_p_from_count(3, 2, 0.95, &q), CHUTE_E_INVALID_ARG);
    assert_status(chute_zone_p_from_count(1, 2, 1.0, &q), CHUTE_E_INVALID_ARG);
}

/*
 * A 10 x 10 grid of points at the cell centres 0.5 .. 9.5 against a square zone [2, 6] x
 * [2, 6] (16 points inside) and a concave L [0, 3] x [0, 10] u [0, 10] x [0, 3] (3*10 + 3*7
 * = 51 inside); their union is counted here point by point. Shifted
 * by (1, 0), the square holds the points with x + 1 in (2, 6): x in 1.5 .. 4.5, again 16.
 */
static void test_zone_known_counts(void **state)
{
    (void)state;
    double x[100], y[100];
    for (int i = 0; i < 100; i++) x[i] = 0.5 + i % 10, y[i] = 0.5 + i / 10;
    const double sx[] = {2, 6, 6, 2}, sy[] = {2, 2, 6, 6};
    const double lx[] = {0, 10, 10, 3, 3, 0}, ly[] = {0, 0, 3, 3, 10, 10};
    const chute_zone z[2] = {{4, sx, sy}, {6, lx, ly}};
    chute_zone_p q;
    assert_ok(chute_zone_probability(z, 2, 0, 100, x, y, 0, 0, 0.95, &q));
    assert_int_equal(q.inside, 16);
    assert_int_equal(q.n, 100);
    assert_ok(chute_zone_probability(z, 2, 1, 100, x, y, 0, 0, 0.95, &q));
    assert_int_equal(q.inside, 51);
    size_t any = 0, counts[3] = {0, 0, 0};
    for (int i = 0; i < 100; i++) {
        const int in_s = x[i] > 2 && x[i] < 6 && y[i] > 2 && y[i] < 6;
        const int in_l = (x[i] < 3) || (y[i] < 3);
        any += (size_t)(in_s || in_l);
        assert_ok(chute_zone_count_point(z, 2, x[i], y[i], counts));
    }
    assert_ok(chute_zone_probability(z, 2, CHUTE_ZONE_ANY, 100, x, y, 0, 0, 0.95, &q));
    assert_int_equal(q.inside, any);
    assert_int_equal(counts[0], 16);
    assert_int_equal(counts[1], 51);
    assert_int_equal(counts[2], any);
    assert_ok(chute_zone_probability(z, 2, 0, 100, x, y, 1.0, 0.0, 0.95, &q));
    assert_int_equal(q.inside, 16);
    /* bad input: named by status, nothing written */
    q.inside = 777;
    assert_status(chute_zone_probability(z, 2, 2, 100, x, y, 0, 0, 0.95, &q), CHUTE_E_INVALID_ARG);
    x[3] = NAN;
    assert_status(chute_zone_probability(z, 2, 0, 100, x, y, 0, 0, 0.95, &q), CHUTE_E_INVALID_ARG);
    assert_int_equal(q.inside, 777);
}

/* P(in zone) of a Monte Carlo run's landings equals the count made here over the landed samples. */
static void test_mc_zone_probability(void **state)
{
    (void)state;
    fixture f;
    fixture_make_short(&f, 3.0, 40);
    double x[40], y[40];
    int32_t st[40];
    const chute_zone_p none = {0, 0, 0, 0, 0};
    chute_zone_p q = none;
    const double vx[] = {-1, 1, 1, -1}, vy[] = {-1, -1, 1, 1};
    const chute_zone z = {4, vx, vy};
    assert_status(chute_mc_zone_probability(f.mc, &z, 1, 0, 0.95, &q), CHUTE_E_STATE);
    assert_ok(chute_mc_bind_column(f.mc, CHUTE_MC_LAND_X, x, 40, 1));
    assert_ok(chute_mc_bind_column(f.mc, CHUTE_MC_LAND_Y, y, 40, 1));
    assert_ok(chute_mc_bind_status(f.mc, st, 40, 1));
    assert_ok(chute_mc_run(f.mc));
    /* a square about the median landing, so that some are in and some out */
    double cx = 0, cy = 0;
    size_t m = 0;
    for (int i = 0; i < 40; i++)
        if (st[i] == CHUTE_SAMPLE_OK) cx += x[i], cy += y[i], m++;
    cx /= (double)m, cy /= (double)m;
    const double h = 1.5;
    const double sx[] = {cx - h, cx + h, cx + h, cx - h}, sy[] = {cy - h, cy - h, cy + h, cy + h};
    const chute_zone s = {4, sx, sy};
    size_t k = 0;
    for (int i = 0; i < 40; i++)
        if (st[i] == CHUTE_SAMPLE_OK && fabs(x[i] - cx) < h && fabs(y[i] - cy) < h) k++;
    assert_ok(chute_mc_zone_probability(f.mc, &s, 1, 0, 0.95, &q));
    assert_int_equal(q.n, m);
    assert_int_equal(q.inside, k);
    fixture_free(&f);
}

/*
 * The window of a cloud of 50 points all at the origin, zone [-10.5, 10.5]^2, track east,
 * step 1 m, half length 40 m: P = 1 exactly for the offsets -10 .. 10 and 0 outside, so the
 * window is -10 .. 10 m, the best point the centre (on the plateau), not clipped. Half
 * length 8 m: the whole grid is inside: clipped.
 */
static void test_carp_window_known(void **state)
{
    (void)state;
    double x[50] = {0}, y[50] = {0};
    const double vx[] = {-10.5, 10.5, 10.5, -10.5}, vy[] = {-10.5, -10.5, 10.5, 10.5};
    const chute_zone z = {4, vx, vy};
    double u[2];
    assert_ok(chute_carp_track(90.0, u));
    assert_near(u[0], 1.0, 1e-15);
    assert_near(u[1], 0.0, 1e-15);
    size_t np = 0;
    assert_ok(chute_carp_grid_points(40.0, 1.0, &np));
    assert_int_equal(np, 81);
    double s[81];
    chute_zone_p p[81];
    chute_carp_window w = CHUTE_CARP_WINDOW_INIT;
    assert_status(chute_carp_window_compute(&z, 50, x, y, u, 40.0, 1.0, 0.8, 0.95, 80, s, p, &w), CHUTE_E_BUFFER);
    assert_ok(chute_carp_window_compute(&z, 50, x, y, u, 40.0, 1.0, 0.8, 0.95, 81, s, p, &w));
    assert_int_equal(w.npoints, 81);
    assert_true(w.have_window);
    assert_int_equal(w.best, 40);
    assert_true(s[w.lo] == -10.0 && s[w.hi] == 10.0);
    assert_false(w.clipped);
    for (size_t j = 0; j < 81; j++) assert_true(p[j].p == (fabs(s[j]) <= 10.0 ? 1.0 : 0.0));
    assert_ok(chute_carp_window_compute(&z, 50, x, y, u, 8.0, 1.0, 0.8, 0.95, 81, s, p, &w));
    assert_int_equal(w.npoints, 17);
    assert_true(w.clipped);
    assert_status(chute_carp_grid_points(0.5, 1.0, &np), CHUTE_E_INVALID_ARG);
}

/* A run of chute_carp_solve: one 3-DOF descent released at rel (the sim's altitude and velocity kept). */
static int descent_at(void *user, size_t k, const double rel[2], double mean[2])
{
    (void)k;
    chute_sim *sim = user;
    if (!sim) return -1;
    const double W[3] = {-6.0, 2.5, 0.0}, p[3] = {rel[0], rel[1], 300.0}, v[3] = {W[0], W[1], -15.0};
    double t, land[3], vel[3];
    if (chute_sim_set_level_release(sim, p, v) != CHUTE_OK || chute_sim_run_to_landing(sim, DT_TEST, 1000.0) != CHUTE_OK ||
        chute_sim_get_landing(sim, &t, land, vel) != CHUTE_OK)
        return -1;
    mean[0] = land[0], mean[1] = land[1];
    return 0;
}

/*
 * The CARP in a steady wind W: a point mass released moving with the air (horizontal
 * velocity W) has no horizontal relative velocity, so no horizontal force, and lands at
 * release + W T (T its fall time). The fixed point's step from any release is then the
 * closed-form CARP aim - W T, to rounding (1e-9 m over a few hundred metres of drift).
 */
static void test_carp_steady_wind(void **state)
{
    (void)state;
    chute_wind *wind = NULL;
    const double W[3] = {-6.0, 2.5, 0.0};
    assert_ok(chute_wind_create(&wind, NULL, 0));
    assert_ok(chute_wind_set_mean_constant(wind, W));
    chute_sim *sim = NULL;
    assert_ok(chute_case_p_create(1, wind, &sim, NULL, 0));
    assert_ok(chute_sim_set_model(sim, CHUTE_MODEL_3DOF));
    const double p0[3] = {120.0, -40.0, 300.0}, v0[3] = {W[0], W[1], -15.0};
    assert_ok(chute_sim_set_level_release(sim, p0, v0));
    assert_ok(chute_sim_run_to_landing(sim, DT_TEST, 1000.0));
    double T, land[3], vel[3];
    assert_ok(chute_sim_get_landing(sim, &T, land, vel));
    const double aim[2] = {500.0, 300.0}, mean[2] = {land[0], land[1]}, rel[2] = {p0[0], p0[1]};
    double carp[2];
    assert_ok(chute_carp_next_release(rel, mean, aim, carp));
    assert_near(carp[0], aim[0] - W[0] * T, 1e-9);
    assert_near(carp[1], aim[1] - W[1] * T, 1e-9);
    /* upwind: the CARP lies from the aim point against the wind */
    assert_true((carp[0] - aim[0]) * W[0] + (carp[1] - aim[1]) * W[1] < 0);
    assert_status(chute_carp_next_release(rel, mean, NULL, carp), CHUTE_E_INVALID_ARG);
    /* the whole solve, each run a descent released there: rigid, so run 2 is the check */
    size_t runs = 0;
    int conv = 0;
    double c2[2];
    assert_ok(chute_carp_solve(descent_at, sim, rel, aim, 1, 1e-6, 10, &runs, &conv, c2));
    assert_int_equal(runs, 2);
    assert_true(conv);
    assert_near(c2[0], aim[0] - W[0] * T, 1e-9);
    assert_near(c2[1], aim[1] - W[1] * T, 1e-9);
    assert_status(chute_carp_solve(descent_at, NULL, rel, aim, 1, 1e-6, 10, &runs, &conv, c2), CHUTE_E_CALLBACK);
    chute_sim_destroy(sim);
    chute_wind_destroy(wind);
}

/* se(mean_x) of the landed samples among the first n (s / sqrt(m)). */
static double se_mean_x(const double *x, const int32_t *st, size_t n)
{
    double s = 0, q = 0;
    size_t m = 0;
    for (size_t i = 0; i < n; i++)
        if (st[i] == CHUTE_SAMPLE_OK) s += x[i], m++;
    const double mu = s / (double)m;
    for (size_t i = 0; i < n; i++)
        if (st[i] == CHUTE_SAMPLE_OK) q += (x[i] - mu) * (x[i] - mu);
    return sqrt(q / (double)(m - 1)) / sqrt((double)m);
}

/*
 * The convergence stop: se(mean_x) < 1 m with the release x uncertain (sd 15 m), cap 2000.
 * Here the checks are replayed: blocks of 100, then a tenth of those run so far; the run
 * must stop at the first check whose se (computed here by the two-pass formula, agreeing
 * with the library's to ~1e-12 relative) is below 1 m, and its landings must be a fixed
 * run's of that N, to the bit.
 */
static void test_until_stops_where_criterion_says(void **state)
{
    (void)state;
    enum { CAP = 2000 };
    fixture f;
    fixture_make_short(&f, 2.0, CAP);
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_RELEASE_X, CHUTE_DIST_NORMAL, 0.0, 15.0));
    static double x[CAP], y[CAP], x2[CAP], y2[CAP];
    static int32_t st[CAP], st2[CAP];
    assert_ok(chute_mc_bind_column(f.mc, CHUTE_MC_LAND_X, x, CAP, 1));
    assert_ok(chute_mc_bind_column(f.mc, CHUTE_MC_LAND_Y, y, CAP, 1));
    assert_ok(chute_mc_bind_status(f.mc, st, CAP, 1));
    chute_until *u = NULL;
    assert_ok(chute_until_create(&u, NULL, 0));
    assert_ok(chute_until_parse(u, "se(mean_x) < 1 m"));
    int stat = -1, incl = -1;
    double target = 0;
    assert_ok(chute_until_get_criterion(u, &stat, &target, &incl));
    assert_int_equal(stat, CHUTE_UNTIL_MEAN_X);
    assert_true(target == 1.0 && incl == 0);
    assert_ok(chute_mc_run_until(f.mc, u));
    int met = 0;
    size_t n = 0, prev = 0, blocks = 0;
    double value, se, prev_se;
    assert_ok(chute_until_get_outcome(u, &met, &n, &value, &se));
    assert_ok(chute_until_get_previous(u, &prev, &prev_se, &blocks));
    assert_true(met);
    assert_true(n > 100 && n < CAP);
    /* replay the checks */
    size_t at = 0, block = 100, checks = 0, stop = 0;
    while (at < CAP) {
        at = CAP - at < block ? CAP : at + block;
        checks++;
        const double s = se_mean_x(x, st, at);
        if (s < 1.0) {
            stop = at;
            break;
        }
        block = at / 10 > 100 ? at / 10 : 100;
    }
    assert_int_equal(stop, n);
    assert_int_equal(blocks, checks);
    assert_near(se, se_mean_x(x, st, n), 1e-12 * se);
    assert_true(se_mean_x(x, st, prev) >= 1.0);
    size_t samples = 0;
    assert_ok(chute_mc_get_samples(f.mc, &samples));
    assert_int_equal(samples, n);
    /* the same N as a fixed run: the same bits */
    assert_ok(chute_mc_bind_column(f.mc, CHUTE_MC_LAND_X, x2, CAP, 1));
    assert_ok(chute_mc_bind_column(f.mc, CHUTE_MC_LAND_Y, y2, CAP, 1));
    assert_ok(chute_mc_bind_status(f.mc, st2, CAP, 1));
    assert_ok(chute_mc_run(f.mc));
    assert_memory_equal(x, x2, n * sizeof *x);
    assert_memory_equal(y, y2, n * sizeof *y);
    assert_memory_equal(st, st2, n * sizeof *st);
    chute_until_destroy(u);
    fixture_free(&f);
}

/* The criterion's setters and parser: validated, the message naming the parameter and value. */
static void test_until_settings(void **state)
{
    (void)state;
    chute_until *u = NULL;
    assert_ok(chute_until_create(&u, NULL, 0));
    int stat = -1;
    double target = 0;
    assert_ok(chute_until_get_criterion(u, &stat, &target, NULL));
    assert_int_equal(stat, CHUTE_UNTIL_CEP);
    assert_true(target == 1.0);
    assert_status(chute_until_set_criterion(u, CHUTE_UNTIL_STD, -2.0, 0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_until_last_error(u), "target");
    assert_contains(chute_until_last_error(u), "-2");
    assert_status(chute_until_set_criterion(u, 42, 1.0, 0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_until_last_error(u), "42");
    assert_ok(chute_until_set_criterion(u, CHUTE_UNTIL_STD_Y, 0.25, 1));
    char d[64];
    assert_ok(chute_until_describe(u, d, sizeof d));
    assert_string_equal(d, "se(std_y) <= 0.25 m");
    assert_status(chute_until_parse(u, "se(median) < 1"), CHUTE_E_PARSE);
    assert_contains(chute_until_last_error(u), "unknown statistic 'median'");
    assert_status(chute_until_parse(u, "se(p_zone) < 0.1 m"), CHUTE_E_PARSE);
    assert_contains(chute_until_last_error(u), "has no unit");
    assert_ok(chute_until_parse(u, "se(p_zone[DZ north]) <= 0.01"));
    char zn[32];
    assert_ok(chute_until_get_zone_name(u, zn, sizeof zn));
    assert_string_equal(zn, "DZ north");
    assert_ok(chute_until_describe(u, d, sizeof d));
    assert_string_equal(d, "se(p_zone[DZ north]) <= 0.01");
    assert_status(chute_until_set_first_block(u, 0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_until_last_error(u), "first block");
    size_t fb = 0;
    assert_ok(chute_until_get_first_block(u, &fb));
    assert_int_equal(fb, 100);
    assert_status(chute_until_set_target_point(u, NAN, 0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_until_last_error(u), "x_m");
    for (int s = 0; s < chute_until_statistic_count(); s++) {
        int back = -1;
        assert_ok(chute_until_statistic_find(chute_until_statistic_name(s), &back));
        assert_int_equal(back, s);
    }
    /* a P(in zone) criterion without zones is refused before any sample */
    fixture f;
    fixture_make_short(&f, 2.0, 10);
    double x[10], y[10];
    int32_t st[10];
    assert_ok(chute_mc_bind_column(f.mc, CHUTE_MC_LAND_X, x, 10, 1));
    assert_ok(chute_mc_bind_column(f.mc, CHUTE_MC_LAND_Y, y, 10, 1));
    assert_ok(chute_mc_bind_status(f.mc, st, 10, 1));
    assert_status(chute_mc_run_until(f.mc, u), CHUTE_E_STATE);
    assert_contains(chute_until_last_error(u), "no drop zone");
    fixture_free(&f);
    chute_until_destroy(u);
}

/* A second caller of the same handle while chute_mc_run_until runs: from its progress
 * callback (the calling thread, inside a block), and from a thread that tries to start a
 * one-sample run as fast as it can from the first progress report to one in a later block,
 * so across the gaps between blocks (where only the whole call's flag keeps it out). */
typedef struct intruder {
    chute_mc *mc;
    atomic_int stop;
    atomic_long tries, admitted;
    int callback_rc, callback_range_rc, started, joined, reports;
    int busy_message;
    pthread_t tid;
} intruder;

static void *intrude(void *arg)
{
    intruder *in = arg;
    while (!atomic_load(&in->stop)) {
        if (chute_mc_run_range(in->mc, 0, 1) != CHUTE_E_STATE) atomic_fetch_add(&in->admitted, 1);
        atomic_fetch_add(&in->tries, 1);
    }
    return NULL;
}

static int intrude_progress(void *user, size_t done, size_t total)
{
    (void)total;
    intruder *in = user;
    in->reports++;
    if (!in->started) {
        in->callback_rc = chute_mc_run(in->mc);
        in->callback_range_rc = chute_mc_run_range(in->mc, 0, 1);
        in->busy_message = strstr(chute_mc_last_error(in->mc), "in progress") != NULL;
        in->started = pthread_create(&in->tid, NULL, intrude, in) == 0;
    } else if (!in->joined && done >= 120) {
        /* block 7 or later (blocks of 20 up to 200): several gaps behind the intruder */
        atomic_store(&in->stop, 1);
        pthread_join(in->tid, NULL);
        in->joined = 1;
    }
    return 0;
}

static void test_until_one_run_at_a_time(void **state)
{
    (void)state;
    enum { CAP = 400 };
    fixture f;
    fixture_make_short(&f, 2.0, CAP);
    static double x[CAP], y[CAP];
    static int32_t st[CAP];
    assert_ok(chute_mc_bind_column(f.mc, CHUTE_MC_LAND_X, x, CAP, 1));
    assert_ok(chute_mc_bind_column(f.mc, CHUTE_MC_LAND_Y, y, CAP, 1));
    assert_ok(chute_mc_bind_status(f.mc, st, CAP, 1));
    intruder in = {.mc = f.mc};
    atomic_init(&in.stop, 0);
    atomic_init(&in.tries, 0);
    atomic_init(&in.admitted, 0);
    assert_ok(chute_mc_set_progress(f.mc, intrude_progress, &in, 0.0));
    chute_until *u = NULL;
    assert_ok(chute_until_create(&u, NULL, 0));
    /* never met (the se of a 15 m scatter is far above 1 mm at 400 samples): every block runs */
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_RELEASE_X, CHUTE_DIST_NORMAL, 0.0, 15.0));
    assert_ok(chute_until_parse(u, "se(mean_x) < 0.001 m"));
    assert_ok(chute_until_set_first_block(u, 20));
    assert_ok(chute_mc_run_until(f.mc, u));
    if (in.started && !in.joined) {
        /* no report in a late block (a very slow machine): stop it, its tries say nothing */
        atomic_store(&in.stop, 1);
        pthread_join(in.tid, NULL);
        atomic_store(&in.admitted, 0);
    }
    assert_true(in.started);
    assert_int_equal(in.callback_rc, CHUTE_E_STATE);
    assert_int_equal(in.callback_range_rc, CHUTE_E_STATE);
    assert_true(in.busy_message);
    assert_true(atomic_load(&in.tries) > 0);
    assert_int_equal(atomic_load(&in.admitted), 0);
    size_t blocks = 0, n = 0;
    int met = 1;
    assert_ok(chute_until_get_previous(u, NULL, NULL, &blocks));
    assert_ok(chute_until_get_outcome(u, &met, &n, NULL, NULL));
    assert_false(met);
    assert_int_equal(n, CAP);
    assert_true(blocks > 7);
    /* the handle is free again once the call returned */
    assert_ok(chute_mc_run_range(f.mc, 0, 1));
    chute_until_destroy(u);
    fixture_free(&f);
}

typedef struct points {
    const double *x, *y;
    int fail_at; /* a pass number to fail in (-1 never) */
    int calls;
} points;

static int read_points(void *user, size_t first, size_t count, double *xy)
{
    points *p = user;
    if (first == 0 && p->calls++ == p->fail_at) return -1;
    for (size_t i = 0; i < count; i++) xy[2 * i] = p->x[first + i], xy[2 * i + 1] = p->y[first + i];
    return 0;
}

/*
 * The streamed statistics equal the in-memory functions' to the bit (the same arithmetic in
 * the same order), for an odd and an even n, including n beyond one read chunk (8192) so the
 * passes are read in pieces; a failing callback is CHUTE_E_CALLBACK.
 */
static void test_stream_equals_memory(void **state)
{
    (void)state;
    enum { N = 20001 };
    static double x[N], y[N];
    rng r = {12345};
    for (int i = 0; i < N; i++) x[i] = 300 + 40 * (uni(&r) - 0.5) * uni(&r), y[i] = -20 + 25 * log(uni(&r));
    const double target[2] = {310.0, -30.0}, radii[3] = {5.0, 20.0, 80.0};
    const size_t ns[] = {2, 3, 1000, 8193, N - 1, N};
    for (size_t c = 0; c < sizeof ns / sizeof ns[0]; c++) {
        const size_t n = ns[c];
        chute_stats_summary a = CHUTE_STATS_SUMMARY_INIT, b = CHUTE_STATS_SUMMARY_INIT;
        assert_ok(chute_stats_summarize(n, x, y, target, &a));
        const size_t counts[3] = {2, n / 2 > 2 ? n / 2 : 3, n};
        const size_t nconv = n >= 4 ? 3 : 1;
        double cm[2][3][4];
        assert_ok(chute_stats_convergence(n, x, y, nconv, counts, cm[0][0], cm[0][1], cm[0][2], NULL));
        double fr[2][3], lo[2][3], hi[2][3];
        for (int k = 0; k < 3; k++)
            assert_ok(chute_stats_fraction_in_circle(n, x, y, target[0], target[1], radii[k], &fr[0][k], &lo[0][k],
                                                     &hi[0][k]));
        points p = {x, y, -1, 0};
        assert_ok(chute_stats_summarize_stream(n, read_points, &p, target, 3, radii, fr[1], lo[1], hi[1], nconv, counts,
                                               cm[1][0], cm[1][1], cm[1][2], NULL, &b));
        assert_memory_equal(&a, &b, sizeof a);
        assert_memory_equal(cm[0][0], cm[1][0], nconv * sizeof(double));
        assert_memory_equal(cm[0][1], cm[1][1], nconv * sizeof(double));
        assert_memory_equal(cm[0][2], cm[1][2], nconv * sizeof(double));
        assert_memory_equal(fr[0], fr[1], sizeof fr[0]);
        assert_memory_equal(lo[0], lo[1], sizeof lo[0]);
        assert_memory_equal(hi[0], hi[1], sizeof hi[0]);
    }
    chute_stats_summary b = CHUTE_STATS_SUMMARY_INIT;
    for (int pass = 0; pass < 6; pass++) {
        points p = {x, y, pass, 0};
        assert_status(chute_stats_summarize_stream(100, read_points, &p, target, 0, NULL, NULL, NULL, NULL, 0, NULL,
                                                   NULL, NULL, NULL, NULL, &b),
                      CHUTE_E_CALLBACK);
    }
    points p = {x, y, -1, 0};
    assert_status(chute_stats_summarize_stream(1, read_points, &p, target, 0, NULL, NULL, NULL, NULL, 0, NULL, NULL,
                                               NULL, NULL, NULL, &b),
                  CHUTE_E_INVALID_ARG);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_wilson_closed_form),
        cmocka_unit_test(test_zone_known_counts),
        cmocka_unit_test(test_mc_zone_probability),
        cmocka_unit_test(test_carp_window_known),
        cmocka_unit_test(test_carp_steady_wind),
        cmocka_unit_test(test_until_stops_where_criterion_says),
        cmocka_unit_test(test_until_settings),
        cmocka_unit_test(test_until_one_run_at_a_time),
        cmocka_unit_test(test_stream_equals_memory),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
