/* The release window from one landing cloud: see carp.h. */
#include "carp.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void carp_curve_free(carp_curve *c)
{
    free(c->s);
    free(c->p);
    c->s = NULL;
    c->p = NULL;
    c->n = 0;
}

int carp_curve_compute(const cli_config *cfg, size_t zone, size_t n, const double *x, const double *y,
                       const double u[2], double half, double step, double threshold, carp_curve *c)
{
    memset(c, 0, sizeof *c);
    /* A symmetric grid with 0 on it: k = -m .. m, s = k step. */
    double mf = floor(half / step);
    if (!(mf >= 1) || mf > 1e6) {
        fprintf(stderr, "chute carp: carp.half_length_m / carp.step_m = %g grid points each side: need 1 .. 1e6\n", mf);
        return -1;
    }
    size_t m = (size_t)mf;
    c->n = 2 * m + 1;
    c->s = malloc(c->n * sizeof *c->s);
    c->p = malloc(c->n * sizeof *c->p);
    if (!c->s || !c->p) {
        fprintf(stderr, "chute carp: out of memory\n");
        carp_curve_free(c);
        return -1;
    }
    for (size_t j = 0; j < c->n; j++) {
        c->s[j] = ((double)j - (double)m) * step;
        /* Eq. 41: the cloud released at CARP + s u is the cloud at the CARP moved by s u. */
        if (zone_probability(cfg, zone, n, x, y, c->s[j] * u[0], c->s[j] * u[1], &c->p[j]) != 0) {
            carp_curve_free(c);
            return -1;
        }
    }
    /* The best offset: the highest P; on a plateau of equal values, its middle (nearest 0 on a tie). */
    size_t first = 0;
    for (size_t j = 1; j < c->n; j++)
        if (c->p[j].k > c->p[first].k) first = j;
    size_t last = first;
    while (last + 1 < c->n && c->p[last + 1].k == c->p[first].k) last++;
    c->best = (first + last) / 2;
    if (first <= m && m <= last) c->best = m; /* the CARP itself is on the plateau: keep it */
    /* Eq. 42: the window, grown from the best point while P >= threshold. */
    c->have_window = c->p[c->best].p >= threshold;
    if (c->have_window) {
        c->lo = c->hi = c->best;
        while (c->lo > 0 && c->p[c->lo - 1].p >= threshold) c->lo--;
        while (c->hi + 1 < c->n && c->p[c->hi + 1].p >= threshold) c->hi++;
        c->clipped = c->lo == 0 || c->hi == c->n - 1;
    }
    return 0;
}
