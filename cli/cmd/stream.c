/* `chute mc --stream`: a run in memory flat in N (stream.h). */
#include "terrain_stats.h"
#include "terrain_cfg.h"
#include "stream.h"
#include "nominal.h"
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "figures.h"
#include "geofile.h"
#include "checkpoint.h"
#include "fingerprint.h"
#include "interrupt.h"
#include "mpi_env.h"
#include "opening.h"
#include "progress.h"
#include "report.h"
#include "run_scale.h"
#include "shard.h"
#include "stability.h"
#include "zone.h"

/* A scratch file in the output directory (not /tmp, which may be memory), unlinked at once. */
static FILE *scratch_open(const out_dir *d)
{
    char name[64];
    snprintf(name, sizeof name, ".chute-stream.%ld.scratch", (long)getpid());
    int fd = openat(d->dfd, name, O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW, 0600);
    if (fd < 0) {
        fprintf(stderr, "chute mc: cannot create the scratch file %s/%s: %s\n", d->path, name, strerror(errno));
        return NULL;
    }
    unlinkat(d->dfd, name, 0);
    FILE *f = fdopen(fd, "w+b");
    if (!f) close(fd);
    return f;
}

/* Entries 0 .. n-1 of a block as results_alloc leaves them: not run, no values. */
static void block_reset(mc_results *b, size_t n)
{
    double *cols[] = {b->x, b->y, b->t, b->speed, b->alpha, b->step, b->t_drogue, b->t_deploy, b->t_ls, b->t_full,
                      b->riser, b->g_load, b->t_g_load, b->q_max, b->riser_err, b->land_z, b->land_slope, b->lat,
                      b->lon};
    for (size_t c = 0; c < sizeof cols / sizeof cols[0]; c++)
        for (size_t i = 0; i < n; i++) cols[c][i] = NAN;
    for (size_t i = 0; i < n; i++) b->status[i] = CHUTE_SAMPLE_NOT_RUN;
}

/* Copies block entry i to the subsample's entry j. */
static void sub_copy(mc_results *s, size_t j, const mc_results *b, size_t i)
{
    s->x[j] = b->x[i], s->y[j] = b->y[i], s->t[j] = b->t[i], s->speed[j] = b->speed[i], s->alpha[j] = b->alpha[i];
    s->step[j] = b->step[i], s->t_drogue[j] = b->t_drogue[i], s->t_deploy[j] = b->t_deploy[i];
    s->t_ls[j] = b->t_ls[i], s->t_full[j] = b->t_full[i], s->riser[j] = b->riser[i];
    s->g_load[j] = b->g_load[i], s->t_g_load[j] = b->t_g_load[i], s->q_max[j] = b->q_max[i];
    s->riser_err[j] = b->riser_err[i];
    s->land_z[j] = b->land_z[i], s->land_slope[j] = b->land_slope[i];
    s->lat[j] = b->lat[i], s->lon[j] = b->lon[i];
    s->status[j] = b->status[i];
}

typedef struct stream_outputs {
    const mc_results *all, *sub;
    const cli_config *cfg;
    const run_info *info;
    const geo_origin *geo;
    const char *title, *convergence_title;
} stream_outputs;

static void w_summary(FILE *f, const void *a)
{
    const stream_outputs *o = a;
    report_summary_json(f, o->all, o->cfg, o->info, o->geo);
}
static void w_convergence(FILE *f, const void *a) { report_convergence_csv(f, ((const stream_outputs *)a)->all); }
static void w_scatter(FILE *f, const void *a)
{
    const stream_outputs *o = a;
    figure_scatter_map(f, o->sub, o->cfg, o->geo, o->all, o->title);
}
static void w_convergence_svg(FILE *f, const void *a)
{
    const stream_outputs *o = a;
    figure_convergence(f, o->all, o->convergence_title);
}
static void w_geojson(FILE *f, const void *a)
{
    const stream_outputs *o = a;
    geofile_geojson(f, o->sub, o->cfg, o->geo);
}
static void w_kml(FILE *f, const void *a)
{
    const stream_outputs *o = a;
    geofile_kml(f, o->sub, o->cfg, o->geo);
}

