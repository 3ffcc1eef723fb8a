/* Monte Carlo report files and text summary: see report.h. */
#include "terrain_stats.h"
#include "report.h"
#include "opening.h"
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "configjson.h"
#include "json.h"
#include "utm.h"
#include "zone.h"

#define RAD2DEG (180.0 / 3.14159265358979323846)

void report_csv_number(FILE *f, double v)
{
    if (isfinite(v)) fprintf(f, "%.17g", v);
}

void report_landings_csv(FILE *f, const mc_results *r, const geo_origin *geo)
{
    report_landings_header(f, r, geo);
    report_landings_rows(f, r, geo, 0);
}

void report_landings_header(FILE *f, const mc_results *r, const geo_origin *geo)
{
    fputs("index,x_m,y_m,t_land_s,impact_speed_m_s,max_alpha_deg,status", f);
    if (geo) fputs(",lat_deg,lon_deg", f);
    if (r->extra_columns)
        fputs(",step_s,t_drogue_s,t_deploy_s,t_line_stretch_s,t_full_open_s,max_riser_tension_N,max_g_load,"
              "t_max_g_load_s,max_dynamic_pressure_Pa,max_riser_tension_error_N",
              f);
    if (r->terrain_columns) fputs(",land_z_m,land_slope_deg", f);
    fputc('\n', f);
}

void report_landings_rows(FILE *f, const mc_results *r, const geo_origin *geo, size_t index0)
{
    for (size_t i = 0; i < r->n; i++) {
        if (r->status[i] == CHUTE_SAMPLE_NOT_RUN) continue;
        fprintf(f, "%zu,", index0 + i);
        const double v[5] = {r->x[i], r->y[i], r->t[i], r->speed[i], r->alpha[i]};
        for (int k = 0; k < 5; k++) {
            report_csv_number(f, v[k]);
            fputc(',', f);
        }
        fputs(chute_sample_status_name(r->status[i]), f);
        if (geo) {
            double lat = NAN, lon = NAN;
            results_latlon(r, geo, i, &lat, &lon); /* the library's track */
            fputc(',', f);
            report_csv_number(f, lat);
            fputc(',', f);
            report_csv_number(f, lon);
        }
        if (r->extra_columns) {
            const double e[10] = {r->step[i], r->t_drogue[i], r->t_deploy[i], r->t_ls[i],     r->t_full[i],
                                  r->riser[i], r->g_load[i],  r->t_g_load[i], r->q_max[i], r->riser_err[i]};
            for (int k = 0; k < 10; k++) {
                fputc(',', f);
                report_csv_number(f, e[k]);
            }
        }
        if (r->terrain_columns) {
            fputc(',', f);
            report_csv_number(f, r->land_z[i]);
            fputc(',', f);
            report_csv_number(f, r->land_slope[i]);
        }
        fputc('\n', f);
    }
}

int report_has_inputs(const cli_config *cfg)
{
    for (size_t i = 0; i < cfg->ninputs; i++)
        if (cfg->inputs[i].distribution != CHUTE_DIST_NONE) return 1;
    return 0;
}

void report_inputs_csv(FILE *f, const mc_results *r, const cli_config *cfg, const chute_mc *mc)
{
    size_t cap = (size_t)chute_mc_input_count();
    double *v = malloc((cap ? cap : 1) * sizeof *v);
    if (!v) {
        fputs("# out of memory\n", f); /* the write of the file then fails on the reader's side only */
        return;
    }
    fputs("index", f);
    for (size_t i = 0; i < cfg->ninputs && i < cap; i++)
        if (cfg->inputs[i].distribution != CHUTE_DIST_NONE) fprintf(f, ",%s", chute_mc_input_name((int)i));
    fputc('\n', f);
    for (size_t s = 0; s < r->n; s++) {
        if (r->status[s] == CHUTE_SAMPLE_NOT_RUN) continue;
        int ok = chute_mc_sample_inputs(mc, s, v, cap, NULL) == CHUTE_OK;
        fprintf(f, "%zu", s);
        for (size_t i = 0; i < cfg->ninputs && i < cap; i++) {
            if (cfg->inputs[i].distribution == CHUTE_DIST_NONE) continue;
            fputc(',', f);
            if (ok) report_csv_number(f, v[i]);
        }
        fputc('\n', f);
    }
    free(v);
}

