/*
 * Variance-based sensitivity (include/chute/sensitivity.h; docs/model.md "Sensitivity",
 * Eqs. S1-S6): Sobol indices from pick-freeze rows, and standardised regression
 * coefficients. Like stats.c: no handle, so an invalid argument is CHUTE_E_INVALID_ARG
 * without a message, and outputs are untouched on failure; reentrant.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "internal.h"

static int all_finite(size_t n, const double *v)
{
    if (!v) return 0;
    for (size_t j = 0; j < n; j++)
        if (!isfinite(v[j])) return 0;
    return 1;
}

/*
 * Eqs. S1-S3 with f centred on m = mean of the 2n values of f_a, f_b:
 *   V = mean_j v_j,  v_j = ((a_j - m)^2 + (b_j - m)^2) / 2
 *   S = G / V,  G = mean_j g_j,  g_j = (b_j - m)(ab_j - a_j)
 *   T = H / V,  H = mean_j h_j,  h_j = (a_j - ab_j)^2 / 2
 * Standard errors (Eq. S4), delta method on the ratio of row means: the influence of row j
 * on S is psi_j = (g_j - G) / V - G (v_j - V) / V^2 and se(S)^2 = sum psi_j^2 / (n (n - 1));
 * the same for T with h. The centring's own influence on G is -mean(ab - a) dm, whose
 * expectation is 0 (ab and a have the same law): left out, an O(1/n) term.
 */
int chute_sensitivity_sobol(size_t n, const double *f_a, const double *f_b, const double *f_ab, double *first,
                            double *first_se, double *total, double *total_se)
{
    if (n < 2 || !all_finite(n, f_a) || !all_finite(n, f_b) || !all_finite(n, f_ab)) return CHUTE_E_INVALID_ARG;
    double m = 0.0;
    for (size_t j = 0; j < n; j++) m += f_a[j] + f_b[j];
    m /= 2.0 * (double)n;
    double V = 0.0, G = 0.0, H = 0.0;
    for (size_t j = 0; j < n; j++) {
        const double a = f_a[j] - m, b = f_b[j] - m, ab = f_ab[j] - m;
        V += 0.5 * (a * a + b * b);
        G += b * (ab - a);
        H += 0.5 * (a - ab) * (a - ab);
    }
    V /= (double)n;
    G /= (double)n;
    H /= (double)n;
    if (!(V > 0.0) || !isfinite(V) || !isfinite(G) || !isfinite(H)) return CHUTE_E_INVALID_ARG;
    double ss_s = 0.0, ss_t = 0.0;
    for (size_t j = 0; j < n; j++) {
        const double a = f_a[j] - m, b = f_b[j] - m, ab = f_ab[j] - m;
        const double dv = 0.5 * (a * a + b * b) - V;
        const double ps = (b * (ab - a) - G) / V - G * dv / (V * V);
        const double pt = (0.5 * (a - ab) * (a - ab) - H) / V - H * dv / (V * V);
        ss_s += ps * ps;
        ss_t += pt * pt;
    }
    const double nn = (double)n * (double)(n - 1);
    if (first) *first = G / V;
    if (first_se) *first_se = sqrt(ss_s / nn);
    if (total) *total = H / V;
    if (total_se) *total_se = sqrt(ss_t / nn);
    return CHUTE_OK;
}

/*
 * Eq. S5-S6: on standardised columns the normal equations are R b = r, R the correlation
 * matrix of the varying columns and r their correlations with y; b are the SRCs and
 * R^2 = b . r. Solved by Gaussian elimination with partial pivoting (k is the number of
 * inputs, a dozen): a pivot below 1e-10 of the diagonal (which is 1) means a column is a
 * linear combination of others.
 */
