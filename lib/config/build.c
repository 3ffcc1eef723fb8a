/* Config to library handles: see build.h. */
#include "build.h"
#include "release_cfg.h"
#include "canopy_cfg.h"
#include "weather_build.h"
#include "deploy_rules.h"
#include "weather_grib.h"
#include "terrain_cfg.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "numlocale.h" /* numbers in the C locale whatever the caller's */

#define DEG (3.14159265358979323846 / 180.0)

/* Reports a failed setter: the library's own message, under the key that fed it. */
#define CHECK(call, key, errfn, handle)                                  \
    do {                                                                 \
        if ((call) != CHUTE_OK) {                                        \
            config_error(cfg, (key), "%s", errfn(handle));               \
            return -1;                                                   \
        }                                                                \
    } while (0)

/* A new component handle; NULL after printing why (only memory can run out here). */
static int created(const cli_config *cfg, int rc, const char *what, const char *err)
{
    if (rc == CHUTE_OK) return 1;
    config_msg(cfg, "chute: cannot create the %s: %s\n", what, err[0] ? err : chute_status_message(rc));
    return 0;
}

static chute_canopy *build_canopy(const cli_config *cfg)
{
    chute_canopy *c = NULL;
    char err[256] = "";
    if (!created(cfg, chute_canopy_create(&c, err, sizeof err), "canopy", err)) return NULL;
    int ok = chute_canopy_set_mass(c, cfg->canopy.mass_kg) == CHUTE_OK;
    const char *key = "canopy.mass_kg";
    if (ok) key = "canopy.inertia_kg_m2", ok = chute_canopy_set_inertia(c, cfg->canopy.inertia) == CHUTE_OK;
    if (ok) key = "canopy.diameter_m", ok = chute_canopy_set_diameter(c, cfg->canopy.diameter_m) == CHUTE_OK;
    if (ok) key = "canopy.cp_offset_m", ok = chute_canopy_set_cp_offset(c, cfg->canopy.cp_offset_m) == CHUTE_OK;
    if (ok) key = "canopy.riser_attach_m", ok = chute_canopy_set_riser_attach(c, cfg->canopy.riser_attach_m) == CHUTE_OK;
    if (ok) {
        key = "canopy.added_mass";
        ok = chute_canopy_set_added_mass_factors(c, cfg->canopy.added_lateral, cfg->canopy.added_axial) == CHUTE_OK;
    }
    if (ok) {
        key = cfg->canopy.coef_source == CFG_COEF_INLINE       ? "canopy.coefficients"
            : cfg->canopy.coef_source == CFG_COEF_CSV        ? "canopy.coefficients_csv"
            : cfg->canopy.coef_source == CFG_COEF_PURE_DRAG  ? "canopy.c_d"
            : !isnan(cfg->canopy.drag_area_m2)              ? "canopy.drag_area_m2"
                                                             : "canopy.variant";
        const cfg_table *t = &cfg->canopy.coef;
        double *ct = NULL, *cn = NULL;
        int own = canopy_coefficients(cfg, &ct, &cn); /* scaled to the drag area, if one is given */
        ok = own >= 0 && chute_canopy_set_coefficients(c, t->n, t->x, ct, cn) == CHUTE_OK;
        if (own > 0) free(ct);
    }
    if (!ok) {
        config_error(cfg, key, "%s", chute_canopy_last_error(c));
        chute_canopy_destroy(c);
        return NULL;
    }
    return c;
}

static chute_payload *build_payload(const cli_config *cfg)
{
    chute_payload *p = NULL;
    char err[256] = "";
    if (!created(cfg, chute_payload_create(&p, err, sizeof err), "payload", err)) return NULL;
    const char *key = "payload.mass_kg";
    int ok = chute_payload_set_mass(p, cfg->payload.mass_kg) == CHUTE_OK;
    if (ok) key = "payload.inertia_kg_m2", ok = chute_payload_set_inertia(p, cfg->payload.inertia) == CHUTE_OK;
    if (ok && cfg->payload.coef.n > 0) {
        const cfg_table *t = &cfg->payload.coef;
        key = "payload.coefficients";
        ok = chute_payload_set_coefficients(p, cfg->payload.coef_area_m2, t->n, t->x, t->col[0], t->col[1]) == CHUTE_OK;
    } else if (ok) {
        key = "payload.drag";
        ok = chute_payload_set_drag(p, cfg->payload.c_d, cfg->payload.area_m2) == CHUTE_OK;
    }
    chute_payload_clear_attach_points(p);
    for (size_t i = 0; ok && i < cfg->payload.attach.n; i++) {
        key = "payload.attach_points_m";
        ok = chute_payload_add_attach_point(p, cfg->payload.attach.p[i], NULL) == CHUTE_OK;
    }
    if (!ok) {
        config_error(cfg, key, "%s", chute_payload_last_error(p));
        chute_payload_destroy(p);
        return NULL;
    }
    return p;
}

