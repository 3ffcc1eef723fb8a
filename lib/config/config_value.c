/*
 * Converting one YAML node into a value: see config_value.h. Only plain (unquoted), untagged
 * scalars are numbers, so "42" in quotes or `!!str 42` is a type error rather than a silent
 * conversion; a number is decimal (the YAML 1.2 core schema's float syntax: no hexadecimal,
 * no C99 hex float), finite and representable: NaN and infinity in any spelling, 1e400
 * (overflow) and 1e-400 (underflow to 0, or below the smallest normal double) are refused.
 */
#include "config_value.h"
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "numlocale.h" /* numbers in the C locale whatever the caller's */

/* ---------------------------------------------------------------- nodes and messages */

static int line_of(const node_t *n) { return (int)n->start_mark.line + 1; }
static int col_of(const node_t *n) { return (int)n->start_mark.column + 1; }

int cv_error(cfg_walk *w, const node_t *n, const char *key, const char *fmt, ...)
{
    /* An override (--set, chute_config_set) has no line: its label names it instead. */
    if (w->no_lines) config_msg(w->cfg, "%s: %s: ", w->file, key);
    else config_msg(w->cfg, "%s:%d:%d: %s: ", w->file, line_of(n), col_of(n), key);
    va_list ap;
    va_start(ap, fmt);
    config_vmsg(w->cfg, fmt, ap);
    va_end(ap);
    config_msg(w->cfg, "\n");
    return -1;
}

int cv_no_memory(cfg_walk *w)
{
    config_msg(w->cfg, "chute: out of memory reading %s\n", w->file);
    return -1;
}

int cv_note(cfg_walk *w, const char *key, const node_t *n)
{
    /* An override's keys are blamed on it (its label) in later messages, as --threads is. */
    int rc = w->no_lines ? config_add_option_mark(w->cfg, key, w->file)
                         : config_add_mark(w->cfg, key, line_of(n), col_of(n));
    return rc == 0 ? 0 : cv_no_memory(w);
}

node_t *cv_child(cfg_walk *w, yaml_node_item_t item) { return yaml_document_get_node(w->doc, item); }

const char *cv_scalar(const node_t *n) { return (const char *)n->data.scalar.value; }

const char *cv_kind(const node_t *n)
{
    switch (n->type) {
    case YAML_SCALAR_NODE: return "a scalar";
    case YAML_SEQUENCE_NODE: return "a list";
    case YAML_MAPPING_NODE: return "a mapping";
    default: return "nothing";
    }
}

size_t cv_seq_len(const node_t *n) { return (size_t)(n->data.sequence.items.top - n->data.sequence.items.start); }

node_t *cv_item(cfg_walk *w, const node_t *n, size_t i) { return cv_child(w, n->data.sequence.items.start[i]); }

int cv_ieq(const char *a, const char *b)
{
    for (; *a && *b; a++, b++) {
        char x = *a, y = *b;
        if (x >= 'A' && x <= 'Z') x = (char)(x - 'A' + 'a');
        if (y >= 'A' && y <= 'Z') y = (char)(y - 'A' + 'a');
        if (x != y) return 0;
    }
    return *a == *b;
}

void cv_index_key(char *out, const char *key, size_t i) { snprintf(out, CV_KEY_MAX, "%.200s[%zu]", key, i); }

void cv_join_key(char *out, const char *prefix, const char *name)
{
    if (prefix[0]) snprintf(out, CV_KEY_MAX, "%.180s.%.60s", prefix, name);
    else snprintf(out, CV_KEY_MAX, "%.240s", name);
}

char *cv_resolve_path(cfg_walk *w, const char *p)
{
    /* An override (--set) is typed in the shell: its paths start in the current directory. */
    const char *dir = w->no_lines ? "." : w->cfg->dir;
    int as_is = p[0] == '/' || strcmp(dir, ".") == 0;
    size_t n = (as_is ? 0 : strlen(dir) + 1) + strlen(p) + 1;
    char *out = malloc(n);
    if (!out) return NULL;
    if (as_is) memcpy(out, p, n);
    else snprintf(out, n, "%s/%s", dir, p);
    return out;
}

/* ---------------------------------------------------------------- scalars */

static int is_null_scalar(const node_t *n)
{
    if (n->type != YAML_SCALAR_NODE || n->data.scalar.style != YAML_PLAIN_SCALAR_STYLE) return 0;
    const char *s = cv_scalar(n);
    return s[0] == '\0' || strcmp(s, "~") == 0 || strcmp(s, "null") == 0 || strcmp(s, "Null") == 0 ||
           strcmp(s, "NULL") == 0;
}

