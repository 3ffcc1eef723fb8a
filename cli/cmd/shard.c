/* Sample files of shards and checkpoints: see shard.h. */
#include "shard.h"
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define SHARD_MAGIC_1 "chute-samples 1"
#define SHARD_MAGIC "chute-samples 2"
#define SHARD_LINE_MAX (1 << 20) /* the longest header line read (a --set of a long list) */
#define SHARD_NCOL 19 /* the value columns of mc_results, in chute_mc_column order */
#define SHARD_NCOL_1_2 11 /* ... of a file of chute 1.2 (no opening-shock columns: read as NaN) */
#define SHARD_NCOL_15 15  /* ... of one written before the terrain and geodesy columns (read as NaN) */

static double *column(const mc_results *r, int c)
{
    double *const cols[SHARD_NCOL] = {r->x,    r->y,        r->t,        r->speed, r->alpha, r->step,
                                      r->t_drogue, r->t_deploy, r->t_ls, r->t_full, r->riser,
                                      r->g_load, r->t_g_load, r->q_max, r->riser_err, r->land_z,
                                      r->land_slope, r->lat, r->lon};
    return cols[c];
}

void shard_range(size_t samples, size_t k, size_t n, size_t *first, size_t *count)
{
    size_t q = samples / n, rem = samples % n, i = k - 1;
    *first = i * q + (i < rem ? i : rem);
    *count = q + (i < rem ? 1 : 0);
}

int shard_has_sets(const shard_header *h) { return h->version != 1; }

void shard_escape(FILE *f, const char *s)
{
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        if (*p == '\\') fputs("\\\\", f);
        else if (*p < 0x20 || *p == 0x7f) fprintf(f, "\\x%02x", (unsigned)*p);
        else fputc(*p, f);
    }
}

static int hex_digit(char c) { return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1; }

int shard_unescape(char *s)
{
    char *w = s;
    for (const char *p = s; *p; p++) {
        if (*p != '\\') {
            *w++ = *p;
        } else if (p[1] == '\\') {
            *w++ = '\\', p++;
        } else if (p[1] == 'x' && hex_digit(p[2]) >= 0 && hex_digit(p[3]) >= 0) {
            int c = hex_digit(p[2]) * 16 + hex_digit(p[3]);
            if (c == 0) return -1;
            *w++ = (char)c, p += 3;
        } else {
            return -1;
        }
    }
    *w = '\0';
    return 0;
}

void shard_print_sets(FILE *f, const shard_header *h)
{
    if (h->nsets == 0) fputs("no --set", f);
    for (size_t i = 0; i < h->nsets; i++) {
        /* Single-quoted as a shell takes it (' as '\''), a control byte as \xhh: the message
         * stays one line. */
        fputs(i ? " --set '" : "--set '", f);
        for (const unsigned char *p = (const unsigned char *)h->sets[i]; *p; p++) {
            if (*p == '\'') fputs("'\\''", f);
            else if (*p < 0x20 || *p == 0x7f) fprintf(f, "\\x%02x", (unsigned)*p);
            else fputc(*p, f);
        }
        fputc('\'', f);
    }
}

/* The header lines but "end", as written and as checked (format h->version, 0: the current);
 * malloc'ed into *text, its length into *len. 0, or -1 (out of memory). */
