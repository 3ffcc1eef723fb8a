/*
 * Limits on what one command may ask of the machine, checked before anything is allocated
 * (docs/reliability.md, "CLI: input and size limits"): the memory of a Monte Carlo run's
 * result arrays, and the rows of a profile printed by `chute atmosphere` / `chute wind`.
 */
#ifndef CLI_LIMITS_H
#define CLI_LIMITS_H
#include <stddef.h>
#include <stdint.h>
#include "config.h"

/* Most rows `chute atmosphere` and `chute wind` print. */
#define LIMIT_PROFILE_ROWS 10000000.0

/* The default memory limit: half the physical memory (sysconf), or 4 GiB if unknown; *what (may be NULL) says which. */
uint64_t limit_default_memory(const char **what);
/*
 * "64M", "2G", "1.5T", "123456" (bytes; K, M, G, T are powers of 1024, an optional B or iB
 * after them). 0 or -1 (not a size, or 0).
 */
int limit_parse_size(const char *text, uint64_t *bytes);
/* "1.5 GiB" */
void limit_size_text(double bytes, char *buf, size_t size);
/*
 * Refuses a run whose arrays (bytes_per_sample per sample, for cfg->samples samples) would
 * exceed limit (0 = the default), naming the samples key or option. 0, or -1 (printed).
 */
int limit_check_memory(const cli_config *cfg, double bytes_per_sample, uint64_t limit);

#endif
