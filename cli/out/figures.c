/* The tool's charts: see figures.h. */
#include "figures.h"
#include <math.h>
#include <stdlib.h>
#include "geo.h"
#include "plan_rules.h"
#include "plot.h"
#include "zone.h"

/* Bounding half-widths of an ellipse with semi-axes a, b at angle t. */
static void ellipse_extent(double a, double b, double t, double *hx, double *hy)
{
    double c = cos(t), s = sin(t);
    *hx = sqrt(a * a * c * c + b * b * s * s);
    *hy = sqrt(a * a * s * s + b * b * c * c);
}

void figure_scatter(FILE *f, const mc_results *r, const char *title) { figure_scatter_zones(f, r, NULL, title); }

/* The zones' colours: after the palette entries the scatter uses. */
static const char *zone_color(size_t i) { return plot_color(3 + i % 7); }

void figure_scatter_zones(FILE *f, const mc_results *r, const cli_config *cfg, const char *title)
{
    figure_scatter_map(f, r, cfg, NULL, NULL, title);
}

/* A step of 1, 2 or 5 times a power of ten giving about `want` intervals over range. */
static double grid_step(double range, int want)
{
    double raw = range / want, mag = pow(10.0, floor(log10(raw))), q = raw / mag;
    return (q < 1.5 ? 1 : q < 3.5 ? 2 : q < 7.5 ? 5 : 10) * mag;
}

/* Decimals that show a step of `step` degrees. */
static int step_decimals(double step) { return step >= 1 ? 0 : (int)ceil(-log10(step) - 1e-9); }

/*
 * Lines of constant latitude and longitude over the plot area (the frame's metres, so they
 * are drawn through geo_from_latlon, not assumed straight), labelled inside the left and
 * bottom edges: a grey, dotted grid under the metres' solid one.
 */
static void latlon_grid(plot *p, const struct geo_origin *g)
{
    double cx[4] = {p->x0, p->x1, p->x0, p->x1}, cy[4] = {p->y0, p->y0, p->y1, p->y1};
    double la0 = INFINITY, la1 = -INFINITY, lo0 = INFINITY, lo1 = -INFINITY;
    for (int k = 0; k < 4; k++) {
        double lat, lon;
        geo_to_latlon(g, cx[k], cy[k], &lat, &lon);
        plot_extend(&la0, &la1, lat);
        plot_extend(&lo0, &lo1, lon);
    }
    if (!(la1 > la0) || !(lo1 > lo0) || lo1 - lo0 > 180) return; /* a wrapped longitude: no grid */
    double slat = grid_step(la1 - la0, 5), slon = grid_step(lo1 - lo0, 5);
    enum { NS = 24 };
    double xs[NS + 1], ys[NS + 1];
    char label[48];
    for (double lat = ceil(la0 / slat) * slat; lat <= la1; lat += slat) {
        for (int i = 0; i <= NS; i++) geo_from_latlon(g, lat, lo0 + (lo1 - lo0) * i / NS, &xs[i], &ys[i]);
        plot_line(p, NS + 1, xs, ys, "#9aa7b1", 0.8, "1,3");
        double px, py;
        plot_to_px(p, p->x0, ys[0] + (p->x0 - xs[0]) * (ys[NS] - ys[0]) / (xs[NS] - xs[0]), &px, &py);
        snprintf(label, sizeof label, "%.*f\302\260 %s", step_decimals(slat), fabs(lat), lat >= 0 ? "N" : "S");
        plot_text_px(p, p->px + 4, py - 3, 10, "start", "#5f6f7a", label);
    }
    for (double lon = ceil(lo0 / slon) * slon; lon <= lo1; lon += slon) {
        for (int i = 0; i <= NS; i++) geo_from_latlon(g, la0 + (la1 - la0) * i / NS, lon, &xs[i], &ys[i]);
        plot_line(p, NS + 1, xs, ys, "#9aa7b1", 0.8, "1,3");
        double px, py;
        plot_to_px(p, xs[0] + (p->y0 - ys[0]) * (xs[NS] - xs[0]) / (ys[NS] - ys[0]), p->y0, &px, &py);
        snprintf(label, sizeof label, "%.*f\302\260 %s", step_decimals(slon), fabs(lon), lon >= 0 ? "E" : "W");
        plot_text_px(p, px + 3, p->py + p->ph - 5, 10, "start", "#5f6f7a", label);
    }
}

