/* The outputs of `chute carp`: see carp_run.h. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "carp_run.h"
#include "configjson.h"
#include "geofile.h"
#include "json.h"
#include "plan_rules.h"
#include "plot.h"
#include "report.h"
#include "svg.h"
#include "utm.h"

/* Offset of the reported CARP from carp_mean: the curve's offsets are from carp_mean. */
static double off(const carp_solution *s, size_t j) { return s->curve.s[j] - s->best_offset_m; }
/* Time of a point at along-track offset o from the CARP, relative to the point abeam the aim point. */
static double time_of(const carp_solution *s, double o)
{
    return s->speed_m_s > 0 ? (s->along_m + o) / s->speed_m_s : NAN;
}

static const char *method(const carp_solution *s)
{
    return s->rigid ? "rigid shift: the wind depends only on altitude, so the landing cloud moves with the release "
                      "point; one run gives P against the offset, a second released at the CARP checks it"
                    : "fixed-point iteration on the mean landing: the wind (3-D field), the ground (terrain) or, for a "
                      "geographic release, the drift in degrees varies with the release point; P against the "
                      "offset shifts the last run's cloud (approximate away from the CARP)";
}

static void json_point(json_w *w, const char *key, const carp_solution *s, const double p[2])
{
    json_object(w, key);
    json_number(w, "x_m", p[0]);
    json_number(w, "y_m", p[1]);
    if (s->geo) {
        double lat, lon;
        geo_to_latlon(s->geo, p[0], p[1], &lat, &lon);
        json_number_fixed(w, "latitude_deg", lat, GEO_DECIMALS);
        json_number_fixed(w, "longitude_deg", lon, GEO_DECIMALS);
        utm_coord u;
        char buf[64];
        if (utm_from_latlon(lat, lon, &u) == 0) {
            utm_text(&u, buf, sizeof buf);
            json_string(w, "utm", buf);
            if (utm_mgrs(&u, buf, sizeof buf) == 0) json_string(w, "mgrs", buf);
        }
    }
    json_end(w);
}

