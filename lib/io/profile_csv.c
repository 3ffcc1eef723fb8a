/*
 * CSV profiles with declared units (include/chute/weather.h, chute_profile_read_csv).
 *
 * The header names every column and its unit: "height_ft_msl,direction_from_deg,speed_kt".
 * A name is a quantity, then its unit, then for heights the reference:
 *   altitude_m                                  geometric altitude above mean sea level, m
 *   height[_m|_ft][_msl|_agl]
 *   direction[_from|_to]_deg | direction_deg    with speed[_m_s|_kt|_km_h|_mph]
 *   u|east[_<speed unit>], v|north[_<speed unit>]
 *   temperature[_K|_C|_F], pressure[_Pa|_hPa|_inHg], dewpoint[_K|_C|_F], rh_pct
 *   w|up[_<speed unit>]                         the vertical wind, up positive (optional)
 * A part left out comes from chute_profile_set_unit; if that was not declared either, the
 * reader stops and says what to write. Nothing is guessed.
 */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include "chute/weather.h"
#include "levels.h"

#define CSV_MAX_COLS 16
#define CSV_LINE 1024

enum { C_HEIGHT, C_DIR, C_SPEED, C_U, C_V, C_T, C_P, C_TD, C_RH, C_W, C_NKINDS };
static const char *const kind_names[C_NKINDS] = {"height", "direction", "speed", "u", "v", "temperature", "pressure",
                                                 "dewpoint", "rh", "w"};

typedef struct csv_col {
    int kind;
    int unit;       /* of the quantity of the kind */
    int reference;  /* heights: msl / agl */
} csv_col;

static const char *const known_columns =
    "altitude_m, height_<m|ft>[_msl|_agl], direction_<from|to>_deg, speed_<m_s|kt|km_h|mph>, u_<unit>, v_<unit>, "
    "temperature_<K|C|F>, pressure_<Pa|hPa|inHg>, dewpoint_<K|C|F>, rh_pct, w_<unit>";

static int quantity_of(int kind)
{
    switch (kind) {
    case C_HEIGHT: return CHUTE_I_Q_HEIGHT;
    case C_DIR: return CHUTE_I_Q_DIRECTION;
    case C_SPEED:
    case C_U:
    case C_V:
    case C_W: return CHUTE_I_Q_SPEED;
    case C_T: return CHUTE_I_Q_TEMPERATURE;
    case C_P: return CHUTE_I_Q_PRESSURE;
    case C_TD: return CHUTE_I_Q_DEWPOINT;
    default: return -1;
    }
}

/* Removes a suffix "_x" from s if present; returns 1 if it was there. */
static int strip_suffix(char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    if (n > m && strcmp(s + n - m, suffix) == 0 && s[n - m - 1] == '_') {
        s[n - m - 1] = '\0';
        return 1;
    }
    return 0;
}

