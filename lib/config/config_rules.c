/*
 * Conversions with side effects and rules between keys, named by the schema's rows: see
 * config_rules.h. Rules read which keys the file gave from the key marks (config_find_mark),
 * so they run after a whole table and do not depend on key order.
 */
#include "config_rules.h"
#include "release_cfg.h"
#include "canopy_cfg.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "config_value.h"
#include "csvtable.h"
#include "geo.h"
#include "plan_rules.h"

static int given(const cfg_walk *w, const char *key) { return config_find_mark(w->cfg, key) != NULL; }

/* ---------------------------------------------------------------- canopy coefficients */

int rule_canopy_variant(cfg_walk *w, const cfg_key *k, const node_t *n, const char *key, void *target)
{
    (void)target;
    int variant = 0;
    if (cv_enum(w, n, key, k->choices, &variant) != 0) return -1;
    if (config_set_variant(w->cfg, variant) != 0)
        return cv_error(w, n, key, "the library has no built-in table for %s", cv_scalar(n));
    return 0;
}

int rule_canopy_coefficients(cfg_walk *w, const cfg_key *k, const node_t *n, const char *key, void *target)
{
    if (cv_convert(w, k, n, key, target) != 0) return -1;
    w->cfg->canopy.coef_source = CFG_COEF_INLINE;
    w->cfg->canopy.variant = 0;
    return 0;
}

int rule_canopy_csv(cfg_walk *w, const cfg_key *k, const node_t *n, const char *key, void *target)
{
    (void)k;
    (void)target;
    cli_config *cfg = w->cfg;
    const char *file = NULL;
    if (cv_string(w, n, key, &file) != 0) return -1;
    char *path = cv_resolve_path(w, file);
    chute_canopy *tmp = NULL;
    char err[512] = "";
    int rc = -1;
    if (!path || chute_canopy_create(&tmp, err, sizeof err) != CHUTE_OK) {
        cv_no_memory(w);
        goto done;
    }
    /* The library's own loader reads the file, so the tool accepts exactly what it does. */
    if (chute_canopy_load_coefficients_csv(tmp, path) != CHUTE_OK) {
        cv_error(w, n, key, "%s", chute_canopy_last_error(tmp));
        goto done;
    }
    size_t rows = 0;
    chute_canopy_get_coefficients(tmp, 0, NULL, NULL, NULL, &rows);
    cfg_table t;
    if (cfg_table_alloc(&t, rows, 2) != 0) {
        cv_no_memory(w);
        goto done;
    }
    chute_canopy_get_coefficients(tmp, rows, t.x, t.col[0], t.col[1], &rows);
    cfg_table_free(&cfg->canopy.coef);
    cfg->canopy.coef = t;
    free(cfg->canopy.coef_csv);
    cfg->canopy.coef_csv = path;
    path = NULL;
    cfg->canopy.coef_source = CFG_COEF_CSV;
    cfg->canopy.variant = 0;
    rc = 0;
done:
    free(path);
    chute_canopy_destroy(tmp);
    return rc;
}

/* ---------------------------------------------------------------- bridles */

static void free_lines(cfg_line *lines, size_t n)
{
    for (size_t i = 0; i < n; i++) cfg_table_free(&lines[i].law);
    free(lines);
}

