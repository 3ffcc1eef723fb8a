/*
 * The configuration's life cycle: case-P defaults taken from the library's own case-P
 * handles and the library's settings, the key -> line:column marks for messages, and
 * freeing. Reading YAML over the defaults is config_yaml.c (driven by schema.c).
 */
#include "config.h"
#include <stdarg.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "schema.h"
#include "terrain_cfg.h"
#include "numlocale.h" /* numbers in the C locale whatever the caller's */

/* ---------------------------------------------------------------- small helpers */

static char *xstrdup(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d) memcpy(d, s, n);
    return d;
}

int cfg_table_alloc(cfg_table *t, size_t n, int ncols)
{
    memset(t, 0, sizeof *t);
    t->n = n;
    t->x = calloc(n ? n : 1, sizeof *t->x);
    int ok = t->x != NULL;
    for (int c = 0; c < ncols && c < 4; c++) {
        t->col[c] = calloc(n ? n : 1, sizeof *t->col[c]);
        ok = ok && t->col[c] != NULL;
    }
    if (!ok) {
        cfg_table_free(t);
        return -1;
    }
    return 0;
}

void cfg_table_free(cfg_table *t)
{
    free(t->x);
    for (int c = 0; c < 4; c++) free(t->col[c]);
    memset(t, 0, sizeof *t);
}

const char *config_variant_name(int variant)
{
    switch (variant) {
    case 1: return "T1";
    case 2: return "T2";
    case 3: return "T3";
    default: return "?";
    }
}

const char *config_gust_name(int mode)
{
    switch (mode) {
    case CHUTE_GUST_2D: return "2d";
    case CHUTE_GUST_3D: return "3d";
    default: return "none";
    }
}

void config_vmsg(const cli_config *cfg, const char *fmt, va_list ap)
{
    if (!cfg || !cfg->sink) {
        vfprintf(stderr, fmt, ap);
        return;
    }
    char small[1024];
    va_list again;
    va_copy(again, ap);
    int n = chute_i_vsnprintf(small, sizeof small, fmt, ap);
    if (n >= 0 && (size_t)n < sizeof small) {
        cfg->sink(cfg->sink_user, small);
    } else if (n >= 0) {
        char *big = malloc((size_t)n + 1);
        if (big) chute_i_vsnprintf(big, (size_t)n + 1, fmt, again);
        cfg->sink(cfg->sink_user, big ? big : small); /* out of memory: the message cut short */
        free(big);
    }
    va_end(again);
}

void config_msg(const cli_config *cfg, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    config_vmsg(cfg, fmt, ap);
    va_end(ap);
}

const char *config_name(const cli_config *cfg)
{
    return cfg->path ? cfg->path : "(built-in default)";
}

const struct cfg_mark *config_find_mark(const cli_config *cfg, const char *key)
{
    for (size_t i = cfg->nmarks; i-- > 0;)
        if (strcmp(cfg->marks[i].key, key) == 0) return &cfg->marks[i];
    return NULL;
}

/* The latest --set (--sweep) of a key in where's table ("atmosphere.pressure_Pa" for
 * "atmosphere.density_kg_m3"): a key that neither the file nor an option gave is refused
 * because of a value set with it; NULL when there is none. */
static const struct cfg_mark *set_in_table(const cli_config *cfg, const char *where)
{
    size_t len = strcspn(where, ".[");
    for (size_t i = cfg->nmarks; i-- > 0;) {
        const struct cfg_mark *m = &cfg->marks[i];
        if (m->option && (strncmp(m->option, "--set ", 6) == 0 || strncmp(m->option, "--sweep ", 8) == 0) &&
            strncmp(m->key, where, len) == 0 && (m->key[len] == '.' || m->key[len] == '[' || m->key[len] == '\0'))
            return m;
    }
    return NULL;
}

