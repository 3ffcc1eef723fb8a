/*
 * Tests of the massless confluence-point solver (lib/solve/confluence.c; paper Eqs. 17-21, the
 * conventions of docs/reference-cases.md: tension-only lines, T = f(L - L0) for L > L0).
 *
 * Without damping the balance sum_i T_i u_i = 0 (Eq. 21) is the stationarity condition of the
 * convex strain energy Phi(x) = sum_i E_i(|a_i - x| - L0_i), so the reference here is an
 * independent derivative-free minimiser of Phi (Nelder-Mead with restarts, Phi summed in long
 * double), and, for the geometries built with a known balance, that balance itself. Forces
 * (per-line tension vectors T_i u_i) are compared rather than positions: they are unique even
 * where the position is not (a fully slack network balances anywhere in its slack region).
 *
 * Geometries come from a fixed-seed SplitMix64 generator defined here, so every run sees the
 * same cases. Tensions are recomputed in the test from its own reading of Eq. 17 and of the
 * piecewise-linear law (tension_ref), not with chute_i_line_tension.
 *
 * Tests: random networks against brute force (fully taut, partly slack, fully slack built on
 * purpose, plus random lengths), from the centroid and from 30 m away; case P's symmetric
 * balance against bisection; warm starts (plain, centroid-shifted, chute_i_confluence_predict);
 * line laws against brute force and chute_i_line_energy against trapezoids. Damping,
 * robustness and what a solve reports: test_confluence_damping.c. Failing random cases are
 * printed with their full inputs before the final assertion.
 */
#include "confluence_fixture.h"

/* ------------------------------------------------------------------------------------ */
/* Strain energy and the brute-force minimiser                                            */

/* Phi in long double for linear lines (64-bit mantissa: the minimiser resolves the minimum
 * about 45 times finer than with a double sum); law lines use chute_i_line_energy. */
static long double phi(const problem *p, const double x[3])
{
    long double s = 0.0L;
    for (size_t i = 0; i < p->n; i++) {
        const chute_i_line *l = &p->line[i];
        long double d0 = (long double)p->cl[i].end[0] - x[0], d1 = (long double)p->cl[i].end[1] - x[1],
                    d2 = (long double)p->cl[i].end[2] - x[2];
        long double e = sqrtl(d0 * d0 + d1 * d1 + d2 * d2) - l->L0;
        if (l->law.n) s += chute_i_line_energy(l, (double)e);
        else if (e > 0.0L) s += 0.5L * l->k * e * e;
    }
    return s;
}

static long double nm_evals;

/* One Nelder-Mead run (standard coefficients 1, 2, 0.5, 0.5) from x with an axis-aligned
 * simplex of edge `step`; x gets the best vertex. Stops when the simplex has collapsed to a few
 * ulp, when the best value is 0 (Phi >= 0: a global minimum), or after max_evals. */
