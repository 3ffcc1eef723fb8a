/*
 * The deployment keys (deploy_cfg.h): defaults, the `step_s: auto` conversion and the rules
 * between the keys of the stage tables, run once a table has been read (they read which
 * keys the file gave from the key marks, so key order does not matter).
 */
#include <stdio.h>
#include <string.h>
#include "config_value.h"
#include "deploy_rules.h"

const char *const deploy_stage_keys[CFG_NSTAGES] = {"drogue", "deploy", "line_stretch"};

void deploy_cfg_default(cfg_deploy *d)
{
    memset(d, 0, sizeof *d);
    d->step_auto = 1; /* step_s: auto (the keys' own defaults are the schema's, INIT) */
}

static int given(const cli_config *cfg, const char *key) { return config_find_mark(cfg, key) != NULL; }

int deploy_given(const cli_config *cfg) { return given(cfg, "deployment"); }

int deploy_trigger_of(const cli_config *cfg, int stage)
{
    char key[96];
    for (int t = 0; t < CFG_NTRIGGERS; t++) {
        snprintf(key, sizeof key, "deployment.%s.%s", deploy_stage_keys[stage], chute_trigger_kind_name(t));
        if (given(cfg, key)) return t;
    }
    return -1;
}

/* s contains sub, ignoring case. */
static int word_like(const char *s, const char *sub)
{
    size_t n = strlen(sub);
    for (; *s; s++) {
        size_t i = 0;
        while (i < n && s[i] && (s[i] | 0x20) == sub[i]) i++;
        if (i == n) return 1;
    }
    return 0;
}

int rule_step(cfg_walk *w, const cfg_key *k, const yaml_node_t *n, const char *key, void *target)
{
    (void)target;
    const char *s = n->type == YAML_SCALAR_NODE ? cv_scalar(n) : NULL;
    if (s && cv_ieq(s, "auto")) {
        if (cv_untagged(w, n, key) != 0) return -1;
        w->cfg->deploy.step_auto = 1;
        return 0;
    }
    /* A word that is no number at all (not even a NaN or an infinity, which the number
     * conversion refuses with its own message): say what the key takes. */
    double v;
    if (s && cv_decimal(s, &v) == CV_NUM_SYNTAX && !strpbrk(s, "0123456789") && !word_like(s, "nan") &&
        !word_like(s, "inf")) {
        char range[64];
        schema_bounds_text(k, range, sizeof range);
        return cv_error(w, n, key, "expected auto or a step in seconds, %s, got \"%s\"", range, s);
    }
    cfg_bounds b = schema_bounds(k);
    if (cv_number(w, n, key, &b, &w->cfg->step_s) != 0) return -1;
    w->cfg->deploy.step_auto = 0;
    return 0;
}

/* Exactly one trigger key in stage table `stage` (more than one is the schema's group rule). */
static int check_stage(cfg_walk *w, const char *key, int stage)
{
    if (deploy_trigger_of(w->cfg, stage) >= 0) return 0;
    char names[160] = "";
    for (int t = 0; t < CFG_NTRIGGERS; t++)
        snprintf(names + strlen(names), sizeof names - strlen(names), "%s%s", t ? (t + 1 < CFG_NTRIGGERS ? ", " : " or ") : "",
                 chute_trigger_kind_name(t));
    config_error(w->cfg, key, "give the trigger of the %s: one of %s", deploy_stage_keys[stage], names);
    return -1;
}

int rule_check_drogue(cfg_walk *w, const char *key)
{
    if (!given(w->cfg, "deployment.drogue.cd_area_m2") && !given(w->cfg, "deployment.drogue.c_d")) {
        config_error(w->cfg, key,
                     "give the drogue's drag area, deployment.drogue.cd_area_m2 (or its c_d with diameter_m)");
        return -1;
    }
    return check_stage(w, key, CFG_STAGE_DROGUE);
}

int rule_check_deploy(cfg_walk *w, const char *key) { return check_stage(w, key, CFG_STAGE_DEPLOY); }

int rule_check_line_stretch(cfg_walk *w, const char *key) { return check_stage(w, key, CFG_STAGE_LINE_STRETCH); }

int rule_check_reefing(cfg_walk *w, const char *key)
{
    const cfg_deploy *d = &w->cfg->deploy;
    static const char *const lists[3] = {"fractions", "fill_times_s", "disreef_after_s"};
    const cfg_numbers *v[3] = {&d->reef_fraction, &d->reef_fill_time_s, &d->reef_after_s};
    char k[96];
    for (int i = 0; i < 3; i++) {
        snprintf(k, sizeof k, "deployment.reefing.%s", lists[i]);
        if (!given(w->cfg, k)) {
            config_error(w->cfg, key, "give deployment.reefing.%s (one value per reefing stage)", lists[i]);
            return -1;
        }
        if (v[i]->n != v[0]->n) {
            config_error(w->cfg, k, "has %zu values, deployment.reefing.fractions %zu: one per reefing stage", v[i]->n,
                         v[0]->n);
            return -1;
        }
    }
    for (size_t j = 1; j < d->reef_fraction.n; j++)
        if (d->reef_fraction.v[j] < d->reef_fraction.v[j - 1]) {
            config_error(w->cfg, "deployment.reefing.fractions",
                         "fraction %zu (%g) is below fraction %zu (%g): a disreef only opens the canopy further "
                         "(stages out of order)",
                         j, d->reef_fraction.v[j], j - 1, d->reef_fraction.v[j - 1]);
            return -1;
        }
    return 0;
}

int rule_check_deployment(cfg_walk *w, const char *key)
{
    const cli_config *cfg = w->cfg;
    int ls = given(cfg, "deployment.line_stretch"), drogue = given(cfg, "deployment.drogue");
    static const char *const need_ls[] = {"deployment.deploy", "deployment.inflation", "deployment.reefing"};
    for (size_t i = 0; i < sizeof need_ls / sizeof need_ls[0]; i++)
        if (given(cfg, need_ls[i]) && !ls) {
            config_error(cfg, need_ls[i], "needs deployment.line_stretch (when the main canopy's lines stretch)");
            return -1;
        }
    if (!ls && !drogue) {
        config_error(cfg, key, "give deployment.line_stretch (when the main canopy's lines stretch) or "
                               "deployment.drogue");
        return -1;
    }
    if (given(cfg, "deployment.inflation.exponent") && !given(cfg, "deployment.inflation.fill_time_s") &&
        !given(cfg, "deployment.inflation.fill_distance")) {
        config_error(cfg, "deployment.inflation.exponent",
                     "applies to a fill: give deployment.inflation.fill_time_s or fill_distance");
        return -1;
    }
    return 0;
}
