/*
 * Newton solver for the massless confluence point (paper Eq. 21).
 *
 * Without damping the balance is the stationarity condition of the strain energy
 * Phi(x) = sum_i E_i(|a_i - x| - L0_i), a convex, continuously differentiable function of x
 * (each E_i is convex and non-decreasing in the length, and the length is convex in x). Its
 * Hessian
 *   H = sum over taut lines of  f'_i u_i u_i^T + (T_i / L_i) (I - u_i u_i^T)
 * is positive semi-definite, so the Newton step dx = H^-1 F is a descent direction of Phi.
 *
 * Robustness, where a line switches between slack and taut (a kink of the forces):
 * - the full Newton step is taken when it reduces |F|; otherwise the step is backtracked
 *   on Phi (Armijo), which is smooth across the kink, unlike |F|^2 (with damping there is
 *   no potential and |F|^2 is used);
 * - a line within 1e-9 L0 of taut contributes its stiffness to H, so that an iterate that
 *   the line search parked at the kink sees the line it is about to stretch;
 * - the 3x3 systems are solved by Gaussian elimination with partial pivoting, which stays
 *   accurate when a barely-taut line makes H very ill-conditioned.
 * When every line is slack F = 0 and any point of the slack region is a balance: the warm
 * start is kept (forces are zero whatever point is chosen). A Levenberg shift of 1e-12 of
 * the trace regularises the near-singular H of nearly slack geometries.
 */
#include <float.h>
#include <math.h>
#include <string.h>
#include "confluence.h"
#include "vec3.h"

/* A line this close to taut (relative to L0) counts as taut in the Hessian. */
#define NEAR_TAUT 1e-9

double chute_i_line_energy(const chute_i_line *l, double e)
{
    if (!(e > 0.0)) return 0.0;
    if (!l->law.n) return 0.5 * l->k * e * e;
    /* Trapezoids are exact on a piecewise-linear law; the last segment extends beyond the
     * last row with its own slope, so it is integrated up to e whatever e is. */
    const double *x = l->law.x;
    size_t n = l->law.n;
    double E = 0.0;
    for (size_t i = 0; i + 1 < n && e > x[i]; i++) {
        double hi = (i + 2 == n || e < x[i + 1]) ? e : x[i + 1];
        double flo = chute_i_table_eval_extrap(&l->law, 0, x[i], NULL);
        double fhi = chute_i_table_eval_extrap(&l->law, 0, hi, NULL);
        E += 0.5 * (flo + fhi) * (hi - x[i]);
    }
    return E;
}

/* h += a u u^T on the 6 upper-triangle entries (00 01 02 11 12 22) of a symmetric 3x3. */
static inline void add_rank1(double h[6], double a, const double u[3])
{
    double au0 = a * u[0], au1 = a * u[1];
    h[0] += au0 * u[0];
    h[1] += au0 * u[1];
    h[2] += au0 * u[2];
    h[3] += au1 * u[1];
    h[4] += au1 * u[2];
    h[5] += a * u[2] * u[2];
}

/*
 * Net force F on the node at x, H = -dF/dx (may be NULL) and the strain energy (may be
 * NULL; elastic part only). node_vel NULL: elastic only. Returns the sum of tensions (for
 * the relative tolerance). KV (may be NULL) accumulates sum_i K_i v_i with K_i = dF/da_i
 * of the elastic part, for the node velocity; lin (may be NULL) receives the per-line
 * linearisation for the predictor. This is the innermost loop of the library (a few calls
 * per evaluation of the equations of motion), hence the hand-expanded symmetric update.
 */
