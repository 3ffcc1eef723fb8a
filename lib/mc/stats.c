/*
 * Statistics of landing points (include/chute/stats.h): mean and covariance, CEP,
 * confidence ellipse, convergence history, fraction inside a circle or polygon.
 *
 * These functions have no handle, so a failure carries no message: every invalid
 * argument (NULL array, too few points, non-finite coordinate, out-of-range parameter)
 * returns CHUTE_E_INVALID_ARG, and a failed allocation CHUTE_E_NOMEM. On failure the
 * outputs are left untouched. No global mutable state: all functions are reentrant.
 *
 * Overflow: points near +-1e308 overflow the sums and squares. The mean, covariance
 * and CEP are then computed again on the points scaled by a power of two (exact, so a result
 * that is representable comes out as it would in exact scaling), and a result that is still
 * not a finite double (a covariance above 1.8e308, i.e. a spread beyond ~1.3e154) is
 * CHUTE_E_INVALID_ARG: never an inf with CHUTE_OK.
 */
#include <math.h>
#include <stdint.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include "internal.h"
#include "stats_core.h"
/* M_PI is POSIX, not C11. */
#define CH_PI 3.14159265358979323846

/* Non-NULL arrays of n finite coordinates. */
static int check_points(size_t n, const double *x, const double *y)
{
    CH_TRY(chute_i_check_array_finite(NULL, "x", n, x));
    CH_TRY(chute_i_check_array_finite(NULL, "y", n, y));
    return CHUTE_OK;
}

/*
 * Mean and sample covariance by the corrected two-pass algorithm (Chan, Golub & LeVeque
 * 1983): the mean first, then the sums of products of deviations, minus the (tiny, in
 * exact arithmetic zero) correction that cancels the rounding error of the mean. Accurate
 * even for points far from the origin, where the one-pass sum-of-squares formula is not.
 * Requires n >= 2 and validated points. The points are taken times `scale`, a power of two
 * (1 but for overflow, where multiplying by 1.0 changes no bit), and so are the results.
 */
static void mean_cov_core(size_t n, const double *x, const double *y, double scale, double mean[2], double cov[3])
{
    double sx = 0.0, sy = 0.0;
    for (size_t i = 0; i < n; i++) {
        sx += x[i] * scale;
        sy += y[i] * scale;
    }
    ch_cov_acc acc;
    ch_cov_begin(&acc, sx, sy, n);
    for (size_t i = 0; i < n; i++) ch_cov_add(&acc, x[i] * scale, y[i] * scale);
    ch_cov_end(&acc, n, mean, cov);
}

/* The power of two that keeps a sum of n coordinates below DBL_MAX / 4: 2^-(ceil(log2 n) + 2). */
static double overflow_scale(size_t n)
{
    int e = 2;
    while (e < 65 && ((size_t)1 << (e - 2)) < n) e++;
    return ldexp(1.0, -e);
}

static int all_finite(const double *v, size_t k)
{
    for (size_t i = 0; i < k; i++)
        if (!isfinite(v[i])) return 0;
    return 1;
}

/* Mean and covariance in the points' units, scaled again if the plain sums overflowed;
 * CHUTE_E_INVALID_ARG when the result is not representable. */
static int mean_cov_safe(size_t n, const double *x, const double *y, double m[2], double c[3])
{
    double scale = 1.0;
    mean_cov_core(n, x, y, scale, m, c);
    if (!all_finite(m, 2) || !all_finite(c, 3)) {
        scale = overflow_scale(n);
        mean_cov_core(n, x, y, scale, m, c);
        for (int k = 0; k < 2; k++) m[k] /= scale;
        for (int k = 0; k < 3; k++) c[k] = c[k] / scale / scale;
        if (!all_finite(m, 2) || !all_finite(c, 3)) return CHUTE_E_INVALID_ARG;
    }
    return CHUTE_OK;
}

