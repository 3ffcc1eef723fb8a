/*
 * The planning keys (plan_cfg.h): conversions and rules named by schema.c's rows, and the
 * resolution of the zones into simulation x/y once the whole file (and so the release's
 * geographic position) is known. Every function that can fail returns 0, or -1 after
 * printing "file:line:col: key: message".
 */
#ifndef CLI_PLAN_RULES_H
#define CLI_PLAN_RULES_H
#include "schema.h"

/* zones: a list of polygons {name, points_m | points_deg}. */
int rule_zones(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target);
/* carp: the zone index within the zones. */
int rule_check_carp(cfg_walk *w, const char *key);
/* After the whole file: every zone in x/y, >= 3 vertices and a non-degenerate area. */
int plan_resolve(cli_config *cfg);
/* Name of zone i for output ("DZ north", or "zone 1"). */
const char *plan_zone_name(const cli_config *cfg, size_t i, char *buf, size_t size);

#endif
