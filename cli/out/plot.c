/* SVG charts: see plot.h. */
#include "plot.h"
#include "svg.h"
#include <math.h>
#include <string.h>

#define PI 3.14159265358979323846
#define LEGEND_W 230.0  /* the legend column right of the plot area, pixels */

const char *plot_color(size_t i)
{
    /* Ten distinguishable colours (the first six as before): a two-key sweep of up to ten
     * lines, or ten zones, needs no repeat. */
    static const char *const palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                          "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
    return palette[i % (sizeof palette / sizeof palette[0])];
}

void plot_extend(double *lo, double *hi, double v)
{
    if (!isfinite(v)) return;
    if (v < *lo) *lo = v;
    if (v > *hi) *hi = v;
}

/* A "nice" tick step (1, 2 or 5 times a power of ten) giving about `want` intervals. */
static double nice_step(double range, int want)
{
    double raw = range / want;
    double mag = pow(10.0, floor(log10(raw)));
    double r = raw / mag;
    double m = r < 1.5 ? 1 : r < 3.5 ? 2 : r < 7.5 ? 5 : 10;
    return m * mag;
}

static void sane_range(double *lo, double *hi)
{
    if (!isfinite(*lo) || !isfinite(*hi)) {
        *lo = 0;
        *hi = 1;
    }
    if (*hi - *lo < 1e-9 * (fabs(*lo) + fabs(*hi)) || *hi <= *lo) {
        double c = 0.5 * (*lo + *hi), h = fabs(c) > 0 ? 0.1 * fabs(c) : 1.0;
        *lo = c - h;
        *hi = c + h;
    }
}

static double map_x(const plot *p, double x)
{
    if (p->log_x) return p->px + (log10(x) - log10(p->x0)) / (log10(p->x1) - log10(p->x0)) * p->pw;
    return p->px + (x - p->x0) / (p->x1 - p->x0) * p->pw;
}

static double map_y(const plot *p, double y) { return p->py + p->ph - (y - p->y0) / (p->y1 - p->y0) * p->ph; }

static void tick_label(char *buf, size_t size, double v, double step)
{
    int decimals = step >= 1 ? 0 : (int)ceil(-log10(step) - 1e-9);
    if (fabs(v) < 0.5 * step) v = 0; /* no "-0" */
    snprintf(buf, size, "%.*f", decimals, v);
}

void plot_begin(plot *p, FILE *f, const plot_spec *s) { plot_begin_panel(p, f, s, 0, 0, 0); }

