/*
 * `chute study`: the paper's Table 3 grid on reference case P. Canopies T1, T2, T3 under the
 * 2-D gust at psi = 4, 6, 8, 10, 12 m/s, plus the 3-D gust at psi = 8 (the paper's Fig. 15),
 * each beside the paper's standard deviation and the "perfect drift" estimate.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "args.h"
#include "build.h"
#include "commands.h"
#include "drift.h"
#include "figures.h"
#include "interrupt.h"
#include "json.h"
#include "limits.h"
#include "mcexec.h"
#include "outfile.h"
#include "progress.h"
#include "report.h"
#include "sweep.h"

#define NPSI 5
#define NVAR 3
#define NRUNS (NVAR * (NPSI + 1))

static const double psis[NPSI] = {4, 6, 8, 10, 12};
/* Paper, Table 3: standard deviation of the landing x (m), 2-D gust, by canopy and psi. */
static const double paper[NVAR][NPSI] = {
    {12.069, 18.027, 24.192, 29.870, 36.298},
    {12.406, 18.390, 24.483, 30.324, 36.562},
    {35.256, 24.570, 26.873, 32.546, 37.997},
};

static void usage(FILE *f)
{
    char samples[32];
    args_key_default("samples", samples, sizeof samples);
    fprintf(f,
          "usage: chute study [--samples N] [--out DIR] [--seed S] [--threads T] [--quiet] [--memory-limit SIZE]\n"
          "       chute study [CONFIG] --sweep KEY=V1,V2,... [--sweep KEY2=...] [--set KEY=VALUE]... [options]\n"
          "\n"
          "With --sweep: the config's Monte Carlo study (CONFIG, default case P, then --set) at every\n"
          "value of KEY (YAML flow values, or LO:HI:N for N evenly spaced numbers); two --sweep give a\n"
          "grid. Each point is what `chute mc CONFIG --set KEY=V` runs. Writes study.csv, study.json\n"
          "(per point: the values, counts, fraction ok, mean, std, CEP) and study.svg (std x, std y and\n"
          "CEP against the first key, one line per value of the second) and report.html into DIR\n"
          "(default chute-study).\n"
          "\n"
          "Without --sweep:\n"
          "The paper's Table 3 grid on reference case P: canopies T1, T2, T3 under the 2-D gust at\n"
          "psi = 4, 6, 8, 10, 12 m/s, plus the 3-D gust at psi = 8; N samples per point (default %s).\n"
          "Prints std(x) beside the paper's value and the perfect-drift estimate\n"
          "  psi/sqrt(12) * sqrt(sum over the gust zones crossed of (d_l / v_descent(z))^2),\n"
          "  v_descent(z) = sqrt(2 m_total g / (rho(z) (C_T(0) S0 + C_D A_payload)))\n"
          "with the canopy's own C_T(0) and S0 = pi D0^2 / 4\n"
          "(divided by sqrt(2) for the 3-D gust, whose x component has half the variance).\n"
          "Writes study.csv, study.json, fig15-scatter.svg (3-D psi 8 landings, one colour per canopy)\n"
          "and fig12-convergence.svg (mean and std of x against N, T1, 2-D psi 8) and report.html into\n"
          "DIR (default chute-study). Exit status: 0 success, 1 a run failed or was interrupted, 2 bad usage.\n",
          samples);
}

typedef struct study_run {
    int variant, mode;
    double psi, paper_std_x, drift_std_x;
    int done, status;
    size_t ok, failed;
    double mean[2], std[2], cep, wall_s;
} study_run;

/* Copies the landed points of a run (the figures need them after the run's arrays are gone). */
static int keep_points(const mc_results *r, double **x, double **y, size_t *n)
{
    *x = malloc((r->nok ? r->nok : 1) * sizeof **x);
    *y = malloc((r->nok ? r->nok : 1) * sizeof **y);
    if (!*x || !*y) return -1;
    memcpy(*x, r->okx, r->nok * sizeof **x);
    memcpy(*y, r->oky, r->nok * sizeof **y);
    *n = r->nok;
    return 0;
}

