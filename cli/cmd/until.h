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
#include <chute/chute.h>
#include "config.h"
#include "results.h"
#include "until_out.h"

/* Parses text (chute_until_parse); 0, or -1 with a message in err naming what was expected. */
int until_parse(const char *text, until_target *t, char *err, size_t size);
/* Frees what until_parse made (a t never parsed: nothing). */
void until_free(until_target *t);
/*
 * Resolves what needs the config (the zone of se(p_zone[NAME]), se(p_any)): 0, or -1 with
 * "chute mc: --until: ..." printed (a config without zones, an unknown zone name).
 */
int until_bind(until_target *t, const cli_config *cfg);
/*
 * Runs mc in blocks into r (allocated for cfg->samples, the cap) by chute_mc_run_until; on return r->n is the final N (and cfg->samples too, so that the outputs
 * are those of `--samples N`), the counts are those of samples 0 .. N-1. Returns as
 * mcexec_run does (CHUTE_OK, CHUTE_E_CANCELLED, or an error, printed).
 */
int until_run(chute_mc *mc, mc_results *r, cli_config *cfg, const until_target *t, int quiet, until_outcome *out);

#endif