void figure_scatter_map(FILE *f, const mc_results *r, const cli_config *cfg, const struct geo_origin *geo,
                        const mc_results *zone_r, const char *title)
{
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    size_t nz = cfg ? cfg->plan.nzones : 0;
    for (size_t i = 0; i < nz; i++)
        for (size_t j = 0; j < cfg->plan.zones[i].n; j++) {
            plot_extend(&x0, &x1, cfg->plan.zones[i].x[j]);
            plot_extend(&y0, &y1, cfg->plan.zones[i].y[j]);
        }
    for (size_t i = 0; i < r->nok; i++) {
        plot_extend(&x0, &x1, r->okx[i]);
        plot_extend(&y0, &y1, r->oky[i]);
    }
    const chute_stats_summary *s = &r->sum;
    plot_extend(&x0, &x1, s->target[0]);
    plot_extend(&y0, &y1, s->target[1]);
    const res_ellipse *e99 = &r->ell[RES_NELLIPSES - 1];
    double hx, hy;
    ellipse_extent(e99->semi_major_m, e99->semi_minor_m, e99->angle_rad, &hx, &hy);
    plot_extend(&x0, &x1, s->mean[0] - hx);
    plot_extend(&x0, &x1, s->mean[0] + hx);
    plot_extend(&y0, &y1, s->mean[1] - hy);
    plot_extend(&y0, &y1, s->mean[1] + hy);

    plot p;
    plot_spec spec = {title, "x (east), m", "y (north), m", x0, x1, y0, y1, 1, 0, 760, 760};
    plot_begin(&p, f, &spec);
    if (geo) latlon_grid(&p, geo);
    char label[96];
    for (size_t i = 0; i < nz; i++) {
        /* Under the points, filled lightly: the landings inside stay visible. */
        const cfg_zone *z = &cfg->plan.zones[i];
        plot_polygon(&p, z->n, z->x, z->y, zone_color(i), 1.6, 0.15);
        char name[64];
        plan_zone_name(cfg, i, name, sizeof name);
        if (i < 4) {
            /* P(in zone) with its interval: what a planner reads first. */
            zone_p zp;
            if (zone_of_results(cfg, zone_r ? zone_r : r, i, &zp) == 0)
                snprintf(label, sizeof label, "%.24s: P %.1f %% (95 %%: %.1f-%.1f %%)", name, 100 * zp.p, 100 * zp.lo,
                         100 * zp.hi);
            else
                snprintf(label, sizeof label, "%s", name);
            plot_legend(&p, label, zone_color(i), LEG_AREA);
        }
    }
    plot_points(&p, r->nok, r->okx, r->oky, plot_color(0), 2.2);
    static const char *const dash[RES_NELLIPSES] = {"2,3", NULL, "8,4", "3,3"};
    static const char *const col[RES_NELLIPSES] = {"#9467bd", NULL, "#ff7f0e", "#8c564b"};
    for (int k = 0; k < RES_NELLIPSES; k++) {
        if (!col[k]) continue; /* the 90 % ellipse is in summary.json, not drawn: the plot stays readable */
        const res_ellipse *e = &r->ell[k];
        plot_ellipse(&p, s->mean[0], s->mean[1], e->semi_major_m, e->semi_minor_m, e->angle_rad, col[k], 1.8, dash[k]);
        snprintf(label, sizeof label, "%.0f %% ellipse, axis %.0f\302\260", 100 * e->p,
                 results_axis_bearing_deg(e->angle_rad));
        plot_legend(&p, label, col[k], LEG_DASH);
    }
    plot_ellipse(&p, s->mean[0], s->mean[1], s->cep_mean, s->cep_mean, 0, plot_color(2), 2, NULL);
    plot_cross(&p, s->mean[0], s->mean[1], "black", 6);
    plot_cross(&p, s->target[0], s->target[1], plot_color(1), 8);
    snprintf(label, sizeof label, "landings (%zu)", r->nok);
    plot_legend(&p, label, plot_color(0), LEG_POINT);
    snprintf(label, sizeof label, "CEP %.1f m about the mean", s->cep_mean);
    plot_legend(&p, label, plot_color(2), LEG_LINE);
    plot_legend(&p, "mean", "black", LEG_CROSS);
    plot_legend(&p, "target", plot_color(1), LEG_CROSS);
    plot_end(&p);
}

static void convergence_range(size_t m, const double *const *series, int nseries, double *lo, double *hi)
{
    for (int k = 0; k < nseries; k++)
        for (size_t i = 0; i < m; i++) plot_extend(lo, hi, series[k][i]);
}

void figure_convergence(FILE *f, const mc_results *r, const char *title)
{
    size_t m = r->nconv;
    double *n = malloc((m ? m : 1) * sizeof *n);
    if (!n) return;
    for (size_t i = 0; i < m; i++) n[i] = (double)r->conv_n[i];
    double lo = 0, hi = -INFINITY;
    const double *series[4] = {r->conv_mean_x, r->conv_mean_y, r->conv_std_x, r->conv_std_y};
    convergence_range(m, series, 4, &lo, &hi);
    plot p;
    plot_spec spec = {title, "samples N", "metres", 1, m ? n[m - 1] : 10, lo, hi, 0, 1, 860, 520};
    plot_begin(&p, f, &spec);
    plot_line(&p, m, n, r->conv_mean_x, plot_color(0), 2, NULL);
    plot_line(&p, m, n, r->conv_mean_y, plot_color(1), 2, NULL);
    plot_line(&p, m, n, r->conv_std_x, plot_color(0), 2, "7,4");
    plot_line(&p, m, n, r->conv_std_y, plot_color(1), 2, "7,4");
    plot_legend(&p, "mean x", plot_color(0), LEG_LINE);
    plot_legend(&p, "mean y", plot_color(1), LEG_LINE);
    plot_legend(&p, "std x", plot_color(0), LEG_DASH);
    plot_legend(&p, "std y", plot_color(1), LEG_DASH);
    plot_end(&p);
    free(n);
}