static chute_network *build_network(const cli_config *cfg)
{
    chute_network *n = NULL;
    char err[256] = "";
    if (!created(cfg, chute_network_create(&n, err, sizeof err), "network", err)) return NULL;
    char key[128] = "network";
    int ok = 1;
    for (size_t i = 0; ok && i < cfg->network.nbridles; i++) {
        const cfg_line *b = &cfg->network.bridles[i];
        snprintf(key, sizeof key, "network.bridles[%zu]", i);
        ok = chute_network_add_bridle(n, b->attach, b->length_m, b->stiffness_N_m, b->damping_N_s_m, NULL) == CHUTE_OK;
    }
    if (ok) {
        const cfg_line *r = &cfg->network.riser;
        snprintf(key, sizeof key, "network.riser");
        ok = chute_network_set_riser(n, r->length_m, r->stiffness_N_m, r->damping_N_s_m) == CHUTE_OK;
    }
    /* Line laws: bridles are lines 0 .. n-1, the riser is line n. */
    for (size_t i = 0; ok && i <= cfg->network.nbridles; i++) {
        const cfg_line *l = i < cfg->network.nbridles ? &cfg->network.bridles[i] : &cfg->network.riser;
        if (l->law.n == 0) continue;
        if (i < cfg->network.nbridles) snprintf(key, sizeof key, "network.bridles[%zu].law", i);
        else snprintf(key, sizeof key, "network.riser.law");
        ok = chute_network_set_line_law(n, i, l->law.n, l->law.x, l->law.col[0]) == CHUTE_OK;
    }
    if (ok) {
        snprintf(key, sizeof key, "network.confluence_mass_kg");
        ok = chute_network_set_confluence_mass(n, cfg->network.confluence_mass_kg) == CHUTE_OK;
    }
    if (!ok) {
        config_error(cfg, key, "%s", chute_network_last_error(n));
        chute_network_destroy(n);
        return NULL;
    }
    return n;
}

static chute_atmosphere *build_atmosphere(const cli_config *cfg)
{
    chute_atmosphere *a = NULL;
    char err[256] = "";
    if (!created(cfg, chute_atmosphere_create(&a, err, sizeof err), "atmosphere", err)) return NULL;
    int rc = CHUTE_OK;
    const char *key = "atmosphere.model";
    if (cfg->atmosphere.model == CHUTE_ATMOSPHERE_CONSTANT) {
        key = "atmosphere.density_kg_m3";
        rc = chute_atmosphere_set_constant(a, cfg->atmosphere.density_kg_m3, cfg->atmosphere.temperature_K,
                                           cfg->atmosphere.pressure_Pa);
    } else if (cfg->atmosphere.model == CHUTE_ATMOSPHERE_TABLE) {
        const cfg_table *t = &cfg->atmosphere.table;
        key = cfg->atmosphere.table_csv ? "atmosphere.table_csv" : "atmosphere.table";
        rc = chute_atmosphere_set_table(a, t->n, t->x, t->col[0], t->col[1], t->col[2]);
    }
    if (rc != CHUTE_OK && cfg->atmosphere.model == CHUTE_ATMOSPHERE_CONSTANT) {
        /* The parameter the library names (--set atmosphere.pressure_Pa=1e308 was blamed on
         * atmosphere.density_kg_m3, at the file's name). */
        const char *m = chute_atmosphere_last_error(a);
        if (strstr(m, "pressure")) key = "atmosphere.pressure_Pa";
        else if (strstr(m, "temperature")) key = "atmosphere.temperature_K";
    }
    if (rc != CHUTE_OK) {
        config_error(cfg, key, "%s", chute_atmosphere_last_error(a));
        chute_atmosphere_destroy(a);
        return NULL;
    }
    return a;
}