static void error_at(const cli_config *cfg, const char *where, const char *key, const char *fmt, va_list ap)
{
    const struct cfg_mark *m = config_find_mark(cfg, where);
    if (!m) m = set_in_table(cfg, where);
    /* A --set (--sweep) names itself as a file would ("--set k=v: k: ..."); --threads says what it overrides. */
    if (m && m->option && (strncmp(m->option, "--set ", 6) == 0 || strncmp(m->option, "--sweep ", 8) == 0))
        config_msg(cfg, "%s: %s: ", m->option, key);
    else if (m && m->option) config_msg(cfg, "chute: %s (overrides %s): ", m->option, key);
    else if (m) config_msg(cfg, "%s:%d:%d: %s: ", config_name(cfg), m->line, m->column, key);
    else config_msg(cfg, "%s: %s: ", config_name(cfg), key);
    config_vmsg(cfg, fmt, ap);
    config_msg(cfg, "\n");
}

void config_error(const cli_config *cfg, const char *key, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    error_at(cfg, key, key, fmt, ap);
    va_end(ap);
}

void config_error_at(const cli_config *cfg, const char *where, const char *key, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    error_at(cfg, where, key, fmt, ap);
    va_end(ap);
}

int config_add_mark(cli_config *cfg, const char *key, int line, int column)
{
    if (cfg->nmarks == cfg->capmarks) {
        size_t ncap = cfg->capmarks ? 2 * cfg->capmarks : 64;
        struct cfg_mark *nm = realloc(cfg->marks, ncap * sizeof *nm);
        if (!nm) return -1;
        cfg->marks = nm;
        cfg->capmarks = ncap;
    }
    char *k = xstrdup(key);
    if (!k) return -1;
    cfg->marks[cfg->nmarks++] = (struct cfg_mark){k, line, column, NULL};
    return 0;
}

int config_add_option_mark(cli_config *cfg, const char *key, const char *option)
{
    /* The latest mark wins (config_find_mark searches from the end). */
    char *copy = xstrdup(option);
    if (!copy || config_add_mark(cfg, key, 0, 0) != 0) {
        free(copy);
        return -1;
    }
    cfg->marks[cfg->nmarks - 1].option = copy;
    return 0;
}

/* ---------------------------------------------------------------- defaults */

/* Fills the coefficient table of a built-in case-P canopy variant. */
static int variant_coefficients(cfg_table *t, int variant)
{
    size_t n = 0;
    if (chute_case_p_coefficients(variant, 0, NULL, NULL, NULL, &n) != CHUTE_OK || n == 0) return -1;
    cfg_table tmp;
    if (cfg_table_alloc(&tmp, n, 2) != 0) return -1;
    if (chute_case_p_coefficients(variant, n, tmp.x, tmp.col[0], tmp.col[1], &n) != CHUTE_OK) {
        cfg_table_free(&tmp);
        return -1;
    }
    cfg_table_free(t);
    *t = tmp;
    return 0;
}