int rule_bridles(cfg_walk *w, const cfg_key *k, const node_t *n, const char *key, void *target)
{
    (void)target;
    cli_config *cfg = w->cfg;
    if (cv_expect_list(w, n, key, "a list of bridles") != 0) return -1;
    size_t nb = cv_seq_len(n);
    if (nb == 0) return cv_error(w, n, key, "needs at least one bridle");
    cfg_line *lines = calloc(nb, sizeof *lines);
    if (!lines) return cv_no_memory(w);
    /* Fields a bridle leaves out are case P's first bridle's; attach defaults to its index. */
    cfg_line proto = cfg->network.nbridles ? cfg->network.bridles[0] : (cfg_line){0};
    for (size_t i = 0; i < nb; i++) {
        lines[i] = proto;
        memset(&lines[i].law, 0, sizeof lines[i].law);
        lines[i].attach = i;
    }
    char spath[CV_KEY_MAX];
    snprintf(spath, sizeof spath, "%.200s[i]", k->path);
    int rc = 0;
    for (size_t i = 0; i < nb && rc == 0; i++) {
        char ki[CV_KEY_MAX];
        cv_index_key(ki, key, i);
        const node_t *item = cv_item(w, n, i);
        w->item = &lines[i];
        rc = cv_note(w, ki, item) != 0 ? -1 : config_walk_mapping(w, spath, item, ki, NULL);
        w->item = NULL;
    }
    if (rc != 0) {
        free_lines(lines, nb);
        return -1;
    }
    free_lines(cfg->network.bridles, cfg->network.nbridles);
    cfg->network.bridles = lines;
    cfg->network.nbridles = nb;
    return 0;
}

/* ---------------------------------------------------------------- atmosphere */

int rule_atmosphere_table(cfg_walk *w, const cfg_key *k, const node_t *n, const char *key, void *target)
{
    size_t width = 0;
    if (cv_rows(w, n, key, k->len, k->len_max, k->shape, target, &width) != 0) return -1;
    if (width == 3)
        return cv_error(w, n, key, "rows need 2 numbers [altitude_m, density_kg_m3] or 4 "
                                   "[altitude_m, density_kg_m3, pressure_Pa, temperature_K], got 3");
    return 0;
}

int rule_atmosphere_csv(cfg_walk *w, const cfg_key *k, const node_t *n, const char *key, void *target)
{
    (void)k;
    (void)target;
    static const char *const cols[] = {"altitude_m", "density_kg_m3", "pressure_Pa", "temperature_K"};
    cli_config *cfg = w->cfg;
    const char *file = NULL;
    char err[512];
    if (cv_string(w, n, key, &file) != 0) return -1;
    char *path = cv_resolve_path(w, file);
    if (!path) return cv_no_memory(w);
    cfg_table t;
    if (csvtable_read(path, cols, 2, 2, &t, err, sizeof err) != 0) {
        free(path);
        return cv_error(w, n, key, "%s", err);
    }
    if (t.col[1] && !t.col[2]) {
        cfg_table_free(&t);
        free(path);
        return cv_error(w, n, key, "give both pressure_Pa and temperature_K columns, or neither");
    }
    cfg_table_free(&cfg->atmosphere.table);
    cfg->atmosphere.table = t;
    free(cfg->atmosphere.table_csv);
    cfg->atmosphere.table_csv = path;
    return 0;
}

int rule_check_atmosphere(cfg_walk *w, const char *key)
{
    (void)key;
    cli_config *cfg = w->cfg;
    static const char *const constant_keys[] = {"atmosphere.density_kg_m3", "atmosphere.temperature_K",
                                                "atmosphere.pressure_Pa"};
    const char *constant_key = NULL;
    for (int i = 0; i < 3; i++)
        if (given(w, constant_keys[i])) constant_key = constant_keys[i];
    const char *table_key = given(w, "atmosphere.table") ? "atmosphere.table"
                          : given(w, "atmosphere.table_csv") ? "atmosphere.table_csv"
                                                             : NULL;
    /* The model may be left out when the other keys make it plain. */
    int model = cfg->atmosphere.model;
    if (!given(w, "atmosphere.model"))
        model = table_key ? CHUTE_ATMOSPHERE_TABLE : constant_key ? CHUTE_ATMOSPHERE_CONSTANT : CHUTE_ATMOSPHERE_US1976;
    if (model != CHUTE_ATMOSPHERE_CONSTANT && constant_key) {
        config_error(cfg, constant_key, "only allowed with model: constant");
        return -1;
    }
    if (model != CHUTE_ATMOSPHERE_TABLE && table_key) {
        config_error(cfg, table_key, "only allowed with model: table");
        return -1;
    }
    if (model == CHUTE_ATMOSPHERE_TABLE && !table_key) {
        config_error(cfg, "atmosphere.model", "model: table needs atmosphere.table or atmosphere.table_csv");
        return -1;
    }
    cfg->atmosphere.model = model;
    return 0;
}

