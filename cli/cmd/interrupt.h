/*
 * Ctrl-C, SIGTERM and SIGHUP: the first one asks the running Monte Carlo run or descent to
 * stop (chute_mc_cancel and chute_sim_interrupt are async-signal-safe), so that what is
 * already finished can still be written; a signal that comes before the run (while the config
 * is read, the model built, the arrays allocated) stops the command before it creates any
 * file. A second one removes the temporaries being written and ends the program by that
 * signal (its default action). Exit status after the first: 1 (docs/cli.md).
 */
#ifndef CLI_INTERRUPT_H
#define CLI_INTERRUPT_H
#include <chute/chute.h>

/* Installs the handlers for SIGINT, SIGTERM, SIGHUP (idempotent). Called at a command's start. */
void interrupt_install(void);
/* The run a signal should cancel (NULL: none). */
void interrupt_watch(chute_mc *mc);
/* The single descent a signal should stop (chute_sim_interrupt; NULL: none). */
void interrupt_watch_sim(chute_sim *sim);
/* Non-zero once one of the signals was received. */
int interrupt_requested(void);
/* "SIGINT", "SIGTERM", "SIGHUP" for the signal received ("" if none). */
const char *interrupt_name(void);
/*
 * If a signal came: prints "chute CMD: interrupted (SIGTERM) before the run started: nothing
 * written" and returns 1; else 0. For the phases before anything is written.
 */
int interrupt_before_run(const char *cmd);

#endif
