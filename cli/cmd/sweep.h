/*
 * `chute study [CONFIG] --sweep key=v1,v2,... [--sweep key2=...]`: the config's Monte Carlo
 * study at each point of a one- or two-key grid. run_sweep.c; reached from cmd_study.
 */
#ifndef CLI_SWEEP_H
#define CLI_SWEEP_H
#include "args.h"

/* Runs the sweep of o (o->nsweeps >= 1). Exit status: 0, 1 a run failed or was interrupted, 2 bad usage. */
int study_sweep(const cli_opts *o);

#endif
