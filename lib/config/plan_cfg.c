/* The planning keys: drop zones and the release-point solver (plan_cfg.h, plan_rules.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <chute/stats.h>
#include "config.h"
#include "config_value.h"
#include "geo.h"
#include "plan_rules.h"

typedef yaml_node_t node_t;

void plan_cfg_default(cfg_plan *p)
{
    memset(p, 0, sizeof *p); /* the carp keys' defaults are the schema's (INIT) */
}

static void zone_free(cfg_zone *z)
{
    free(z->name);
    cfg_table_free(&z->points_m);
    cfg_table_free(&z->points_deg);
    free(z->x);
    free(z->y);
    memset(z, 0, sizeof *z);
}

void plan_cfg_free(cfg_plan *p)
{
    for (size_t i = 0; i < p->nzones; i++) zone_free(&p->zones[i]);
    free(p->zones);
    p->zones = NULL;
    p->nzones = 0;
}

int rule_zones(cfg_walk *w, const cfg_key *k, const node_t *n, const char *key, void *target)
{
    (void)target;
    cli_config *cfg = w->cfg;
    if (cv_expect_list(w, n, key, "a list of zones {name, points_m | points_deg}") != 0) return -1;
    size_t nz = cv_seq_len(n);
    if (nz == 0) return cv_error(w, n, key, "needs at least one zone");
    cfg_zone *z = calloc(nz, sizeof *z);
    if (!z) return cv_no_memory(w);
    char spath[CV_KEY_MAX];
    snprintf(spath, sizeof spath, "%.200s[i]", k->path);
    int rc = 0;
    for (size_t i = 0; i < nz && rc == 0; i++) {
        char ki[CV_KEY_MAX];
        cv_index_key(ki, key, i);
        const node_t *item = cv_item(w, n, i);
        w->item = &z[i];
        rc = cv_note(w, ki, item) != 0 ? -1 : config_walk_mapping(w, spath, item, ki, NULL);
        w->item = NULL;
        if (rc == 0 && z[i].points_m.n == 0 && z[i].points_deg.n == 0)
            rc = cv_error(w, item, ki, "needs points_m (rows [x_m, y_m]) or points_deg (rows [latitude_deg, longitude_deg])");
    }
    if (rc != 0) {
        for (size_t i = 0; i < nz; i++) zone_free(&z[i]);
        free(z);
        return -1;
    }
    plan_cfg_free(&cfg->plan);
    cfg->plan.zones = z;
    cfg->plan.nzones = nz;
    return 0;
}

/* The zone index is checked in plan_resolve: the zones may come after the carp table. */
int rule_check_carp(cfg_walk *w, const char *key)
{
    (void)w;
    (void)key;
    return 0;
}

const char *plan_zone_name(const cli_config *cfg, size_t i, char *buf, size_t size)
{
    if (i < cfg->plan.nzones && cfg->plan.zones[i].name && cfg->plan.zones[i].name[0])
        snprintf(buf, size, "%s", cfg->plan.zones[i].name);
    else
        snprintf(buf, size, "zone %zu", i);
    return buf;
}

/*
 * Every vertex within release.max_range_m of the release (a zone written [lon, lat] landed
 * 3,405 km away and gave P(in zone) 0 % without a word); the farthest named, and the
 * swapped order suggested when it would put every vertex within range.
 */
static int zone_in_range(const cli_config *cfg, const char *key, const cfg_table *t, int deg)
{
    const double range = cfg->release.max_range_m, la0 = cfg->release.latitude_deg, lo0 = cfg->release.longitude_deg;
    double far = -1.0, far_swapped = 0.0;
    size_t at = 0;
    for (size_t j = 0; j < t->n; j++) {
        double a = t->x[j], b = t->col[0][j], d, ds = INFINITY;
        if (deg) {
            d = geo_distance_m(la0, lo0, a, b);
            if (fabs(b) < 89.0 && fabs(a) <= 180.0) ds = geo_distance_m(la0, lo0, b, a);
        } else {
            d = hypot(a - cfg->release.position_m[0], b - cfg->release.position_m[1]);
        }
        if (d > far) far = d, at = j;
        if (!(ds <= far_swapped)) far_swapped = ds;
    }
    if (far <= range) return 0;
    const double a = t->x[at], b = t->col[0][at];
    char hint[200] = "";
    if (deg && far_swapped <= range)
        snprintf(hint, sizeof hint, "; with each pair swapped the zone would be within %.1f km: write [latitude, "
                 "longitude], not [longitude, latitude]", far_swapped / 1000.0);
    if (deg)
        config_error(cfg, key, "vertex %zu (%.6g, %.6g) is %.1f km from the release (%.6g, %.6g), beyond "
                     "release.max_range_m (%g km)%s; raise release.max_range_m if it is meant",
                     at, a, b, far / 1000.0, la0, lo0, range / 1000.0, hint);
    else
        config_error(cfg, key, "vertex %zu (%.6g, %.6g) m is %.1f km from the release (%.6g, %.6g) m, beyond "
                     "release.max_range_m (%g km); raise release.max_range_m if it is meant",
                     at, a, b, far / 1000.0, cfg->release.position_m[0], cfg->release.position_m[1], range / 1000.0);
    return -1;
}

