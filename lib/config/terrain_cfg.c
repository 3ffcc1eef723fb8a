/*
 * The terrain keys: `terrain: {hgt: <file, directory or list of them>, geotiff: <the same>,
 * void: refuse|fill}`. The tiles and rasters are placed by the release's latitude/longitude
 * (the flat-earth frame of the geographic outputs, lib/config/geo.c) and the simulation lands on
 * them (chute_sim_set_terrain). GeoTIFFs are read by the optional GDAL component
 * (terrain_gdal.c); a build without it refuses terrain.geotiff where the file gives it.
 * Heights above the ground (profile heights, gust zones, stage triggers) stay above
 * release.ground_altitude_m (docs/cli.md, "Terrain").
 */
#include "terrain_cfg.h"
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "config_value.h"
#include "terrain_gdal.h"

static void free_list(char ***list, size_t *n)
{
    for (size_t i = 0; i < *n; i++) free((*list)[i]);
    free(*list);
    *list = NULL;
    *n = 0;
}

static int add_path(cfg_walk *w, const yaml_node_t *n, const char *key, char ***list, size_t *count)
{
    const char *file = NULL;
    if (cv_string(w, n, key, &file) != 0) return -1;
    char *path = cv_resolve_path(w, file);
    if (!path) return cv_no_memory(w);
    char **grown = realloc(*list, (*count + 1) * sizeof *grown);
    if (!grown) {
        free(path);
        return cv_no_memory(w);
    }
    *list = grown;
    (*list)[(*count)++] = path;
    return 0;
}

/* A path or a list of paths into list (replacing what an earlier source gave). */
static int read_paths(cfg_walk *w, const yaml_node_t *n, const char *key, char ***list, size_t *count)
{
    free_list(list, count);
    if (n->type != YAML_SEQUENCE_NODE) return add_path(w, n, key, list, count);
    for (yaml_node_item_t *it = n->data.sequence.items.start; it < n->data.sequence.items.top; it++) {
        const yaml_node_t *e = yaml_document_get_node(w->doc, *it);
        char ekey[160];
        snprintf(ekey, sizeof ekey, "%s[%d]", key, (int)(it - n->data.sequence.items.start));
        if (!e || add_path(w, e, ekey, list, count) != 0) return -1;
    }
    return 0;
}

int rule_terrain_hgt(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target)
{
    (void)k;
    (void)target;
    return read_paths(w, n, key, &w->cfg->terrain.hgt, &w->cfg->terrain.nhgt);
}

int rule_terrain_geotiff(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target)
{
    (void)k;
    (void)target;
    if (!cli_gdal_available()) return cv_error(w, n, key, "%s", cli_gdal_missing());
    return read_paths(w, n, key, &w->cfg->terrain.geotiff, &w->cfg->terrain.ngeotiff);
}

void terrain_cfg_free(cli_config *cfg)
{
    free_list(&cfg->terrain.hgt, &cfg->terrain.nhgt);
    free_list(&cfg->terrain.geotiff, &cfg->terrain.ngeotiff);
}

int terrain_cfg_active(const cli_config *cfg) { return cfg->terrain.nhgt > 0 || cfg->terrain.ngeotiff > 0; }

static int by_name(const void *a, const void *b) { return strcmp(*(char *const *)a, *(char *const *)b); }

/* Whether a directory entry is one of the key's files: *.hgt, or *.tif / *.tiff (any case). */
static int wanted(const char *name, int geotiff)
{
    const char *dot = strrchr(name, '.');
    if (!dot) return 0;
    char ext[8] = "";
    size_t len = strlen(dot + 1);
    if (len >= sizeof ext) return 0;
    for (size_t i = 0; i <= len; i++) ext[i] = (char)(dot[1 + i] | (dot[1 + i] >= 'A' && dot[1 + i] <= 'Z' ? 0x20 : 0));
    return geotiff ? strcmp(ext, "tif") == 0 || strcmp(ext, "tiff") == 0 : strcmp(ext, "hgt") == 0;
}

static int add_file(const cli_config *cfg, chute_terrain *t, const char *path, int geotiff)
{
    if (!geotiff) {
        if (chute_terrain_add_hgt(t, path) == CHUTE_OK) return 0;
        config_error(cfg, "terrain.hgt", "%s", chute_terrain_last_error(t));
        return -1;
    }
    char err[1024];
    if (cli_gdal_terrain_add(t, path, err, sizeof err) == CHUTE_OK) return 0;
    config_error(cfg, "terrain.geotiff", "%s", err);
    return -1;
}

/* Adds one file, or every tile of a directory (in name order). */
static int add_one(const cli_config *cfg, chute_terrain *t, const char *path, int geotiff)
{
    const char *key = geotiff ? "terrain.geotiff" : "terrain.hgt";
    struct stat st;
    if (!(stat(path, &st) == 0 && S_ISDIR(st.st_mode))) return add_file(cfg, t, path, geotiff);
    DIR *d = opendir(path);
    if (!d) {
        config_error(cfg, key, "cannot read the directory %s", path);
        return -1;
    }
    char **names = NULL;
    size_t n = 0;
    struct dirent *e;
    int rc = 0;
    while ((e = readdir(d)) != NULL) {
        if (!wanted(e->d_name, geotiff)) continue;
        size_t len = strlen(e->d_name);
        char **g = realloc(names, (n + 1) * sizeof *g);
        char *full = malloc(strlen(path) + len + 2);
        if (!g || !full) {
            free(full);
            if (g) names = g;
            rc = -1;
            config_error(cfg, key, "out of memory listing %s", path);
            break;
        }
        names = g;
        sprintf(full, "%s/%s", path, e->d_name);
        names[n++] = full;
    }
    closedir(d);
    if (rc == 0 && n == 0) {
        config_error(cfg, key, "the directory %s holds no %s", path, geotiff ? "GeoTIFF (*.tif, *.tiff)" : ".hgt tile");
        rc = -1;
    }
    if (rc == 0) qsort(names, n, sizeof *names, by_name);
    for (size_t i = 0; rc == 0 && i < n; i++) rc = add_file(cfg, t, names[i], geotiff);
    for (size_t i = 0; i < n; i++) free(names[i]);
    free(names);
    return rc;
}

int terrain_build(const cli_config *cfg, chute_sim *sim)
{
    if (!terrain_cfg_active(cfg)) return 0;
    const char *key = cfg->terrain.nhgt ? "terrain.hgt" : "terrain.geotiff";
    if (!cfg->release.has_geo) {
        config_error(cfg, key,
                     "the DEM is placed by the release's position: give release.latitude_deg and "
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
        if (add_one(cfg, t, cfg->terrain.hgt[i], 0) != 0) goto done;
    for (size_t i = 0; i < cfg->terrain.ngeotiff; i++)
        if (add_one(cfg, t, cfg->terrain.geotiff[i], 1) != 0) goto done;
    if (chute_sim_set_terrain(sim, t) != CHUTE_OK) {
        config_error(cfg, key, "%s", chute_sim_last_error(sim));
        goto done;
    }
    rc = 0;
done:
    chute_terrain_destroy(t); /* the simulation keeps its reference */
    return rc;
}
