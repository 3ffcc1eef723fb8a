/*
 * `chute mc --until`: the command's glue to the library's stop-on-convergence run
 * (include/chute/plan.h, lib/plan/plan_until.c, where the statistics and their standard errors
 * are described): the zone named by p_zone[NAME] found in the config, the result arrays
 * bound, the progress bar and Ctrl-C. summary.json's "until" entry and the printed line are
 * cli/out/until_out.c.
 */
#include "until.h"
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "interrupt.h"
#include "plan_rules.h"
#include "progress.h"
#include "zone.h"

int until_parse(const char *text, until_target *t, char *err, size_t size)
{
    memset(t, 0, sizeof *t);
    if (chute_until_create(&t->u, err, size) != CHUTE_OK) return -1;
    if (chute_until_parse(t->u, text) != CHUTE_OK) {
        snprintf(err, size, "%s", chute_until_last_error(t->u));
        until_free(t);
        return -1;
    }
    double target;
    int inclusive;
    chute_until_get_criterion(t->u, &t->stat, &target, &inclusive);
    chute_until_get_zone_name(t->u, t->zone_name, sizeof t->zone_name);
    return 0;
}

void until_free(until_target *t)
{
    chute_until_destroy(t->u);
    t->u = NULL;
}


int until_bind(until_target *t, const cli_config *cfg)
{
    t->bound = 1;
    if (!until_is_zone(t)) return 0;
    char d[160];
    until_describe(t, d, sizeof d);
    const size_t nz = cfg->plan.nzones;
    if (nz == 0) {
        fprintf(stderr, "chute mc: --until: %s: the config has no drop zone (give one under zones:)\n", d);
        return -1;
    }
    if (t->stat == CHUTE_UNTIL_P_ANY) {
        t->zone = -1;
        snprintf(t->zone_label, sizeof t->zone_label, "any");
        return 0;
    }
    char name[96];
    int found = -1;
    for (size_t i = 0; i < nz && found < 0; i++)
        if (!t->zone_name[0] || strcmp(plan_zone_name(cfg, i, name, sizeof name), t->zone_name) == 0) found = (int)i;
    char *end = NULL;
    unsigned long idx = isdigit((unsigned char)t->zone_name[0]) ? strtoul(t->zone_name, &end, 10) : nz;
    if (found < 0 && idx < nz && *end == '\0') found = (int)idx;
    if (found >= 0) {
        t->zone = found;
        plan_zone_name(cfg, (size_t)found, t->zone_label, sizeof t->zone_label);
        return 0;
    }
    fprintf(stderr, "chute mc: --until: %s: no zone '%s' in the config (its zones:", d, t->zone_name);
    for (size_t i = 0; i < nz; i++) fprintf(stderr, "%s '%s'", i ? "," : "", plan_zone_name(cfg, i, name, sizeof name));
    fprintf(stderr, "; or an index 0 .. %zu)\n", nz - 1);
    return -1;
}


/* Every column of r bound (sample i to index i). */
static int bind_all(mc_results *r, chute_mc *mc)
{
    struct { int column; double *buffer; } cols[] = {
        {CHUTE_MC_LAND_X, r->x}, {CHUTE_MC_LAND_Y, r->y}, {CHUTE_MC_LAND_TIME, r->t},
        {CHUTE_MC_IMPACT_SPEED, r->speed}, {CHUTE_MC_MAX_ALPHA, r->alpha},
        {CHUTE_MC_STEP, r->step}, {CHUTE_MC_T_DROGUE, r->t_drogue}, {CHUTE_MC_T_DEPLOY, r->t_deploy},
        {CHUTE_MC_T_LINE_STRETCH, r->t_ls}, {CHUTE_MC_T_FULL_OPEN, r->t_full}, {CHUTE_MC_MAX_RISER_TENSION, r->riser},
        {CHUTE_MC_LAND_Z, r->land_z}, {CHUTE_MC_LAND_SLOPE, r->land_slope},
        {CHUTE_MC_LAND_LAT, r->lat}, {CHUTE_MC_LAND_LON, r->lon},
    };
    for (size_t i = 0; i < sizeof cols / sizeof cols[0]; i++)
        if (chute_mc_bind_column(mc, cols[i].column, cols[i].buffer, r->n, 1) != CHUTE_OK) return -1;
    return chute_mc_bind_status(mc, r->status, r->n, 1) == CHUTE_OK ? 0 : -1;
}