static void write_csv(FILE *f, const study_run *runs, size_t n)
{
    fputs("canopy,gust,psi_m_s,samples_ok,failed,mean_x_m,mean_y_m,std_x_m,std_y_m,cep_m,paper_std_x_m,"
          "drift_std_x_m,std_x_over_psi,wall_time_s\n", f);
    for (size_t i = 0; i < n; i++) {
        const study_run *r = &runs[i];
        if (!r->done) continue;
        fprintf(f, "%s,%s,%g,%zu,%zu,", config_variant_name(r->variant), config_gust_name(r->mode), r->psi, r->ok,
                r->failed);
        const double v[9] = {r->mean[0], r->mean[1], r->std[0], r->std[1], r->cep, r->paper_std_x, r->drift_std_x,
                             r->std[0] / r->psi, r->wall_s};
        for (int k = 0; k < 9; k++) {
            report_csv_number(f, v[k]);
            fputc(k < 8 ? ',' : '\n', f);
        }
    }
}

static void write_json(FILE *f, const study_run *runs, size_t n, const cli_config *cfg, double wall_s, int cancelled)
{
    json_w w;
    json_init(&w, f);
    json_object(&w, NULL);
    json_string(&w, "tool", "chute");
    json_string(&w, "command", "study");
    json_string(&w, "library_version", chute_version());
    json_uint(&w, "samples", cfg->samples);
    json_uint(&w, "seed", (unsigned long long)cfg->seed);
    json_number(&w, "step_s", cfg->step_s);
    json_number(&w, "wall_time_s", wall_s);
    json_bool(&w, "cancelled", cancelled);
    json_string(&w, "paper", "Table 3: standard deviation of the landing x, m (2-D gust)");
    json_string(&w, "drift_estimate", "psi/sqrt(12) * sqrt(sum over the zone parts crossed of (d/v_descent(z))^2), "
                                      "v_descent = sqrt(2 m_total g / (rho(z) (C_T(0) S0 + C_D A))), the canopy's C_T(0) and S0; "
                                      "/sqrt(2) for 3-D");
    json_array(&w, "runs");
    for (size_t i = 0; i < n; i++) {
        const study_run *r = &runs[i];
        if (!r->done) continue;
        json_object(&w, NULL);
        json_string(&w, "canopy", config_variant_name(r->variant));
        json_string(&w, "gust", config_gust_name(r->mode));
        json_number(&w, "psi_m_s", r->psi);
        json_uint(&w, "samples_ok", r->ok);
        json_uint(&w, "failed", r->failed);
        json_numbers(&w, "mean_m", 2, r->mean);
        json_numbers(&w, "std_m", 2, r->std);
        json_number(&w, "cep_m", r->cep);
        json_number(&w, "paper_std_x_m", r->paper_std_x);
        json_number(&w, "drift_std_x_m", r->drift_std_x);
        json_number(&w, "wall_time_s", r->wall_s);
        json_end(&w);
    }
    json_end(&w);
    json_end(&w);
    json_finish(&w);
}

static void print_row(const study_run *r)
{
    char paper_s[16] = "-";
    if (isfinite(r->paper_std_x)) snprintf(paper_s, sizeof paper_s, "%.3f", r->paper_std_x);
    printf("%-6s %-4s %4g %6zu %6zu %9.3f %9s %9.3f %8.3f %8.3f %8.3f %7.1f\n", config_variant_name(r->variant),
           config_gust_name(r->mode), r->psi, r->ok, r->failed, r->std[0], paper_s, r->drift_std_x, r->std[0] / r->psi,
           r->mean[0], r->std[1], r->wall_s);
    fflush(stdout);
}

/* The files `chute study` writes: its set in an output directory (outfile.h). */
static const char *const study_set[] = {"study.csv", "study.json", "fig15-scatter.svg", "fig12-convergence.svg", "report.html", NULL};

