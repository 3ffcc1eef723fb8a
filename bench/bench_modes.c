/*
 * bench_modes - what a user gets from each model (issue 12): for the 3-DOF point mass and the
 * 6-DOF system, on reference case P (canopy T1, release at 1000 m),
 *   - the time per descent in calm air, in a steady 5 m/s wind and in 3-D gusts psi = 8 m/s
 *     (median of repeats; gusts: a new draw for each repeat, the same draws for both models),
 *   - Monte Carlo samples per second (3-D gusts psi = 8, chute_mc_run) on 1 and 2 threads,
 *   - the landing difference between the models, sample by sample, over the first samples
 *     of that run (median, rms, 95th percentile, largest).
 *
 *   bench_modes [repeats6 [mc3 [mc6 [diff]]]]
 *     defaults: 5 repeats of the 6-DOF descents (the 3-DOF gets 40 x as many), 20000 3-DOF
 *     and 100 6-DOF Monte Carlo samples, 200 samples compared.
 *
 * Not a test: it prints tables. Times are CLOCK_MONOTONIC medians on a shared machine.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define CHUTE_EXPERIMENTAL /* the case P fixtures */
#include "chute/chute.h"
#include "bench_util.h"

static const char *const model_label[2] = {"6-DOF", "3-DOF"};

static void die(const char *what, const char *why)
{
    fprintf(stderr, "bench_modes: %s: %s\n", what, why);
    exit(1);
}

/* The wind of a scenario: 0 calm, 1 steady 5 m/s east, 2 case P's 3-D gusts psi = 8. */
static chute_wind *scenario_wind(int sc)
{
    chute_wind *w = NULL;
    char err[256] = "";
    if (sc == 0) return NULL;
    if (sc == 1) {
        const double east[3] = {5.0, 0.0, 0.0};
        if (chute_wind_create(&w, err, sizeof err) != CHUTE_OK || chute_wind_set_mean_constant(w, east) != CHUTE_OK)
            die("wind", err);
        return w;
    }
    if (chute_case_p_wind_create(CHUTE_GUST_3D, 8.0, &w, err, sizeof err) != CHUTE_OK) die("wind", err);
    return w;
}

/* Median wall time of one descent (s); *steps and *evals of the last one. */
static double time_descent(int model, int sc, int repeats, uint64_t *steps, uint64_t *evals)
{
    double *wall = malloc((size_t)repeats * sizeof *wall);
    if (!wall) die("memory", "out of memory");
    chute_wind *w = scenario_wind(sc);
    for (int r = 0; r < repeats; r++) {
        char err[256] = "";
        chute_sim *s = NULL;
        if (w && sc == 2 && chute_wind_draw(w, 1, (uint64_t)r) != CHUTE_OK) die("draw", "failed");
        if (chute_case_p_create(1, w, &s, err, sizeof err) != CHUTE_OK) die("case P", err);
        if (chute_sim_set_model(s, model) != CHUTE_OK) die("model", chute_sim_last_error(s));
        double t0 = bench_now_s();
        int rc = chute_sim_run_to_landing(s, 0.01, 1000.0);
        wall[r] = bench_now_s() - t0;
        if (rc != CHUTE_OK) die("descent", chute_sim_last_error(s));
        chute_sim_get_counter(s, CHUTE_COUNTER_STEPS, steps);
        chute_sim_get_counter(s, CHUTE_COUNTER_RHS_EVALUATIONS, evals);
        chute_sim_destroy(s);
    }
    chute_wind_destroy(w);
    double med = bench_median(wall, repeats);
    free(wall);
    return med;
}

typedef struct mc_out {
    double rate[2]; /* samples/s on 1 and 2 threads */
    double *x, *y;
    size_t n;
} mc_out;