/* The wind sampler; with gusts = 0 the gust mode is none (the base simulation's mean wind). */
static chute_wind *build_wind(const cli_config *cfg, int gusts)
{
    chute_wind *w = NULL;
    char err[256] = "";
    if (!created(cfg, chute_wind_create(&w, err, sizeof err), "wind", err)) return NULL;
    const char *key = "wind.mean";
    int ok;
    if (cfg->wind.mean_kind == CFG_MEAN_TABLE) {
        const cfg_table *t = &cfg->wind.mean_table;
        if (cfg->wind.mean_csv) key = "wind.mean.csv";
        ok = chute_wind_set_mean_table(w, t->n, t->x, t->col[0], t->col[1], t->col[2]) == CHUTE_OK;
    } else {
        ok = chute_wind_set_mean_constant(w, cfg->wind.mean_m_s) == CHUTE_OK;
    }
    if (ok) key = "wind.mean_scale", ok = chute_wind_set_mean_scale(w, cfg->wind.mean_scale) == CHUTE_OK;
    if (ok) {
        key = "wind.gust";
        /* Gusts off (mode none, or psi_m_s 0: every gust is 0): no gust key may be needed, so
         * zones under a raised ground (case P's z_top_m below a site at 1401 m) are no error.
         * The library still wants zones: one zone above the ground, which no gust ever uses. */
        int off = cfg->wind.gust_mode == CHUTE_GUST_NONE || cfg->wind.psi_m_s == 0.0;
        double z_top = cfg->wind.z_top_m;
        if (off && !(z_top > cfg->release.ground_altitude_m))
            z_top = cfg->release.ground_altitude_m + cfg->wind.zone_thickness_m;
        if (!(z_top > cfg->release.ground_altitude_m)) {
            /* Blame the key the file gave: a raised ground under case P's gust zones is the ground's fault. */
            if (config_find_mark(cfg, "release.ground_altitude_m") && !config_find_mark(cfg, "wind.gust.z_top_m"))
                config_error(cfg, "release.ground_altitude_m",
                             "must be below the top of the gust zones, wind.gust.z_top_m (%g m, not given: case P's), "
                             "got %g (give wind.gust.z_top_m above the ground)",
                             cfg->wind.z_top_m, cfg->release.ground_altitude_m);
            else
                config_error(cfg, "wind.gust.z_top_m", "must be above release.ground_altitude_m (%g m), got %g",
                             cfg->release.ground_altitude_m, cfg->wind.z_top_m);
            chute_wind_destroy(w);
            return NULL;
        }
        ok = chute_wind_set_gust(w, gusts && z_top == cfg->wind.z_top_m ? cfg->wind.gust_mode : CHUTE_GUST_NONE,
                                 cfg->wind.psi_m_s, cfg->wind.zone_thickness_m, z_top,
                                 cfg->release.ground_altitude_m) == CHUTE_OK;
    }
    if (!ok && strcmp(key, "wind.gust") == 0) {
        /* The library names its parameter: blame the key that gave it (the bottom of the
         * zones is the ground: release.ground_altitude_m: -1e308 was blamed on wind.gust). */
        static const struct { const char *param, *key; } by[] = {
            {"z_bottom_m", "release.ground_altitude_m"}, {"z_top_m", "wind.gust.z_top_m"},
            {"psi_m_s", "wind.gust.psi_m_s"}, {"zone_thickness_m", "wind.gust.zone_thickness_m"},
            {"mode", "wind.gust.mode"}};
        for (size_t i = 0; i < sizeof by / sizeof by[0]; i++)
            if (strstr(chute_wind_last_error(w), by[i].param)) {
                key = by[i].key;
                break;
            }
    }
    if (ok) key = "wind.gust.azimuth_deg", ok = chute_wind_set_gust_azimuth(w, cfg->wind.azimuth_deg) == CHUTE_OK;
    if (!ok) {
        config_error(cfg, key, "%s%s", strcmp(key, "release.ground_altitude_m") == 0 ? "the bottom of the gust zones: " : "",
                     chute_wind_last_error(w));
        chute_wind_destroy(w);
        return NULL;
    }
    return w;
}

/* Every bridle must end on an existing attach point (checked here to name the key and line). */
static int check_bridles(const cli_config *cfg)
{
    for (size_t i = 0; i < cfg->network.nbridles; i++) {
        const cfg_line *b = &cfg->network.bridles[i];
        if (b->attach < cfg->payload.attach.n) continue;
        char key[64];
        snprintf(key, sizeof key, "network.bridles[%zu].attach", i);
        config_error(cfg, key, "the payload has no attach point %zu (payload.attach_points_m has %zu: 0 .. %zu)",
                     b->attach, cfg->payload.attach.n, cfg->payload.attach.n - 1);
        return -1;
    }
    return 0;
}

/*
 * The key a failed level release is about: the library names the bridle that is too short
 * ("... bridle 2 ..."), which is network.bridles[2].length_m of the config.
 */
static void release_key(const char *msg, char *key, size_t size)
{
    const char *p = strstr(msg, "bridle ");
    unsigned long i = 0;
    char *end = NULL;
    if (p) i = strtoul(p + 7, &end, 10);
    if (p && end != p + 7) snprintf(key, size, "network.bridles[%lu].length_m", i);
    else snprintf(key, size, "release");
}

