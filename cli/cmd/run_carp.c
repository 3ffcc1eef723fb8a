/*
 * `chute carp`: the computed air release point (CARP) and the release window.
 *
 * The release is at the aircraft's ground speed along its track (carp.heading_deg,
 * carp.ground_speed_m_s; by default the release velocity's). The first Monte Carlo run is
 * released where the config says; each next one is moved by the miss of the last one's mean
 * landing (a fixed point on the mean landing, docs/model.md Eq. 41). With a wind that depends
 * only on altitude the cloud moves rigidly with the release point, so the second run is the
 * check: its mean lands on the aim point up to rounding. With a 3-D wind field it is the
 * iteration, stopped at carp.tolerance_m or carp.max_iterations runs. The last run's cloud,
 * shifted along the track, gives P(in zone) against the along-track offset and the window.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "terrain_cfg.h"
#include "release_cfg.h"
#include "args.h"
#include "build.h"
#include "carp_run.h"
#include "commands.h"
#include "interrupt.h"
#include "limits.h"
#include "mcexec.h"
#include "outfile.h"
#include "report.h"

#define DEG (3.14159265358979323846 / 180.0)

static void usage(FILE *f)
{
    fputs("usage: chute carp CONFIG [--out DIR] [--samples N] [--seed S] [--threads T] [--quiet]\n"
          "                  [--memory-limit SIZE]\n"
          "\n"
          "Computed air release point: where to release along the aircraft's track (carp.heading_deg,\n"
          "carp.ground_speed_m_s) so that the mean landing is on the target (or the centroid of a zone),\n"
          "and the release window: the stretch of track over which P(landing in the zone) >= carp.threshold.\n"
          "With a wind that depends only on altitude the landing cloud moves rigidly with the release\n"
          "point: one Monte Carlo run gives the curve and a second, released at the CARP, checks it.\n"
          "With a 3-D wind field (profile.grib_3d) the release point is iterated.\n"
          "\n"
          "  CONFIG        YAML config with a carp table (docs/cli.md) and, for the window, zones\n"
          "  --out DIR     output directory (default outputs.dir or chute-out)\n"
          "  --samples N, --seed S, --threads T, --quiet, --memory-limit SIZE: as for chute mc\n"
          "\n"
          "Writes carp.json, carp.csv (P against the along-track offset), carp.svg, landings.csv (the\n"
          "cloud released at the CARP), report.html (all of it on a map) and, with a geographic release,\n"
          "carp.geojson and carp.kml.\n"
          "Exit status: 0 success, 1 run failed or did not converge, 2 bad usage or config.\n",
          f);
}

/* Heading, speed and aim point from the config; the release velocity set along the track. */
static int setup(cli_config *cfg, carp_solution *s)
{
    const cfg_plan *pl = &cfg->plan;
    double *v = cfg->release.velocity_m_s;
    double vh = hypot(v[0], v[1]);
    s->heading_deg = isnan(pl->carp.heading_deg) ? NAN : release_true_heading(cfg, pl->carp.heading_deg);
    s->speed_m_s = pl->carp.ground_speed_m_s;
    if (cfg->release.airspeed && (isnan(s->heading_deg) || isnan(s->speed_m_s))) {
        /* The window lies along the track over the ground, which an airspeed does not give before the wind. */
        config_error(cfg, isnan(s->heading_deg) ? "carp.heading_deg" : "carp.ground_speed_m_s",
                     "needed with a release given by airspeed: the release window lies along the track over the "
                     "ground (give carp.heading_deg and carp.ground_speed_m_s or carp.ground_speed_kt)");
        return -1;
    }
    if (isnan(s->heading_deg)) {
        if (!(vh > 0)) {
            config_error(cfg, "carp.heading_deg", "needed: release.velocity_m_s has no horizontal part to take it from");
            return -1;
        }
        s->heading_deg = atan2(v[0], v[1]) / DEG;
    }
    if (isnan(s->speed_m_s)) s->speed_m_s = vh; /* 0 is allowed: a hovering release, no times */
    s->heading_deg = fmod(s->heading_deg, 360.0);
    if (s->heading_deg < 0) s->heading_deg += 360.0;
    chute_carp_track(s->heading_deg, s->u); /* finite: a valid heading, reduced to [0, 360) */
    v[0] = s->speed_m_s * s->u[0];
    v[1] = s->speed_m_s * s->u[1];

    int point = pl->carp.aim_point;
    int target_given = config_find_mark(cfg, "target") != NULL;
    if (point < 0) point = target_given || pl->nzones == 0 ? CARP_POINT_TARGET : CARP_POINT_ZONE;
    s->have_zone = pl->nzones > 0;
    s->zone = pl->carp.zone;
    if (point == CARP_POINT_ZONE) {
        if (!s->have_zone) {
            config_error(cfg, "carp.aim_point", "zone: the config has no zones");
            return -1;
        }
        s->aim[0] = pl->zones[s->zone].centroid[0];
        s->aim[1] = pl->zones[s->zone].centroid[1];
        s->aim_source = "zone centroid";
    } else {
        s->aim[0] = cfg->target.x_m;
        s->aim[1] = cfg->target.y_m;
        s->aim_source = target_given ? "target" : "target (default: below the release)";
    }
    if (pl->carp.aim == CARP_AIM_MAX_P && !s->have_zone) {
        config_error(cfg, "carp.aim", "max_p needs a zone (zones:)");
        return -1;
    }
    s->threshold = pl->carp.threshold;
    /* Only a 3-D wind field, a terrain or the Earth's curvature depends on the horizontal
     * position (zoned gusts): with any of them the release point is iterated. A geographic
     * release's drift, as latitude/longitude, changes with the latitude it starts from (at
     * 65 deg a 10 km shift north turns a 16 km drift's projection by some 40 m). */
    s->rigid = !cfg->weather.grib_3d && !terrain_cfg_active(cfg) && !cfg->release.has_geo;
    return 0;
}

