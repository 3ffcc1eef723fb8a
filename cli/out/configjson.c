/*
 * Resolved configuration as JSON: see configjson.h. The keys are the schema's (schema.c),
 * walked in its order: each row's value is found where the row says (schema_target) and
 * written by its type under its name; the row's cfg_dump says when it is left out and names
 * the few keys written their own way (special(), below). A new key is in the dump with no
 * line here.
 */
#include "configjson.h"
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "deploy_rules.h"
#include "plan_rules.h"
#include "schema.h"

const char *config_distribution_name(int d)
{
    return d == CHUTE_DIST_NORMAL ? "normal" : d == CHUTE_DIST_UNIFORM ? "uniform" : "none";
}

/* A table as a list of rows [x, col0, col1, ...] (only the columns present). */
static void rows(json_w *w, const char *key, const cfg_table *t)
{
    json_array(w, key);
    for (size_t i = 0; i < t->n; i++) {
        json_array_compact(w, NULL);
        json_number(w, NULL, t->x[i]);
        for (int c = 0; c < 4 && t->col[c]; c++) json_number(w, NULL, t->col[c][i]);
        json_end(w);
    }
    json_end(w);
}

static const char *last_part(const char *path)
{
    const char *dot = strrchr(path, '.');
    return dot ? dot + 1 : path;
}

static const char *choice_name(const cfg_key *k, int v)
{
    for (const cfg_choice *c = k->choices; c->name; c++)
        if (c->value == v) return c->name;
    return NULL;
}

/* The stage (deploy_stage_keys) a deployment table is; -1 for another key. */
static int stage_of(const char *name)
{
    for (int s = 0; s < CFG_NSTAGES; s++)
        if (strcmp(name, deploy_stage_keys[s]) == 0) return s;
    return -1;
}

/* The value at t holds something (CFG_DUMP_IF_SET). */
static int is_set(const cli_config *cfg, const cfg_key *k, const void *t)
{
    switch (k->type) {
    case CFG_NUMBER: return !isnan(*(const double *)t);
    case CFG_INT:
    case CFG_BOOL:
    case CFG_ENUM: return *(const int *)t != 0;
    case CFG_SIZE: return *(const size_t *)t != 0;
    case CFG_U64: return *(const uint64_t *)t != 0;
    case CFG_STRING:
    case CFG_PATH: return *(char *const *)t != NULL;
    case CFG_ROWS: return ((const cfg_table *)t)->n != 0;
    case CFG_NUMBERS: return ((const cfg_numbers *)t)->n != 0;
    case CFG_LIST: return *(const size_t *)((const char *)cfg + k->count_offset) != 0;
    default: return 1;
    }
}

/* Whether row k (its value at t, NULL for a table) is in the dump at all. */
static int shown(const cli_config *cfg, const cfg_key *k, const void *t)
{
    const cfg_weather *we = &cfg->weather;
    switch (k->dump) {
    case CFG_DUMP_NONE: return 0;
    case CFG_DUMP_IF_SET: return is_set(cfg, k, t);
    case CFG_DUMP_IF_GIVEN: return config_find_mark(cfg, k->path) != NULL;
    case CFG_DUMP_IF_PAYLOAD_DRAG: return cfg->payload.coef.n == 0;
    case CFG_DUMP_IF_PAYLOAD_TABLE: return cfg->payload.coef.n != 0;
    case CFG_DUMP_IF_CONSTANT: return cfg->atmosphere.model == CHUTE_ATMOSPHERE_CONSTANT;
    case CFG_DUMP_IF_TABLE: return cfg->atmosphere.model == CHUTE_ATMOSPHERE_TABLE;
    case CFG_DUMP_IF_US1976: return cfg->atmosphere.model == CHUTE_ATMOSPHERE_US1976;
    case CFG_DUMP_IF_TURBULENCE: return we->turb_model != CHUTE_TURBULENCE_NONE;
    case CFG_DUMP_IF_PROFILE: return we->profile.kind != CFG_SRC_NONE;
    case CFG_DUMP_IF_ROWS: return we->profile.kind == CFG_SRC_ROWS;
    case CFG_DUMP_IF_GRIB: return we->profile.kind == CFG_SRC_GRIB;
    case CFG_DUMP_IF_RELEASE_GEO: return cfg->release.has_geo;
    case CFG_DUMP_IF_TARGET_GEO: return cfg->target.from_geo;
    case CFG_DUMP_IF_STAGE: {
        int s = stage_of(last_part(k->path));
        return deploy_trigger_of(cfg, s) >= 0 || (s == CFG_STAGE_DROGUE && config_find_mark(cfg, k->path));
    }
    case CFG_DUMP_IF_REEFING: return cfg->deploy.reef_fraction.n != 0;
    default: return 1;
    }
}

