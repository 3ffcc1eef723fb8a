/* `chute sim`: one trajectory, the nominal one or Monte Carlo sample i, recorded in full. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "terrain_cfg.h"
#include "args.h"
#include "build.h"
#include "stability.h"
#include "commands.h"
#include "figures.h"
#include "geotrack.h"
#include "utm.h"
#include "interrupt.h"
#include "outfile.h"
#include "report.h"
#include "deploy_rules.h"

static void usage(FILE *f)
{
    fputs("usage: chute sim [CONFIG] [--sample i] [--out DIR] [--set KEY=VALUE]... [--quiet]\n"
          "\n"
          "One descent, recorded every outputs.record_interval_s (default 0.05 s).\n"
          "  CONFIG       YAML config (docs/cli.md); default: reference case P, canopy T1.\n"
          "  --sample i   the trajectory of Monte Carlo sample i of `chute mc CONFIG`: same gusts, same\n"
          "               uncertain inputs, same landing point to the last bit as row i of landings.csv.\n"
          "               Without it: the nominal descent (mean wind only, no gusts, no uncertain inputs).\n"
          "  --out DIR    output directory (created if missing; default outputs.dir or chute-out)\n"
          "  --set KEY=VALUE  override a config key after the file (repeatable; as in chute mc)\n"
          "  --quiet      accepted as by every command (a single descent draws no progress bar)\n"
          "\n"
          "Writes trajectory.csv (every recorded column), track.svg and altitude.svg and, with a\n"
          "geographic release, latitude/longitude columns, trajectory.kml and trajectory.geojson (3-D\n"
          "track), and prints the landing (numbers with 17 significant digits; UTM/MGRS with a\n"
          "geographic release). Exit status: 0 landed, 1 the run failed or was\n"
          "interrupted, 2 bad usage or config.\n",
          f);
}

/* Recorded rows: written to trajectory.csv as they come, and kept for the plots. */
typedef struct recording {
    FILE *f;
    long body;                /* offset of the first row in trajectory.csv (after the header) */
    double first_t, last_t;   /* of the attempt's first and last rows: a row before the last, or at
                               * the release time again, starts a new attempt */
    int attempts;             /* attempts seen (a retry at half the step starts again at release) */
    int write_failed;         /* the file could not be rewound for the retry */
    size_t n, cap;
    double *t, *px, *py, *pz, *cx, *cy, *cz, *lat, *lon;
    int out_of_memory;
    const geo_origin *geo;    /* a geographic release: latitude, longitude columns too */
    const chute_sim *sim;     /* ... which its track gives (chute_sim_get_geo_position) */
    double row_lat, row_lon;  /* of the row being written */
} recording;

/*
 * Rows kept for the plots: a plot of millions of points is no better than one of a million,
 * and a long run with a short record interval must not grow without bound (the CSV gets
 * every row all the same).
 */
#define KEEP_MAX_ROWS 2000000

static int keep(recording *rec, const double *row)
{
    if (rec->n == KEEP_MAX_ROWS) return -1;
    if (rec->n == rec->cap) {
        size_t ncap = rec->cap ? 2 * rec->cap : 1024;
        double **cols[9] = {&rec->t, &rec->px, &rec->py, &rec->pz, &rec->cx, &rec->cy, &rec->cz, &rec->lat, &rec->lon};
        for (int k = 0; k < 9; k++) {
            double *p = realloc(*cols[k], ncap * sizeof *p);
            if (!p) return -1;
            *cols[k] = p;
        }
        rec->cap = ncap;
    }
    size_t i = rec->n++;
    rec->t[i] = row[CHUTE_REC_TIME];
    rec->px[i] = row[CHUTE_REC_PAYLOAD_X];
    rec->py[i] = row[CHUTE_REC_PAYLOAD_Y];
    rec->pz[i] = row[CHUTE_REC_PAYLOAD_Z];
    rec->cx[i] = row[CHUTE_REC_CANOPY_X];
    rec->cy[i] = row[CHUTE_REC_CANOPY_Y];
    rec->cz[i] = row[CHUTE_REC_CANOPY_Z];
    rec->lat[i] = rec->row_lat;
    rec->lon[i] = rec->row_lon;
    return 0;
}

