/* `chute mc`: a Monte Carlo landing-dispersion study from a config. */
#include <stdio.h>
#include <string.h>
#include "terrain_cfg.h"
#include "args.h"
#include "build.h"
#include "stability.h"
#include "commands.h"
#include "figures.h"
#include "geofile.h"
#include "interrupt.h"
#include "limits.h"
#include "mcexec.h"
#include "outfile.h"
#include "nominal.h"
#include "report.h"
#include "deploy_rules.h"
#include "until.h"
#include "mpi_env.h"
#include "run_scale.h"
#include "stream.h"

static void usage(FILE *f)
{
    /* Defaults and ranges are the library's (chute_param_get_info), as the config's are. */
    char samples[32], seed[32], samples_range[64], seed_range[64], threads_range[64];
    args_key_default("samples", samples, sizeof samples);
    args_key_default("seed", seed, sizeof seed);
    args_key_bounds("samples", samples_range, sizeof samples_range);
    args_key_bounds("seed", seed_range, sizeof seed_range);
    args_key_bounds("threads", threads_range, sizeof threads_range);
    fprintf(f,
            "usage: chute mc [CONFIG] [--out DIR] [--samples N] [--seed S] [--threads T] [--quiet]\n"
            "                [--memory-limit SIZE] [--set KEY=VALUE]... [--until \"se(STAT) < VALUE [m]\"]\n"
            "                [--shard K/N] [--checkpoint FILE [--resume]]\n"
            "                [--stream [--stream-block B] [--subsample K]]\n"
            "\n"
            "Monte Carlo landing-dispersion study: runs N descents, each with its own random gust\n"
            "profile (and uncertain inputs), and writes the landing points and their statistics.\n"
            "\n"
            "  CONFIG        YAML config (docs/cli.md); anything it leaves out is reference case P.\n"
            "                Without CONFIG: case P, canopy T1, 3-D gust psi = 8 m/s, %s samples,\n"
            "                seed %s, output directory chute-out.\n"
            "  -o, --out DIR  output directory (created if missing; default outputs.dir or chute-out)\n"
            "  -n, --samples N  number of samples, %s (overrides the config key samples)\n"
            "  --seed S      master seed, %s (overrides seed)\n"
            "  -j, --threads T  worker threads, %s, 0 = all processors (overrides threads)\n"
            "  -q, --quiet   no progress (--progress none)\n"
            "  --progress MODE  auto, bar, lines or none; --progress-interval S (below)\n"
            "  --set KEY=VALUE  override a config key after the file (repeatable), e.g. --set\n"
            "                wind.gust.psi_m_s=4; VALUE is YAML flow text ([0, 0, 1500]), checked as in the file\n"
            "  --memory-limit SIZE  most memory for the result arrays (%.0f bytes a sample), e.g. 8G;\n"
            "                default half the physical memory\n"
            "  --until \"se(STAT) < VALUE [m]\"  run in blocks until the standard error of STAT is below\n"
            "                VALUE (--samples is then the cap); STAT: mean, mean_x, mean_y, std, std_x,\n"
            "                std_y, cep, cep_target, p_zone, p_zone[NAME], p_any. Output = --samples N_final\n"
            "  --shard K/N   run only shard K of N (contiguous sample ranges) into DIR/shard-K-of-N.samples;\n"
            "                `chute merge` makes the outputs of the whole run from all N (docs/cli.md)\n"
            "  --checkpoint FILE  append the finished samples to FILE as the run goes (FILE must not exist)\n"
            "  --resume      continue the run kept in the --checkpoint FILE; outputs as an uninterrupted run's\n"
            "  --stream      memory flat in N: run in blocks of B samples (--stream-block, default %d), write\n"
            "                landings.csv as they come, statistics from the streamed landings (the same bits);\n"
            "                scatter.svg and the geo files show the first K samples (--subsample, default %d);\n"
            "                with --checkpoint the blocks are kept in index order, and --resume reads them back\n"
            "\n"
            "Writes landings.csv, summary.json, convergence.csv, scatter.svg, convergence.svg and, with a\n"
            "geographic release point, landings.geojson and landings.kml, and report.html (all of it on a\n"
            "map: chute report DIR remakes it), all renamed into place together\n"
            "once all are written. Ctrl-C (or SIGTERM, SIGHUP) stops early and saves the finished samples.\n"
            "Exit status: 0 success, 1 run failed or interrupted, 2 bad usage or config.\n",
            samples, seed, samples_range, seed_range, threads_range, (double)RESULTS_BYTES_PER_SAMPLE,
            STREAM_BLOCK_DEFAULT, STREAM_SUBSAMPLE_DEFAULT);
}

