/*
 * The conversions with side effects and the rules between keys that the schema's rows
 * name (schema.c): a coefficient source switching the canopy's table, files read relative
 * to the config, the bridle list, the uncertain inputs, the atmosphere model implied by its
 * keys, geographic release and target. Implemented in config_rules.c.
 */
#ifndef CLI_CONFIG_RULES_H
#define CLI_CONFIG_RULES_H
#include "schema.h"

/* Conversions (cfg_apply_fn). */
int rule_canopy_variant(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target);
int rule_canopy_coefficients(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target);
int rule_canopy_csv(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target);
int rule_bridles(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target);
int rule_atmosphere_table(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target);
int rule_atmosphere_csv(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target);
int rule_wind_mean(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target);
int rule_input(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target);

/* Rules run once a table has been read (cfg_check_fn). */
int rule_check_payload(cfg_walk *w, const char *key);
int rule_check_payload_coefficients(cfg_walk *w, const char *key);
int rule_check_atmosphere(cfg_walk *w, const char *key);
int rule_check_release(cfg_walk *w, const char *key);
int rule_check_target(cfg_walk *w, const char *key);
/* The whole file: geographic target, default target, release above the ground. */
int rule_check_file(cfg_walk *w, const char *key);

#endif