static long double nelder_mead(const problem *p, double x[3], double step, int max_evals)
{
    double v[4][3];
    long double fv[4];
    for (int i = 0; i < 4; i++) {
        memcpy(v[i], x, sizeof v[i]);
        if (i) v[i][i - 1] += step;
        fv[i] = phi(p, v[i]);
    }
    int evals = 4;
    for (;;) {
        /* sort: v[0] best ... v[3] worst */
        for (int i = 1; i < 4; i++)
            for (int j = i; j > 0 && fv[j] < fv[j - 1]; j--) {
                double t[3];
                memcpy(t, v[j], sizeof t);
                memcpy(v[j], v[j - 1], sizeof t);
                memcpy(v[j - 1], t, sizeof t);
                long double tf = fv[j];
                fv[j] = fv[j - 1];
                fv[j - 1] = tf;
            }
        double size = 0.0;
        for (int i = 1; i < 4; i++)
            for (int k = 0; k < 3; k++) size = fmax(size, fabs(v[i][k] - v[0][k]));
        if (fv[0] == 0.0L || size <= 4.0 * DBL_EPSILON * (1.0 + norm3(v[0])) || evals >= max_evals) break;
        double c[3], xr[3], xe[3], xc[3];
        for (int k = 0; k < 3; k++) c[k] = (v[0][k] + v[1][k] + v[2][k]) / 3.0;
        for (int k = 0; k < 3; k++) xr[k] = c[k] + (c[k] - v[3][k]);
        long double fr = phi(p, xr);
        evals++;
        if (fr < fv[0]) {
            for (int k = 0; k < 3; k++) xe[k] = c[k] + 2.0 * (c[k] - v[3][k]);
            long double fe = phi(p, xe);
            evals++;
            if (fe < fr) {
                memcpy(v[3], xe, sizeof xe);
                fv[3] = fe;
            } else {
                memcpy(v[3], xr, sizeof xr);
                fv[3] = fr;
            }
            continue;
        }
        if (fr < fv[2]) {
            memcpy(v[3], xr, sizeof xr);
            fv[3] = fr;
            continue;
        }
        int outside = fr < fv[3];
        for (int k = 0; k < 3; k++) xc[k] = outside ? c[k] + 0.5 * (xr[k] - c[k]) : c[k] + 0.5 * (v[3][k] - c[k]);
        long double fc = phi(p, xc);
        evals++;
        if (outside ? fc <= fr : fc < fv[3]) {
            memcpy(v[3], xc, sizeof xc);
            fv[3] = fc;
            continue;
        }
        for (int i = 1; i < 4; i++) {
            for (int k = 0; k < 3; k++) v[i][k] = v[0][k] + 0.5 * (v[i][k] - v[0][k]);
            fv[i] = phi(p, v[i]);
            evals++;
        }
    }
    nm_evals += evals;
    memcpy(x, v[0], sizeof v[0]);
    return fv[0];
}

/* Nelder-Mead from the centroid of the ends with a 1 m simplex, then restarts with fresh small
 * simplices (which undo any premature collapse) until a restart no longer improves Phi. */
static void brute_force(const problem *p, double x[3])
{
    centroid(p, x);
    long double fb = nelder_mead(p, x, 1.0, 20000);
    for (int r = 0; r < 30 && fb > 0.0L; r++) {
        double xn[3];
        memcpy(xn, x, sizeof xn);
        long double f = nelder_mead(p, xn, r < 2 ? 1e-2 : 1e-4, 20000);
        if (!(f < fb)) break;
        fb = f;
        memcpy(x, xn, sizeof xn);
    }
}

/* ------------------------------------------------------------------------------------ */
/* 1. Random geometries against brute force                                              */

typedef struct iter_stats {
    long sum;
    int max, count;
} iter_stats;

static void iter_add(iter_stats *s, int it)
{
    s->sum += it;
    s->count++;
    if (it > s->max) s->max = it;
}

static double iter_mean(const iter_stats *s) { return s->count ? (double)s->sum / s->count : 0.0; }

/* Failures are counted and the first few printed, so that one run shows every kind of
 * disagreement; the test asserts at the end that there were none. */
enum { F_COLD, F_FAR, F_REGIME, F_BRUTE, F_STARTS, F_TRUTH, F_RESID, F_COUNT };
static const char *const FAIL_NAME[F_COUNT] = {"cold-start status", "far-start status", "regime",
                                               "vs brute force",    "cold vs far",      "vs constructed",
                                               "residual"};

