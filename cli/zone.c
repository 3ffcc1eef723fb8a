/* P(in zone) with its interval: see zone.h. */
#include "zone.h"
#include <math.h>
#include <stdlib.h>
#include <chute/stats.h>
#include "plan_rules.h"

static int fill(size_t k, size_t n, zone_p *out)
{
    out->k = k, out->n = n;
    out->p = n ? (double)k / (double)n : NAN;
    out->lo = out->hi = NAN;
    if (n == 0) return 0;
    return chute_stats_proportion_interval(k, n, ZONE_CONFIDENCE, &out->lo, &out->hi) == CHUTE_OK ? 0 : -1;
}

int zone_probability(const cli_config *cfg, size_t i, size_t n, const double *x, const double *y, double dx,
                     double dy, zone_p *out)
{
    const cfg_zone *z = &cfg->plan.zones[i];
    size_t k = 0;
    if (n > 0 && chute_stats_count_in_polygon(n, x, y, z->n, z->x, z->y, dx, dy, &k) != CHUTE_OK) {
        fprintf(stderr, "chute: zone %zu: the landing points or vertices are not finite\n", i);
        return -1;
    }
    return fill(k, n, out);
}

int zone_probability_any(const cli_config *cfg, size_t n, const double *x, const double *y, zone_p *out)
{
    size_t k = 0;
    for (size_t s = 0; s < n; s++) {
        for (size_t i = 0; i < cfg->plan.nzones; i++) {
            const cfg_zone *z = &cfg->plan.zones[i];
            size_t c = 0;
            if (chute_stats_count_in_polygon(1, &x[s], &y[s], z->n, z->x, z->y, 0, 0, &c) != CHUTE_OK) return -1;
            if (c) {
                k++;
                break;
            }
        }
    }
    return fill(k, n, out);
}

int zone_of_results(const cli_config *cfg, const mc_results *r, size_t i, zone_p *out)
{
    if (r->zone_inside) return fill(r->zone_inside[i], r->zone_n, out);
    return i == cfg->plan.nzones ? zone_probability_any(cfg, r->nok, r->okx, r->oky, out)
                                 : zone_probability(cfg, i, r->nok, r->okx, r->oky, 0, 0, out);
}

int zone_count_point(const cli_config *cfg, double x, double y, size_t *counts)
{
    int any = 0;
    for (size_t i = 0; i < cfg->plan.nzones; i++) {
        const cfg_zone *z = &cfg->plan.zones[i];
        size_t c = 0;
        if (chute_stats_count_in_polygon(1, &x, &y, z->n, z->x, z->y, 0, 0, &c) != CHUTE_OK) return -1;
        counts[i] += c;
        any |= c != 0;
    }
    counts[cfg->plan.nzones] += (size_t)any;
    return 0;
}

void zone_json(json_w *w, const mc_results *r, const cli_config *cfg)
{
    if (cfg->plan.nzones == 0) return;
    json_array(w, "zones");
    for (size_t i = 0; i < cfg->plan.nzones; i++) {
        const cfg_zone *z = &cfg->plan.zones[i];
        char name[96];
        json_object(w, NULL);
        json_string(w, "name", plan_zone_name(cfg, i, name, sizeof name));
        json_array(w, "vertices_m");
        for (size_t j = 0; j < z->n; j++) {
            const double v[2] = {z->x[j], z->y[j]};
            json_numbers(w, NULL, 2, v);
        }
        json_end(w);
        json_number(w, "area_m2", z->area_m2);
        json_numbers(w, "centroid_m", 2, z->centroid);
        zone_p q;
        if (r->have_stats && zone_of_results(cfg, r, i, &q) == 0) {
            json_uint(w, "inside", q.k);
            json_uint(w, "n", q.n);
            json_number(w, "p", q.p);
            json_number(w, "lo", q.lo);
            json_number(w, "hi", q.hi);
        } else {
            json_null(w, "p");
        }
        json_number(w, "confidence", ZONE_CONFIDENCE);
        json_string(w, "interval", "Wilson score");
        json_end(w);
    }
    json_end(w);
    zone_p any;
    if (cfg->plan.nzones > 1 && r->have_stats && zone_of_results(cfg, r, cfg->plan.nzones, &any) == 0) {
        json_object(w, "in_any_zone");
        json_uint(w, "inside", any.k);
        json_uint(w, "n", any.n);
        json_number(w, "p", any.p);
        json_number(w, "lo", any.lo);
        json_number(w, "hi", any.hi);
        json_end(w);
    }
}

void zone_text(FILE *f, const mc_results *r, const cli_config *cfg)
{
    if (cfg->plan.nzones == 0 || !r->have_stats) return;
    for (size_t i = 0; i < cfg->plan.nzones; i++) {
        zone_p q;
        char name[96];
        if (zone_of_results(cfg, r, i, &q) != 0) continue;
        fprintf(f, "  P(in zone)    %s: %.1f %% (%zu of %zu; 95 %% Wilson interval %.1f - %.1f %%)\n",
                plan_zone_name(cfg, i, name, sizeof name), 100 * q.p, q.k, q.n, 100 * q.lo, 100 * q.hi);
    }
    zone_p any;
    if (cfg->plan.nzones > 1 && zone_of_results(cfg, r, cfg->plan.nzones, &any) == 0)
        fprintf(f, "  P(any zone)   %.1f %% (95 %% interval %.1f - %.1f %%)\n", 100 * any.p, 100 * any.lo,
                100 * any.hi);
}
