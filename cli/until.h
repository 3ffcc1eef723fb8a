/*
 * `chute mc --until "se(STAT) < VALUE [m]"`: a run in blocks that stops once the standard
 * error of a statistic of the landings is below a target, or at the sample cap (--samples).
 * Sample i is a pure function of (seed, i) and chute_mc_run_range gives the bits of a whole
 * run, so the result is that of a fixed-N run of the final N, to the bit. The criterion and
 * the run are the library's (chute_until, chute_mc_run_until); this is the command's glue.
 */
#ifndef CLI_UNTIL_H
#define CLI_UNTIL_H
#include <stddef.h>
#include <stdio.h>
#include <chute/chute.h>
#include "config.h"
#include "json.h"
#include "results.h"

typedef struct until_target {
    chute_until *u;    /* the criterion, parsed by the library (until_free) */
    int stat;          /* chute_until_statistic */
    char zone_name[96];/* p_zone[NAME] as given ("" for p_zone, p_any) */
    int zone;          /* the zone of a P(in zone) statistic, once bound: its index, -1 any zone */
    int bound;         /* until_bind ran (needed by the zone statistics) */
    char zone_label[96]; /* the bound zone's name ("any" for p_any) */
} until_target;

typedef struct until_outcome {
    int met;                  /* the target was met (else the cap, or an interrupt, stopped it) */
    size_t n;                 /* samples run: the final N */
    double se, value;         /* the statistic and its se at N (NaN with fewer than 2 landings) */
    size_t prev_n;            /* the previous check (0 if none) and its se */
    double prev_se;
    size_t blocks;
    size_t cap;               /* the sample cap (--samples) */
} until_outcome;

/* Parses text (chute_until_parse); 0, or -1 with a message in err naming what was expected. */
int until_parse(const char *text, until_target *t, char *err, size_t size);
/* Frees what until_parse made (a t never parsed: nothing). */
void until_free(until_target *t);
/*
 * Resolves what needs the config (the zone of se(p_zone[NAME]), se(p_any)): 0, or -1 with
 * "chute mc: --until: ..." printed (a config without zones, an unknown zone name).
 */
int until_bind(until_target *t, const cli_config *cfg);
/* The statistic's name ("cep", "p_zone"), and whether it is a P(in zone). */
const char *until_stat_name(const until_target *t);
int until_is_zone(const until_target *t);
/* "se(cep) < 1 m" as it will be printed. */
void until_describe(const until_target *t, char *buf, size_t size);
/*
 * Runs mc in blocks into r (allocated for cfg->samples, the cap) by chute_mc_run_until; on return r->n is the final N (and cfg->samples too, so that the outputs
 * are those of `--samples N`), the counts are those of samples 0 .. N-1. Returns as
 * mcexec_run does (CHUTE_OK, CHUTE_E_CANCELLED, or an error, printed).
 */
int until_run(chute_mc *mc, mc_results *r, cli_config *cfg, const until_target *t, int quiet, until_outcome *out);
/* summary.json's "until": {expression, statistic, zone, target, inclusive, met, samples, cap, value, se, ...}. */
void until_json(json_w *w, const until_target *t, const until_outcome *o);
/* The line printed after the run. */
void until_report(FILE *f, const until_target *t, const until_outcome *o);

#endif