void carp_write_json(FILE *f, const carp_solution *s, const cli_config *cfg)
{
    json_w w;
    json_init(&w, f);
    json_object(&w, NULL);
    json_string(&w, "command", "carp");
    json_string(&w, "method", method(s));
    json_bool(&w, "rigid_shift", s->rigid);
    json_number(&w, "heading_deg", s->heading_deg);
    json_number(&w, "ground_speed_m_s", s->speed_m_s);
    json_string(&w, "aim", cfg->plan.carp.aim == CARP_AIM_MAX_P ? "max_p" : "mean");
    json_string(&w, "aim_point_source", s->aim_source);
    json_point(&w, "aim_point", s, s->aim);
    json_point(&w, "carp", s, s->carp);
    json_point(&w, "carp_mean", s, s->carp_mean);
    json_numbers(&w, "drift_m", 2, s->drift);
    json_number(&w, "along_track_m", s->along_m);
    json_number(&w, "cross_track_m", s->cross_m);
    json_number(&w, "time_s", time_of(s, 0));
    json_string(&w, "time_note", "time of the release relative to the aircraft abeam the aim point (negative: before)");
    json_array(&w, "runs");
    for (size_t k = 0; k < s->niter; k++) {
        const carp_iter *it = &s->iter[k];
        json_object(&w, NULL);
        json_numbers(&w, "release_m", 2, it->release);
        json_numbers(&w, "mean_m", 2, it->mean);
        json_numbers(&w, "se_mean_m", 2, it->se);
        json_number(&w, "residual_m", it->residual_m);
        json_end(&w);
    }
    json_end(&w);
    const carp_iter *fin = &s->iter[s->niter - 1];
    json_object(&w, "check");
    json_uint(&w, "runs", s->niter);
    json_bool(&w, "converged", s->converged);
    json_number(&w, "residual_m", fin->residual_m);
    json_number(&w, "se_mean_m", hypot(fin->se[0], fin->se[1]));
    json_bool(&w, "within_3_se", fabs(s->aim[0] - fin->mean[0]) <= 3 * fin->se[0] &&
                                  fabs(s->aim[1] - fin->mean[1]) <= 3 * fin->se[1]);
    json_end(&w);
    if (s->have_zone && s->curve.n) {
        const carp_curve *c = &s->curve;
        char name[96];
        json_object(&w, "zone");
        json_uint(&w, "index", s->zone);
        json_string(&w, "name", plan_zone_name(cfg, s->zone, name, sizeof name));
        json_end(&w);
        json_number(&w, "threshold", s->threshold);
        json_number(&w, "step_m", cfg->plan.carp.step_m);
        size_t j0 = 0;
        while (j0 + 1 < c->n && fabs(off(s, j0)) > fabs(off(s, j0 + 1))) j0++;
        json_object(&w, "p_at_carp");
        json_number(&w, "p", c->p[j0].p);
        json_number(&w, "lo", c->p[j0].lo);
        json_number(&w, "hi", c->p[j0].hi);
        json_end(&w);
        json_object(&w, "best");
        json_number(&w, "offset_m", off(s, c->best));
        json_number(&w, "p", c->p[c->best].p);
        json_number(&w, "lo", c->p[c->best].lo);
        json_number(&w, "hi", c->p[c->best].hi);
        json_end(&w);
        if (c->have_window) {
            json_object(&w, "window");
            json_number(&w, "start_offset_m", off(s, c->lo));
            json_number(&w, "end_offset_m", off(s, c->hi));
            json_number(&w, "length_m", c->s[c->hi] - c->s[c->lo]);
            json_number(&w, "duration_s", s->speed_m_s > 0 ? (c->s[c->hi] - c->s[c->lo]) / s->speed_m_s : NAN);
            json_number(&w, "start_time_s", time_of(s, off(s, c->lo)));
            json_number(&w, "end_time_s", time_of(s, off(s, c->hi)));
            json_number(&w, "p_start", c->p[c->lo].p);
            json_number(&w, "p_end", c->p[c->hi].p);
            json_bool(&w, "clipped_by_grid", c->clipped);
            const double a[2] = {s->carp_mean[0] + c->s[c->lo] * s->u[0], s->carp_mean[1] + c->s[c->lo] * s->u[1]};
            const double b[2] = {s->carp_mean[0] + c->s[c->hi] * s->u[0], s->carp_mean[1] + c->s[c->hi] * s->u[1]};
            json_point(&w, "start", s, a);
            json_point(&w, "end", s, b);
            json_end(&w);
        } else {
            json_null(&w, "window");
        }
    }
    json_uint(&w, "samples", s->cloud->n);
    json_uint(&w, "landed", s->cloud->nok);
    config_write_json(&w, "config", cfg);
    json_end(&w);
    json_finish(&w);
}

void carp_write_csv(FILE *f, const carp_solution *s)
{
    fputs("offset_m,time_s,x_m,y_m,inside,n,p,lo,hi\n", f);
    for (size_t j = 0; j < s->curve.n; j++) {
        const zone_p *q = &s->curve.p[j];
        double o = off(s, j);
        double x = s->carp[0] + o * s->u[0], y = s->carp[1] + o * s->u[1];
        fprintf(f, "%.17g,%.17g,%.17g,%.17g,%zu,%zu,%.17g,%.17g,%.17g\n", o, time_of(s, o), x, y, q->inside, q->n, q->p,
                q->lo, q->hi);
    }
}

