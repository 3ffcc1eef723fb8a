/* The outputs of `chute sensitivity`: see sensitivity.h. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "json.h"
#include "sensitivity.h"
#include "svg.h"

const char *const sens_output_names[SENS_NOUT] = {"x_m", "y_m", "miss_m", "in_zone"};
static const char *const output_titles[SENS_NOUT] = {"landing x (east)", "landing y (north)",
                                                      "radial miss from the target", "lands in a zone"};

/* SRC: the variance share of the linear fit for a column is SRC^2 (independent inputs). */
static double src_share(const sens_group *g, int o) { return g->first[o] * g->first[o]; }

void sens_print_table(FILE *f, const sens_study *s)
{
    if (s->method == SENS_SOBOL) {
        fprintf(f, "Sobol indices (first order: Saltelli 2010; total: Jansen; +- one delta-method standard error)\n");
        fprintf(f, "N = %zu rows (%zu used: landed in every matrix), %zu descents, %.1f s; seeds A %llu, B %llu\n",
                s->samples, s->rows, s->descents, s->wall_s, (unsigned long long)s->seed_a,
                (unsigned long long)s->seed_b);
    } else {
        fprintf(f, "Standardised regression coefficients (least squares on the drawn inputs)\n");
        fprintf(f, "N = %zu samples (%zu landed), %.1f s; seed %llu\n", s->samples, s->rows, s->wall_s,
                (unsigned long long)s->seed_a);
    }
    fprintf(f, "%-26s", "input");
    for (int o = 0; o < s->nout; o++)
        fprintf(f, s->method == SENS_SOBOL ? "  %-29s" : "  %-15s", sens_output_names[o]);
    fprintf(f, "\n%-26s", "");
    for (int o = 0; o < s->nout; o++)
        fprintf(f, s->method == SENS_SOBOL ? "  %-14s %-14s" : "  %-15s", s->method == SENS_SOBOL ? "first" : "SRC",
                "total");
    fprintf(f, "\n");
    for (int g = 0; g < s->ngroups; g++) {
        const sens_group *G = &s->g[g];
        fprintf(f, "%-26s", G->name);
        for (int o = 0; o < s->nout; o++) {
            if (!s->ok[o]) fprintf(f, s->method == SENS_SOBOL ? "  %-29s" : "  %-15s", "-");
            else if (s->method == SENS_SOBOL)
                fprintf(f, "  %6.3f +-%5.3f %6.3f +-%5.3f", G->first[o], G->first_se[o], G->total[o], G->total_se[o]);
            else if (G->regressed || G->zero_spread)
                fprintf(f, "  %+7.3f        ", G->first[o]);
            else
                fprintf(f, "  %-15s", "(not regressed)");
        }
        fprintf(f, "%s\n", G->zero_spread ? "  (no spread: 0)" : "");
    }
    if (s->method == SENS_SRC) {
        fprintf(f, "%-26s", "R^2 of the linear fit");
        for (int o = 0; o < s->nout; o++) fprintf(f, "  %7.3f        ", s->ok[o] ? s->r2[o] : NAN);
        fprintf(f, "\n%-26s", "1 - R^2 (gusts, nonlinear)");
        for (int o = 0; o < s->nout; o++) fprintf(f, "  %7.3f        ", s->ok[o] ? 1 - s->r2[o] : NAN);
        fprintf(f, "\n");
    }
    if (s->rows < s->samples)
        fprintf(f, "warning: %zu of %zu rows left out (a sample failed in %s): the indices are those of the inputs "
                   "restricted to what lands, biased if failures depend on the inputs\n",
                s->samples - s->rows, s->samples, s->method == SENS_SOBOL ? "some matrix" : "the run");
    fprintf(f, "%-26s", "std of the output (m; 1)");
    for (int o = 0; o < s->nout; o++)
        fprintf(f, s->method == SENS_SOBOL ? "  %-29.3f" : "  %-15.3f", sqrt(s->variance[o]));
    fprintf(f, "\n");
    if (s->nout > SENS_IN_ZONE)
        fprintf(f, "in_zone: 1 if the landing is inside any of the %zu zone%s, else 0; its mean %.4f is P(in zone) "
                   "over the matrices' rows\n",
                s->nzones, s->nzones == 1 ? "" : "s", s->mean[SENS_IN_ZONE]);
}

