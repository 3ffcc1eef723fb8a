/*
 * Conversions and rules of the weather keys (weather_cfg.h; rows in schema.c). The files
 * are only located here; they are read by the library when the model is built
 * (weather_build.c), so the messages about their content are the library's, with
 * file:line:column.
 */
#include "config.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "config_value.h"
#include "weather_rules.h"

const char *const weather_quantities[CFG_NQUANTITIES] = {
    "height", "height_reference", "speed", "direction", "temperature", "pressure", "dewpoint",
};

void weather_cfg_default(cfg_weather *w)
{
    memset(w, 0, sizeof *w);
    w->profile.weight = 1.0;
    /* the library's defaults (a new wind's); the keys' own defaults are the schema's (INIT) */
    chute_wind *d = NULL;
    w->turb_factor = 1.0, w->turb_spacing_m = 1.0;
    if (chute_wind_create(&d, NULL, 0) == CHUTE_OK) {
        chute_wind_get_turbulence(d, NULL, NULL, NULL, &w->turb_spacing_m);
        chute_wind_get_turbulence_factor(d, &w->turb_factor);
        chute_wind_destroy(d);
    }
}

void weather_cfg_free(cfg_weather *w)
{
    free(w->profile.path);
    cfg_table_free(&w->rows);
    free(w->grib_next);
    for (size_t i = 0; i < w->nmembers; i++) free(w->members[i].path);
    free(w->members);
    memset(w, 0, sizeof *w);
}

static const char *last_part(const char *path)
{
    const char *dot = strrchr(path, '.');
    return dot ? dot + 1 : path;
}

const char *weather_source_name(int kind)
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

/* profile.csv, .wyoming, .igra2, .grib (and the same in an ensemble item). */
int rule_profile_source(cfg_walk *w, const cfg_key *k, const node_t *n, const char *key, void *target)
{
    (void)target;
    cfg_source *src = w->item ? (cfg_source *)w->item : &w->cfg->weather.profile;
    const char *file = NULL;
    if (cv_string(w, n, key, &file) != 0) return -1;
    char *path = cv_resolve_path(w, file);
    if (!path) return cv_no_memory(w);
    int kind = CFG_SRC_NONE;
    for (int i = CFG_SRC_CSV; i <= CFG_SRC_GRIB; i++)
        if (strcmp(last_part(k->path), weather_source_name(i)) == 0) kind = i;
    free(src->path);
    src->path = path;
    src->kind = kind;
    return 0;
}

int rule_profile_rows(cfg_walk *w, const cfg_key *k, const node_t *n, const char *key, void *target)
{
    if (cv_rows(w, n, key, k->len, k->len_max, k->shape, target, NULL) != 0) return -1;
    cfg_weather *wc = &w->cfg->weather;
    wc->profile.kind = CFG_SRC_ROWS;
    free(wc->profile.path);
    wc->profile.path = NULL;
    return 0;
}

/* profile.units.<quantity>: checked by the library itself, so the known units are its own. */
int rule_profile_unit(cfg_walk *w, const cfg_key *k, const node_t *n, const char *key, void *target)
{
    (void)target;
    const char *unit = NULL;
    if (cv_string(w, n, key, &unit) != 0) return -1;
    const char *q = last_part(k->path);
    int qi = -1;
    for (int i = 0; i < CFG_NQUANTITIES; i++)
        if (strcmp(weather_quantities[i], q) == 0) qi = i;
    chute_profile *p = NULL;
    if (qi < 0 || chute_profile_create(&p, NULL, 0) != CHUTE_OK) return cv_no_memory(w);
    int rc = chute_profile_set_unit(p, q, unit);
    char canonical[16] = "";
    if (rc == CHUTE_OK) chute_profile_get_unit(p, q, canonical, sizeof canonical);
    else cv_error(w, n, key, "%s", chute_profile_last_error(p));
    chute_profile_destroy(p);
    if (rc != CHUTE_OK) return -1;
    snprintf(target, sizeof w->cfg->weather.units[qi], "%s", canonical);
    return 0;
}

int rule_profile_grib_next(cfg_walk *w, const cfg_key *k, const node_t *n, const char *key, void *target)
{
    (void)k;
    (void)target;
    const char *file = NULL;
    if (cv_string(w, n, key, &file) != 0) return -1;
    char *path = cv_resolve_path(w, file);
    if (!path) return cv_no_memory(w);
    free(w->cfg->weather.grib_next);
    w->cfg->weather.grib_next = path;
    return 0;
}

int rule_profile_wind(cfg_walk *w, const cfg_key *k, const node_t *n, const char *key, void *target)
{
    (void)k;
    if (cv_bool(w, n, key, target) != 0) return -1;
    w->cfg->weather.no_wind = !*(int *)target;
    return 0;
}

static int given(const cfg_walk *w, const char *key) { return config_find_mark(w->cfg, key) != NULL; }