/*
 * A retried run (a divergence, then again at half the step from the release) records every
 * attempt from its first row: the rows of a failed attempt are dropped when the next one
 * starts (its time goes back), so trajectory.csv and the plots hold the accepted attempt only.
 */
static void new_attempt(recording *rec)
{
    rec->attempts++;
    rec->n = 0;
    rec->out_of_memory = 0;
    if (fflush(rec->f) != 0 || fseek(rec->f, rec->body, SEEK_SET) != 0 || ftruncate(fileno(rec->f), rec->body) != 0)
        rec->write_failed = 1;
}

static int on_row(void *user, const double *row, size_t ncolumns)
{
    recording *rec = user;
    if (rec->attempts == 0) rec->attempts = 1, rec->first_t = row[CHUTE_REC_TIME];
    else if (row[CHUTE_REC_TIME] < rec->last_t || row[CHUTE_REC_TIME] == rec->first_t) new_attempt(rec);
    rec->last_t = row[CHUTE_REC_TIME];
    for (size_t c = 0; c < ncolumns; c++) {
        if (c) fputc(',', rec->f);
        report_csv_number(rec->f, row[c]);
    }
    rec->row_lat = rec->row_lon = NAN;
    if (rec->geo) {
        double lat = NAN, lon = NAN; /* NaN: the track stopped near a pole */
        if (chute_sim_get_geo_position(rec->sim, &lat, &lon) == CHUTE_OK) fprintf(rec->f, ",%.9f,%.9f", lat, lon);
        else fputs(",nan,nan", rec->f);
        rec->row_lat = lat;
        rec->row_lon = lon;
    }
    fputc('\n', rec->f);
    if (!rec->out_of_memory && keep(rec, row) != 0) rec->out_of_memory = 1; /* plots only; the CSV goes on */
    return interrupt_requested(); /* non-zero stops the run */
}

static void recording_free(recording *rec)
{
    free(rec->t);
    free(rec->px);
    free(rec->py);
    free(rec->pz);
    free(rec->cx);
    free(rec->cy);
    free(rec->cz);
    free(rec->lat);
    free(rec->lon);
}

/* Status of a finished run as the name landings.csv uses for it. */
static const char *status_word(int rc)
{
    switch (rc) {
    case CHUTE_OK: return chute_sample_status_name(CHUTE_SAMPLE_OK);
    case CHUTE_E_DIVERGED: return chute_sample_status_name(CHUTE_SAMPLE_DIVERGED);
    case CHUTE_E_SOLVER: return chute_sample_status_name(CHUTE_SAMPLE_SOLVER_FAILED);
    case CHUTE_E_TIME_LIMIT: return chute_sample_status_name(CHUTE_SAMPLE_TIME_LIMIT);
    case CHUTE_E_CALLBACK: return chute_sample_status_name(CHUTE_SAMPLE_CALLBACK_FAILED);
    case CHUTE_E_CANCELLED: return "interrupted";
    default: return chute_status_name(rc);
    }
}

static void print_number(const char *name, double v)
{
    printf("  %-18s ", name);
    if (isfinite(v)) printf("%.17g\n", v);
    else printf("nan\n");
}

/* The files `chute sim` writes: its set in an output directory (outfile.h). */
static const char *const sim_set[] = {"trajectory.csv", "track.svg", "altitude.svg", "trajectory.kml",
                                      "trajectory.geojson", NULL};

/* trajectory.kml and trajectory.geojson (geotrack.h). 0, or -1 (a write failed, printed). */
static int write_geo(out_dir *d, const recording *rec, const geo_origin *geo, const char *title, const char *desc)
{
    geotrack g = {rec->n, rec->t, rec->px, rec->py, rec->pz, geo, title, desc, rec->lat, rec->lon};
    out_file of;
    FILE *f = out_begin(d, &of, "trajectory.kml");
    if (!f) return -1;
    geotrack_kml(f, &g);
    if (out_end(d, &of) != 0) return -1;
    f = out_begin(d, &of, "trajectory.geojson");
    if (!f) return -1;
    geotrack_geojson(f, &g);
    return out_end(d, &of);
}