/* The files after landings.csv, in run_mc.c's order, then the set renamed into place. */
static int write_rest(out_dir *d, const stream_outputs *o)
{
    struct { const char *name; void (*write)(FILE *, const void *); int wanted; } files[] = {
        {"summary.json", w_summary, 1},
        {"convergence.csv", w_convergence, o->all->have_stats},
        {"scatter.svg", w_scatter, o->all->have_stats && o->cfg->outputs.plots},
        {"convergence.svg", w_convergence_svg, o->all->have_stats && o->cfg->outputs.plots},
        {"landings.geojson", w_geojson, o->geo != NULL},
        {"landings.kml", w_kml, o->geo != NULL},
    };
    for (size_t i = 0; i < sizeof files / sizeof files[0]; i++)
        if (files[i].wanted && out_write_file(d, files[i].name, files[i].write, o) != 0) break;
    if (o->all->have_stats) nominal_write(d, o->info->nominal, o->cfg, o->geo);
    return out_commit(d);
}

/* The state of the pass over the blocks. */
typedef struct stream_pass {
    mc_results blk, sub, all;
    stream_info info;
    FILE *scratch;
    size_t nok, *first_of;      /* landed; the first sample of each status (SIZE_MAX: none) */
    size_t *zone_in;            /* landed inside each drop zone, then inside any (zone.h); NULL without zones */
    terrain_acc *tacc;          /* terrain statistics (terrain_stats.h); NULL without a terrain */
    double sx, sy;              /* chute_stats_mean_cov's first-pass sums, in index order */
    opening_stream op;          /* the landed samples' peaks (runs with the extra columns) */
    size_t far_at;              /* the landed sample of the largest |x|, |y| (far_xy), for an overflow's message */
    double far, far_xy[2];      /* far < 0: none yet */
} stream_pass;

/* One finished block (samples base .. base + n - 1) into every sink. 0 or -1 (printed). */
static int take_block(stream_pass *p, FILE *landings, const geo_origin *geo, const cli_config *cfg, size_t base,
                      size_t n)
{
    mc_results *b = &p->blk;
    b->n = n;
    report_landings_rows(landings, b, geo, base);
    b->n = p->info.block;
    for (size_t i = 0; i < n; i++) {
        const int st = b->status[i];
        if (st >= 0 && (size_t)st < p->all.nstatus) {
            p->all.by_status[st]++;
            if (p->first_of[st] == SIZE_MAX) p->first_of[st] = base + i;
        }
        if (base + i < p->sub.n) sub_copy(&p->sub, base + i, b, i);
        if (st == CHUTE_SAMPLE_NOT_RUN) continue;
        /* report.c's step_stats, sample by sample. */
        if (isfinite(b->step[i])) {
            if (b->step[i] < p->info.step_lo) p->info.step_lo = b->step[i];
            if (b->step[i] > p->info.step_hi) p->info.step_hi = b->step[i];
            if (!cfg->deploy.step_auto && b->step[i] < cfg->step_s) p->info.step_retried++;
        }
        if (st == CHUTE_SAMPLE_OK && p->op.f && opening_stream_add(&p->op, b, i) != 0) {
            fprintf(stderr, "chute mc: cannot write the scratch file: %s\n", strerror(errno));
            return -1;
        }
        if (st == CHUTE_SAMPLE_OK && isfinite(b->x[i]) && isfinite(b->y[i])) {
            geo_origin own; /* a geographic run: in the plane of results_compute */
            double xy[2];
            results_plane_xy(b, results_projection(b, cfg, &own), i, &xy[0], &xy[1]);
            if (fwrite(xy, sizeof xy, 1, p->scratch) != 1) {
                fprintf(stderr, "chute mc: cannot write the scratch file: %s\n", strerror(errno));
                return -1;
            }
            p->sx += xy[0];
            p->sy += xy[1];
            p->nok++;
            /* the farthest landing as landings.csv has it (x_m, y_m), for the overflow's message */
            if (fmax(fabs(b->x[i]), fabs(b->y[i])) > p->far)
                p->far = fmax(fabs(b->x[i]), fabs(b->y[i])), p->far_at = base + i, p->far_xy[0] = b->x[i],
                p->far_xy[1] = b->y[i];
            if (p->zone_in && zone_count_point(cfg, xy[0], xy[1], p->zone_in) != 0) {
                fprintf(stderr, "chute mc: a landing point or a zone vertex is not finite\n");
                return -1;
            }
            if (p->tacc && terrain_acc_add(cfg, p->tacc, xy[0], xy[1], b->land_z[i], b->land_slope[i]) != 0) {
                fprintf(stderr, "chute mc: a landing point or a zone vertex is not finite\n");
                return -1;
            }
        }
    }
    return 0;
}