int chute_stats_mean_cov(size_t n, const double *x, const double *y, double mean[2], double cov[3])
{
    if (n < 2) return CHUTE_E_INVALID_ARG;
    CH_TRY(check_points(n, x, y));
    double m[2], c[3];
    CH_TRY(mean_cov_safe(n, x, y, m, c));
    if (mean) {
        mean[0] = m[0];
        mean[1] = m[1];
    }
    if (cov) {
        cov[0] = c[0];
        cov[1] = c[1];
        cov[2] = c[2];
    }
    return CHUTE_OK;
}

/* ------------------------------------------------------------------------------------ */
/* CEP                                                                                   */

static int cmp_double(const void *a, const void *b)
{
    const double u = *(const double *)a, v = *(const double *)b;
    return (u > v) - (u < v);
}

static double *alloc_doubles(size_t n)
{
    if (n == 0 || n > SIZE_MAX / sizeof(double)) return NULL;
    return malloc(n * sizeof(double));
}

/*
 * CEP = empirical median of the radial distances r_i = |p_i - c| (n odd: the middle
 * order statistic; n even: the mean of the two middle ones).
 *
 * Its standard error comes from the distribution-free 95 % confidence interval of the
 * median by order statistics: the number of r_i below the true median is Binomial(n, 1/2),
 * mean n/2 and standard deviation sqrt(n)/2, so by its normal approximation the ranks
 *     k_lo = floor(n/2 - 1.96 sqrt(n)/2),  k_hi = ceil(n/2 + 1.96 sqrt(n)/2)
 * (1-based, rounded outward, clamped to [1, n]) bracket the median with probability
 * ~95 %. The interval [r_(k_lo), r_(k_hi)] is read as +-1.96 standard errors, so
 *     se = (r_(k_hi) - r_(k_lo)) / (2 * 1.96).
 * (1.96 is CH_Z95 = 1.959964 throughout.)
 * For large n this tends to the asymptotic 1 / (2 f(CEP) sqrt(n)) of a sample median
 * (f the density of r), without assuming any distribution. For n = 1, se = 0.
 * buf holds n doubles of scratch; points are validated. Points and centre are taken times
 * `scale` (a power of two, 1 but for overflow), and so are the results.
 */
static void cep_core(size_t n, const double *x, const double *y, double cx, double cy, double scale, double *buf,
                     double *cep, double *se)
{
    for (size_t i = 0; i < n; i++) buf[i] = hypot(x[i] * scale - cx * scale, y[i] * scale - cy * scale);
    qsort(buf, n, sizeof *buf, cmp_double);
    const size_t h = n / 2;
    size_t klo, khi;
    ch_cep_ranks(n, &klo, &khi);
    ch_cep_from_ranks(n, buf[(n % 2) ? h : h - 1], buf[h], buf[klo - 1], buf[khi - 1], cep, se);
}

/* cep_core in the points' units, scaled if a distance overflowed; CHUTE_E_INVALID_ARG when a
 * result is still not finite. */
static int cep_safe(size_t n, const double *x, const double *y, double cx, double cy, double *buf, double *cep,
                    double *se)
{
    cep_core(n, x, y, cx, cy, 1.0, buf, cep, se);
    if (isfinite(*cep) && isfinite(*se)) return CHUTE_OK;
    /* Distances are at most 2 sqrt(2) max|coordinate|: a scale of 1/4 keeps them finite. */
    const double scale = 0.25;
    cep_core(n, x, y, cx, cy, scale, buf, cep, se);
    *cep /= scale;
    *se /= scale;
    return isfinite(*cep) && isfinite(*se) ? CHUTE_OK : CHUTE_E_INVALID_ARG;
}