/* "nan", ".nan", "-.inf", "Infinity", ...: spelled as a non-finite value. */
static int spells_nonfinite(const char *s)
{
    if (*s == '+' || *s == '-') s++;
    if (*s == '.') s++;
    return cv_ieq(s, "nan") || cv_ieq(s, "inf") || cv_ieq(s, "infinity");
}

/* ---------------------------------------------------------------- tags */

const char *cv_tag(const cfg_walk *w, const node_t *n)
{
    const cv_tagset *t = w->tags;
    if (!t) return NULL;
    /* Sorted by position (the order the parser met them): binary search. */
    size_t lo = 0, hi = t->n;
    size_t at = n->start_mark.index;
    while (lo < hi) {
        size_t mid = lo + (hi - lo) / 2;
        if (t->v[mid].index < at) lo = mid + 1;
        else hi = mid;
    }
    for (; lo < t->n && t->v[lo].index == at; lo++)
        if (t->v[lo].type == (int)n->type) return t->v[lo].tag;
    return NULL;
}

int cv_untagged(cfg_walk *w, const node_t *n, const char *key)
{
    const char *tag = cv_tag(w, n);
    if (!tag) return 0;
    /* "tag:yaml.org,2002:str" is written !!str. */
    static const char core[] = "tag:yaml.org,2002:";
    int is_core = strncmp(tag, core, sizeof core - 1) == 0;
    return cv_error(w, n, key, "the YAML tag %s%.60s is not allowed: a key's type says how its value is read "
                               "(remove the tag)", is_core ? "!!" : "", is_core ? tag + sizeof core - 1 : tag);
}

/* ---------------------------------------------------------------- numbers */

int cv_decimal(const char *s, double *out)
{
    /* [+-]? (digits (. digits?)? | . digits) ([eE] [+-]? digits)? */
    const char *p = s;
    int nonzero = 0;
    size_t digits = 0;
    if (*p == '+' || *p == '-') p++;
    for (; *p >= '0' && *p <= '9'; p++, digits++) nonzero |= *p != '0';
    if (*p == '.')
        for (p++; *p >= '0' && *p <= '9'; p++, digits++) nonzero |= *p != '0';
    if (digits == 0) return CV_NUM_SYNTAX;
    if (*p == 'e' || *p == 'E') {
        p++;
        if (*p == '+' || *p == '-') p++;
        if (!(*p >= '0' && *p <= '9')) return CV_NUM_SYNTAX;
        while (*p >= '0' && *p <= '9') p++;
    }
    if (*p != '\0') return CV_NUM_SYNTAX;
    char *end;
    errno = 0;
    double v = chute_i_strtod(s, &end); /* the C locale's, whatever the caller's */
    if (*end != '\0') return CV_NUM_SYNTAX;
    if (!isfinite(v)) return CV_NUM_OVERFLOW;
    /* 1e-400 reads as 0 and 1e-310 as a subnormal that has lost digits: neither is what was written. */
    if ((v == 0 && nonzero) || (v != 0 && fabs(v) < DBL_MIN)) return CV_NUM_UNDERFLOW;
    *out = v;
    return 0;
}

/* Hexadecimal spellings ("0x10", "-0X1p3"): strtod reads them, YAML's core schema has no such float. */
static int looks_hex(const char *s)
{
    if (*s == '+' || *s == '-') s++;
    return s[0] == '0' && (s[1] == 'x' || s[1] == 'X');
}

/* A plain scalar holding a number; quoted strings, lists, mappings, null, tags are type errors. */
static int plain_text(cfg_walk *w, const node_t *n, const char *key, const char *what, const char **out)
{
    if (cv_untagged(w, n, key) != 0) return -1;
    if (n->type != YAML_SCALAR_NODE) return cv_error(w, n, key, "expected %s, got %s", what, cv_kind(n));
    if (is_null_scalar(n)) return cv_error(w, n, key, "expected %s, got no value", what);
    if (n->data.scalar.style != YAML_PLAIN_SCALAR_STYLE)
        return cv_error(w, n, key, "expected %s, got the quoted string \"%s\"", what, cv_scalar(n));
    *out = cv_scalar(n);
    return 0;
}

/* Is v within b? */
static int in_bounds(const cfg_bounds *b, double v)
{
    if ((b->flags & CFG_GT) && !(v > b->lo)) return 0;
    if ((b->flags & CFG_GE) && !(v >= b->lo)) return 0;
    if ((b->flags & CFG_LT) && !(v < b->hi)) return 0;
    if ((b->flags & CFG_LE) && !(v <= b->hi)) return 0;
    return 1;
}