static int header_text(const shard_header *h, char **text, size_t *len)
{
    *len = 0;
    *text = NULL;
    FILE *f = open_memstream(text, len);
    if (!f) return -1;
    fprintf(f, "%s\nfingerprint %s\nlibrary %s\nconfig ", h->version == 1 ? SHARD_MAGIC_1 : SHARD_MAGIC,
            h->fingerprint, h->library);
    /* Format 2 escapes the path as a set line (a newline in a file name would end the line);
     * format 1 wrote it as it was. */
    if (!h->config) fputc('-', f);
    else if (h->version == 1) fputs(h->config, f);
    else shard_escape(f, h->config);
    fputc('\n', f);
    if (shard_has_sets(h)) {
        fprintf(f, "sets %zu\n", h->nsets);
        for (size_t i = 0; i < h->nsets; i++) {
            fputs("set ", f);
            shard_escape(f, h->sets[i]);
            fputc('\n', f);
        }
    }
    fprintf(f, "samples %zu\nseed %llu\nrange %zu %zu\nextra_columns %d\ncolumns %zu\n", h->samples,
            (unsigned long long)h->seed, h->first, h->count, h->extra_columns, h->columns);
    int bad = ferror(f);
    if (fclose(f) != 0 || bad) {
        free(*text);
        *text = NULL;
        return -1;
    }
    return 0;
}

int shard_write_header(FILE *f, const shard_header *h)
{
    char *text;
    size_t n;
    if (header_text(h, &text, &n) != 0) return -1;
    fputs(text, f);
    fprintf(f, "end %08x\n", (unsigned)fingerprint_fnv32(text, n));
    free(text);
    return ferror(f) ? -1 : 0;
}

int shard_write_records(FILE *f, const mc_results *r, size_t base, size_t from, size_t count)
{
    char line[1024];
    for (size_t i = from; i < from + count; i++) {
        if (r->status[i] == CHUTE_SAMPLE_NOT_RUN) continue; /* nothing to keep: it runs again */
        int n = snprintf(line, sizeof line, "%zu %d", base + i, (int)r->status[i]);
        for (int c = 0; c < SHARD_NCOL; c++) {
            double v = column(r, c)[i];
            /* NaN is written as "nan" whatever its sign: no output tells NaNs apart. */
            n += isnan(v) ? snprintf(line + n, sizeof line - (size_t)n, " nan")
                          : snprintf(line + n, sizeof line - (size_t)n, " %a", v);
        }
        fprintf(f, "%s %08x\n", line, (unsigned)fingerprint_fnv32(line, (size_t)n));
    }
    return ferror(f) ? -1 : 0;
}

void shard_header_free(shard_header *h)
{
    free(h->config);
    h->config = NULL;
    /* Owned when read: the strings and the array were malloc'ed by shard_read_header. */
    for (size_t i = 0; h->sets && i < h->nsets; i++) free((void *)h->sets[i]);
    free((void *)h->sets);
    h->sets = NULL;
    h->nsets = 0;
}

/* One line into buf (without its newline). 1: a full line, 0: EOF, 2: a last line without newline, -1 too long. */
static int get_line(FILE *f, char *buf, size_t size)
{
    if (!fgets(buf, (int)size, f)) return 0;
    size_t n = strlen(buf);
    if (n && buf[n - 1] == '\n') {
        buf[n - 1] = '\0';
        return 1;
    }
    if (n + 1 == size) return -1;
    return 2;
}

static int bad_header(const char *name, size_t line, const char *what)
{
    fprintf(stderr, "chute: %s:%zu: not a chute sample file (shard or checkpoint): %s\n", name, line, what);
    return -1;
}

static int parse_size(const char *s, size_t *out)
{
    if (!(s[0] >= '0' && s[0] <= '9')) return -1;
    char *end;
    errno = 0;
    unsigned long long v = strtoull(s, &end, 10);
    if (*end || errno == ERANGE || v > SIZE_MAX) return -1;
    *out = (size_t)v;
    return 0;
}

/*
 * One header line of any length up to SHARD_LINE_MAX into *buf (grown; *cap its size),
 * without its newline: 1 a full line, 0 EOF, 2 a last line without newline, -1 too long or
 * not text (a NUL byte: /dev/zero must not be read forever).
 */
