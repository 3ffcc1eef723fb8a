/*
 * Fixtures of the Monte Carlo tests (test_mc.c, test_mc_api.c): case P wrapped in a run,
 * result arrays bound to every column, bit comparisons. Header-only (static functions), so
 * each test program stays one source file plus test_util.c.
 */
#ifndef CHUTE_MC_FIXTURE_H
#define CHUTE_MC_FIXTURE_H
#ifndef CHUTE_EXPERIMENTAL
#define CHUTE_EXPERIMENTAL /* the case P fixtures */
#endif
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "test_util.h"

#define DT_TEST 0.01
#define DEG 0.017453292519943295
#define NCOL 5 /* result columns the tests know of (chute_mc_column_count() may grow) */

typedef struct results {
    size_t n;
    double *x, *y, *t, *v, *a;
    int32_t *st;
} results;

static inline results *results_new(size_t n)
{
    results *r = calloc(1, sizeof *r);
    assert_non_null(r);
    r->n = n;
    r->x = malloc(n * sizeof *r->x);
    r->y = malloc(n * sizeof *r->y);
    r->t = malloc(n * sizeof *r->t);
    r->v = malloc(n * sizeof *r->v);
    r->a = malloc(n * sizeof *r->a);
    r->st = malloc(n * sizeof *r->st);
    assert_true(r->x && r->y && r->t && r->v && r->a && r->st);
    return r;
}

static inline void results_free(results *r)
{
    if (!r) return;
    free(r->x), free(r->y), free(r->t), free(r->v), free(r->a), free(r->st);
    free(r);
}

/* The array of column c of r. */
static inline double *results_col(const results *r, int c)
{
    switch (c) {
    case CHUTE_MC_LAND_X: return r->x;
    case CHUTE_MC_LAND_Y: return r->y;
    case CHUTE_MC_LAND_TIME: return r->t;
    case CHUTE_MC_IMPACT_SPEED: return r->v;
    default: return r->a;
    }
}

/* Binds every column of r (capacity r->n, stride 1). */
static inline void bind_results(chute_mc *mc, const results *r)
{
    for (int c = 0; c < NCOL; c++) assert_ok(chute_mc_bind_column(mc, c, results_col(r, c), r->n, 1));
    assert_ok(chute_mc_bind_status(mc, r->st, r->n, 1));
}

static inline int run_into(chute_mc *mc, const results *r)
{
    bind_results(mc, r);
    return chute_mc_run(mc);
}

static inline int results_equal(const results *p, const results *q)
{
    size_t n = p->n;
    return p->n == q->n && memcmp(p->x, q->x, n * sizeof(double)) == 0 &&
           memcmp(p->y, q->y, n * sizeof(double)) == 0 && memcmp(p->t, q->t, n * sizeof(double)) == 0 &&
           memcmp(p->v, q->v, n * sizeof(double)) == 0 && memcmp(p->a, q->a, n * sizeof(double)) == 0 &&
           memcmp(p->st, q->st, n * sizeof(int32_t)) == 0;
}

static inline int same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/* Row i of r equals a run_sample row and status, to the bit. */
static inline int row_equal(const results *r, size_t i, const double row[NCOL], int32_t st)
{
    for (int c = 0; c < NCOL; c++)
        if (!same_bits(results_col(r, c)[i], row[c])) return 0;
    return r->st[i] == st;
}

static inline double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static inline size_t mc_samples(const chute_mc *mc)
{
    size_t n = 0;
    assert_ok(chute_mc_get_samples(mc, &n));
    return n;
}

static inline double mc_step(const chute_mc *mc)
{
    double dt = NAN;
    assert_ok(chute_mc_get_step(mc, &dt));
    return dt;
}

static inline double mc_time_limit(const chute_mc *mc)
{
    double t = NAN;
    assert_ok(chute_mc_get_time_limit(mc, &t));
    return t;
}

/* Case P with canopy `variant` and gusts of `mode`, psi, wrapped in a Monte Carlo run. */
typedef struct fixture {
    chute_wind *wind;
    chute_sim *sim;
    chute_mc *mc;
} fixture;