/* "> 0", ">= 0", "in (0, 10]", ... for "must be %s". */
static void bounds_phrase(const cfg_bounds *b, char *buf, size_t size)
{
    int lower = (b->flags & (CFG_GT | CFG_GE)) != 0, upper = (b->flags & (CFG_LT | CFG_LE)) != 0;
    if (lower && upper)
        chute_i_snprintf(buf, size, "in %c%.15g, %.15g%c", (b->flags & CFG_GT) ? '(' : '[', b->lo, b->hi,
                         (b->flags & CFG_LT) ? ')' : ']');
    else if (lower) chute_i_snprintf(buf, size, "%s %.15g", (b->flags & CFG_GT) ? ">" : ">=", b->lo);
    else chute_i_snprintf(buf, size, "%s %.15g", (b->flags & CFG_LT) ? "<" : "<=", b->hi);
}

int cv_number(cfg_walk *w, const node_t *n, const char *key, const cfg_bounds *b, double *out)
{
    const char *s = NULL;
    if (plain_text(w, n, key, "a number", &s) != 0) return -1;
    if (spells_nonfinite(s)) return cv_error(w, n, key, "must be a finite number, got %s", s);
    double v = 0;
    switch (cv_decimal(s, &v)) {
    case 0: break;
    case CV_NUM_OVERFLOW: return cv_error(w, n, key, "must be a finite number, got %s (out of range)", s);
    case CV_NUM_UNDERFLOW:
        return cv_error(w, n, key, "%s is too small to be represented (the smallest normal double is %.17g; "
                                   "write 0 for zero)", s, DBL_MIN);
    default:
        if (looks_hex(s)) return cv_error(w, n, key, "expected a decimal number, got the hexadecimal '%s'", s);
        return cv_error(w, n, key, "expected a number, got '%s'", s);
    }
    if (b && b->flags && !in_bounds(b, v)) {
        char phrase[96];
        bounds_phrase(b, phrase, sizeof phrase);
        return cv_error(w, n, key, "must be %s, got %s", phrase, s);
    }
    *out = v;
    return 0;
}

/* Whole-number text: 0 ok, -1 not one, -2 too large for 64 bits. */
static int whole_text(const char *s, uint64_t *out)
{
    if (*s == '+') s++;
    if (*s < '0' || *s > '9') return -1;
    char *end;
    errno = 0;
    unsigned long long v = strtoull(s, &end, 10);
    if (*end != '\0') return -1;
    if (errno == ERANGE) return -2;
    *out = (uint64_t)v;
    return 0;
}

int cv_whole(cfg_walk *w, const node_t *n, const char *key, uint64_t lo, uint64_t hi, uint64_t *out)
{
    const char *s = NULL;
    if (plain_text(w, n, key, "a whole number", &s) != 0) return -1;
    uint64_t v = 0;
    int rc = whole_text(s, &v);
    if (rc == -1) {
        const char *p = s[0] == '+' ? s + 1 : s;
        if (*p < '0' || *p > '9')
            return cv_error(w, n, key, "expected a whole number >= %llu, got '%s'", (unsigned long long)lo, s);
        return cv_error(w, n, key, "expected a whole number, got '%s'", s);
    }
    if (rc == -2 || v < lo || v > hi)
        return cv_error(w, n, key, "must be between %llu and %llu, got %s", (unsigned long long)lo,
                        (unsigned long long)hi, s);
    *out = v;
    return 0;
}

int cv_bool(cfg_walk *w, const node_t *n, const char *key, int *out)
{
    const char *s = NULL;
    if (plain_text(w, n, key, "true or false", &s) != 0) return -1;
    if (cv_ieq(s, "true")) *out = 1;
    else if (cv_ieq(s, "false")) *out = 0;
    else return cv_error(w, n, key, "expected true or false, got '%s'", s);
    return 0;
}

int cv_string(cfg_walk *w, const node_t *n, const char *key, const char **out)
{
    if (cv_untagged(w, n, key) != 0) return -1;
    if (n->type != YAML_SCALAR_NODE) return cv_error(w, n, key, "expected a string, got %s", cv_kind(n));
    if (is_null_scalar(n) || cv_scalar(n)[0] == '\0') return cv_error(w, n, key, "expected a string, got no value");
    *out = cv_scalar(n);
    return 0;
}

