/* Minimal SVG writer: see svg.h. */
#include "svg.h"

void xml_write_escaped(FILE *f, const char *s)
{
    for (; *s; s++) {
        switch (*s) {
        case '&': fputs("&amp;", f); break;
        case '<': fputs("&lt;", f); break;
        case '>': fputs("&gt;", f); break;
        case '"': fputs("&quot;", f); break;
        case '\'': fputs("&apos;", f); break;
        default:
            /* Control characters other than tab and newline are not allowed in XML 1.0. */
            if ((unsigned char)*s >= 0x20 || *s == '\t' || *s == '\n') fputc(*s, f);
        }
    }
}

void svg_begin(FILE *f, double width, double height)
{
    fprintf(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
               "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\" "
               "font-family=\"Helvetica, Arial, sans-serif\">\n",
            width, height, width, height);
    fprintf(f, "<rect x=\"0\" y=\"0\" width=\"%.0f\" height=\"%.0f\" fill=\"white\"/>\n", width, height);
}

void svg_end(FILE *f) { fputs("</svg>\n", f); }

void svg_clip_group(FILE *f, const char *id, double x, double y, double w, double h)
{
    fprintf(f, "<defs><clipPath id=\"%s\"><rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\"/></clipPath></defs>\n",
            id, x, y, w, h);
    fprintf(f, "<g clip-path=\"url(#%s)\">\n", id);
}

void svg_group_end(FILE *f) { fputs("</g>\n", f); }

static void dash_attr(FILE *f, const char *dash)
{
    if (dash && dash[0]) fprintf(f, " stroke-dasharray=\"%s\"", dash);
}

void svg_line(FILE *f, double x1, double y1, double x2, double y2, const char *stroke, double width, const char *dash)
{
    fprintf(f, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\" stroke=\"%s\" stroke-width=\"%.2f\"", x1, y1, x2,
            y2, stroke, width);
    dash_attr(f, dash);
    fputs("/>\n", f);
}

void svg_rect(FILE *f, double x, double y, double w, double h, const char *fill, const char *stroke)
{
    fprintf(f, "<rect x=\"%.2f\" y=\"%.2f\" width=\"%.2f\" height=\"%.2f\" fill=\"%s\" stroke=\"%s\"/>\n", x, y, w, h,
            fill, stroke);
}

void svg_circle(FILE *f, double cx, double cy, double r, const char *fill, const char *stroke, double opacity)
{
    fprintf(f, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\" fill=\"%s\" stroke=\"%s\"", cx, cy, r, fill, stroke);
    if (opacity < 1.0) fprintf(f, " opacity=\"%.2f\"", opacity);
    fputs("/>\n", f);
}

void svg_polyline(FILE *f, size_t n, const double *x, const double *y, const char *stroke, double width,
                  const char *dash, int closed)
{
    if (n == 0) return;
    fprintf(f, "<%s fill=\"none\" stroke=\"%s\" stroke-width=\"%.2f\" stroke-linejoin=\"round\"",
            closed ? "polygon" : "polyline", stroke, width);
    dash_attr(f, dash);
    fputs(" points=\"", f);
    for (size_t i = 0; i < n; i++) fprintf(f, "%s%.2f,%.2f", i ? " " : "", x[i], y[i]);
    fputs("\"/>\n", f);
}

void svg_text(FILE *f, double x, double y, double size, const char *anchor, double rotate_deg, const char *fill,
              const char *text)
{
    fprintf(f, "<text x=\"%.2f\" y=\"%.2f\" font-size=\"%.1f\" text-anchor=\"%s\" fill=\"%s\"", x, y, size, anchor,
            fill);
    if (rotate_deg != 0.0) fprintf(f, " transform=\"rotate(%.1f %.2f %.2f)\"", rotate_deg, x, y);
    fputc('>', f);
    xml_write_escaped(f, text);
    fputs("</text>\n", f);
}
