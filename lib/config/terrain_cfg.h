/* The terrain keys (terrain_cfg.c). */
#ifndef CLI_TERRAIN_CFG_H
#define CLI_TERRAIN_CFG_H
#include "schema.h"
#include "chute/chute.h"

/* terrain.hgt: a path or a list of paths (files or directories), relative to the config. */
int rule_terrain_hgt(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target);
/* terrain.geotiff: the same for GDAL rasters; refused where it is given in a build without
 * the GDAL component, saying how to build it. */
int rule_terrain_geotiff(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target);
void terrain_cfg_free(cli_config *cfg);
/* Whether the config lands on a DEM (terrain.hgt or terrain.geotiff). */
int terrain_cfg_active(const cli_config *cfg);
/* Loads the tiles and lands the simulation on them (nothing without terrain.hgt or terrain.geotiff). 0, or -1
 * after a message naming the key. */
int terrain_build(const cli_config *cfg, chute_sim *sim);
#endif
