/*
 * Progress of long Monte Carlo runs on stderr: done/total, rate and time left, once the run
 * has gone on for more than a second (short runs stay silent).
 *   bar    one line redrawn in place (\r, erased to its end), as wide as the terminal
 *          (TIOCGWINSZ, else $COLUMNS, else 80 columns), removed at the end;
 *   lines  a plain line every progress interval (default 10 s) and one at the end, for logs;
 *   none   nothing (--quiet).
 * The default (auto) is bar when stderr is a terminal and lines when it is not. --progress
 * and --quiet set the mode for the process (args.c); `quiet` of progress_init still wins.
 */
#ifndef CLI_PROGRESS_H
#define CLI_PROGRESS_H
#include <stddef.h>

enum { PROGRESS_AUTO = 0, PROGRESS_NONE, PROGRESS_BAR, PROGRESS_LINES };
#define PROGRESS_INTERVAL_DEFAULT_S 10.0

typedef struct progress {
    int enabled;        /* the mode in use: PROGRESS_NONE, _BAR or _LINES */
    int drawn;          /* a bar is on screen, or a line was printed */
    double t0;          /* start time, s */
    double next_line;   /* lines: when the next line is due (s since t0) */
    size_t last_done, last_total;
    char label[48];
} progress;

/* Monotonic clock, seconds: now_s(), lib/shared's (libchute's Monte Carlo driver has its copy). */
#include "now.h"

/* The process-wide mode and line interval (args.c sets them from --progress, --quiet, --progress-interval). */
void progress_set_mode(int mode);
void progress_set_interval(double seconds);
/* "none", "bar", "lines", "auto" -> PROGRESS_*; -1 for anything else. */
int progress_mode_parse(const char *s);
/* The width a bar may use on stderr: the terminal's, else $COLUMNS, else 80. */
int progress_columns(void);
/* The bar's text for a width of `columns` (at most columns - 1 characters, so that the
 * terminal never wraps it), without \r or erase: for progress_update and the tests. */
void progress_format_bar(char *buf, size_t size, int columns, const char *label, size_t done, size_t total,
                         double elapsed_s);

void progress_init(progress *p, int quiet, const char *label);
/* Callback for chute_mc_set_progress (user = progress *). Never cancels. */
int progress_update(void *user, size_t done, size_t total);
/* Removes the bar from the screen; in lines mode, prints the last line (if any was printed). */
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
