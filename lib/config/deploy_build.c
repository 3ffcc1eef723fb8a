/*
 * The deployment keys into the library (deploy_rules.h): the stage sequence, inflation,
 * reefing and drogue of the base simulation, the step control of the Monte Carlo run, and
 * one descent run as `chute mc` runs each sample. A library refusal is reported under the
 * key that fed it; the triggers that can never fire in this descent (an altitude at or below
 * the ground, a time after the time limit) are refused here, before anything runs.
 */
#include <stdio.h>
#include <string.h>
#include "deploy_rules.h"

/* The library's stage kinds of the three stage tables. */
static const int stage_kind[CFG_NSTAGES] = {CHUTE_STAGE_DROGUE, CHUTE_STAGE_DEPLOY, CHUTE_STAGE_LINE_STRETCH};

static int given(const cli_config *cfg, const char *key) { return config_find_mark(cfg, key) != NULL; }

static int fill(const cli_config *cfg, chute_sim *sim)
{
    const cfg_deploy *d = &cfg->deploy;
    int kind = CHUTE_FILL_INSTANT;
    double value = 0.0;
    const char *key = "deployment.inflation";
    if (given(cfg, "deployment.inflation.fill_time_s"))
        kind = CHUTE_FILL_TIME, value = d->fill_time_s, key = "deployment.inflation.fill_time_s";
    else if (given(cfg, "deployment.inflation.fill_distance"))
        kind = CHUTE_FILL_DISTANCE, value = d->fill_distance, key = "deployment.inflation.fill_distance";
    if (chute_sim_set_inflation(sim, kind, value, d->exponent) != CHUTE_OK) {
        config_error(cfg, key, "%s", chute_sim_last_error(sim));
        return -1;
    }
    if (d->reef_fraction.n &&
        chute_sim_set_reefing(sim, d->reef_fraction.n, d->reef_fraction.v, d->reef_fill_time_s.v) != CHUTE_OK) {
        config_error(cfg, "deployment.reefing.fractions", "%s", chute_sim_last_error(sim));
        return -1;
    }
    return 0;
}

/* A trigger of this descent that can never fire: refused under its key. */
static int check_reachable(const cli_config *cfg, const char *key, int trigger, double value)
{
    if (trigger == CHUTE_TRIGGER_ALTITUDE && !(value > cfg->release.ground_altitude_m)) {
        config_error(cfg, key, "%g m is not above the ground (release.ground_altitude_m = %g m): the payload lands "
                               "first, the stage can never fire",
                     value, cfg->release.ground_altitude_m);
        return -1;
    }
    if (trigger == CHUTE_TRIGGER_TIME && !(value < cfg->time_limit_s)) {
        config_error(cfg, key, "%g s is not before time_limit_s = %g s: the stage can never fire", value,
                     cfg->time_limit_s);
        return -1;
    }
    return 0;
}

int deploy_build_sim(const cli_config *cfg, chute_sim *sim)
{
    if (!deploy_given(cfg)) return 0;
    const cfg_deploy *d = &cfg->deploy;
    if (given(cfg, "deployment.drogue") &&
        chute_sim_set_drogue(sim, d->drogue_cd_area_m2, d->drogue_fill_time_s, d->drogue_attach_m) != CHUTE_OK) {
        config_error(cfg, "deployment.drogue", "%s", chute_sim_last_error(sim));
        return -1;
    }
    if (fill(cfg, sim) != 0) return -1;
    char key[96];
    for (int s = 0; s < CFG_NSTAGES; s++) {
        int t = deploy_trigger_of(cfg, s);
        if (t < 0) continue;
        snprintf(key, sizeof key, "deployment.%s.%s", deploy_stage_keys[s], chute_trigger_kind_name(t));
        double v = d->trigger[s][t];
        if (check_reachable(cfg, key, t, v) != 0) return -1;
        if (chute_sim_add_stage(sim, stage_kind[s], t, v) != CHUTE_OK) {
            config_error(cfg, key, "%s", chute_sim_last_error(sim));
            return -1;
        }
    }
    for (size_t k = 0; k < d->reef_after_s.n; k++)
        if (chute_sim_add_stage(sim, CHUTE_STAGE_DISREEF, CHUTE_TRIGGER_AFTER_PREVIOUS, d->reef_after_s.v[k]) !=
            CHUTE_OK) {
            config_error(cfg, "deployment.reefing.disreef_after_s", "%s", chute_sim_last_error(sim));
            return -1;
        }
    return 0;
}

int deploy_step(const cli_config *cfg, const chute_sim *sim, double *dt)
{
    *dt = cfg->step_s;
    if (cfg->deploy.step_auto && chute_sim_get_auto_step(sim, dt) != CHUTE_OK) {
        config_error(cfg, "step_s", "auto: no stable step can be estimated for this system; give step_s in seconds");
        return -1;
    }
    /* The library refuses a run whose time limit needs more than max_steps steps: said here. */
    double steps = cfg->time_limit_s / *dt;
    if (cfg->deploy.step_auto && steps > (double)cfg->max_steps) {
        config_error(cfg, "step_s", "auto is %g s for this system: time_limit_s / step = %g / %g = %.3g steps exceeds "
                                    "max_steps = %llu (raise max_steps or lower time_limit_s)",
                     *dt, cfg->time_limit_s, *dt, steps, (unsigned long long)cfg->max_steps);
        return -1;
    }
    return 0;
}

int deploy_build_mc(const cli_config *cfg, chute_mc *mc)
{
    if (chute_mc_set_auto_step(mc, cfg->deploy.step_auto) != CHUTE_OK ||
        chute_mc_set_retries(mc, cfg->deploy.retries) != CHUTE_OK) {
        config_error(cfg, "step_retries", "%s", chute_mc_last_error(mc));
        return -1;
    }
    return 0;
}

int deploy_run(const cli_config *cfg, chute_sim *sim, double *dt_used)
{
    return chute_sim_run_to_landing_retry(sim, cfg->deploy.step_auto ? CHUTE_STEP_AUTO : cfg->step_s,
                                          cfg->time_limit_s, cfg->deploy.retries, dt_used);
}
