/*
 * The statistics of a streamed run from its scratch file of landed points (stream.h).
 *
 * Every figure is computed with lib/mc/stats.c's arithmetic, operation for operation and in the
 * same (index) order, so it is the in-memory run's to the bit (tests/cli/test_stream.sh
 * compares summary.json's numbers):
 * - mean and covariance: the corrected two-pass algorithm of chute_stats_mean_cov (the first
 *   pass's plain sums were taken as the points were written; the second reads the file);
 * - convergence.csv: Welford's update of chute_stats_convergence, its values taken as the
 *   pass reaches the counts;
 * - fractions within radii: the count of hypot(x - cx, y - cy) <= radius and the Wilson
 *   interval at z = 1.959964 (Eq. 40), as chute_stats_fraction_in_circle;
 * - CEPs: the order statistics chute_stats_cep takes from its sorted radii (the median or
 *   the two middle ones, and the ranks k_lo, k_hi of its standard error), found exactly by
 *   radix selection: a radius is >= 0, so its IEEE bit pattern as an unsigned integer orders
 *   as the radius does; 4 passes over the file each fix 16 more bits of every wanted order
 *   statistic by a 2^16-bin histogram of the candidates that share the bits fixed so far.
 *   Memory: 8 histograms of 512 KB, whatever N; the file (16 bytes a point) read 5 times.
 * Not reproduced: the library's rescaling of points near +-1e308 (overflowing sums), which
 * landings never reach; a streamed run that overflows says so and reports no statistics.
 */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "stream.h"

/* lib/mc/stats.c's CH_Z95: the two-sided 95 % normal quantile of the CEP and Wilson intervals. */
#define STREAM_Z95 1.959964
/* Points read at a time. */
#define CHUNK 8192
/* Order statistics per centre: the median's one or two, k_lo, k_hi. */
#define NRANKS 4
#define NBINS 65536

typedef struct reader {
    FILE *f;
    double buf[2 * CHUNK];
} reader;

static int rewind_file(reader *rd)
{
    if (fflush(rd->f) != 0 || fseek(rd->f, 0, SEEK_SET) != 0) {
        perror("chute mc: the streamed run's scratch file");
        return -1;
    }
    return 0;
}

/* The next up to CHUNK points (x, y interleaved in rd->buf); 0 at the end, (size_t)-1 on error. */
static size_t read_chunk(reader *rd, size_t left)
{
    size_t want = left < CHUNK ? left : CHUNK;
    if (want == 0) return 0;
    if (fread(rd->buf, 2 * sizeof(double), want, rd->f) != want) {
        fprintf(stderr, "chute mc: the streamed run's scratch file ended early (a read error)\n");
        return (size_t)-1;
    }
    return want;
}

/* Wilson score interval at z (lib/mc/stats.c wilson_at, Eq. 40). */
static void wilson(size_t k, size_t n, double *fraction, double *lo, double *hi)
{
    const double z = STREAM_Z95;
    const double nn = (double)n, p = (double)k / nn, z2n = z * z / nn;
    const double denom = 1.0 + z2n;
    const double centre = (p + 0.5 * z2n) / denom;
    const double half = z * sqrt(p * (1.0 - p) / nn + 0.25 * z2n / nn) / denom;
    double l = k == 0 ? 0.0 : centre - half, h = k == n ? 1.0 : centre + half;
    if (l < 0.0) l = 0.0;
    if (h > 1.0) h = 1.0;
    *lo = l;
    *hi = h;
    *fraction = (double)k / (double)n;
}

/* The 0-based ranks of chute_stats_cep's order statistics for n radii: [0], [1] the median's
 * (equal for odd n), [2] k_lo - 1, [3] k_hi - 1. */
