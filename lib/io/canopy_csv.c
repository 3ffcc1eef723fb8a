/*
 * The canopy's coefficient table from a CSV file: chute_canopy_load_coefficients_csv
 * (canopy.h; limits and messages in docs/reliability.md, "The coefficient CSV reader").
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "model.h"
#include "numlocale.h"

#define CANOPY_CHECK(c) do { if (!(c)) return CHUTE_E_INVALID_ARG; chute_i_clear(&(c)->err); } while (0)

/*
 * The reader trusts nothing in the file: it may be any file a configuration names (a binary,
 * /etc/shadow, a FIFO). Lines are read byte by byte into a bounded buffer, a message quotes at
 * most CSV_EXCERPT printable characters of it, numbers must be decimal and representable, and
 * the row count is capped, so no input can make it crash, hang on one line or allocate without
 * bound (tests/fuzz/fuzz_canopy_csv.c runs it on mutated files).
 */
#define CSV_LINE_MAX 510      /* characters of a line, without its end */
#define CSV_EXCERPT 16        /* characters of the file quoted in a message */
#define CSV_MAX_ROWS 100000   /* alpha in [0, 180] strictly increasing: far more than any table */
#define CSV_MAX_BYTES (64L << 20) /* comments included: a file the reader stops at */

static const char *const csv_col[3] = {"alpha_deg", "c_t", "c_n"};

/* A short printable excerpt of s[0..len) for a message: bytes outside ASCII 0x20..0x7e become
 * '?', and "..." marks a cut. */
static void excerpt(char out[CSV_EXCERPT + 4], const char *s, size_t len)
{
    size_t k = 0;
    for (; k < len && k < CSV_EXCERPT; k++) {
        unsigned char ch = (unsigned char)s[k];
        out[k] = ch >= 0x20 && ch < 0x7f ? (char)ch : '?';
    }
    if (k < len) {
        memcpy(out + k, "...", 3);
        k += 3;
    }
    out[k] = '\0';
}

/* True when the header line p (NUL-terminated, no line end) is exactly alpha_deg,c_t,c_n,
 * allowing blanks around the names. */
static int csv_header_ok(const char *p)
{
    for (int k = 0; k < 3; k++) {
        while (*p == ' ' || *p == '\t') p++;
        size_t len = strlen(csv_col[k]);
        if (strncmp(p, csv_col[k], len) != 0) return 0;
        p += len;
        while (*p == ' ' || *p == '\t') p++;
        if (k < 2 && *p++ != ',') return 0;
    }
    return *p == '\0';
}

/*
 * One line into buf (its end, "\n" or "\r\n", removed): 1 read, 0 at end of file. *len gets
 * its length, *too_long whether it went beyond the buffer, *nul the 1-based column of a NUL
 * byte (0: none). A comment line is skipped to its end whatever it holds; any other line
 * stops being read at its first NUL or beyond the buffer, so that a file with no line end
 * at all (/dev/zero) ends the read instead of being consumed for ever. *bytes counts what
 * was read, for the size cap.
 */
static int csv_read_line(FILE *f, char buf[CSV_LINE_MAX + 1], size_t *len, int *too_long, size_t *nul, long *bytes)
{
    size_t n = 0;
    int ch, any = 0, comment = 0, content = 0;
    *too_long = 0;
    *nul = 0;
    while ((ch = getc(f)) != EOF) {
        any = 1;
        if (++*bytes > CSV_MAX_BYTES) break;
        if (ch == '\n') break;
        if (!comment && !content && ch != ' ' && ch != '\t') {
            comment = ch == '#';
            content = !comment;
        }
        if (ch == '\0' && !*nul) *nul = n + 1;
        if (n < CSV_LINE_MAX) buf[n++] = (char)ch;
        else *too_long = 1;
        if (content && (*nul || *too_long)) break;
    }
    if (n > 0 && buf[n - 1] == '\r' && !*too_long) n--;
    buf[n] = '\0';
    *len = n;
    return any;
}

enum { NUM_OK, NUM_MISSING, NUM_NOT_A_NUMBER, NUM_HEX, NUM_RANGE };

/* A decimal number at p after blanks: *v and *end, or why not. strtod alone would also take
 * hexadecimal floats and turn 1e-400 into 0 or 1e400 into inf without a word. */
