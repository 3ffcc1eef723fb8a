/* P(in zone) with its interval: see zone.h. */
#include "zone.h"
#include <math.h>
#include <stdlib.h>
#include <chute/plan.h>
#include "plan_rules.h"

/* The config's zones as the library's caller-array view (no copy of the vertices). */
#define ZONE_VIEW_STACK 32
typedef struct zone_view {
    chute_zone stack[ZONE_VIEW_STACK];
    chute_zone *z;
} zone_view;

static int view_open(const cli_config *cfg, zone_view *v)
{
    const size_t nz = cfg->plan.nzones;
    v->z = nz <= ZONE_VIEW_STACK ? v->stack : malloc(nz * sizeof *v->z);
    if (!v->z) return -1;
    for (size_t i = 0; i < nz; i++) {
        const cfg_zone *z = &cfg->plan.zones[i];
        v->z[i].n = z->n, v->z[i].x = z->x, v->z[i].y = z->y;
    }
    return 0;
}

static void view_close(zone_view *v)
{
    if (v->z != v->stack) free(v->z);
}

/* P(in zone) (zone = CHUTE_ZONE_ANY: in any) by the library; 0 or -1. */
static int probability(const cli_config *cfg, size_t zone, size_t n, const double *x, const double *y, double dx,
                       double dy, zone_p *out)
{
    zone_view v;
    if (view_open(cfg, &v) != 0) return -1;
    int rc = chute_zone_probability(v.z, cfg->plan.nzones, zone, n, x, y, dx, dy, ZONE_CONFIDENCE, out);
    view_close(&v);
    return rc == CHUTE_OK ? 0 : -1;
}

int zone_probability(const cli_config *cfg, size_t i, size_t n, const double *x, const double *y, double dx,
                     double dy, zone_p *out)
{
    if (probability(cfg, i, n, x, y, dx, dy, out) != 0) {
        fprintf(stderr, "chute: zone %zu: the landing points or vertices are not finite\n", i);
        return -1;
    }
    return 0;
}

int zone_probability_any(const cli_config *cfg, size_t n, const double *x, const double *y, zone_p *out)
{
    return probability(cfg, CHUTE_ZONE_ANY, n, x, y, 0, 0, out);
}

int zone_of_results(const cli_config *cfg, const mc_results *r, size_t i, zone_p *out)
{
    if (r->zone_inside)
        return chute_zone_p_from_count(r->zone_inside[i], r->zone_n, ZONE_CONFIDENCE, out) == CHUTE_OK ? 0 : -1;
    return i == cfg->plan.nzones ? zone_probability_any(cfg, r->nok, r->okx, r->oky, out)
                                 : zone_probability(cfg, i, r->nok, r->okx, r->oky, 0, 0, out);
}

int zone_count_point(const cli_config *cfg, double x, double y, size_t *counts)
{
    zone_view v;
    if (view_open(cfg, &v) != 0) return -1;
    int rc = chute_zone_count_point(v.z, cfg->plan.nzones, x, y, counts);
    view_close(&v);
    return rc == CHUTE_OK ? 0 : -1;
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
            json_uint(w, "inside", q.inside);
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
        json_uint(w, "inside", any.inside);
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
                plan_zone_name(cfg, i, name, sizeof name), 100 * q.p, q.inside, q.n, 100 * q.lo, 100 * q.hi);
    }
    zone_p any;
    if (cfg->plan.nzones > 1 && zone_of_results(cfg, r, cfg->plan.nzones, &any) == 0)
        fprintf(f, "  P(any zone)   %.1f %% (95 %% interval %.1f - %.1f %%)\n", 100 * any.p, 100 * any.lo,
                100 * any.hi);
}
