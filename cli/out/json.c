/* Streaming JSON writer: see json.h. */
#include "json.h"
#include <math.h>
#include <string.h>

void json_init(json_w *w, FILE *f)
{
    w->f = f;
    w->depth = 0;
    w->count[0] = 0;
    w->compact[0] = 0;
}

void json_write_escaped(FILE *f, const char *s)
{
    fputc('"', f);
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        switch (*p) {
        case '"': fputs("\\\"", f); break;
        case '\\': fputs("\\\\", f); break;
        case '\n': fputs("\\n", f); break;
        case '\r': fputs("\\r", f); break;
        case '\t': fputs("\\t", f); break;
        default:
            if (*p < 0x20) fprintf(f, "\\u%04x", *p);
            else fputc(*p, f);
        }
    }
    fputc('"', f);
}

/* Comma, newline and indentation before an item, then its key. */
static void item(json_w *w, const char *key)
{
    if (w->depth > 0) {
        if (w->count[w->depth]++ > 0) fputc(',', w->f);
        if (w->compact[w->depth]) {
            if (w->count[w->depth] > 1) fputc(' ', w->f);
        } else {
            fputc('\n', w->f);
            for (int i = 0; i < w->depth; i++) fputs("  ", w->f);
        }
    }
    if (key) {
        json_write_escaped(w->f, key);
        fputs(": ", w->f);
    }
}

static void open_level(json_w *w, const char *key, char c, int compact)
{
    item(w, key);
    fputc(c, w->f);
    if (w->depth + 1 < JSON_MAX_DEPTH) {
        w->depth++;
        w->count[w->depth] = 0;
        w->close[w->depth] = c == '{' ? '}' : ']';
        /* Everything inside a compact level stays on its line. */
        w->compact[w->depth] = compact || w->compact[w->depth - 1];
    }
}

void json_object(json_w *w, const char *key) { open_level(w, key, '{', 0); }
void json_array(json_w *w, const char *key) { open_level(w, key, '[', 0); }
void json_array_compact(json_w *w, const char *key) { open_level(w, key, '[', 1); }

void json_end(json_w *w)
{
    if (w->depth == 0) return;
    int compact = w->compact[w->depth];
    int had_items = w->count[w->depth] > 0;
    char close = w->close[w->depth];
    w->depth--;
    if (had_items && !compact) {
        fputc('\n', w->f);
        for (int i = 0; i < w->depth; i++) fputs("  ", w->f);
    }
    fputc(close, w->f);
}

void json_number(json_w *w, const char *key, double v)
{
    item(w, key);
    if (isfinite(v)) fprintf(w->f, "%.17g", v);
    else fputs("null", w->f);
}

void json_number_fixed(json_w *w, const char *key, double v, int decimals)
{
    item(w, key);
    if (isfinite(v)) {
        /* "%.7f" then trailing zeros off: 47.1234567, 8.5, -0.0000001 stays as it is. */
        char buf[64];
        snprintf(buf, sizeof buf, "%.*f", decimals, v);
        char *dot = strchr(buf, '.');
        if (dot) {
            char *end = buf + strlen(buf) - 1;
            while (end > dot && *end == '0') *end-- = '\0';
            if (end == dot) *end = '\0';
        }
        if (strcmp(buf, "-0") == 0) snprintf(buf, sizeof buf, "0");
        fputs(buf, w->f);
    } else {
        fputs("null", w->f);
    }
}

void json_int(json_w *w, const char *key, long long v)
{
    item(w, key);
    fprintf(w->f, "%lld", v);
}

void json_uint(json_w *w, const char *key, unsigned long long v)
{
    item(w, key);
    fprintf(w->f, "%llu", v);
}

void json_string(json_w *w, const char *key, const char *s)
{
    item(w, key);
    if (s) json_write_escaped(w->f, s);
    else fputs("null", w->f);
}

void json_bool(json_w *w, const char *key, int v)
{
    item(w, key);
    fputs(v ? "true" : "false", w->f);
}

void json_null(json_w *w, const char *key)
{
    item(w, key);
    fputs("null", w->f);
}

void json_numbers(json_w *w, const char *key, size_t n, const double *v)
{
    json_array_compact(w, key);
    for (size_t i = 0; i < n; i++) json_number(w, NULL, v[i]);
    json_end(w);
}

void json_finish(json_w *w) { fputc('\n', w->f); }
