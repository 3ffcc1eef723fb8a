/*
 * Tests of the Monte Carlo driver (lib/mc/mc.c, lib/mc/mc_sample.c) on reference case P: the
 * threaded run, reproducibility, the thread contract of the const queries, cancellation,
 * the per-sample wind hook. tools/test.sh also runs this program under ThreadSanitizer, so
 * every test that involves threads lives here. The handle's API (names, settings, result
 * columns, ranges, counts) is tests/test_mc_api.c.
 *
 * Cost: most tests use dt = 0.01 s, the library's default step. Case P is stable at that
 * step, with less margin for light payloads (at 0.01 s payloads lighter than about 140 kg
 * blow up, at 0.005 s lighter than about 60 kg). The properties checked here
 * (bit-reproducibility, cancellation, failure handling, the scaling of the spread, metres to
 * tens of metres) do not depend on the accuracy of each trajectory. Sample counts are kept
 * small except in the dispersion test, whose count is set by the statistics it checks; the
 * tests that need many runs use the 150 m drop of fixture_make_short.
 */
#define _POSIX_C_SOURCE 200809L
#define CHUTE_EXPERIMENTAL
#include <pthread.h>
#include <stdatomic.h>

#include "mc_fixture.h"

/* ------------------------------------------------------------------------------------ */
/* Reproducibility                                                                        */

/* Bit-identical results whatever the thread count, run to run; another seed differs. */
static void test_thread_count_invariance(void **state)
{
    (void)state;
    const size_t n = 12;
    fixture f;
    fixture_make(&f, 1, CHUTE_GUST_3D, 8.0, n);
    results *r1 = results_new(n), *r2 = results_new(n), *r4 = results_new(n), *again = results_new(n);
    assert_ok(chute_mc_set_threads(f.mc, 1));
    assert_ok(run_into(f.mc, r1));
    assert_ok(chute_mc_set_threads(f.mc, 2));
    assert_ok(run_into(f.mc, r2));
    assert_ok(chute_mc_set_threads(f.mc, 4));
    assert_ok(run_into(f.mc, r4));
    assert_ok(run_into(f.mc, again));
    for (size_t i = 0; i < n; i++) {
        assert_int_equal(r1->st[i], CHUTE_SAMPLE_OK);
        assert_true(isfinite(r1->x[i]) && isfinite(r1->y[i]));
        assert_true(r1->t[i] > 40.0 && r1->t[i] < 80.0);   /* ~1000 m at ~18-19 m/s */
        assert_true(r1->v[i] > 15.0 && r1->v[i] < 25.0);
        assert_true(r1->a[i] >= 0.0 && r1->a[i] < 90.0);
    }
    size_t fin, ok, failed;
    assert_ok(chute_mc_get_counts(f.mc, &fin, &ok, &failed));
    assert_int_equal(fin, n);
    assert_int_equal(ok, n);
    assert_int_equal(failed, 0);
    assert_true(results_equal(r1, r2));
    assert_true(results_equal(r1, r4));
    assert_true(results_equal(r1, again));

    /* 3-D gusts move the landing point in both directions, and the samples differ. */
    assert_true(r1->x[0] != r1->x[1] && r1->y[0] != r1->y[1]);

    assert_ok(chute_mc_set_seed(f.mc, 777));
    assert_ok(run_into(f.mc, again));
    size_t differ = 0;
    for (size_t i = 0; i < n; i++) differ += again->x[i] != r1->x[i];
    assert_int_equal(differ, n);
    results_free(r1), results_free(r2), results_free(r4), results_free(again);
    fixture_free(&f);
}

/* Sample i alone, by chute_mc_run_sample or by its prepared simulation, is row i to the bit. */
static void test_single_sample_reproduces_row(void **state)
{
    (void)state;
    const size_t n = 8;
    fixture f;
    fixture_make(&f, 1, CHUTE_GUST_3D, 10.0, n);
    /* An uncertain input as well, so that the row depends on both streams of the sample. */
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_TILT_Y_DEG, CHUTE_DIST_NORMAL, 0.0, 3.0));
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_PAYLOAD_MASS, CHUTE_DIST_UNIFORM, 900.0, 1100.0));
    assert_ok(chute_mc_set_threads(f.mc, 2));
    results *r = results_new(n);
    assert_ok(run_into(f.mc, r));
    const size_t rows[3] = {0, 3, 7};
    for (int k = 0; k < 3; k++) {
        size_t i = rows[k];
        double row[NCOL];
        int32_t st;
        char err[128] = "x";
        assert_ok(chute_mc_run_sample(f.mc, i, row, NCOL, &st, err, sizeof err));
        assert_true(row_equal(r, i, row, st));
        assert_string_equal(err, "");   /* a sample that landed has no message */

        chute_sim *sim = NULL;
        assert_ok(chute_mc_sample_sim(f.mc, i, &sim, NULL, 0));
        assert_ok(chute_sim_run_to_landing(sim, mc_step(f.mc), mc_time_limit(f.mc)));
        double tl, pos[3], vel[3], alpha;
        assert_ok(chute_sim_get_landing(sim, &tl, pos, vel));
        assert_true(same_bits(pos[0], r->x[i]) && same_bits(pos[1], r->y[i]) && same_bits(tl, r->t[i]));
        assert_ok(chute_sim_get_max_alpha(sim, &alpha));
        assert_true(same_bits(alpha, r->a[i]));
        chute_sim_destroy(sim);
    }
    results_free(r);
    fixture_free(&f);
}