/*
 * One Monte Carlo run released at p; r gets the results. 0, or an exit code. A 3-D wind field
 * is anchored at (release latitude/longitude, release x/y): the release's geographic point moves
 * with it (through geo, the config's own origin), else the field would move with the release.
 */
static int run_at(cli_config *cfg, const double p[2], const geo_origin *geo, const cli_opts *o, mc_results *r,
                  size_t k)
{
    cfg->release.position_m[0] = p[0];
    cfg->release.position_m[1] = p[1];
    /* a terrain too: its tiles are placed by the release's latitude/longitude; and the
     * payload's geographic track starts there */
    if (geo) geo_to_latlon(geo, p[0], p[1], &cfg->release.latitude_deg, &cfg->release.longitude_deg);
    cli_model m;
    if (build_model(cfg, 1, &m) != 0) return EXIT_USAGE;
    int rc = EXIT_RUN_FAILED;
    memset(r, 0, sizeof *r);
    if (results_alloc(r, cfg->samples) != 0) goto done;
    r->proj = geo; /* the statistics in the first release's tangent plane, as the aim and the zones */
    char label[32];
    snprintf(label, sizeof label, "carp run %zu ", k + 1);
    int run_rc = mcexec_run(m.mc, r, o->quiet, label);
    if (run_rc != CHUTE_OK || r->cancelled) {
        fprintf(stderr, "chute carp: run %zu %s\n", k + 1, r->cancelled ? "interrupted" : "failed");
        goto done;
    }
    if (results_compute(r, cfg) != 0) goto done;
    if (!r->have_stats) {
        fprintf(stderr, "chute carp: run %zu: fewer than 2 samples landed (%zu ok of %zu)\n", k + 1, r->ok,
                r->finished);
        goto done;
    }
    rc = EXIT_OK;
done:
    model_free(&m);
    return rc;
}

static int write_file(out_dir *d, const char *name, void (*write)(FILE *, const carp_solution *, const cli_config *),
                      const carp_solution *s, const cli_config *cfg)
{
    out_file of;
    FILE *f = out_begin(d, &of, name);
    if (!f) return -1;
    write(f, s, cfg);
    return out_end(d, &of);
}