/*
 * The library's level release (the payload at the release point, the confluence point above
 * it where the tightest bridle is just unstretched, the canopy above that), then the tilt.
 */
static int set_initial_state(const cli_config *cfg, chute_sim *sim)
{
    char key[64] = "release";
    double v[3];
    if (release_velocity(cfg, sim, v) != 0) return -1; /* an airspeed: the mean wind added */
    int ok = chute_sim_set_level_release(sim, cfg->release.position_m, v) == CHUTE_OK;
    if (!ok) release_key(chute_sim_last_error(sim), key, sizeof key);
    if (ok && cfg->canopy.tilt_deg[0] != 0.0) {
        snprintf(key, sizeof key, "canopy.tilt_deg");
        ok = chute_sim_tilt_canopy(sim, (const double[3]){1, 0, 0}, cfg->canopy.tilt_deg[0] * DEG) == CHUTE_OK;
    }
    if (ok && cfg->canopy.tilt_deg[1] != 0.0) {
        snprintf(key, sizeof key, "canopy.tilt_deg");
        ok = chute_sim_tilt_canopy(sim, (const double[3]){0, 1, 0}, cfg->canopy.tilt_deg[1] * DEG) == CHUTE_OK;
    }
    if (!ok) {
        config_error(cfg, key, "%s", chute_sim_last_error(sim));
        return -1;
    }
    return 0;
}

/*
 * A descent may take at most max_steps steps: the library refuses a run whose time limit
 * needs more (chute_sim_run_to_landing), which would fail every sample. Said here, before
 * anything runs, under the key the file gave.
 */
static int check_step_budget(const cli_config *cfg)
{
    double steps = cfg->time_limit_s / cfg->step_s;
    if (!(steps > (double)cfg->max_steps)) return 0;
    const char *key = config_find_mark(cfg, "max_steps")      ? "max_steps"
                    : config_find_mark(cfg, "time_limit_s") ? "time_limit_s"
                                                            : "step_s";
    char count[32]; /* whole below 1e15; 3.6e+303 (not 300 digits) for step_s: 1e-300 */
    if (steps < 1e15) chute_i_snprintf(count, sizeof count, "%.0f", steps);
    else chute_i_snprintf(count, sizeof count, "%.3g", steps);
    config_error(cfg, key, "time_limit_s / step_s = %g / %g = %s steps exceeds max_steps = %llu "
                           "(raise max_steps or step_s, or lower time_limit_s)",
                 cfg->time_limit_s, cfg->step_s, count, (unsigned long long)cfg->max_steps);
    return -1;
}

/* The simulation's numerical settings, each under its config key. */
static int set_sim_settings(const cli_config *cfg, chute_sim *sim)
{
    if (check_step_budget(cfg) != 0) return -1;
    CHECK(chute_sim_set_gravity(sim, cfg->gravity_m_s2), "gravity_m_s2", chute_sim_last_error, sim);
    CHECK(chute_sim_set_ground_altitude(sim, cfg->release.ground_altitude_m), "release.ground_altitude_m",
          chute_sim_last_error, sim);
    CHECK(chute_sim_set_solver(sim, cfg->network.force_tol_N, cfg->network.max_iterations), "network.solver",
          chute_sim_last_error, sim);
    CHECK(chute_sim_set_max_stretch(sim, cfg->network.max_stretch), "network.max_stretch", chute_sim_last_error, sim);
    CHECK(chute_sim_set_max_steps(sim, cfg->max_steps), "max_steps", chute_sim_last_error, sim);
    CHECK(chute_sim_set_model(sim, cfg->model), "model", chute_sim_last_error, sim);
    CHECK(chute_sim_set_integrator(sim, cfg->integrator), "integrator", chute_sim_last_error, sim);
    /* The payload's latitude/longitude integrated along its track (chute/geodesy.h), about the
     * release as the geographic outputs place it; x, y are metres at the ground's height. */
    if (cfg->release.has_geo)
        CHECK(chute_sim_set_geo_origin(sim, cfg->release.latitude_deg, cfg->release.longitude_deg,
                                       cfg->release.position_m[0], cfg->release.position_m[1],
                                       cfg->release.ground_altitude_m),
              "release.latitude_deg", chute_sim_last_error, sim);
    return 0;
}