typedef struct mc_outputs {
    const mc_results *r;
    const cli_config *cfg;
    const run_info *info;
    const geo_origin *geo;
    const char *title, *convergence_title;
    const chute_mc *mc;
} mc_outputs;

static void w_landings(FILE *f, const void *a) { const mc_outputs *o = a; report_landings_csv(f, o->r, o->geo); }
static void w_summary(FILE *f, const void *a)
{
    const mc_outputs *o = a;
    report_summary_json(f, o->r, o->cfg, o->info, o->geo);
}
static void w_convergence(FILE *f, const void *a) { const mc_outputs *o = a; report_convergence_csv(f, o->r); }
static void w_scatter(FILE *f, const void *a)
{
    const mc_outputs *o = a;
    figure_scatter_map(f, o->r, o->cfg, o->geo, NULL, o->title);
}
static void w_convergence_svg(FILE *f, const void *a)
{
    const mc_outputs *o = a;
    figure_convergence(f, o->r, o->convergence_title);
}
static void w_inputs(FILE *f, const void *a)
{
    const mc_outputs *o = a;
    report_inputs_csv(f, o->r, o->cfg, o->mc);
}
static void w_geojson(FILE *f, const void *a) { const mc_outputs *o = a; geofile_geojson(f, o->r, o->cfg, o->geo); }
static void w_kml(FILE *f, const void *a) { const mc_outputs *o = a; geofile_kml(f, o->r, o->cfg, o->geo); }

/* The files `chute mc` writes: its set in an output directory (outfile.h). */
static const char *const mc_set[] = {"landings.csv",     "summary.json", "convergence.csv", "scatter.svg",
                                     "convergence.svg", "landings.geojson", "landings.kml",  "inputs.csv", "nominal.csv",
                                     "report.html", NULL};

/*
 * Every output of a run into temporaries, then all renamed at once (out_commit); the first
 * file that cannot be written stops it, and the directory keeps the previous run's set.
 */
static int write_outputs(out_dir *d, const mc_outputs *o)
{
    struct { const char *name; void (*write)(FILE *, const void *); int wanted; } files[] = {
        {"landings.csv", w_landings, 1},
        {"summary.json", w_summary, 1},
        {"convergence.csv", w_convergence, o->r->have_stats},
        {"scatter.svg", w_scatter, o->r->have_stats && o->cfg->outputs.plots},
        {"convergence.svg", w_convergence_svg, o->r->have_stats && o->cfg->outputs.plots},
        {"landings.geojson", w_geojson, o->geo != NULL},
        {"landings.kml", w_kml, o->geo != NULL},
        {"inputs.csv", w_inputs, o->mc != NULL && report_has_inputs(o->cfg)},
    };
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++)
        if (files[i].wanted && out_write_file(d, files[i].name, files[i].write, o) != 0) break;
    if (o->r->have_stats) nominal_write(d, o->info->nominal, o->cfg, o->geo);
    return out_commit(d);
}

/*
 * Why fewer than 2 samples landed: the commonest failure classes, each with its first sample
 * replayed alone (chute_mc_run_sample gives its message) and the command that shows it.
 */
