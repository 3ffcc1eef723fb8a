/* Conversions and rules of the weather keys (weather_cfg.c), named by schema.c's rows. */
#ifndef CLI_WEATHER_RULES_H
#define CLI_WEATHER_RULES_H
#include "schema.h"

int rule_profile_source(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target);
int rule_profile_rows(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target);
int rule_profile_unit(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target);
int rule_profile_grib_next(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target);
int rule_profile_wind(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target);
int rule_ensemble(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target);
int rule_check_profile(cfg_walk *w, const char *key);
#endif
