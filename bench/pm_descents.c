/*
 * pm_descents - the 3-DOF descent alone (issue 12, docs/performance.md "The two models"):
 * case P T1 from 1000 m in 3-DOF, gust draws (1, r) for r = 0 .. draws-1 as bench_modes,
 * each descent timed around chute_sim_run_to_landing only; prints the median over the draws
 * (the smallest of `rounds` medians: the least disturbed by other processes) and the mean
 * steps and evaluations.
 *
 *   pm_descents [draws=201 [rounds=7 [wind=2]]]     wind: 0 calm, 1 steady 5 m/s, 2 3-D gusts psi 8
 *
 * Instructions per descent, repeatable (divide the count by draws):
 *   valgrind --tool=callgrind --toggle-collect=chute_sim_run_to_landing ./build/bench/pm_descents 100 1
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define CHUTE_EXPERIMENTAL /* the case P fixtures */
#include "chute/chute.h"
#include "bench_util.h"

static void die(const char *what, const char *why)
{
    fprintf(stderr, "pm_descents: %s: %s\n", what, why);
    exit(1);
}

int main(int argc, char **argv)
{
    int draws = argc > 1 ? atoi(argv[1]) : 201, rounds = argc > 2 ? atoi(argv[2]) : 7;
    int sc = argc > 3 ? atoi(argv[3]) : 2;
    if (draws < 1 || rounds < 1 || sc < 0 || sc > 2) {
        fprintf(stderr, "usage: %s [draws >= 1 [rounds >= 1 [wind 0|1|2]]]\n", argv[0]);
        return 2;
    }
    char err[256] = "";
    chute_wind *w = NULL;
    if (sc == 1) {
        const double east[3] = {5.0, 0.0, 0.0};
        if (chute_wind_create(&w, err, sizeof err) != CHUTE_OK || chute_wind_set_mean_constant(w, east) != CHUTE_OK)
            die("wind", err);
    } else if (sc == 2 && chute_case_p_wind_create(CHUTE_GUST_3D, 8.0, &w, err, sizeof err) != CHUTE_OK) {
        die("wind", err);
    }
    double *wall = malloc((size_t)draws * sizeof *wall), best = HUGE_VAL;
    if (!wall) die("memory", "out of memory");
    uint64_t steps = 0, evals = 0;
    for (int k = 0; k < rounds; k++) {
        for (int r = 0; r < draws; r++) {
            chute_sim *s = NULL;
            if (sc == 2 && chute_wind_draw(w, 1, (uint64_t)r) != CHUTE_OK) die("draw", "failed");
            if (chute_case_p_create(1, w, &s, err, sizeof err) != CHUTE_OK) die("case P", err);
            if (chute_sim_set_model(s, CHUTE_MODEL_3DOF) != CHUTE_OK) die("model", chute_sim_last_error(s));
            double t0 = bench_now_s();
            int rc = chute_sim_run_to_landing(s, 0.01, 1000.0);
            wall[r] = bench_now_s() - t0;
            if (rc != CHUTE_OK) die("descent", chute_sim_last_error(s));
            if (k == 0) {
                uint64_t a = 0, b = 0;
                chute_sim_get_counter(s, CHUTE_COUNTER_STEPS, &a);
                chute_sim_get_counter(s, CHUTE_COUNTER_RHS_EVALUATIONS, &b);
                steps += a;
                evals += b;
            }
            chute_sim_destroy(s);
        }
        double med = bench_median(wall, draws);
        if (med < best) best = med;
    }
    static const char *const name[3] = {"calm", "steady wind 5 m/s", "3-D gusts psi 8"};
    printf("3-DOF case P, %s, %d draws: %.2f us/descent (least of %d medians), %.1f steps, %.1f RHS evals\n",
           name[sc], draws, 1e6 * best, rounds, (double)steps / draws, (double)evals / draws);
    free(wall);
    chute_wind_destroy(w);
    return 0;
}
