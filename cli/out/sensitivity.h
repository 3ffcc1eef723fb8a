/*
 * `chute sensitivity`: the result of a study (run_sensitivity.c) and its outputs
 * (sensitivity_out.c: the printed table, sensitivity.json, sensitivity.svg).
 */
#ifndef CLI_SENSITIVITY_H
#define CLI_SENSITIVITY_H
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* Outputs: landing x, landing y, radial miss from the target, and with zones in the config
 * whether the landing is inside any of them (0 or 1: its Sobol indices split P(in zone)'s
 * variance p (1 - p) among the inputs). s->nout of them are used. */
#define SENS_NOUT 4
#define SENS_IN_ZONE 3
#define SENS_MAX_GROUPS 32

enum { SENS_SOBOL = 0, SENS_SRC = 1 };

typedef struct sens_group {
    const char *name;       /* an input's library name, or "gusts" */
    int zero_spread;        /* given in the config with no spread: its indices are 0, nothing run */
    int regressed;          /* SRC: a column of the fit (the gusts are not) */
    /* Sobol: first-order and total index and their standard errors; SRC: src in first. */
    double first[SENS_NOUT], first_se[SENS_NOUT], total[SENS_NOUT], total_se[SENS_NOUT];
} sens_group;

typedef struct sens_study {
    int method;
    size_t samples;         /* N: rows of each matrix */
    size_t rows;            /* rows where every matrix's sample landed (the estimator's n) */
    size_t descents;        /* samples run: (k + 2) N for Sobol, N for SRC */
    uint64_t seed_a, seed_b;
    double target[2];
    int nout;               /* 3, or 4 with the in-zone output */
    size_t nzones;          /* the config's zones (the in-zone output: inside any of them) */
    const struct cfg_zone *zones;
    int ngroups;
    sens_group g[SENS_MAX_GROUPS];
    int ok[SENS_NOUT];      /* the estimator gave indices (not a constant output) */
    double mean[SENS_NOUT], variance[SENS_NOUT];
    double r2[SENS_NOUT];   /* SRC: the linear fit's R^2 */
    double wall_s;
    const char *desc;       /* config description for titles */
} sens_study;

extern const char *const sens_output_names[SENS_NOUT]; /* "x_m", "y_m", "miss_m", "in_zone" */

void sens_print_table(FILE *f, const sens_study *s);
void sens_write_json(FILE *f, const void *study);
void sens_write_svg(FILE *f, const void *study);

#endif
