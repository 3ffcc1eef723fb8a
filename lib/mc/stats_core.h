/*
 * The arithmetic of the landing statistics, shared by the in-memory functions (stats.c)
 * and the streamed ones (plan_stream.c) so that both give the same bits: each step is
 * written once here and both loops call it in the same (index) order.
 */
#ifndef CHUTE_STATS_CORE_H
#define CHUTE_STATS_CORE_H
#include <math.h>
#include <stddef.h>
#include "chute/stats.h"

/* Two-sided 95 % normal quantile used by the CEP interval and the Wilson interval. */
#define CH_Z95 1.959964

/* The second pass of the corrected two-pass mean and covariance (Chan, Golub & LeVeque
 * 1983): sums of the deviations from the first pass's mean and of their products. */
typedef struct ch_cov_acc {
    double mx, my;                 /* the first pass's mean */
    double dx, dy, sxx, sxy, syy;
} ch_cov_acc;

static inline void ch_cov_begin(ch_cov_acc *a, double sx, double sy, size_t n)
{
    a->mx = sx / (double)n, a->my = sy / (double)n;
    a->dx = a->dy = a->sxx = a->sxy = a->syy = 0.0;
}

static inline void ch_cov_add(ch_cov_acc *a, double x, double y)
{
    const double ex = x - a->mx, ey = y - a->my;
    a->dx += ex;
    a->dy += ey;
    a->sxx += ex * ex;
    a->sxy += ex * ey;
    a->syy += ey * ey;
}

/* The mean and covariance, minus the (tiny, in exact arithmetic zero) correction that
 * cancels the rounding error of the first pass's mean. */
static inline void ch_cov_end(ch_cov_acc *a, size_t n, double mean[2], double cov[3])
{
    const double nn = (double)n;
    a->sxx -= a->dx * a->dx / nn;
    a->sxy -= a->dx * a->dy / nn;
    a->syy -= a->dy * a->dy / nn;
    mean[0] = a->mx + a->dx / nn; /* the same correction applied to the mean */
    mean[1] = a->my + a->dy / nn;
    cov[0] = a->sxx > 0.0 ? a->sxx / (nn - 1.0) : 0.0;
    cov[1] = a->sxy / (nn - 1.0);
    cov[2] = a->syy > 0.0 ? a->syy / (nn - 1.0) : 0.0;
}

/* Welford's one-pass update of mean and sum of squared deviations, both axes at once;
 * i is the 0-based index of the point added. */
typedef struct ch_welford {
    double mx, my, qx, qy;
} ch_welford;

static inline void ch_welford_add(ch_welford *w, size_t i, double x, double y)
{
    const double inv = 1.0 / (double)(i + 1);
    const double ex = x - w->mx, ey = y - w->my;
    w->mx += ex * inv;
    w->my += ey * inv;
    w->qx += ex * (x - w->mx);
    w->qy += ey * (y - w->my);
}

/*
 * The 1-based ranks k_lo, k_hi of the order statistics bracketing the median of n values
 * with ~95 % probability (stats.c, cep_core): floor(n/2 - 1.96 sqrt(n)/2) and
 * ceil(n/2 + 1.96 sqrt(n)/2), clamped to [1, n].
 */
static inline void ch_cep_ranks(size_t n, size_t *klo_out, size_t *khi_out)
{
    const double half = 0.5 * (double)n, w = 0.5 * CH_Z95 * sqrt((double)n);
    double klo = floor(half - w), khi = ceil(half + w);
    if (klo < 1.0) klo = 1.0;
    if (khi > (double)n) khi = (double)n;
    if (khi < klo) khi = klo;
    *klo_out = (size_t)klo;
    *khi_out = (size_t)khi;
}

/* CEP and its se from the sorted-order values: the median's one or two (m0 = m1 for odd n)
 * and the values of ranks k_lo, k_hi. */
static inline void ch_cep_from_ranks(size_t n, double m0, double m1, double rlo, double rhi, double *cep, double *se)
{
    *cep = (n % 2) ? m1 : 0.5 * (m0 + m1);
    *se = (rhi - rlo) / (2.0 * CH_Z95);
}

/*
 * Wilson score interval of a binomial proportion k / n at the normal quantile z (Eq. 40):
 *   centre = (p + z^2 / 2n) / (1 + z^2 / n),
 *   half   = z sqrt(p (1 - p) / n + z^2 / 4n^2) / (1 + z^2 / n).
 * Unlike the normal (Wald) interval it stays inside [0, 1] and is not empty at k = 0 or n.
 */
static inline void ch_wilson_at(double z, size_t k, size_t n, double *lo, double *hi)
{
    const double nn = (double)n, p = (double)k / nn, z2n = z * z / nn;
    const double denom = 1.0 + z2n;
    const double centre = (p + 0.5 * z2n) / denom;
    const double half = z * sqrt(p * (1.0 - p) / nn + 0.25 * z2n / nn) / denom;
    double l = k == 0 ? 0.0 : centre - half, h = k == n ? 1.0 : centre + half;
    if (l < 0.0) l = 0.0;
    if (h > 1.0) h = 1.0;
    if (lo) *lo = l;
    if (hi) *hi = h;
}

/* The spread of a summary from its covariance: the standard deviations and the standard
 * errors of the mean, sd / sqrt(n), and of the sd, sd / sqrt(2 (n - 1)) (normal theory),
 * and the target. One arithmetic for the in-memory and the streamed summaries. */
static inline void ch_summary_spread(chute_stats_summary *s, size_t n, double tx, double ty)
{
    s->std[0] = sqrt(s->cov[0]);
    s->std[1] = sqrt(s->cov[2]);
    const double rn = sqrt((double)n), rdf = sqrt(2.0 * (double)(n - 1));
    for (int k = 0; k < 2; k++) {
        s->se_mean[k] = s->std[k] / rn;
        s->se_std[k] = s->std[k] / rdf;
    }
    s->target[0] = tx;
    s->target[1] = ty;
}
#endif
