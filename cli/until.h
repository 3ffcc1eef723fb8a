/*
 * `chute mc --until "se(STAT) < VALUE [m]"`: a run in blocks that stops once the standard
 * error of a statistic of the landings is below a target, or at the sample cap (--samples).
 * Sample i is a pure function of (seed, i) and chute_mc_run_range gives the bits of a whole
 * run, so the result is that of a fixed-N run of the final N, to the bit.
 */
#ifndef CLI_UNTIL_H
#define CLI_UNTIL_H
#include <stddef.h>
#include <stdio.h>
#include <chute/chute.h>
#include "config.h"
#include "results.h"

typedef struct until_target {
    int stat;          /* index in until.c's table of statistics */
    double target;     /* the se must be below this */
    int inclusive;     /* "<=" */
} until_target;

typedef struct until_outcome {
    int met;                  /* the target was met (else the cap, or an interrupt, stopped it) */
    size_t n;                 /* samples run: the final N */
    double se, value;         /* the statistic and its se at N (NaN with fewer than 2 landings) */
    size_t prev_n;            /* the previous check (0 if none) and its se */
    double prev_se;
    size_t blocks;
} until_outcome;

/* Parses text; 0, or -1 with a message in err naming what was expected. */
int until_parse(const char *text, until_target *t, char *err, size_t size);
/* "se(cep) < 1 m" as it will be printed. */
void until_describe(const until_target *t, char *buf, size_t size);
/*
 * Runs mc in blocks into r (allocated for cfg->samples, the cap), each block's columns bound
 * at its offset; on return r->n is the final N (and cfg->samples too, so that the outputs
 * are those of `--samples N`), the counts are those of samples 0 .. N-1. Returns as
 * mcexec_run does (CHUTE_OK, CHUTE_E_CANCELLED, or an error, printed).
 */
int until_run(chute_mc *mc, mc_results *r, cli_config *cfg, const until_target *t, int quiet, until_outcome *out);
/* The line printed after the run. */
void until_report(FILE *f, const until_target *t, const until_outcome *o);

#endif
