/*
 * Fingerprint of a resolved Monte Carlo run: shards, checkpoints and MPI ranks
 * carry it, and merging or resuming refuses samples of another run. It hashes everything
 * that decides the outputs except how the run is executed (threads, ranks, output dir):
 *
 *   - the library version (chute_version());
 *   - the resolved config as the tool dumps it into summary.json (config_write_json), with
 *     threads set to 0: every number, table and path the outputs are made from, samples and
 *     seed included;
 *   - the bytes of the config file itself, for the keys that dump does not show (weather,
 *     deployment): a change to the file, even to a comment, makes another fingerprint;
 *   - the library's view: sample 0 run alone (chute_mc_run_sample), all its result columns
 *     and status, bit for bit, so that a data file the config names (a GRIB forecast, a
 *     sounding) that changed under the same path is also caught.
 *
 * The hash is 128-bit (two FNV-1a 64-bit lanes over the same bytes with different offset
 * bases and a final mix): it detects accidents (another config, seed, build), it is not a
 * defence against someone forging shards.
 */
#ifndef CLI_FINGERPRINT_H
#define CLI_FINGERPRINT_H
#include <stddef.h>
#include <stdint.h>
#include <chute/chute.h>
#include "config.h"

#define FINGERPRINT_HEX 33 /* 32 hex digits and the NUL */

/* hex gets the fingerprint as 32 lower-case hex digits. 0, or -1 (printed). */
int fingerprint_compute(const cli_config *cfg, const chute_mc *mc, char hex[FINGERPRINT_HEX]);

/* FNV-1a 32-bit of n bytes: the per-record check of shard and checkpoint files. */
uint32_t fingerprint_fnv32(const void *p, size_t n);

#endif