static double evaluate(const chute_i_conf_line *lines, size_t n, const double x[3], const double *node_vel, double F[3],
                       double H[9], double KV[3], double *lin, double *phi, double *roundoff)
{
    double sumT = 0.0, f0 = 0.0, f1 = 0.0, f2 = 0.0, energy = 0.0, kl = 0.0, ksum = 0.0;
    double hs[6] = {0, 0, 0, 0, 0, 0}, hd = 0.0; /* symmetric part: 00 01 02 11 12 22, and a multiple of I */
    double n01 = 0.0, n02 = 0.0, n10 = 0.0, n12 = 0.0, n20 = 0.0, n21 = 0.0; /* damping: non-symmetric part */
    if (KV) memset(KV, 0, 3 * sizeof *KV);
    for (size_t i = 0; i < n; i++) {
        const chute_i_line *l = lines[i].line;
        double d0 = lines[i].end[0] - x[0], d1 = lines[i].end[1] - x[1], d2 = lines[i].end[2] - x[2];
        double L2 = d0 * d0 + d1 * d1 + d2 * d2;
        double near = l->L0 * (1.0 - NEAR_TAUT);
        if (lin) memset(lin + 5 * i, 0, 5 * sizeof *lin);
        if (!(L2 > near * near)) continue; /* slack: no force, no stiffness */
        double L = sqrt(L2), iL = 1.0 / L;
        double u[3] = {d0 * iL, d1 * iL, d2 * iL};
        double e = L - l->L0;
        if (!(e > 0.0)) {
            /* nearly taut: no force, but the stiffness it is about to have */
            if (H) add_rank1(hs, l->law.n ? (l->law.y[1] - l->law.y[0]) / (l->law.x[1] - l->law.x[0]) : l->k, u);
            continue;
        }
        double k, Tel = chute_i_line_elastic(l, e, &k), T = Tel;
        if (l->law.n > 2) {
            /* just below a breakpoint of the law: the Hessian takes the stiffer slope ahead,
             * as for a line about to turn taut (a crimp segment of zero slope, say) */
            const double *lx = l->law.x, *ly = l->law.y;
            size_t j = chute_i_table_find(&l->law, e);
            if (j + 2 < l->law.n && lx[j + 1] - e < NEAR_TAUT * l->L0) {
                double next = (ly[j + 2] - ly[j + 1]) / (lx[j + 2] - lx[j + 1]);
                if (next > k) k = next;
            }
        }
        if (phi) energy += l->law.n ? chute_i_line_energy(l, e) : 0.5 * l->k * e * e;
        double w[3] = {0, 0, 0}, Ldot = 0.0, ramp = 0.0;
        int damp = node_vel && l->c > 0.0;
        if (damp) {
            v3_sub(w, lines[i].vel, node_vel);
            Ldot = v3_dot(u, w);
            double er = CH_DAMPING_RAMP * l->L0; /* see chute_i_line_tension */
            ramp = e < er ? e / er : 1.0;
            T += ramp * l->c * Ldot;
            if (e < er) k += l->c * Ldot / er; /* derivative of the ramp */
            if (T <= 0.0) continue;            /* the line would push: it goes slack */
        }
        f0 += T * u[0];
        f1 += T * u[1];
        f2 += T * u[2];
        sumT += T;
        kl += k * L;
        ksum += k;
        double tl = T * iL, a = k - tl;
        if (lin) {
            double *li = lin + 5 * i;
            li[0] = a;
            li[1] = tl;
            li[2] = u[0];
            li[3] = u[1];
            li[4] = u[2];
        }
        if (H) {
            /* f' u u^T + (T/L)(I - u u^T) */
            add_rank1(hs, a, u);
            hd += tl;
            if (damp) {
                /* + (r c / L) u (P w)^T, P w = w - (u.w) u: the derivative of the damping force */
                double cl = ramp * l->c * iL;
                double pw[3] = {w[0] - Ldot * u[0], w[1] - Ldot * u[1], w[2] - Ldot * u[2]};
                hs[0] += cl * u[0] * pw[0];
                hs[3] += cl * u[1] * pw[1];
                hs[5] += cl * u[2] * pw[2];
                n01 += cl * u[0] * pw[1];
                n02 += cl * u[0] * pw[2];
                n10 += cl * u[1] * pw[0];
                n12 += cl * u[1] * pw[2];
                n20 += cl * u[2] * pw[0];
                n21 += cl * u[2] * pw[1];
            }
        }
        if (KV) {
            double uv = v3_dot(u, lines[i].vel);
            for (int r = 0; r < 3; r++) KV[r] += a * u[r] * uv + tl * lines[i].vel[r];
        }
    }
    F[0] = f0;
    F[1] = f1;
    F[2] = f2;
    if (H) {
        H[0] = hs[0] + hd; H[1] = hs[1] + n01; H[2] = hs[2] + n02;
        H[3] = hs[1] + n10; H[4] = hs[3] + hd; H[5] = hs[4] + n12;
        H[6] = hs[2] + n20; H[7] = hs[4] + n21; H[8] = hs[5] + hd;
    }
    if (phi) *phi = energy;
    /* Round-off of F: each tension is k (|a - x| - L0), with |a - x| accurate to a few ulps
     * of the coordinates; 16 eps sum k (L + |x|_1) bounds what no iteration can remove. */
    if (roundoff) *roundoff = 16.0 * DBL_EPSILON * (kl + ksum * (fabs(x[0]) + fabs(x[1]) + fabs(x[2])));
    return sumT;
}