void plot_begin_panel(plot *p, FILE *f, const plot_spec *s, double legend_width, int panel, double panel_y)
{
    memset(p, 0, sizeof *p);
    p->f = f;
    p->log_x = s->log_x;
    p->legend_w = legend_width > LEGEND_W ? legend_width : LEGEND_W;
    double W = s->width + p->legend_w, H = s->height;
    p->px = 80;
    p->py = 50;
    p->pw = s->width - p->px - 30;
    p->ph = H - p->py - 70;

    double x0 = s->xmin, x1 = s->xmax, y0 = s->ymin, y1 = s->ymax;
    if (p->log_x) {
        if (!(x0 > 0)) x0 = 1;
        if (!(x1 > x0)) x1 = 10 * x0;
        x0 = pow(10.0, floor(log10(x0)));
        x1 = pow(10.0, ceil(log10(x1) - 1e-12));
    } else {
        sane_range(&x0, &x1);
    }
    sane_range(&y0, &y1);
    /* A margin so that points do not sit on the frame. */
    if (!p->log_x) {
        double mx = 0.05 * (x1 - x0);
        x0 -= mx;
        x1 += mx;
    }
    double my = 0.05 * (y1 - y0);
    y0 -= my;
    y1 += my;
    if (s->equal_aspect && !p->log_x) {
        double sx = (x1 - x0) / p->pw, sy = (y1 - y0) / p->ph, sc = sx > sy ? sx : sy;
        double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
        x0 = cx - 0.5 * sc * p->pw;
        x1 = cx + 0.5 * sc * p->pw;
        y0 = cy - 0.5 * sc * p->ph;
        y1 = cy + 0.5 * sc * p->ph;
    }
    p->x0 = x0;
    p->x1 = x1;
    p->y0 = y0;
    p->y1 = y1;

    if (panel > 0) {
        /* A nested <svg>: its own coordinates, placed at panel_y in the document. */
        fprintf(f, "<svg x=\"0\" y=\"%.0f\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\">\n", panel_y, W, H,
                W, H);
        fprintf(f, "<rect x=\"0\" y=\"0\" width=\"%.0f\" height=\"%.0f\" fill=\"white\"/>\n", W, H);
    } else {
        svg_begin(f, W, H);
    }
    if (s->title) svg_text(f, p->px + p->pw / 2, 28, 16, "middle", 0, "black", s->title);
    svg_rect(f, p->px, p->py, p->pw, p->ph, "white", "none");

    char buf[64];
    /* y ticks and grid */
    double ys = nice_step(y1 - y0, 8);
    for (double t = ceil(y0 / ys) * ys; t <= y1 + 1e-9 * ys; t += ys) {
        double yy = map_y(p, t);
        svg_line(f, p->px, yy, p->px + p->pw, yy, "#e0e0e0", 1, NULL);
        svg_line(f, p->px - 5, yy, p->px, yy, "black", 1, NULL);
        tick_label(buf, sizeof buf, t, ys);
        svg_text(f, p->px - 8, yy + 4, 11, "end", 0, "black", buf);
    }
    /* x ticks and grid */
    if (p->log_x) {
        for (double d = x0; d <= x1 * (1 + 1e-9); d *= 10) {
            for (int m = 1; m <= 9; m++) {
                double t = d * m;
                if (t > x1 * (1 + 1e-9)) break;
                double xx = map_x(p, t);
                svg_line(f, xx, p->py, xx, p->py + p->ph, m == 1 ? "#d0d0d0" : "#f0f0f0", 1, NULL);
                svg_line(f, xx, p->py + p->ph, xx, p->py + p->ph + (m == 1 ? 6 : 3), "black", 1, NULL);
                if (m == 1) {
                    snprintf(buf, sizeof buf, "%.0f", t);
                    svg_text(f, xx, p->py + p->ph + 20, 11, "middle", 0, "black", buf);
                }
            }
        }
    } else {
        double xs = nice_step(x1 - x0, 8);
        for (double t = ceil(x0 / xs) * xs; t <= x1 + 1e-9 * xs; t += xs) {
            double xx = map_x(p, t);
            svg_line(f, xx, p->py, xx, p->py + p->ph, "#e0e0e0", 1, NULL);
            svg_line(f, xx, p->py + p->ph, xx, p->py + p->ph + 5, "black", 1, NULL);
            tick_label(buf, sizeof buf, t, xs);
            svg_text(f, xx, p->py + p->ph + 20, 11, "middle", 0, "black", buf);
        }
    }
    svg_rect(f, p->px, p->py, p->pw, p->ph, "none", "black");
    if (s->xlabel) svg_text(f, p->px + p->pw / 2, H - 25, 13, "middle", 0, "black", s->xlabel);
    if (s->ylabel) svg_text(f, 22, p->py + p->ph / 2, 13, "middle", -90, "black", s->ylabel);
    char clip_id[32]; /* one id per panel: ids are unique in a document */
    if (panel > 0) snprintf(clip_id, sizeof clip_id, "plotarea%d", panel);
    else snprintf(clip_id, sizeof clip_id, "plotarea");
    svg_clip_group(f, clip_id, p->px, p->py, p->pw, p->ph);
}

void plot_to_px(const plot *p, double x, double y, double *px, double *py)
{
    *px = map_x(p, x);
    *py = map_y(p, y);
}

void plot_text_px(plot *p, double px, double py, double size, const char *anchor, const char *color, const char *text)
{
    svg_text(p->f, px, py, size, anchor, 0, color, text);
}

void plot_document_begin(FILE *f, double width, double height) { svg_begin(f, width, height); }
void plot_document_end(FILE *f) { svg_end(f); }

/* 11 px Helvetica averages under 0.6 em a character; 36 px of key mark before the text, 28 after. */
double plot_legend_width_for(size_t n) { return 36 + 6.6 * (double)n + 28; }

static void points(plot *p, size_t n, const double *x, const double *y, const char *color, double radius_px,
                   int ring)
{
    if (ring) fprintf(p->f, "<g fill=\"none\" stroke=\"%s\" stroke-width=\"1.2\">\n", color);
    else fprintf(p->f, "<g fill=\"%s\" fill-opacity=\"0.6\">\n", color);
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(x[i]) || !isfinite(y[i])) continue;
        fprintf(p->f, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.1f\"/>\n", map_x(p, x[i]), map_y(p, y[i]), radius_px);
    }
    fputs("</g>\n", p->f);
}

void plot_points(plot *p, size_t n, const double *x, const double *y, const char *color, double radius_px)
{
    points(p, n, x, y, color, radius_px, 0);
}

void plot_rings(plot *p, size_t n, const double *x, const double *y, const char *color, double radius_px)
{
    points(p, n, x, y, color, radius_px, 1);
}

void plot_line(plot *p, size_t n, const double *x, const double *y, const char *color, double width, const char *dash)
{
    fprintf(p->f, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"%.2f\" stroke-linejoin=\"round\"", color, width);
    if (dash) fprintf(p->f, " stroke-dasharray=\"%s\"", dash);
    fputs(" points=\"", p->f);
    int first = 1;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(x[i]) || !isfinite(y[i]) || (p->log_x && !(x[i] > 0))) continue;
        fprintf(p->f, "%s%.2f,%.2f", first ? "" : " ", map_x(p, x[i]), map_y(p, y[i]));
        first = 0;
    }
    fputs("\"/>\n", p->f);
}

