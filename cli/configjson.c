/* Resolved configuration as JSON: see configjson.h. Keys mirror the YAML schema. */
#include <math.h>
#include "configjson.h"
#include <math.h>
#include "deploy_rules.h"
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
    return m == CHUTE_ATMOSPHERE_CONSTANT ? "constant"
           : m == CHUTE_ATMOSPHERE_TABLE  ? "table"
           : m == CHUTE_ATMOSPHERE_PROFILE ? "profile"
                                           : "us1976";
}

/* The key a profile source was given under (profile.csv, ensemble[i].wyoming, ...). */
static const char *source_key(int kind)
{
    switch (kind) {
    case CFG_SRC_CSV: return "csv";
    case CFG_SRC_WYOMING: return "wyoming";
    case CFG_SRC_IGRA2: return "igra2";
    case CFG_SRC_GRIB: return "grib";
    case CFG_SRC_ROWS: return "rows";
    default: return NULL;
    }
}

/* One source's own keys: its file under its kind's key, and the IGRA 2 date. */
static void source_keys(json_w *w, const cfg_source *src)
{
    const char *k = source_key(src->kind);
    if (k && src->kind != CFG_SRC_ROWS) json_string(w, k, src->path);
    if (src->kind == CFG_SRC_IGRA2) {
        if (src->date[0] > 0.0) json_numbers(w, "date", 4, src->date);
        else json_null(w, "date"); /* the file's first sounding */
    }
}

/* profile: (when given) and ensemble: (when it has members), as the file gave them resolved. */
static void weather_write_json(json_w *w, const cli_config *cfg)
{
    const cfg_weather *we = &cfg->weather;
    if (we->profile.kind != CFG_SRC_NONE) {
        json_object(w, "profile");
        source_keys(w, &we->profile);
        if (we->profile.kind == CFG_SRC_ROWS) {
            rows(w, "rows", &we->rows);
            json_string(w, "row_columns", we->row_columns == CFG_ROWS_U_V ? "u_v" : "direction_speed");
        }
        json_object(w, "units");
        for (int q = 0; q < CFG_NQUANTITIES; q++)
            if (we->units[q][0]) json_string(w, weather_quantities[q], we->units[q]);
        json_end(w);
        json_number(w, "ground_altitude_m", we->ground_altitude_m); /* null: the release's */
        if (we->profile.kind == CFG_SRC_GRIB) {
            json_number(w, "latitude_deg", we->latitude_deg);
            json_number(w, "longitude_deg", we->longitude_deg);
            json_string(w, "grib_next", we->grib_next);
            json_number(w, "time_fraction", we->time_fraction);
            json_bool(w, "grib_3d", we->grib_3d);
        }
        json_bool(w, "wind", !we->no_wind);
        if (we->plausibility != CHUTE_PLAUSIBILITY_EARTH) json_string(w, "plausibility", "off");
        json_end(w);
    }
    if (we->nmembers) {
        json_array(w, "ensemble");
        for (size_t i = 0; i < we->nmembers; i++) {
            json_object(w, NULL);
            source_keys(w, &we->members[i]);
            json_number(w, "weight", we->members[i].weight);
            json_end(w);
        }
        json_end(w);
    }
}