int cmd_sim(int argc, char **argv)
{
    interrupt_install(); /* from the start: a signal during setup stops the command before any file exists */
    cli_opts o;
    int rc = args_parse("sim", argc, argv, OPT_CONFIG | OPT_OUT | OPT_SAMPLE, usage, &o);
    if (rc >= 0) return rc;
    cli_config cfg;
    if (args_load_config(&o, &cfg) != 0) {
        config_free(&cfg);
        return EXIT_USAGE;
    }
    const char *dir = args_out_dir(&o, &cfg);
    int exit_code = EXIT_USAGE;
    cli_model m;
    chute_sim *sim = NULL;
    out_dir d;
    memset(&d, 0, sizeof d);
    recording rec;
    memset(&rec, 0, sizeof rec);
    out_file traj;
    memset(&traj, 0, sizeof traj);

    if (build_model(&cfg, o.has_sample, &m) != 0) goto done_cfg;
    /* Does the settled nominal descent have a mode that grows (6-DOF)? Said after the run, at
     * the step the run took. */
    cli_stability stab;
    stability_check(&cfg, &m, &stab);
    /* The config is good: from here on a failure is the run's (exit 1), a bad drawn input too. */
    exit_code = EXIT_RUN_FAILED;
    double dt = cfg.step_s;
    char err[512] = "";
    if (o.has_sample) {
        if (chute_mc_sample_sim(m.mc, o.sample, &sim, err, sizeof err) != CHUTE_OK) {
            fprintf(stderr, "chute sim: --sample %zu cannot run (in `chute mc` it is a failed sample): %s\n", o.sample,
                    err);
            goto done;
        }
        chute_mc_get_step(m.mc, &dt); /* the step the Monte Carlo run uses, so the landing is the same */
    } else if (chute_sim_clone(m.sim, &sim, err, sizeof err) != CHUTE_OK) {
        fprintf(stderr, "chute sim: %s\n", err);
        goto done;
    }
    if (interrupt_before_run("sim") || out_dir_open(&d, dir, sim_set) != 0) goto done;

    rec.f = out_begin(&d, &traj, "trajectory.csv");
    if (!rec.f) goto done;
    geo_origin geo;
    if (cfg.release.has_geo) {
        geo_origin_init(&geo, cfg.release.latitude_deg, cfg.release.longitude_deg, cfg.release.position_m[0],
                        cfg.release.position_m[1], cfg.release.ground_altitude_m);
        rec.geo = &geo;
        rec.sim = sim;
    }
    /* Every record column of the library linked, however many it has. */
    for (int c = 0; c < chute_record_column_count(); c++)
        fprintf(rec.f, "%s%s", c ? "," : "", chute_record_column_name(c));
    if (rec.geo) fputs(",latitude_deg,longitude_deg", rec.f);
    fputc('\n', rec.f);
    rec.body = ftell(rec.f);
    if (chute_sim_set_recorder(sim, cfg.outputs.record_interval_s, on_row, &rec) != CHUTE_OK) {
        config_error(&cfg, "outputs.record_interval_s", "%s", chute_sim_last_error(sim));
        exit_code = EXIT_USAGE;
        goto done;
    }
    interrupt_install();
    interrupt_watch_sim(sim);
    /* As `chute mc` runs each sample (the auto step or step_s, with step_retries), so that
     * --sample i lands where row i of landings.csv does. */
    (void)dt;
    double dt_used = NAN;
    int run_rc = deploy_run(&cfg, sim, &dt_used);
    interrupt_watch_sim(NULL);
    if (rec.write_failed) {
        fprintf(stderr, "chute sim: trajectory.csv: cannot drop the rows of the failed attempt: %s\n", strerror(errno));
        exit_code = EXIT_RUN_FAILED;
        goto done;
    }
    stability_report("sim", &stab, dt_used);
    int write_failed = out_end(&d, &traj) != 0; /* then no plots either: nothing of the run gets committed */

    char desc[128], title[192];
    config_describe(&cfg, desc, sizeof desc);
    if (o.has_sample) snprintf(title, sizeof title, "Sample %zu (seed %llu), %s", o.sample, (unsigned long long)cfg.seed, desc);
    else snprintf(title, sizeof title, "Nominal descent (no gusts), %s", desc);
    if (cfg.outputs.plots && rec.out_of_memory && !write_failed)
        fprintf(stderr, "chute sim: no plots: more than %d rows or out of memory keeping them (trajectory.csv has "
                        "every row)\n", KEEP_MAX_ROWS);
    if (cfg.outputs.plots && rec.n > 0 && !rec.out_of_memory && !write_failed) {
        out_file of;
        FILE *f = out_begin(&d, &of, "track.svg");
        if (f) {
            figure_track(f, rec.n, rec.px, rec.py, rec.cx, rec.cy, title);
            write_failed |= out_end(&d, &of) != 0;
        } else write_failed = 1;
        f = out_begin(&d, &of, "altitude.svg");
        if (f) {
            figure_altitude(f, rec.n, rec.t, rec.pz, rec.cz, title);
            write_failed |= out_end(&d, &of) != 0;
        } else write_failed = 1;
    }

    if (rec.geo && rec.n > 0 && !write_failed) {
        if (rec.out_of_memory)
            fprintf(stderr, "chute sim: no trajectory.kml/geojson: the rows were not all kept (trajectory.csv has them)\n");
        else if (write_geo(&d, &rec, rec.geo, title, desc) != 0)
            write_failed = 1;
    }

    /* The files replace the previous run's together, or not at all. */
    if (out_commit(&d) != 0) write_failed = 1;

    double t_land = NAN, pos[3] = {NAN, NAN, NAN}, vel[3] = {NAN, NAN, NAN}, t_now = NAN, max_alpha = NAN;
    chute_sim_get_time(sim, &t_now);
    chute_sim_get_max_alpha(sim, &max_alpha);
    if (run_rc == CHUTE_OK) chute_sim_get_landing(sim, &t_land, pos, vel);
    else fprintf(stderr, "chute sim: the run stopped at t = %.3f s: %s\n", t_now,
                 run_rc == CHUTE_E_CANCELLED ? "interrupted" : chute_sim_last_error(sim));
    if (o.has_sample) printf("chute sim: sample %zu (seed %llu), %s\n", o.sample, (unsigned long long)cfg.seed, desc);
    else printf("chute sim: nominal descent (mean wind only), %s\n", desc);
    printf("  %-18s %s\n", "status", status_word(run_rc));
    print_number("x_m", pos[0]);
    print_number("y_m", pos[1]);
    double lat = NAN, lon = NAN;
    if (rec.geo && run_rc == CHUTE_OK && chute_sim_get_landing_geo(sim, &lat, &lon) != CHUTE_OK)
        fprintf(stderr, "chute sim: no landing latitude/longitude: the track passed within 1 m of the pole\n");
    if (rec.geo && run_rc == CHUTE_OK && isfinite(lat)) {
        printf("  %-18s %.7f\n  %-18s %.7f\n", "latitude_deg", lat, "longitude_deg", lon);
        utm_coord u;
        char buf[64];
        if (utm_from_latlon(lat, lon, &u) == 0) {
            utm_text(&u, buf, sizeof buf);
            printf("  %-18s %s\n", "utm", buf);
            if (utm_mgrs(&u, buf, sizeof buf) == 0) printf("  %-18s %s\n", "mgrs", buf);
        }
    }
    print_number("t_land_s", t_land);
    if (terrain_cfg_active(&cfg)) {
        /* on a terrain: the ground where it landed */
        double hz = NAN, slope = NAN;
        chute_sim_get_landing_ground(sim, &hz, NULL, &slope);
        print_number("land_z_m", hz);
        print_number("land_slope_deg", slope);
    }
    print_number("impact_speed_m_s", sqrt(vel[0] * vel[0] + vel[1] * vel[1] + vel[2] * vel[2]));
    print_number("max_alpha_deg", max_alpha);
    print_number("step_s", dt_used);
    /* A retry: which attempt stood, and when and why the first one failed. */
    int retries = 0, retry_rc = CHUTE_OK;
    double t_fail = NAN, dt_fail = NAN;
    char why[512] = "";
    chute_sim_get_retry(sim, &retries, &t_fail, &dt_fail, &retry_rc, why, sizeof why);
    printf("  %-18s %d\n", "retries", retries);
    if (retries > 0)
        printf("  %-18s the run at step %.6g s stopped at t = %.6g s (%s: %s); rerun from the release %d time%s, "
               "down to step %.6g s; trajectory.csv holds the last attempt only\n",
               "retry", dt_fail, t_fail, status_word(retry_rc), why, retries, retries == 1 ? "" : "s", dt_used);
    double riser = NAN;
    chute_sim_get_max_riser_tension(sim, &riser, NULL);
    print_number("max_riser_tension_N", riser);
    /* The opening shock as a planner reads it (chute_sim_get_peak: located, with its error). */
    double pk_T_err = NAN, pk_tT = NAN, pk_g = NAN, pk_tg = NAN, pk_q = NAN, pk_tq = NAN;
    chute_sim_get_peak(sim, CHUTE_PEAK_RISER_TENSION, NULL, &pk_tT, &pk_T_err);
    chute_sim_get_peak(sim, CHUTE_PEAK_G_LOAD, &pk_g, &pk_tg, NULL);
    chute_sim_get_peak(sim, CHUTE_PEAK_DYNAMIC_PRESSURE, &pk_q, &pk_tq, NULL);
    print_number("t_max_riser_tension_s", pk_tT);
    print_number("max_riser_tension_error_N", pk_T_err);
    print_number("max_g_load", pk_g);
    print_number("t_max_g_load_s", pk_tg);
    print_number("max_dynamic_pressure_Pa", pk_q);
    print_number("t_max_dynamic_pressure_s", pk_tq);
    /* The stages (deployment keys): when each fired, and the full inflation. */
    size_t nstages = 0;
    chute_sim_get_stage_count(sim, &nstages);
    for (size_t k = 0, disreefs = 0; k < nstages; k++) {
        int kind;
        double ts = NAN, zs = NAN;
        chute_sim_get_stage(sim, k, &kind, NULL, NULL);
        chute_sim_get_stage_time(sim, k, &ts, &zs);
        char stage[32], name[48];
        if (kind == CHUTE_STAGE_DISREEF) snprintf(stage, sizeof stage, "disreef%zu", ++disreefs);
        else snprintf(stage, sizeof stage, "%s", chute_stage_kind_name(kind));
        snprintf(name, sizeof name, "t_%s_s", stage);
        print_number(name, ts);
        snprintf(name, sizeof name, "z_%s_m", stage);
        print_number(name, zs);
    }
    if (nstages) {
        double tf = NAN, zf = NAN;
        chute_sim_get_full_inflation_time(sim, &tf, &zf);
        print_number("t_full_open_s", tf);
        print_number("z_full_open_m", zf);
    }
    printf("  %-18s %zu\n", "rows", rec.n);
    printf("  %-18s %s/:", "files in", d.path);
    for (size_t i = 0; i < d.nfiles; i++) printf(" %s", d.files[i]);
    printf("\n");
    if (run_rc == CHUTE_OK && !write_failed) exit_code = EXIT_OK;
done:
    if (traj.f) out_cancel(&d, &traj);
    recording_free(&rec);
    out_dir_close(&d);
    chute_sim_destroy(sim);
    model_free(&m);
done_cfg:
    config_free(&cfg);
    return exit_code;
}