/*
 * The thread contract of the const queries (common.h; issue 7, item 5): chute_mc_run_sample
 * from 4 threads at once on one handle gives the single-threaded rows to the bit, and under
 * ThreadSanitizer (tools/test.sh) no data race. The handle has uncertain inputs, a wind
 * scale (the sample's wind is then built outside the simulation) and a failing sample, so
 * that every path of a sample's preparation and its error message are exercised.
 */
#define TS_THREADS 4
#define TS_SAMPLES 12

typedef struct ts_job {
    const chute_mc *mc;
    int first;
    double rows[TS_SAMPLES][NCOL];
    int32_t st[TS_SAMPLES];
    int rc[TS_SAMPLES];
    char err[TS_SAMPLES][160];
} ts_job;

static void *ts_worker(void *arg)
{
    ts_job *j = arg;
    /* Every thread runs every sample, each starting at a different one, so that the same
     * sample runs on several threads at about the same time. */
    for (int k = 0; k < TS_SAMPLES; k++) {
        int i = (j->first + k) % TS_SAMPLES;
        j->rc[i] = chute_mc_run_sample(j->mc, (size_t)i, j->rows[i], NCOL, &j->st[i], j->err[i], sizeof j->err[i]);
    }
    return NULL;
}

static void test_run_sample_from_threads(void **state)
{
    (void)state;
    fixture f;
    fixture_make_short(&f, 8.0, TS_SAMPLES);
    /* about a third of the masses <= 0 (invalid_input), some too heavy for the lines (diverged) */
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_PAYLOAD_MASS, CHUTE_DIST_NORMAL, 1000.0, 2000.0));
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_WIND_SCALE, CHUTE_DIST_UNIFORM, 0.5, 1.5));
    assert_ok(chute_mc_set_input(f.mc, CHUTE_INPUT_TILT_X_DEG, CHUTE_DIST_NORMAL, 0.0, 5.0));
    const chute_mc *mc = f.mc;

    static ts_job ref, jobs[TS_THREADS];
    ref.mc = mc;
    ref.first = 0;
    ts_worker(&ref);
    size_t n_ok = 0, n_fail = 0;
    for (int i = 0; i < TS_SAMPLES; i++) {
        assert_ok(ref.rc[i]);
        if (ref.st[i] == CHUTE_SAMPLE_OK) n_ok++;
        else n_fail++, assert_true(ref.err[i][0] != '\0');
    }
    assert_true(n_ok >= 1 && n_fail >= 1);

    pthread_t th[TS_THREADS];
    for (int k = 0; k < TS_THREADS; k++) {
        jobs[k].mc = mc;
        jobs[k].first = k * TS_SAMPLES / TS_THREADS;
        assert_int_equal(pthread_create(&th[k], NULL, ts_worker, &jobs[k]), 0);
    }
    for (int k = 0; k < TS_THREADS; k++) pthread_join(th[k], NULL);
    for (int k = 0; k < TS_THREADS; k++)
        for (int i = 0; i < TS_SAMPLES; i++) {
            assert_ok(jobs[k].rc[i]);
            assert_int_equal(jobs[k].st[i], ref.st[i]);
            assert_memory_equal(jobs[k].rows[i], ref.rows[i], sizeof ref.rows[i]);
            assert_string_equal(jobs[k].err[i], ref.err[i]);
        }
    /* The queries wrote nothing to the handle, not even a message. */
    assert_string_equal(chute_mc_last_error(mc), "");

    /* The same rows from a threaded run. */
    results *r = results_new(TS_SAMPLES);
    assert_ok(chute_mc_set_threads(f.mc, 2));
    assert_ok(run_into(f.mc, r));
    for (int i = 0; i < TS_SAMPLES; i++) assert_true(row_equal(r, (size_t)i, ref.rows[i], ref.st[i]));
    printf("  %d threads x %d samples on one handle: bit-identical (%zu ok, %zu failed)\n", TS_THREADS,
           TS_SAMPLES, n_ok, n_fail);
    results_free(r);
    fixture_free(&f);
}