void plot_polygon(plot *p, size_t n, const double *x, const double *y, const char *color, double width,
                  double fill_opacity)
{
    fprintf(p->f, "<polygon fill=\"%s\" fill-opacity=\"%.2f\" stroke=\"%s\" stroke-width=\"%.2f\" "
                  "stroke-linejoin=\"round\" points=\"",
            color, fill_opacity, color, width);
    int first = 1;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(x[i]) || !isfinite(y[i])) continue;
        fprintf(p->f, "%s%.2f,%.2f", first ? "" : " ", map_x(p, x[i]), map_y(p, y[i]));
        first = 0;
    }
    fputs("\"/>\n", p->f);
}

void plot_ellipse(plot *p, double cx, double cy, double a, double b, double angle_rad, const char *color,
                  double width, const char *dash)
{
    enum { N = 120 };
    double xs[N], ys[N];
    if (!isfinite(a) || !isfinite(b) || !isfinite(angle_rad)) return;
    double ca = cos(angle_rad), sa = sin(angle_rad);
    for (int i = 0; i < N; i++) {
        double t = 2 * PI * i / N, u = a * cos(t), v = b * sin(t);
        xs[i] = map_x(p, cx + u * ca - v * sa);
        ys[i] = map_y(p, cy + u * sa + v * ca);
    }
    svg_polyline(p->f, N, xs, ys, color, width, dash, 1);
}

void plot_cross(plot *p, double x, double y, const char *color, double size_px)
{
    double xx = map_x(p, x), yy = map_y(p, y);
    svg_line(p->f, xx - size_px, yy - size_px, xx + size_px, yy + size_px, color, 2.5, NULL);
    svg_line(p->f, xx - size_px, yy + size_px, xx + size_px, yy - size_px, color, 2.5, NULL);
}

void plot_legend(plot *p, const char *label, const char *color, int kind)
{
    if (p->nlegend >= PLOT_MAX_LEGEND) {
        p->legend_dropped++; /* said under the legend: "+ N more" */
        return;
    }
    snprintf(p->legend[p->nlegend].label, sizeof p->legend[0].label, "%s", label);
    snprintf(p->legend[p->nlegend].color, sizeof p->legend[0].color, "%s", color);
    p->legend[p->nlegend].kind = kind;
    p->nlegend++;
}

void plot_end(plot *p)
{
    FILE *f = p->f;
    svg_group_end(f);
    if (p->nlegend > 0) {
        /* Legend column right of the plot area, top-aligned with it. */
        double w = p->legend_w - 20;
        double h = 18.0 * (double)(p->nlegend + (p->legend_dropped > 0)) + 10;
        double x = p->px + p->pw + 12, y = p->py;
        fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"white\" stroke=\"#888888\"/>\n", x,
                y, w, h);
        for (size_t i = 0; i < p->nlegend; i++) {
            double yy = y + 14 + 18.0 * (double)i;
            const char *c = p->legend[i].color;
            switch (p->legend[i].kind) {
            case LEG_POINT: svg_circle(f, x + 16, yy - 4, 3.5, c, "none", 1); break;
            case LEG_RING: svg_circle(f, x + 16, yy - 4, 4, "none", c, 1); break;
            case LEG_LINE: svg_line(f, x + 6, yy - 4, x + 28, yy - 4, c, 2, NULL); break;
            case LEG_DASH: svg_line(f, x + 6, yy - 4, x + 28, yy - 4, c, 2, "6,4"); break;
            case LEG_DOT: svg_line(f, x + 6, yy - 4, x + 28, yy - 4, c, 2, "2,3"); break;
            case LEG_AREA:
                fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"22\" height=\"10\" fill=\"%s\" fill-opacity=\"0.15\" "
                           "stroke=\"%s\" stroke-width=\"1.5\"/>\n", x + 6, yy - 9, c, c);
                break;
            default:
                svg_line(f, x + 11, yy - 9, x + 21, yy + 1, c, 2.5, NULL);
                svg_line(f, x + 11, yy + 1, x + 21, yy - 9, c, 2.5, NULL);
            }
            svg_text(f, x + 36, yy, 11, "start", 0, "black", p->legend[i].label);
        }
        if (p->legend_dropped > 0) {
            char more[64];
            snprintf(more, sizeof more, "+ %zu more not listed", p->legend_dropped);
            svg_text(f, x + 6, y + 14 + 18.0 * (double)p->nlegend, 11, "start", 0, "#444444", more);
        }
    }
    svg_end(f);
}
