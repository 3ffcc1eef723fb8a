/* Numeric CSV tables: see csvtable.h. */
#include "csvtable.h"
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "config_value.h"
#include "tablelimits.h"

#define CSV_MAX_COLS 5
#define CSV_MAX_ROWS CHUTE_I_TABLE_MAX_ROWS /* the library's profile readers stop at the same row */
#define CSV_EXCERPT 24            /* characters of the file a message may quote (printable ASCII) */

/*
 * At most CSV_EXCERPT printable ASCII characters of s for a message, others as '?', "..."
 * after a cut: a config naming /etc/shadow as a table must not get its first line printed.
 */
static const char *excerpt(char out[CSV_EXCERPT + 4], const char *s)
{
    size_t k = 0;
    for (; s[k] && k < CSV_EXCERPT; k++) {
        unsigned char ch = (unsigned char)s[k];
        out[k] = ch >= 0x20 && ch < 0x7f ? (char)ch : '?';
    }
    if (s[k]) {
        memcpy(out + k, "...", 3);
        k += 3;
    }
    out[k] = '\0';
    return out;
}

static char *trim(char *s)
{
    while (*s == ' ' || *s == '\t') s++;
    size_t n = strlen(s);
    while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t' || s[n - 1] == '\r' || s[n - 1] == '\n')) s[--n] = '\0';
    return s;
}

/* Splits line at commas in place; returns the field count (at most max). */
static size_t split(char *line, char **fields, size_t max)
{
    size_t n = 0;
    char *p = line;
    for (;;) {
        char *comma = strchr(p, ',');
        if (n < max) fields[n] = trim(p);
        n++;
        if (!comma) break;
        *comma = '\0';
        p = comma + 1;
    }
    return n;
}

enum { LINE_OK, LINE_EOF, LINE_TOO_LONG, LINE_NUL };

/*
 * One line into buf (without its end), reading at most size - 1 characters of it: a long
 * line is an error (fgets would hand on its rest as a line of its own) and so is a NUL byte
 * (a C string would silently end there). Bounded memory whatever the file holds.
 */
static int read_line(FILE *f, char *buf, size_t size)
{
    size_t n = 0;
    int c, nul = 0;
    while ((c = getc(f)) != EOF && c != '\n') {
        if (c == '\0') nul = 1;
        if (n + 1 < size) buf[n++] = (char)c;
        else {
            while ((c = getc(f)) != EOF && c != '\n') {
            }
            return LINE_TOO_LONG;
        }
    }
    buf[n] = '\0';
    if (c == EOF && n == 0 && !nul) return LINE_EOF;
    return nul ? LINE_NUL : LINE_OK;
}

static int grow(cfg_table *t, size_t ncols, size_t *cap)
{
    size_t ncap = *cap ? 2 * *cap : 64;
    double *nx = realloc(t->x, ncap * sizeof *nx);
    if (!nx) return -1;
    t->x = nx;
    for (size_t c = 0; c + 1 < ncols; c++) {
        double *ny = realloc(t->col[c], ncap * sizeof *ny);
        if (!ny) return -1;
        t->col[c] = ny;
    }
    *cap = ncap;
    return 0;
}

int csvtable_read(const char *path, const char *const *names, size_t nreq, size_t nopt, cfg_table *t,
                  char *err, size_t errsize)
{
    memset(t, 0, sizeof *t);
    FILE *f = fopen(path, "r");
    if (!f) {
        snprintf(err, errsize, "cannot open '%s': %s", path, strerror(errno));
        return -1;
    }
    char buf[4096], ex[CSV_EXCERPT + 4];
    char *fields[CSV_MAX_COLS + 1];
    size_t ncols = 0, cap = 0, lineno = 0;
    int rc = -1;
    int status;
    while ((status = read_line(f, buf, sizeof buf)) != LINE_EOF) {
        lineno++;
        if (status == LINE_TOO_LONG) {
            snprintf(err, errsize, "%s:%zu: line longer than %zu characters: not a table", path, lineno, sizeof buf - 2);
            goto done;
        }
        if (status == LINE_NUL) {
            snprintf(err, errsize, "%s:%zu: a NUL byte: not a text file", path, lineno);
            goto done;
        }
        char *line = trim(buf);
        if (line[0] == '\0' || line[0] == '#') continue;
        size_t nf = split(line, fields, CSV_MAX_COLS + 1);
        if (ncols == 0) {
            /* Header: required names in order, then optional ones in order. */
            if (nf < nreq || nf > nreq + nopt) {
                snprintf(err, errsize, "%s:%zu: header must have %zu to %zu columns, got %zu", path, lineno, nreq,
                         nreq + nopt, nf);
                goto done;
            }
            for (size_t c = 0; c < nf; c++) {
                if (strcmp(fields[c], names[c]) != 0) {
                    snprintf(err, errsize, "%s:%zu: header column %zu must be '%s', got '%s'", path, lineno, c + 1,
                             names[c], excerpt(ex, fields[c]));
                    goto done;
                }
            }
            ncols = nf;
            continue;
        }
        if (nf != ncols) {
            snprintf(err, errsize, "%s:%zu: expected %zu values, got %zu", path, lineno, ncols, nf);
            goto done;
        }
        if (t->n == CSV_MAX_ROWS) {
            snprintf(err, errsize, "%s:%zu: more than %d rows", path, lineno, CSV_MAX_ROWS);
            goto done;
        }
        if (t->n == cap && grow(t, ncols, &cap) != 0) {
            snprintf(err, errsize, "%s: out of memory", path);
            goto done;
        }
        for (size_t c = 0; c < ncols; c++) {
            double v = 0;
            if (cv_decimal(fields[c], &v) != 0) { /* the config's rule: decimal, finite, representable */
                snprintf(err, errsize, "%s:%zu: column '%s': expected a finite decimal number, got '%s'", path, lineno,
                         names[c], excerpt(ex, fields[c]));
                goto done;
            }
            if (c == 0) t->x[t->n] = v;
            else t->col[c - 1][t->n] = v;
        }
        t->n++;
    }
    if (ferror(f)) {
        snprintf(err, errsize, "%s: read error: %s", path, strerror(errno));
        goto done;
    }
    if (ncols == 0) {
        snprintf(err, errsize, "%s: no header line (expected '%s,...')", path, names[0]);
        goto done;
    }
    if (t->n == 0) {
        snprintf(err, errsize, "%s: no data rows", path);
        goto done;
    }
    rc = 0;
done:
    fclose(f);
    if (rc != 0) cfg_table_free(t);
    return rc;
}