static void run_random_suite(int use_laws, uint64_t seed, const int counts[R_COUNT], double rel_tol, double abs_tol)
{
    rng r = {seed};
    int regime[R_COUNT][R_COUNT] = {{0}}; /* [generated kind][solved regime] */
    int fails[F_COUNT] = {0}, total = 0;
    iter_stats cold = {0}, far = {0};
    /* worst gap over its allowance (<= 1 passes), and worst gap / Tmax where Tmax >= 1 N */
    double worst_bf = 0.0, worst_far = 0.0, worst_truth = 0.0, rel_bf = 0.0, rel_far = 0.0, rel_truth = 0.0;
    double worst_res = 0.0, worst_x = 0.0, worst_phi = 0.0;
    int beyond_table = 0;
    nm_evals = 0;
#define FAIL(f, a, b, x0)                                                        \
    do {                                                                         \
        if (fails[f]++ < 3) report_case(FAIL_NAME[f], kind, c, &p, x0, a, b);    \
    } while (0)
    for (int kind = 0; kind < R_COUNT; kind++)
        for (int c = 0; c < counts[kind]; c++) {
            problem p;
            gen_problem(&r, kind, use_laws, &p);
            total++;
            double xc[3], xf[3], xb[3], dir[3], xc0[3], xf0[3];
            chute_i_conf_stats st, sf;
            centroid(&p, xc);
            rng_unit(&r, dir);
            for (int k = 0; k < 3; k++) xf[k] = xc[k] + 30.0 * dir[k];
            memcpy(xc0, xc, sizeof xc);
            memcpy(xf0, xf, sizeof xf);
            int rc = chute_i_confluence_solve(p.cl, p.n, FORCE_TOL, MAX_ITER, xc, NULL, &st);
            int rf = chute_i_confluence_solve(p.cl, p.n, FORCE_TOL, MAX_ITER, xf, NULL, &sf);
            if (rc != CHUTE_OK) FAIL(F_COLD, (double)st.iterations, st.residual, xc0);
            else iter_add(&cold, st.iterations);
            if (rf != CHUTE_OK) FAIL(F_FAR, (double)sf.iterations, sf.residual, xf0);
            else iter_add(&far, sf.iterations);
            /* with the reference alone when the solver failed from the centroid */
            brute_force(&p, xb);
            const double *xs = rc == CHUTE_OK ? xc : rf == CHUTE_OK ? xf : NULL;
            int got = classify(&p, xb);
            regime[kind][got]++;
            if (use_laws)
                for (size_t i = 0; i < p.n; i++)
                    if (dist(p.cl[i].end, xb) - p.line[i].L0 > p.line[i].law.x[p.line[i].law.n - 1]) {
                        beyond_table++;
                        break;
                    }
            if (!xs) continue;
            if (kind != R_RANDOM && classify(&p, xs) != kind) FAIL(F_REGIME, classify(&p, xs), kind, NULL);

            double tm, tmx = max_tension(&p, xs);
            double g = force_gap(&p, xs, xb, &tm);
            if (!(g <= rel_tol * tm + abs_tol)) FAIL(F_BRUTE, g, tm, NULL);
            worst_bf = fmax(worst_bf, g / (rel_tol * tm + abs_tol));
            if (tm >= 1.0) rel_bf = fmax(rel_bf, g / tm);
            if (rc == CHUTE_OK && rf == CHUTE_OK) {
                double gf = force_gap(&p, xc, xf, &tm);
                if (!(gf <= rel_tol * tm + abs_tol)) FAIL(F_STARTS, gf, tm, NULL);
                worst_far = fmax(worst_far, gf / (rel_tol * tm + abs_tol));
                if (tm >= 1.0) rel_far = fmax(rel_far, gf / tm);
            }
            if (p.truth) {
                double gt = truth_gap(&p, xs);
                if (!(gt <= rel_tol * tmx + abs_tol)) FAIL(F_TRUTH, gt, tmx, NULL);
                worst_truth = fmax(worst_truth, gt / (rel_tol * tmx + abs_tol));
                if (tmx >= 1.0) rel_truth = fmax(rel_truth, gt / tmx);
            }
            if (p.truth == 1) worst_x = fmax(worst_x, dist(xs, p.xstar));
            for (int s = 0; s < 2; s++) {
                if ((s ? rf : rc) != CHUTE_OK) continue;
                double tol, res = residual(&p, s ? xf : xc, &tol);
                if (!(res <= 1e3 * tol)) FAIL(F_RESID, res, tol, NULL);
                worst_res = fmax(worst_res, res / tol);
            }
            /* the solver's point is a minimiser of Phi at least as good as the brute force's */
            long double ps = phi(&p, xs), pb = phi(&p, xb);
            if (pb > 1e-9L) worst_phi = fmax(worst_phi, (double)((ps - pb) / pb));
        }
#undef FAIL
    print_message("%s: %d cases; regimes at the brute-force minimum (generated -> found):\n",
                  use_laws ? "line laws" : "linear lines", total);
    for (int kind = 0; kind < R_COUNT; kind++)
        print_message("  %-13s %4d -> taut %4d, partly %4d, slack %4d\n", REGIME_NAME[kind], counts[kind],
                      regime[kind][R_TAUT], regime[kind][R_PARTLY], regime[kind][R_SLACK]);
    print_message("  worst force gap / (%.0e Tmax + %.0e N): vs brute force %.3g, cold vs far %.3g, vs constructed %.3g\n",
                  rel_tol, abs_tol, worst_bf, worst_far, worst_truth);
    print_message("  worst force gap / Tmax (Tmax >= 1 N): vs brute force %.3g, cold vs far %.3g, vs constructed %.3g\n",
                  rel_bf, rel_far, rel_truth);
    print_message("  worst |x - x*| %.3g m, worst |F| / tol %.3g, worst (Phi_solver - Phi_bf) / Phi_bf %.3g\n", worst_x,
                  worst_res, worst_phi);
    print_message("  iterations (converged solves): cold mean %.2f max %d, far mean %.2f max %d\n", iter_mean(&cold),
                  cold.max, iter_mean(&far), far.max);
    print_message("  Nelder-Mead evaluations per case %.0f; cases with a line beyond its table %d\n",
                  (double)(nm_evals / total), beyond_table);
    for (int f = 0; f < F_COUNT; f++)
        if (fails[f]) print_message("  FAILURES %s: %d of %d\n", FAIL_NAME[f], fails[f], total);
    /* every regime populated (the generated ones by construction, the random set by chance) */
    for (int kind = 0; kind < R_COUNT - 1; kind++) {
        int found = 0;
        for (int k2 = 0; k2 < R_COUNT; k2++) found += regime[k2][kind];
        assert_true(found >= counts[kind] / 2);
    }
    for (int f = 0; f < F_COUNT; f++) assert_int_equal(fails[f], 0);
}