/*
 * Case P, T1, 2-D gusts: std(x) of the landing points in proportion to psi.
 *
 * Every psi uses the same seed: common random numbers. Zone j then blows psi (phi_j - 0.5)
 * with the same phi_j for every psi, so the wind profiles differ only by the factor psi.
 * Were the response linear in the wind, each landing point, hence std(x), would scale
 * exactly with psi; the sampling error of std(x) (about 1 / sqrt(2 N)) is then common to
 * all five points and cancels out of the proportionality check, which tests only the
 * nonlinearity of the response. Independent seeds would add about 5 % independent noise
 * per point at N = 200 and blur the fit.
 *
 * The level check std(x) / psi in [2.8, 3.7] does carry the sampling error. The perfect-
 * drift bound is about 3.4 and the paper's T1 gives about 3.0: with N = 300, the relative
 * standard error of std is 1 / sqrt(600) = 4 %, about 0.13 at 3.2, so the window is over
 * 3 standard errors wide on either side of the expected range's centre.
 */
static void test_dispersion_proportional_to_psi(void **state)
{
    (void)state;
    const size_t n = 300;
    const double psi[5] = {4, 6, 8, 10, 12};
    double sd[5];
    results *r = results_new(n);
    double t0 = now_s();
    for (int k = 0; k < 5; k++) {
        fixture f;
        fixture_make(&f, 1, CHUTE_GUST_2D, psi[k], n);
        assert_ok(chute_mc_set_threads(f.mc, 0));
        assert_ok(run_into(f.mc, r));
        size_t fin, ok;
        assert_ok(chute_mc_get_counts(f.mc, &fin, &ok, NULL));
        assert_int_equal(ok, n);
        double mean = 0.0, ss = 0.0, maxy = 0.0;
        for (size_t i = 0; i < n; i++) mean += r->x[i];
        mean /= (double)n;
        for (size_t i = 0; i < n; i++) {
            ss += (r->x[i] - mean) * (r->x[i] - mean);
            if (fabs(r->y[i]) > maxy) maxy = fabs(r->y[i]);
        }
        sd[k] = sqrt(ss / (double)(n - 1));
        /* A 2-D gust along x leaves y alone (the stable canopy does not glide sideways). */
        assert_true(maxy < 0.05 * sd[k]);
        fixture_free(&f);
    }
    double sxy = 0.0, sxx = 0.0, mean_sd = 0.0;
    for (int k = 0; k < 5; k++) sxy += psi[k] * sd[k], sxx += psi[k] * psi[k], mean_sd += sd[k] / 5.0;
    double slope = sxy / sxx;
    double ss_res = 0.0, ss_tot = 0.0;
    for (int k = 0; k < 5; k++) {
        ss_res += (sd[k] - slope * psi[k]) * (sd[k] - slope * psi[k]);
        ss_tot += (sd[k] - mean_sd) * (sd[k] - mean_sd);
    }
    double r2 = 1.0 - ss_res / ss_tot;   /* centred: stricter than the uncentred R^2 */
    printf("  dispersion, case P T1 2-D, N = %zu, dt = %g (%.1f s):\n", n, DT_TEST, now_s() - t0);
    for (int k = 0; k < 5; k++) printf("    psi = %4.1f  std(x) = %7.3f m  std(x)/psi = %.4f\n", psi[k], sd[k],
                                       sd[k] / psi[k]);
    printf("    slope through the origin %.4f, R^2 = %.6f\n", slope, r2);
    assert_true(r2 > 0.99);
    for (int k = 0; k < 5; k++) {
        assert_true(sd[k] / psi[k] > 2.8);
        assert_true(sd[k] / psi[k] < 3.7);
    }
    results_free(r);
}

/* ------------------------------------------------------------------------------------ */
/* Cancellation                                                                           */

typedef struct cancel_probe {
    int calls;
    size_t done_at_cancel;
    size_t last_done, last_total;
    int cancel_when_done;    /* return 1 once done >= this (0 = never) */
    int cancel_at_first;     /* return 1 at the first report, whatever done */
    int start_at_first;      /* set started at the first report, whatever done */
    double t_cancel;         /* when it returned 1 */
    atomic_int started;      /* set at the first report with done >= 1 (any, with start_at_first) */
} cancel_probe;

static int probe_progress(void *user, size_t done, size_t total)
{
    cancel_probe *p = user;
    p->calls++;
    p->last_done = done;
    p->last_total = total;
    if (done >= 1 || p->start_at_first) atomic_store(&p->started, 1);
    if (p->cancel_at_first && p->calls == 1) {
        p->t_cancel = now_s();
        return 1;
    }
    if (p->cancel_when_done > 0 && done >= (size_t)p->cancel_when_done && p->done_at_cancel == 0) {
        p->done_at_cancel = done;
        p->t_cancel = now_s();
        return 1;
    }
    return 0;
}