int chute_stats_cep(size_t n, const double *x, const double *y, double cx, double cy, double *cep, double *se)
{
    if (n < 1 || !cep) return CHUTE_E_INVALID_ARG;
    CH_TRY(check_points(n, x, y));
    if (!isfinite(cx) || !isfinite(cy)) return CHUTE_E_INVALID_ARG;
    double *buf = alloc_doubles(n);
    if (!buf) return CHUTE_E_NOMEM;
    double c, s;
    int rc = cep_safe(n, x, y, cx, cy, buf, &c, &s);
    free(buf);
    CH_TRY(rc);
    *cep = c;
    if (se) *se = s;
    return CHUTE_OK;
}

/*
 * Size of the 1.0 layout of chute_stats_summary (through target): the smallest struct_size
 * accepted. Members added later go after it, and the library fills only those that fit in
 * the caller's struct_size, so an older program's smaller struct is never overrun and a
 * newer program's trailing members (unknown to an older library) are left alone.
 */
#define CH_SUMMARY_SIZE_1_0 (offsetof(chute_stats_summary, target) + sizeof(((chute_stats_summary *)0)->target))

int chute_stats_summarize(size_t n, const double *x, const double *y, const double target[2],
                          chute_stats_summary *out)
{
    if (n < 2 || !out || out->struct_size < CH_SUMMARY_SIZE_1_0) return CHUTE_E_INVALID_ARG;
    CH_TRY(check_points(n, x, y));
    const double tx = target ? target[0] : 0.0, ty = target ? target[1] : 0.0;
    if (!isfinite(tx) || !isfinite(ty)) return CHUTE_E_INVALID_ARG;
    double *buf = alloc_doubles(n);
    if (!buf) return CHUTE_E_NOMEM;

    chute_stats_summary s;
    s.n = n;
    int rc = mean_cov_safe(n, x, y, s.mean, s.cov);
    if (rc != CHUTE_OK) {
        free(buf);
        return rc;
    }
    ch_summary_spread(&s, n, tx, ty);
    rc = cep_safe(n, x, y, s.mean[0], s.mean[1], buf, &s.cep_mean, &s.se_cep_mean);
    if (rc == CHUTE_OK) rc = cep_safe(n, x, y, tx, ty, buf, &s.cep_target, &s.se_cep_target);
    free(buf);
    if (rc != CHUTE_OK) return rc;
    s.struct_size = out->struct_size;
    size_t fill = out->struct_size < sizeof s ? out->struct_size : sizeof s;
    memcpy(out, &s, fill);
    return CHUTE_OK;
}

/* ------------------------------------------------------------------------------------ */
/* Ellipse                                                                               */

/*
 * Closed-form eigen-decomposition of [[a, b], [b, c]]: lambda_1,2 = m +- d with
 * m = (a + c) / 2, d = hypot((a - c) / 2, b). The small eigenvalue is computed as
 * det / lambda_1, which does not cancel for elongated ellipses. A covariance whose small
 * eigenvalue is negative beyond rounding (below -1e-12 lambda_1, e.g. the covariance of
 * exactly collinear points) is rejected as not positive semi-definite; within rounding it
 * is taken as 0. Major-axis angle: 0.5 atan2(2 b, a - c), which is in [-pi/2, pi/2];
 * -pi/2 (b = -0 with a < c) is mapped to +pi/2, and a circular covariance gives 0.
 */
int chute_stats_ellipse(const double cov[3], double p, double *semi_major, double *semi_minor, double *angle_rad)
{
    if (!cov || !isfinite(cov[0]) || !isfinite(cov[1]) || !isfinite(cov[2])) return CHUTE_E_INVALID_ARG;
    if (!isfinite(p) || !(p > 0.0) || !(p < 1.0)) return CHUTE_E_INVALID_ARG;
    const double a = cov[0], b = cov[1], c = cov[2];
    const double m = 0.5 * a + 0.5 * c, d = hypot(0.5 * a - 0.5 * c, b);
    const double l1 = m + d;
    if (!isfinite(l1) || l1 < 0.0) return CHUTE_E_INVALID_ARG;
    double l2 = l1 > 0.0 ? (a * c - b * b) / l1 : m - d;
    if (!isfinite(l2) || l2 < -1e-12 * l1) return CHUTE_E_INVALID_ARG;
    if (l2 < 0.0) l2 = 0.0;
    if (l2 > l1) l2 = l1;

    double angle;
    if (b == 0.0 && a == c) {
        angle = 0.0;
    } else {
        angle = 0.5 * atan2(2.0 * b, a - c);
        if (angle <= -0.5 * CH_PI) angle += CH_PI;
    }
    const double k = -2.0 * log1p(-p); /* chi-square quantile with 2 degrees of freedom */
    if (semi_major) *semi_major = sqrt(l1 * k);
    if (semi_minor) *semi_minor = sqrt(l2 * k);
    if (angle_rad) *angle_rad = angle;
    return CHUTE_OK;
}