static int csv_number(const char *p, const char **start, const char **end, double *v)
{
    while (*p == ' ' || *p == '\t') p++;
    *start = p;
    if (*p == '\0' || *p == ',') return NUM_MISSING;
    const char *q = p + (*p == '+' || *p == '-');
    if (q[0] == '0' && (q[1] == 'x' || q[1] == 'X')) return NUM_HEX;
    char *e;
    errno = 0;
    *v = chute_i_strtod(p, &e); /* the C locale's, whatever the caller's (numlocale.h) */
    if (e == p) return NUM_NOT_A_NUMBER;
    *end = e;
    /* inf and nan parse without ERANGE and are refused by the finite check with their name. */
    if (errno == ERANGE) return NUM_RANGE;
    return NUM_OK;
}

/* A data row "alpha_deg,c_t,c_n" of line line_no: the three values, or a CHUTE_E_PARSE
 * naming file:line:column. */
static int csv_row(chute_canopy *c, const char *path, int line_no, const char *line, double v[3])
{
    const char *p = line;
    char ex[CSV_EXCERPT + 4];
    for (int k = 0; k < 3; k++) {
        const char *start, *end = NULL;
        int why = csv_number(p, &start, &end, &v[k]);
        int col = (int)(start - line) + 1;
        size_t flen = strcspn(start, ",");
        excerpt(ex, start, flen);
        switch (why) {
        case NUM_MISSING:
            return chute_i_fail(&c->err, CHUTE_E_PARSE,
                                "%s:%d:%d: expected three numbers alpha_deg,c_t,c_n, but %s is missing", path,
                                line_no, col, csv_col[k]);
        case NUM_NOT_A_NUMBER:
            return chute_i_fail(&c->err, CHUTE_E_PARSE, "%s:%d:%d: %s: expected a number, got \"%s\"", path, line_no,
                                col, csv_col[k], ex);
        case NUM_HEX:
            return chute_i_fail(&c->err, CHUTE_E_PARSE,
                                "%s:%d:%d: %s: expected a decimal number, got the hexadecimal \"%s\"", path, line_no,
                                col, csv_col[k], ex);
        case NUM_RANGE:
            return chute_i_fail(&c->err, CHUTE_E_PARSE,
                                "%s:%d:%d: %s: \"%s\" is outside the normal range of a double (it would read as %g)", path,
                                line_no, col, csv_col[k], ex, v[k]);
        default:
            break;
        }
        p = end;
        while (*p == ' ' || *p == '\t') p++;
        if (k < 2 && *p != ',') {
            excerpt(ex, p, strlen(p));
            return chute_i_fail(&c->err, CHUTE_E_PARSE,
                                *p ? "%s:%d:%d: expected a ',' after %s, got \"%s\""
                                   : "%s:%d:%d: expected three numbers alpha_deg,c_t,c_n, the line ends after %s%s",
                                path, line_no, (int)(p - line) + 1, csv_col[k], ex);
        }
        if (k < 2) p++;
    }
    if (*p != '\0') {
        excerpt(ex, p, strlen(p));
        return chute_i_fail(&c->err, CHUTE_E_PARSE,
                            "%s:%d:%d: expected three numbers alpha_deg,c_t,c_n, got more after c_n: \"%s\"", path,
                            line_no, (int)(p - line) + 1, ex);
    }
    return CHUTE_OK;
}

/* The table rules for a parsed row, checked here so that the message can name the line. */
static int csv_row_rules(chute_canopy *c, const char *path, int line_no, const double v[3], size_t n,
                         double prev_alpha)
{
    for (int k = 0; k < 3; k++)
        if (!isfinite(v[k]))
            return chute_i_fail(&c->err, CHUTE_E_PARSE, "%s:%d: %s must be finite, got %g", path, line_no, csv_col[k],
                                v[k]);
    for (int k = 1; k < 3; k++)
        if (!(fabs(v[k]) <= CH_COEF_MAX))
            return chute_i_fail(&c->err, CHUTE_E_PARSE, "%s:%d: %s must be in [%g, %g], got %g", path, line_no,
                                csv_col[k], -CH_COEF_MAX, CH_COEF_MAX, v[k]);
    if (n == 0 && v[0] != 0.0)
        return chute_i_fail(&c->err, CHUTE_E_PARSE, "%s:%d: alpha_deg must start at 0, got %g", path, line_no, v[0]);
    if (n > 0 && !(v[0] > prev_alpha))
        return chute_i_fail(&c->err, CHUTE_E_PARSE, "%s:%d: alpha_deg must be strictly increasing, but %g follows %g",
                            path, line_no, v[0], prev_alpha);
    if (v[0] > 180.0)
        return chute_i_fail(&c->err, CHUTE_E_PARSE, "%s:%d: alpha_deg must not exceed 180, got %g", path, line_no, v[0]);
    if (n >= CSV_MAX_ROWS)
        return chute_i_fail(&c->err, CHUTE_E_PARSE, "%s:%d: more than %d data rows", path, line_no, CSV_MAX_ROWS);
    return CHUTE_OK;
}