static void w_csv(FILE *f, const carp_solution *s, const cli_config *c) { (void)c; carp_write_csv(f, s); }
static void w_landings(FILE *f, const carp_solution *s, const cli_config *c)
{
    (void)c;
    report_landings_csv(f, s->cloud, s->geo);
}

static const char *const carp_set[] = {"carp.json", "carp.csv", "carp.svg", "landings.csv", "carp.geojson",
                                       "carp.kml",  "report.html", NULL};

/* One run of the CARP solve (chute_carp_solve): released at p, recorded in s->iter, the
 * last two runs' results kept (the last is the cloud of the outputs). */
typedef struct carp_ctx {
    cli_config *cfg;
    carp_solution *s;
    const cli_opts *o;
    mc_results *runs; /* [2] */
    mc_results *last;
    int exit_code;
} carp_ctx;

static int carp_run(void *user, size_t k, const double p[2], double mean[2])
{
    carp_ctx *c = user;
    mc_results *r = &c->runs[k % 2];
    results_free(r);
    int rr = run_at(c->cfg, p, c->s->geo, c->o, r, k);
    if (rr != EXIT_OK) {
        c->exit_code = rr;
        return -1;
    }
    c->last = r;
    carp_iter *it = &c->s->iter[c->s->niter++];
    it->release[0] = p[0], it->release[1] = p[1];
    it->mean[0] = r->sum.mean[0], it->mean[1] = r->sum.mean[1];
    it->se[0] = r->sum.se_mean[0], it->se[1] = r->sum.se_mean[1];
    it->residual_m = hypot(c->s->aim[0] - it->mean[0], c->s->aim[1] - it->mean[1]);
    mean[0] = it->mean[0], mean[1] = it->mean[1];
    return 0;
}