void carp_write_svg(FILE *f, const carp_solution *s, const cli_config *cfg)
{
    const carp_curve *c = &s->curve;
    double ox[2] = {off(s, 0), off(s, c->n - 1)};
    plot p;
    char title[160], name[96];
    snprintf(title, sizeof title, "P(in %s) against the release point along the track (heading %.0f deg)",
             plan_zone_name(cfg, s->zone, name, sizeof name), s->heading_deg);
    plot_spec spec = {title, "along-track offset from the CARP, m (+ = later)", "P(in zone)", ox[0], ox[1], 0, 1,
                      0, 0, 760, 440};
    plot_begin(&p, f, &spec);
    double xs[2], ys[2];
    double *x = malloc(c->n * sizeof *x), *y = malloc(c->n * sizeof *y), *lo = malloc(c->n * sizeof *lo),
           *hi = malloc(c->n * sizeof *hi);
    if (x && y && lo && hi) {
        for (size_t j = 0; j < c->n; j++) x[j] = off(s, j), y[j] = c->p[j].p, lo[j] = c->p[j].lo, hi[j] = c->p[j].hi;
        plot_line(&p, c->n, x, lo, plot_color(0), 1, "3,3");
        plot_line(&p, c->n, x, hi, plot_color(0), 1, "3,3");
        plot_line(&p, c->n, x, y, plot_color(0), 2, NULL);
    }
    free(x);
    free(y);
    free(lo);
    free(hi);
    xs[0] = ox[0], xs[1] = ox[1], ys[0] = ys[1] = s->threshold;
    plot_line(&p, 2, xs, ys, plot_color(1), 1.5, "8,4");
    if (c->have_window) {
        xs[0] = off(s, c->lo), xs[1] = off(s, c->hi);
        plot_line(&p, 2, xs, ys, plot_color(2), 6, NULL);
    }
    xs[0] = xs[1] = 0, ys[0] = 0, ys[1] = 1;
    plot_line(&p, 2, xs, ys, "black", 1.2, NULL);
    plot_legend(&p, "P(in zone)", plot_color(0), LEG_LINE);
    plot_legend(&p, "95 % Wilson interval", plot_color(0), LEG_DASH);
    char label[96];
    snprintf(label, sizeof label, "threshold %.2f", s->threshold);
    plot_legend(&p, label, plot_color(1), LEG_DASH);
    if (c->have_window) {
        if (s->speed_m_s > 0)
            snprintf(label, sizeof label, "window %.0f m, %.1f s", c->s[c->hi] - c->s[c->lo],
                     (c->s[c->hi] - c->s[c->lo]) / s->speed_m_s);
        else
            snprintf(label, sizeof label, "window %.0f m", c->s[c->hi] - c->s[c->lo]);
        plot_legend(&p, label, plot_color(2), LEG_LINE);
    }
    plot_legend(&p, "CARP", "black", LEG_LINE);
    plot_end(&p);
}

/* The track drawn: the along-track grid's extent through the CARP. */
static void track_ends(const carp_solution *s, const cli_config *cfg, double a[2], double b[2])
{
    double h = s->curve.n ? s->curve.s[s->curve.n - 1] : cfg->plan.carp.half_length_m;
    a[0] = s->carp_mean[0] - h * s->u[0], a[1] = s->carp_mean[1] - h * s->u[1];
    b[0] = s->carp_mean[0] + h * s->u[0], b[1] = s->carp_mean[1] + h * s->u[1];
}

static void gj_line(json_w *w, const geo_origin *g, const double a[2], const double b[2], const char *kind)
{
    json_object(w, NULL);
    json_string(w, "type", "Feature");
    json_object(w, "geometry");
    json_string(w, "type", "LineString");
    json_array(w, "coordinates");
    double lat, lon;
    geo_to_latlon(g, a[0], a[1], &lat, &lon);
    geofile_gj_lonlat(w, lon, lat);
    geo_to_latlon(g, b[0], b[1], &lat, &lon);
    geofile_gj_lonlat(w, lon, lat);
    json_end(w);
    json_end(w);
    json_object(w, "properties");
    json_string(w, "kind", kind);
    json_end(w);
    json_end(w);
}

static void gj_mark(json_w *w, const geo_origin *g, const double p[2], const char *kind)
{
    geofile_gj_begin_point(w, g, p[0], p[1]);
    json_object(w, "properties");
    json_string(w, "kind", kind);
    json_number(w, "x_m", p[0]);
    json_number(w, "y_m", p[1]);
    json_end(w);
    json_end(w);
}

void carp_write_geojson(FILE *f, const carp_solution *s, const cli_config *cfg)
{
    const geo_origin *g = s->geo;
    const mc_results *r = s->cloud;
    double shift[2] = {s->carp_mean[0] - s->iter[s->niter - 1].release[0],
                       s->carp_mean[1] - s->iter[s->niter - 1].release[1]};
    json_w w;
    json_init(&w, f);
    json_object(&w, NULL);
    json_string(&w, "type", "FeatureCollection");
    json_array(&w, "features");
    double a[2], b[2];
    track_ends(s, cfg, a, b);
    gj_line(&w, g, a, b, "track");
    if (s->curve.have_window) {
        const carp_curve *c = &s->curve;
        a[0] = s->carp_mean[0] + c->s[c->lo] * s->u[0], a[1] = s->carp_mean[1] + c->s[c->lo] * s->u[1];
        b[0] = s->carp_mean[0] + c->s[c->hi] * s->u[0], b[1] = s->carp_mean[1] + c->s[c->hi] * s->u[1];
        gj_line(&w, g, a, b, "release_window");
    }
    /* The CARP: where to release, at the release altitude, on the track's heading and speed. */
    const double carp_pos[3] = {s->carp[0], s->carp[1], cfg->release.position_m[2]};
    const double carp_vel[3] = {s->speed_m_s * s->u[0], s->speed_m_s * s->u[1], 0};
    geofile_gj_release(&w, g, carp_pos, carp_vel, "carp");
    gj_mark(&w, g, s->aim, "aim_point");
    for (size_t i = 0; i < r->nok; i++) {
        const double p[2] = {r->okx[i] + shift[0], r->oky[i] + shift[1]};
        gj_mark(&w, g, p, "landing");
    }
    geofile_gj_zones(&w, cfg, g, NULL);
    json_end(&w);
    json_end(&w);
    json_finish(&w);
}

