/*
 * `chute mc --until`: the parsed criterion and the run's outcome, and the outputs that
 * report them (cli/out/until_out.c). Parsing, binding and the run are cli/cmd/until.h.
 */
#ifndef CLI_UNTIL_OUT_H
#define CLI_UNTIL_OUT_H
#include <stddef.h>
#include <stdio.h>
#include <chute/chute.h>
#include "json.h"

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

/* The statistic's name ("cep", "p_zone"), and whether it is a P(in zone). */
const char *until_stat_name(const until_target *t);
int until_is_zone(const until_target *t);
/* "se(cep) < 1 m" as it will be printed. */
void until_describe(const until_target *t, char *buf, size_t size);
/* summary.json's "until": {expression, statistic, zone, target, inclusive, met, samples, cap, value, se, ...}. */
void until_json(json_w *w, const until_target *t, const until_outcome *o);
/* The line printed after the run. */
void until_report(FILE *f, const until_target *t, const until_outcome *o);

#endif
