/*
 * The deployment keys of the config: the stage sequence (`deployment.drogue`,
 * `.deploy`, `.line_stretch`, each with one trigger key), the inflation and the reefing of
 * the main canopy, and the step control (`step_s: auto`, `step_retries`). The rows are in
 * schema.c; their conversions and rules in deploy_cfg.c; what they set in the library in
 * deploy_build.c. Included by config.h (after cfg_numbers), which embeds cfg_deploy in
 * cli_config: include config.h, not this file; the functions are in deploy_rules.h.
 */
#ifndef CLI_DEPLOY_CFG_H
#define CLI_DEPLOY_CFG_H

/* The stages a config can name, in their order (the library's chute_stage_kind order). */
enum { CFG_STAGE_DROGUE = 0, CFG_STAGE_DEPLOY, CFG_STAGE_LINE_STRETCH, CFG_NSTAGES };
/* Trigger keys of a stage table: the library's chute_trigger_kind names, in its order. */
#define CFG_NTRIGGERS 6

typedef struct cfg_deploy {
    /* One value per trigger key of each stage table; which one the file gave is in the key
     * marks ("deployment.deploy.height_m"). */
    double trigger[CFG_NSTAGES][CFG_NTRIGGERS];
    double drogue_cd_area_m2, drogue_fill_time_s, drogue_attach_m[3];
    double drogue_c_d, drogue_diameter_m; /* the drag area as C_D and a diameter (canopy_cfg.c) */
    double fill_time_s, fill_distance, exponent;
    cfg_numbers reef_fraction, reef_fill_time_s, reef_after_s;
    int step_auto;   /* step_s: auto (default) */
    int retries;     /* step_retries */
} cfg_deploy;

void deploy_cfg_default(cfg_deploy *d);
#endif