static void kml_line(FILE *f, const geo_origin *g, const double a[2], const double b[2], const char *name,
                     const char *style, const char *desc)
{
    double la, lo, lb, lob;
    geo_to_latlon(g, a[0], a[1], &la, &lo);
    geo_to_latlon(g, b[0], b[1], &lb, &lob);
    fputs("<Placemark><name>", f);
    xml_write_escaped(f, name);
    fputs("</name><description>", f);
    xml_write_escaped(f, desc);
    fprintf(f, "</description><styleUrl>#%s</styleUrl><LineString><tessellate>1</tessellate><coordinates>%.7f,%.7f,0 "
               "%.7f,%.7f,0</coordinates></LineString></Placemark>\n",
            style, lo, la, lob, lb);
}

void carp_write_kml(FILE *f, const carp_solution *s, const cli_config *cfg)
{
    const geo_origin *g = s->geo;
    const mc_results *r = s->cloud;
    double shift[2] = {s->carp_mean[0] - s->iter[s->niter - 1].release[0],
                       s->carp_mean[1] - s->iter[s->niter - 1].release[1]};
    fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
          "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n<name>chute carp</name>\n", f);
    geofile_kml_styles(f);
    char desc[512];
    double a[2], b[2];
    track_ends(s, cfg, a, b);
    snprintf(desc, sizeof desc, "heading %.1f deg, ground speed %.1f m/s", s->heading_deg, s->speed_m_s);
    kml_line(f, g, a, b, "track", "track", desc);
    const carp_curve *c = &s->curve;
    if (c->have_window) {
        a[0] = s->carp_mean[0] + c->s[c->lo] * s->u[0], a[1] = s->carp_mean[1] + c->s[c->lo] * s->u[1];
        b[0] = s->carp_mean[0] + c->s[c->hi] * s->u[0], b[1] = s->carp_mean[1] + c->s[c->hi] * s->u[1];
        snprintf(desc, sizeof desc, "P(in zone) >= %.2f from %.0f to %.0f m (%.1f to %.1f s) about the CARP",
                 s->threshold, off(s, c->lo), off(s, c->hi), time_of(s, off(s, c->lo)), time_of(s, off(s, c->hi)));
        kml_line(f, g, a, b, "release window", "window", desc);
    }
    snprintf(desc, sizeof desc, "release at x %.1f m, y %.1f m; %.1f s %s the aircraft is abeam the aim point; "
             "%s; %zu run%s, residual %.3f m", s->carp[0], s->carp[1], fabs(time_of(s, 0)),
             s->along_m <= 0 ? "before" : "after", s->rigid ? "rigid shift (altitude-only wind)" : "iterated",
             s->niter, s->niter == 1 ? "" : "s", s->iter[s->niter - 1].residual_m);
    const double carp_pos[3] = {s->carp[0], s->carp[1], cfg->release.position_m[2]};
    const double carp_vel[3] = {s->speed_m_s * s->u[0], s->speed_m_s * s->u[1], 0};
    geofile_kml_release(f, g, carp_pos, carp_vel, "CARP", desc);
    geofile_kml_point(f, g, s->aim[0], s->aim[1], "aim point", "mark", s->aim_source);
    fputs("<Folder><name>landings released at the CARP</name>\n", f);
    for (size_t i = 0; i < r->nok; i++) {
        char name[32];
        snprintf(name, sizeof name, "landing %zu", i);
        geofile_kml_point(f, g, r->okx[i] + shift[0], r->oky[i] + shift[1], name, "landing", NULL);
    }
    fputs("</Folder>\n", f);
    geofile_kml_zones(f, cfg, g, NULL);
    fputs("</Document>\n</kml>\n", f);
}

