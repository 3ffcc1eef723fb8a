/*
 * bench_rosenbrock - the 6-DOF integrators side by side on reference case P (canopy T1..T3,
 * release at 1000 m): RK4 at its default 0.01 s and the Rosenbrock-W integrator at its auto
 * grid (chute_sim_set_integrator).
 *
 *   bench_rosenbrock [repeats]      time per descent (median of repeats, default 5), steps,
 *                                   RHS evaluations, Jacobians, rejected steps, calm / 5 m/s
 *                                   wind / 2-D / 3-D gusts psi = 8 (seed 1), both integrators
 *   bench_rosenbrock validate       the validation table of docs/validation.md: T1-T3 x calm,
 *                                   wind, 2-D, 3-D gusts, each integrator against RK4 at 1 ms
 *   bench_rosenbrock one rk4|rosenbrock [variant [scenario]]
 *                                   one descent and nothing else, for valgrind --tool=callgrind
 *                                   (bench/rosenbrock_callgrind.sh runs both, prints the ratio)
 *
 * Not a test: it prints tables. Times are CLOCK_MONOTONIC medians on a shared machine;
 * instruction counts (callgrind) are the figure to compare.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define CHUTE_EXPERIMENTAL /* the case P fixtures */
#include "chute/chute.h"

static const char *const scen_label[4] = {"calm", "wind 5 m/s", "2-D gusts", "3-D gusts"};

static void die(const char *what, const char *why)
{
    fprintf(stderr, "bench_rosenbrock: %s: %s\n", what, why);
    exit(1);
}

static chute_sim *make(int variant, int sc, int integrator)
{
    chute_wind *w = NULL;
    char err[256] = "";
    if (sc == 1) {
        const double east[3] = {5.0, 0.0, 0.0};
        if (chute_wind_create(&w, err, sizeof err) != CHUTE_OK || chute_wind_set_mean_constant(w, east) != CHUTE_OK)
            die("wind", err);
    } else if (sc >= 2 &&
               chute_case_p_wind_create(sc == 2 ? CHUTE_GUST_2D : CHUTE_GUST_3D, 8.0, &w, err, sizeof err) != CHUTE_OK) {
        die("wind", err);
    }
    chute_sim *s = NULL;
    if (chute_case_p_create(variant, w, &s, err, sizeof err) != CHUTE_OK) die("case P", err);
    chute_wind_destroy(w);
    if (sc >= 2 && chute_sim_draw_wind(s, 1, 0) != CHUTE_OK) die("draw", chute_sim_last_error(s));
    if (chute_sim_set_integrator(s, integrator) != CHUTE_OK) die("integrator", chute_sim_last_error(s));
    return s;
}

typedef struct result {
    double x, y, t, peak, alpha, seconds;
    uint64_t steps, rhs, jac, rejected;
} result;

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static result descend(int variant, int sc, int integrator, double dt)
{
    chute_sim *s = make(variant, sc, integrator);
    result r;
    double t0 = now();
    if (chute_sim_run_to_landing(s, dt, 600.0) != CHUTE_OK) die("run", chute_sim_last_error(s));
    r.seconds = now() - t0;
    double p[3];
    chute_sim_get_landing(s, &r.t, p, NULL);
    r.x = p[0], r.y = p[1];
    chute_sim_get_peak(s, CHUTE_PEAK_RISER_TENSION, &r.peak, NULL, NULL);
    chute_sim_get_max_alpha(s, &r.alpha);
    chute_sim_get_counter(s, CHUTE_COUNTER_STEPS, &r.steps);
    chute_sim_get_counter(s, CHUTE_COUNTER_RHS_EVALUATIONS, &r.rhs);
    chute_sim_get_rosenbrock_stats(s, &r.rejected, &r.jac);
    chute_sim_destroy(s);
    return r;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void timing(int repeats)
{
    printf("case P T1, one descent per run, median of %d (ms); steps, RHS evaluations, Jacobians, rejected\n",
           repeats);
    printf("%-11s | %-10s %8s %7s %7s %6s %4s | %s\n", "scenario", "integrator", "ms", "steps", "rhs", "jac", "rej",
           "rhs+jac vs RK4");
    for (int sc = 0; sc < 4; sc++) {
        double base = 0.0;
        for (int it = 0; it < 2; it++) {
            double ms[64];
            result r = {0};
            int n = repeats < 64 ? repeats : 64;
            for (int k = 0; k < n; k++) {
                r = descend(1, sc, it, it ? CHUTE_ROSENBROCK_AUTO_GRID_S : 0.01);
                ms[k] = 1e3 * r.seconds;
            }
            qsort(ms, (size_t)n, sizeof *ms, cmp);
            double work = (double)(r.rhs + r.jac); /* a Jacobian costs about one evaluation */
            if (!it) base = work;
            printf("%-11s | %-10s %8.2f %7llu %7llu %6llu %4llu | %.2f\n", scen_label[sc], it ? "rosenbrock" : "rk4",
                   ms[n / 2], (unsigned long long)r.steps, (unsigned long long)r.rhs, (unsigned long long)r.jac,
                   (unsigned long long)r.rejected, work / base);
        }
    }
}

static void validate(void)
{
    printf("| case | scenario | integrator | landing vs RK4 1 ms (mm) | t_land (ms) | peak riser (%%) | max alpha (deg) "
           "| steps |\n|---|---|---|---|---|---|---|---|\n");
    for (int v = 1; v <= 3; v++)
        for (int sc = 0; sc < 4; sc++) {
            result ref = descend(v, sc, CHUTE_INTEGRATOR_RK4, 0.001);
            for (int it = 0; it < 2; it++) {
                result r = descend(v, sc, it, it ? CHUTE_ROSENBROCK_AUTO_GRID_S : 0.01);
                printf("| T%d | %s | %s | %.2f | %+.3f | %+.3f | %+.4f | %llu |\n", v, scen_label[sc],
                       it ? "rosenbrock (grid 0.05 s)" : "rk4 0.01 s", 1e3 * hypot(r.x - ref.x, r.y - ref.y),
                       1e3 * (r.t - ref.t), 100.0 * (r.peak / ref.peak - 1.0), r.alpha - ref.alpha,
                       (unsigned long long)r.steps);
            }
        }
}

int main(int argc, char **argv)
{
    if (argc > 1 && strcmp(argv[1], "validate") == 0) {
        validate();
        return 0;
    }
    if (argc > 2 && strcmp(argv[1], "one") == 0) {
        int it = strcmp(argv[2], "rosenbrock") == 0 ? CHUTE_INTEGRATOR_ROSENBROCK : CHUTE_INTEGRATOR_RK4;
        int variant = argc > 3 ? atoi(argv[3]) : 1, sc = argc > 4 ? atoi(argv[4]) : 3;
        if (variant < 1 || variant > 3 || sc < 0 || sc > 3) die("usage", "one rk4|rosenbrock [1..3 [0..3]]");
        result r = descend(variant, sc, it, it ? CHUTE_ROSENBROCK_AUTO_GRID_S : 0.01);
        printf("%s T%d %s: landing (%.4f, %.4f) m at %.4f s, %llu steps, %llu rhs, %llu jacobians\n", argv[2], variant,
               scen_label[sc], r.x, r.y, r.t, (unsigned long long)r.steps, (unsigned long long)r.rhs,
               (unsigned long long)r.jac);
        return 0;
    }
    timing(argc > 1 ? atoi(argv[1]) : 5);
    return 0;
}