static void check_partial(const results *got, const results *full, size_t finished)
{
    size_t seen = 0;
    for (size_t i = 0; i < got->n; i++) {
        if (got->st[i] == CHUTE_SAMPLE_NOT_RUN) {
            assert_true(isnan(got->x[i]) && isnan(got->y[i]) && isnan(got->t[i]));
            assert_true(isnan(got->v[i]) && isnan(got->a[i]));
        } else {
            seen++;
            assert_int_equal(got->st[i], full->st[i]);
            assert_true(same_bits(got->x[i], full->x[i]) && same_bits(got->y[i], full->y[i]));
            assert_true(same_bits(got->t[i], full->t[i]) && same_bits(got->v[i], full->v[i]));
            assert_true(same_bits(got->a[i], full->a[i]));
        }
    }
    assert_int_equal(seen, finished);
}

static void test_cancel_from_progress(void **state)
{
    (void)state;
    const size_t n = 40;
    fixture f;
    fixture_make(&f, 1, CHUTE_GUST_2D, 8.0, n);
    assert_ok(chute_mc_set_threads(f.mc, 2));
    results *full = results_new(n), *part = results_new(n);
    assert_ok(run_into(f.mc, full));

    cancel_probe p;
    memset(&p, 0, sizeof p);
    p.cancel_when_done = 1;
    assert_ok(chute_mc_set_progress(f.mc, probe_progress, &p, 0.0));
    int rc = run_into(f.mc, part);
    double latency = now_s() - p.t_cancel;
    assert_status(rc, CHUTE_E_CANCELLED);
    assert_contains(chute_mc_last_error(f.mc), "cancel");
    /* Samples in flight stop too (interrupted, and the workers poll the flag every few
     * steps), so the run returns within milliseconds; printed, not asserted, as timing
     * depends on the load (test_cancel_stops_sample_in_flight bounds it). */
    printf("  cancel to return: %.2f ms\n", 1e3 * latency);
    size_t fin, ok, failed, not_run;
    assert_ok(chute_mc_get_counts(f.mc, &fin, &ok, &failed));
    /* Promptly: each of the 2 workers finishes at most the sample it was running (in fact
     * it abandons it: that sample is NOT_RUN). */
    assert_true(p.done_at_cancel >= 1);
    assert_true(fin >= p.done_at_cancel && fin <= p.done_at_cancel + 2);
    assert_true(fin < n);
    assert_int_equal(ok, fin);
    assert_int_equal(failed, 0);
    assert_ok(chute_mc_get_status_count(f.mc, CHUTE_SAMPLE_NOT_RUN, &not_run));
    assert_int_equal(not_run, n - fin);
    /* The final report came after the cancelling one and told the final count. */
    assert_true(p.calls >= 2);
    assert_int_equal(p.last_done, fin);
    assert_int_equal(p.last_total, n);
    check_partial(part, full, fin);

    /* The request was cleared when the run returned: the next run is complete. */
    assert_ok(chute_mc_set_progress(f.mc, NULL, NULL, 0.1));
    assert_ok(run_into(f.mc, part));
    assert_true(results_equal(part, full));

    /* A cancel made between runs (a signal during setup) stops the next run at once. */
    chute_mc_cancel(f.mc);
    assert_status(run_into(f.mc, part), CHUTE_E_CANCELLED);
    assert_ok(chute_mc_get_counts(f.mc, &fin, &ok, &failed));
    assert_int_equal(fin, 0);
    assert_ok(chute_mc_get_status_count(f.mc, CHUTE_SAMPLE_NOT_RUN, &not_run));
    assert_int_equal(not_run, n);
    for (size_t i = 0; i < n; i++) assert_int_equal(part->st[i], CHUTE_SAMPLE_NOT_RUN);
    assert_ok(run_into(f.mc, part));
    assert_true(results_equal(part, full));

    /* Not sticky either when the run fails before it starts (a too small array): the
     * request ends with that run too. */
    chute_mc_cancel(f.mc);
    assert_ok(chute_mc_bind_column(f.mc, CHUTE_MC_LAND_X, part->x, n - 1, 1));
    assert_status(chute_mc_run(f.mc), CHUTE_E_BUFFER);
    assert_ok(run_into(f.mc, part));
    assert_true(results_equal(part, full));
    results_free(full), results_free(part);
    fixture_free(&f);
}

typedef struct canceller {
    chute_mc *mc;
    cancel_probe *probe;
    double delay_s;          /* after the probe started */
} canceller;

static void *cancel_thread(void *arg)
{
    canceller *c = arg;
    while (!atomic_load(&c->probe->started)) nanosleep(&(struct timespec){0, 1000000L}, NULL);
    if (c->delay_s > 0) nanosleep(&(struct timespec){0, (long)(c->delay_s * 1e9)}, NULL);
    chute_mc_cancel(c->mc);
    return NULL;
}

