/*
 * The deployment keys (deploy_cfg.h): conversions and rules named by schema.c's rows
 * (deploy_cfg.c), and what they set in the library handles (deploy_build.c, called by
 * build.c). Every function that can fail returns 0, or -1 after printing
 * "file:line:col: key: message".
 */
#ifndef CLI_DEPLOY_RULES_H
#define CLI_DEPLOY_RULES_H
#include <chute/chute.h>
#include "schema.h"

/* Table keys of the stages ("drogue", "deploy", "line_stretch"). */
extern const char *const deploy_stage_keys[CFG_NSTAGES];

/* step_s: `auto` or a number within the library's bounds of "sim.step_s". */
int rule_step(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target);
/* A stage table: exactly one trigger key (and, for the drogue, its drag area). */
int rule_check_drogue(cfg_walk *w, const char *key);
int rule_check_deploy(cfg_walk *w, const char *key);
int rule_check_line_stretch(cfg_walk *w, const char *key);
/* The reefing lists: one length, fractions non-decreasing; a line stretch to reef after. */
int rule_check_reefing(cfg_walk *w, const char *key);
/* The whole deployment table: a line stretch or a drogue to begin with. */
int rule_check_deployment(cfg_walk *w, const char *key);

/* The deployment table was given (then the descent starts with the canopy packed). */
int deploy_given(const cli_config *cfg);
/* The trigger key given in stage table s (its chute_trigger_kind), or -1. */
int deploy_trigger_of(const cli_config *cfg, int stage);

/* deploy_build.c: the stages, inflation, reefing and drogue into the base simulation (after
 * its initial state), with every trigger checked against the ground and the time limit. */
int deploy_build_sim(const cli_config *cfg, chute_sim *sim);
/* The step of a run: the auto step of the base simulation, or step_s; checks the step budget. */
int deploy_step(const cli_config *cfg, const chute_sim *sim, double *dt);
/* Step mode and retries into the Monte Carlo run. */
int deploy_build_mc(const cli_config *cfg, chute_mc *mc);
/* One descent as `chute mc` runs each sample: auto step or step_s, with the retries. */
int deploy_run(const cli_config *cfg, chute_sim *sim, double *dt_used);
#endif