/* The steps the finished samples used, and how many ran at less than a fixed step_s (retried). */
static void step_stats(const mc_results *r, const cli_config *cfg, double *lo, double *hi, size_t *retried)
{
    *lo = INFINITY, *hi = -INFINITY, *retried = 0;
    if (r->stream) { /* a streamed run (stream.h) kept them as it went */
        *lo = r->stream->step_lo, *hi = r->stream->step_hi, *retried = r->stream->step_retried;
        return;
    }
    for (size_t i = 0; i < r->n; i++) {
        if (r->status[i] == CHUTE_SAMPLE_NOT_RUN || !isfinite(r->step[i])) continue;
        if (r->step[i] < *lo) *lo = r->step[i];
        if (r->step[i] > *hi) *hi = r->step[i];
        if (!cfg->deploy.step_auto && r->step[i] < cfg->step_s) (*retried)++;
    }
}

/* Failed samples are left out of the statistics: a bias when failures depend on the inputs. */
static double failed_fraction(const mc_results *r) { return r->finished ? (double)r->failed / (double)r->finished : 0.0; }

void report_convergence_csv(FILE *f, const mc_results *r)
{
    fputs("n,mean_x_m,mean_y_m,std_x_m,std_y_m\n", f);
    for (size_t k = 0; k < r->nconv; k++) {
        fprintf(f, "%zu,", r->conv_n[k]);
        report_csv_number(f, r->conv_mean_x[k]);
        fputc(',', f);
        report_csv_number(f, r->conv_mean_y[k]);
        fputc(',', f);
        report_csv_number(f, r->conv_std_x[k]);
        fputc(',', f);
        report_csv_number(f, r->conv_std_y[k]);
        fputc('\n', f);
    }
}

/* Samples per second of this process: a resumed run's samples from the checkpoint took no time now. */
static double rate(const mc_results *r)
{
    const size_t run_now = r->finished > r->resumed ? r->finished - r->resumed : 0;
    return r->wall_s > 0 ? (double)run_now / r->wall_s : 0.0;
}

