/*
 * Minimal SVG writer: the few primitives the plots need, in pixel coordinates (y down).
 * Text is XML-escaped, so any label gives a well-formed file.
 */
#ifndef CLI_SVG_H
#define CLI_SVG_H
#include <stddef.h>
#include <stdio.h>

void svg_begin(FILE *f, double width, double height);
void svg_end(FILE *f);
/* A clip rectangle with an id, and a group that uses it (close with svg_group_end). */
void svg_clip_group(FILE *f, const char *id, double x, double y, double w, double h);
void svg_group_end(FILE *f);
void svg_line(FILE *f, double x1, double y1, double x2, double y2, const char *stroke, double width,
              const char *dash);
void svg_rect(FILE *f, double x, double y, double w, double h, const char *fill, const char *stroke);
void svg_circle(FILE *f, double cx, double cy, double r, const char *fill, const char *stroke, double opacity);
/* n points; closed adds the segment back to the start. */
void svg_polyline(FILE *f, size_t n, const double *x, const double *y, const char *stroke, double width,
                  const char *dash, int closed);
/* anchor: "start", "middle" or "end"; rotate_deg about (x, y). */
void svg_text(FILE *f, double x, double y, double size, const char *anchor, double rotate_deg, const char *fill,
              const char *text);
/* Writes s with &, <, >, " and ' escaped (also used by the KML writer). */
void xml_write_escaped(FILE *f, const char *s);

#endif