/* Parses one header name into c; a message naming the column on failure. */
static int parse_column(chute_profile *p, const char *path, size_t colno, const char *name, csv_col *c)
{
    char s[64];
    if (strlen(name) >= sizeof s)
        return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:1:%zu: column name \"%.40s...\" is too long", path, colno, name);
    strcpy(s, name);
    c->unit = c->reference = CHUTE_I_U_UNSET;
    if (strcmp(s, "altitude_m") == 0) {
        c->kind = C_HEIGHT;
        c->unit = CHUTE_I_M;
        c->reference = CHUTE_I_MSL;
        return CHUTE_OK;
    }
    if (strcmp(s, "rh_pct") == 0 || strcmp(s, "rh") == 0) {
        c->kind = C_RH;
        return CHUTE_OK;
    }
    /* Aliases of the components. */
    const char *quantity = s;
    char rest[64] = "";
    char *us = strchr(s, '_');
    if (us) {
        *us = '\0';
        snprintf(rest, sizeof rest, "%s", us + 1);
    }
    if (strcmp(quantity, "east") == 0) quantity = "u";
    if (strcmp(quantity, "north") == 0) quantity = "v";
    if (strcmp(quantity, "up") == 0) quantity = "w";
    c->kind = -1;
    for (int k = 0; k < C_NKINDS; k++)
        if (strcmp(kind_names[k], quantity) == 0 && k != C_RH) c->kind = k;
    if (c->kind < 0)
        return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:1:%zu: unknown column \"%s\" (known: %s)", path, colno, name,
                            known_columns);
    if (c->kind == C_HEIGHT) {
        if (strip_suffix(rest, "msl") || strcmp(rest, "msl") == 0) c->reference = CHUTE_I_MSL;
        else if (strip_suffix(rest, "agl") || strcmp(rest, "agl") == 0) c->reference = CHUTE_I_AGL;
        if (strcmp(rest, "msl") == 0 || strcmp(rest, "agl") == 0) rest[0] = '\0';
    }
    if (c->kind == C_DIR) {
        /* direction_from_deg, direction_to_deg, direction_deg */
        if (!strip_suffix(rest, "deg") && strcmp(rest, "deg") != 0)
            return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:1:%zu: column \"%s\": a direction is in degrees: "
                                "direction_from_deg or direction_to_deg", path, colno, name);
        if (strcmp(rest, "deg") == 0) rest[0] = '\0';
    }
    int q = quantity_of(c->kind);
    if (rest[0]) {
        /* A header cannot hold "/": speeds are written m_s, km_h. */
        char unit[64];
        snprintf(unit, sizeof unit, "%s", rest);
        if (strcmp(unit, "m_s") == 0) strcpy(unit, "m/s");
        if (strcmp(unit, "km_h") == 0) strcpy(unit, "km/h");
        c->unit = chute_i_unit_find(q, unit);
        if (c->unit < 0)
            return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:1:%zu: column \"%s\": unknown %s \"%s\" (known: %s)", path,
                                colno, name, c->kind == C_DIR ? "direction convention" : "unit", rest,
                                chute_i_unit_list(q));
    } else {
        c->unit = p->units[q];
        if (c->unit == CHUTE_I_U_UNSET)
            return chute_i_fail(&p->err, CHUTE_E_PARSE,
                                "%s:1:%zu: column \"%s\" names no %s and none is declared: write it in the header "
                                "(e.g. %s) or declare %s (%s)",
                                path, colno, name, c->kind == C_DIR ? "convention" : "unit",
                                c->kind == C_HEIGHT ? "height_ft_msl" : c->kind == C_DIR ? "direction_from_deg"
                                : c->kind == C_T ? "temperature_C" : c->kind == C_P ? "pressure_hPa"
                                : c->kind == C_TD ? "dewpoint_C" : "speed_kt",
                                chute_i_quantity_name(q), chute_i_unit_list(q));
    }
    if (c->kind == C_HEIGHT && c->reference == CHUTE_I_U_UNSET) {
        c->reference = p->units[CHUTE_I_Q_REFERENCE];
        if (c->reference == CHUTE_I_U_UNSET)
            return chute_i_fail(&p->err, CHUTE_E_PARSE,
                                "%s:1:%zu: column \"%s\": say what heights are measured from: %s_msl or %s_agl "
                                "(or declare height_reference)", path, colno, name, name, name);
    }
    return CHUTE_OK;
}

/* Splits line at commas into at most max fields (start offsets and lengths). */
static int split(const char *s, size_t *start, size_t *len, int max)
{
    int n = 0;
    size_t i = 0;
    for (;;) {
        if (n == max) return -1;
        start[n] = i;
        while (s[i] && s[i] != ',') i++;
        len[n] = i - start[n];
        n++;
        if (!s[i]) return n;
        i++;
    }
}

static void trim(const char *s, size_t *start, size_t *len)
{
    while (*len && (s[*start] == ' ' || s[*start] == '\t')) (*start)++, (*len)--;
    while (*len && (s[*start + *len - 1] == ' ' || s[*start + *len - 1] == '\t')) (*len)--;
}