/* Two edges (a, b) and (c, d) cross at a point inside both (not at a shared end). */
static int edges_cross(const double *x, const double *y, size_t a, size_t b, size_t c, size_t d)
{
    double d1 = (x[b] - x[a]) * (y[c] - y[a]) - (y[b] - y[a]) * (x[c] - x[a]);
    double d2 = (x[b] - x[a]) * (y[d] - y[a]) - (y[b] - y[a]) * (x[d] - x[a]);
    double d3 = (x[d] - x[c]) * (y[a] - y[c]) - (y[d] - y[c]) * (x[a] - x[c]);
    double d4 = (x[d] - x[c]) * (y[b] - y[c]) - (y[d] - y[c]) * (x[b] - x[c]);
    return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

/* The first pair of edges of the ring that cross (edge j runs from vertex j to j + 1); 0 if none. */
static int ring_crossing(size_t n, const double *x, const double *y, size_t *e1, size_t *e2)
{
    for (size_t i = 0; i < n; i++)
        for (size_t j = i + 2; j < n; j++) {
            if (i == 0 && j == n - 1) continue; /* neighbours through vertex 0 */
            if (edges_cross(x, y, i, i + 1, j, (j + 1) % n)) {
                *e1 = i, *e2 = j;
                return 1;
            }
        }
    return 0;
}

/* One zone in x/y: degrees through the release's geographic origin; a repeated closing vertex dropped. */
static int resolve_zone(cli_config *cfg, size_t i)
{
    cfg_zone *z = &cfg->plan.zones[i];
    int deg = z->points_deg.n > 0;
    const cfg_table *t = deg ? &z->points_deg : &z->points_m;
    char key[64];
    snprintf(key, sizeof key, "zones[%zu].%s", i, deg ? "points_deg" : "points_m");
    if (deg && !cfg->release.has_geo) {
        config_error(cfg, key, "a zone in latitude/longitude needs release.latitude_deg and release.longitude_deg");
        return -1;
    }
    geo_origin g;
    if (deg)
        geo_origin_init(&g, cfg->release.latitude_deg, cfg->release.longitude_deg, cfg->release.position_m[0],
                        cfg->release.position_m[1], cfg->release.ground_altitude_m);
    size_t n = t->n;
    free(z->x);
    free(z->y);
    z->x = malloc((n ? n : 1) * sizeof *z->x);
    z->y = malloc((n ? n : 1) * sizeof *z->y);
    if (!z->x || !z->y) {
        fprintf(stderr, "chute: out of memory\n");
        return -1;
    }
    for (size_t j = 0; j < n; j++) {
        double a = t->x[j], b = t->col[0][j];
        if (deg) {
            if (!(a > -89 && a < 89) || !(b >= -180 && b <= 180)) {
                config_error(cfg, key, "vertex %zu: latitude %g, longitude %g deg is outside (-89, 89) x [-180, 180]",
                             j, a, b);
                return -1;
            }
            geo_from_latlon(&g, a, b, &z->x[j], &z->y[j]);
        } else {
            if (!(fabs(a) <= CFG_MAX_HORIZONTAL_M && fabs(b) <= CFG_MAX_HORIZONTAL_M)) {
                config_error(cfg, key, "vertex %zu: (%g, %g) m is beyond +-%g m", j, a, b, CFG_MAX_HORIZONTAL_M);
                return -1;
            }
            z->x[j] = a, z->y[j] = b;
        }
    }
    if (zone_in_range(cfg, key, t, deg) != 0) return -1;
    if (n >= 2 && z->x[n - 1] == z->x[0] && z->y[n - 1] == z->y[0]) n--; /* a closed ring as GeoJSON writes it */
    if (n < 3) {
        config_error(cfg, key, "a zone needs at least 3 distinct vertices, got %zu", n);
        return -1;
    }
    double area = 0;
    if (chute_stats_polygon_area(n, z->x, z->y, &area, NULL) != CHUTE_OK) {
        config_error(cfg, key, "the vertices are not finite numbers");
        return -1;
    }
    /* Degenerate: no area against the size of the outline (collinear or repeated vertices). */
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (size_t j = 0; j < n; j++) {
        x0 = fmin(x0, z->x[j]), x1 = fmax(x1, z->x[j]);
        y0 = fmin(y0, z->y[j]), y1 = fmax(y1, z->y[j]);
    }
    double span2 = (x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0);
    if (!(fabs(area) > 1e-9 * span2) || !(fabs(area) > 1e-6)) {
        /* A bow-tie's two halves cancel: say what is wrong with it (the search is quadratic
         * in the vertices: only for a zone refused anyway, and of a size a person writes). */
        size_t e1, e2;
        if (n <= 10000 && ring_crossing(n, z->x, z->y, &e1, &e2))
            config_error(cfg, key, "the zone is self-intersecting: edge %zu (vertex %zu to %zu) crosses edge %zu "
                         "(vertex %zu to %zu), and its signed area is %g m^2; list the vertices in order around it",
                         e1, e1, e1 + 1, e2, e2, (e2 + 1) % n, area);
        else
            config_error(cfg, key, "the zone has no area (%g m^2): its vertices are collinear or repeated", fabs(area));
        return -1;
    }
    z->n = n;
    z->ccw = area > 0;
    z->area_m2 = fabs(area);
    chute_stats_polygon_area(n, z->x, z->y, NULL, z->centroid);
    return 0;
}

int plan_resolve(cli_config *cfg)
{
    for (size_t i = 0; i < cfg->plan.nzones; i++)
        if (resolve_zone(cfg, i) != 0) return -1;
    if (config_find_mark(cfg, "carp.zone") && cfg->plan.carp.zone >= cfg->plan.nzones) {
        config_error(cfg, "carp.zone", "zone %zu does not exist (the config has %zu zone%s, numbered from 0)",
                     cfg->plan.carp.zone, cfg->plan.nzones, cfg->plan.nzones == 1 ? "" : "s");
        return -1;
    }
    return 0;
}