static int get_long_line(FILE *f, char **buf, size_t *cap)
{
    size_t len = 0;
    for (;;) {
        if (*cap - len < 2) {
            if (*cap >= SHARD_LINE_MAX) return -1;
            size_t grown = *cap ? 2 * *cap : 4096;
            char *b = realloc(*buf, grown);
            if (!b) return -1;
            *buf = b, *cap = grown;
        }
        size_t room = *cap - len;
        if (!fgets(*buf + len, (int)room, f)) return len ? 2 : 0;
        size_t k = strlen(*buf + len);
        if (k == 0) return -1; /* a NUL first */
        len += k;
        if ((*buf)[len - 1] == '\n') {
            (*buf)[len - 1] = '\0';
            return 1;
        }
        if (k < room - 1) return feof(f) ? 2 : -1; /* short of a full buffer: the end, or a NUL */
    }
}

int shard_read_header(FILE *f, const char *name, shard_header *h)
{
    memset(h, 0, sizeof *h);
    static const char *const keys[] = {"fingerprint", "library", "config", "sets", "samples", "seed", "range",
                                       "extra_columns", "columns"};
    char *line = NULL, **sets = NULL;
    size_t cap = 0, lineno = 1;
    int rc = -1;
    char what[160];
    if (get_long_line(f, &line, &cap) != 1 || (strcmp(line, SHARD_MAGIC) != 0 && strcmp(line, SHARD_MAGIC_1) != 0)) {
        bad_header(name, 1, "the first line is not '" SHARD_MAGIC "' (or '" SHARD_MAGIC_1 "')");
        goto done;
    }
    h->version = strcmp(line, SHARD_MAGIC) == 0 ? 2 : 1;
    for (int k = 0; k < 9; k++) {
        if (k == 3 && h->version == 1) continue; /* format 1 has no sets */
        lineno++;
        if (get_long_line(f, &line, &cap) != 1) {
            bad_header(name, lineno, "the header ends early (or a line is too long)");
            goto done;
        }
        size_t kl = strlen(keys[k]);
        if (strncmp(line, keys[k], kl) != 0 || line[kl] != ' ') {
            snprintf(what, sizeof what, "expected the key '%s'", keys[k]);
            bad_header(name, lineno, what);
            goto done;
        }
        const char *v = line + kl + 1;
        size_t a = 0, b = 0;
        int ok = 1;
        switch (k) {
        case 0: ok = strlen(v) == FINGERPRINT_HEX - 1; if (ok) memcpy(h->fingerprint, v, FINGERPRINT_HEX); break;
        case 1: snprintf(h->library, sizeof h->library, "%s", v); break;
        case 2:
            if (strcmp(v, "-") != 0 && !(h->config = strdup(v))) {
                bad_header(name, lineno, "out of memory");
                goto done;
            }
            if (h->config && h->version != 1 && shard_unescape(h->config) != 0) {
                bad_header(name, lineno, "a malformed escape in the config path");
                goto done;
            }
            break;
        case 3:
            ok = parse_size(v, &a) == 0 && a <= SHARD_MAX_SETS && (sets = calloc(a ? a : 1, sizeof *sets));
            if (!ok) break;
            h->sets = (const char *const *)sets;
            for (size_t j = 0; j < a; j++) {
                lineno++;
                int g = get_long_line(f, &line, &cap);
                char *eq = g == 1 && strncmp(line, "set ", 4) == 0 && shard_unescape(line + 4) == 0
                               ? strchr(line + 4, '=') : NULL;
                if (!eq || eq == line + 4) {
                    bad_header(name, lineno, g == 1 ? "expected 'set KEY=VALUE' (escaped)" : "the header ends early");
                    goto done;
                }
                if (!(sets[j] = strdup(line + 4))) {
                    bad_header(name, lineno, "out of memory");
                    goto done;
                }
                h->nsets = j + 1;
            }
            break;
        case 4: ok = parse_size(v, &h->samples) == 0; break;
        case 5: ok = parse_size(v, &a) == 0; h->seed = a; break;
        case 6: {
            char first[32] = "", count[32] = "";
            ok = sscanf(v, "%31s %31s", first, count) == 2 && parse_size(first, &a) == 0 && parse_size(count, &b) == 0;
            h->first = a, h->count = b;
            break;
        }
        case 7: ok = (strcmp(v, "0") == 0 || strcmp(v, "1") == 0); h->extra_columns = v[0] == '1'; break;
        default:
            ok = parse_size(v, &h->columns) == 0 && (h->columns == SHARD_NCOL || h->columns == SHARD_NCOL_1_2 ||
                                                         h->columns == SHARD_NCOL_15);
            break;
        }
        if (!ok) {
            snprintf(what, sizeof what, "bad value of '%s': '%.60s'", keys[k], v);
            bad_header(name, lineno, what);
            goto done;
        }
    }
    char *text, end[64];
    size_t n;
    int made = header_text(h, &text, &n);
    snprintf(end, sizeof end, "end %08x", made == 0 ? (unsigned)fingerprint_fnv32(text, n) : 0u);
    free(text);
    lineno++;
    if (made != 0 || get_long_line(f, &line, &cap) != 1 || strcmp(line, end) != 0 || h->first > h->samples ||
        h->count > h->samples - h->first) {
        bad_header(name, lineno, "the header's check line does not match (damaged header)");
        goto done;
    }
    h->lines = lineno;
    rc = 0;
done:
    free(line);
    if (rc != 0) {
        if (!h->sets) free(sets);
        shard_header_free(h);
    }
    return rc;
}

