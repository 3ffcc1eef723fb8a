/*
 * The release window of `chute carp` from one landing cloud (docs/model.md, Eqs. 41-42), by
 * the library (chute_carp_window_compute, include/chute/plan.h).
 *
 * With a wind that depends only on altitude (no GRIB 3-D field) nothing in the model depends
 * on the horizontal position, so releasing at p + s u (u the unit vector of the track) moves
 * every landing by exactly s u: P(in zone) against the along-track offset s is a recount of
 * the one cloud shifted along u, on a grid of offsets. The window is the run of grid points
 * around the best one with P >= threshold; its ends lie within one grid step of where P
 * crosses the threshold.
 */
#ifndef CLI_CARP_H
#define CLI_CARP_H
#include <stddef.h>
#include "config.h"
#include "zone.h"

typedef struct carp_curve {
    size_t n;               /* grid points */
    double *s;              /* along-track offset from the CARP, m */
    zone_p *p;              /* P(in zone) released at CARP + s u */
    size_t best;            /* index of the highest P (the middle of its plateau) */
    int have_window;        /* some grid point reaches the threshold */
    size_t lo, hi;          /* the window: grid points lo..hi all >= threshold, around best */
    int clipped;            /* the window reaches an end of the grid */
} carp_curve;

/*
 * The curve of zone `zone` for the cloud (x, y) released at the CARP, along unit vector u,
 * offsets -half .. +half by step. 0, or -1 (printed).
 */
int carp_curve_compute(const cli_config *cfg, size_t zone, size_t n, const double *x, const double *y,
                       const double u[2], double half, double step, double threshold, carp_curve *c);
void carp_curve_free(carp_curve *c);

#endif
