/*
 * On which thread a Monte Carlo run calls back (lib/mc.c, docs/api.md "Threads"): a run of
 * one thread starts no thread, so its wind field and progress callbacks run on the thread
 * that called chute_mc_run (an FFI host such as Node.js koffi, whose synchronous callbacks
 * must come back on its own thread, deadlocks otherwise); with more threads the wind field
 * is called on the workers and the progress on the caller. Either way the rows are the
 * same bits. tools/test.sh runs this program under ThreadSanitizer as well.
 */
#define _POSIX_C_SOURCE 200809L
#define CHUTE_EXPERIMENTAL
#include <pthread.h>
#include <stdatomic.h>

#include "mc_fixture.h"

/* Who called: the thread the test runs on, and how many calls came from it or another. */
typedef struct thread_probe {
    pthread_t caller;
    atomic_size_t on_caller, elsewhere;
} thread_probe;

static void probe_init(thread_probe *p)
{
    p->caller = pthread_self();
    atomic_init(&p->on_caller, 0);
    atomic_init(&p->elsewhere, 0);
}

static void probe_note(thread_probe *p)
{
    if (pthread_equal(pthread_self(), p->caller))
        atomic_fetch_add(&p->on_caller, 1);
    else
        atomic_fetch_add(&p->elsewhere, 1);
}

/* A mean wind of 3 m/s east turning to 2 m/s north above 100 m: enough to move the landing,
 * so a field that was not called would show in the rows. */
static int field(void *user, double x, double y, double z, double t, double wind[3])
{
    (void)x, (void)y, (void)t;
    probe_note(user);
    wind[0] = z < 100.0 ? 3.0 : 0.0;
    wind[1] = z < 100.0 ? 0.0 : 2.0;
    wind[2] = 0.0;
    return 0;
}

typedef struct progress_probe {
    thread_probe threads;
    int calls, calls_before_first_done;
    size_t cancel_when_done; /* return 1 once done >= this (0 = never) */
    size_t done_at_cancel;
} progress_probe;

static int progress(void *user, size_t done, size_t total)
{
    progress_probe *p = user;
    (void)total;
    probe_note(&p->threads);
    p->calls++;
    if (done == 0) p->calls_before_first_done++;
    if (p->cancel_when_done && done >= p->cancel_when_done && !p->done_at_cancel) {
        p->done_at_cancel = done;
        return 1;
    }
    return 0;
}

/* The short drop of fixture_make_short with the field as its mean wind. */
static chute_mc *field_run(fixture *f, chute_wind **w, thread_probe *wp, size_t n)
{
    fixture_make_short(f, 6.0, n);
    assert_ok(chute_wind_clone(f->wind, w, NULL, 0));
    assert_ok(chute_wind_set_mean_field(*w, field, wp));
    chute_mc *mc = NULL;
    assert_ok(chute_mc_create(f->sim, *w, &mc, NULL, 0));
    assert_ok(chute_mc_set_samples(mc, n));
    assert_ok(chute_mc_set_step(mc, DT_TEST));
    assert_ok(chute_mc_set_seed(mc, 20240611));
    return mc;
}

/* threads = 1: every wind field and progress call on the caller; threads = 3: the field on
 * the workers only, the progress still on the caller; the rows equal, to the bit, and equal
 * chute_mc_run_sample's. */
static void test_one_thread_calls_back_on_caller(void **state)
{
    (void)state;
    const size_t n = 5;
    fixture f;
    chute_wind *w = NULL;
    thread_probe wp;
    probe_init(&wp);
    chute_mc *mc = field_run(&f, &w, &wp, n);
    progress_probe pp;
    memset(&pp, 0, sizeof pp);
    probe_init(&pp.threads);
    assert_ok(chute_mc_set_progress(mc, progress, &pp, 0.0));

    results *one = results_new(n), *three = results_new(n);
    assert_ok(chute_mc_set_threads(mc, 1));
    assert_ok(run_into(mc, one));
    size_t c1 = atomic_load(&wp.on_caller);
    printf("  1 thread: %zu wind field calls on the caller, %zu elsewhere; %d progress calls\n", c1,
           atomic_load(&wp.elsewhere), pp.calls);
    assert_true(c1 > 1000 * n);            /* ~800 steps x 4 stages per sample */
    assert_int_equal(atomic_load(&wp.elsewhere), 0);
    assert_true(pp.calls >= 1);            /* at least the final report */
    assert_int_equal(atomic_load(&pp.threads.elsewhere), 0);

    probe_init(&wp);
    memset(&pp, 0, sizeof pp);
    probe_init(&pp.threads);
    assert_ok(chute_mc_set_threads(mc, 3));
    assert_ok(run_into(mc, three));
    printf("  3 threads: %zu wind field calls on the caller, %zu on workers\n", atomic_load(&wp.on_caller),
           atomic_load(&wp.elsewhere));
    assert_int_equal(atomic_load(&wp.on_caller), 0);
    assert_true(atomic_load(&wp.elsewhere) > 1000 * n);
    assert_true(pp.calls >= 1);
    assert_int_equal(atomic_load(&pp.threads.elsewhere), 0);

    assert_true(results_equal(one, three));
    for (size_t i = 0; i < n; i++) {
        assert_int_equal(one->st[i], CHUTE_SAMPLE_OK);
        double row[NCOL];
        int32_t st;
        assert_ok(chute_mc_run_sample(mc, i, row, NCOL, &st, NULL, 0));
        assert_true(row_equal(one, i, row, st));
    }
    /* The field moved the landings: a calm run lands elsewhere. */
    results *calm = results_new(n);
    assert_ok(chute_mc_set_threads(f.mc, 1));
    assert_ok(run_into(f.mc, calm));
    for (size_t i = 0; i < n; i++) assert_true(fabs(calm->x[i] - one->x[i]) > 1.0);
    results_free(one), results_free(three), results_free(calm);
    chute_mc_destroy(mc);
    chute_wind_destroy(w);
    fixture_free(&f);
}