void figure_track(FILE *f, size_t n, const double *px, const double *py, const double *cx, const double *cy,
                  const char *title)
{
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (size_t i = 0; i < n; i++) {
        plot_extend(&x0, &x1, px[i]);
        plot_extend(&x0, &x1, cx[i]);
        plot_extend(&y0, &y1, py[i]);
        plot_extend(&y0, &y1, cy[i]);
    }
    plot p;
    plot_spec spec = {title, "x (east), m", "y (north), m", x0, x1, y0, y1, 1, 0, 760, 760};
    plot_begin(&p, f, &spec);
    plot_line(&p, n, cx, cy, plot_color(2), 1.5, "5,3");
    plot_line(&p, n, px, py, plot_color(0), 2, NULL);
    if (n > 0) {
        plot_cross(&p, px[0], py[0], "black", 5);
        plot_cross(&p, px[n - 1], py[n - 1], plot_color(1), 7);
    }
    plot_legend(&p, "payload", plot_color(0), LEG_LINE);
    plot_legend(&p, "canopy", plot_color(2), LEG_DASH);
    plot_legend(&p, "release", "black", LEG_CROSS);
    plot_legend(&p, "landing", plot_color(1), LEG_CROSS);
    plot_end(&p);
}

void figure_altitude(FILE *f, size_t n, const double *t, const double *pz, const double *cz, const char *title)
{
    double t0 = INFINITY, t1 = -INFINITY, z0 = INFINITY, z1 = -INFINITY;
    for (size_t i = 0; i < n; i++) {
        plot_extend(&t0, &t1, t[i]);
        plot_extend(&z0, &z1, pz[i]);
        plot_extend(&z0, &z1, cz[i]);
    }
    plot p;
    plot_spec spec = {title, "time, s", "altitude, m", t0, t1, z0, z1, 0, 0, 860, 520};
    plot_begin(&p, f, &spec);
    plot_line(&p, n, t, cz, plot_color(2), 1.5, "5,3");
    plot_line(&p, n, t, pz, plot_color(0), 2, NULL);
    plot_legend(&p, "payload", plot_color(0), LEG_LINE);
    plot_legend(&p, "canopy", plot_color(2), LEG_DASH);
    plot_end(&p);
}

void figure_multi_scatter(FILE *f, size_t ngroups, const char *const *labels, const size_t *n,
                          const double *const *x, const double *const *y, const char *title)
{
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (size_t g = 0; g < ngroups; g++)
        for (size_t i = 0; i < n[g]; i++) {
            plot_extend(&x0, &x1, x[g][i]);
            plot_extend(&y0, &y1, y[g][i]);
        }
    plot p;
    plot_spec spec = {title, "x (east), m", "y (north), m", x0, x1, y0, y1, 1, 0, 760, 760};
    plot_begin(&p, f, &spec);
    /* Drawn last group first, alternating dots and rings, so that groups landing on top
     * of each other (T1 and T2 nearly do) all stay visible. */
    for (size_t g = ngroups; g-- > 0;) {
        if (g % 2) plot_rings(&p, n[g], x[g], y[g], plot_color(g), 3.2);
        else plot_points(&p, n[g], x[g], y[g], plot_color(g), 2.0);
    }
    for (size_t g = 0; g < ngroups; g++) plot_legend(&p, labels[g], plot_color(g), g % 2 ? LEG_RING : LEG_POINT);
    plot_end(&p);
}

void figure_convergence_x(FILE *f, size_t m, const size_t *counts, const double *mean_x, const double *std_x,
                          double reference_std, const char *reference_label, const char *title)
{
    double *n = malloc((m ? m : 1) * sizeof *n);
    if (!n) return;
    for (size_t i = 0; i < m; i++) n[i] = (double)counts[i];
    double lo = 0, hi = reference_std;
    const double *series[2] = {mean_x, std_x};
    convergence_range(m, series, 2, &lo, &hi);
    plot p;
    plot_spec spec = {title, "samples N", "metres", 1, m ? n[m - 1] : 10, lo, hi, 0, 1, 860, 520};
    plot_begin(&p, f, &spec);
    plot_line(&p, m, n, mean_x, plot_color(0), 2, NULL);
    plot_line(&p, m, n, std_x, plot_color(1), 2, NULL);
    if (isfinite(reference_std) && m > 0) {
        double rx[2] = {n[0], n[m - 1]}, ry[2] = {reference_std, reference_std};
        plot_line(&p, 2, rx, ry, "#555555", 1.5, "6,4");
        plot_legend(&p, reference_label, "#555555", LEG_DASH);
    }
    plot_legend(&p, "mean x", plot_color(0), LEG_LINE);
    plot_legend(&p, "std x", plot_color(1), LEG_LINE);
    plot_end(&p);
    free(n);
}