void sens_write_json(FILE *f, const void *study)
{
    const sens_study *s = study;
    json_w w;
    json_init(&w, f);
    json_object(&w, NULL);
    json_string(&w, "method", s->method == SENS_SOBOL ? "sobol" : "src");
    json_string(&w, "estimator", s->method == SENS_SOBOL
                                     ? "pick-freeze: first order Saltelli 2010, total Jansen 1999; delta-method "
                                       "standard errors over rows (docs/model.md, Sensitivity)"
                                     : "standardised regression coefficients of the least-squares fit on the drawn "
                                       "inputs; the gusts are not regressed on (their share is in 1 - r2)");
    json_uint(&w, "samples", s->samples);
    json_uint(&w, "rows_used", s->rows);
    json_uint(&w, "descents", s->descents);
    json_uint(&w, "seed_a", s->seed_a);
    if (s->method == SENS_SOBOL) json_uint(&w, "seed_b", s->seed_b);
    json_numbers(&w, "target_m", 2, s->target);
    json_number(&w, "wall_s", s->wall_s);
    json_object(&w, "outputs");
    for (int o = 0; o < s->nout; o++) {
        json_object(&w, sens_output_names[o]);
        json_string(&w, "description", output_titles[o]);
        if (o == SENS_IN_ZONE) json_uint(&w, "zones", s->nzones);
        json_number(&w, "mean", s->mean[o]);
        json_number(&w, "variance", s->variance[o]);
        if (s->method == SENS_SRC && s->ok[o]) json_number(&w, "r2", s->r2[o]);
        if (!s->ok[o]) json_null(&w, "indices");
        else {
            json_array(&w, "indices");
            for (int g = 0; g < s->ngroups; g++) {
                const sens_group *G = &s->g[g];
                json_object(&w, NULL);
                json_string(&w, "input", G->name);
                if (s->method == SENS_SOBOL) {
                    json_number(&w, "first", G->first[o]);
                    json_number(&w, "first_se", G->first_se[o]);
                    json_number(&w, "total", G->total[o]);
                    json_number(&w, "total_se", G->total_se[o]);
                } else if (G->regressed || G->zero_spread) {
                    json_number(&w, "src", G->first[o]);
                } else {
                    json_null(&w, "src");
                }
                json_bool(&w, "zero_spread", G->zero_spread);
                json_end(&w);
            }
            json_end(&w);
        }
        json_end(&w);
    }
    json_end(&w);
    json_end(&w);
    json_finish(&w);
}

/*
 * One panel per output, one row per group: Sobol, the first-order index as a filled bar and
 * the total as an outlined bar beneath it, each with a +-1 se whisker; SRC, SRC^2 (the
 * linear share of the variance) and a last row 1 - R^2. Scale 0 .. 1 (clipped at -0.1).
 */
void sens_write_svg(FILE *f, const void *study)
{
    const sens_study *s = study;
    const int rows = s->ngroups + (s->method == SENS_SRC);
    const double left = 190, bar_w = 230, gap = 40, top = 70, row_h = 30;
    const double W = left + s->nout * (bar_w + gap) + 20, H = top + rows * row_h + 70;
    svg_begin(f, W, H);
    char t[192];
    snprintf(t, sizeof t, "%s: %s", s->method == SENS_SOBOL ? "Sobol indices" : "Regression screening (SRC^2)",
             s->desc ? s->desc : "");
    svg_text(f, W / 2, 24, 15, "middle", 0, "black", t);
    const double lo = -0.1, hi = 1.0;
    for (int o = 0; o < s->nout; o++) {
        const double x0 = left + o * (bar_w + gap);
#define XS(v) (x0 + bar_w * ((fmax(lo, fmin(hi, (v))) - lo) / (hi - lo)))
        svg_text(f, x0 + bar_w / 2, top - 26, 13, "middle", 0, "black", output_titles[o]);
        for (int k = 0; k <= 11; k++) {
            double v = -0.1 + 0.1 * k, x = XS(v);
            svg_line(f, x, top - 8, x, top + rows * row_h, fabs(v) < 1e-9 ? "#444" : "#ddd", 1, NULL);
            if (k % 2 == 1) {
                snprintf(t, sizeof t, "%.1f", v);
                svg_text(f, x, top + rows * row_h + 16, 10, "middle", 0, "#444", t);
            }
        }
        for (int g = 0; g < rows; g++) {
            const double y = top + g * row_h;
            if (o == 0)
                svg_text(f, left - 8, y + row_h / 2 + 4, 12, "end", 0, "black",
                         g < s->ngroups ? s->g[g].name : "1 - R^2 (gusts, nonlinear)");
            if (!s->ok[o]) continue;
            if (s->method == SENS_SOBOL) {
                const sens_group *G = &s->g[g];
                const double v[2] = {G->first[o], G->total[o]}, e[2] = {G->first_se[o], G->total_se[o]};
                for (int b = 0; b < 2; b++) {
                    const double yb = y + 4 + b * 11;
                    const double xa = XS(fmin(0, v[b])), xb = XS(fmax(0, v[b]));
                    svg_rect(f, xa, yb, fmax(xb - xa, 0.5), 9, b == 0 ? "#1f77b4" : "white", "#1f77b4");
                    svg_line(f, XS(v[b] - e[b]), yb + 4.5, XS(v[b] + e[b]), yb + 4.5, "black", 1, NULL);
                }
            } else {
                const double v = g < s->ngroups ? ((s->g[g].regressed || s->g[g].zero_spread) ? src_share(&s->g[g], o) : 0)
                                                : 1 - s->r2[o];
                svg_rect(f, XS(0), y + 6, fmax(XS(v) - XS(0), 0.5), 16, g < s->ngroups ? "#1f77b4" : "#bbbbbb",
                         "#1f77b4");
            }
        }
#undef XS
    }
    const double ly = H - 26;
    if (s->method == SENS_SOBOL) {
        svg_rect(f, left, ly - 9, 18, 9, "#1f77b4", "#1f77b4");
        svg_text(f, left + 24, ly, 12, "start", 0, "black", "first order");
        svg_rect(f, left + 130, ly - 9, 18, 9, "white", "#1f77b4");
        svg_text(f, left + 154, ly, 12, "start", 0, "black", "total");
        snprintf(t, sizeof t, "whiskers: +-1 standard error; N = %zu rows, %zu descents", s->rows, s->descents);
        svg_text(f, left + 230, ly, 12, "start", 0, "#444", t);
    } else {
        snprintf(t, sizeof t, "SRC^2: the share of the variance of the linear fit; N = %zu", s->rows);
        svg_text(f, left, ly, 12, "start", 0, "#444", t);
    }
    svg_end(f);
}