static void test_cancel_from_other_thread(void **state)
{
    (void)state;
    const size_t n = 200;   /* far more than can finish between the first report and the cancel */
    fixture f;
    fixture_make(&f, 1, CHUTE_GUST_2D, 8.0, n);
    assert_ok(chute_mc_set_threads(f.mc, 2));
    cancel_probe p;
    memset(&p, 0, sizeof p);
    assert_ok(chute_mc_set_progress(f.mc, probe_progress, &p, 0.0));
    canceller c = {f.mc, &p, 0.0};
    pthread_t th;
    assert_int_equal(pthread_create(&th, NULL, cancel_thread, &c), 0);
    results *part = results_new(n);
    int rc = run_into(f.mc, part);
    pthread_join(th, NULL);
    assert_status(rc, CHUTE_E_CANCELLED);
    size_t fin;
    assert_ok(chute_mc_get_counts(f.mc, &fin, NULL, NULL));
    assert_true(fin >= 1 && fin < n / 2);
    size_t not_run = 0, not_run_count;
    for (size_t i = 0; i < n; i++) not_run += part->st[i] == CHUTE_SAMPLE_NOT_RUN;
    assert_int_equal(not_run, n - fin);
    assert_ok(chute_mc_get_status_count(f.mc, CHUTE_SAMPLE_NOT_RUN, &not_run_count));
    assert_int_equal(not_run_count, not_run);
    /* The finished ones are the uncancelled run's rows. */
    chute_mc *ref = NULL;
    assert_ok(chute_mc_create(f.sim, f.wind, &ref, NULL, 0));
    assert_ok(chute_mc_set_step(ref, DT_TEST));
    assert_ok(chute_mc_set_seed(ref, 20240611));
    for (size_t i = 0; i < n; i++) {
        if (part->st[i] == CHUTE_SAMPLE_NOT_RUN) continue;
        double row[NCOL];
        int32_t st;
        assert_ok(chute_mc_run_sample(ref, i, row, NCOL, &st, NULL, 0));
        assert_true(row_equal(part, i, row, st));
    }
    chute_mc_destroy(ref);
    results_free(part);
    fixture_free(&f);
}

/*
 * A cancel stops a sample in flight, not only the samples not yet started: a base that
 * never lands (no gravity, released at rest, calm air) with a time limit of 10^5 s (10^7
 * steps, minutes of work) is cancelled, once by the progress callback (the calling thread
 * then interrupts the workers' simulations) and once from another thread with
 * chute_mc_cancel (the workers' simulations poll the flag). Either run must return
 * CHUTE_E_CANCELLED within a few seconds, the generous bound of a loaded machine under
 * ThreadSanitizer; without the in-flight stop it would run to the time limit.
 */
static void test_cancel_stops_sample_in_flight(void **state)
{
    (void)state;
    chute_sim *sim = NULL;
    assert_ok(chute_case_p_create(1, NULL, &sim, NULL, 0));
    assert_ok(chute_sim_set_gravity(sim, 0.0));
    const double pos[3] = {0.0, 0.0, 1000.0}, rest[3] = {0.0, 0.0, 0.0};
    assert_ok(chute_sim_set_level_release(sim, pos, rest));
    chute_mc *mc = NULL;
    assert_ok(chute_mc_create(sim, NULL, &mc, NULL, 0));
    assert_ok(chute_mc_set_samples(mc, 2));
    assert_ok(chute_mc_set_threads(mc, 2));
    assert_ok(chute_mc_set_time_limit(mc, 1e5));
    int32_t st[2];
    assert_ok(chute_mc_bind_status(mc, st, 2, 1));

    for (int how = 0; how < 2; how++) {
        cancel_probe p;
        memset(&p, 0, sizeof p);
        p.cancel_at_first = how == 0;
        p.start_at_first = how == 1;
        /* reports every 10 ms: the first comes while both samples are in flight */
        assert_ok(chute_mc_set_progress(mc, probe_progress, &p, 0.01));
        canceller c = {mc, &p, 0.02};
        pthread_t th;
        if (how == 1) assert_int_equal(pthread_create(&th, NULL, cancel_thread, &c), 0);
        double t0 = now_s();
        int rc = chute_mc_run(mc);
        double took = now_s() - t0;
        if (how == 1) pthread_join(th, NULL);
        printf("  %s: run of 2 endless samples returned after %.1f ms\n",
               how == 0 ? "progress callback" : "chute_mc_cancel from a thread", 1e3 * took);
        assert_status(rc, CHUTE_E_CANCELLED);
        assert_true(took < 5.0);
        assert_int_equal(st[0], CHUTE_SAMPLE_NOT_RUN);
        assert_int_equal(st[1], CHUTE_SAMPLE_NOT_RUN);
        size_t fin;
        assert_ok(chute_mc_get_counts(mc, &fin, NULL, NULL));
        assert_int_equal(fin, 0);
    }
    chute_mc_destroy(mc);
    chute_sim_destroy(sim);
}