/* One record line: 0 valid, -1 not. */
static int parse_record(char *line, size_t *index, int32_t *status, double v[SHARD_NCOL])
{
    char *sp = strrchr(line, ' ');
    if (!sp || strlen(sp + 1) != 8) return -1;
    char *end;
    unsigned long check = strtoul(sp + 1, &end, 16);
    if (*end || (uint32_t)check != fingerprint_fnv32(line, (size_t)(sp - line))) return -1;
    *sp = '\0';
    char *p = line, *tok;
    errno = 0;
    unsigned long long i = strtoull(p, &tok, 10);
    if (tok == p || *tok != ' ' || errno == ERANGE) return -1;
    long s = strtol(tok, &p, 10);
    if (p == tok || s < 0 || s >= chute_sample_status_count()) return -1;
    for (int c = 0; c < SHARD_NCOL; c++) {
        v[c] = strtod(p, &tok);
        if (tok == p) {
            if (c != SHARD_NCOL_1_2 && c != SHARD_NCOL_15) return -1;
            for (; c < SHARD_NCOL; c++) v[c] = NAN; /* a record of chute 1.2, or of 15 columns */
            break;
        }
        p = tok;
    }
    if (*p) return -1;
    *index = (size_t)i;
    *status = (int32_t)s;
    return 0;
}

int shard_read_records(FILE *f, const char *name, const shard_header *h, mc_results *r, size_t base,
                       unsigned char *have, shard_read *out)
{
    memset(out, 0, sizeof *out);
    out->good_end = ftell(f);
    char line[1024];
    size_t lineno = h->lines;
    for (;;) {
        int g = get_line(f, line, sizeof line);
        if (g == 0) break;
        lineno++;
        size_t index = 0;
        int32_t status = 0;
        double v[SHARD_NCOL];
        int ok = g == 1 && parse_record(line, &index, &status, v) == 0;
        if (!ok) {
            /* Only the last line may be torn: a crash stops the appends there. */
            int c = fgetc(f);
            if (c == EOF && !ferror(f)) {
                out->torn = 1;
                break;
            }
            fprintf(stderr, "chute: %s:%zu: a damaged sample record before the end of the file\n", name, lineno);
            return -1;
        }
        if (index < h->first || index - h->first >= h->count || index < base || index - base >= r->n) {
            fprintf(stderr, "chute: %s:%zu: sample %zu is outside the file's range %zu .. %zu\n", name, lineno, index,
                    h->first, h->first + h->count - 1);
            return -1;
        }
        index -= base;
        if (have[index]) {
            if (out->duplicates++ == 0) out->dup_first = index;
        }
        have[index] = 1;
        r->status[index] = status;
        for (int c = 0; c < SHARD_NCOL; c++) column(r, c)[index] = v[c];
        out->records++;
        out->good_end = ftell(f);
    }
    if (ferror(f)) {
        fprintf(stderr, "chute: %s: read error: %s\n", name, strerror(errno));
        return -1;
    }
    return 0;
}