int until_run(chute_mc *mc, mc_results *r, cli_config *cfg, const until_target *t, int quiet, until_outcome *out)
{
    memset(out, 0, sizeof *out);
    out->se = out->value = out->prev_se = NAN;
    const size_t cap = r->n;
    out->cap = cap;
    until_target bound = *t; /* a caller that did not bind it: bound here (refused before any sample) */
    if (!bound.bound && until_bind(&bound, cfg) != 0) return CHUTE_E_INVALID_ARG;
    t = &bound;
    /* The zones (copied by the library) and the target point cep_target is about. */
    const size_t nz = cfg->plan.nzones;
    chute_zone *zones = nz ? malloc(nz * sizeof *zones) : NULL;
    if (nz && !zones) {
        fprintf(stderr, "chute: out of memory for %zu samples\n", cap);
        return CHUTE_E_NOMEM;
    }
    for (size_t i = 0; i < nz; i++)
        zones[i].n = cfg->plan.zones[i].n, zones[i].x = cfg->plan.zones[i].x, zones[i].y = cfg->plan.zones[i].y;
    int rc = chute_until_set_zones(t->u, zones, nz, t->zone < 0 ? CHUTE_ZONE_ANY : (size_t)t->zone);
    free(zones);
    if (rc == CHUTE_OK) rc = chute_until_set_target_point(t->u, cfg->target.x_m, cfg->target.y_m);
    if (rc != CHUTE_OK) {
        fprintf(stderr, "chute mc: --until: %s\n", chute_until_last_error(t->u));
        return rc;
    }
    if (bind_all(r, mc) != 0) {
        fprintf(stderr, "chute: binding the result columns failed: %s\n", chute_mc_last_error(mc));
        return CHUTE_E_INVALID_ARG;
    }
    progress prog;
    progress_init(&prog, quiet, "mc --until ");
    chute_mc_set_progress(mc, progress_update, &prog, 0.2);
    interrupt_install();
    interrupt_watch(mc);
    const double t0 = now_s();
    rc = chute_mc_run_until(mc, t->u);
    r->wall_s = now_s() - t0;
    interrupt_watch(NULL);
    progress_finish(&prog);
    chute_mc_set_progress(mc, NULL, NULL, 0.2);
    chute_until_get_outcome(t->u, &out->met, &out->n, &out->value, &out->se);
    chute_until_get_previous(t->u, &out->prev_n, &out->prev_se, &out->blocks);
    r->cancelled = rc == CHUTE_E_CANCELLED;
    if (rc != CHUTE_OK && rc != CHUTE_E_CANCELLED) {
        fprintf(stderr, "chute: the Monte Carlo run failed: %s\n", chute_mc_last_error(mc));
        return rc;
    }
    /* The run is now the fixed-N run of the final N (the library set mc's samples): r's arrays and counts too. */
    const size_t n = out->n;
    r->n = n;
    cfg->samples = n;
    memset(r->by_status, 0, r->nstatus * sizeof *r->by_status);
    for (size_t i = 0; i < n; i++)
        if (r->status[i] >= 0 && (size_t)r->status[i] < r->nstatus) r->by_status[r->status[i]]++;
    r->ok = r->by_status[CHUTE_SAMPLE_OK];
    r->finished = n - r->by_status[CHUTE_SAMPLE_NOT_RUN];
    r->failed = r->finished - r->ok;
    return rc;
}