/* Progress: reported on the calling thread, never decreasing, the last with done = total. */
typedef struct progress_log {
    pthread_t caller;
    int calls, on_caller, monotonic;
    size_t last_done, last_total;
} progress_log;

static int log_progress(void *user, size_t done, size_t total)
{
    progress_log *p = user;
    if (pthread_equal(pthread_self(), p->caller)) p->on_caller++;
    if (p->calls > 0 && done < p->last_done) p->monotonic = 0;
    p->calls++;
    p->last_done = done;
    p->last_total = total;
    return 0;
}

static void test_progress_reports(void **state)
{
    (void)state;
    const size_t n = 8;
    fixture f;
    fixture_make(&f, 1, CHUTE_GUST_2D, 8.0, n);
    assert_ok(chute_mc_set_threads(f.mc, 2));
    progress_log p = {pthread_self(), 0, 0, 1, 0, 0};
    assert_ok(chute_mc_set_progress(f.mc, log_progress, &p, 0.0));
    results *r = results_new(n);
    assert_ok(run_into(f.mc, r));
    assert_true(p.calls >= 2);
    assert_int_equal(p.on_caller, p.calls);
    assert_true(p.monotonic);
    assert_int_equal(p.last_done, n);
    assert_int_equal(p.last_total, n);
    /* A long interval: no report but the final one. */
    memset(&p, 0, sizeof p);
    p.caller = pthread_self();
    p.monotonic = 1;
    assert_ok(chute_mc_set_progress(f.mc, log_progress, &p, 1000.0));
    assert_ok(run_into(f.mc, r));
    assert_int_equal(p.calls, 1);
    assert_int_equal(p.last_done, n);
    /* A range reports its own count. */
    memset(&p, 0, sizeof p);
    p.caller = pthread_self();
    assert_ok(chute_mc_run_range(f.mc, 2, 3));
    assert_int_equal(p.calls, 1);
    assert_int_equal(p.last_done, 3);
    assert_int_equal(p.last_total, 3);
    results_free(r);
    fixture_free(&f);
}

/* ------------------------------------------------------------------------------------ */
/* Per-sample wind hook                                                                   */

#define HOOK_SAMPLES 6

/* User data of the hooks: a mean wind per sample (a forecast member per sample, say). */
typedef struct hook_table {
    double wind[HOOK_SAMPLES][3];
    int only_even;      /* install the wind on even samples only, leave the others alone */
    int fail_every;     /* > 0: samples that are multiples of it fail */
    atomic_int calls;
} hook_table;

static int table_hook(void *user, size_t sample, chute_wind *wind)
{
    hook_table *t = user;
    atomic_fetch_add(&t->calls, 1);
    if (!wind || sample >= HOOK_SAMPLES) return 2;
    if (t->fail_every > 0 && sample % (size_t)t->fail_every == 0) return 7;
    if (t->only_even && sample % 2) return 0;
    return chute_wind_set_mean_constant(wind, t->wind[sample]) == CHUTE_OK ? 0 : 3;
}

static void hook_table_fill(hook_table *t)
{
    memset(t, 0, sizeof *t);
    for (int i = 0; i < HOOK_SAMPLES; i++) {
        t->wind[i][0] = 10.0 + 1.5 * i;  /* east, m/s */
        t->wind[i][1] = -3.0 + 0.75 * i; /* north */
        t->wind[i][2] = 0.0;
    }
}

/*
 * A hook that installs a constant mean wind per sample gives, for every sample, the landing
 * of a run whose wind has that constant mean (chute_wind_set_mean_constant on the sampler)
 * and no hook, to the bit; with 1 and 2 threads alike; chute_mc_sample_sim applies the hook
 * too. A hook that leaves some samples alone gives those the run's own wind, whatever ran
 * before on the worker (a hooked wind never leaks into the next sample).
 */