/* The keys written their own way; 0, or 1 for a row written by its type. */
static int special(json_w *w, const cli_config *cfg, const cfg_key *k, const char *name, const void *t)
{
    switch (k->dump) {
    case CFG_DUMP_VARIANT:
        json_string(w, name, cfg->canopy.coef_source == CFG_COEF_VARIANT ? choice_name(k, *(const int *)t) : NULL);
        return 0;
    case CFG_DUMP_DRAG_AREA:
        if (isnan(cfg->canopy.drag_area_m2)) return 0;
        /* the shorthand as given; diameter_m, mass_kg, inertia and geometry are what it gave */
        json_number(w, name, cfg->canopy.drag_area_m2);
        json_bool(w, "diameter_derived", cfg->canopy.diameter_derived);
        json_number(w, "coefficient_scale", cfg->canopy.coef_scale);
        return 0;
    case CFG_DUMP_SOURCE: { /* the row points at the source's kind */
        const cfg_source *src = (const cfg_source *)((const char *)t - offsetof(cfg_source, kind));
        const char *key = weather_source_name(src->kind); /* rows: no row of this kind */
        if (key && strcmp(key, name) == 0) json_string(w, name, src->path);
        return 0;
    }
    case CFG_DUMP_SOURCE_DATE: {
        const cfg_source *src = (const cfg_source *)((const char *)t - offsetof(cfg_source, date));
        if (src->kind != CFG_SRC_IGRA2) return 0;
        if (src->date[0] > 0.0) json_numbers(w, name, 4, src->date);
        else json_null(w, name); /* the file's first sounding */
        return 0;
    }
    case CFG_DUMP_UNIT:
        if (((const char *)t)[0]) json_string(w, name, t);
        return 0;
    case CFG_DUMP_PROFILE_WIND: json_bool(w, name, !cfg->weather.no_wind); return 0;
    case CFG_DUMP_HEADING:
        if (isnan(cfg->release.heading_deg)) return 0;
        /* As given; velocity_m_s is what they became (air-relative for an airspeed). */
        json_number(w, name, cfg->release.heading_deg);
        json_string(w, "heading_reference", cfg->release.heading_magnetic ? "magnetic" : "true");
        if (cfg->release.heading_magnetic) json_number(w, "magnetic_declination_deg", cfg->release.declination_deg);
        json_bool(w, "velocity_is_airspeed", cfg->release.airspeed);
        return 0;
    case CFG_DUMP_TARGET_ZONE:
        if (cfg->target.from_zone) json_uint(w, "zone_centroid", (unsigned long long)cfg->target.zone);
        return 0;
    case CFG_DUMP_ZONE_NAME: {
        const cfg_zone *z = (const cfg_zone *)((const char *)t - offsetof(cfg_zone, name));
        char buf[96];
        json_string(w, name, plan_zone_name(cfg, (size_t)(z - cfg->plan.zones), buf, sizeof buf));
        return 0;
    }
    case CFG_DUMP_ZONE_POINTS: {
        const cfg_zone *z = (const cfg_zone *)((const char *)t - offsetof(cfg_zone, points_m));
        json_string(w, "given_as", z->points_deg.n ? "points_deg" : "points_m");
        json_array(w, name);
        for (size_t j = 0; j < z->n; j++) {
            const double v[2] = {z->x[j], z->y[j]};
            json_numbers(w, NULL, 2, v);
        }
        json_end(w);
        return 0;
    }
    case CFG_DUMP_FILL:
        if (config_find_mark(cfg, k->path)) json_number(w, name, *(const double *)t);
        else if (!config_find_mark(cfg, "deployment.inflation.fill_distance")) json_null(w, name); /* opens at once */
        return 0;
    case CFG_DUMP_STEP:
        /* as the file gave it: the step a run took is in summary.json's "run" */
        if (cfg->deploy.step_auto) json_string(w, name, "auto");
        else json_number(w, name, *(const double *)t);
        return 0;
    default: return 1;
    }
}