static inline void fixture_wrap(fixture *f, size_t samples)
{
    char err[256] = "";
    int rc = chute_mc_create(f->sim, f->wind, &f->mc, err, sizeof err);
    if (rc != CHUTE_OK) print_error("chute_mc_create: %s\n", err);
    assert_ok(rc);
    assert_ok(chute_mc_set_samples(f->mc, samples));
    assert_ok(chute_mc_set_step(f->mc, DT_TEST));
    assert_ok(chute_mc_set_seed(f->mc, 20240611));
}

static inline void fixture_make(fixture *f, int variant, int mode, double psi, size_t samples)
{
    assert_ok(chute_case_p_wind_create(mode, psi, &f->wind, NULL, 0));
    assert_ok(chute_case_p_create(variant, f->wind, &f->sim, NULL, 0));
    fixture_wrap(f, samples);
}

/*
 * A short drop for the tests that need many runs (and run under ThreadSanitizer): case P,
 * canopy T1, level release at 150 m at case P's -19.2 m/s, 3-D gusts psi in 50 m zones
 * from 200 m down (examples/quick.yaml). About 8 s of flight, 800 steps.
 */
static inline void fixture_make_short(fixture *f, double psi, size_t samples)
{
    assert_ok(chute_wind_create(&f->wind, NULL, 0));
    assert_ok(chute_wind_set_gust(f->wind, CHUTE_GUST_3D, psi, 50.0, 200.0, 0.0));
    assert_ok(chute_case_p_create(1, NULL, &f->sim, NULL, 0));
    const double pos[3] = {0.0, 0.0, 150.0}, vel[3] = {0.0, 0.0, -19.2};
    assert_ok(chute_sim_set_level_release(f->sim, pos, vel));
    fixture_wrap(f, samples);
}

static inline void fixture_free(fixture *f)
{
    chute_mc_destroy(f->mc);
    chute_sim_destroy(f->sim);
    chute_wind_destroy(f->wind);
}
/* Reference case P (tree T1) in constant air (rho 0.9 kg/m^3, so the terminal speed is one
 * constant) and a steady wind (east, north) m/s, model `model`, its release state moved so the
 * payload is at z0 m (same attitude and velocities): the steady descent of the terrain and
 * geodesy tests. */
static inline chute_sim *chute_test_steady_case_p(int model, double z0, double wind_east, double wind_north)
{
    chute_atmosphere *a;
    assert_ok(chute_atmosphere_create(&a, NULL, 0));
    assert_ok(chute_atmosphere_set_constant(a, 0.9, 260.0, 70000.0));
    chute_wind *w;
    assert_ok(chute_wind_create(&w, NULL, 0));
    assert_ok(chute_wind_set_mean_constant(w, (const double[3]){wind_east, wind_north, 0.0}));
    chute_canopy *cp;
    chute_payload *pl;
    chute_network *nw;
    assert_ok(chute_case_p_canopy_create(1, &cp, NULL, 0));
    assert_ok(chute_case_p_payload_create(&pl, NULL, 0));
    assert_ok(chute_case_p_network_create(&nw, NULL, 0));
    chute_sim *s;
    assert_ok(chute_sim_create(cp, pl, nw, a, w, &s, NULL, 0));
    assert_ok(chute_case_p_set_initial_state(s));
    assert_ok(chute_sim_set_model(s, model));
    double pp[3], pc[3], vp[3], vc[3], qp[4], qc[4], wp[3], wc[3];
    assert_ok(chute_sim_get_payload_state(s, pp, qp, vp, wp));
    assert_ok(chute_sim_get_canopy_state(s, pc, qc, vc, wc));
    double d = z0 - pp[2]; /* case P's state shifted up or down: same attitude and velocities */
    pp[2] += d;
    pc[2] += d;
    assert_ok(chute_sim_set_payload_state(s, pp, qp, vp, wp));
    assert_ok(chute_sim_set_canopy_state(s, pc, qc, vc, wc));
    chute_atmosphere_destroy(a);
    chute_wind_destroy(w);
    chute_canopy_destroy(cp);
    chute_payload_destroy(pl);
    chute_network_destroy(nw);
    return s;
}

#endif