int cmd_study(int argc, char **argv)
{
    interrupt_install(); /* from the start: a signal during setup stops the command before any file exists */
    cli_opts o;
    int rc = args_parse("study", argc, argv,
                        OPT_CONFIG | OPT_SWEEP | OPT_OUT | OPT_SAMPLES | OPT_SEED | OPT_THREADS | OPT_QUIET | OPT_MEMORY,
                        usage, &o);
    if (rc >= 0) return rc;
    /* A config or overrides belong to a sweep; without one, the paper's Table 3 as always. */
    if (o.nsweeps > 0) return study_sweep(&o);
    if (o.config || o.nsets > 0) {
        fprintf(stderr, "chute study: %s needs --sweep KEY=V1,V2,... (without one, chute study is the paper's "
                        "Table 3 on case P)\n", o.config ? "a config" : "--set");
        return EXIT_USAGE;
    }
    cli_config cfg;
    if (args_load_config(&o, &cfg) != 0) {
        config_free(&cfg);
        return EXIT_USAGE;
    }
    if (cfg.samples < 2) {
        /* Every row of the table is a standard deviation: one sample has none. */
        fprintf(stderr, "chute study: --samples %zu: the study needs at least 2 samples per point (each row is a "
                        "standard deviation)\n", cfg.samples);
        config_free(&cfg);
        return EXIT_USAGE;
    }
    /* One run's arrays at a time, plus the landed points of the three 3-D runs kept for Fig. 15. */
    if (limit_check_memory(&cfg, (double)RESULTS_BYTES_PER_SAMPLE + NVAR * 2 * sizeof(double), o.memory_limit) != 0) {
        config_free(&cfg);
        return EXIT_USAGE;
    }
    int exit_code = EXIT_RUN_FAILED;
    out_dir d;
    memset(&d, 0, sizeof d);
    study_run runs[NRUNS];
    memset(runs, 0, sizeof runs);
    double *sx[NVAR] = {0}, *sy[NVAR] = {0};
    size_t sn[NVAR] = {0};
    size_t nconv = 0, *conv_n = NULL;
    double *conv_mean = NULL, *conv_std = NULL;
    int failed_run = 0, cancelled = 0;
    if (interrupt_before_run("study") || out_dir_open(&d, o.out ? o.out : "chute-study", study_set) != 0) goto done;

    size_t nr = 0;
    for (int v = 1; v <= NVAR; v++) {
        for (int k = 0; k < NPSI; k++) runs[nr++] = (study_run){.variant = v, .mode = CHUTE_GUST_2D, .psi = psis[k], .paper_std_x = paper[v - 1][k]};
        runs[nr++] = (study_run){.variant = v, .mode = CHUTE_GUST_3D, .psi = 8.0, .paper_std_x = NAN};
    }
    printf("chute study: case P, %zu samples per point, seed %llu\n", cfg.samples, (unsigned long long)cfg.seed);
    printf("%-6s %-4s %4s %6s %6s %9s %9s %9s %8s %8s %8s %7s\n", "canopy", "gust", "psi", "ok", "failed", "std_x_m",
           "paper", "drift", "std/psi", "mean_x_m", "std_y_m", "time_s");
    double t0 = now_s();
    for (size_t i = 0; i < NRUNS && !cancelled; i++) {
        study_run *sr = &runs[i];
        if (config_set_variant(&cfg, sr->variant) != 0) {
            fprintf(stderr, "chute study: no built-in table for canopy %d\n", sr->variant);
            goto done;
        }
        cfg.wind.gust_mode = sr->mode;
        cfg.wind.psi_m_s = sr->psi;
        cli_model m;
        if (build_model(&cfg, 1, &m) != 0) goto done;
        if (drift_std_x(m.sim, m.wind, sr->psi, &sr->drift_std_x) != CHUTE_OK) sr->drift_std_x = NAN;
        if (sr->mode == CHUTE_GUST_3D) sr->drift_std_x /= sqrt(2.0);
        mc_results r;
        if (results_alloc(&r, cfg.samples) != 0) {
            model_free(&m);
            if (!interrupt_requested()) goto done; /* out of memory (printed) */
            cancelled = 1; /* a signal while the arrays were filled: save the runs already done */
            break;
        }
        char label[40];
        snprintf(label, sizeof label, "%s %s psi %g ", config_variant_name(sr->variant), config_gust_name(sr->mode),
                 sr->psi);
        sr->status = mcexec_run(m.mc, &r, o.quiet, label);
        cancelled = sr->status == CHUTE_E_CANCELLED;
        int ok = (sr->status == CHUTE_OK || cancelled) && results_compute(&r, &cfg) == 0;
        if (ok && r.have_stats) {
            sr->done = 1;
            sr->ok = r.ok;
            sr->failed = r.failed;
            memcpy(sr->mean, r.sum.mean, sizeof sr->mean);
            memcpy(sr->std, r.sum.std, sizeof sr->std);
            sr->cep = r.sum.cep_mean;
            sr->wall_s = r.wall_s;
            print_row(sr);
            if (sr->mode == CHUTE_GUST_3D && keep_points(&r, &sx[sr->variant - 1], &sy[sr->variant - 1],
                                                         &sn[sr->variant - 1]) != 0)
                ok = 0;
            if (sr->variant == 1 && sr->mode == CHUTE_GUST_2D && sr->psi == 8.0) {
                nconv = r.nconv;
                conv_n = malloc((nconv ? nconv : 1) * sizeof *conv_n);
                conv_mean = malloc((nconv ? nconv : 1) * sizeof *conv_mean);
                conv_std = malloc((nconv ? nconv : 1) * sizeof *conv_std);
                if (!conv_n || !conv_mean || !conv_std) ok = 0;
                else {
                    memcpy(conv_n, r.conv_n, nconv * sizeof *conv_n);
                    memcpy(conv_mean, r.conv_mean_x, nconv * sizeof *conv_mean);
                    memcpy(conv_std, r.conv_std_x, nconv * sizeof *conv_std);
                }
            }
        }
        if (!ok || !r.have_stats) failed_run = 1;
        if (ok && !r.have_stats && !cancelled)
            fprintf(stderr, "chute study: %s %s psi %g: fewer than 2 samples landed (%zu ok, %zu failed): no "
                            "statistics\n", config_variant_name(sr->variant), config_gust_name(sr->mode), sr->psi, r.ok,
                    r.failed);
        results_free(&r);
        model_free(&m);
    }
    double wall = now_s() - t0;
    size_t ndone = 0;
    for (size_t i = 0; i < NRUNS; i++) ndone += runs[i].done != 0;
    if (cancelled && ndone == 0) {
        /* Nothing to save: the directory stays as it was (and goes again if this run made it). */
        fprintf(stderr, "chute study: interrupted (%s) before any run finished: nothing written\n", interrupt_name());
        goto done;
    }

    out_file of;
    FILE *f;
    int write_failed = 0;
    if ((f = out_begin(&d, &of, "study.csv"))) {
        write_csv(f, runs, NRUNS);
        write_failed |= out_end(&d, &of) != 0;
    } else write_failed = 1;
    if ((f = out_begin(&d, &of, "study.json"))) {
        write_json(f, runs, NRUNS, &cfg, wall, cancelled);
        write_failed |= out_end(&d, &of) != 0;
    } else write_failed = 1;
    if (sn[0] || sn[1] || sn[2]) {
        const char *labels[NVAR] = {"T1", "T2", "T3"};
        const double *gx[NVAR] = {sx[0], sx[1], sx[2]}, *gy[NVAR] = {sy[0], sy[1], sy[2]};
        if ((f = out_begin(&d, &of, "fig15-scatter.svg"))) {
            figure_multi_scatter(f, NVAR, labels, sn, gx, gy, "Landing sites, 3-D gust psi = 8 m/s (paper Fig. 15)");
            write_failed |= out_end(&d, &of) != 0;
        } else write_failed = 1;
    }
    if (nconv > 0) {
        if ((f = out_begin(&d, &of, "fig12-convergence.svg"))) {
            figure_convergence_x(f, nconv, conv_n, conv_mean, conv_std, paper[0][2], "paper std x (24.192 m)",
                                 "Convergence with N, T1, 2-D gust psi = 8 m/s (paper Fig. 12)");
            write_failed |= out_end(&d, &of) != 0;
        } else write_failed = 1;
    }
    if (out_commit(&d) != 0) write_failed = 1;
    printf("paper: the paper's Table 3 std(x); drift: a body that drifts exactly with the wind.\n");
    printf("total %.1f s; files in %s/:", wall, d.path);
    for (size_t i = 0; i < d.nfiles; i++) printf(" %s", d.files[i]);
    printf("\n");
    if (!failed_run && !cancelled && !write_failed) exit_code = EXIT_OK;
done:
    for (int v = 0; v < NVAR; v++) {
        free(sx[v]);
        free(sy[v]);
    }
    free(conv_n);
    free(conv_mean);
    free(conv_std);
    out_dir_close(&d);
    config_free(&cfg);
    return exit_code;
}