static void test_wind_hook_per_sample_mean(void **state)
{
    (void)state;
    fixture f;
    fixture_make_short(&f, 8.0, HOOK_SAMPLES);
    hook_table t;
    hook_table_fill(&t);
    results *r1 = results_new(HOOK_SAMPLES), *r2 = results_new(HOOK_SAMPLES), *plain = results_new(HOOK_SAMPLES);
    assert_ok(run_into(f.mc, plain));   /* no hook yet */
    assert_ok(chute_mc_set_wind_hook(f.mc, table_hook, &t));
    assert_ok(chute_mc_set_threads(f.mc, 1));
    assert_ok(run_into(f.mc, r1));
    assert_int_equal(atomic_load(&t.calls), HOOK_SAMPLES);
    assert_ok(chute_mc_set_threads(f.mc, 2));
    assert_ok(run_into(f.mc, r2));
    assert_true(results_equal(r1, r2));

    for (size_t i = 0; i < HOOK_SAMPLES; i++) {
        assert_int_equal(r1->st[i], CHUTE_SAMPLE_OK);
        /* the reference: the sampler itself has sample i's mean wind */
        chute_wind *w = NULL;
        assert_ok(chute_wind_clone(f.wind, &w, NULL, 0));
        assert_ok(chute_wind_set_mean_constant(w, t.wind[i]));
        chute_mc *ref = NULL;
        assert_ok(chute_mc_create(f.sim, w, &ref, NULL, 0));
        assert_ok(chute_mc_set_step(ref, DT_TEST));
        assert_ok(chute_mc_set_seed(ref, 20240611));
        double row[NCOL];
        int32_t st;
        assert_ok(chute_mc_run_sample(ref, i, row, NCOL, &st, NULL, 0));
        assert_true(row_equal(r1, i, row, st));
        chute_mc_destroy(ref);
        chute_wind_destroy(w);
        /* the same gusts plus an east wind of 10 m/s and more over an 8 s drop: the landing
         * moves tens of metres east */
        assert_true(r1->x[i] - plain->x[i] > 20.0);

        chute_sim *sim = NULL;
        assert_ok(chute_mc_sample_sim(f.mc, i, &sim, NULL, 0));
        const chute_wind *sw = NULL;
        double mean[3];
        assert_ok(chute_sim_get_wind(sim, &sw));
        assert_ok(chute_wind_get_mean_constant(sw, mean));
        assert_memory_equal(mean, t.wind[i], sizeof mean);
        assert_ok(chute_sim_run_to_landing(sim, DT_TEST, mc_time_limit(f.mc)));
        double tl, pos[3];
        assert_ok(chute_sim_get_landing(sim, &tl, pos, NULL));
        assert_true(same_bits(pos[0], r1->x[i]) && same_bits(pos[1], r1->y[i]) && same_bits(tl, r1->t[i]));
        chute_sim_destroy(sim);
    }

    /* Odd samples left alone: they are the unhooked run's, with 1 worker (which ran an even,
     * hooked sample just before each odd one) as with 2. */
    t.only_even = 1;
    for (int threads = 1; threads <= 2; threads++) {
        assert_ok(chute_mc_set_threads(f.mc, threads));
        assert_ok(run_into(f.mc, r2));
        for (size_t i = 0; i < HOOK_SAMPLES; i++) {
            const results *want = i % 2 ? plain : r1;
            double row[NCOL] = {want->x[i], want->y[i], want->t[i], want->v[i], want->a[i]};
            assert_true(row_equal(r2, i, row, want->st[i]));
        }
    }
    results_free(r1), results_free(r2), results_free(plain);
    fixture_free(&f);
}

/*
 * A calm run (no sampler wind) still calls the hook, with a calm wind of the sample's own,
 * so that a hook can give each sample its whole wind: the landings are those of runs with
 * that constant wind.
 */
static void test_wind_hook_on_calm_run(void **state)
{
    (void)state;
    fixture f;
    fixture_make_short(&f, 0.0, 3);
    chute_mc *calm = NULL;
    assert_ok(chute_mc_create(f.sim, NULL, &calm, NULL, 0));
    assert_ok(chute_mc_set_samples(calm, 3));
    assert_ok(chute_mc_set_threads(calm, 2));
    hook_table t;
    hook_table_fill(&t);
    assert_ok(chute_mc_set_wind_hook(calm, table_hook, &t));
    results *r = results_new(3);
    assert_ok(run_into(calm, r));
    for (size_t i = 0; i < 3; i++) {
        chute_wind *w = NULL;
        assert_ok(chute_wind_create(&w, NULL, 0));
        assert_ok(chute_wind_set_mean_constant(w, t.wind[i]));
        chute_mc *ref = NULL;
        assert_ok(chute_mc_create(f.sim, w, &ref, NULL, 0));
        double row[NCOL];
        int32_t st;
        assert_ok(chute_mc_run_sample(ref, i, row, NCOL, &st, NULL, 0));
        assert_int_equal(st, CHUTE_SAMPLE_OK);
        assert_true(row_equal(r, i, row, st));
        chute_mc_destroy(ref);
        chute_wind_destroy(w);
    }
    results_free(r);
    chute_mc_destroy(calm);
    fixture_free(&f);
}