static void test_random_vs_brute_force(void **state)
{
    (void)state;
    const int counts[R_COUNT] = {500, 500, 400, 600};
    run_random_suite(0, 0x5EEDC0FFEEull, counts, 1e-6, ABS_TOL);
}

static void test_case_p_symmetric(void **state)
{
    (void)state;
    /* Node height for a 10 kN pull, then the riser top that pulls 10 kN: 2 m + 10 kN / k. */
    const double z0 = sqrt(CP_LB * CP_LB - 1.25); /* 1.732047460: bridles just taut */
    double z10 = bisect(pull_minus, 1e4, z0, 3.0);
    double ztop = z10 + CP_LR + 1e4 / CP_K;
    /* Independently: the 1-D balance at that riser top (increasing in z on [z0, ztop - 2]). */
    double zb = bisect(casep_balance, ztop, z0, ztop - CP_LR);
    /* The two bisections end on adjacent doubles of the root; the balance's slope is
     * ~1.5e6 N/m, so its round-off (k * eps * L ~ 1e-9 N) moves the root by ~1e-15 m. */
    assert_near(zb, z10, 1e-13);

    problem p;
    casep_problem(&p, ztop);
    double x[3];
    chute_i_conf_stats st;
    centroid(&p, x);
    assert_ok(chute_i_confluence_solve(p.cl, p.n, FORCE_TOL, MAX_ITER, x, NULL, &st));
    /* The solver stops at |F| <= 1e-9 N + 1e-12 * sum T (~2e-8 N), or after a last Newton
     * correction below 1e-8 L0 whose remaining error is ~|dx|^2 / L; the node stiffness is
     * >= 1e6 N/m in z and >= 1e4 N/m sideways, so |x - x*| <~ 1e-11 m: 1e-9 m leaves margin. */
    assert_near(x[0], 0.0, 1e-9);
    assert_near(x[1], 0.0, 1e-9);
    assert_near(x[2], zb, 1e-9);
    double f[MAXL][3], T[MAXL];
    line_forces(&p, x, f, T);
    /* 10 kN within k * 1e-9 m = 1e-3 N; bridles share it: T_b z / L_b = 2.5 kN each. */
    assert_near(T[4], 1e4, 1e-3);
    for (int i = 0; i < 4; i++) assert_near(T[i], T[0], 1e-3);
    assert_near(4.0 * T[0] * x[2] / dist(p.cl[0].end, x), 1e4, 1e-3);
    print_message("case P: z = %.12f m, z - z_bisection = %.3g m, |x|, |y| <= %.3g m, riser %.6f N, bridle %.6f N, "
                  "%d iterations\n",
                  x[2], x[2] - zb, fmax(fabs(x[0]), fabs(x[1])), T[4], T[0], st.iterations);
    /* From off-axis starts (the centroid keeps x = y = 0 exactly): same point, same bound. */
    const double starts[][3] = {{0.3, -0.2, 1.0}, {-0.9, 0.45, 3.5}, {5.0, 5.0, -5.0}};
    for (size_t s0 = 0; s0 < sizeof starts / sizeof starts[0]; s0++) {
        memcpy(x, starts[s0], sizeof x);
        assert_ok(chute_i_confluence_solve(p.cl, p.n, FORCE_TOL, MAX_ITER, x, NULL, &st));
        assert_near(x[0], 0.0, 1e-9);
        assert_near(x[1], 0.0, 1e-9);
        assert_near(x[2], zb, 1e-9);
        print_message("  from (%g, %g, %g): off by (%.3g, %.3g, %.3g) m, %d iterations\n", starts[s0][0],
                      starts[s0][1], starts[s0][2], x[0], x[1], x[2] - zb, st.iterations);
    }
}

