/*
 * Progress bar on stderr for long Monte Carlo runs: done/total, rate and time left.
 * Shown only when stderr is a terminal, not --quiet, and the run has gone on for more
 * than a second (short runs stay silent).
 */
#ifndef CLI_PROGRESS_H
#define CLI_PROGRESS_H
#include <stddef.h>

typedef struct progress {
    int enabled;        /* terminal and not quiet */
    int drawn;          /* a bar is on screen */
    double t0;          /* start time, s */
    char label[48];
} progress;

/* Monotonic clock, seconds. */
double now_s(void);

void progress_init(progress *p, int quiet, const char *label);
/* Callback for chute_mc_set_progress (user = progress *). Never cancels. */
int progress_update(void *user, size_t done, size_t total);
/* Removes the bar from the screen. */
void progress_finish(progress *p);

/* A bar over several runs of the library: `done` of the current run counts after `before`
 * samples of the earlier ones, of `total` in all (runs in blocks, streamed runs). */
typedef struct progress_offset {
    progress *prog;
    size_t before, total;
} progress_offset;
/* A chute_mc_progress_fn for a progress_offset (user). */
int progress_offset_update(void *user, size_t done, size_t total);

#endif
