/* The release window from one landing cloud: see carp.h; the search is the library's chute_carp_window_compute. */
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
    size_t np;
    if (chute_carp_grid_points(half, step, &np) != CHUTE_OK) {
        fprintf(stderr, "chute carp: carp.half_length_m / carp.step_m = %g grid points each side: need 1 .. 1e6\n",
                floor(half / step));
        return -1;
    }
    c->s = malloc(np * sizeof *c->s);
    c->p = malloc(np * sizeof *c->p);
    if (!c->s || !c->p) {
        fprintf(stderr, "chute carp: out of memory\n");
        carp_curve_free(c);
        return -1;
    }
    const cfg_zone *z = &cfg->plan.zones[zone];
    const chute_zone lz = {z->n, z->x, z->y};
    chute_carp_window w = CHUTE_CARP_WINDOW_INIT;
    if (chute_carp_window_compute(&lz, n, x, y, u, half, step, threshold, ZONE_CONFIDENCE, np, c->s, c->p, &w) !=
        CHUTE_OK) {
        fprintf(stderr, "chute: zone %zu: the landing points or vertices are not finite\n", zone);
        carp_curve_free(c);
        return -1;
    }
    c->n = w.npoints;
    c->best = w.best;
    c->have_window = w.have_window;
    c->lo = w.lo, c->hi = w.hi;
    c->clipped = w.clipped;
    return 0;
}
