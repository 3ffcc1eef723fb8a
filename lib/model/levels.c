/* Sounding levels to profile tables (levels.h). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "chute/weather.h"
#include "levels.h"
#include "numlocale.h"

chute_i_level *chute_i_levels_push(chute_i_levels *l)
{
    if (l->n == l->cap) {
        size_t cap = l->cap ? 2 * l->cap : 64;
        chute_i_level *v = realloc(l->v, cap * sizeof *v);
        if (!v) return NULL;
        l->v = v;
        l->cap = cap;
    }
    chute_i_level *x = &l->v[l->n++];
    x->z = x->east = x->north = x->t = x->p = x->e = x->w = NAN;
    x->line = 0;
    return x;
}

void chute_i_levels_free(chute_i_levels *l)
{
    free(l->v);
    memset(l, 0, sizeof *l);
}

/* Insertion sort: soundings are nearly sorted already, and it is stable. */
void chute_i_levels_sort(chute_i_levels *l)
{
    for (size_t i = 1; i < l->n; i++) {
        chute_i_level x = l->v[i];
        size_t j = i;
        while (j > 0 && l->v[j - 1].z > x.z) {
            l->v[j] = l->v[j - 1];
            j--;
        }
        l->v[j] = x;
    }
}

int chute_i_levels_install(chute_profile *p, const chute_i_levels *l, const char *path)
{
    size_t n = l->n;
    /* At least one element: buf + k * n below must not be NULL + 0, which is undefined
     * behaviour in C (found by tests/fuzz: a sounding with a header and no rows). */
    double *buf = malloc(9 * (n ? n : 1) * sizeof *buf);
    if (!buf) return chute_i_fail(&p->err, CHUTE_E_NOMEM, "%s: out of memory for %zu levels", path, n);
    double *wz = buf, *we = buf + n, *wn = buf + 2 * n, *tz = buf + 3 * n, *tt = buf + 4 * n, *tp = buf + 5 * n,
           *te = buf + 6 * n, *vz = buf + 7 * n, *vw = buf + 8 * n;
    size_t nw = 0, nt = 0, nv = 0;
    int rc = CHUTE_OK, wline = 0, tline = 0; /* the lines of the last wind and thermo levels taken */
    const int earth = p->plausibility == CHUTE_PLAUSIBILITY_EARTH;
    char why[CH_ERRMSG_SIZE];
    for (size_t i = 0; i < n && rc == CHUTE_OK; i++) {
        const chute_i_level *x = &l->v[i];
        if (!isfinite(x->z)) continue;
        if (isfinite(x->east) && isfinite(x->north)) {
            if (chute_weather_check_level(p->plausibility, x->z, NAN, NAN, NAN, x->east, x->north, why, sizeof why))
                rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d: %s", path, x->line, why);
            else if (nw > 0 && x->z < wz[nw - 1])
                rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d: height %.10g m is below the level before (%.10g m)",
                                  path, x->line, x->z, wz[nw - 1]);
            else if (earth && nw > 0 && x->z == wz[nw - 1])
                rc = chute_i_fail(&p->err, CHUTE_E_PARSE,
                                  "%s:%d: height %.10g m repeats that of line %d: two winds at one height", path, x->line,
                                  x->z, wline);
            else if (nw == 0 || x->z > wz[nw - 1]) {
                wline = x->line;
                wz[nw] = x->z;
                we[nw] = x->east;
                wn[nw] = x->north;
                nw++;
            }
        }
        if (rc == CHUTE_OK && isfinite(x->w) && earth && fabs(x->w) > 100.0)
            rc = chute_i_fail(&p->err, CHUTE_E_PARSE,
                              "%s:%d: vertical wind %g m/s is beyond the plausible 100 m/s (the strongest convective "
                              "updrafts reach about 50 m/s; profile.plausibility: off to allow it)",
                              path, x->line, x->w);
        if (rc == CHUTE_OK && isfinite(x->w) && (nv == 0 || x->z > vz[nv - 1])) {
            vz[nv] = x->z;
            vw[nv] = x->w;
            nv++;
        }
        if (rc == CHUTE_OK && isfinite(x->t) && isfinite(x->p)) {
            if (isfinite(x->e) && !(x->e < x->p))
                rc = chute_i_fail(&p->err, CHUTE_E_PARSE,
                                  "%s:%d: the humidity gives a vapour pressure of %g Pa, not below the pressure %g Pa", path,
                                  x->line, x->e, x->p);
            else if (chute_weather_check_level(p->plausibility, x->z, x->t, x->p, isfinite(x->e) ? x->e : 0.0, NAN, NAN,
                                               why, sizeof why))
                rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d: %s", path, x->line, why);
            else if (nt > 0 && x->z < tz[nt - 1])
                rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s:%d: height %.10g m is below the level before (%.10g m)",
                                  path, x->line, x->z, tz[nt - 1]);
            else if (earth && nt > 0 && x->z == tz[nt - 1])
                rc = chute_i_fail(&p->err, CHUTE_E_PARSE,
                                  "%s:%d: height %.10g m repeats that of line %d: two temperatures and pressures at one "
                                  "height", path, x->line, x->z, tline);
            else if (earth && nt > 0 && !(x->p < tp[nt - 1]))
                rc = chute_i_fail(&p->err, CHUTE_E_PARSE,
                                  "%s:%d: pressure %.6g Pa at %.6g m is not below the %.6g Pa of line %d (at %.6g m): "
                                  "pressure must fall with height",
                                  path, x->line, x->p, x->z, tp[nt - 1], tline, tz[nt - 1]);
            else if (nt == 0 || x->z > tz[nt - 1]) {
                tline = x->line;
                tz[nt] = x->z;
                tt[nt] = x->t;
                tp[nt] = x->p;
                te[nt] = isfinite(x->e) ? x->e : 0.0;
                nt++;
            }
        }
    }
    if (rc == CHUTE_OK && nw == 0 && nt == 0)
        rc = chute_i_fail(&p->err, CHUTE_E_PARSE, "%s: no level has a height with a wind or a temperature and pressure",
                          path);
    /* Build both aside, then swap: a failure leaves the profile as it was. */
    chute_profile tmp = *p;
    tmp.wind.n = tmp.thermo.n = tmp.vert.n = 0;
    tmp.wind.x = tmp.wind.y = tmp.thermo.x = tmp.thermo.y = tmp.vert.x = tmp.vert.y = NULL;
    char what[320];
    snprintf(what, sizeof what, "%s", path);
    if (rc == CHUTE_OK && nw) rc = chute_i_profile_set_wind_si(&tmp, nw, wz, we, wn, what);
    if (rc == CHUTE_OK && nt) rc = chute_i_profile_set_thermo_si(&tmp, nt, tz, tt, tp, te, what);
    if (rc == CHUTE_OK && nv) rc = chute_i_profile_set_vertical_si(&tmp, nv, vz, vw, what);
    if (rc != CHUTE_OK) {
        if (tmp.err.msg[0]) memcpy(p->err.msg, tmp.err.msg, sizeof p->err.msg);
        if (rc == CHUTE_E_INVALID_ARG) rc = CHUTE_E_PARSE; /* a value of the file */
        chute_i_table_free(&tmp.wind);
        chute_i_table_free(&tmp.thermo);
        chute_i_table_free(&tmp.vert);
    } else {
        chute_i_table_free(&p->wind);
        chute_i_table_free(&p->thermo);
        chute_i_table_free(&p->vert);
        p->wind = tmp.wind;
        p->thermo = tmp.thermo;
        p->vert = tmp.vert;
    }
    free(buf);
    return rc;
}

