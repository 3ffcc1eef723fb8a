/*
 * The statistics of a landing set read in passes through a callback (include/chute/plan.h),
 * memory flat in n, equal to chute_stats_summarize's to the bit: the same arithmetic
 * (stats_core.h, shared with stats.c) in the same (index) order:
 * - mean and covariance: the corrected two-pass algorithm (pass 1 the plain sums, pass 2
 *   the deviations);
 * - the convergence history: Welford's update of chute_stats_convergence, its values taken
 *   as pass 2 reaches the counts; the counts within radii of the target, in pass 2 too;
 * - CEPs: the order statistics chute_stats_cep takes from its sorted radii (the median or
 *   the two middle ones, and the ranks k_lo, k_hi of its standard error), found exactly by
 *   radix selection: a radius is >= 0, so its IEEE bit pattern as an unsigned integer orders
 *   as the radius does; 4 passes each fix 16 more bits of every wanted order statistic by a
 *   2^16-bin histogram of the candidates that share the bits fixed so far. Memory: 8
 *   histograms of 512 KB, whatever n.
 * Not reproduced: chute_stats_summarize's rescaling of points near +-1e308 (overflowing
 * sums), which landings never reach: such a set is CHUTE_E_INVALID_ARG here.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "internal.h"
#include "stats_core.h"
#include <chute/plan.h>

/* Points read at a time. */
#define CHUNK 8192
/* Order statistics per centre: the median's one or two, k_lo, k_hi. */
#define NRANKS 4
#define NBINS 65536

typedef struct reader {
    chute_stats_read_fn read;
    void *user;
    size_t n, pos;
    double *buf; /* 2 CHUNK */
} reader;

static void rewind_reader(reader *rd) { rd->pos = 0; }

/* The next up to CHUNK points into rd->buf; their number (0 at the end), or (size_t)-1 when the callback fails. */
static size_t read_chunk(reader *rd)
{
    const size_t left = rd->n - rd->pos, want = left < CHUNK ? left : CHUNK;
    if (want == 0) return 0;
    if (rd->read(rd->user, rd->pos, want, rd->buf) != 0) return (size_t)-1;
    rd->pos += want;
    return want;
}

/* The 0-based ranks of chute_stats_cep's order statistics for n radii: [0], [1] the median's
 * (equal for odd n), [2] k_lo - 1, [3] k_hi - 1. */
static void cep_ranks(size_t n, size_t rank[NRANKS])
{
    const size_t h = n / 2;
    rank[0] = (n % 2) ? h : h - 1;
    rank[1] = h;
    size_t klo, khi;
    ch_cep_ranks(n, &klo, &khi);
    rank[2] = klo - 1;
    rank[3] = khi - 1;
}

static uint64_t bits_of(double v)
{
    uint64_t u;
    memcpy(&u, &v, sizeof u);
    return u;
}

static double double_of(uint64_t u)
{
    double v;
    memcpy(&v, &u, sizeof v);
    return v;
}

/* The order statistics of the radii about the 2 centres (cx[c], cy[c]) at ranks rank[],
 * exactly (radix selection, see the top). out[c][k]: the value of rank k about centre c. */
static int select_radii(reader *rd, const double cx[2], const double cy[2], const size_t rank[NRANKS],
                        double out[2][NRANKS])
{
    enum { NSEL = 2 * NRANKS };
    uint64_t *hist = malloc((size_t)NSEL * NBINS * sizeof *hist);
    if (!hist) return CHUTE_E_NOMEM;
    uint64_t prefix[NSEL] = {0};
    size_t left_rank[NSEL];
    for (int s = 0; s < NSEL; s++) left_rank[s] = rank[s % NRANKS];
    for (int pass = 0; pass < 4; pass++) {
        const int shift = 48 - 16 * pass;
        memset(hist, 0, (size_t)NSEL * NBINS * sizeof *hist);
        rewind_reader(rd);
        size_t got;
        while ((got = read_chunk(rd)) != 0) {
            if (got == (size_t)-1) {
                free(hist);
                return CHUTE_E_CALLBACK;
            }
            for (size_t i = 0; i < got; i++) {
                const double x = rd->buf[2 * i], y = rd->buf[2 * i + 1];
                for (int c = 0; c < 2; c++) {
                    /* cep_core's radius at scale 1 (multiplying by 1.0 changes no bit). */
                    const uint64_t u = bits_of(hypot(x - cx[c], y - cy[c]));
                    for (int k = 0; k < NRANKS; k++) {
                        const int s = c * NRANKS + k;
                        if (pass == 0 || (u >> (shift + 16)) == prefix[s])
                            hist[(size_t)s * NBINS + ((u >> shift) & 0xFFFF)]++;
                    }
                }
            }
        }
        for (int s = 0; s < NSEL; s++) {
            const uint64_t *h = hist + (size_t)s * NBINS;
            size_t b = 0;
            while (b < NBINS - 1 && left_rank[s] >= h[b]) left_rank[s] -= h[b++];
            prefix[s] = (prefix[s] << 16) | b;
        }
    }
    free(hist);
    for (int s = 0; s < NSEL; s++) out[s / NRANKS][s % NRANKS] = double_of(prefix[s]);
    return CHUTE_OK;
}

#define SUMMARY_SIZE_1_0 (offsetof(chute_stats_summary, target) + sizeof(((chute_stats_summary *)0)->target))