/* ------------------------------------------------------------------------------------ */
/* 3. Warm start                                                                         */

/* Solve with a cache (the simulation's path); lin/ends sized for MAXL lines. */
typedef struct cached {
    chute_i_conf_cache cache;
    double lin[5 * MAXL], ends[3 * MAXL];
} cached;

static void cached_init(cached *c)
{
    memset(c, 0, sizeof *c);
    c->cache.lin = c->lin;
    c->cache.ends = c->ends;
}

/* Moves every end of q by d_i = v_i dt (v per line), p is left as it was. */
static void move_ends(problem *q, const problem *p, const double (*v)[3], double dt)
{
    problem_copy(q, p);
    for (size_t i = 0; i < q->n; i++)
        for (int k = 0; k < 3; k++) q->cl[i].end[k] += dt * v[i][k];
}

/*
 * Three warm starts from the previous solution x0 (ends p -> q): x0 itself; x0 moved with the
 * centroid of the ends (the simulation's fallback predictor); chute_i_confluence_predict from the
 * cache of the previous solve (the simulation's predictor). Cold: the centroid of q's ends.
 * it[] gets the iterations of plain, shifted, predicted and cold; x[] the four solutions.
 */
static void warm_cold(const problem *p, const problem *q, const double x0[3], const cached *prev, int it[4],
                      double x[4][3], int rc[4])
{
    double cp[3], cq[3];
    chute_i_conf_stats st;
    centroid(p, cp);
    centroid(q, cq);
    memcpy(x[0], x0, sizeof x[0]);
    for (int k = 0; k < 3; k++) x[1][k] = x0[k] + cq[k] - cp[k];
    memcpy(x[2], x0, sizeof x[2]);
    assert_int_equal(chute_i_confluence_predict(&prev->cache, q->cl, q->n, x[2]), 1);
    memcpy(x[3], cq, sizeof cq);
    for (int s = 0; s < 4; s++) {
        rc[s] = chute_i_confluence_solve(q->cl, q->n, FORCE_TOL, MAX_ITER, x[s], NULL, &st);
        it[s] = st.iterations;
    }
}