/* run_mc.c's explain_no_stats from the first sample of each status kept by the pass. */
static void explain(const chute_mc *mc, const stream_pass *p, const cli_config *cfg)
{
    const mc_results *r = &p->all;
    fprintf(stderr, "chute mc: fewer than 2 samples landed (%zu ok of %zu finished%s): no statistics\n", r->ok,
            r->finished, r->cancelled ? ", interrupted" : "");
    for (size_t s = 0; s < r->nstatus; s++) {
        if (!results_is_failure((int)s) || r->by_status[s] == 0 || p->first_of[s] == SIZE_MAX) continue;
        char err[256] = "";
        chute_mc_run_sample(mc, p->first_of[s], NULL, 0, NULL, err, sizeof err);
        fprintf(stderr, "  %s: %zu sample%s; the first: %s\n    replay it: chute sim %s%s--sample %zu\n",
                chute_sample_status_name((int)s), r->by_status[s], r->by_status[s] == 1 ? "" : "s",
                err[0] ? err : "(no message)", cfg->path ? cfg->path : "", cfg->path ? " " : "", p->first_of[s]);
    }
}

/* The writer of a streamed run (stream.h): the pass's sinks and the open output files. */
struct stream_writer {
    stream_pass p;
    const cli_config *cfg;
    size_t total;
    out_dir d;
    out_file lf;
    FILE *landings;
    geo_origin geo;
    const geo_origin *g;
};

void stream_writer_close(stream_writer *w)
{
    if (!w) return;
    if (w->landings) out_cancel(&w->d, &w->lf);
    if (w->p.scratch) fclose(w->p.scratch);
    if (w->p.op.f) fclose(w->p.op.f);
    out_dir_close(&w->d);
    results_free(&w->p.blk);
    results_free(&w->p.sub);
    results_free(&w->p.all);
    free(w->p.first_of);
    free(w->p.zone_in);
    free(w->p.tacc);
    free(w);
}