int chute_sensitivity_src(size_t n, size_t k, const double *x, size_t x_stride, const double *y, double *src,
                          double *r2)
{
    if (k == 0 || !x || !y || x_stride < k || !all_finite(n, y)) return CHUTE_E_INVALID_ARG;
    for (size_t j = 0; j < n; j++)
        for (size_t c = 0; c < k; c++)
            if (!isfinite(x[j * x_stride + c])) return CHUTE_E_INVALID_ARG;
    double *mean = calloc(k, sizeof *mean), *sd = calloc(k, sizeof *sd);
    size_t *col = calloc(k, sizeof *col);
    double *R = NULL, *r = NULL, *b = NULL;
    int rc = CHUTE_E_NOMEM;
    if (!mean || !sd || !col) goto done;
    rc = CHUTE_E_INVALID_ARG;
    if (n < 3) goto done;
    double my = 0.0, sy = 0.0;
    for (size_t j = 0; j < n; j++) my += y[j];
    my /= (double)n;
    for (size_t j = 0; j < n; j++) sy += (y[j] - my) * (y[j] - my);
    sy = sqrt(sy / (double)(n - 1));
    if (!(sy > 0.0) || !isfinite(sy)) goto done;
    size_t m = 0; /* varying columns */
    for (size_t c = 0; c < k; c++) {
        for (size_t j = 0; j < n; j++) mean[c] += x[j * x_stride + c];
        mean[c] /= (double)n;
        for (size_t j = 0; j < n; j++) {
            const double d = x[j * x_stride + c] - mean[c];
            sd[c] += d * d;
        }
        sd[c] = sqrt(sd[c] / (double)(n - 1));
        if (!isfinite(sd[c])) goto done;
        /* Constant up to rounding of its mean: not an input of this fit. */
        if (sd[c] > 1e-12 * fabs(mean[c])) col[m++] = c;
    }
    if (n < m + 2) goto done;
    rc = CHUTE_E_NOMEM;
    R = calloc(m * m + 1, sizeof *R);
    r = calloc(m + 1, sizeof *r);
    b = calloc(m + 1, sizeof *b);
    if (!R || !r || !b) goto done;
    rc = CHUTE_E_INVALID_ARG;
    for (size_t p = 0; p < m; p++) {
        const size_t cp = col[p];
        for (size_t j = 0; j < n; j++) {
            const double zp = (x[j * x_stride + cp] - mean[cp]) / sd[cp];
            r[p] += zp * (y[j] - my) / sy;
            for (size_t q = p; q < m; q++) {
                const size_t cq = col[q];
                R[p * m + q] += zp * (x[j * x_stride + cq] - mean[cq]) / sd[cq];
            }
        }
        r[p] /= (double)(n - 1);
        for (size_t q = p; q < m; q++) R[q * m + p] = R[p * m + q] /= (double)(n - 1);
    }
    double fit_r2 = 0.0;
    double *rr = calloc(m + 1, sizeof *rr); /* r kept for R^2 = b . r */
    if (!rr) {
        rc = CHUTE_E_NOMEM;
        goto done;
    }
    memcpy(rr, r, m * sizeof *r);
    for (size_t p = 0; p < m; p++) {
        size_t piv = p;
        for (size_t q = p + 1; q < m; q++)
            if (fabs(R[q * m + p]) > fabs(R[piv * m + p])) piv = q;
        if (!(fabs(R[piv * m + p]) > 1e-10)) {
            free(rr);
            goto done;
        }
        if (piv != p) {
            for (size_t q = 0; q < m; q++) {
                double t = R[p * m + q];
                R[p * m + q] = R[piv * m + q];
                R[piv * m + q] = t;
            }
            double t = r[p];
            r[p] = r[piv];
            r[piv] = t;
        }
        for (size_t q = p + 1; q < m; q++) {
            const double f = R[q * m + p] / R[p * m + p];
            for (size_t c = p; c < m; c++) R[q * m + c] -= f * R[p * m + c];
            r[q] -= f * r[p];
        }
    }
    for (size_t p = m; p-- > 0;) {
        double s = r[p];
        for (size_t q = p + 1; q < m; q++) s -= R[p * m + q] * b[q];
        b[p] = s / R[p * m + p];
    }
    for (size_t p = 0; p < m; p++) fit_r2 += b[p] * rr[p];
    free(rr);
    for (size_t p = 0; p < m; p++)
        if (!isfinite(b[p])) goto done;
    if (src) {
        for (size_t c = 0; c < k; c++) src[c] = 0.0;
        for (size_t p = 0; p < m; p++) src[col[p]] = b[p];
    }
    if (r2) *r2 = fit_r2;
    rc = CHUTE_OK;
done:
    free(mean);
    free(sd);
    free(col);
    free(R);
    free(r);
    free(b);
    return rc;
}