static void explain_no_stats(const chute_mc *mc, const mc_results *r, const cli_config *cfg)
{
    fprintf(stderr, "chute mc: fewer than 2 samples landed (%zu ok of %zu finished%s): no statistics\n", r->ok,
            r->finished, r->cancelled ? ", interrupted" : "");
    int shown[3] = {-1, -1, -1};
    for (int k = 0; k < 3; k++) {
        size_t best = 0;
        for (size_t s = 0; s < r->nstatus; s++) {
            if (!results_is_failure((int)s) || (int)s == shown[0] || (int)s == shown[1]) continue;
            if (r->by_status[s] > best) best = r->by_status[s], shown[k] = (int)s;
        }
        if (shown[k] < 0) break;
        size_t first = 0;
        while (first < r->n && r->status[first] != shown[k]) first++;
        if (first == r->n) continue;
        char err[256] = "";
        chute_mc_run_sample(mc, first, NULL, 0, NULL, err, sizeof err);
        /* The library's message names the sample ("sample 3: invalid_input: ..."). */
        fprintf(stderr, "  %s: %zu sample%s; the first: %s\n    replay it: chute sim %s%s--sample %zu\n",
                chute_sample_status_name(shown[k]), r->by_status[shown[k]], r->by_status[shown[k]] == 1 ? "" : "s",
                err[0] ? err : "(no message)", cfg->path ? cfg->path : "", cfg->path ? " " : "", first);
    }
}

int mc_write_all(out_dir *d, mc_results *r, const cli_config *cfg, const chute_mc *mc, const run_info *info)
{
    if (results_compute(r, cfg) != 0) return EXIT_RUN_FAILED;
    geo_origin geo;
    if (cfg->release.has_geo)
        geo_origin_init(&geo, cfg->release.latitude_deg, cfg->release.longitude_deg, cfg->release.position_m[0],
                        cfg->release.position_m[1], cfg->release.ground_altitude_m);
    char desc[128], title[192], ctitle[192];
    config_describe(cfg, desc, sizeof desc);
    snprintf(title, sizeof title, "Landing sites: %zu samples, %s", r->nok, desc);
    snprintf(ctitle, sizeof ctitle, "Convergence with N: %s", desc);
    const int run_rc = info->run_status;
    mc_outputs out = {r, cfg, info, cfg->release.has_geo ? &geo : NULL, title, ctitle, mc};
    int write_rc = write_outputs(d, &out);
    report_text(stdout, r, cfg, info, d);
    if (write_rc == 0 && run_rc == CHUTE_OK && r->have_stats) return EXIT_OK;
    if (!r->have_stats) explain_no_stats(mc, r, cfg);
    return EXIT_RUN_FAILED;
}

int mc_open_outputs(out_dir *d, const char *dir) { return out_dir_open(d, dir, mc_set); }