void chute_i_confluence_force(const chute_i_conf_line *lines, size_t n, const double x[3], const double *node_vel,
                         double F[3])
{
    evaluate(lines, n, x, node_vel, F, NULL, NULL, NULL, NULL, NULL);
}

/* x = A^-1 b by Gaussian elimination with partial pivoting; returns 0 if A is singular. */
static int solve3(const double A_[9], const double b_[3], double x[3])
{
    double A[9], b[3];
    memcpy(A, A_, sizeof A);
    memcpy(b, b_, sizeof b);
    for (int c = 0; c < 3; c++) {
        int p = c;
        for (int r = c + 1; r < 3; r++)
            if (fabs(A[3 * r + c]) > fabs(A[3 * p + c])) p = r;
        if (A[3 * p + c] == 0.0) return 0;
        if (p != c) {
            for (int k = 0; k < 3; k++) {
                double t = A[3 * c + k];
                A[3 * c + k] = A[3 * p + k];
                A[3 * p + k] = t;
            }
            double t = b[c];
            b[c] = b[p];
            b[p] = t;
        }
        for (int r = c + 1; r < 3; r++) {
            double m = A[3 * r + c] / A[3 * c + c];
            for (int k = c; k < 3; k++) A[3 * r + k] -= m * A[3 * c + k];
            b[r] -= m * b[c];
        }
    }
    for (int r = 2; r >= 0; r--) {
        double s = b[r];
        for (int k = r + 1; k < 3; k++) s -= A[3 * r + k] * x[k];
        x[r] = s / A[3 * r + r];
    }
    return isfinite(x[0]) && isfinite(x[1]) && isfinite(x[2]);
}

/*
 * x = A^-1 b for a symmetric positive definite A (the undamped Hessian plus its shift) by
 * LDL^T, stable without pivoting for such matrices and half the work of solve3; falls back
 * to solve3 when a pivot is not positive.
 */
static inline int ldl_solve(const double f[6], const double b[3], double x[3])
{
    double y0 = b[0], y1 = b[1] - f[1] * y0, y2 = b[2] - f[2] * y0 - f[4] * y1;
    x[2] = y2 / f[5];
    x[1] = y1 / f[3] - f[4] * x[2];
    x[0] = y0 / f[0] - f[1] * x[1] - f[2] * x[2];
    return isfinite(x[0]) && isfinite(x[1]) && isfinite(x[2]);
}

/* ... and LD (may be NULL) receives the factors (LD[6] = 1) or LD[6] = 0 after a fallback,
 * so that the predictor solves with the same matrix without factoring it again. */
static int solve3_spd(const double A[9], const double b[3], double x[3], double *LD)
{
    double f[6];
    if (LD) LD[6] = 0.0;
    f[0] = A[0];
    if (!(f[0] > 0.0)) return solve3(A, b, x);
    f[1] = A[3] / f[0], f[2] = A[6] / f[0];
    f[3] = A[4] - f[1] * f[1] * f[0];
    if (!(f[3] > 0.0)) return solve3(A, b, x);
    f[4] = (A[7] - f[2] * f[1] * f[0]) / f[3];
    f[5] = A[8] - f[2] * f[2] * f[0] - f[4] * f[4] * f[3];
    if (!(f[5] > 0.0)) return solve3(A, b, x);
    if (LD) {
        memcpy(LD, f, sizeof f);
        LD[6] = 1.0;
    }
    return ldl_solve(f, b, x);
}

/*
 * Largest t in (0, 1] such that x + t dx keeps every taut tabulated line within the
 * segment of its law it is on now (to first order in t, slightly past the breakpoint so
 * the next iteration sees the new segment); 1 without laws.
 */
static double law_cut(const chute_i_conf_line *lines, size_t n, const double x[3], const double dx[3])
{
    double t = 1.0;
    for (size_t i = 0; i < n; i++) {
        const chute_i_line *l = lines[i].line;
        if (!l->law.n) continue;
        double d[3];
        v3_sub(d, lines[i].end, x);
        double L = v3_norm(d);
        double e = L - l->L0;
        if (!(L > 0.0) || !(e > 0.0)) continue;
        double rate = -v3_dot(d, dx) / L; /* de/dt at t = 0 */
        size_t j = chute_i_table_find(&l->law, e);
        double bound = rate > 0.0 ? (j + 1 < l->law.n - 1 ? l->law.x[j + 1] : HUGE_VAL) : l->law.x[j];
        if (rate == 0.0 || !isfinite(bound)) continue;
        double tc = (bound - e) / rate * (1.0 + 1e-9);
        if (tc > 1e-12 && tc < t) t = tc;
    }
    return t;
}