/* Reads the rows of an open file into *rows (3 values a row, row-major), *n of them. */
static int csv_read_rows(chute_canopy *c, FILE *f, const char *path, double **rows, size_t *n)
{
    size_t cap = 0;
    int line_no = 0, header_seen = 0;
    char line[CSV_LINE_MAX + 1], ex[CSV_EXCERPT + 4];
    size_t len, nul;
    int too_long;
    long bytes = 0;
    *rows = NULL;
    *n = 0;
    while (csv_read_line(f, line, &len, &too_long, &nul, &bytes)) {
        line_no++;
        if (bytes > CSV_MAX_BYTES)
            return chute_i_fail(&c->err, CHUTE_E_PARSE, "%s:%d: the file is larger than %ld bytes: not a coefficient table",
                                path, line_no, CSV_MAX_BYTES);
        char *p = line;
        /* A UTF-8 byte-order mark (spreadsheets write one) is not part of the header. */
        if (line_no == 1 && len >= 3 && memcmp(p, "\xEF\xBB\xBF", 3) == 0) p += 3;
        while (*p == ' ' || *p == '\t') p++;
        if (*p == '#') continue; /* a comment may be of any length and hold any byte */
        if (nul)
            return chute_i_fail(&c->err, CHUTE_E_PARSE, "%s:%d:%zu: a NUL byte: not a text file", path, line_no, nul);
        if (too_long)
            return chute_i_fail(&c->err, CHUTE_E_PARSE, "%s:%d: line longer than %d characters", path, line_no,
                                CSV_LINE_MAX);
        if (*p == '\0') continue;
        if (!header_seen) {
            header_seen = 1;
            if (!csv_header_ok(p)) {
                excerpt(ex, p, strlen(p));
                return chute_i_fail(&c->err, CHUTE_E_PARSE, "%s:%d: expected the header \"alpha_deg,c_t,c_n\", got \"%s\"",
                                    path, line_no, ex);
            }
            continue;
        }
        double v[3];
        CH_TRY(csv_row(c, path, line_no, line, v));
        CH_TRY(csv_row_rules(c, path, line_no, v, *n, *n ? (*rows)[3 * (*n - 1)] : 0.0));
        if (*n == cap) {
            size_t ncap = cap ? 2 * cap : 32;
            double *na = realloc(*rows, 3 * ncap * sizeof *na);
            if (!na) return chute_i_fail(&c->err, CHUTE_E_NOMEM, "out of memory reading %s", path);
            *rows = na;
            cap = ncap;
        }
        memcpy(*rows + 3 * *n, v, sizeof v);
        (*n)++;
    }
    if (ferror(f)) return chute_i_fail(&c->err, CHUTE_E_IO, "cannot read coefficient table %s: %s", path, strerror(errno));
    if (*n < 2) return chute_i_fail(&c->err, CHUTE_E_PARSE, "%s: needs at least 2 data rows, found %zu", path, *n);
    return CHUTE_OK;
}

int chute_canopy_load_coefficients_csv(chute_canopy *c, const char *path)
{
    CANOPY_CHECK(c);
    if (!path) return chute_i_fail(&c->err, CHUTE_E_INVALID_ARG, "canopy coefficient CSV path must not be NULL");
    FILE *f;
    CH_TRY(chute_i_open_regular(&c->err, path, "coefficient table", &f));
    double *rows = NULL;
    size_t n = 0;
    int rc = csv_read_rows(c, f, path, &rows, &n);
    fclose(f);
    if (rc == CHUTE_OK) {
        /* Columns for the table setter, which keeps the old table on any failure. */
        double *al = malloc(3 * n * sizeof *al);
        if (!al) {
            rc = chute_i_fail(&c->err, CHUTE_E_NOMEM, "out of memory reading %s", path);
        } else {
            for (size_t i = 0; i < n; i++) {
                al[i] = rows[3 * i];
                al[n + i] = rows[3 * i + 1];
                al[2 * n + i] = rows[3 * i + 2];
            }
            rc = chute_canopy_set_coefficients(c, n, al, al + n, al + 2 * n);
            if (rc != CHUTE_OK) {
                char msg[CH_ERRMSG_SIZE];
                snprintf(msg, sizeof msg, "%s", c->err.msg);
                chute_i_fail(&c->err, rc, "%s: %s", path, msg);
            }
            free(al);
        }
    }
    free(rows);
    return rc;
}
