/*
 * The terrain keys: `terrain: {hgt: <file, directory or list of them>, void: refuse|fill}`.
 * The tiles are placed by the release's latitude/longitude (cli/geo.c's tangent plane; a
 * simulation samples them at the body's geographic track) and the simulation lands on them
 * (chute_sim_set_terrain).
 * Heights above the ground (profile heights, gust zones, stage triggers) stay above
 * release.ground_altitude_m.
 */
#include "terrain_cfg.h"
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "config_value.h"

static int add_path(cfg_walk *w, const yaml_node_t *n, const char *key)
{
    const char *file = NULL;
    if (cv_string(w, n, key, &file) != 0) return -1;
    char *path = cv_resolve_path(w, file);
    if (!path) return cv_no_memory(w);
    cli_config *cfg = w->cfg;
    char **grown = realloc(cfg->terrain.hgt, (cfg->terrain.nhgt + 1) * sizeof *grown);
    if (!grown) {
        free(path);
        return cv_no_memory(w);
    }
    cfg->terrain.hgt = grown;
    cfg->terrain.hgt[cfg->terrain.nhgt++] = path;
    return 0;
}

int rule_terrain_hgt(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target)
{
    (void)k;
    (void)target;
    terrain_cfg_free(w->cfg);
    if (n->type != YAML_SEQUENCE_NODE) return add_path(w, n, key);
    for (yaml_node_item_t *it = n->data.sequence.items.start; it < n->data.sequence.items.top; it++) {
        const yaml_node_t *e = yaml_document_get_node(w->doc, *it);
        char ekey[160];
        snprintf(ekey, sizeof ekey, "%s[%d]", key, (int)(it - n->data.sequence.items.start));
        if (!e || add_path(w, e, ekey) != 0) return -1;
    }
    return 0;
}

void terrain_cfg_free(cli_config *cfg)
{
    for (size_t i = 0; i < cfg->terrain.nhgt; i++) free(cfg->terrain.hgt[i]);
    free(cfg->terrain.hgt);
    cfg->terrain.hgt = NULL;
    cfg->terrain.nhgt = 0;
}

static int by_name(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

/* Adds one tile, or every *.hgt of a directory (in name order). */
static int add_one(const cli_config *cfg, chute_terrain *t, const char *path)
{
    struct stat st;
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode)) {
        DIR *d = opendir(path);
        if (!d) {
            config_error(cfg, "terrain.hgt", "cannot read the directory %s", path);
            return -1;
        }
        char **names = NULL;
        size_t n = 0;
        struct dirent *e;
        int rc = 0;
        while ((e = readdir(d)) != NULL) {
            size_t len = strlen(e->d_name);
            if (len < 4 || (strcmp(e->d_name + len - 4, ".hgt") != 0 && strcmp(e->d_name + len - 4, ".HGT") != 0))
                continue;
            char **g = realloc(names, (n + 1) * sizeof *g);
            char *full = malloc(strlen(path) + len + 2);
            if (!g || !full) {
                free(full);
                if (g) names = g;
                rc = -1;
                config_error(cfg, "terrain.hgt", "out of memory listing %s", path);
                break;
            }
            names = g;
            sprintf(full, "%s/%s", path, e->d_name);
            names[n++] = full;
        }
        closedir(d);
        if (rc == 0 && n == 0) {
            config_error(cfg, "terrain.hgt", "the directory %s holds no .hgt tile", path);
            rc = -1;
        }
        if (rc == 0) qsort(names, n, sizeof *names, by_name);
        for (size_t i = 0; rc == 0 && i < n; i++)
            if (chute_terrain_add_hgt(t, names[i]) != CHUTE_OK) {
                config_error(cfg, "terrain.hgt", "%s", chute_terrain_last_error(t));
                rc = -1;
            }
        for (size_t i = 0; i < n; i++) free(names[i]);
        free(names);
        return rc;
    }
    if (chute_terrain_add_hgt(t, path) != CHUTE_OK) {
        config_error(cfg, "terrain.hgt", "%s", chute_terrain_last_error(t));
        return -1;
    }
    return 0;
}

int terrain_build(const cli_config *cfg, chute_sim *sim)
{
    if (cfg->terrain.nhgt == 0) return 0;
    if (!cfg->release.has_geo) {
        config_error(cfg, "terrain.hgt",
                     ".hgt tiles are placed by the release's position: give release.latitude_deg and "
                     "release.longitude_deg");
        return -1;
    }
    chute_terrain *t = NULL;
    char err[256] = "";
    if (chute_terrain_create(&t, err, sizeof err) != CHUTE_OK) {
        config_error(cfg, "terrain", "%s", err);
        return -1;
    }
    int rc = -1;
    if (chute_terrain_set_origin(t, cfg->release.latitude_deg, cfg->release.longitude_deg, cfg->release.position_m[0],
                                 cfg->release.position_m[1], cfg->release.ground_altitude_m) != CHUTE_OK) {
        config_error(cfg, "release.latitude_deg", "%s", chute_terrain_last_error(t));
        goto done;
    }
    if (chute_terrain_set_void_rule(t, cfg->terrain.void_rule) != CHUTE_OK) {
        config_error(cfg, "terrain.void", "%s", chute_terrain_last_error(t));
        goto done;
    }
    for (size_t i = 0; i < cfg->terrain.nhgt; i++)
        if (add_one(cfg, t, cfg->terrain.hgt[i]) != 0) goto done;
    if (chute_sim_set_terrain(sim, t) != CHUTE_OK) {
        config_error(cfg, "terrain.hgt", "%s", chute_sim_last_error(sim));
        goto done;
    }
    rc = 0;
done:
    chute_terrain_destroy(t); /* the simulation keeps its reference */
    return rc;
}