static void children(json_w *w, const cli_config *cfg, const char *parent, const void *item);

/* One row's value at t, by its type. */
static void value(json_w *w, const cli_config *cfg, const cfg_key *k, const char *name, const void *t)
{
    switch (k->type) {
    case CFG_TABLE:
        json_object(w, name);
        children(w, cfg, k->path, NULL);
        json_end(w);
        break;
    case CFG_LIST: {
        char items[256];
        snprintf(items, sizeof items, "%s[i]", k->path);
        size_t n = *(const size_t *)((const char *)cfg + k->count_offset);
        const char *base = *(const char *const *)t;
        json_array(w, name);
        for (size_t i = 0; i < n; i++) {
            json_object(w, NULL);
            children(w, cfg, items, base + i * k->item_size);
            json_end(w);
        }
        json_end(w);
        break;
    }
    case CFG_NUMBER: json_number(w, name, *(const double *)t); break;
    case CFG_INT: json_int(w, name, *(const int *)t); break;
    case CFG_SIZE: json_uint(w, name, *(const size_t *)t); break;
    case CFG_U64: json_uint(w, name, (unsigned long long)*(const uint64_t *)t); break;
    case CFG_BOOL: json_bool(w, name, *(const int *)t); break;
    case CFG_STRING:
    case CFG_PATH: json_string(w, name, *(char *const *)t); break;
    case CFG_ENUM: json_string(w, name, choice_name(k, *(const int *)t)); break;
    case CFG_VEC: json_numbers(w, name, k->len, t); break;
    case CFG_INERTIA: json_numbers(w, name, 9, t); break;
    case CFG_ROWS: rows(w, name, t); break;
    case CFG_POINTS: {
        const cfg_points *p = t;
        json_array(w, name);
        for (size_t i = 0; i < p->n; i++) json_numbers(w, NULL, 3, p->p[i]);
        json_end(w);
        break;
    }
    case CFG_NUMBERS: json_numbers(w, name, ((const cfg_numbers *)t)->n, ((const cfg_numbers *)t)->v); break;
    case CFG_DIST: { /* one of the inputs; the row points at their array */
        int i;
        if (chute_mc_input_find(name, &i) != CHUTE_OK || i < 0 || (size_t)i >= cfg->ninputs) break;
        const cfg_input *in = *(const cfg_input *const *)t + i;
        if (in->distribution == CHUTE_DIST_NONE) break;
        int normal = in->distribution == CHUTE_DIST_NORMAL;
        json_object(w, name);
        json_string(w, "distribution", config_distribution_name(in->distribution));
        json_number(w, normal ? "mean" : "low", in->a);
        json_number(w, normal ? "sd" : "high", in->b);
        json_end(w);
        break;
    }
    case CFG_WIND_MEAN: /* its one key, wind.mean: the wind's mean, however given */
        if (cfg->wind.mean_kind == CFG_MEAN_TABLE) {
            json_string(w, "mean_csv", cfg->wind.mean_csv);
            rows(w, name, &cfg->wind.mean_table);
        } else {
            json_numbers(w, name, 3, cfg->wind.mean_m_s);
        }
        break;
    }
}

typedef struct walk {
    json_w *w;
    const cli_config *cfg;
    const void *item;
} walk;

static void child(void *user, const cfg_key *k, const char *name)
{
    const walk *s = user;
    const void *t = schema_target(k, (cli_config *)s->cfg, (void *)s->item);
    if (!shown(s->cfg, k, t)) return;
    if (special(s->w, s->cfg, k, name, t)) value(s->w, s->cfg, k, name, t);
}

/* The keys under table (or list item) parent, in schema order. */
static void children(json_w *w, const cli_config *cfg, const char *parent, const void *item)
{
    walk s = {w, cfg, item};
    schema_each_child(parent, child, &s);
}

void config_write_json(json_w *w, const char *key, const cli_config *cfg)
{
    json_object(w, key);
    json_string(w, "file", cfg->path);
    children(w, cfg, "", NULL);
    json_end(w);
}