/*
 * One Newton solve of the balance with the damping term at node_vel (NULL = elastic).
 * A warm-started solve typically takes one or two evaluations.
 */
static int newton(const chute_i_conf_line *lines, size_t n, double force_tol, double xtol, int max_iter, double x[3],
                  const double *node_vel, int *iters, double *resid, int *inexact, chute_i_conf_cache *cache)
{
    double F[3], H[9], xt[3], Ft[3], phi = 0.0, phit = 0.0;
    double *lin = cache ? cache->lin : NULL, *pphi = node_vel ? NULL : &phi, *pphit = node_vel ? NULL : &phit;
    double rnd = 0.0, rndt = 0.0;
    double sumT = evaluate(lines, n, x, node_vel, F, H, NULL, lin, pphi, &rnd);
    double fn = v3_norm(F);
    int have_H = 1;
    for (int it = 0;; it++) {
        *resid = fn;
        double tol = force_tol + 1e-12 * sumT + rnd;
        if (fn <= tol) {
            *iters += it;
            return CHUTE_OK;
        }
        if (it == max_iter) break;
        /* Trial points are evaluated without the Jacobian: most accepted steps converge,
         * and the Jacobian is only needed for the next step. */
        if (!have_H) evaluate(lines, n, x, node_vel, F, H, NULL, lin, NULL, NULL);
        have_H = 1;
        double shift = 1e-12 * (H[0] + H[4] + H[8]);
        H[0] += shift;
        H[4] += shift;
        H[8] += shift;
        double dx[3];
        double LD[7] = {0, 0, 0, 0, 0, 0, 0};
        if (!(node_vel ? solve3(H, F, dx) : solve3_spd(H, F, dx, LD))) {
            /* no Newton direction (H singular or not finite): this iteration is the last */
            *iters += it + 1;
            return CHUTE_E_SOLVER;
        }
        if (cache) {
            /* the linearisation at the latest evaluated point: next call's predictor */
            memcpy(cache->H, H, sizeof H);
            memcpy(cache->LD, LD, sizeof LD);
            cache->valid = 1;
        }
        double dxn = v3_norm(dx);
        if (dxn <= xtol + 8.0 * DBL_EPSILON * v3_norm(x)) {
            /* Newton converges quadratically: after a correction this small the remaining
             * error is of order |dx|^2 / L, far below round-off. Take it and stop. */
            for (int k = 0; k < 3; k++) x[k] += dx[k];
            *iters += it + 1;
            return CHUTE_OK;
        }
        /* Backtracking on Phi (Armijo), or on |F|^2 with damping (no potential then). A step
         * that would carry a tabulated line across a breakpoint of its law is first cut
         * there: beyond it the Hessian is another one, and Newton would zigzag. */
        double merit = fn * fn, slope = v3_dot(F, dx), t = law_cut(lines, n, x, dx), sumTt = 0.0;
        int accepted = 0;
        for (int ls = 0; ls < 60; ls++) {
            for (int k = 0; k < 3; k++) xt[k] = x[k] + t * dx[k];
            sumTt = evaluate(lines, n, xt, node_vel, Ft, NULL, NULL, lin, pphit, &rndt);
            double mt = v3_dot(Ft, Ft);
            if (node_vel) {
                if (mt <= (1.0 - 1e-4 * t) * merit) {
                    accepted = 1;
                    break;
                }
            } else if (phit <= phi - 1e-4 * t * slope ||
                       (phit <= phi + 1e-13 * phi && mt <= (1.0 - 1e-4 * t) * merit)) {
                /* Armijo on Phi; near the solution, where Phi's changes fall below its
                 * round-off, a decrease of |F| that does not raise Phi decides */
                accepted = 1;
                break;
            }
            t *= 0.5;
        }
        if (!accepted) {
            /* No decrease along the Newton direction: the residual is at round-off level
             * (of order k * eps * L per line). Accept a point whose residual is within
             * round-off of the tolerance, saying that it is above the tolerance. */
            *iters += it + 1;
            if (!(fn <= 1e3 * tol)) return CHUTE_E_SOLVER;
            *inexact = 1;
            return CHUTE_OK;
        }
        memcpy(x, xt, sizeof xt);
        memcpy(F, Ft, sizeof Ft);
        have_H = 0;
        phi = phit;
        rnd = rndt;
        sumT = sumTt;
        fn = v3_norm(F);
    }
    *iters += max_iter;
    return CHUTE_E_SOLVER;
}

