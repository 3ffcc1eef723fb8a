/*
 * Simple x-y charts in SVG: a framed plot area with ticks, grid, axis labels in data
 * units, optional equal aspect (for maps in metres) or logarithmic x axis (for
 * convergence against the sample count), and a legend to the right of the plot area (so it
 * never hides data). Data outside the area is clipped.
 */
#ifndef CLI_PLOT_H
#define CLI_PLOT_H
#include <stddef.h>
#include <stdio.h>

#define PLOT_MAX_LEGEND 16

enum plot_legend_kind { LEG_POINT, LEG_RING, LEG_LINE, LEG_DASH, LEG_CROSS, LEG_AREA, LEG_DOT };

typedef struct plot_spec {
    const char *title, *xlabel, *ylabel;
    double xmin, xmax, ymin, ymax;  /* data range to show (widened to nice ticks) */
    int equal_aspect;               /* one metre is as long in x as in y */
    int log_x;                      /* x axis logarithmic (xmin > 0) */
    double width, height;           /* pixels of the plot and axes; the legend column adds to width */
} plot_spec;

typedef struct plot {
    FILE *f;
    double px, py, pw, ph;          /* plot area, pixels */
    double x0, x1, y0, y1;          /* data range of the area */
    int log_x;
    double legend_w;
    size_t nlegend, legend_dropped; /* entries beyond PLOT_MAX_LEGEND are counted, not drawn */
    struct { char label[96]; char color[24]; int kind; } legend[PLOT_MAX_LEGEND];
} plot;

/* Color of series i from a fixed palette that stays readable in print. */
const char *plot_color(size_t i);

void plot_begin(plot *p, FILE *f, const plot_spec *spec);
/*
 * A document of several panels stacked: plot_document_begin, then each panel k = 1, 2, ...
 * with plot_begin_panel (its top at panel_y, its legend column legend_width pixels, 0: the
 * default 230) ... plot_end, then plot_document_end.
 */
void plot_document_begin(FILE *f, double width, double height);
void plot_begin_panel(plot *p, FILE *f, const plot_spec *spec, double legend_width, int panel, double panel_y);
void plot_document_end(FILE *f);
/* The legend column width that fits a label of n characters (11 px text). */
double plot_legend_width_for(size_t n);
void plot_points(plot *p, size_t n, const double *x, const double *y, const char *color, double radius_px);
/* Open circles: a second point set stays visible on top of a first one. */
void plot_rings(plot *p, size_t n, const double *x, const double *y, const char *color, double radius_px);
void plot_line(plot *p, size_t n, const double *x, const double *y, const char *color, double width,
               const char *dash);
/* Closed polygon, outlined and filled with the same colour at fill_opacity (0: no fill). */
void plot_polygon(plot *p, size_t n, const double *x, const double *y, const char *color, double width,
                  double fill_opacity);
/* Ellipse centred at (cx, cy), semi-axes a, b (data units), major axis at angle_rad from +x. */
void plot_ellipse(plot *p, double cx, double cy, double a, double b, double angle_rad, const char *color,
                  double width, const char *dash);
void plot_cross(plot *p, double x, double y, const char *color, double size_px);
void plot_legend(plot *p, const char *label, const char *color, int kind);
/* Closes the plot area, draws the legend and ends the SVG document. */
void plot_end(plot *p);

/* The pixel position of the data point (x, y) in p's plot area (for marks the plot does not draw itself). */
void plot_to_px(const plot *p, double x, double y, double *px, double *py);
/* Text at a pixel position inside the plot area (clipped with it). */
void plot_text_px(plot *p, double px, double py, double size, const char *anchor, const char *color, const char *text);

/* Widens [*lo, *hi] to include v (NaN ignored). Start with lo = +inf, hi = -inf. */
void plot_extend(double *lo, double *hi, double v);

#endif
