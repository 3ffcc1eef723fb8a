/* Resolved configuration as JSON: see configjson.h. Keys mirror the YAML schema. */
#include "configjson.h"
#include "plan_rules.h"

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

static void line(json_w *w, const char *key, const cfg_line *l, int bridle)
{
    json_object(w, key);
    if (bridle) json_uint(w, "attach", l->attach);
    json_number(w, "length_m", l->length_m);
    json_number(w, "stiffness_N_m", l->stiffness_N_m);
    json_number(w, "damping_N_s_m", l->damping_N_s_m);
    if (l->law.n) rows(w, "law", &l->law);
    json_end(w);
}

static const char *atmosphere_name(int m)
{
    return m == CHUTE_ATMOSPHERE_CONSTANT ? "constant" : m == CHUTE_ATMOSPHERE_TABLE ? "table" : "us1976";
}

void config_write_json(json_w *w, const char *key, const cli_config *cfg)
{
    json_object(w, key);
    json_string(w, "file", cfg->path);

    json_object(w, "canopy");
    if (cfg->canopy.coef_source == CFG_COEF_VARIANT) json_string(w, "variant", config_variant_name(cfg->canopy.variant));
    else json_null(w, "variant");
    json_string(w, "coefficients_csv", cfg->canopy.coef_csv);
    json_number(w, "mass_kg", cfg->canopy.mass_kg);
    json_numbers(w, "inertia_kg_m2", 9, cfg->canopy.inertia);
    json_number(w, "diameter_m", cfg->canopy.diameter_m);
    json_number(w, "cp_offset_m", cfg->canopy.cp_offset_m);
    json_numbers(w, "riser_attach_m", 3, cfg->canopy.riser_attach_m);
    json_object(w, "added_mass");
    json_number(w, "lateral", cfg->canopy.added_lateral);
    json_number(w, "axial", cfg->canopy.added_axial);
    json_end(w);
    json_numbers(w, "tilt_deg", 2, cfg->canopy.tilt_deg);
    rows(w, "coefficients", &cfg->canopy.coef);
    json_end(w);

    json_object(w, "payload");
    json_number(w, "mass_kg", cfg->payload.mass_kg);
    json_numbers(w, "inertia_kg_m2", 9, cfg->payload.inertia);
    if (cfg->payload.coef.n) {
        json_object(w, "coefficients");
        json_number(w, "area_m2", cfg->payload.coef_area_m2);
        rows(w, "table", &cfg->payload.coef);
        json_end(w);
    } else {
        json_object(w, "drag");
        json_number(w, "c_d", cfg->payload.c_d);
        json_number(w, "area_m2", cfg->payload.area_m2);
        json_end(w);
    }
    json_array(w, "attach_points_m");
    for (size_t i = 0; i < cfg->payload.attach.n; i++) json_numbers(w, NULL, 3, cfg->payload.attach.p[i]);
    json_end(w);
    json_end(w);

    json_object(w, "network");
    json_array(w, "bridles");
    for (size_t i = 0; i < cfg->network.nbridles; i++) line(w, NULL, &cfg->network.bridles[i], 1);
    json_end(w);
    line(w, "riser", &cfg->network.riser, 0);
    json_number(w, "confluence_mass_kg", cfg->network.confluence_mass_kg);
    json_object(w, "solver");
    json_number(w, "force_tol_N", cfg->network.force_tol_N);
    json_int(w, "max_iterations", cfg->network.max_iterations);
    json_end(w);
    json_number(w, "max_stretch", cfg->network.max_stretch);
    json_end(w);

    json_object(w, "atmosphere");
    json_string(w, "model", atmosphere_name(cfg->atmosphere.model));
    if (cfg->atmosphere.model == CHUTE_ATMOSPHERE_CONSTANT) {
        json_number(w, "density_kg_m3", cfg->atmosphere.density_kg_m3);
        json_number(w, "temperature_K", cfg->atmosphere.temperature_K);
        json_number(w, "pressure_Pa", cfg->atmosphere.pressure_Pa);
    } else if (cfg->atmosphere.model == CHUTE_ATMOSPHERE_TABLE) {
        json_string(w, "table_csv", cfg->atmosphere.table_csv);
        rows(w, "table", &cfg->atmosphere.table);
    }
    json_end(w);

    json_object(w, "wind");
    if (cfg->wind.mean_kind == CFG_MEAN_TABLE) {
        json_string(w, "mean_csv", cfg->wind.mean_csv);
        rows(w, "mean", &cfg->wind.mean_table);
    } else {
        json_numbers(w, "mean", 3, cfg->wind.mean_m_s);
    }
    json_number(w, "mean_scale", cfg->wind.mean_scale);
    json_object(w, "gust");
    json_string(w, "mode", config_gust_name(cfg->wind.gust_mode));
    json_number(w, "psi_m_s", cfg->wind.psi_m_s);
    json_number(w, "zone_thickness_m", cfg->wind.zone_thickness_m);
    json_number(w, "z_top_m", cfg->wind.z_top_m);
    json_number(w, "azimuth_deg", cfg->wind.azimuth_deg);
    json_end(w);
    json_end(w);

    json_object(w, "uncertain");
    for (size_t i = 0; i < cfg->ninputs; i++) {
        const cfg_input *in = &cfg->inputs[i];
        if (in->distribution == CHUTE_DIST_NONE) continue;
        json_object(w, chute_mc_input_name((int)i));
        json_string(w, "distribution", config_distribution_name(in->distribution));
        json_number(w, in->distribution == CHUTE_DIST_NORMAL ? "mean" : "low", in->a);
        json_number(w, in->distribution == CHUTE_DIST_NORMAL ? "sd" : "high", in->b);
        json_end(w);
    }
    json_end(w);

    json_object(w, "release");
    json_numbers(w, "position_m", 3, cfg->release.position_m);
    json_numbers(w, "velocity_m_s", 3, cfg->release.velocity_m_s);
    json_number(w, "ground_altitude_m", cfg->release.ground_altitude_m);
    if (cfg->release.has_geo) {
        json_number(w, "latitude_deg", cfg->release.latitude_deg);
        json_number(w, "longitude_deg", cfg->release.longitude_deg);
    }
    json_end(w);

    json_object(w, "target");
    json_number(w, "x_m", cfg->target.x_m);
    json_number(w, "y_m", cfg->target.y_m);
    if (cfg->target.from_geo) {
        json_number(w, "latitude_deg", cfg->target.latitude_deg);
        json_number(w, "longitude_deg", cfg->target.longitude_deg);
    }
    json_end(w);

    json_number(w, "gravity_m_s2", cfg->gravity_m_s2);
    json_number(w, "step_s", cfg->step_s);
    json_number(w, "time_limit_s", cfg->time_limit_s);
    json_uint(w, "max_steps", (unsigned long long)cfg->max_steps);
    json_uint(w, "samples", cfg->samples);
    json_uint(w, "seed", (unsigned long long)cfg->seed);
    json_int(w, "threads", cfg->threads);

    json_object(w, "outputs");
    json_bool(w, "plots", cfg->outputs.plots);
    json_number(w, "record_interval_s", cfg->outputs.record_interval_s);
    json_uint(w, "convergence_points", cfg->outputs.convergence_points);
    json_numbers(w, "radii_m", cfg->outputs.radii_m.n, cfg->outputs.radii_m.v);
    json_end(w);
    plan_write_json(w, cfg); /* zones and carp, when the config has them (plan_cfg.c) */
    json_end(w);
}