/* deployment: (when given): each stage with the trigger it was given, inflation, reefing. */
static void deploy_write_json(json_w *w, const cli_config *cfg)
{
    if (!deploy_given(cfg)) return;
    const cfg_deploy *d = &cfg->deploy;
    json_object(w, "deployment");
    for (int s = 0; s < CFG_NSTAGES; s++) {
        int t = deploy_trigger_of(cfg, s);
        char key[64];
        snprintf(key, sizeof key, "deployment.%s", deploy_stage_keys[s]);
        if (t < 0 && !(s == CFG_STAGE_DROGUE && config_find_mark(cfg, key))) continue;
        json_object(w, deploy_stage_keys[s]);
        if (s == CFG_STAGE_DROGUE) {
            json_number(w, "cd_area_m2", d->drogue_cd_area_m2);
            json_number(w, "fill_time_s", d->drogue_fill_time_s);
            json_numbers(w, "attach_m", 3, d->drogue_attach_m);
        }
        if (t >= 0) json_number(w, chute_trigger_kind_name(t), d->trigger[s][t]);
        json_end(w);
    }
    json_object(w, "inflation");
    if (config_find_mark(cfg, "deployment.inflation.fill_time_s")) json_number(w, "fill_time_s", d->fill_time_s);
    else if (config_find_mark(cfg, "deployment.inflation.fill_distance")) json_number(w, "fill_distance", d->fill_distance);
    else json_null(w, "fill_time_s"); /* opens at once */
    json_number(w, "exponent", d->exponent);
    json_end(w);
    if (d->reef_fraction.n) {
        json_object(w, "reefing");
        json_numbers(w, "fractions", d->reef_fraction.n, d->reef_fraction.v);
        json_numbers(w, "fill_times_s", d->reef_fill_time_s.n, d->reef_fill_time_s.v);
        json_numbers(w, "disreef_after_s", d->reef_after_s.n, d->reef_after_s.v);
        json_end(w);
    }
    json_end(w);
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
    if (!isnan(cfg->canopy.drag_area_m2)) {
        /* the shorthand as given; diameter_m, mass_kg, inertia and geometry above are what it gave */
        json_number(w, "drag_area_m2", cfg->canopy.drag_area_m2);
        json_bool(w, "diameter_derived", cfg->canopy.diameter_derived);
        json_number(w, "coefficient_scale", cfg->canopy.coef_scale);
    }
    if (!isnan(cfg->canopy.c_d)) json_number(w, "c_d", cfg->canopy.c_d);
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
    if (cfg->atmosphere.model == CHUTE_ATMOSPHERE_US1976)
        json_number(w, "temperature_offset_K", cfg->weather.temperature_offset_K);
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
    json_bool(w, "extend_to_release", cfg->weather.extend_gusts);
    json_end(w);
    json_number(w, "direction_offset_deg", cfg->weather.direction_offset_deg);
    json_number(w, "speed_factor", cfg->weather.speed_factor);
    json_object(w, "perturbation");
    json_number(w, "sd_m_s", cfg->weather.pert_sd_m_s);
    json_number(w, "correlation_length_m", cfg->weather.pert_correlation_m);
    json_number(w, "spacing_m", cfg->weather.pert_spacing_m);
    json_end(w);
    if (cfg->weather.turb_model != CHUTE_TURBULENCE_NONE) { /* only when on: older dumps stay as they were */
        static const char *const models[3] = {"none", "dryden", "von_karman"};
        static const char *const sev[4] = {"none", "light", "moderate", "severe"};
        const cfg_weather *t = &cfg->weather;
        json_object(w, "turbulence");
        json_string(w, "model", models[t->turb_model]);
        if (t->turb_severity > 0 && t->turb_severity < 4) json_string(w, "severity", sev[t->turb_severity]);
        if (!isnan(t->turb_w20_m_s)) json_number(w, "w20_m_s", t->turb_w20_m_s);
        if (!isnan(t->turb_exceedance)) json_number(w, "exceedance", t->turb_exceedance);
        if (!isnan(t->turb_sigma_h)) json_number(w, "sigma_horizontal_m_s", t->turb_sigma_h);
        if (!isnan(t->turb_sigma_v)) json_number(w, "sigma_vertical_m_s", t->turb_sigma_v);
        if (!isnan(t->turb_len_h)) json_number(w, "length_horizontal_m", t->turb_len_h);
        if (!isnan(t->turb_len_v)) json_number(w, "length_vertical_m", t->turb_len_v);
        json_number(w, "factor", t->turb_factor);
        json_number(w, "spacing_m", t->turb_spacing_m);
        json_end(w);
    }
    json_end(w);
    weather_write_json(w, cfg);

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
    if (!isnan(cfg->release.heading_deg)) {
        /* As given; velocity_m_s above is what they became (air-relative for an airspeed). */
        json_number(w, "heading_deg", cfg->release.heading_deg);
        json_string(w, "heading_reference", cfg->release.heading_magnetic ? "magnetic" : "true");
        if (cfg->release.heading_magnetic) json_number(w, "magnetic_declination_deg", cfg->release.declination_deg);
        json_bool(w, "velocity_is_airspeed", cfg->release.airspeed);
    }
    json_end(w);

    json_object(w, "target");
    json_number(w, "x_m", cfg->target.x_m);
    json_number(w, "y_m", cfg->target.y_m);
    if (cfg->target.from_geo) {
        json_number(w, "latitude_deg", cfg->target.latitude_deg);
        json_number(w, "longitude_deg", cfg->target.longitude_deg);
    }
    if (cfg->target.from_zone) json_uint(w, "zone_centroid", (unsigned long long)cfg->target.zone);
    json_end(w);

    deploy_write_json(w, cfg);

    json_string(w, "model", chute_model_name(cfg->model));
    if (cfg->integrator != CHUTE_INTEGRATOR_RK4) /* only when chosen: older dumps stay as they were */
        json_string(w, "integrator", chute_integrator_name(cfg->integrator));
    json_number(w, "gravity_m_s2", cfg->gravity_m_s2);
    /* as the file gave it: the step a run took is in summary.json's "run" */
    if (cfg->deploy.step_auto) json_string(w, "step_s", "auto");
    else json_number(w, "step_s", cfg->step_s);
    json_int(w, "step_retries", cfg->deploy.retries);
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
