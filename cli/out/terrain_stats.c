/* Terrain statistics of a Monte Carlo run: see terrain_stats.h. */
#include "terrain_stats.h"
#include <math.h>
#include <stdlib.h>
#include <chute/stats.h>
#include "plan_rules.h"

terrain_acc *terrain_acc_new(const cli_config *cfg)
{
    terrain_acc *a = calloc(1 + cfg->plan.nzones, sizeof *a);
    for (size_t i = 0; a && i <= cfg->plan.nzones; i++) a[i].min = HUGE_VAL, a[i].max = -HUGE_VAL;
    return a;
}

static void add1(terrain_acc *a, double z, double slope)
{
    a->n++;
    double d = z - a->mean;
    a->mean += d / (double)a->n;
    a->m2 += d * (z - a->mean);
    if (z < a->min) a->min = z;
    if (z > a->max) a->max = z;
    a->slope_sum += slope;
    if (slope > a->slope_max) a->slope_max = slope;
}

int terrain_acc_add(const cli_config *cfg, terrain_acc *accs, double x, double y, double z, double slope)
{
    if (!(isfinite(z) && isfinite(slope))) return 0; /* no ground read: not a landing on the terrain */
    add1(&accs[0], z, slope);
    for (size_t i = 0; i < cfg->plan.nzones; i++) {
        const cfg_zone *zn = &cfg->plan.zones[i];
        size_t c = 0;
        if (chute_stats_count_in_polygon(1, &x, &y, zn->n, zn->x, zn->y, 0, 0, &c) != CHUTE_OK) return -1;
        if (c) add1(&accs[1 + i], z, slope);
    }
    return 0;
}

/* The accumulators of r: a streamed run's (borrowed), else made here from its arrays. */
static terrain_acc *of_results(const mc_results *r, const cli_config *cfg, int *owned)
{
    *owned = 0;
    if (r->terrain_acc) return (terrain_acc *)r->terrain_acc;
    terrain_acc *a = terrain_acc_new(cfg);
    if (!a) return NULL;
    *owned = 1;
    for (size_t i = 0; i < r->n; i++)
        if (r->status[i] == CHUTE_SAMPLE_OK && isfinite(r->x[i]) && isfinite(r->y[i]) &&
            terrain_acc_add(cfg, a, r->x[i], r->y[i], r->land_z[i], r->land_slope[i]) != 0) {
            free(a);
            *owned = 0;
            return NULL;
        }
    return a;
}

static void acc_json(json_w *w, const terrain_acc *a)
{
    json_uint(w, "n", a->n);
    json_object(w, "land_z_m");
    if (a->n) {
        json_number(w, "mean", a->mean);
        if (a->n >= 2) json_number(w, "std", sqrt(a->m2 / (double)(a->n - 1)));
        else json_null(w, "std");
        json_number(w, "min", a->min);
        json_number(w, "max", a->max);
    }
    json_end(w);
    json_object(w, "land_slope_deg");
    if (a->n) {
        json_number(w, "mean", a->slope_sum / (double)a->n);
        json_number(w, "max", a->slope_max);
    }
    json_end(w);
}

void terrain_stats_json(json_w *w, const mc_results *r, const cli_config *cfg)
{
    if (!r->terrain_columns) return;
    int owned;
    terrain_acc *a = of_results(r, cfg, &owned);
    if (!a) {
        json_null(w, "terrain");
        return;
    }
    json_object(w, "terrain");
    json_string(w, "of", "the landed samples (status ok): ground height and slope at the landing point");
    acc_json(w, &a[0]);
    if (cfg->plan.nzones) {
        json_array(w, "zones");
        for (size_t i = 0; i < cfg->plan.nzones; i++) {
            char name[96];
            json_object(w, NULL);
            json_string(w, "name", plan_zone_name(cfg, i, name, sizeof name));
            acc_json(w, &a[1 + i]);
            json_end(w);
        }
        json_end(w);
    }
    json_end(w);
    if (owned) free(a);
}

void terrain_stats_text(FILE *f, const mc_results *r, const cli_config *cfg)
{
    if (!r->terrain_columns) return;
    int owned;
    terrain_acc *a = of_results(r, cfg, &owned);
    if (!a) return;
    if (a[0].n >= 2)
        fprintf(f, "  ground        land_z mean %.1f m (std %.1f, %.1f .. %.1f m), slope mean %.2f deg, max %.2f deg\n",
                a[0].mean, sqrt(a[0].m2 / (double)(a[0].n - 1)), a[0].min, a[0].max, a[0].slope_sum / (double)a[0].n,
                a[0].slope_max);
    if (owned) free(a);
}