/* The case-P system, read back through the library's getters. */
static int case_p_defaults(cli_config *cfg, const chute_canopy *canopy, const chute_payload *payload,
                           const chute_network *net, const chute_wind *wind, const chute_sim *sim)
{
    int ok = 1;
    cfg->canopy.variant = 1;
    ok &= chute_canopy_get_mass(canopy, &cfg->canopy.mass_kg) == CHUTE_OK;
    ok &= chute_canopy_get_inertia(canopy, cfg->canopy.inertia) == CHUTE_OK;
    ok &= chute_canopy_get_diameter(canopy, &cfg->canopy.diameter_m) == CHUTE_OK;
    ok &= chute_canopy_get_cp_offset(canopy, &cfg->canopy.cp_offset_m) == CHUTE_OK;
    ok &= chute_canopy_get_riser_attach(canopy, cfg->canopy.riser_attach_m) == CHUTE_OK;
    ok &= chute_canopy_get_added_mass_factors(canopy, &cfg->canopy.added_lateral, &cfg->canopy.added_axial) ==
          CHUTE_OK;
    cfg->canopy.coef_source = CFG_COEF_VARIANT;
    ok &= variant_coefficients(&cfg->canopy.coef, 1) == 0;

    ok &= chute_payload_get_mass(payload, &cfg->payload.mass_kg) == CHUTE_OK;
    ok &= chute_payload_get_inertia(payload, cfg->payload.inertia) == CHUTE_OK;
    ok &= chute_payload_get_drag(payload, &cfg->payload.c_d, &cfg->payload.area_m2) == CHUTE_OK;
    cfg->payload.coef_area_m2 = cfg->payload.area_m2;
    size_t na = 0;
    ok &= chute_payload_get_attach_count(payload, &na) == CHUTE_OK;
    cfg->payload.attach.p = calloc(na ? na : 1, sizeof *cfg->payload.attach.p);
    if (!ok || !cfg->payload.attach.p) return -1;
    cfg->payload.attach.n = na;
    for (size_t i = 0; i < na; i++) ok &= chute_payload_get_attach_point(payload, i, cfg->payload.attach.p[i]) == CHUTE_OK;

    size_t nb = 0;
    ok &= chute_network_get_bridle_count(net, &nb) == CHUTE_OK;
    cfg->network.bridles = calloc(nb ? nb : 1, sizeof *cfg->network.bridles);
    if (!ok || !cfg->network.bridles) return -1;
    cfg->network.nbridles = nb;
    for (size_t i = 0; i < nb; i++) {
        cfg_line *b = &cfg->network.bridles[i];
        ok &= chute_network_get_bridle(net, i, &b->attach, &b->length_m, &b->stiffness_N_m, &b->damping_N_s_m) ==
              CHUTE_OK;
    }
    ok &= chute_network_get_riser(net, &cfg->network.riser.length_m, &cfg->network.riser.stiffness_N_m,
                                  &cfg->network.riser.damping_N_s_m) == CHUTE_OK;
    ok &= chute_network_get_confluence_mass(net, &cfg->network.confluence_mass_kg) == CHUTE_OK;

    cfg->wind.mean_kind = CFG_MEAN_CONSTANT;
    ok &= chute_wind_get_mean_scale(wind, &cfg->wind.mean_scale) == CHUTE_OK;
    double zbottom;
    ok &= chute_wind_get_gust(wind, &cfg->wind.gust_mode, &cfg->wind.psi_m_s, &cfg->wind.zone_thickness_m,
                              &cfg->wind.z_top_m, &zbottom) == CHUTE_OK;
    ok &= chute_wind_get_gust_azimuth(wind, &cfg->wind.azimuth_deg) == CHUTE_OK;

    ok &= chute_sim_get_payload_state(sim, cfg->release.position_m, NULL, cfg->release.velocity_m_s, NULL) == CHUTE_OK;
    ok &= chute_sim_get_ground_altitude(sim, &cfg->release.ground_altitude_m) == CHUTE_OK;
    cfg->target.x_m = cfg->release.position_m[0];
    cfg->target.y_m = cfg->release.position_m[1];
    cfg->canopy.coef_scale = 1.0;
    cfg->canopy.ref_mass_kg = cfg->canopy.mass_kg;
    memcpy(cfg->canopy.ref_inertia, cfg->canopy.inertia, sizeof cfg->canopy.ref_inertia);
    cfg->canopy.ref_diameter_m = cfg->canopy.diameter_m;
    cfg->canopy.ref_cp_offset_m = cfg->canopy.cp_offset_m;
    memcpy(cfg->canopy.ref_riser_attach_m, cfg->canopy.riser_attach_m, sizeof cfg->canopy.ref_riser_attach_m);
    return ok ? 0 : -1;
}

int config_default(cli_config *cfg) { return config_default_to(cfg, NULL, NULL); }