/* A hook's non-zero return: the sample is callback_failed (NaN, counted as failed). */
static void test_wind_hook_failure(void **state)
{
    (void)state;
    fixture f;
    fixture_make_short(&f, 8.0, HOOK_SAMPLES);
    hook_table t;
    hook_table_fill(&t);
    t.fail_every = 3;   /* samples 0 and 3 */
    assert_ok(chute_mc_set_wind_hook(f.mc, table_hook, &t));
    assert_ok(chute_mc_set_threads(f.mc, 2));
    results *r = results_new(HOOK_SAMPLES);
    assert_ok(run_into(f.mc, r));
    for (size_t i = 0; i < HOOK_SAMPLES; i++) {
        if (i % 3 == 0) {
            assert_int_equal(r->st[i], CHUTE_SAMPLE_CALLBACK_FAILED);
            for (int c = 0; c < NCOL; c++) assert_true(isnan(results_col(r, c)[i]));
        } else {
            assert_int_equal(r->st[i], CHUTE_SAMPLE_OK);
        }
    }
    size_t fin, ok, failed, cb;
    assert_ok(chute_mc_get_counts(f.mc, &fin, &ok, &failed));
    assert_ok(chute_mc_get_status_count(f.mc, CHUTE_SAMPLE_CALLBACK_FAILED, &cb));
    assert_int_equal(fin, HOOK_SAMPLES);
    assert_int_equal(cb, 2);
    assert_int_equal(failed, 2);
    assert_int_equal(ok, HOOK_SAMPLES - 2);
    /* The run's message is the lowest failed sample's. */
    assert_contains(chute_mc_last_error(f.mc), "sample 0");
    assert_contains(chute_mc_last_error(f.mc), "hook");

    double row[NCOL];
    int32_t st;
    char err[160] = "";
    assert_ok(chute_mc_run_sample(f.mc, 3, row, NCOL, &st, err, sizeof err));
    assert_int_equal(st, CHUTE_SAMPLE_CALLBACK_FAILED);
    assert_contains(err, "hook returned 7");
    chute_sim *sim = (chute_sim *)1;
    assert_status(chute_mc_sample_sim(f.mc, 3, &sim, err, sizeof err), CHUTE_E_CALLBACK);
    assert_null(sim);
    assert_contains(err, "hook");
    results_free(r);
    fixture_free(&f);
}

/* A user wind field that fails during the flight (below 60 m, outside its grid, say): the
 * simulation stops with CHUTE_E_CALLBACK and the sample is callback_failed; the largest
 * alpha seen is still reported, as for any sample that started. */
static int field_above_60m(void *user, double x, double y, double z, double t, double wind[3])
{
    (void)user, (void)x, (void)y, (void)t;
    wind[0] = 3.0, wind[1] = 0.0, wind[2] = 0.0;
    return z < 60.0;
}

static void test_wind_field_failure(void **state)
{
    (void)state;
    fixture f;
    fixture_make_short(&f, 8.0, 3);
    chute_wind *w = NULL;
    assert_ok(chute_wind_clone(f.wind, &w, NULL, 0));
    assert_ok(chute_wind_set_mean_field(w, field_above_60m, NULL));
    chute_mc *mc = NULL;
    assert_ok(chute_mc_create(f.sim, w, &mc, NULL, 0));
    assert_ok(chute_mc_set_samples(mc, 3));
    assert_ok(chute_mc_set_threads(mc, 2));
    results *r = results_new(3);
    assert_ok(run_into(mc, r));
    size_t cb, failed;
    assert_ok(chute_mc_get_status_count(mc, CHUTE_SAMPLE_CALLBACK_FAILED, &cb));
    assert_ok(chute_mc_get_counts(mc, NULL, NULL, &failed));
    assert_int_equal(cb, 3);
    assert_int_equal(failed, 3);
    for (size_t i = 0; i < 3; i++) {
        assert_int_equal(r->st[i], CHUTE_SAMPLE_CALLBACK_FAILED);
        assert_true(isnan(r->x[i]) && isnan(r->t[i]));
        assert_true(isfinite(r->a[i]));
    }
    results_free(r);
    chute_mc_destroy(mc);
    chute_wind_destroy(w);
    fixture_free(&f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_thread_count_invariance),
        cmocka_unit_test(test_single_sample_reproduces_row),
        cmocka_unit_test(test_run_sample_from_threads),
        cmocka_unit_test(test_wind_hook_per_sample_mean),
        cmocka_unit_test(test_wind_hook_on_calm_run),
        cmocka_unit_test(test_wind_hook_failure),
        cmocka_unit_test(test_wind_field_failure),
        cmocka_unit_test(test_progress_reports),
        cmocka_unit_test(test_cancel_from_progress),
        cmocka_unit_test(test_cancel_from_other_thread),
        cmocka_unit_test(test_cancel_stops_sample_in_flight),
        cmocka_unit_test(test_dispersion_proportional_to_psi),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