int chute_i_confluence_predict(const chute_i_conf_cache *cache, const chute_i_conf_line *lines, size_t n, double x[3])
{
    if (!cache || !cache->valid) return 0;
    double KV[3] = {0, 0, 0};
    for (size_t i = 0; i < n; i++) {
        const double *li = cache->lin + 5 * i;
        if (li[0] == 0.0 && li[1] == 0.0) continue;
        double da[3];
        v3_sub(da, lines[i].end, cache->ends + 3 * i);
        double ud = li[2] * da[0] + li[3] * da[1] + li[4] * da[2];
        KV[0] += li[0] * li[2] * ud + li[1] * da[0];
        KV[1] += li[0] * li[3] * ud + li[1] * da[1];
        KV[2] += li[0] * li[4] * ud + li[1] * da[2];
    }
    double dx[3];
    /* the cache holds the undamped, symmetric H, factored when it was solved with */
    if (!(cache->LD[6] == 1.0 ? ldl_solve(cache->LD, KV, dx) : solve3_spd(cache->H, KV, dx, NULL))) return 0;
    v3_add(x, x, dx);
    return 1;
}

int chute_i_confluence_solve(const chute_i_conf_line *lines, size_t n, double force_tol, int max_iter, double x[3],
                        double node_vel[3], chute_i_conf_stats *stats)
{
    return chute_i_confluence_solve_cached(lines, n, force_tol, max_iter, x, node_vel, stats, NULL);
}

int chute_i_confluence_solve_cached(const chute_i_conf_line *lines, size_t n, double force_tol, int max_iter, double x[3],
                               double node_vel[3], chute_i_conf_stats *stats, chute_i_conf_cache *cache)
{
    int iters = 0, damped = 0, inexact = 0;
    double resid = 0.0, xtol = HUGE_VAL;
    if (stats) {
        stats->iterations = 0;
        stats->residual = NAN;
        stats->inexact = 0;
    }
    /* A non-finite start or line end is a diverged state, not a slack line. */
    if (!isfinite(x[0] + x[1] + x[2])) return CHUTE_E_DIVERGED;
    for (size_t i = 0; i < n; i++)
        if (!isfinite(lines[i].end[0] + lines[i].end[1] + lines[i].end[2])) return CHUTE_E_DIVERGED;
    if (cache && cache->prepared) {
        damped = cache->damped;
        xtol = cache->xtol;
    } else {
        /* Position tolerance on the last Newton correction: 1e-8 of the shortest line.
         * Newton converges quadratically, so the point after a correction this small is
         * off by about C |dx|^2 with C ~ (axial / lateral stiffness) / L ~ 1e3 per metre
         * for taut lines: ~1e-13 m, round-off level at the altitudes of a descent. */
        for (size_t i = 0; i < n; i++) {
            if (lines[i].line->c > 0.0) damped = 1;
            if (lines[i].line->L0 < xtol) xtol = lines[i].line->L0;
        }
        xtol *= 1e-8;
        if (cache) {
            cache->damped = damped;
            cache->xtol = xtol;
            cache->prepared = 1;
        }
    }
    int rc = newton(lines, n, force_tol, xtol, max_iter, x, NULL, &iters, &resid, &inexact, cache);
    if (cache)
        for (size_t i = 0; i < n; i++) v3_copy(cache->ends + 3 * i, lines[i].end);
    double V[3] = {0, 0, 0};
    if (rc == CHUTE_OK && damped) {
        /* Velocity of the quasi-static node: differentiate F(x, a) = 0 in time,
         * H dx/dt = sum_i K_i da_i/dt. With no taut line the node is free: take the mean
         * of the line ends' velocities (any choice gives zero force). */
        double F[3], H[9], KV[3];
        evaluate(lines, n, x, NULL, F, H, KV, NULL, NULL, NULL);
        if (!(H[0] + H[4] + H[8] > 0.0 && solve3(H, KV, V))) {
            v3_set(V, 0, 0, 0);
            for (size_t i = 0; i < n; i++) v3_axpy(V, 1.0 / (double)n, lines[i].vel);
        }
        rc = newton(lines, n, force_tol, xtol, max_iter, x, V, &iters, &resid, &inexact, NULL);
    }
    if (node_vel) v3_copy(node_vel, V);
    if (stats) {
        stats->iterations = iters;
        stats->residual = resid;
        stats->inexact = inexact;
    }
    return rc;
}