/* The header: columns, and which kinds are there. */
static int read_header(chute_profile *p, const char *path, const char *line, csv_col *cols, int *ncols, int at[C_NKINDS])
{
    size_t st[CSV_MAX_COLS], ln[CSV_MAX_COLS];
    int n = split(line, st, ln, CSV_MAX_COLS);
    if (n < 0) return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:1: more than %d columns", path, CSV_MAX_COLS);
    for (int k = 0; k < C_NKINDS; k++) at[k] = -1;
    for (int i = 0; i < n; i++) {
        trim(line, &st[i], &ln[i]);
        char name[96];
        snprintf(name, sizeof name, "%.*s", (int)(ln[i] < 90 ? ln[i] : 90), line + st[i]);
        CH_TRY(parse_column(p, path, st[i] + 1, name, &cols[i]));
        if (at[cols[i].kind] >= 0)
            return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:1:%zu: a second %s column \"%s\"", path, st[i] + 1,
                                kind_names[cols[i].kind], name);
        at[cols[i].kind] = i;
    }
    *ncols = n;
    if (at[C_HEIGHT] < 0) return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:1: no height column (known: %s)", path, known_columns);
    int polar = at[C_DIR] >= 0 || at[C_SPEED] >= 0, comp = at[C_U] >= 0 || at[C_V] >= 0;
    if (polar && comp)
        return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:1: give the wind as direction and speed, or as u and v, not both", path);
    if ((polar && (at[C_DIR] < 0 || at[C_SPEED] < 0)) || (comp && (at[C_U] < 0 || at[C_V] < 0)))
        return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:1: a wind needs %s", path,
                            polar ? "both a direction and a speed column" : "both u and v columns");
    if (at[C_TD] >= 0 && at[C_RH] >= 0)
        return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:1: give dewpoint or rh_pct, not both", path);
    if ((at[C_TD] >= 0 || at[C_RH] >= 0 || at[C_P] >= 0) && at[C_T] < 0)
        return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:1: pressure and humidity need a temperature column", path);
    if (!polar && !comp && at[C_T] < 0)
        return chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:1: neither a wind nor a temperature column", path);
    return CHUTE_OK;
}

