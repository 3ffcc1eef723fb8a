/*
 * The report's data block (see html_report.h): the files of the output set, each as a member
 * of one JSON object, {"files": {"summary.json": {"json": ...}, "landings.csv": {"text": ...,
 * "rows": N, "kept": M}, ...}}. JSON files go in as written (they are the tool's own); text
 * files as JSON strings. Everything is escaped for a <script> element: '<', '>' and '&' only
 * ever appear inside JSON strings, where they are written as \u003c, \u003e, \u0026, so the
 * element cannot be closed and no markup can start, whatever a file holds.
 */
#include "html_report.h"
#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <chute/chute.h>

FILE *html_src_open(const html_src *s, const char *name)
{
    int fd = -1;
    if (s->d) {
        for (size_t i = 0; i < s->d->npending; i++)
            if (strcmp(s->d->pending[i].name, name) == 0) {
                fd = openat(s->d->dfd, s->d->pending[i].tmp, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
                break;
            }
    } else {
        fd = openat(s->dfd, name, O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    }
    if (fd < 0) return NULL;
    FILE *f = fdopen(fd, "r");
    if (!f) close(fd);
    return f;
}

static int src_has(const html_src *s, const char *name)
{
    FILE *f = html_src_open(s, name);
    if (f) fclose(f);
    return f != NULL;
}

const char *html_src_command(const html_src *s)
{
    /* carp and sensitivity first: their directories may also hold an mc run's landings. */
    if (src_has(s, "carp.json")) return "carp";
    if (src_has(s, "sensitivity.json")) return "sensitivity";
    if (src_has(s, "study.json")) return "study";
    if (src_has(s, "summary.json")) return "mc";
    return NULL;
}

/* One byte of a JSON string, escaped for JSON and for a <script> element. */
static void put_string_byte(FILE *f, unsigned char c)
{
    switch (c) {
    case '"': fputs("\\\"", f); break;
    case '\\': fputs("\\\\", f); break;
    case '\n': fputs("\\n", f); break;
    case '\r': fputs("\\r", f); break;
    case '\t': fputs("\\t", f); break;
    case '<': fputs("\\u003c", f); break;
    case '>': fputs("\\u003e", f); break;
    case '&': fputs("\\u0026", f); break;
    default:
        if (c < 0x20 || c == 0x7f) fprintf(f, "\\u%04x", c);
        else fputc(c, f);
    }
}

static void put_string(FILE *f, const char *s, size_t n)
{
    fputc('"', f);
    for (size_t i = 0; i < n; i++) put_string_byte(f, (unsigned char)s[i]);
    fputc('"', f);
}

/* A JSON document as it is; the three markup characters (only valid inside its strings) escaped. */
static void put_json(FILE *f, const char *s, size_t n)
{
    for (size_t i = 0; i < n; i++) {
        unsigned char c = (unsigned char)s[i];
        if (c == '<') fputs("\\u003c", f);
        else if (c == '>') fputs("\\u003e", f);
        else if (c == '&') fputs("\\u0026", f);
        else if (c != 0) fputc(c, f);
    }
}

/* The whole file, up to max bytes; NULL when absent, *too_big when larger. */
static char *read_all(FILE *f, size_t max, size_t *n, int *too_big)
{
    size_t cap = 1 << 16, len = 0;
    char *b = malloc(cap);
    *too_big = 0;
    while (b) {
        if (len == cap) {
            if (cap > max) {
                *too_big = 1;
                free(b);
                return NULL;
            }
            char *nb = realloc(b, 2 * cap);
            if (!nb) break;
            b = nb;
            cap *= 2;
        }
        size_t got = fread(b + len, 1, cap - len, f);
        len += got;
        if (got == 0) break;
    }
    if (!b || ferror(f) || len > max) {
        *too_big = b && len > max;
        free(b);
        return NULL;
    }
    *n = len;
    return b;
}

typedef struct data_w {
    FILE *f;
    int nfiles;
    char skipped[512]; /* files left out (too big), for the page to say */
} data_w;

static void member(data_w *w, const char *name)
{
    fputs(w->nfiles++ ? ",\n" : "\n", w->f);
    put_string(w->f, name, strlen(name));
    fputs(": ", w->f);
}

static void note_skipped(data_w *w, const char *name)
{
    size_t l = strlen(w->skipped);
    snprintf(w->skipped + l, sizeof w->skipped - l, "%s%s", l ? ", " : "", name);
}

/* A file as {"json": ...} or {"text": "..."}. */
static void embed_file(data_w *w, const html_src *s, const char *name, int is_json)
{
    FILE *in = html_src_open(s, name);
    if (!in) return;
    size_t n = 0;
    int too_big = 0;
    char *b = read_all(in, HTML_MAX_FILE_BYTES, &n, &too_big);
    fclose(in);
    if (!b) {
        note_skipped(w, name);
        return;
    }
    member(w, name);
    fputs(is_json ? "{\"json\": " : "{\"text\": ", w->f);
    if (is_json && n > 0) put_json(w->f, b, n);
    else if (is_json) fputs("null", w->f);
    else put_string(w->f, b, n);
    fputc('}', w->f);
    free(b);
}

/*
 * landings.csv (or inputs.csv, row for row the same samples): its header and at most
 * HTML_MAX_POINTS rows, every k-th (k the smallest stride that fits), as {"text": ...,
 * "rows": N, "kept": M, "stride": k}.
 */
static void embed_rows(data_w *w, const html_src *s, const char *name)
{
    FILE *in = html_src_open(s, name);
    if (!in) return;
    char *line = NULL;
    size_t cap = 0, rows = 0;
    ssize_t len;
    while ((len = getline(&line, &cap, in)) > 0) rows++;
    if (rows > 0) rows--; /* the header */
    size_t stride = rows > HTML_MAX_POINTS ? (rows + HTML_MAX_POINTS - 1) / HTML_MAX_POINTS : 1, kept = 0;
    rewind(in);
    member(w, name);
    fputs("{\"text\": \"", w->f);
    for (size_t i = 0; (len = getline(&line, &cap, in)) > 0; i++) {
        if (i > 0 && (i - 1) % stride != 0) continue;
        if (i > 0) kept++;
        for (ssize_t j = 0; j < len; j++) put_string_byte(w->f, (unsigned char)line[j]);
    }
    fprintf(w->f, "\", \"rows\": %zu, \"kept\": %zu, \"stride\": %zu}", rows, kept, stride);
    free(line);
    fclose(in);
}

/* A GeoJSON feature of the tool's layout (one "    {" ... "    }" block) that is a landing point. */
static int is_landing_feature(const char *b, size_t n)
{
    static const char key[] = "\"kind\": \"landing\"";
    for (size_t i = 0; i + sizeof key - 1 <= n; i++)
        if (memcmp(b + i, key, sizeof key - 1) == 0) return 1;
    return 0;
}

/*
 * The GeoJSON without its landing points (landings.csv has them, with their latitude and
 * longitude): the tool writes one feature per block of lines opened by "    {" and closed by
 * "    }" or "    },"; the blocks kept are rejoined with commas. Any other layout goes through
 * unfiltered (only larger).
 */
static void embed_geojson(data_w *w, const html_src *s, const char *name)
{
    FILE *in = html_src_open(s, name);
    if (!in) return;
    member(w, name);
    fputs("{\"json\": ", w->f);
    char *line = NULL, *feat = NULL;
    size_t cap = 0, fcap = 0, flen = 0;
    int in_feature = 0, kept = 0, failed = 0;
    ssize_t len;
    while ((len = getline(&line, &cap, in)) > 0) {
        if (!in_feature && len >= 6 && strncmp(line, "    {\n", 6) == 0) {
            in_feature = 1;
            flen = 0;
        }
        if (!in_feature) {
            put_json(w->f, line, (size_t)len);
            continue;
        }
        if (flen + (size_t)len + 1 > fcap) {
            size_t nc = 2 * (flen + (size_t)len + 1);
            char *nf = realloc(feat, nc);
            if (!nf) {
                failed = 1;
                break;
            }
            feat = nf;
            fcap = nc;
        }
        memcpy(feat + flen, line, (size_t)len);
        flen += (size_t)len;
        if (strncmp(line, "    }", 5) == 0) {
            in_feature = 0;
            if (is_landing_feature(feat, flen)) continue;
            /* Its own comma dropped; one before it when it is not the first kept. */
            if (flen >= 3 && feat[flen - 2] == ',') feat[flen - 2] = '\n', flen--;
            if (kept++) fputs(",\n", w->f);
            put_json(w->f, feat, flen - 1);
            fputc('\n', w->f);
        }
    }
    if (failed) fputs("null", w->f); /* out of memory: the page says the file is unreadable */
    fputc('}', w->f);
    free(line);
    free(feat);
    fclose(in);
}

void html_write_data(FILE *f, const html_src *s)
{
    static const char *const json_files[] = {"summary.json", "carp.json", "study.json", "sensitivity.json", NULL};
    static const char *const text_files[] = {"nominal.csv", "carp.csv", "study.csv", "convergence.csv",
                                             "convergence.svg", "carp.svg",         "fig15-scatter.svg",
                                             "fig12-convergence.svg", "study.svg", "sensitivity.svg", NULL};
    data_w w = {f, 0, ""};
    fputs("<script type=\"application/json\" id=\"chute-data\">\n{\"files\": {", f);
    for (const char *const *n = json_files; *n; n++) embed_file(&w, s, *n, 1);
    embed_rows(&w, s, "landings.csv");
    embed_rows(&w, s, "inputs.csv");
    embed_geojson(&w, s, "landings.geojson");
    embed_geojson(&w, s, "carp.geojson");
    for (const char *const *n = text_files; *n; n++) embed_file(&w, s, *n, 0);
    fputs("\n},\n\"skipped\": ", f);
    put_string(f, w.skipped, strlen(w.skipped));
    fputs(",\n\"generator\": ", f);
    char gen[96];
    snprintf(gen, sizeof gen, "chute %s", CHUTE_VERSION_STRING);
    put_string(f, gen, strlen(gen));
    fputs("}\n</script>\n", f);
}