int cmd_carp(int argc, char **argv)
{
    interrupt_install();
    cli_opts o;
    int rc = args_parse("carp", argc, argv,
                        OPT_CONFIG | OPT_OUT | OPT_SAMPLES | OPT_SEED | OPT_THREADS | OPT_QUIET | OPT_MEMORY, usage, &o);
    if (rc >= 0) return rc;
    cli_config cfg;
    if (args_load_config(&o, &cfg) != 0) {
        config_free(&cfg);
        return EXIT_USAGE;
    }
    static carp_solution s; /* large (the iterations): not on the stack */
    memset(&s, 0, sizeof s);
    mc_results runs[2];     /* the last run and the one before */
    memset(runs, 0, sizeof runs);
    out_dir d;
    memset(&d, 0, sizeof d);
    int exit_code = EXIT_USAGE;
    const double release0[2] = {cfg.release.position_m[0], cfg.release.position_m[1]};
    geo_origin geo;
    if (cfg.release.has_geo)
        geo_origin_init(&geo, cfg.release.latitude_deg, cfg.release.longitude_deg, release0[0], release0[1],
                        cfg.release.ground_altitude_m);
    s.geo = cfg.release.has_geo ? &geo : NULL;
    if (setup(&cfg, &s) != 0) goto done;
    if (limit_check_memory(&cfg, 2.0 * (double)RESULTS_BYTES_PER_SAMPLE, o.memory_limit) != 0) goto done;
    if (interrupt_before_run("carp") || out_dir_open(&d, args_out_dir(&o, &cfg), carp_set) != 0) {
        exit_code = EXIT_RUN_FAILED;
        goto done;
    }

    /* The fixed point p_{k+1} = p_k + (aim - mean_k): the library's, each run made here. */
    int max_runs = cfg.plan.carp.max_iterations;
    if (max_runs > CARP_MAX_RUNS) max_runs = CARP_MAX_RUNS;
    carp_ctx ctx = {&cfg, &s, &o, runs, NULL, EXIT_OK};
    size_t nruns = 0;
    int rc_solve = chute_carp_solve(carp_run, &ctx, release0, s.aim, s.rigid, cfg.plan.carp.tolerance_m,
                                    (size_t)max_runs, &nruns, &s.converged, s.carp_mean);
    if (rc_solve != CHUTE_OK) {
        exit_code = ctx.exit_code != EXIT_OK ? ctx.exit_code : EXIT_RUN_FAILED;
        goto done;
    }
    mc_results *last = ctx.last;
    const carp_iter *fin = &s.iter[s.niter - 1];
    s.drift[0] = fin->mean[0] - fin->release[0], s.drift[1] = fin->mean[1] - fin->release[1];
    s.cloud = last;
    s.carp[0] = s.carp_mean[0], s.carp[1] = s.carp_mean[1];
    if (s.have_zone) {
        /* The cloud of the last run, moved to carp_mean (exact when rigid). */
        double shift[2] = {s.carp_mean[0] - fin->release[0], s.carp_mean[1] - fin->release[1]};
        double *sx = malloc(last->nok * sizeof *sx), *sy = malloc(last->nok * sizeof *sy);
        int crc = -1;
        if (sx && sy) {
            for (size_t i = 0; i < last->nok; i++) sx[i] = last->okx[i] + shift[0], sy[i] = last->oky[i] + shift[1];
            crc = carp_curve_compute(&cfg, s.zone, last->nok, sx, sy, s.u, cfg.plan.carp.half_length_m,
                                     cfg.plan.carp.step_m, s.threshold, &s.curve);
        } else {
            fprintf(stderr, "chute carp: out of memory\n");
        }
        free(sx);
        free(sy);
        if (crc != 0) {
            exit_code = EXIT_RUN_FAILED;
            goto done;
        }
        if (cfg.plan.carp.aim == CARP_AIM_MAX_P) {
            s.best_offset_m = s.curve.s[s.curve.best];
            s.carp[0] += s.best_offset_m * s.u[0];
            s.carp[1] += s.best_offset_m * s.u[1];
        }
    }
    const double dc[2] = {s.carp[0] - s.aim[0], s.carp[1] - s.aim[1]};
    s.along_m = dc[0] * s.u[0] + dc[1] * s.u[1];
    s.cross_m = dc[0] * s.u[1] - dc[1] * s.u[0];

    /* The outputs describe the config as given: its release point back. */
    cfg.release.position_m[0] = release0[0];
    cfg.release.position_m[1] = release0[1];
    if (s.geo) cfg.release.latitude_deg = geo.lat0_deg, cfg.release.longitude_deg = geo.lon0_deg;
    struct { const char *name; void (*write)(FILE *, const carp_solution *, const cli_config *); int wanted; } files[] = {
        {"carp.json", carp_write_json, 1},        {"carp.csv", w_csv, s.have_zone},
        {"carp.svg", carp_write_svg, s.have_zone && cfg.outputs.plots}, {"landings.csv", w_landings, 1},
        {"carp.geojson", carp_write_geojson, s.geo != NULL}, {"carp.kml", carp_write_kml, s.geo != NULL},
    };
    int wrc = 0;
    for (size_t i = 0; i < sizeof files / sizeof files[0] && wrc == 0; i++)
        if (files[i].wanted) wrc = write_file(&d, files[i].name, files[i].write, &s, &cfg);
    if (wrc == 0) wrc = out_commit(&d);
    carp_write_text(stdout, &s, &cfg);
    if (d.path) {
        printf("  files in      %s/:", d.path);
        for (size_t i = 0; i < d.nfiles; i++) printf(" %s", d.files[i]);
        putchar('\n');
    }
    exit_code = wrc == 0 && (s.rigid || s.converged) ? EXIT_OK : EXIT_RUN_FAILED;
    if (!s.rigid && !s.converged)
        fprintf(stderr, "chute carp: not converged after %zu runs (residual %.3f m > carp.tolerance_m %g m)\n",
                s.niter, fin->residual_m, cfg.plan.carp.tolerance_m);
done:
    carp_curve_free(&s.curve);
    out_dir_close(&d);
    results_free(&runs[0]);
    results_free(&runs[1]);
    config_free(&cfg);
    return exit_code;
}