/* ---------------------------------------------------------------- wind */

/* wind.mean: [e, n, u] constant, a list of rows [altitude_m, east, north(, up)], or {csv: path}. */
int rule_wind_mean(cfg_walk *w, const cfg_key *k, const node_t *n, const char *key, void *target)
{
    (void)k;
    (void)target;
    cli_config *cfg = w->cfg;
    if (cv_untagged(w, n, key) != 0) return -1;
    if (n->type == YAML_MAPPING_NODE) {
        static const char *const cols[] = {"altitude_m", "east_m_s", "north_m_s", "up_m_s"};
        char kc[CV_KEY_MAX];
        cv_join_key(kc, key, "csv");
        const node_t *v = NULL;
        for (yaml_node_pair_t *p = n->data.mapping.pairs.start; p < n->data.mapping.pairs.top; p++) {
            const node_t *kn = cv_child(w, p->key);
            char full[CV_KEY_MAX];
            cv_join_key(full, key, kn->type == YAML_SCALAR_NODE ? cv_scalar(kn) : "?");
            if (cv_untagged(w, kn, full) != 0) return -1;
            if (kn->type != YAML_SCALAR_NODE || strcmp(cv_scalar(kn), "csv") != 0)
                return cv_error(w, kn, full, "unknown key (known keys here: csv)");
            if (v) return cv_error(w, kn, full, "key given twice (first on line %d)", (int)v->start_mark.line + 1);
            v = cv_child(w, p->value);
        }
        if (!v) return cv_error(w, n, key, "expected {csv: path}");
        const char *file;
        char err[512];
        if (cv_note(w, kc, v) != 0 || cv_string(w, v, kc, &file) != 0) return -1;
        char *path = cv_resolve_path(w, file);
        if (!path) return cv_no_memory(w);
        cfg_table t;
        if (csvtable_read(path, cols, 3, 1, &t, err, sizeof err) != 0) {
            free(path);
            return cv_error(w, v, kc, "%s", err);
        }
        cfg_table_free(&cfg->wind.mean_table);
        cfg->wind.mean_table = t;
        free(cfg->wind.mean_csv);
        cfg->wind.mean_csv = path;
        cfg->wind.mean_kind = CFG_MEAN_TABLE;
        return 0;
    }
    if (cv_expect_list(w, n, key, "[east, north, up] or a list of rows [altitude_m, east, north, up]") != 0) return -1;
    if (cv_seq_len(n) > 0 && cv_item(w, n, 0)->type == YAML_SEQUENCE_NODE) {
        if (cv_rows(w, n, key, 3, 4, "[altitude_m, east_m_s, north_m_s] or [altitude_m, east_m_s, north_m_s, up_m_s]",
                    &cfg->wind.mean_table, NULL) != 0)
            return -1;
        cfg->wind.mean_kind = CFG_MEAN_TABLE;
        return 0;
    }
    if (cv_vec(w, n, key, 3, cfg->wind.mean_m_s) != 0) return -1;
    cfg->wind.mean_kind = CFG_MEAN_CONSTANT;
    return 0;
}

/* ---------------------------------------------------------------- uncertain inputs */

