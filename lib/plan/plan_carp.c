/*
 * The computed air release point and the release window (include/chute/plan.h;
 * docs/model.md, Eqs. 41-42).
 *
 * With a wind that depends only on altitude nothing in the model depends on the horizontal
 * position, so releasing at p + s u (u the unit vector of the track) moves every landing by
 * exactly s u: P(in zone) against the along-track offset s is a recount of the one cloud
 * shifted along u, on a grid of offsets. The window is the run of grid points around the
 * best one with P >= threshold; its ends lie within one grid step of where P crosses it.
 */
#include <math.h>
#include <string.h>
#include "internal.h"
#include <chute/plan.h>

#define DEG (3.14159265358979323846 / 180.0)

int chute_carp_track(double heading_deg, double u[2])
{
    if (!u || !isfinite(heading_deg)) return CHUTE_E_INVALID_ARG;
    u[0] = sin(heading_deg * DEG);
    u[1] = cos(heading_deg * DEG);
    return CHUTE_OK;
}

int chute_carp_next_release(const double release[2], const double mean[2], const double aim[2], double next[2])
{
    if (!release || !mean || !aim || !next) return CHUTE_E_INVALID_ARG;
    for (int k = 0; k < 2; k++)
        if (!isfinite(release[k]) || !isfinite(mean[k]) || !isfinite(aim[k])) return CHUTE_E_INVALID_ARG;
    /* Eq. 41: p_{k+1} = p_k + (aim - mean_k), written as the command-line tool adds it. */
    double p[2] = {release[0], release[1]};
    p[0] += aim[0] - mean[0];
    p[1] += aim[1] - mean[1];
    next[0] = p[0], next[1] = p[1];
    return CHUTE_OK;
}

int chute_carp_solve(chute_carp_run_fn run, void *user, const double release[2], const double aim[2], int rigid,
                     double tolerance_m, size_t max_runs, size_t *runs, int *converged, double carp[2])
{
    if (!run || !release || !aim || !carp || max_runs < 1 || !(tolerance_m > 0) || !isfinite(tolerance_m))
        return CHUTE_E_INVALID_ARG;
    for (int k = 0; k < 2; k++)
        if (!isfinite(release[k]) || !isfinite(aim[k])) return CHUTE_E_INVALID_ARG;
    double p[2] = {release[0], release[1]}, rel[2] = {p[0], p[1]}, mean[2] = {NAN, NAN};
    int conv = 0;
    size_t k = 0;
    while (k < max_runs) {
        rel[0] = p[0], rel[1] = p[1];
        if (run(user, k, rel, mean) != 0) return CHUTE_E_CALLBACK;
        if (!isfinite(mean[0]) || !isfinite(mean[1])) return CHUTE_E_CALLBACK;
        k++;
        const double residual = hypot(aim[0] - mean[0], aim[1] - mean[1]);
        /* Converged: within the tolerance. The rigid case also stops after its check run. */
        if (residual <= tolerance_m || (rigid && k >= 2)) {
            conv = residual <= tolerance_m;
            break;
        }
        if (k < max_runs) CH_TRY(chute_carp_next_release(p, mean, aim, p));
    }
    double c[2] = {rel[0], rel[1]};
    /* Not converged: the best estimate is the next step of the iteration. */
    if (!conv) CH_TRY(chute_carp_next_release(c, mean, aim, c));
    carp[0] = c[0], carp[1] = c[1];
    if (runs) *runs = k;
    if (converged) *converged = conv;
    return CHUTE_OK;
}

/* The grid points each side: floor(half / step), 1 .. 1e6. */
static int half_points(double half, double step, size_t *m)
{
    if (!isfinite(half) || !isfinite(step) || !(step > 0)) return CHUTE_E_INVALID_ARG;
    const double mf = floor(half / step);
    if (!(mf >= 1) || mf > 1e6) return CHUTE_E_INVALID_ARG;
    *m = (size_t)mf;
    return CHUTE_OK;
}

int chute_carp_grid_points(double half_length_m, double step_m, size_t *npoints)
{
    size_t m;
    if (!npoints) return CHUTE_E_INVALID_ARG;
    CH_TRY(half_points(half_length_m, step_m, &m));
    *npoints = 2 * m + 1;
    return CHUTE_OK;
}

#define CARP_WINDOW_SIZE_1_3 (offsetof(chute_carp_window, clipped) + sizeof(int))

int chute_carp_window_compute(const chute_zone *zone, size_t n, const double *x, const double *y, const double u[2],
                              double half_length_m, double step_m, double threshold, double confidence,
                              size_t capacity, double *offset_m, chute_zone_p *p, chute_carp_window *out)
{
    if (!zone || !u || !offset_m || !p || !out || out->struct_size < CARP_WINDOW_SIZE_1_3) return CHUTE_E_INVALID_ARG;
    if (!isfinite(u[0]) || !isfinite(u[1]) || !isfinite(threshold)) return CHUTE_E_INVALID_ARG;
    size_t m;
    CH_TRY(half_points(half_length_m, step_m, &m));
    const size_t np = 2 * m + 1;
    if (capacity < np) return CHUTE_E_BUFFER;
    chute_carp_window c;
    memset(&c, 0, sizeof c);
    c.npoints = np;
    /* A symmetric grid with 0 on it: k = -m .. m, s = k step. */
    for (size_t j = 0; j < np; j++) {
        offset_m[j] = ((double)j - (double)m) * step_m;
        /* Eq. 41: the cloud released at centre + s u is the cloud at the centre moved by s u. */
        CH_TRY(chute_zone_probability(zone, 1, 0, n, x, y, offset_m[j] * u[0], offset_m[j] * u[1], confidence,
                                      &p[j]));
    }
    /* The best offset: the highest P; on a plateau of equal values, its middle (the centre
     * itself when it is on the plateau). */
    size_t first = 0;
    for (size_t j = 1; j < np; j++)
        if (p[j].inside > p[first].inside) first = j;
    size_t last = first;
    while (last + 1 < np && p[last + 1].inside == p[first].inside) last++;
    c.best = (first + last) / 2;
    if (first <= m && m <= last) c.best = m;
    /* Eq. 42: the window, grown from the best point while P >= threshold. */
    c.have_window = p[c.best].p >= threshold;
    if (c.have_window) {
        c.lo = c.hi = c.best;
        while (c.lo > 0 && p[c.lo - 1].p >= threshold) c.lo--;
        while (c.hi + 1 < np && p[c.hi + 1].p >= threshold) c.hi++;
        c.clipped = c.lo == 0 || c.hi == np - 1;
    }
    c.struct_size = out->struct_size;
    memcpy(out, &c, out->struct_size < sizeof c ? out->struct_size : sizeof c);
    return CHUTE_OK;
}