int chute_profile_read_csv(chute_profile *p, const char *path)
{
    if (!p) return CHUTE_E_INVALID_ARG;
    chute_i_clear(&p->err);
    if (!path) return chute_i_fail(&p->err, CHUTE_E_INVALID_ARG, "profile CSV path must not be NULL");
    /* A regular file only: a FIFO would block fopen for ever, /dev/zero never ends. */
    FILE *f;
    CH_TRY(chute_i_open_regular(&p->err, path, "profile", &f));
    char line[CSV_LINE];
    csv_col cols[CSV_MAX_COLS];
    int ncols = 0, at[C_NKINDS], rc = CHUTE_OK, line_no = 0, header = 0, r;
    chute_i_levels lv = {0, 0, NULL};
    while (rc == CHUTE_OK && (r = chute_i_read_line(f, line, sizeof line)) != 0) {
        line_no++;
        if (r < 0) {
            rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d: line longer than %d characters or with a NUL byte", path,
                              line_no, CSV_LINE - 2);
            break;
        }
        const char *s = line + strspn(line, " \t");
        if (*s == '#' || *s == '\0') continue;
        if (!header) {
            header = 1;
            rc = read_header(p, path, line, cols, &ncols, at);
            /* Messages of the header say line 1; correct it when comments came first. */
            if (rc != CHUTE_OK && line_no != 1) {
                char fixed[CH_ERRMSG_SIZE];
                size_t pl = strlen(path);
                if (strncmp(p->err.msg, path, pl) == 0 && strncmp(p->err.msg + pl, ":1", 2) == 0) {
                    snprintf(fixed, sizeof fixed, "%s:%d%s", path, line_no, p->err.msg + pl + 2);
                    memcpy(p->err.msg, fixed, sizeof fixed);
                }
            }
            continue;
        }
        size_t st[CSV_MAX_COLS], ln[CSV_MAX_COLS];
        int n = split(line, st, ln, CSV_MAX_COLS);
        if (n != ncols) {
            rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d: %d fields for the %d columns of the header", path, line_no,
                              n < 0 ? CSV_MAX_COLS + 1 : n, ncols);
            break;
        }
        double v[CSV_MAX_COLS];
        int have[CSV_MAX_COLS];
        for (int i = 0; i < n && rc == CHUTE_OK; i++) {
            int q = chute_i_parse_field(line + st[i], ln[i], &v[i]);
            if (q < 0) {
                trim(line, &st[i], &ln[i]);
                rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d:%zu: %s: expected a finite number or an empty field, got \"%.*s\"",
                                  path, line_no, st[i] + 1, kind_names[cols[i].kind], (int)(ln[i] > 30 ? 30 : ln[i]),
                                  line + st[i]);
            }
            have[i] = q == 1;
        }
        if (rc != CHUTE_OK) break;
        if (lv.n == CHUTE_I_TABLE_MAX_ROWS) {
            rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d: more than %d rows", path, line_no, CHUTE_I_TABLE_MAX_ROWS);
            break;
        }
        chute_i_level *x = chute_i_levels_push(&lv);
        if (!x) {
            rc = chute_i_fail(&p->err, CHUTE_E_NOMEM, "%s: out of memory", path);
            break;
        }
        x->line = line_no;
        const csv_col *hc = &cols[at[C_HEIGHT]];
        if (!have[at[C_HEIGHT]]) {
            rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d:%zu: the height is missing", path, line_no, st[at[C_HEIGHT]] + 1);
            break;
        }
        x->z = chute_i_to_si(CHUTE_I_Q_HEIGHT, hc->unit, v[at[C_HEIGHT]]) + (hc->reference == CHUTE_I_AGL ? p->ground_m : 0.0);
        if (lv.n > 1 && !(x->z > lv.v[lv.n - 2].z)) {
            rc = chute_i_fail(&p->err, CHUTE_E_PARSE,
                              "%s:%d:%zu: heights must strictly increase: %.10g m is not above the row before (%.10g m)",
                              path, line_no, st[at[C_HEIGHT]] + 1, x->z, lv.v[lv.n - 2].z);
            break;
        }
        int a = at[C_DIR] >= 0 ? at[C_DIR] : at[C_U], b = at[C_SPEED] >= 0 ? at[C_SPEED] : at[C_V];
        if (a >= 0 && have[a] && have[b]) {
            int su = cols[b].unit;
            if (at[C_DIR] >= 0) {
                if (v[b] < 0.0) {
                    rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d:%zu: speed must be >= 0, got %g", path, line_no,
                                      st[b] + 1, v[b]);
                    break;
                }
                chute_i_wind_components(cols[a].unit, v[a], chute_i_to_si(CHUTE_I_Q_SPEED, su, v[b]), &x->east, &x->north);
            } else {
                x->east = chute_i_to_si(CHUTE_I_Q_SPEED, cols[a].unit, v[a]);
                x->north = chute_i_to_si(CHUTE_I_Q_SPEED, su, v[b]);
            }
        }
        int iw = at[C_W];
        if (iw >= 0 && have[iw]) x->w = chute_i_to_si(CHUTE_I_Q_SPEED, cols[iw].unit, v[iw]);
        int it = at[C_T];
        if (it >= 0 && have[it]) {
            x->t = chute_i_to_si(CHUTE_I_Q_TEMPERATURE, cols[it].unit, v[it]);
            if (!(x->t > 0.0)) {
                rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d:%zu: temperature %g is below absolute zero", path, line_no,
                                  st[it] + 1, v[it]);
                break;
            }
            int ip = at[C_P];
            if (ip < 0) chute_i_us76(x->z, NULL, &x->p, NULL); /* stated: the standard's pressure there */
            else if (have[ip]) {
                x->p = chute_i_to_si(CHUTE_I_Q_PRESSURE, cols[ip].unit, v[ip]);
                if (!(x->p > 0.0)) {
                    rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d:%zu: pressure must be > 0, got %g", path, line_no,
                                      st[ip] + 1, v[ip]);
                    break;
                }
            }
            int id = at[C_TD], ir = at[C_RH];
            if (id >= 0 && have[id]) {
                double td = chute_i_to_si(CHUTE_I_Q_DEWPOINT, cols[id].unit, v[id]);
                if (!(td > 0.0) || td > x->t + 0.5) {
                    rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d:%zu: dewpoint %g is not at or below the temperature %g",
                                      path, line_no, st[id] + 1, v[id], v[it]);
                    break;
                }
                x->e = chute_i_saturation_vapour_pressure(td < x->t ? td : x->t);
            } else if (ir >= 0 && have[ir]) {
                if (v[ir] < 0.0 || v[ir] > 100.0) {
                    rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d:%zu: rh_pct must be in [0, 100], got %g", path, line_no,
                                      st[ir] + 1, v[ir]);
                    break;
                }
                x->e = v[ir] / 100.0 * chute_i_saturation_vapour_pressure(x->t);
            }
        }
    }
    if (rc == CHUTE_OK && ferror(f)) rc = chute_i_fail(&p->err, CHUTE_E_IO, "%s: read error", path);
    fclose(f);
    if (rc == CHUTE_OK && !header) rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s: empty file: no header line", path);
    if (rc == CHUTE_OK) rc = chute_i_levels_install(p, &lv, path);
    chute_i_levels_free(&lv);
    return rc;
}