int config_default_to(cli_config *cfg, void (*sink)(void *user, const char *text), void *user)
{
    memset(cfg, 0, sizeof *cfg);
    cfg->sink = sink;
    cfg->sink_user = user;
    int rc = -1;
    chute_canopy *canopy = NULL;
    chute_payload *payload = NULL;
    chute_network *net = NULL;
    chute_wind *wind = NULL;
    chute_sim *sim = NULL;
    char err[256] = "";
    if (chute_case_p_canopy_create(1, &canopy, err, sizeof err) != CHUTE_OK ||
        chute_case_p_payload_create(&payload, err, sizeof err) != CHUTE_OK ||
        chute_case_p_network_create(&net, err, sizeof err) != CHUTE_OK ||
        chute_case_p_wind_create(CHUTE_GUST_3D, 8.0, &wind, err, sizeof err) != CHUTE_OK ||
        chute_case_p_create(1, NULL, &sim, err, sizeof err) != CHUTE_OK)
        goto done;
    weather_cfg_default(&cfg->weather);
    deploy_cfg_default(&cfg->deploy);
    plan_cfg_default(&cfg->plan);
    cfg->dir = xstrdup(".");
    if (!cfg->dir || case_p_defaults(cfg, canopy, payload, net, wind, sim) != 0) goto done;

    /* One entry per uncertain input of the library linked, however many it has. */
    cfg->ninputs = (size_t)chute_mc_input_count();
    cfg->inputs = calloc(cfg->ninputs ? cfg->ninputs : 1, sizeof *cfg->inputs);
    if (!cfg->inputs) goto done;
    for (size_t i = 0; i < cfg->ninputs; i++) cfg->inputs[i].distribution = CHUTE_DIST_NONE;

    /* The schema's defaults: the tool's own (outputs, atmosphere constants, carp, ...) and the
     * library's of its settings (step, time limit, samples, seed, threads, gravity, solver). */
    if (schema_set_defaults(cfg) != 0) goto done;
    rc = 0;
done:
    chute_canopy_destroy(canopy);
    chute_payload_destroy(payload);
    chute_network_destroy(net);
    chute_wind_destroy(wind);
    chute_sim_destroy(sim);
    if (rc != 0) {
        config_msg(cfg, "chute: cannot build the default configuration%s%s\n", err[0] ? ": " : " (out of memory)",
                   err);
        config_free(cfg);
    }
    return rc;
}

void config_free(cli_config *cfg)
{
    free(cfg->path);
    free(cfg->dir);
    free(cfg->canopy.coef_csv);
    cfg_table_free(&cfg->canopy.coef);
    cfg_table_free(&cfg->payload.coef);
    free(cfg->payload.attach.p);
    free(cfg->inputs);
    for (size_t i = 0; i < cfg->network.nbridles; i++) cfg_table_free(&cfg->network.bridles[i].law);
    free(cfg->network.bridles);
    cfg_table_free(&cfg->network.riser.law);
    cfg_table_free(&cfg->atmosphere.table);
    free(cfg->atmosphere.table_csv);
    cfg_table_free(&cfg->wind.mean_table);
    free(cfg->wind.mean_csv);
    free(cfg->outputs.dir);
    weather_cfg_free(&cfg->weather);
    plan_cfg_free(&cfg->plan);
    terrain_cfg_free(cfg);
    for (size_t i = 0; i < cfg->nmarks; i++) free(cfg->marks[i].key), free((char *)cfg->marks[i].option);
    free(cfg->marks);
    memset(cfg, 0, sizeof *cfg);
}

void config_describe(const cli_config *cfg, char *buf, size_t size)
{
    char canopy[64];
    if (cfg->canopy.coef_source == CFG_COEF_VARIANT)
        snprintf(canopy, sizeof canopy, "canopy %s", config_variant_name(cfg->canopy.variant));
    else
        snprintf(canopy, sizeof canopy, "custom canopy");
    if (cfg->wind.gust_mode == CHUTE_GUST_NONE)
        snprintf(buf, size, "%s, no gusts", canopy);
    else
        chute_i_snprintf(buf, size, "%s, %s gust psi %g m/s", canopy, cfg->wind.gust_mode == CHUTE_GUST_2D ? "2-D" : "3-D",
                 cfg->wind.psi_m_s);
}

int config_set_variant(cli_config *cfg, int variant)
{
    if (variant_coefficients(&cfg->canopy.coef, variant) != 0) return -1;
    cfg->canopy.variant = variant;
    cfg->canopy.coef_source = CFG_COEF_VARIANT;
    free(cfg->canopy.coef_csv);
    cfg->canopy.coef_csv = NULL;
    return 0;
}