int cv_enum(cfg_walk *w, const node_t *n, const char *key, const cfg_choice *choices, int *out)
{
    const char *s = NULL;
    if (cv_string(w, n, key, &s) != 0) return -1;
    for (const cfg_choice *c = choices; c->name; c++)
        if (cv_ieq(s, c->name)) {
            *out = c->value;
            return 0;
        }
    /* "expected 2d, 3d or none, got '4d'" */
    char list[256] = "";
    for (const cfg_choice *c = choices; c->name; c++) {
        const char *sep = c == choices ? "" : c[1].name ? ", " : " or ";
        size_t used = strlen(list);
        snprintf(list + used, sizeof list - used, "%s%s", sep, c->name);
    }
    return cv_error(w, n, key, "expected %s, got '%s'", list, s);
}

/* ---------------------------------------------------------------- lists */

int cv_expect_list(cfg_walk *w, const node_t *n, const char *key, const char *what)
{
    if (cv_untagged(w, n, key) != 0) return -1;
    if (n->type != YAML_SEQUENCE_NODE) return cv_error(w, n, key, "expected %s, got %s", what, cv_kind(n));
    return 0;
}

int cv_vec(cfg_walk *w, const node_t *n, const char *key, size_t len, double *out)
{
    char what[64];
    snprintf(what, sizeof what, "a list of %zu numbers", len);
    if (cv_expect_list(w, n, key, what) != 0) return -1;
    if (cv_seq_len(n) != len) return cv_error(w, n, key, "expected %s, got %zu", what, cv_seq_len(n));
    double v[16];
    for (size_t i = 0; i < len && i < 16; i++) {
        char k[CV_KEY_MAX];
        cv_index_key(k, key, i);
        if (cv_number(w, cv_item(w, n, i), k, NULL, &v[i]) != 0) return -1;
    }
    memcpy(out, v, len * sizeof *out);
    return 0;
}

int cv_inertia(cfg_walk *w, const node_t *n, const char *key, double out[9])
{
    static const char what[] = "a list of 3 (diagonal) or 9 (row-major) numbers";
    if (cv_expect_list(w, n, key, what) != 0) return -1;
    size_t len = cv_seq_len(n);
    if (len != 3 && len != 9) return cv_error(w, n, key, "expected %s, got %zu", what, len);
    double v[9];
    if (cv_vec(w, n, key, len, v) != 0) return -1;
    if (len == 3) {
        for (int i = 0; i < 9; i++) out[i] = 0.0;
        out[0] = v[0];
        out[4] = v[1];
        out[8] = v[2];
    } else {
        memcpy(out, v, sizeof v);
    }
    return 0;
}

int cv_rows(cfg_walk *w, const node_t *n, const char *key, size_t min_cols, size_t max_cols, const char *shape,
            cfg_table *t, size_t *ncols)
{
    char what[160];
    snprintf(what, sizeof what, "a list of rows %s", shape);
    if (cv_expect_list(w, n, key, what) != 0) return -1;
    size_t rows = cv_seq_len(n), width = 0;
    if (rows == 0) return cv_error(w, n, key, "expected %s, got an empty list", what);
    for (size_t i = 0; i < rows; i++) {
        const node_t *r = cv_item(w, n, i);
        char k[CV_KEY_MAX];
        cv_index_key(k, key, i);
        if (cv_expect_list(w, r, k, shape) != 0) return -1;
        size_t wd = cv_seq_len(r);
        if (wd < min_cols || wd > max_cols) return cv_error(w, r, k, "expected a row %s, got %zu numbers", shape, wd);
        if (i == 0) width = wd;
        else if (wd != width)
            return cv_error(w, r, k, "every row must have the same length: row 0 has %zu numbers, this one %zu",
                            width, wd);
    }
    cfg_table tmp;
    if (cfg_table_alloc(&tmp, rows, (int)width - 1) != 0) return cv_no_memory(w);
    for (size_t i = 0; i < rows; i++) {
        const node_t *r = cv_item(w, n, i);
        for (size_t j = 0; j < width; j++) {
            char k[CV_KEY_MAX];
            snprintf(k, sizeof k, "%.200s[%zu][%zu]", key, i, j);
            double *dst = j == 0 ? &tmp.x[i] : &tmp.col[j - 1][i];
            if (cv_number(w, cv_item(w, r, j), k, NULL, dst) != 0) {
                cfg_table_free(&tmp);
                return -1;
            }
        }
    }
    cfg_table_free(t);
    *t = tmp;
    if (ncols) *ncols = width;
    return 0;
}