/* The zones and carp sections of the resolved config (their reader is plan_cfg.c, in the config
 * library, which writes no JSON). */
void plan_write_json(json_w *w, const cli_config *cfg)
{
    const cfg_plan *p = &cfg->plan;
    if (p->nzones) {
        json_array(w, "zones");
        for (size_t i = 0; i < p->nzones; i++) {
            const cfg_zone *z = &p->zones[i];
            char name[96];
            json_object(w, NULL);
            json_string(w, "name", plan_zone_name(cfg, i, name, sizeof name));
            json_string(w, "given_as", z->points_deg.n ? "points_deg" : "points_m");
            json_array(w, "points_m");
            for (size_t j = 0; j < z->n; j++) {
                const double v[2] = {z->x[j], z->y[j]};
                json_numbers(w, NULL, 2, v);
            }
            json_end(w);
            json_end(w);
        }
        json_end(w);
    }
    if (config_find_mark(cfg, "carp")) {
        json_object(w, "carp");
        json_number(w, "heading_deg", p->carp.heading_deg);          /* null: the release velocity's */
        json_number(w, "ground_speed_m_s", p->carp.ground_speed_m_s);
        json_number(w, "threshold", p->carp.threshold);
        json_string(w, "aim", p->carp.aim == CARP_AIM_MAX_P ? "max_p" : "mean");
        json_string(w, "aim_point", p->carp.aim_point < 0 ? NULL : p->carp.aim_point == CARP_POINT_ZONE ? "zone" : "target");
        json_uint(w, "zone", p->carp.zone);
        json_number(w, "half_length_m", p->carp.half_length_m);
        json_number(w, "step_m", p->carp.step_m);
        json_int(w, "max_iterations", p->carp.max_iterations);
        json_number(w, "tolerance_m", p->carp.tolerance_m);
        json_end(w);
    }
}