int stream_writer_open(stream_writer **out, const cli_opts *o, const cli_config *cfg, const char *dir)
{
    *out = NULL;
    stream_writer *w = calloc(1, sizeof *w);
    if (!w) {
        fprintf(stderr, "chute: out of memory\n");
        return -1;
    }
    stream_pass *p = &w->p;
    p->far = -1.0;
    w->cfg = cfg;
    w->total = cfg->samples;
    size_t total = w->total;
    p->info.block = o->stream_block ? o->stream_block : STREAM_BLOCK_DEFAULT;
    if (p->info.block > total) p->info.block = total ? total : 1;
    p->info.subsample = o->has_subsample ? o->subsample : STREAM_SUBSAMPLE_DEFAULT;
    if (p->info.subsample > total) p->info.subsample = total;
    p->info.step_lo = INFINITY, p->info.step_hi = -INFINITY;
    if (interrupt_before_run("mc")) goto fail;
    if (results_alloc(&p->blk, p->info.block) != 0 || results_alloc(&p->sub, p->info.subsample) != 0) {
        interrupt_before_run("mc");
        goto fail;
    }
    p->blk.extra_columns = p->sub.extra_columns = p->all.extra_columns = mc_extra_columns(cfg);
    p->blk.terrain_columns = p->sub.terrain_columns = p->all.terrain_columns = terrain_cfg_active(cfg);
    p->all.n = total;
    p->all.nstatus = (size_t)chute_sample_status_count();
    p->all.by_status = calloc(p->all.nstatus, sizeof *p->all.by_status);
    p->first_of = malloc(p->all.nstatus * sizeof *p->first_of);
    if (cfg->plan.nzones > 0) p->zone_in = calloc(cfg->plan.nzones + 1, sizeof *p->zone_in);
    if (p->all.terrain_columns) p->tacc = terrain_acc_new(cfg);
    if (!p->all.by_status || !p->first_of || (cfg->plan.nzones > 0 && !p->zone_in) ||
        (p->all.terrain_columns && !p->tacc)) {
        fprintf(stderr, "chute: out of memory\n");
        goto fail;
    }
    for (size_t st = 0; st < p->all.nstatus; st++) p->first_of[st] = SIZE_MAX;
    p->all.stream = p->sub.stream = &p->info;
    if (interrupt_before_run("mc") || mc_open_outputs(&w->d, dir) != 0) goto fail;
    if (!(p->scratch = scratch_open(&w->d))) goto fail;
    if (p->all.extra_columns && !(p->op.f = scratch_open(&w->d))) goto fail;
    if (cfg->release.has_geo) {
        geo_origin_init(&w->geo, cfg->release.latitude_deg, cfg->release.longitude_deg, cfg->release.position_m[0],
                        cfg->release.position_m[1], cfg->release.ground_altitude_m);
        w->g = &w->geo;
    }
    if (!(w->landings = out_begin(&w->d, &w->lf, "landings.csv"))) goto fail;
    report_landings_header(w->landings, &p->blk, w->g);
    *out = w;
    return 0;
fail:
    stream_writer_close(w);
    return -1;
}

mc_results *stream_writer_block(stream_writer *w) { return &w->p.blk; }
size_t stream_writer_block_size(const stream_writer *w) { return w->p.info.block; }

void stream_writer_reset_block(stream_writer *w, size_t n) { block_reset(&w->p.blk, n); }

int stream_writer_take(stream_writer *w, size_t base, size_t n)
{
    return take_block(&w->p, w->landings, w->g, w->cfg, base, n);
}