void report_summary_json(FILE *f, const mc_results *r, const cli_config *cfg, const run_info *info,
                         const geo_origin *geo)
{
    json_w w;
    json_init(&w, f);
    json_object(&w, NULL);
    json_string(&w, "tool", "chute");
    json_string(&w, "command", info->command);
    json_string(&w, "library_version", chute_version());
    /* The --set options as given, in order (the config below already has them applied). */
    json_array(&w, "sets");
    for (size_t i = 0; info->sets && i < info->nsets; i++) json_string(&w, NULL, info->sets[i]);
    json_end(&w);

    json_object(&w, "run");
    json_uint(&w, "samples", r->n);
    json_uint(&w, "seed", (unsigned long long)cfg->seed);
    json_number(&w, "step_s", cfg->step_s);
    json_string(&w, "step_mode", cfg->deploy.step_auto ? "auto" : "fixed");
    json_int(&w, "step_retries", cfg->deploy.retries);
    json_number(&w, "time_limit_s", cfg->time_limit_s);
    json_int(&w, "threads_requested", cfg->threads);
    json_int(&w, "threads", info->threads);
    json_number(&w, "wall_time_s", r->wall_s);
    json_number(&w, "samples_per_s", rate(r));
    json_bool(&w, "cancelled", r->cancelled);
    json_string(&w, "status", chute_status_name(info->run_status));
    json_end(&w);
    if (info->until && info->until_out) until_json(&w, info->until, info->until_out);

    /* Counts as the library gives them: ok + failed = finished, the rest not run. */
    json_object(&w, "counts");
    json_uint(&w, "requested", r->n);
    json_uint(&w, "finished", r->finished);
    json_uint(&w, "ok", r->ok);
    json_uint(&w, "failed", r->failed);
    json_uint(&w, "not_run", r->by_status[CHUTE_SAMPLE_NOT_RUN]);
    json_object(&w, "by_status");
    for (size_t s = 0; s < r->nstatus; s++) json_uint(&w, chute_sample_status_name((int)s), r->by_status[s]);
    json_end(&w);
    json_end(&w);
    /* Every failure class of the library linked (their sum is counts.failed). */
    json_object(&w, "failures");
    for (size_t s = 0; s < r->nstatus; s++)
        if (results_is_failure((int)s)) json_uint(&w, chute_sample_status_name((int)s), r->by_status[s]);
    json_end(&w);

    /* The step each sample finally used (auto: its own system's; halved on divergence). */
    double lo, hi;
    size_t retried;
    step_stats(r, cfg, &lo, &hi, &retried);
    json_object(&w, "steps");
    if (isfinite(lo)) json_number(&w, "min_s", lo), json_number(&w, "max_s", hi);
    else json_null(&w, "min_s"), json_null(&w, "max_s");
    if (cfg->deploy.step_auto) json_null(&w, "retried");
    else json_uint(&w, "retried", retried);
    json_end(&w);
    json_array(&w, "warnings");
    if (r->failed > 0) {
        char msg[320];
        snprintf(msg, sizeof msg,
                 "%zu of %zu finished samples (%.2f %%) failed even after %d halving%s of the step and are left out of "
                 "the statistics: if failing depends on the inputs (a light payload, a hard opening), the statistics "
                 "of the others are biased",
                 r->failed, r->finished, 100.0 * failed_fraction(r), cfg->deploy.retries,
                 cfg->deploy.retries == 1 ? "" : "s");
        json_object(&w, NULL);
        json_string(&w, "kind", "failed_samples");
        json_uint(&w, "count", r->failed);
        json_number(&w, "fraction", failed_fraction(r));
        json_string(&w, "message", msg);
        json_end(&w);
    }
    json_end(&w);
    opening_json(&w, r);
    if (info->stability_json) info->stability_json(&w);

    if (r->have_stats) {
        const chute_stats_summary *s = &r->sum;
        json_object(&w, "stats");
        json_uint(&w, "n", s->n);
        json_numbers(&w, "mean", 2, s->mean);
        json_numbers(&w, "std", 2, s->std);
        json_numbers(&w, "cov", 3, s->cov);
        json_numbers(&w, "se_mean", 2, s->se_mean);
        json_numbers(&w, "se_std", 2, s->se_std);
        json_number(&w, "cep_mean", s->cep_mean);
        json_number(&w, "se_cep_mean", s->se_cep_mean);
        json_number(&w, "cep_target", s->cep_target);
        json_number(&w, "se_cep_target", s->se_cep_target);
        json_numbers(&w, "target", 2, s->target);
        json_end(&w);
        json_array(&w, "ellipses");
        for (int k = 0; k < RES_NELLIPSES; k++) {
            const res_ellipse *e = &r->ell[k];
            json_object(&w, NULL);
            json_number(&w, "p", e->p);
            json_number(&w, "semi_major_m", e->semi_major_m);
            json_number(&w, "semi_minor_m", e->semi_minor_m);
            json_number(&w, "angle_rad", e->angle_rad);
            json_number(&w, "angle_deg", e->angle_rad * RAD2DEG);
            json_number(&w, "bearing_deg", results_axis_bearing_deg(e->angle_rad));
            json_end(&w);
        }
        json_end(&w);
        json_array(&w, "within_target");
        for (size_t k = 0; k < r->nwithin; k++) {
            const res_within *q = &r->within[k];
            json_object(&w, NULL);
            json_number(&w, "radius_m", q->radius_m);
            json_number(&w, "fraction", q->fraction);
            json_number(&w, "lo", q->lo);
            json_number(&w, "hi", q->hi);
            json_end(&w);
        }
        json_end(&w);
    } else {
        json_null(&w, "stats");
        json_null(&w, "ellipses");
        json_null(&w, "within_target");
    }
    zone_json(&w, r, cfg); /* drop zones, when the config has any */
    terrain_stats_json(&w, r, cfg); /* landing heights and slopes, on a terrain */
    stream_json(&w, r);    /* a streamed run: its blocks and the subsample of the plots */

    if (geo) {
        json_object(&w, "geo");
        json_string(&w, "method", "WGS84: each landing's latitude/longitude integrated along its track (local "
                                  "east/north); statistics and zones in the east-north tangent plane at the "
                                  "release point (radii of curvature there)");
        json_number(&w, "release_latitude_deg", cfg->release.latitude_deg);
        json_number(&w, "release_longitude_deg", cfg->release.longitude_deg);
        double lat, lon;
        geo_to_latlon(geo, cfg->target.x_m, cfg->target.y_m, &lat, &lon);
        json_number(&w, "target_latitude_deg", lat);
        json_number(&w, "target_longitude_deg", lon);
        if (r->have_stats) {
            geo_to_latlon(geo, r->sum.mean[0], r->sum.mean[1], &lat, &lon);
            json_number(&w, "mean_latitude_deg", lat);
            json_number(&w, "mean_longitude_deg", lon);
        }
        json_end(&w);
    }

    config_write_json(&w, "config", cfg);
    json_end(&w);
    json_finish(&w);
}

