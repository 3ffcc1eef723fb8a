/*
 * The opening shock of a Monte Carlo run (the samples' chute_sim_get_peak columns): the
 * distribution of the peak riser tension, g-load and dynamic pressure over the samples that
 * landed, as a planner sizes rigging on it (mean, p95, p99, max). Percentiles are the
 * linear interpolation between order statistics (Hyndman and Fan's type 7, numpy's default).
 */
#include "opening.h"
#include <math.h>
#include <stdlib.h>
#include <stdint.h>
#include <string.h>

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static const double *column(const mc_results *r, int q)
{
    switch (q) {
    case OPENING_RISER: return r->riser;
    case OPENING_G_LOAD: return r->g_load;
    default: return r->q_max;
    }
}

static const char *const names[OPENING_N] = {"max_riser_tension_N", "max_g_load", "max_dynamic_pressure_Pa"};

/* The figures from the sum and the order statistics i95, i95 + 1, i99, i99 + 1 (or the last). */
static void ranks(size_t n, size_t rk[4], double h[2])
{
    const double ps[2] = {0.95, 0.99};
    for (int k = 0; k < 2; k++) {
        h[k] = (double)(n - 1) * ps[k];
        rk[2 * k] = (size_t)floor(h[k]);
        rk[2 * k + 1] = rk[2 * k] + 1 < n ? rk[2 * k] + 1 : n - 1;
    }
}

static void figures(size_t n, double sum, const double at[4], double max, res_opening *d)
{
    size_t rk[4];
    double h[2];
    ranks(n, rk, h);
    d->n = n;
    d->mean = sum / (double)n;
    double *pk[2] = {&d->p95, &d->p99};
    for (int k = 0; k < 2; k++)
        *pk[k] = rk[2 * k] + 1 >= n ? at[2 * k] : at[2 * k] + (h[k] - (double)rk[2 * k]) * (at[2 * k + 1] - at[2 * k]);
    d->max = max;
}

int opening_dist_of(const mc_results *r, int q, res_opening *d)
{
    memset(d, 0, sizeof *d);
    if (r->have_opening) {
        *d = r->opening[q];
        return d->n > 0 ? 0 : -1;
    }
    if (r->stream || !r->riser) return -1; /* a streamed run keeps no per-sample arrays of the whole run */
    const double *c = column(r, q);
    double *v = malloc((r->n ? r->n : 1) * sizeof *v);
    if (!v) return -1;
    size_t n = 0;
    double sum = 0.0;
    for (size_t i = 0; i < r->n; i++)
        if (r->status[i] == CHUTE_SAMPLE_OK && isfinite(c[i])) v[n++] = c[i], sum += c[i];
    if (n > 0) {
        qsort(v, n, sizeof *v, cmp_double);
        size_t rk[4];
        double h[2], at[4];
        ranks(n, rk, h);
        for (int k = 0; k < 4; k++) at[k] = v[rk[k]];
        figures(n, sum, at, v[n - 1], d);
    }
    free(v);
    return n > 0 ? 0 : -1;
}

void opening_json(json_w *w, const mc_results *r)
{
    if (!r->extra_columns || (r->stream && !r->have_opening)) return;
    json_object(w, "opening_shock");
    for (int q = 0; q < OPENING_N; q++) {
        res_opening d;
        int ok = opening_dist_of(r, q, &d) == 0;
        json_object(w, names[q]);
        json_uint(w, "n", d.n);
        if (ok) {
            json_number(w, "mean", d.mean);
            json_number(w, "p95", d.p95);
            json_number(w, "p99", d.p99);
            json_number(w, "max", d.max);
        } else {
            json_null(w, "mean"), json_null(w, "p95"), json_null(w, "p99"), json_null(w, "max");
        }
        json_end(w);
    }
    json_end(w);
}