static int build_mc(const cli_config *cfg, cli_model *m)
{
    char err[512] = "";
    if (chute_mc_create(m->sim, m->wind, &m->mc, err, sizeof err) != CHUTE_OK) {
        config_error(cfg, "(configuration)", "cannot set up the Monte Carlo run: %s", err);
        return -1;
    }
    chute_mc *mc = m->mc;
    CHECK(chute_mc_set_samples(mc, cfg->samples), "samples", chute_mc_last_error, mc);
    CHECK(chute_mc_set_seed(mc, cfg->seed), "seed", chute_mc_last_error, mc);
    CHECK(chute_mc_set_threads(mc, cfg->threads), "threads", chute_mc_last_error, mc);
    CHECK(chute_mc_set_step(mc, cfg->step_s), "step_s", chute_mc_last_error, mc);
    CHECK(chute_mc_set_time_limit(mc, cfg->time_limit_s), "time_limit_s", chute_mc_last_error, mc);
    for (size_t i = 0; i < cfg->ninputs && i < (size_t)chute_mc_input_count(); i++) {
        const cfg_input *in = &cfg->inputs[i];
        if (in->distribution == CHUTE_DIST_NONE) continue;
        char key[96];
        snprintf(key, sizeof key, "uncertain.%s", chute_mc_input_name((int)i));
        CHECK(chute_mc_set_input(mc, (int)i, in->distribution, in->a, in->b), key, chute_mc_last_error, mc);
    }
    return 0;
}

int build_model(const cli_config *cfg, int with_mc, cli_model *out)
{
    memset(out, 0, sizeof *out);
    int rc = -1;
    /* The weather keys (weather_build.c): a profile read once, applied to the atmosphere
     * and to both winds after their own keys. */
    chute_profile *prof = NULL;
    if (weather_load(cfg, &prof, &out->grib_field) != 0) return -1;
    chute_canopy *canopy = build_canopy(cfg);
    chute_payload *payload = canopy ? build_payload(cfg) : NULL;
    chute_network *net = payload ? build_network(cfg) : NULL;
    chute_atmosphere *atm = net ? build_atmosphere(cfg) : NULL;
    if (atm && weather_atmosphere(cfg, atm, prof) != 0) chute_atmosphere_destroy(atm), atm = NULL;
    chute_wind *mean = atm ? build_wind(cfg, 0) : NULL;
    if (mean && weather_wind(cfg, mean, prof, out->grib_field, 0) != 0) chute_wind_destroy(mean), mean = NULL;
    /* An ensemble's nominal (the base simulation: chute sim and chute wind without --sample)
     * is its members' mean; a Monte Carlo sample takes its member instead. */
    if (mean && weather_ensemble_mean(cfg, mean, !with_mc) != 0) chute_wind_destroy(mean), mean = NULL;
    out->wind = mean ? build_wind(cfg, 1) : NULL;
    if (out->wind && weather_wind(cfg, out->wind, prof, out->grib_field, 1) != 0)
        chute_wind_destroy(out->wind), out->wind = NULL;
    if (!out->wind) goto done; /* a message was printed (or memory ran out: said below) */

    if (check_bridles(cfg) != 0) goto done;
    char err[512] = "";
    if (chute_sim_create(canopy, payload, net, atm, mean, &out->sim, err, sizeof err) != CHUTE_OK) {
        config_error(cfg, "network", "cannot build the simulation: %s", err);
        goto done;
    }
    if (set_sim_settings(cfg, out->sim) != 0) goto done;
    if (set_initial_state(cfg, out->sim) != 0) goto done;
    if (terrain_build(cfg, out->sim) != 0) goto done;
    /* The deployment keys (deploy_build.c): stages after the initial state; the step budget at the auto step. */
    double dt_run;
    if (deploy_build_sim(cfg, out->sim) != 0 || deploy_step(cfg, out->sim, &dt_run) != 0) goto done;
    if (with_mc && weather_gust_cover(cfg, out->sim, out->wind) != 0) goto done;
    if (with_mc && build_mc(cfg, out) != 0) goto done;
    if (with_mc && deploy_build_mc(cfg, out->mc) != 0) goto done;
    if (with_mc && weather_mc(cfg, out->mc) != 0) goto done;
    rc = 0;
done:
    chute_profile_destroy(prof);
    chute_canopy_destroy(canopy);
    chute_payload_destroy(payload);
    chute_network_destroy(net);
    chute_atmosphere_destroy(atm);
    chute_wind_destroy(mean);
    if (rc != 0) model_free(out);
    return rc;
}

void model_free(cli_model *m)
{
    chute_mc_destroy(m->mc);
    chute_sim_destroy(m->sim);
    chute_wind_destroy(m->wind);
    cli_grib_field_destroy(m->grib_field); /* after everything that points to it */
    memset(m, 0, sizeof *m);
}
