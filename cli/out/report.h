/*
 * The Monte Carlo report: landings.csv, summary.json, convergence.csv and the one-screen
 * text summary printed at the end of a run.
 */
#ifndef CLI_REPORT_H
#define CLI_REPORT_H
#include <stdio.h>
#include "config.h"
#include "geo.h"
#include "outfile.h"
#include "json.h"
#include "results.h"
#include "until_out.h"

typedef struct run_info {
    const char *command;    /* "mc" */
    int threads;            /* worker threads actually used */
    int run_status;         /* chute_mc_run's return */
    /* The command line's --set options, "key=value" as given (summary.json lists them). */
    const char *const *sets;
    size_t nsets;
    const until_target *until;       /* --until, parsed and bound (NULL without) */
    const until_outcome *until_out;  /* its outcome */
    const chute_sim *nominal;        /* the base simulation, flown for nominal.csv (NULL: none) */
    /* Writes summary.json's "stability" object: the command layer's linear-stability check
     * (cmd/stability.h, stability_json_last); NULL: none. */
    void (*stability_json)(json_w *w);
} run_info;

/* One row per sample that ran (not_run rows are left out); lat/lon columns when geo != NULL. */
void report_landings_csv(FILE *f, const mc_results *r, const geo_origin *geo);
/* The same file in pieces (a streamed run, stream.h): the header line, then r's rows with
 * indices index0 + i (r holds a block of the run). */
void report_landings_header(FILE *f, const mc_results *r, const geo_origin *geo);
void report_landings_rows(FILE *f, const mc_results *r, const geo_origin *geo, size_t index0);
void report_summary_json(FILE *f, const mc_results *r, const cli_config *cfg, const run_info *info,
                         const geo_origin *geo);
void report_convergence_csv(FILE *f, const mc_results *r);
/* The config varies at least one uncertain input (cfg->inputs): inputs.csv is written. */
int report_has_inputs(const cli_config *cfg);
/* inputs.csv: index, then each varied input's value for the sample (chute_mc_sample_inputs),
 * one row per row of landings.csv (the samples that ran, in index order). */
void report_inputs_csv(FILE *f, const mc_results *r, const cli_config *cfg, const chute_mc *mc);
void report_text(FILE *f, const mc_results *r, const cli_config *cfg, const run_info *info, const out_dir *out);

/* The "stream" object of summary.json (nothing for a run in memory: r->stream NULL). */
void stream_json(json_w *w, const mc_results *r);

/* Prints a double as %.17g, or nothing for NaN/inf (an empty CSV field). */
void report_csv_number(FILE *f, double v);

#endif