static int summarize(reader *rd, const double target[2], size_t nradii, const double *radii, size_t *within,
                     size_t nconv, const size_t *counts, double *mean_x, double *mean_y, double *std_x, double *std_y,
                     chute_stats_summary *out)
{
    const size_t n = rd->n;
    const double tx = target ? target[0] : 0.0, ty = target ? target[1] : 0.0;
    /* Pass 1: the plain sums, and every point checked. */
    double sx = 0.0, sy = 0.0;
    size_t got;
    rewind_reader(rd);
    while ((got = read_chunk(rd)) != 0) {
        if (got == (size_t)-1) return CHUTE_E_CALLBACK;
        for (size_t j = 0; j < got; j++) {
            const double x = rd->buf[2 * j], y = rd->buf[2 * j + 1];
            if (!isfinite(x) || !isfinite(y)) return CHUTE_E_INVALID_ARG;
            sx += x;
            sy += y;
        }
    }
    /* Pass 2: the deviations, the within-radius counts, Welford's history. */
    ch_cov_acc acc;
    ch_cov_begin(&acc, sx, sy, n);
    ch_welford wf = {0.0, 0.0, 0.0, 0.0};
    for (size_t k = 0; k < nradii; k++) within[k] = 0;
    size_t i = 0, kc = 0;
    rewind_reader(rd);
    while ((got = read_chunk(rd)) != 0) {
        if (got == (size_t)-1) return CHUTE_E_CALLBACK;
        for (size_t j = 0; j < got; j++, i++) {
            const double x = rd->buf[2 * j], y = rd->buf[2 * j + 1];
            ch_cov_add(&acc, x, y);
            for (size_t k = 0; k < nradii; k++)
                if (hypot(x - tx, y - ty) <= radii[k]) within[k]++;
            ch_welford_add(&wf, i, x, y);
            if (kc < nconv && i + 1 == counts[kc]) {
                const double df = (double)i;
                if (mean_x) mean_x[kc] = wf.mx;
                if (mean_y) mean_y[kc] = wf.my;
                if (std_x) std_x[kc] = sqrt(wf.qx / df);
                if (std_y) std_y[kc] = sqrt(wf.qy / df);
                kc++;
            }
        }
    }
    chute_stats_summary s;
    s.n = n;
    ch_cov_end(&acc, n, s.mean, s.cov);
    for (int k = 0; k < 3; k++)
        if (!isfinite(s.cov[k]) || (k < 2 && !isfinite(s.mean[k]))) return CHUTE_E_INVALID_ARG;
    ch_summary_spread(&s, n, tx, ty);
    /* Passes 3-6: the CEPs about the mean and about the target, and their standard errors. */
    size_t rank[NRANKS];
    cep_ranks(n, rank);
    const double cx[2] = {s.mean[0], tx}, cy[2] = {s.mean[1], ty};
    double v[2][NRANKS];
    CH_TRY(select_radii(rd, cx, cy, rank, v));
    ch_cep_from_ranks(n, v[0][0], v[0][1], v[0][2], v[0][3], &s.cep_mean, &s.se_cep_mean);
    ch_cep_from_ranks(n, v[1][0], v[1][1], v[1][2], v[1][3], &s.cep_target, &s.se_cep_target);
    if (!isfinite(s.cep_mean) || !isfinite(s.cep_target)) return CHUTE_E_INVALID_ARG;
    s.struct_size = out->struct_size;
    memcpy(out, &s, out->struct_size < sizeof s ? out->struct_size : sizeof s);
    return CHUTE_OK;
}

int chute_stats_summarize_stream(size_t n, chute_stats_read_fn read, void *user, const double target[2],
                                 size_t nradii, const double *radii, double *fraction, double *lo, double *hi, size_t nconv,
                                 const size_t *counts, double *mean_x, double *mean_y, double *std_x, double *std_y,
                                 chute_stats_summary *out)
{
    if (n < 2 || !read || !out || out->struct_size < SUMMARY_SIZE_1_0) return CHUTE_E_INVALID_ARG;
    if (target && (!isfinite(target[0]) || !isfinite(target[1]))) return CHUTE_E_INVALID_ARG;
    if (nradii > 0 && !radii) return CHUTE_E_INVALID_ARG;
    for (size_t k = 0; k < nradii; k++)
        if (!isfinite(radii[k]) || !(radii[k] > 0)) return CHUTE_E_INVALID_ARG;
    if (nconv > 0 && !counts) return CHUTE_E_INVALID_ARG;
    for (size_t k = 0; k < nconv; k++)
        if (counts[k] < 2 || counts[k] > n || (k > 0 && counts[k] <= counts[k - 1])) return CHUTE_E_INVALID_ARG;
    reader rd = {read, user, n, 0, malloc(2 * CHUNK * sizeof(double))};
    size_t *within = nradii ? malloc(nradii * sizeof *within) : NULL;
    int rc = CHUTE_E_NOMEM;
    if (rd.buf && (within || nradii == 0))
        rc = summarize(&rd, target, nradii, radii, within, nconv, counts, mean_x, mean_y, std_x, std_y, out);
    /* The fractions within the radii and their 95 % Wilson intervals, as chute_stats_fraction_in_circle. */
    for (size_t k = 0; rc == CHUTE_OK && k < nradii; k++) {
        if (fraction) fraction[k] = (double)within[k] / (double)n;
        ch_wilson_at(CH_Z95, within[k], n, lo ? &lo[k] : NULL, hi ? &hi[k] : NULL);
    }
    free(within);
    free(rd.buf);
    return rc;
}
