/*
 * A small streaming JSON writer (no parser needed: the tool only writes JSON).
 * Numbers are printed with %.17g so that they read back to the same double; NaN and
 * infinities, which JSON cannot hold, are written as null.
 */
#ifndef CLI_JSON_H
#define CLI_JSON_H
#include <stddef.h>
#include <stdio.h>

#define JSON_MAX_DEPTH 32

typedef struct json_w {
    FILE *f;
    int depth;
    int count[JSON_MAX_DEPTH];   /* items written at each level, for commas */
    int compact[JSON_MAX_DEPTH]; /* level written on one line */
    char close[JSON_MAX_DEPTH];  /* '}' or ']' */
} json_w;

void json_init(json_w *w, FILE *f);
/* key is the member name inside an object and NULL inside an array or at the top. */
void json_object(json_w *w, const char *key);
void json_array(json_w *w, const char *key);
/* An array kept on one line (for short lists of numbers). */
void json_array_compact(json_w *w, const char *key);
void json_end(json_w *w);          /* closes the innermost object or array */
void json_number(json_w *w, const char *key, double v);
/* A number with at most `decimals` decimals, trailing zeros dropped (coordinates: 7 = 1e-7 deg). */
void json_number_fixed(json_w *w, const char *key, double v, int decimals);
void json_int(json_w *w, const char *key, long long v);
void json_uint(json_w *w, const char *key, unsigned long long v);
void json_string(json_w *w, const char *key, const char *s); /* NULL is written as null */
void json_bool(json_w *w, const char *key, int v);
void json_null(json_w *w, const char *key);
/* A compact array of n numbers. */
void json_numbers(json_w *w, const char *key, size_t n, const double *v);
/* Finishes the document (a final newline). */
void json_finish(json_w *w);

/* Writes a string literal with JSON escapes (also used by the KML/GeoJSON writers). */
void json_write_escaped(FILE *f, const char *s);

#endif