static void test_warm_start(void **state)
{
    (void)state;
    /* (a) Case P over one 1 ms step: the payload moves at (0.5, -0.3, -19.2) m/s turning at
     * (0.1, -0.2, 0.05) rad/s, the riser top at (0.8, 0.1, -19.0) m/s. */
    const double z0 = sqrt(CP_LB * CP_LB - 1.25);
    double ztop = bisect(pull_minus, 1e4, z0, 3.0) + CP_LR + 1e4 / CP_K;
    problem p, q;
    casep_problem(&p, ztop);
    double v[MAXL][3] = {{0}}, x0[3], x[4][3];
    const double w[3] = {0.1, -0.2, 0.05}, vp[3] = {0.5, -0.3, -19.2};
    for (int i = 0; i < 4; i++) {
        const double *a = p.cl[i].end;
        v[i][0] = vp[0] + w[1] * a[2] - w[2] * a[1];
        v[i][1] = vp[1] + w[2] * a[0] - w[0] * a[2];
        v[i][2] = vp[2] + w[0] * a[1] - w[1] * a[0];
    }
    v[4][0] = 0.8;
    v[4][1] = 0.1;
    v[4][2] = -19.0;
    cached prev;
    cached_init(&prev);
    chute_i_conf_stats st;
    centroid(&p, x0);
    assert_ok(chute_i_confluence_solve_cached(p.cl, p.n, FORCE_TOL, MAX_ITER, x0, NULL, &st, &prev.cache));
    int it[4], rc[4];
    move_ends(&q, &p, (const double (*)[3])v, 1e-3);
    warm_cold(&p, &q, x0, &prev, it, x, rc);
    for (int s = 0; s < 4; s++) assert_ok(rc[s]);
    /* Every solve stops within ~1e-11 m of the balance (see the case P test), so all four
     * agree to that; warm starts need fewer iterations than the cold one. */
    for (int s = 0; s < 3; s++)
        for (int k = 0; k < 3; k++) assert_near(x[s][k], x[3][k], 1e-11);
    assert_true(it[1] < it[3]);
    assert_true(it[2] < it[3]);
    print_message("case P 1 ms step: iterations plain warm %d, centroid-shifted %d, predicted %d, cold %d\n", it[0],
                  it[1], it[2], it[3]);

    /* (b) The constructed taut and partly slack networks, each end moved independently by up
     * to 1 mm (a deformation, not a translation). */
    rng r = {0xFACADEull};
    iter_stats is[4] = {{0}};
    double worst_x = 0.0, worst_f = 0.0;
    int fewer[4] = {0}, total = 0, fails = 0;
    for (int kind = R_TAUT; kind <= R_PARTLY; kind++)
        for (int c = 0; c < 500; c++) {
            gen_problem(&r, kind, 0, &p);
            cached_init(&prev);
            centroid(&p, x0);
            if (chute_i_confluence_solve_cached(p.cl, p.n, FORCE_TOL, MAX_ITER, x0, NULL, &st, &prev.cache) != CHUTE_OK)
                continue; /* counted by the brute-force test */
            for (size_t i = 0; i < p.n; i++)
                for (int k = 0; k < 3; k++) v[i][k] = rng_range(&r, -1.0, 1.0);
            move_ends(&q, &p, (const double (*)[3])v, 1e-3);
            warm_cold(&p, &q, x0, &prev, it, x, rc);
            total++;
            int bad = 0;
            for (int s = 0; s < 4; s++) {
                if (rc[s] != CHUTE_OK) {
                    bad = 1;
                    continue;
                }
                iter_add(&is[s], it[s]);
                fewer[s] += it[s] < it[3];
                if (s == 3 || rc[3] != CHUTE_OK) continue;
                double tm, g = force_gap(&q, x[s], x[3], &tm);
                if (!(g <= 1e-6 * tm + ABS_TOL)) bad = 1;
                worst_f = fmax(worst_f, g / (1e-6 * tm + ABS_TOL));
                /* the position is well defined where the lines carry real tension */
                if (tm >= 1.0) worst_x = fmax(worst_x, dist(x[s], x[3]));
            }
            if (bad && fails++ < 3) report_case("warm start", kind, c, &q, x0, it[0], it[3]);
        }
    print_message("random 1 mm deformations, %d cases: iterations mean/max plain warm %.2f/%d, shifted %.2f/%d, "
                  "predicted %.2f/%d, cold %.2f/%d\n",
                  total, iter_mean(&is[0]), is[0].max, iter_mean(&is[1]), is[1].max, iter_mean(&is[2]), is[2].max,
                  iter_mean(&is[3]), is[3].max);
    print_message("  fewer than cold: plain %d, shifted %d, predicted %d; worst |x_warm - x_cold| (Tmax >= 1 N) %.3g m, "
                  "force gap / allowance %.3g; failures %d\n",
                  fewer[0], fewer[1], fewer[2], worst_x, worst_f, fails);
    assert_int_equal(fails, 0);
    assert_true(iter_mean(&is[0]) < iter_mean(&is[3]));
    assert_true(iter_mean(&is[2]) < iter_mean(&is[3]));
}

/* ------------------------------------------------------------------------------------ */
/* 4. Nonlinear line laws                                                                */

static void test_law_vs_brute_force(void **state)
{
    (void)state;
    const int counts[R_COUNT] = {150, 150, 50, 150};
    run_random_suite(1, 0xABCDEF12ull, counts, 1e-6, ABS_TOL);
}