int cmd_mc(int argc, char **argv)
{
    interrupt_install(); /* from the start: a signal during setup stops the command before any file exists */
    cli_opts o;
    int rc = args_parse("mc", argc, argv,
                        OPT_CONFIG | OPT_OUT | OPT_SAMPLES | OPT_SEED | OPT_THREADS | OPT_QUIET | OPT_MEMORY |
                            OPT_UNTIL | OPT_SHARD | OPT_CHECKPOINT | OPT_STREAM,
                        usage, &o);
    if (rc >= 0) return rc;
    if (o.resume && !o.checkpoint) {
        fprintf(stderr, "chute mc: --resume needs --checkpoint FILE (the file to continue from)\n");
        return EXIT_USAGE;
    }
    if (o.until && (o.has_shard || o.checkpoint || mpi_env_size() > 1)) {
        fprintf(stderr, "chute mc: --until decides N as it runs: it cannot be split into shards, checkpointed or "
                        "run over MPI ranks (give --samples N instead)\n");
        return EXIT_USAGE;
    }
    until_target until;
    char until_err[512];
    if (o.until && until_parse(o.until, &until, until_err, sizeof until_err) != 0) {
        fprintf(stderr, "chute mc: --until: %s\n", until_err);
        return EXIT_USAGE;
    }
    until_outcome until_out;
    cli_config cfg;
    if (args_load_config(&o, &cfg) != 0 || (o.until && until_bind(&until, &cfg) != 0)) {
        if (o.until) until_free(&until);
        config_free(&cfg);
        return EXIT_USAGE;
    }
    const char *dir = args_out_dir(&o, &cfg);
    cli_model m;
    mc_results r;
    out_dir d;
    memset(&d, 0, sizeof d);
    memset(&r, 0, sizeof r);
    int exit_code = EXIT_USAGE;
    if (build_model(&cfg, 1, &m) != 0) goto done_cfg;
    /* The settled nominal descent's modes (6-DOF): a warning, and summary.json's "stability". */
    cli_stability stab;
    stability_check(&cfg, &m, &stab);
    stability_report("mc", &stab, stab.step_s);
    if (o.has_shard && o.shard_n > cfg.samples) {
        fprintf(stderr, "chute mc: --shard %zu/%zu: more shards than the %zu samples\n", o.shard_k, o.shard_n,
                cfg.samples);
        goto done_model;
    }
    /* Memory flat in N (stream.c). */
    if (o.stream) {
        exit_code = stream_run(&o, &cfg, &m, dir);
        goto done_model;
    }
    /* Sharded, checkpointed and MPI runs: run_scale.c. */
    if (o.has_shard || o.checkpoint || mpi_env_size() > 1) {
        exit_code = mc_run_scaled(&o, &cfg, &m, dir);
        goto done_model;
    }
    /* Before allocating: 10^8 samples would take gigabytes up front. */
    if (limit_check_memory(&cfg, (double)RESULTS_BYTES_PER_SAMPLE, o.memory_limit) != 0) {
        fprintf(stderr, "chute mc: or stream it with --stream: memory flat in N (docs/cli.md, \"Large runs\")\n");
        goto done_model;
    }
    exit_code = EXIT_RUN_FAILED;
    if (interrupt_before_run("mc")) goto done_model;
    if (results_alloc(&r, cfg.samples) != 0) {
        interrupt_before_run("mc"); /* silent above when a signal stopped it */
        goto done_model;
    }
    /* landings.csv's step and stage columns: with a deployment table or step_retries (deploy_cfg.c). */
    r.extra_columns = mc_extra_columns(&cfg);
    r.terrain_columns = terrain_cfg_active(&cfg);
    /* The output directory is made only once the config is known good: a bad config leaves nothing. */
    if (interrupt_before_run("mc") || out_dir_open(&d, dir, mc_set) != 0) goto done_model;

    int run_rc = o.until ? until_run(m.mc, &r, &cfg, &until, o.quiet, &until_out) : mcexec_run(m.mc, &r, o.quiet, "mc ");
    if (run_rc != CHUTE_OK && run_rc != CHUTE_E_CANCELLED) goto done_model;
    if (r.cancelled && r.finished == 0) {
        /* Nothing to save: the directory stays as it was (and goes again if this run made it). */
        fprintf(stderr, "chute mc: interrupted (%s) before any sample finished: nothing written\n", interrupt_name());
        goto done_model;
    }
    int threads = 0; /* the threads the run used: the setting, or the processors for 0 */
    chute_mc_get_effective_threads(m.mc, &threads);
    run_info info = {"mc", threads, run_rc, o.sets, o.nsets, o.until ? &until : NULL, &until_out, m.sim,
                     stability_json_last};
    exit_code = mc_write_all(&d, &r, &cfg, m.mc, &info);
    if (o.until) until_report(stdout, &until, &until_out);
done_model:
    out_dir_close(&d);
    results_free(&r);
    model_free(&m);
done_cfg:
    if (o.until) until_free(&until);
    config_free(&cfg);
    return exit_code;
}

int mc_extra_columns(const cli_config *cfg)
{
    return deploy_given(cfg) || config_find_mark(cfg, "step_retries") != NULL;
}