void opening_text(FILE *f, const mc_results *r)
{
    if (!r->extra_columns || (r->stream && !r->have_opening)) return;
    static const char *const label[OPENING_N] = {"riser tension", "g-load", "dynamic pr."};
    static const char *const unit[OPENING_N] = {"N", "g", "Pa"};
    for (int q = 0; q < OPENING_N; q++) {
        res_opening d;
        if (opening_dist_of(r, q, &d) != 0) continue;
        fprintf(f, "  %-13s peak mean %.6g %s, p95 %.6g, p99 %.6g, max %.6g (%zu samples)\n", label[q], d.mean, unit[q],
                d.p95, d.p99, d.max, d.n);
    }
}

/* ---------------------------------------------------------------- a streamed run */

int opening_stream_add(opening_stream *s, const mc_results *blk, size_t i)
{
    const double v[OPENING_N] = {blk->riser[i], blk->g_load[i], blk->q_max[i]};
    if (fwrite(v, sizeof v, 1, s->f) != 1) return -1;
    s->records++;
    return 0;
}

#define NBINS 65536
#define CHUNK 4096

/* The values of quantity q at ranks rk[0..3] among the finite ones, their sum (file order)
 * and largest; n their count. */
static int select_q(opening_stream *s, int q, double *sum, double *max, size_t *n, double at[4])
{
    double buf[CHUNK * OPENING_N];
    uint64_t *hist = malloc(4 * (size_t)NBINS * sizeof *hist), prefix[4] = {0};
    if (!hist) return -1;
    size_t rk[4] = {0}, left[4];
    *sum = 0.0, *max = -HUGE_VAL, *n = 0;
    for (int pass = -1; pass < 4; pass++) { /* pass -1: count, sum, max */
        const int shift = 48 - 16 * (pass < 0 ? 0 : pass);
        memset(hist, 0, 4 * (size_t)NBINS * sizeof *hist);
        if (fseek(s->f, 0, SEEK_SET) != 0) break;
        size_t todo = s->records, got;
        while (todo > 0 && (got = fread(buf, OPENING_N * sizeof(double), todo < CHUNK ? todo : CHUNK, s->f)) > 0) {
            for (size_t i = 0; i < got; i++) {
                double v = buf[i * OPENING_N + q];
                if (!isfinite(v)) continue;
                if (pass < 0) {
                    *sum += v, ++*n;
                    if (v > *max) *max = v;
                    continue;
                }
                uint64_t u;
                memcpy(&u, &v, sizeof u);
                for (int k = 0; k < 4; k++)
                    if (pass == 0 || (u >> (shift + 16)) == prefix[k]) hist[(size_t)k * NBINS + ((u >> shift) & 0xFFFF)]++;
            }
            todo -= got;
        }
        if (todo > 0) break;
        if (pass < 0) {
            if (*n == 0) {
                free(hist);
                return 0;
            }
            double h[2];
            ranks(*n, rk, h);
            for (int k = 0; k < 4; k++) left[k] = rk[k];
            continue;
        }
        for (int k = 0; k < 4; k++) {
            const uint64_t *hk = hist + (size_t)k * NBINS;
            size_t b = 0;
            while (b < NBINS - 1 && left[k] >= hk[b]) left[k] -= hk[b++];
            prefix[k] = (prefix[k] << 16) | b;
        }
        if (pass == 3) {
            for (int k = 0; k < 4; k++) memcpy(&at[k], &prefix[k], sizeof at[k]);
            free(hist);
            return 0;
        }
    }
    free(hist);
    return -1;
}

int opening_stream_finish(opening_stream *s, mc_results *all)
{
    for (int q = 0; q < OPENING_N; q++) {
        double sum, max, at[4];
        size_t n;
        if (select_q(s, q, &sum, &max, &n, at) != 0) {
            fprintf(stderr, "chute mc: cannot read the opening-shock scratch file\n");
            return -1;
        }
        memset(&all->opening[q], 0, sizeof all->opening[q]);
        if (n > 0) figures(n, sum, at, max, &all->opening[q]);
    }
    all->have_opening = 1;
    return 0;
}