static void text_point(FILE *f, const char *label, const carp_solution *s, const double p[2])
{
    fprintf(f, "  %-13s x %.1f m, y %.1f m", label, p[0], p[1]);
    if (s->geo) {
        double lat, lon;
        geo_to_latlon(s->geo, p[0], p[1], &lat, &lon);
        fprintf(f, "  (%.7f, %.7f)", lat, lon);
        utm_coord u;
        char buf[64], m[64];
        if (utm_from_latlon(lat, lon, &u) == 0) {
            utm_text(&u, buf, sizeof buf);
            fprintf(f, "\n  %-13s UTM %s", "", buf);
            if (utm_mgrs(&u, m, sizeof m) == 0) fprintf(f, ", MGRS %s", m);
        }
    }
    fputc('\n', f);
}

void carp_write_text(FILE *f, const carp_solution *s, const cli_config *cfg)
{
    const carp_iter *fin = &s->iter[s->niter - 1];
    fprintf(f, "chute carp: %zu samples a run, %zu run%s, heading %.1f deg, ground speed %.1f m/s\n", s->cloud->n,
            s->niter, s->niter == 1 ? "" : "s", s->heading_deg, s->speed_m_s);
    fprintf(f, "  method        %s\n", method(s));
    text_point(f, "aim point", s, s->aim);
    fprintf(f, "  drift         %.1f m east, %.1f m north (mean landing - release)\n", s->drift[0], s->drift[1]);
    text_point(f, "CARP", s, s->carp);
    if (cfg->plan.carp.aim == CARP_AIM_MAX_P)
        fprintf(f, "  aim           highest P(in zone): %.0f m along the track from the mean-on-aim point\n",
                s->best_offset_m);
    if (s->speed_m_s > 0)
        fprintf(f, "  timing        release %.1f s %s the aircraft is abeam the aim point (%.0f m along, %.0f m cross track)\n",
                fabs(s->along_m / s->speed_m_s), s->along_m <= 0 ? "before" : "after", s->along_m, s->cross_m);
    else
        fprintf(f, "  timing        none (ground speed 0); %.0f m along, %.0f m cross track of the aim point\n", s->along_m,
                s->cross_m);
    const mc_results *r = s->cloud;
    double sh[2] = {s->carp_mean[0] - fin->release[0], s->carp_mean[1] - fin->release[1]};
    double mean[2] = {r->sum.mean[0] + sh[0], r->sum.mean[1] + sh[1]};
    text_point(f, "mean landing", s, mean);
    fprintf(f, "  check         run %zu released at x %.1f, y %.1f: mean lands %.3g m from the aim point (standard "
               "error %.2f m)%s\n",
            s->niter, fin->release[0], fin->release[1], fin->residual_m, hypot(fin->se[0], fin->se[1]),
            s->converged ? "" : "  [NOT CONVERGED]");
    if (s->have_zone && s->curve.n) {
        const carp_curve *c = &s->curve;
        char name[96];
        plan_zone_name(cfg, s->zone, name, sizeof name);
        fprintf(f, "  best          P(in %s) %.1f %% (95 %% interval %.1f - %.1f %%) at offset %.0f m\n", name,
                100 * c->p[c->best].p, 100 * c->p[c->best].lo, 100 * c->p[c->best].hi, off(s, c->best));
        if (c->have_window) {
            fprintf(f, "  window        P >= %.2f from %.0f to %.0f m about the CARP: %.0f m", s->threshold,
                    off(s, c->lo), off(s, c->hi), c->s[c->hi] - c->s[c->lo]);
            if (s->speed_m_s > 0)
                fprintf(f, ", %.1f s (%.1f to %.1f s from abeam the aim point)",
                        time_of(s, off(s, c->hi)) - time_of(s, off(s, c->lo)), time_of(s, off(s, c->lo)),
                        time_of(s, off(s, c->hi)));
            fprintf(f, "%s\n", c->clipped ? "  [reaches the grid's end: widen carp.half_length_m]" : "");
        } else {
            fprintf(f, "  window        none: P(in %s) stays below %.2f along the track\n", name, s->threshold);
        }
    }
}
