/*
 * Drop zones and P(in zone) with its Wilson interval (include/chute/plan.h): the points
 * inside a zone by the even-odd rule of chute_stats_count_in_polygon, the interval by
 * chute_stats_proportion_interval (docs/model.md, Eq. 40). Failed samples are not in n.
 */
#include <math.h>
#include "internal.h"
#include "mc_internal.h"
#include <chute/plan.h>

int chute_zone_p_from_count(size_t inside, size_t n, double confidence, chute_zone_p *out)
{
    if (!out || inside > n || !(confidence > 0.0) || !(confidence < 1.0)) return CHUTE_E_INVALID_ARG;
    chute_zone_p q = {inside, n, n ? (double)inside / (double)n : NAN, NAN, NAN};
    if (n > 0) CH_TRY(chute_stats_proportion_interval(inside, n, confidence, &q.lo, &q.hi));
    *out = q;
    return CHUTE_OK;
}

static int zone_ok(const chute_zone *z) { return z && z->n >= 3 && z->x && z->y; }

/* Inside any zone: the first zone that holds the point decides (counted once). */
static int in_any(const chute_zone *zones, size_t nzones, double x, double y, double dx, double dy, int *inside)
{
    *inside = 0;
    for (size_t i = 0; i < nzones; i++) {
        size_t c = 0;
        CH_TRY(chute_stats_count_in_polygon(1, &x, &y, zones[i].n, zones[i].x, zones[i].y, dx, dy, &c));
        if (c) {
            *inside = 1;
            break;
        }
    }
    return CHUTE_OK;
}

int chute_zone_probability(const chute_zone *zones, size_t nzones, size_t zone, size_t n, const double *x,
                           const double *y, double dx, double dy, double confidence, chute_zone_p *out)
{
    if (!zones || !out || nzones == 0 || (zone != CHUTE_ZONE_ANY && zone >= nzones)) return CHUTE_E_INVALID_ARG;
    if (!(confidence > 0.0) || !(confidence < 1.0) || (n > 0 && (!x || !y))) return CHUTE_E_INVALID_ARG;
    size_t k = 0;
    if (zone != CHUTE_ZONE_ANY) {
        if (!zone_ok(&zones[zone])) return CHUTE_E_INVALID_ARG;
        if (n > 0) CH_TRY(chute_stats_count_in_polygon(n, x, y, zones[zone].n, zones[zone].x, zones[zone].y, dx, dy, &k));
    } else {
        for (size_t i = 0; i < nzones; i++)
            if (!zone_ok(&zones[i])) return CHUTE_E_INVALID_ARG;
        for (size_t s = 0; s < n; s++) {
            int in;
            CH_TRY(in_any(zones, nzones, x[s], y[s], dx, dy, &in));
            k += (size_t)in;
        }
    }
    return chute_zone_p_from_count(k, n, confidence, out);
}

int chute_zone_count_point(const chute_zone *zones, size_t nzones, double x, double y, size_t *counts)
{
    if (!zones || !counts || nzones == 0) return CHUTE_E_INVALID_ARG;
    int any = 0;
    for (size_t i = 0; i < nzones; i++) {
        if (!zone_ok(&zones[i])) return CHUTE_E_INVALID_ARG;
        size_t c = 0;
        CH_TRY(chute_stats_count_in_polygon(1, &x, &y, zones[i].n, zones[i].x, zones[i].y, 0, 0, &c));
        counts[i] += c;
        any |= c != 0;
    }
    counts[nzones] += (size_t)any;
    return CHUTE_OK;
}

int chute_mc_zone_probability(const chute_mc *mc, const chute_zone *zones, size_t nzones, size_t zone,
                              double confidence, chute_zone_p *out)
{
    if (!mc || !zones || !out || nzones == 0 || (zone != CHUTE_ZONE_ANY && zone >= nzones)) return CHUTE_E_INVALID_ARG;
    if (!(confidence > 0.0) || !(confidence < 1.0)) return CHUTE_E_INVALID_ARG;
    const mc_binding *bx = &mc->col[CHUTE_MC_LAND_X], *by = &mc->col[CHUTE_MC_LAND_Y];
    const size_t n = mc->samples;
    if (!bx->buf || !by->buf || !mc->status_buf || bx->cap < n || by->cap < n || mc->status_cap < n)
        return CHUTE_E_STATE;
    size_t k = 0, m = 0;
    for (size_t i = 0; i < n; i++) {
        if (mc->status_buf[i * mc->status_stride] != CHUTE_SAMPLE_OK) continue;
        const double x = bx->buf[i * bx->stride], y = by->buf[i * by->stride];
        size_t c = 0;
        if (zone == CHUTE_ZONE_ANY) {
            int in;
            CH_TRY(in_any(zones, nzones, x, y, 0, 0, &in));
            c = (size_t)in;
        } else {
            if (!zone_ok(&zones[zone])) return CHUTE_E_INVALID_ARG;
            CH_TRY(chute_stats_count_in_polygon(1, &x, &y, zones[zone].n, zones[zone].x, zones[zone].y, 0, 0, &c));
        }
        k += c;
        m++;
    }
    return chute_zone_p_from_count(k, m, confidence, out);
}