/* ------------------------------------------------------------------------------------ */
/* Convergence history                                                                   */

/* Welford's one-pass update of mean and sum of squared deviations, both axes at once. */
int chute_stats_convergence(size_t n, const double *x, const double *y, size_t m, const size_t *counts,
                            double *mean_x, double *mean_y, double *std_x, double *std_y)
{
    if (n < 2) return CHUTE_E_INVALID_ARG;
    CH_TRY(check_points(n, x, y));
    if (m == 0) return CHUTE_OK;
    if (!counts) return CHUTE_E_INVALID_ARG;
    for (size_t k = 0; k < m; k++) {
        if (counts[k] < 2 || counts[k] > n) return CHUTE_E_INVALID_ARG;
        if (k > 0 && counts[k] <= counts[k - 1]) return CHUTE_E_INVALID_ARG;
    }
    /* A dry run over the longest prefix first: the sums of squared deviations only grow, so
     * if the last is finite every earlier one was, and a history that overflows is refused
     * before anything is written (the outputs stay untouched on failure). */
    {
        ch_welford d = {0.0, 0.0, 0.0, 0.0};
        for (size_t i = 0; i < counts[m - 1]; i++) ch_welford_add(&d, i, x[i], y[i]);
        if (!isfinite(d.mx) || !isfinite(d.my) || !isfinite(d.qx) || !isfinite(d.qy)) return CHUTE_E_INVALID_ARG;
    }
    ch_welford w = {0.0, 0.0, 0.0, 0.0};
    size_t i = 0;
    for (size_t k = 0; k < m; k++) {
        for (; i < counts[k]; i++) ch_welford_add(&w, i, x[i], y[i]);
        const double df = (double)(i - 1);
        if (mean_x) mean_x[k] = w.mx;
        if (mean_y) mean_y[k] = w.my;
        if (std_x) std_x[k] = sqrt(w.qx / df);
        if (std_y) std_y[k] = sqrt(w.qy / df);
    }
    return CHUTE_OK;
}

/* ------------------------------------------------------------------------------------ */
/* Fractions inside a region                                                             */

/* The Wilson score interval (Eq. 40) at the normal quantile z: stats_core.h. */
#define wilson_at ch_wilson_at

/* The fraction and its 95 % interval (z = 1.959964). */
static void wilson(size_t k, size_t n, double *fraction, double *lo, double *hi)
{
    wilson_at(CH_Z95, k, n, lo, hi);
    if (fraction) *fraction = (double)k / (double)n;
}

/*
 * Two-sided normal quantile z with P(|Z| <= z) = confidence: Newton's method on
 * erf(z / sqrt 2) = confidence from z = 2, which is monotone-convergent here (erf is concave
 * for z > 0) and reaches double precision in a few steps for confidence in (0, 1 - 1e-15).
 */
static double two_sided_quantile(double confidence)
{
    const double sqrt2 = 1.4142135623730951, c = 0.7978845608028654; /* sqrt(2 / pi) */
    double z = confidence < 0.5 ? 0.5 : 2.0;
    for (int it = 0; it < 100; it++) {
        const double f = erf(z / sqrt2) - confidence, d = c * exp(-0.5 * z * z);
        if (!(d > 0.0)) break;
        const double step = f / d;
        z -= step;
        if (z < 0.0) z = 0.0;
        if (fabs(step) <= 1e-15 * (1.0 + z)) break;
    }
    return z;
}