int rule_input(cfg_walk *w, const cfg_key *k, const node_t *n, const char *key, void *target)
{
    (void)k;
    (void)target;
    static const char *const known[] = {"distribution", "mean", "sd", "low", "high"};
    const char *dot = strrchr(key, '.');
    int input = -1;
    if (chute_mc_input_find(dot ? dot + 1 : key, &input) != CHUTE_OK || input < 0 ||
        (size_t)input >= w->cfg->ninputs)
        return cv_error(w, n, key, "the library has no such uncertain input");
    if (cv_untagged(w, n, key) != 0) return -1;
    if (n->type != YAML_MAPPING_NODE) return cv_error(w, n, key, "expected a mapping of keys, got %s", cv_kind(n));
    int dist = -1;
    double v[5] = {0, 0, 0, 0, 0};
    const node_t *at[5] = {NULL, NULL, NULL, NULL, NULL};
    const cfg_bounds nonneg = {CFG_GE, 0, 0};
    for (yaml_node_pair_t *p = n->data.mapping.pairs.start; p < n->data.mapping.pairs.top; p++) {
        const node_t *kn = cv_child(w, p->key), *val = cv_child(w, p->value);
        if (kn->type != YAML_SCALAR_NODE) return cv_error(w, kn, key, "keys must be plain words, got %s", cv_kind(kn));
        char full[CV_KEY_MAX];
        cv_join_key(full, key, cv_scalar(kn));
        if (cv_untagged(w, kn, full) != 0) return -1;
        int j = 0;
        while (j < 5 && strcmp(known[j], cv_scalar(kn)) != 0) j++;
        if (j == 5) return cv_error(w, kn, full, "unknown key (known keys here: distribution, mean, sd, low, high)");
        if (at[j]) return cv_error(w, kn, full, "key given twice (first on line %d)", (int)at[j]->start_mark.line + 1);
        at[j] = val;
        if (cv_note(w, full, val) != 0) return -1;
        if (j == 0) {
            static const cfg_choice dists[] = {{"normal", CHUTE_DIST_NORMAL}, {"uniform", CHUTE_DIST_UNIFORM},
                                               {"none", CHUTE_DIST_NONE}, {NULL, 0}};
            if (cv_enum(w, val, full, dists, &dist) != 0) return -1;
        } else if (cv_number(w, val, full, j == 2 ? &nonneg : NULL, &v[j]) != 0) {
            return -1;
        }
    }
    const node_t *normal_node = at[2] ? at[2] : at[1], *uniform_node = at[4] ? at[4] : at[3];
    if (dist < 0) dist = normal_node ? CHUTE_DIST_NORMAL : uniform_node ? CHUTE_DIST_UNIFORM : -1;
    if (dist < 0) return cv_error(w, n, key, "needs distribution: normal (mean, sd) or uniform (low, high)");
    cfg_input *in = &w->cfg->inputs[input];
    if (dist == CHUTE_DIST_NORMAL) {
        if (uniform_node) return cv_error(w, uniform_node, key, "low/high belong to a uniform distribution, not normal");
        if (!at[1] || !at[2]) return cv_error(w, n, key, "a normal distribution needs mean and sd");
        *in = (cfg_input){dist, v[1], v[2]};
    } else if (dist == CHUTE_DIST_UNIFORM) {
        if (normal_node) return cv_error(w, normal_node, key, "mean/sd belong to a normal distribution, not uniform");
        if (!at[3] || !at[4]) return cv_error(w, n, key, "a uniform distribution needs low and high");
        if (!(v[3] <= v[4])) return cv_error(w, at[4], key, "needs low <= high, got low %g, high %g", v[3], v[4]);
        *in = (cfg_input){dist, v[3], v[4]};
    } else {
        *in = (cfg_input){CHUTE_DIST_NONE, 0, 0};
    }
    return 0;
}

/* ---------------------------------------------------------------- payload */

int rule_check_payload(cfg_walk *w, const char *key)
{
    (void)key;
    /* A coefficient table without its own area uses the drag area, in whatever order the keys came. */
    cli_config *cfg = w->cfg;
    if (!given(w, "payload.coefficients.area_m2")) cfg->payload.coef_area_m2 = cfg->payload.area_m2;
    return 0;
}