int stream_writer_finish(stream_writer *w, const chute_mc *mc, const run_info *info, int cancelled, double wall_s,
                         size_t resumed)
{
    stream_pass *p = &w->p;
    const cli_config *cfg = w->cfg;
    const size_t total = w->total;
    p->all.wall_s = wall_s;
    p->all.cancelled = cancelled;
    p->all.resumed = resumed;
    /* The samples never reached are not run. */
    size_t seen = 0;
    for (size_t st = 0; st < p->all.nstatus; st++) seen += p->all.by_status[st];
    p->all.by_status[CHUTE_SAMPLE_NOT_RUN] += total - seen;
    p->all.ok = p->all.by_status[CHUTE_SAMPLE_OK];
    p->all.finished = total - p->all.by_status[CHUTE_SAMPLE_NOT_RUN];
    p->all.failed = p->all.finished - p->all.ok;
    if (p->all.cancelled && p->all.finished == 0) {
        fprintf(stderr, "chute mc: interrupted (%s) before any sample finished: nothing written\n", interrupt_name());
        return EXIT_RUN_FAILED;
    }
    int write_ok = out_end(&w->d, &w->lf) == 0;
    w->landings = NULL;
    if (stream_stats(p->scratch, p->nok, p->sx, p->sy, &p->all, cfg) != 0) {
        if (p->far >= 0.0 && p->far > 1e100)
            fprintf(stderr, "chute mc: the farthest landing is sample %zu at x = %.6g m, y = %.6g m (a damaged or "
                            "edited sample file?)\n", p->far_at, p->far_xy[0], p->far_xy[1]);
        return EXIT_RUN_FAILED;
    }
    if (p->op.f && opening_stream_finish(&p->op, &p->all) != 0) return EXIT_RUN_FAILED;
    /* The drop zones' counts of the whole run, for summary.json, the text and the geo files. */
    p->all.zone_inside = p->sub.zone_inside = p->zone_in;
    p->all.zone_n = p->sub.zone_n = p->nok;
    p->all.terrain_acc = p->sub.terrain_acc = p->tacc;

    /* The subsample: its landed points for the scatter, the whole run's statistics on it. */
    size_t sub_n = p->info.subsample;
    p->sub.nok = 0;
    geo_origin own;
    for (size_t i = 0; i < sub_n; i++)
        if (p->sub.status[i] == CHUTE_SAMPLE_OK && isfinite(p->sub.x[i]) && isfinite(p->sub.y[i])) {
            results_plane_xy(&p->sub, results_projection(&p->sub, cfg, &own), i, &p->sub.okx[p->sub.nok],
                             &p->sub.oky[p->sub.nok]);
            p->sub.nok++;
        }
    p->info.sub_landed = p->sub.nok;
    p->sub.have_stats = p->all.have_stats;
    p->sub.sum = p->all.sum;
    memcpy(p->sub.ell, p->all.ell, sizeof p->sub.ell);
    p->sub.nwithin = p->all.nwithin;
    memcpy(p->sub.within, p->all.within, sizeof p->sub.within);

    char desc[128], title[320], ctitle[192];
    config_describe(cfg, desc, sizeof desc);
    if (p->info.subsample == total) /* the whole run: run_mc.c's title (and so its bytes) */
        snprintf(title, sizeof title, "Landing sites: %zu samples, %s", p->sub.nok, desc);
    else
        snprintf(title, sizeof title, "Landing sites: the first %zu of %zu samples (%zu landed; statistics of all %zu), %s",
                 p->info.subsample, total, p->sub.nok, p->all.nok, desc);
    snprintf(ctitle, sizeof ctitle, "Convergence with N: %s", desc);
    stream_outputs out = {&p->all, &p->sub, cfg, info, w->g, title, ctitle};
    int write_rc = write_ok ? write_rest(&w->d, &out) : -1;
    report_text(stdout, &p->all, cfg, info, &w->d);
    if (p->info.subsample < total) {
        const size_t nblocks = (total + p->info.block - 1) / p->info.block;
        fprintf(stdout, "  streamed      %zu block%s of %zu; scatter.svg%s show the first %zu samples\n", nblocks,
                nblocks == 1 ? "" : "s", p->info.block, w->g ? " and the geo files" : "", p->info.subsample);
    }
    if (write_rc == 0 && info->run_status == CHUTE_OK && p->all.have_stats) return EXIT_OK;
    if (!p->all.have_stats) explain(mc, p, cfg);
    return EXIT_RUN_FAILED;
}

/* Samples start .. in blocks from the library, into the writer (and appended to the checkpoint
 * ck, when given, before they are passed on). Returns chute_mc_run_range's status. */
static int run_blocks(stream_writer *w, chute_mc *mc, int quiet, size_t start, checkpoint *ck, double *wall_s)
{
    const size_t total = w->total, block = stream_writer_block_size(w);
    progress prog;
    progress_init(&prog, quiet, "mc ");
    progress_offset sp = {&prog, start, total};
    chute_mc_set_progress(mc, progress_offset_update, &sp, 0.2);
    interrupt_watch(mc);
    double t0 = now_s();
    int rc = CHUTE_OK;
    for (size_t base = start; base < total && rc == CHUTE_OK; base += block) {
        if (interrupt_requested()) {
            rc = CHUTE_E_CANCELLED;
            break;
        }
        size_t n = total - base < block ? total - base : block;
        stream_writer_reset_block(w, n);
        if (results_bind_range(stream_writer_block(w), mc, 0, n) != 0) {
            rc = -1;
            break;
        }
        rc = chute_mc_run_range(mc, base, n);
        if (rc != CHUTE_OK && rc != CHUTE_E_CANCELLED) {
            fprintf(stderr, "chute: the Monte Carlo run failed: %s\n", chute_mc_last_error(mc));
            break;
        }
        /* A block cut short by an interrupt is not kept: the checkpoint stays a prefix of the
         * samples, and a resume runs the block again. */
        if (ck && rc == CHUTE_OK && checkpoint_append(ck, stream_writer_block(w), base, n) != 0) {
            rc = -1;
            break;
        }
        if (stream_writer_take(w, base, n) != 0) rc = -1;
        sp.before += n;
    }
    *wall_s = now_s() - t0;
    interrupt_watch(NULL);
    progress_finish(&prog);
    chute_mc_set_progress(mc, NULL, NULL, 0.2);
    return rc;
}