/* The Wilson score interval (docs/model.md, Eq. 40) at any confidence. */
int chute_stats_proportion_interval(size_t k, size_t n, double confidence, double *lo, double *hi)
{
    if (n < 1 || k > n || !(confidence > 0.0) || !(confidence < 1.0)) return CHUTE_E_INVALID_ARG;
    wilson_at(two_sided_quantile(confidence), k, n, lo, hi);
    return CHUTE_OK;
}

/* Points on the circle (distance == radius) count as inside. */
int chute_stats_fraction_in_circle(size_t n, const double *x, const double *y, double cx, double cy,
                                   double radius, double *fraction, double *lo, double *hi)
{
    if (n < 1) return CHUTE_E_INVALID_ARG;
    CH_TRY(check_points(n, x, y));
    if (!isfinite(cx) || !isfinite(cy) || !isfinite(radius) || !(radius > 0.0)) return CHUTE_E_INVALID_ARG;
    size_t k = 0;
    for (size_t i = 0; i < n; i++)
        if (hypot(x[i] - cx, y[i] - cy) <= radius) k++;
    wilson(k, n, fraction, lo, hi);
    return CHUTE_OK;
}

/*
 * Even-odd rule by ray casting: count the edges (v_j, v_i), j = i - 1 cyclically, that
 * a ray from the point toward +x crosses. An edge is counted when its end-points lie on
 * opposite sides of the ray with the half-open convention (y_i > py) != (y_j > py), so a
 * ray through a vertex counts it once and horizontal edges never; the result therefore
 * does not depend on orientation and handles concave polygons. Points exactly on the
 * boundary may fall on either side. A closing vertex equal to the first is harmless.
 */
static int in_polygon(double px, double py, size_t nv, const double *vx, const double *vy, double s)
{
    int inside = 0;
    px *= s, py *= s;
    for (size_t i = 0, j = nv - 1; i < nv; j = i++) {
        const double yi = s * vy[i], yj = s * vy[j];
        if ((yi > py) != (yj > py)) {
            const double xi = s * vx[i], xc = xi + (py - yi) / (yj - yi) * (s * vx[j] - xi);
            if (px < xc) inside = !inside;
        }
    }
    return inside;
}

/* Largest |value| of n values. */
static double max_abs(size_t n, const double *v, double m)
{
    for (size_t i = 0; i < n; i++)
        if (fabs(v[i]) > m) m = fabs(v[i]);
    return m;
}

/*
 * The factor in_polygon scales every coordinate by: 1, unless some coordinate is beyond
 * 2^1020 (8.99e306), where a difference of two (up to 2 * 1.8e308) would overflow to inf and
 * the crossing become inf * 0 = NaN, so that no point counted (1e308 vertices); then 2^-4,
 * which brings every coordinate below 2^1020 and every difference below 2^1021. A power of
 * two scales every operation's result exactly (no overflow, no underflow that matters at
 * that scale), so the decisions are those of exact-range arithmetic, and with factor 1 the
 * arithmetic is what it always was, to the bit.
 */
static double polygon_scale(double m) { return m > 0x1p1020 ? 0x1p-4 : 1.0; }

int chute_stats_fraction_in_polygon(size_t n, const double *x, const double *y, size_t nv, const double *vx,
                                    const double *vy, double *fraction, double *lo, double *hi)
{
    if (n < 1 || nv < 3) return CHUTE_E_INVALID_ARG;
    CH_TRY(check_points(n, x, y));
    CH_TRY(check_points(nv, vx, vy));
    const double s = polygon_scale(max_abs(nv, vy, max_abs(nv, vx, max_abs(n, y, max_abs(n, x, 0.0)))));
    size_t k = 0;
    for (size_t i = 0; i < n; i++)
        if (in_polygon(x[i], y[i], nv, vx, vy, s)) k++;
    wilson(k, n, fraction, lo, hi);
    return CHUTE_OK;
}