int rule_check_payload_coefficients(cfg_walk *w, const char *key)
{
    if (given(w, "payload.coefficients.table")) return 0;
    config_error(w->cfg, key, "needs a table: a list of rows [alpha_deg, c_t, c_n]");
    return -1;
}

/* ---------------------------------------------------------------- release and target */

int rule_check_release(cfg_walk *w, const char *key)
{
    (void)key;
    int lat = given(w, "release.latitude_deg"), lon = given(w, "release.longitude_deg");
    if (lat != lon) {
        config_error(w->cfg, lat ? "release.latitude_deg" : "release.longitude_deg",
                     "give both release.latitude_deg and release.longitude_deg, or neither");
        return -1;
    }
    w->cfg->release.has_geo = lat;
    return 0;
}

int rule_check_target(cfg_walk *w, const char *key)
{
    int xy = given(w, "target.x_m") || given(w, "target.y_m");
    int lat = given(w, "target.latitude_deg"), lon = given(w, "target.longitude_deg");
    const char *geo_key = lat ? "target.latitude_deg" : "target.longitude_deg";
    if (xy && (lat || lon)) {
        config_error_at(w->cfg, geo_key, key,
                        "give the target as x_m/y_m or as latitude_deg/longitude_deg, not both");
        return -1;
    }
    if (lat != lon) {
        config_error(w->cfg, geo_key, "give both target.latitude_deg and target.longitude_deg");
        return -1;
    }
    w->cfg->target.from_geo = lat;
    return 0;
}

/*
 * With drop zones the target is a zone's centroid: target.zone's, or zone 0's when the file
 * gives no target at all (the point below the release means nothing to a planner who drew
 * the zone: the CEP and the sensitivity's miss distance are about where the load should land).
 */
static int target_from_zone(cfg_walk *w)
{
    cli_config *cfg = w->cfg;
    const int zone_key = given(w, "target.zone");
    if (!zone_key && given(w, "target")) return 0;
    if (cfg->plan.nzones == 0) {
        if (!zone_key) return 0;
        config_error(cfg, "target.zone", "there are no zones: give zones: (or target.x_m/y_m)");
        return -1;
    }
    if (zone_key && (given(w, "target.x_m") || given(w, "target.y_m") || cfg->target.from_geo)) {
        config_error(cfg, "target.zone", "give the target as a zone, as x_m/y_m or as latitude/longitude, not two");
        return -1;
    }
    if (cfg->target.zone >= cfg->plan.nzones) {
        config_error(cfg, "target.zone", "zone %zu does not exist (zones has %zu: 0 .. %zu)", cfg->target.zone,
                     cfg->plan.nzones, cfg->plan.nzones - 1);
        return -1;
    }
    const cfg_zone *z = &cfg->plan.zones[cfg->target.zone];
    cfg->target.x_m = z->centroid[0];
    cfg->target.y_m = z->centroid[1];
    cfg->target.from_zone = 1;
    return 0;
}