/* chute_mc_run of n samples of case P T1 in 3-D gusts psi 8 (seed 1) on 1 and 2 threads. */
static void run_mc(int model, size_t n, mc_out *o)
{
    chute_wind *w = scenario_wind(2);
    chute_sim *s = NULL;
    chute_mc *mc = NULL;
    char err[256] = "";
    if (chute_case_p_create(1, w, &s, err, sizeof err) != CHUTE_OK) die("case P", err);
    if (chute_sim_set_model(s, model) != CHUTE_OK) die("model", chute_sim_last_error(s));
    if (chute_mc_create(s, w, &mc, err, sizeof err) != CHUTE_OK) die("mc", err);
    o->n = n;
    o->x = malloc(n * sizeof *o->x);
    o->y = malloc(n * sizeof *o->y);
    int32_t *st = malloc(n * sizeof *st);
    if (!o->x || !o->y || !st) die("memory", "out of memory");
    if (chute_mc_set_samples(mc, n) != CHUTE_OK || chute_mc_set_seed(mc, 1) != CHUTE_OK ||
        chute_mc_bind_column(mc, CHUTE_MC_LAND_X, o->x, n, 1) != CHUTE_OK ||
        chute_mc_bind_column(mc, CHUTE_MC_LAND_Y, o->y, n, 1) != CHUTE_OK ||
        chute_mc_bind_status(mc, st, n, 1) != CHUTE_OK)
        die("mc", chute_mc_last_error(mc));
    for (int k = 0; k < 2; k++) {
        chute_mc_set_threads(mc, k + 1);
        double t0 = bench_now_s();
        if (chute_mc_run(mc) != CHUTE_OK) die("mc run", chute_mc_last_error(mc));
        o->rate[k] = (double)n / (bench_now_s() - t0);
        size_t ok = 0;
        chute_mc_get_counts(mc, NULL, &ok, NULL);
        if (ok != n) die("mc run", "samples failed");
    }
    free(st);
    chute_mc_destroy(mc);
    chute_sim_destroy(s);
    chute_wind_destroy(w);
}

int main(int argc, char **argv)
{
    int rep6 = argc > 1 ? atoi(argv[1]) : 5;
    long mc3 = argc > 2 ? atol(argv[2]) : 20000, mc6 = argc > 3 ? atol(argv[3]) : 100;
    long ndiff = argc > 4 ? atol(argv[4]) : 200;
    if (rep6 < 1 || mc3 < 2 || mc6 < 2 || ndiff < 1) {
        fprintf(stderr, "usage: %s [repeats6 >= 1 [mc3 >= 2 [mc6 >= 2 [diff >= 1]]]]\n", argv[0]);
        return 2;
    }
    printf("libchute %s, bench_modes: case P, canopy T1, release at 1000 m; %ld online processors\n\n",
           chute_version(), sysconf(_SC_NPROCESSORS_ONLN));
    static const char *const sc_name[3] = {"calm", "steady wind 5 m/s", "3-D gusts psi 8"};
    printf("%-20s %-6s %8s %12s %8s %10s\n", "descent", "model", "repeats", "us/descent", "steps", "RHS evals");
    for (int sc = 0; sc < 3; sc++) {
        for (int m = 1; m >= 0; m--) {
            int rep = m == CHUTE_MODEL_3DOF ? 40 * rep6 + 1 : rep6;
            uint64_t steps = 0, evals = 0;
            double t = time_descent(m, sc, rep, &steps, &evals);
            printf("%-20s %-6s %8d %12.1f %8llu %10llu\n", sc_name[sc], model_label[m], rep, 1e6 * t,
                   (unsigned long long)steps, (unsigned long long)evals);
        }
    }

    mc_out o[2];
    size_t nmc[2] = {(size_t)mc6, (size_t)mc3};
    for (int m = 1; m >= 0; m--) run_mc(m, nmc[m], &o[m]);
    printf("\nMonte Carlo, 3-D gusts psi 8 (chute_mc_run, seed 1)\n%-6s %9s %14s %14s %10s %16s\n", "model", "samples",
           "1 thread /s", "2 threads /s", "speed-up", "1e6 on 2 threads");
    for (int m = 1; m >= 0; m--)
        printf("%-6s %9zu %14.1f %14.1f %10.2f %14.1f s\n", model_label[m], nmc[m], o[m].rate[0], o[m].rate[1],
               o[m].rate[1] / o[m].rate[0], 1e6 / o[m].rate[1]);

    size_t nd = (size_t)ndiff;
    if (nd > o[0].n) nd = o[0].n;
    if (nd > o[1].n) nd = o[1].n;
    double *d = malloc(nd * sizeof *d), ss = 0.0, sdx = 0.0, sdy = 0.0;
    if (!d) die("memory", "out of memory");
    for (size_t i = 0; i < nd; i++) {
        double dx = o[1].x[i] - o[0].x[i], dy = o[1].y[i] - o[0].y[i];
        d[i] = hypot(dx, dy);
        ss += d[i] * d[i];
        sdx += dx;
        sdy += dy;
    }
    qsort(d, nd, sizeof *d, bench_cmp_double);
    printf("\nLanding 3-DOF minus 6-DOF, same samples (first %zu): mean (%.3f, %.3f) m, |d| median %.3f m, rms "
           "%.3f m, 95%% %.3f m, max %.3f m\n",
           nd, sdx / (double)nd, sdy / (double)nd, d[nd / 2], sqrt(ss / (double)nd), d[(size_t)(0.95 * (double)(nd - 1))],
           d[nd - 1]);
    free(d);
    for (int m = 0; m < 2; m++) free(o[m].x), free(o[m].y);
    return 0;
}