/* A date [year, month, day, hour] (year 0: the first sounding of the file). */
static int check_date(cfg_walk *w, const char *key, const double d[4])
{
    for (int i = 0; i < 4; i++)
        if (d[i] != floor(d[i])) {
            config_error(w->cfg, key, "expected whole numbers [year, month, day, hour], got a fraction");
            return -1;
        }
    if (d[0] == 0.0) return 0;
    if (d[0] < 1800 || d[0] > 9999 || d[1] < 1 || d[1] > 12 || d[2] < 1 || d[2] > 31 || d[3] < 0 || d[3] > 23) {
        config_error(w->cfg, key, "[%g, %g, %g, %g] is not a [year, month, day, hour UTC]", d[0], d[1], d[2], d[3]);
        return -1;
    }
    return 0;
}

int rule_check_profile(cfg_walk *w, const char *key)
{
    cli_config *cfg = w->cfg;
    cfg_weather *wc = &cfg->weather;
    static const char *const sources[] = {"profile.csv", "profile.wyoming", "profile.igra2", "profile.grib",
                                          "profile.rows"};
    int nsrc = 0;
    for (int i = 0; i < 5; i++) nsrc += given(w, sources[i]);
    /* profile: {plausibility: off} alone: for the ensemble's members (they read with it). */
    int only_plausibility = nsrc == 0 && given(w, "profile.plausibility");
    for (size_t i = 0; only_plausibility && i < cfg->nmarks; i++)
        if (strncmp(cfg->marks[i].key, "profile.", 8) == 0 && strcmp(cfg->marks[i].key, "profile.plausibility") != 0)
            only_plausibility = 0;
    if (only_plausibility) return 0;
    if (nsrc == 0) {
        config_error(cfg, key, "needs one of profile.csv, profile.wyoming, profile.igra2, profile.grib, profile.rows");
        return -1;
    }
    if (given(w, "profile.date") && wc->profile.kind != CFG_SRC_IGRA2) {
        config_error(cfg, "profile.date", "only for an IGRA 2 file (profile.igra2)");
        return -1;
    }
    if (given(w, "profile.date") && check_date(w, "profile.date", wc->profile.date) != 0) return -1;
    static const char *const grib_only[] = {"profile.grib_next", "profile.time_fraction", "profile.latitude_deg",
                                            "profile.longitude_deg", "profile.grib_3d"};
    for (int i = 0; i < 5; i++)
        if (given(w, grib_only[i]) && wc->profile.kind != CFG_SRC_GRIB) {
            config_error(cfg, grib_only[i], "only for a GRIB2 forecast (profile.grib)");
            return -1;
        }
    if (given(w, "profile.time_fraction") && !wc->grib_next) {
        config_error(cfg, "profile.time_fraction", "needs profile.grib_next, the forecast it interpolates toward");
        return -1;
    }
    if (given(w, "profile.row_columns") && wc->profile.kind != CFG_SRC_ROWS) {
        config_error(cfg, "profile.row_columns", "only for inline profile.rows");
        return -1;
    }
    return 0;
}

int rule_ensemble(cfg_walk *w, const cfg_key *k, const node_t *n, const char *key, void *target)
{
    (void)target;
    cli_config *cfg = w->cfg;
    if (cv_expect_list(w, n, key, "a list of members {csv|wyoming|igra2: file, weight: w}") != 0) return -1;
    size_t nm = cv_seq_len(n);
    if (nm == 0) return cv_error(w, n, key, "needs at least one member");
    cfg_source *m = calloc(nm, sizeof *m);
    if (!m) return cv_no_memory(w);
    char spath[CV_KEY_MAX];
    snprintf(spath, sizeof spath, "%.200s[i]", k->path);
    int rc = 0;
    for (size_t i = 0; i < nm && rc == 0; i++) {
        m[i].weight = 1.0;
        char ki[CV_KEY_MAX];
        cv_index_key(ki, key, i);
        const node_t *item = cv_item(w, n, i);
        w->item = &m[i];
        rc = cv_note(w, ki, item) != 0 ? -1 : config_walk_mapping(w, spath, item, ki, NULL);
        w->item = NULL;
        if (rc == 0 && m[i].kind == CFG_SRC_NONE) rc = cv_error(w, item, ki, "needs one of csv, wyoming, igra2");
        char kd[CV_KEY_MAX];
        cv_join_key(kd, ki, "date");
        if (rc == 0 && config_find_mark(cfg, kd)) {
            if (m[i].kind != CFG_SRC_IGRA2) {
                config_error(cfg, kd, "only for an IGRA 2 member");
                rc = -1;
            } else {
                rc = check_date(w, kd, m[i].date);
            }
        }
    }
    if (rc != 0) {
        for (size_t i = 0; i < nm; i++) free(m[i].path);
        free(m);
        return -1;
    }
    for (size_t i = 0; i < cfg->weather.nmembers; i++) free(cfg->weather.members[i].path);
    free(cfg->weather.members);
    cfg->weather.members = m;
    cfg->weather.nmembers = nm;
    return 0;
}