/* A 1-thread run reports progress from inside a long sample (a host's progress bar moves
 * during case P's 55 s descent), and a cancel from its progress callback stops it at the
 * sample in flight: exactly the samples finished by then are kept, each a full run's row. */
static void test_one_thread_progress_and_cancel(void **state)
{
    (void)state;
    fixture f;
    fixture_make(&f, 1, CHUTE_GUST_2D, 8.0, 1);
    assert_ok(chute_mc_set_threads(f.mc, 1));
    progress_probe pp;
    memset(&pp, 0, sizeof pp);
    probe_init(&pp.threads);
    assert_ok(chute_mc_set_progress(f.mc, progress, &pp, 0.0));
    results *r = results_new(1);
    assert_ok(run_into(f.mc, r));
    printf("  one case P sample: %d progress reports, %d of them before it finished\n", pp.calls,
           pp.calls_before_first_done);
    /* ~5500 steps polled every 64: ~86 polls, each reporting when 1 ms has passed; a sample
     * takes tens of ms, so a report before its end is certain on any machine. */
    assert_true(pp.calls_before_first_done >= 1);
    assert_int_equal(atomic_load(&pp.threads.elsewhere), 0);
    results_free(r);
    fixture_free(&f);

    const size_t n = 8;
    fixture_make_short(&f, 8.0, n);
    results *full = results_new(n), *part = results_new(n);
    assert_ok(chute_mc_set_threads(f.mc, 3));
    assert_ok(run_into(f.mc, full));
    assert_ok(chute_mc_set_threads(f.mc, 1));
    memset(&pp, 0, sizeof pp);
    probe_init(&pp.threads);
    pp.cancel_when_done = 3;
    assert_ok(chute_mc_set_progress(f.mc, progress, &pp, 0.0));
    assert_status(run_into(f.mc, part), CHUTE_E_CANCELLED);
    assert_contains(chute_mc_last_error(f.mc), "cancel");
    size_t fin, ok, not_run;
    assert_ok(chute_mc_get_counts(f.mc, &fin, &ok, NULL));
    assert_ok(chute_mc_get_status_count(f.mc, CHUTE_SAMPLE_NOT_RUN, &not_run));
    /* One thread runs the samples in index order: the cancel comes with 3 done and stops
     * the fourth in flight (or before it starts). */
    assert_int_equal(pp.done_at_cancel, 3);
    assert_int_equal(fin, 3);
    assert_int_equal(ok, 3);
    assert_int_equal(not_run, n - 3);
    for (size_t i = 0; i < n; i++) {
        if (i < 3) {
            assert_int_equal(part->st[i], full->st[i]);
            assert_true(same_bits(part->x[i], full->x[i]) && same_bits(part->y[i], full->y[i]));
            assert_true(same_bits(part->t[i], full->t[i]));
        } else {
            assert_int_equal(part->st[i], CHUTE_SAMPLE_NOT_RUN);
            assert_true(isnan(part->x[i]));
        }
    }
    /* The request ended with the run: the next 1-thread run is complete and equal. */
    assert_ok(chute_mc_set_progress(f.mc, NULL, NULL, 0.1));
    assert_ok(run_into(f.mc, part));
    assert_true(results_equal(part, full));
    results_free(full), results_free(part);
    fixture_free(&f);
}

typedef struct canceller {
    chute_mc *mc;
    atomic_int *started;
} canceller;

static int note_started(void *user, size_t done, size_t total)
{
    (void)done, (void)total;
    atomic_store((atomic_int *)user, 1);
    return 0;
}

static void *cancel_later(void *arg)
{
    canceller *c = arg;
    while (!atomic_load(c->started)) nanosleep(&(struct timespec){0, 1000000L}, NULL);
    chute_mc_cancel(c->mc);
    return NULL;
}

/* chute_mc_cancel from another thread stops a 1-thread run as it stops a threaded one. */
static void test_one_thread_cancel_from_other_thread(void **state)
{
    (void)state;
    const size_t n = 200; /* far more than run between the first report and the cancel */
    fixture f;
    fixture_make_short(&f, 8.0, n);
    assert_ok(chute_mc_set_threads(f.mc, 1));
    atomic_int started;
    atomic_init(&started, 0);
    assert_ok(chute_mc_set_progress(f.mc, note_started, &started, 0.0));
    canceller c = {f.mc, &started};
    pthread_t th;
    assert_int_equal(pthread_create(&th, NULL, cancel_later, &c), 0);
    results *part = results_new(n);
    int rc = run_into(f.mc, part);
    pthread_join(th, NULL);
    assert_status(rc, CHUTE_E_CANCELLED);
    size_t fin;
    assert_ok(chute_mc_get_counts(f.mc, &fin, NULL, NULL));
    assert_true(fin < n / 2);
    for (size_t i = 0; i < n; i++) assert_int_equal(part->st[i] == CHUTE_SAMPLE_NOT_RUN, i >= fin);
    results_free(part);
    fixture_free(&f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_one_thread_calls_back_on_caller),
        cmocka_unit_test(test_one_thread_progress_and_cancel),
        cmocka_unit_test(test_one_thread_cancel_from_other_thread),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