int cv_points(cfg_walk *w, const node_t *n, const char *key, cfg_points *out)
{
    if (cv_expect_list(w, n, key, "a list of [x, y, z] points") != 0) return -1;
    size_t np = cv_seq_len(n);
    if (np == 0) return cv_error(w, n, key, "needs at least one point [x, y, z]");
    double (*pts)[3] = calloc(np, sizeof *pts);
    if (!pts) return cv_no_memory(w);
    for (size_t i = 0; i < np; i++) {
        char k[CV_KEY_MAX];
        cv_index_key(k, key, i);
        if (cv_vec(w, cv_item(w, n, i), k, 3, pts[i]) != 0) {
            free(pts);
            return -1;
        }
    }
    free(out->p);
    out->p = pts;
    out->n = np;
    return 0;
}

int cv_numbers(cfg_walk *w, const node_t *n, const char *key, const cfg_bounds *b, cfg_numbers *out)
{
    if (cv_expect_list(w, n, key, "a list of numbers") != 0) return -1;
    size_t len = cv_seq_len(n);
    if (len > CFG_MAX_NUMBERS) return cv_error(w, n, key, "at most %d numbers, got %zu", CFG_MAX_NUMBERS, len);
    cfg_numbers tmp = {len, {0}};
    for (size_t i = 0; i < len; i++) {
        char k[CV_KEY_MAX];
        cv_index_key(k, key, i);
        if (cv_number(w, cv_item(w, n, i), k, b, &tmp.v[i]) != 0) return -1;
    }
    *out = tmp;
    return 0;
}

/* ---------------------------------------------------------------- by type */

void cv_whole_range(const cfg_key *k, uint64_t *lo, uint64_t *hi)
{
    cfg_bounds b = schema_bounds(k);
    double l = 0, h = k->type == CFG_INT ? 2147483647.0 : 18446744073709551615.0;
    if (b.flags & CFG_GE) l = ceil(b.lo);
    if (b.flags & CFG_GT) l = floor(b.lo) + 1;
    if ((b.flags & CFG_LE) && b.hi < h) h = floor(b.hi);
    if ((b.flags & CFG_LT) && b.hi <= h) h = ceil(b.hi) - 1;
    if (k->type == CFG_SIZE && h > (double)SIZE_MAX) h = (double)SIZE_MAX;
    /* Integer rows are never negative: the bounds start at 0 or above. */
    *lo = l > 0 ? (uint64_t)l : 0;
    *hi = h >= 18446744073709551615.0 ? UINT64_MAX : (uint64_t)h;
}

int cv_convert(cfg_walk *w, const cfg_key *k, const node_t *n, const char *key, void *target)
{
    cfg_bounds b = schema_bounds(k);
    uint64_t lo, hi, u;
    switch (k->type) {
    case CFG_NUMBER: return cv_number(w, n, key, &b, target);
    case CFG_INT:
    case CFG_SIZE:
    case CFG_U64:
        cv_whole_range(k, &lo, &hi);
        if (cv_whole(w, n, key, lo, hi, &u) != 0) return -1;
        if (k->type == CFG_INT) *(int *)target = (int)u;
        else if (k->type == CFG_SIZE) *(size_t *)target = (size_t)u;
        else *(uint64_t *)target = u;
        return 0;
    case CFG_BOOL: return cv_bool(w, n, key, target);
    case CFG_STRING: {
        const char *s = NULL;
        if (cv_string(w, n, key, &s) != 0) return -1;
        size_t len = strlen(s) + 1;
        char *copy = malloc(len);
        if (!copy) return cv_no_memory(w);
        memcpy(copy, s, len);
        free(*(char **)target);
        *(char **)target = copy;
        return 0;
    }
    case CFG_ENUM: return cv_enum(w, n, key, k->choices, target);
    case CFG_VEC: return cv_vec(w, n, key, k->len, target);
    case CFG_INERTIA: return cv_inertia(w, n, key, target);
    case CFG_ROWS: return cv_rows(w, n, key, k->len, k->len_max, k->shape, target, NULL);
    case CFG_POINTS: return cv_points(w, n, key, target);
    case CFG_NUMBERS: return cv_numbers(w, n, key, &b, target);
    default:
        /* Tables are walked; paths, distributions and the mean wind have conversion functions. */
        return cv_error(w, n, key, "(internal) no conversion for this key");
    }
}

int cv_option_whole(const cfg_key *k, const char *text, uint64_t *out, char *what, size_t what_size)
{
    uint64_t lo, hi, v = 0;
    cv_whole_range(k, &lo, &hi);
    snprintf(what, what_size, "a whole number %llu .. %llu", (unsigned long long)lo, (unsigned long long)hi);
    if (whole_text(text, &v) != 0 || v < lo || v > hi) return -1;
    *out = v;
    return 0;
}