static int refused(const char *why)
{
    fprintf(stderr, "chute mc: --stream %s\n", why);
    return EXIT_USAGE;
}

/*
 * --stream --checkpoint --resume: the checkpoint's samples, in index order a block at a time,
 * into the writer; *start gets their number. 0, or an exit code.
 */
static int resume_blocks(stream_writer *w, checkpoint *ck, size_t *start)
{
    const size_t total = w->total, block = stream_writer_block_size(w);
    *start = 0;
    while (ck->pending && *start < total) {
        size_t n = total - *start < block ? total - *start : block, got = 0;
        stream_writer_reset_block(w, n);
        if (checkpoint_read_next(ck, stream_writer_block(w), *start, n, &got) != 0) return EXIT_USAGE;
        if (got && stream_writer_take(w, *start, got) != 0) return EXIT_RUN_FAILED;
        *start += got;
    }
    if (ck->pending) {
        /* Every sample read: the file must end here. */
        size_t got = 0;
        stream_writer_reset_block(w, 1);
        if (checkpoint_read_next(ck, stream_writer_block(w), total, 1, &got) != 0) return EXIT_USAGE;
        if (got) {
            fprintf(stderr, "chute mc: the checkpoint %s holds more records than the run's %zu samples\n", ck->path,
                    total);
            return EXIT_USAGE;
        }
    }
    return 0;
}

int stream_run(const cli_opts *o, cli_config *cfg, cli_model *m, const char *dir)
{
    if (o->until) return refused("runs a fixed N: not with --until (give --samples N)");
    if (o->has_shard || mpi_env_size() > 1)
        return refused("runs in one process: not with --shard or MPI ranks (their writers hold the run's arrays; "
                       "see docs/cli.md, \"Large runs\")");
    checkpoint ck;
    memset(&ck, 0, sizeof ck);
    if (o->checkpoint) {
        /* The samples' file, as chute mc --checkpoint keeps it; here its records come in index order. */
        char fp[FINGERPRINT_HEX];
        if (fingerprint_compute(cfg, m->mc, fp) != 0) return EXIT_RUN_FAILED;
        shard_header h;
        mc_fill_header(&h, cfg, o, fp, 0, cfg->samples);
        size_t loaded = 0;
        int usage = 0;
        if (checkpoint_open(&ck, o->checkpoint, o->resume, &h, NULL, 0, NULL, &loaded, &usage) != 0) {
            checkpoint_close(&ck);
            return usage ? EXIT_USAGE : EXIT_RUN_FAILED;
        }
    }
    stream_writer *w = NULL;
    int exit_code = EXIT_RUN_FAILED;
    size_t start = 0;
    if (stream_writer_open(&w, o, cfg, dir) != 0) goto done;
    if (ck.pending) {
        if ((exit_code = resume_blocks(w, &ck, &start)) != 0) goto done;
        exit_code = EXIT_RUN_FAILED;
        if (start)
            fprintf(stderr, "chute mc: resuming from %s: %zu of %zu samples already done\n", o->checkpoint, start,
                    cfg->samples);
    }
    double wall_s = 0.0;
    int run_rc = run_blocks(w, m->mc, o->quiet, start, o->checkpoint ? &ck : NULL, &wall_s);
    if (run_rc == CHUTE_OK || run_rc == CHUTE_E_CANCELLED) {
        int threads = 0;
        chute_mc_get_effective_threads(m->mc, &threads);
        run_info info = {"mc", threads, run_rc, o->sets, o->nsets, NULL, NULL, m->sim, stability_json_last}; /* --set options into summary.json, as run_mc.c */
        exit_code = stream_writer_finish(w, m->mc, &info, run_rc == CHUTE_E_CANCELLED, wall_s, start);
    }
done:
    stream_writer_close(w);
    checkpoint_close(&ck);
    return exit_code;
}