static void test_law_energy(void **state)
{
    (void)state;
    const double es[] = {-0.01, 0.0, 1e-4, 0.004, 0.005, 0.0123, 0.02, 0.0299, 0.03, 0.049, 0.05, 0.07, 0.3};
    double worst = 0.0;
    for (int j = 0; j < NLAWS; j++) {
        chute_i_line l = {0};
        l.L0 = 2.0;
        l.law = LAWS[j];
        for (size_t m = 0; m < sizeof es / sizeof es[0]; m++) {
            double e = es[m], E = chute_i_line_energy(&l, e);
            if (e <= 0.0) {
                assert_true(E == 0.0);
                continue;
            }
            const int N = 200000;
            double h = e / N, sum = 0.0, prev = 0.0, bound = 0.0, tgap = 0.0;
            for (int i = 1; i <= N; i++) {
                double t = chute_i_line_tension(&l, l.L0 + i * h, 0.0, NULL);
                /* the library's tension against the test's own law: the length 2 + e carries
                 * e with an error of eps * 2 m, times slopes <= 5e5 N/m: ~2e-10 N */
                tgap = fmax(tgap, fabs(t - law_ref(&l.law, i * h)));
                sum += 0.5 * h * (prev + t);
                prev = t;
            }
            assert_true(tgap <= 1e-9);
            /* Trapezoids are exact between kinks; an interval holding a kink where the slope
             * jumps by dm is off by dm theta (1 - theta) h^2 / 2 <= dm h^2 / 8. Plus the
             * summation's round-off, ~N eps relative. */
            const chute_i_table *t = &l.law;
            for (size_t i = 1; i + 1 < t->n; i++) {
                double m0 = (t->y[i] - t->y[i - 1]) / (t->x[i] - t->x[i - 1]);
                double m1 = (t->y[i + 1] - t->y[i]) / (t->x[i + 1] - t->x[i]);
                if (t->x[i] < e) bound += fabs(m1 - m0) * h * h / 8.0;
            }
            double tol = bound + 1e-10 * fabs(sum) + 1e-12;
            assert_near(E, sum, tol);
            worst = fmax(worst, fabs(E - sum) / tol);
        }
    }
    /* Hand values, stiffening law: E(0.005) = 0.5 * 200 * 0.005 = 0.5 J;
     * E(0.02) = 0.5 + 0.5 (200 + 3000) 0.015 = 24.5 J; beyond, slope 3e5:
     * E(0.07) = 24.5 + 0.5 (3000 + 12000) 0.03 + 0.5 (12000 + 18000) 0.02 = 24.5 + 225 + 300 = 549.5 J. */
    chute_i_line l = {0};
    l.L0 = 1.0;
    l.law = LAWS[0];
    assert_near(chute_i_line_energy(&l, 0.005), 0.5, 1e-12);
    assert_near(chute_i_line_energy(&l, 0.02), 24.5, 1e-12);
    assert_near(chute_i_line_energy(&l, 0.07), 549.5, 1e-10);
    /* A two-row law 0 -> k at 1 m is the linear line: same energy and tension, beyond too. */
    chute_i_line lin = {0}, tab = {0};
    lin.L0 = tab.L0 = 1.5;
    lin.k = 123456.0;
    const double tx[2] = {0.0, 1.0}, ty[2] = {0.0, 123456.0};
    const double *cols[1] = {ty};
    assert_ok(chute_i_table_set(&tab.law, 2, 1, tx, cols));
    for (double e = 0.001; e < 3.0; e *= 1.7) {
        assert_near(chute_i_line_energy(&tab, e), chute_i_line_energy(&lin, e), 1e-12 * chute_i_line_energy(&lin, e));
        assert_near(chute_i_line_tension(&tab, 1.5 + e, 0, NULL), chute_i_line_tension(&lin, 1.5 + e, 0, NULL),
                    1e-9 * lin.k * e);
    }
    chute_i_table_free(&tab.law);
    print_message("law energy vs trapezoid: worst gap / tolerance %.3g\n", worst);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_random_vs_brute_force),
        cmocka_unit_test(test_case_p_symmetric),
        cmocka_unit_test(test_warm_start),
        cmocka_unit_test(test_law_vs_brute_force),
        cmocka_unit_test(test_law_energy),
    };
    return cmocka_run_group_tests(tests, setup_laws, teardown_laws);
}