int rule_check_file(cfg_walk *w, const char *key)
{
    (void)key;
    cli_config *cfg = w->cfg;
    /* Feet, heights above the ground, headings and speeds; an override may be half of a pair
     * (heading, speed) whose other half comes next: config_overrides_done checks the pairs. */
    if (release_resolve(cfg, !w->no_lines) != 0 || canopy_resolve(cfg) != 0) return -1;
    /* The release's x, y within the target's bounds (schema.c): at 1e300 m a double has no
     * metres left, and the landings came out identical, with a std of 0.00 m and exit 0. */
    for (int i = 0; i < 2; i++) {
        if (fabs(cfg->release.position_m[i]) <= CFG_MAX_HORIZONTAL_M) continue;
        config_error(cfg, "release.position_m", "%c = %g m is beyond +-%g m (any projected coordinate fits; far beyond, "
                     "a double cannot resolve metres)", "xy"[i], cfg->release.position_m[i], CFG_MAX_HORIZONTAL_M);
        return -1;
    }
    if (cfg->target.from_geo && !cfg->release.has_geo) {
        config_error(cfg, "target.latitude_deg",
                     "a target given as latitude/longitude needs release.latitude_deg and release.longitude_deg");
        return -1;
    }
    if (cfg->target.from_geo) {
        geo_origin g;
        geo_origin_init(&g, cfg->release.latitude_deg, cfg->release.longitude_deg, cfg->release.position_m[0],
                        cfg->release.position_m[1], cfg->release.ground_altitude_m);
        geo_from_latlon(&g, cfg->target.latitude_deg, cfg->target.longitude_deg, &cfg->target.x_m, &cfg->target.y_m);
    } else if (!given(w, "target")) {
        /* The default target is the ground point below the release. */
        cfg->target.x_m = cfg->release.position_m[0];
        cfg->target.y_m = cfg->release.position_m[1];
    }
    /* A target farther than a descent can drift is a typing error (19,859 km away ran and
     * printed a CEP of 16,933 km): refused, with the swapped order when that is near. */
    const double range = cfg->release.max_range_m;
    if (cfg->target.from_geo) {
        const double la = cfg->target.latitude_deg, lo = cfg->target.longitude_deg;
        double d = geo_distance_m(cfg->release.latitude_deg, cfg->release.longitude_deg, la, lo);
        if (!(d <= range)) {
            double ds = fabs(lo) < 89.0 && fabs(la) <= 180.0
                            ? geo_distance_m(cfg->release.latitude_deg, cfg->release.longitude_deg, lo, la)
                            : INFINITY;
            char hint[160] = "";
            if (ds <= range)
                snprintf(hint, sizeof hint, "; swapped, (%.6g, %.6g) would be %.1f km away: latitude and longitude "
                         "exchanged?", lo, la, ds / 1000.0);
            config_error(cfg, given(w, "target.latitude_deg") ? "target.latitude_deg" : "target.longitude_deg",
                         "the target (%.6g, %.6g) is %.1f km from the release (%.6g, %.6g), beyond release.max_range_m "
                         "(%g km)%s; raise release.max_range_m if it is meant",
                         la, lo, d / 1000.0, cfg->release.latitude_deg, cfg->release.longitude_deg, range / 1000.0, hint);
            return -1;
        }
    } else if (given(w, "target")) {
        double d = hypot(cfg->target.x_m - cfg->release.position_m[0], cfg->target.y_m - cfg->release.position_m[1]);
        if (!(d <= range)) {
            config_error(cfg, given(w, "target.x_m") ? "target.x_m" : "target.y_m",
                         "the target (%.6g, %.6g) m is %.1f km from the release (%.6g, %.6g) m, beyond "
                         "release.max_range_m (%g km); raise release.max_range_m if it is meant",
                         cfg->target.x_m, cfg->target.y_m, d / 1000.0, cfg->release.position_m[0],
                         cfg->release.position_m[1], range / 1000.0);
            return -1;
        }
    }
    if (!(cfg->release.position_m[2] > cfg->release.ground_altitude_m)) {
        /* Blame the key the file gave: a ground raised above case P's release is the ground's fault. */
        const char *alt = given(w, "release.altitude_m")      ? "release.altitude_m"
                        : given(w, "release.altitude_ft")   ? "release.altitude_ft"
                        : given(w, "release.position_m")    ? "release.position_m"
                                                            : NULL;
        const char *k = alt ? alt : given(w, "release.ground_altitude_m") ? "release.ground_altitude_m"
                                                                           : "release.altitude_m";
        config_error(cfg, k, "the release altitude (%g m) must be above release.ground_altitude_m (%g m)",
                     cfg->release.position_m[2], cfg->release.ground_altitude_m);
        return -1;
    }
    if (plan_resolve(cfg) != 0) return -1; /* the zones in x/y, now that the release's position is known */
    return target_from_zone(w);
}