int chute_stats_count_in_polygon(size_t n, const double *x, const double *y, size_t nv, const double *vx,
                                 const double *vy, double dx, double dy, size_t *count)
{
    if (!count || nv < 3) return CHUTE_E_INVALID_ARG;
    if (n > 0) CH_TRY(check_points(n, x, y));
    CH_TRY(check_points(nv, vx, vy));
    if (!isfinite(dx) || !isfinite(dy)) return CHUTE_E_INVALID_ARG;
    double m = max_abs(nv, vy, max_abs(nv, vx, 0.0));
    for (size_t i = 0; i < n; i++) {
        /* A shifted point is a sum: beyond the double range it has no place to be in. */
        if (!isfinite(x[i] + dx) || !isfinite(y[i] + dy)) return CHUTE_E_INVALID_ARG;
        m = fmax(m, fmax(fabs(x[i] + dx), fabs(y[i] + dy)));
    }
    const double s = polygon_scale(m);
    size_t k = 0;
    for (size_t i = 0; i < n; i++)
        if (in_polygon(x[i] + dx, y[i] + dy, nv, vx, vy, s)) k++;
    *count = k;
    return CHUTE_OK;
}

/*
 * Shoelace formula: A = 1/2 sum (x_j y_i - x_i y_j), centroid = sum (x_j + x_i)(x_j y_i - x_i y_j) / 6A,
 * about the first vertex so that far-away coordinates do not cancel.
 */
int chute_stats_polygon_area(size_t nv, const double *vx, const double *vy, double *area, double centroid[2])
{
    if (nv < 3) return CHUTE_E_INVALID_ARG;
    CH_TRY(check_points(nv, vx, vy));
    /* Far-reaching vertices (beyond 2^500, where a difference or a product could overflow:
     * +-1e308 vertices gave inf - inf = NaN) are scaled by a power of two to below 1 first,
     * exactly (every nonzero difference of such coordinates is at least an ulp of the largest,
     * so no product underflows), and the results scaled back; an area beyond the double range
     * is refused rather than returned as inf. Below 2^500 the arithmetic is what it always was,
     * to the bit. */
    const double m = fmax(max_abs(nv, vx, 0.0), max_abs(nv, vy, 0.0));
    int e = 0;
    if (m > 0x1p500) frexp(m, &e); /* m < 2^e */
    const double s = ldexp(1.0, -e);
    double a = 0.0, cx = 0.0, cy = 0.0;
    for (size_t i = 0, j = nv - 1; i < nv; j = i++) {
        const double x0 = s * vx[0], y0 = s * vy[0];
        const double xi = s * vx[i] - x0, yi = s * vy[i] - y0, xj = s * vx[j] - x0, yj = s * vy[j] - y0;
        const double c = xj * yi - xi * yj;
        a += c;
        cx += (xj + xi) * c;
        cy += (yj + yi) * c;
    }
    a *= 0.5;
    /* An area or centroid beyond the double range is refused, and nothing is written then
     * (tests/fuzz/fuzz_zone_polygon found OK with a NaN area for +-1e308 vertices). */
    const double a_out = e ? ldexp(a, 2 * e) : a;
    if (!isfinite(a_out)) return CHUTE_E_INVALID_ARG;
    if (centroid) {
        if (a == 0.0) return CHUTE_E_INVALID_ARG;
        const double gx = vx[0] + ldexp(cx / (6.0 * a), e), gy = vy[0] + ldexp(cy / (6.0 * a), e);
        if (!isfinite(gx) || !isfinite(gy)) return CHUTE_E_INVALID_ARG;
        centroid[0] = gx;
        centroid[1] = gy;
    }
    if (area) *area = a_out;
    return CHUTE_OK;
}