int shard_read_next(FILE *f, const char *name, mc_results *r, size_t next, size_t n, size_t *lineno, shard_tail *tail)
{
    char line[1024];
    if (tail) memset(tail, 0, sizeof *tail), tail->good_end = ftell(f);
    for (size_t i = 0; i < n; i++) {
        int g = get_line(f, line, sizeof line);
        if (g == 0) {
            if (ferror(f)) {
                fprintf(stderr, "chute: %s: read error: %s\n", name, strerror(errno));
                return -1;
            }
            if (tail) {
                tail->end = 1;
                return 0;
            }
            fprintf(stderr, "chute: %s: ends before sample %zu of its range\n", name, next + i);
            return -1;
        }
        ++*lineno;
        size_t index = 0;
        int32_t status = 0;
        double v[SHARD_NCOL];
        if (g != 1 || parse_record(line, &index, &status, v) != 0) {
            /* A checkpoint's last line may be torn (a crash stops the appends there). */
            int c = fgetc(f);
            if (tail && c == EOF && !ferror(f)) {
                tail->torn = tail->end = 1;
                return 0;
            }
            fprintf(stderr, "chute: %s:%zu: a damaged sample record (sample %zu expected)\n", name, *lineno, next + i);
            return -1;
        }
        if (index != next + i) {
            fprintf(stderr, "chute: %s:%zu: sample %zu where %zu was expected: its records are not in index order (a "
                            "run without --stream appends them in the order its blocks finished); %s without --stream\n",
                    name, *lineno, index, next + i, tail ? "resume it" : "merge it");
            return -1;
        }
        r->status[i] = status;
        for (int c = 0; c < SHARD_NCOL; c++) column(r, c)[i] = v[c];
        if (tail) tail->got++, tail->good_end = ftell(f);
    }
    return 0;
}

int shard_same_run(const char *a_name, const shard_header *a, const char *b_name, const shard_header *b)
{
    if (a->seed != b->seed) {
        fprintf(stderr, "chute: %s is of seed %llu, %s of seed %llu: not the same run\n", a_name,
                (unsigned long long)a->seed, b_name, (unsigned long long)b->seed);
        return -1;
    }
    if (a->samples != b->samples) {
        fprintf(stderr, "chute: %s is of a run of %zu samples, %s of %zu: not the same run\n", a_name, a->samples,
                b_name, b->samples);
        return -1;
    }
    if (strcmp(a->library, b->library) != 0) {
        fprintf(stderr, "chute: %s was written with libchute %s, %s with %s: not the same run\n", a_name, a->library,
                b_name, b->library);
        return -1;
    }
    /* Before the fingerprint, which they change too: the options are what the user can compare. */
    int same_sets = a->nsets == b->nsets;
    for (size_t i = 0; same_sets && i < a->nsets; i++) same_sets = strcmp(a->sets[i], b->sets[i]) == 0;
    if (shard_has_sets(a) && shard_has_sets(b) && !same_sets) {
        fprintf(stderr, "chute: %s was run with ", a_name);
        shard_print_sets(stderr, a);
        fprintf(stderr, ", %s with ", b_name);
        shard_print_sets(stderr, b);
        fputs(": not the same run\n", stderr);
        return -1;
    }
    if (strcmp(a->fingerprint, b->fingerprint) != 0 || a->extra_columns != b->extra_columns) {
        fprintf(stderr, "chute: %s and %s are of different configs (fingerprints %s and %s): not the same run\n",
                a_name, b_name, a->fingerprint, b->fingerprint);
        return -1;
    }
    return 0;
}