static void cep_ranks(size_t n, size_t rank[NRANKS])
{
    const size_t h = n / 2;
    rank[0] = (n % 2) ? h : h - 1;
    rank[1] = h;
    const double half = 0.5 * (double)n, w = 0.5 * STREAM_Z95 * sqrt((double)n);
    double klo = floor(half - w), khi = ceil(half + w);
    if (klo < 1.0) klo = 1.0;
    if (khi > (double)n) khi = (double)n;
    if (khi < klo) khi = klo;
    rank[2] = (size_t)klo - 1;
    rank[3] = (size_t)khi - 1;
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

/*
 * The order statistics of the radii about the 2 centres (cx[c], cy[c]) at ranks rank[],
 * exactly (radix selection, see the top). out[c][k]: the value of rank k about centre c.
 */
static int select_radii(reader *rd, size_t n, const double cx[2], const double cy[2], const size_t rank[NRANKS],
                        double out[2][NRANKS])
{
    enum { NSEL = 2 * NRANKS };
    uint64_t *hist = malloc((size_t)NSEL * NBINS * sizeof *hist);
    if (!hist) {
        fprintf(stderr, "chute mc: out of memory for the CEP selection\n");
        return -1;
    }
    uint64_t prefix[NSEL] = {0};
    size_t left_rank[NSEL];
    for (int s = 0; s < NSEL; s++) left_rank[s] = rank[s % NRANKS];
    for (int pass = 0; pass < 4; pass++) {
        const int shift = 48 - 16 * pass;
        memset(hist, 0, (size_t)NSEL * NBINS * sizeof *hist);
        if (rewind_file(rd) != 0) {
            free(hist);
            return -1;
        }
        size_t left = n, got;
        while ((got = read_chunk(rd, left)) != 0) {
            if (got == (size_t)-1) {
                free(hist);
                return -1;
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
            left -= got;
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
    return 0;
}

int stream_stats(FILE *f, size_t nok, double sx, double sy, mc_results *r, const cli_config *cfg)
{
    r->nok = nok;
    r->have_stats = nok >= 2;
    if (!r->have_stats) return 0;
    static reader rd; /* 128 KB: not on the stack */
    rd.f = f;
    const double nn = (double)nok, tx = cfg->target.x_m, ty = cfg->target.y_m;

    /* Convergence counts (results_compute's). */
    size_t m = cfg->outputs.convergence_points + 1;
    if (results_alloc_convergence(r, m) != 0) return -1;
    r->nconv = results_convergence_counts(nok, cfg->outputs.convergence_points, r->conv_n);

    /* The second pass: deviations from the first pass's mean, within-radius counts, Welford. */
    const double mx = sx / nn, my = sy / nn;
    double dx = 0.0, dy = 0.0, sxx = 0.0, sxy = 0.0, syy = 0.0;
    double wmx = 0.0, wmy = 0.0, qx = 0.0, qy = 0.0;
    size_t within[CFG_MAX_NUMBERS] = {0}, nwithin = cfg->outputs.radii_m.n, i = 0, kc = 0;
    if (rewind_file(&rd) != 0) return -1;
    size_t got;
    while ((got = read_chunk(&rd, nok - i)) != 0) {
        if (got == (size_t)-1) return -1;
        for (size_t j = 0; j < got; j++, i++) {
            const double x = rd.buf[2 * j], y = rd.buf[2 * j + 1];
            const double ex = x - mx, ey = y - my;
            dx += ex;
            dy += ey;
            sxx += ex * ex;
            sxy += ex * ey;
            syy += ey * ey;
            for (size_t k = 0; k < nwithin; k++)
                if (hypot(x - tx, y - ty) <= cfg->outputs.radii_m.v[k]) within[k]++;
            const double inv = 1.0 / (double)(i + 1);
            const double wx = x - wmx, wy = y - wmy;
            wmx += wx * inv;
            wmy += wy * inv;
            qx += wx * (x - wmx);
            qy += wy * (y - wmy);
            if (kc < r->nconv && i + 1 == r->conv_n[kc]) {
                const double df = (double)i;
                r->conv_mean_x[kc] = wmx;
                r->conv_mean_y[kc] = wmy;
                r->conv_std_x[kc] = sqrt(qx / df);
                r->conv_std_y[kc] = sqrt(qy / df);
                kc++;
            }
        }
    }
    chute_stats_summary *s = &r->sum;
    *s = (chute_stats_summary)CHUTE_STATS_SUMMARY_INIT;
    s->n = nok;
    sxx -= dx * dx / nn;
    sxy -= dx * dy / nn;
    syy -= dy * dy / nn;
    s->mean[0] = mx + dx / nn;
    s->mean[1] = my + dy / nn;
    s->cov[0] = sxx > 0.0 ? sxx / (nn - 1.0) : 0.0;
    s->cov[1] = sxy / (nn - 1.0);
    s->cov[2] = syy > 0.0 ? syy / (nn - 1.0) : 0.0;
    for (int k = 0; k < 3; k++)
        if (!isfinite(s->cov[k]) || (k < 2 && !isfinite(s->mean[k]))) {
            fprintf(stderr, "chute mc: the landings' mean or covariance overflows a double: a streamed run does not "
                            "rescale (run it in memory, without --stream)\n");
            return -1;
        }
    s->std[0] = sqrt(s->cov[0]);
    s->std[1] = sqrt(s->cov[2]);
    const double rn = sqrt(nn), rdf = sqrt(2.0 * (double)(nok - 1));
    for (int k = 0; k < 2; k++) {
        s->se_mean[k] = s->std[k] / rn;
        s->se_std[k] = s->std[k] / rdf;
    }
    s->target[0] = tx;
    s->target[1] = ty;

    /* The CEPs about the mean and about the target, and their standard errors (cep_core). */
    size_t rank[NRANKS];
    cep_ranks(nok, rank);
    const double cx[2] = {s->mean[0], tx}, cy[2] = {s->mean[1], ty};
    double v[2][NRANKS];
    if (select_radii(&rd, nok, cx, cy, rank, v) != 0) return -1;
    double cep[2], se[2];
    for (int c = 0; c < 2; c++) {
        cep[c] = (nok % 2) ? v[c][1] : 0.5 * (v[c][0] + v[c][1]);
        se[c] = (v[c][3] - v[c][2]) / (2.0 * STREAM_Z95);
    }
    s->cep_mean = cep[0], s->se_cep_mean = se[0];
    s->cep_target = cep[1], s->se_cep_target = se[1];

    for (int k = 0; k < RES_NELLIPSES; k++) {
        res_ellipse *e = &r->ell[k];
        e->p = results_ellipse_p[k];
        int rc = chute_stats_ellipse(s->cov, e->p, &e->semi_major_m, &e->semi_minor_m, &e->angle_rad);
        if (rc != CHUTE_OK) {
            fprintf(stderr, "chute: chute_stats_ellipse failed: %s (%s)\n", chute_status_message(rc),
                    chute_status_name(rc));
            return -1;
        }
    }
    r->nwithin = nwithin;
    for (size_t k = 0; k < nwithin; k++) {
        res_within *w = &r->within[k];
        w->radius_m = cfg->outputs.radii_m.v[k];
        wilson(within[k], nok, &w->fraction, &w->lo, &w->hi);
    }
    return results_check_finite(r);
}