int chute_i_read_line(FILE *f, char *buf, size_t size)
{
    size_t n = 0;
    int ch, bad = 0;
    while ((ch = fgetc(f)) != EOF && ch != '\n') {
        if (ch == '\0') bad = 1;
        if (n + 2 < size) buf[n++] = (char)ch;
        else bad = 1;
    }
    if (ch == EOF && n == 0 && !bad) return 0;
    if (n > 0 && buf[n - 1] == '\r') n--;
    buf[n] = '\0';
    return bad ? -1 : 1;
}

int chute_i_parse_field(const char *s, size_t len, double *v)
{
    char tmp[64];
    size_t a = 0, b = len;
    while (a < b && (s[a] == ' ' || s[a] == '\t')) a++;
    while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t')) b--;
    if (a == b) return 0;
    if (b - a >= sizeof tmp) return -1;
    memcpy(tmp, s + a, b - a);
    tmp[b - a] = '\0';
    /* Plain decimal numbers only: strtod would also take "nan", "inf" and hex floats. */
    for (size_t i = 0; tmp[i]; i++)
        if (!strchr("0123456789+-.eE", tmp[i])) return -1;
    char *end = NULL;
    double x = chute_i_strtod(tmp, &end); /* the C locale's, whatever the caller's (numlocale.h) */
    if (!end || *end != '\0' || end == tmp || !isfinite(x)) return -1;
    *v = x;
    return 1;
}