void report_text(FILE *f, const mc_results *r, const cli_config *cfg, const run_info *info, const out_dir *out)
{
    fprintf(f, "chute %s: %zu of %zu samples (seed %llu, %d thread%s) in %.2f s, %.1f samples/s%s\n", info->command,
            r->finished, r->n, (unsigned long long)cfg->seed, info->threads, info->threads == 1 ? "" : "s", r->wall_s,
            rate(r), r->cancelled ? "  [INTERRUPTED]" : "");
    if (r->resumed)
        fprintf(f, "  resumed       %zu samples read from the checkpoint, %zu run now (the rate counts these)\n", r->resumed,
                r->finished > r->resumed ? r->finished - r->resumed : 0);
    fprintf(f, "  landed        %zu ok, %zu failed", r->ok, r->failed);
    if (r->failed > 0) {
        /* The failure classes that occurred, e.g. "(diverged 3, invalid_input 8)". */
        const char *sep = " (";
        for (size_t s = 0; s < r->nstatus; s++) {
            if (!results_is_failure((int)s) || r->by_status[s] == 0) continue;
            fprintf(f, "%s%s %zu", sep, chute_sample_status_name((int)s), r->by_status[s]);
            sep = ", ";
        }
        fputc(')', f);
    }
    if (r->by_status[CHUTE_SAMPLE_NOT_RUN]) fprintf(f, ", %zu not run", r->by_status[CHUTE_SAMPLE_NOT_RUN]);
    fputc('\n', f);
    if (r->failed > 0)
        fprintf(f, "  warning       %.2f %% of the samples failed (after up to %d halvings of the step): the statistics "
                   "are of the others and may be biased\n",
                100.0 * failed_fraction(r), cfg->deploy.retries);
    opening_text(f, r);
    if (r->have_stats) {
        const chute_stats_summary *s = &r->sum;
        fprintf(f, "  mean          x %.2f m, y %.2f m  (standard error %.2f, %.2f m)\n", s->mean[0], s->mean[1],
                s->se_mean[0], s->se_mean[1]);
        fprintf(f, "  std           x %.2f m, y %.2f m  (standard error %.2f, %.2f m)\n", s->std[0], s->std[1],
                s->se_std[0], s->se_std[1]);
        fprintf(f, "  CEP           %.2f m about the mean, %.2f m about the target (%.1f, %.1f)", s->cep_mean,
                s->cep_target, s->target[0], s->target[1]);
        if (cfg->target.from_zone) {
            const cfg_zone *z = &cfg->plan.zones[cfg->target.zone];
            if (z->name) fprintf(f, ", the centroid of %s", z->name);
            else fprintf(f, ", the centroid of zone %zu", cfg->target.zone);
        }
        fputc('\n', f);
        if (cfg->release.has_geo) {
            /* The mean on the map: latitude/longitude and the grid. */
            geo_origin g;
            geo_origin_init(&g, cfg->release.latitude_deg, cfg->release.longitude_deg, cfg->release.position_m[0],
                            cfg->release.position_m[1], cfg->release.ground_altitude_m);
            double lat, lon;
            geo_to_latlon(&g, s->mean[0], s->mean[1], &lat, &lon);
            utm_coord u;
            char ub[64], mb[64];
            fprintf(f, "  mean (map)    %.7f, %.7f", lat, lon);
            if (utm_from_latlon(lat, lon, &u) == 0) {
                utm_text(&u, ub, sizeof ub);
                fprintf(f, "; UTM %s", ub);
                if (utm_mgrs(&u, mb, sizeof mb) == 0) fprintf(f, "; MGRS %s", mb);
            }
            fputc('\n', f);
        }
        const res_ellipse *e = &r->ell[2];
        fprintf(f, "  95%% ellipse   semi-axes %.2f x %.2f m, major axis %.1f deg from east toward north"
                   " (bearing %.1f deg from true north)\n",
                e->semi_major_m, e->semi_minor_m, e->angle_rad * RAD2DEG, results_axis_bearing_deg(e->angle_rad));
        if (r->nwithin > 0) {
            fputs("  near target  ", f);
            for (size_t k = 0; k < r->nwithin; k++)
                fprintf(f, "%s%g m: %.1f%%", k ? ", " : "", r->within[k].radius_m, 100 * r->within[k].fraction);
            fputc('\n', f);
        }
        zone_text(f, r, cfg);
        terrain_stats_text(f, r, cfg);
    } else {
        fprintf(f, "  statistics    none: fewer than 2 samples landed\n");
    }
    if (out && out->path) {
        fprintf(f, "  files in      %s/:", out->path);
        for (size_t i = 0; i < out->nfiles; i++) fprintf(f, " %s", out->files[i]);
        fputc('\n', f);
    }
}

void stream_json(json_w *w, const mc_results *r)
{
    const stream_info *si = r->stream;
    if (!si) return;
    json_object(w, "stream");
    json_uint(w, "block", si->block);
    json_string(w, "statistics", "all samples, from the landings as they were streamed, by the library's "
                                 "arithmetic in index order: the in-memory run's figures to the bit");
    json_object(w, "subsample");
    json_string(w, "rule", "the first samples by index");
    json_uint(w, "samples", si->subsample);
    json_uint(w, "landed", si->sub_landed);
    json_array(w, "files");
    json_string(w, NULL, "scatter.svg");
    json_string(w, NULL, "landings.geojson");
    json_string(w, NULL, "landings.kml");
    json_end(w);
    json_end(w);
    json_end(w);
}
