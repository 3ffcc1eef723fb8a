/*
 * Measured or forecast profiles (include/chute/weather.h): the handle, units and
 * conventions of the values given, levels in SI, and the wind they make.
 *
 * Stored in SI: geometric altitude above mean sea level, m/s toward east and north, K, Pa,
 * and the vapour pressure e (Pa) that humidity gives (docs/model.md, "Weather inputs"):
 *   dewpoint Td:          e = e_s(Td)
 *   relative humidity RH: e = RH / 100 * e_s(T)
 * with e_s of Bolton (1980), units.c.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "chute/weather.h"
#include "model.h"
#include "profile.h"

int chute_profile_create(chute_profile **out, char *errbuf, size_t errbuf_size)
{
    if (!out)
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG, "chute_profile_create: out must not be NULL");
    *out = NULL;
    chute_profile *p = calloc(1, sizeof *p);
    if (!p) return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory creating a profile");
    for (int q = 0; q < CHUTE_I_Q_COUNT; q++) p->units[q] = CHUTE_I_U_UNSET;
    *out = p;
    return CHUTE_OK;
}

int chute_profile_clone(const chute_profile *src, chute_profile **out, char *errbuf, size_t errbuf_size)
{
    if (out) *out = NULL;
    if (!src || !out)
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG, "chute_profile_clone: %s must not be NULL",
                                   !src ? "src" : "out");
    chute_profile *p = malloc(sizeof *p);
    if (!p) return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory copying a profile");
    *p = *src;
    p->wind.x = p->wind.y = p->thermo.x = p->thermo.y = p->vert.x = p->vert.y = NULL;
    p->wind.n = p->thermo.n = p->vert.n = 0;
    if (chute_i_table_copy(&p->wind, &src->wind) != CHUTE_OK ||
        chute_i_table_copy(&p->thermo, &src->thermo) != CHUTE_OK ||
        (src->vert.n && chute_i_table_copy(&p->vert, &src->vert) != CHUTE_OK)) {
        chute_profile_destroy(p);
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory copying a profile");
    }
    *out = p;
    return CHUTE_OK;
}

void chute_profile_destroy(chute_profile *p)
{
    if (!p) return;
    chute_i_table_free(&p->wind);
    chute_i_table_free(&p->thermo);
    chute_i_table_free(&p->vert);
    free(p);
}

const char *chute_profile_last_error(const chute_profile *p) { return p ? p->err.msg : "profile is NULL"; }

#define PROFILE_CHECK(p) do { if (!(p)) return CHUTE_E_INVALID_ARG; chute_i_clear(&(p)->err); } while (0)

static const char *const all_quantities = "height, height_reference, speed, direction, temperature, pressure, dewpoint";

int chute_profile_set_unit(chute_profile *p, const char *quantity, const char *unit)
{
    PROFILE_CHECK(p);
    if (!quantity || !unit)
        return chute_i_fail(&p->err, CHUTE_E_INVALID_ARG, "profile unit: %s must not be NULL", !quantity ? "quantity" : "unit");
    int q = chute_i_quantity_find(quantity);
    if (q < 0)
        return chute_i_fail(&p->err, CHUTE_E_INVALID_ARG, "profile unit: unknown quantity \"%.40s\" (known: %s)", quantity,
                            all_quantities);
    int u = chute_i_unit_find(q, unit);
    if (u < 0)
        return chute_i_fail(&p->err, CHUTE_E_INVALID_ARG, "profile %s: unknown unit \"%.40s\" (known: %s)", quantity, unit,
                            chute_i_unit_list(q));
    p->units[q] = u;
    return CHUTE_OK;
}

int chute_profile_get_unit(const chute_profile *p, const char *quantity, char *buf, size_t size)
{
    if (!p || !quantity || !buf || size == 0) return CHUTE_E_INVALID_ARG;
    int q = chute_i_quantity_find(quantity);
    if (q < 0) return CHUTE_E_INVALID_ARG;
    const char *name = p->units[q] == CHUTE_I_U_UNSET ? "" : chute_i_unit_name(q, p->units[q]);
    if (strlen(name) + 1 > size) return CHUTE_E_BUFFER;
    memcpy(buf, name, strlen(name) + 1);
    return CHUTE_OK;
}

int chute_profile_set_ground_altitude(chute_profile *p, double altitude_m)
{
    PROFILE_CHECK(p);
    CH_TRY(chute_i_check_finite(&p->err, "profile ground altitude_m", altitude_m));
    p->ground_m = altitude_m;
    p->ground_from_data = 0;
    return CHUTE_OK;
}

int chute_profile_get_ground_altitude(const chute_profile *p, double *altitude_m, int *from_data)
{
    if (!p || !altitude_m) return CHUTE_E_INVALID_ARG;
    *altitude_m = p->ground_m;
    if (from_data) *from_data = p->ground_from_data;
    return CHUTE_OK;
}

/* The unit of quantity q, which the call needs: a message naming what to declare if unset. */
static int need_unit(chute_profile *p, int q, const char *what)
{
    if (p->units[q] != CHUTE_I_U_UNSET) return CHUTE_OK;
    return chute_i_fail(&p->err, CHUTE_E_INVALID_ARG,
                        "profile %s: the %s unit is not declared (chute_profile_set_unit(profile, \"%s\", ...): %s)", what,
                        chute_i_quantity_name(q), chute_i_quantity_name(q), chute_i_unit_list(q));
}

/* Altitudes MSL of the given heights, into z (n entries). */
static int heights_to_msl(chute_profile *p, size_t n, const double *h, double *z, const char *what)
{
    CH_TRY(need_unit(p, CHUTE_I_Q_HEIGHT, what));
    CH_TRY(need_unit(p, CHUTE_I_Q_REFERENCE, what));
    if (!h) return chute_i_fail(&p->err, CHUTE_E_INVALID_ARG, "profile %s: height must not be NULL", what);
    double base = p->units[CHUTE_I_Q_REFERENCE] == CHUTE_I_AGL ? p->ground_m : 0.0;
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(h[i]))
            return chute_i_fail(&p->err, CHUTE_E_INVALID_ARG, "profile %s: height[%zu] must be finite, got %g", what, i, h[i]);
        z[i] = chute_i_to_si(CHUTE_I_Q_HEIGHT, p->units[CHUTE_I_Q_HEIGHT], h[i]) + base;
    }
    return CHUTE_OK;
}

static int check_levels(chute_i_error *err, size_t n, const double *z, const char *what)
{
    if (n < 1) return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s: at least one level is needed, got 0", what);
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(z[i]))
            return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s: altitude of level %zu must be finite, got %g", what, i, z[i]);
        if (i > 0 && !(z[i] > z[i - 1]))
            return chute_i_fail(err, CHUTE_E_INVALID_ARG,
                                "%s: altitudes must strictly increase, level %zu is at %.10g m, not above level %zu at %.10g m",
                                what, i, z[i], i - 1, z[i - 1]);
    }
    return CHUTE_OK;
}

static int check_column(chute_i_error *err, const char *what, const char *col, size_t n, const double *v, double lo,
                        int strict)
{
    for (size_t i = 0; i < n; i++) {
        if (!isfinite(v[i]) || (strict ? !(v[i] > lo) : !(v[i] >= lo)))
            return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s: %s of level %zu must be finite and %s %g, got %g", what, col, i,
                                strict ? ">" : ">=", lo, v[i]);
    }
    return CHUTE_OK;
}

int chute_i_profile_set_wind_si(chute_profile *p, size_t n, const double *z, const double *east, const double *north,
                                const char *what)
{
    CH_TRY(check_levels(&p->err, n, z, what));
    CH_TRY(check_column(&p->err, what, "east wind", n, east, -HUGE_VAL, 1));
    CH_TRY(check_column(&p->err, what, "north wind", n, north, -HUGE_VAL, 1));
    for (size_t i = 0; i < n; i++) {
        char why[CH_ERRMSG_SIZE];
        if (chute_weather_check_level(p->plausibility, z[i], NAN, NAN, NAN, east[i], north[i], why, sizeof why) != CHUTE_OK)
            return chute_i_fail(&p->err, CHUTE_E_INVALID_ARG, "%s: level %zu (at %.6g m): %s", what, i, z[i], why);
    }
    const double *cols[2] = {east, north};
    chute_i_table t = {0, 0, NULL, NULL};
    if (chute_i_table_set(&t, n, 2, z, cols) != CHUTE_OK)
        return chute_i_fail(&p->err, CHUTE_E_NOMEM, "out of memory for %zu wind levels", n);
    chute_i_table_free(&p->wind);
    p->wind = t;
    return CHUTE_OK;
}

int chute_i_profile_set_vertical_si(chute_profile *p, size_t n, const double *z, const double *w, const char *what)
{
    CH_TRY(check_levels(&p->err, n, z, what));
    CH_TRY(check_column(&p->err, what, "vertical wind", n, w, -HUGE_VAL, 1));
    const double *cols[1] = {w};
    chute_i_table t = {0, 0, NULL, NULL};
    if (chute_i_table_set(&t, n, 1, z, cols) != CHUTE_OK)
        return chute_i_fail(&p->err, CHUTE_E_NOMEM, "out of memory for %zu vertical wind levels", n);
    chute_i_table_free(&p->vert);
    p->vert = t;
    return CHUTE_OK;
}

int chute_i_profile_set_thermo_si(chute_profile *p, size_t n, const double *z, const double *t, const double *pr,
                                  const double *e, const char *what)
{
    CH_TRY(check_levels(&p->err, n, z, what));
    CH_TRY(check_column(&p->err, what, "temperature_K", n, t, 0.0, 1));
    CH_TRY(check_column(&p->err, what, "pressure_Pa", n, pr, 0.0, 1));
    CH_TRY(check_column(&p->err, what, "vapour pressure_Pa", n, e, 0.0, 0));
    for (size_t i = 0; i < n; i++)
        if (!(e[i] < pr[i]))
            return chute_i_fail(&p->err, CHUTE_E_INVALID_ARG,
                                "%s: vapour pressure %g Pa of level %zu is not below its pressure %g Pa", what, e[i], i, pr[i]);
    for (size_t i = 0; i < n; i++) {
        char why[CH_ERRMSG_SIZE];
        if (chute_weather_check_level(p->plausibility, z[i], t[i], pr[i], e[i], NAN, NAN, why, sizeof why) != CHUTE_OK)
            return chute_i_fail(&p->err, CHUTE_E_INVALID_ARG, "%s: level %zu (at %.6g m): %s", what, i, z[i], why);
        if (p->plausibility == CHUTE_PLAUSIBILITY_EARTH && i > 0 && !(pr[i] < pr[i - 1]))
            return chute_i_fail(&p->err, CHUTE_E_INVALID_ARG,
                                "%s: level %zu (at %.6g m): pressure %.6g Pa is not below the %.6g Pa of level %zu under "
                                "it: pressure must fall with height",
                                what, i, z[i], pr[i], pr[i - 1], i - 1);
    }
    const double *cols[PROF_NTHERMO] = {t, pr, e};
    chute_i_table tab = {0, 0, NULL, NULL};
    if (chute_i_table_set(&tab, n, PROF_NTHERMO, z, cols) != CHUTE_OK)
        return chute_i_fail(&p->err, CHUTE_E_NOMEM, "out of memory for %zu levels", n);
    chute_i_table_free(&p->thermo);
    p->thermo = tab;
    return CHUTE_OK;
}

/* n doubles, or a message; *a NULL on failure. */
static double *scratch(chute_profile *p, size_t n, size_t k)
{
    double *a = n && k <= SIZE_MAX / n / sizeof(double) ? malloc(n * k * sizeof(double)) : NULL;
    if (!a) chute_i_fail(&p->err, CHUTE_E_NOMEM, "out of memory for %zu profile levels", n);
    return a;
}

static int set_wind(chute_profile *p, size_t n, const double *h, const double *a, const double *b, int polar)
{
    const char *what = polar ? "wind (direction, speed)" : "wind (u, v)";
    if (n < 1) return chute_i_fail(&p->err, CHUTE_E_INVALID_ARG, "profile %s: at least one level is needed, got 0", what);
    if (!a || !b)
        return chute_i_fail(&p->err, CHUTE_E_INVALID_ARG, "profile %s: %s must not be NULL", what,
                            !a ? (polar ? "direction_deg" : "east") : (polar ? "speed" : "north"));
    CH_TRY(need_unit(p, CHUTE_I_Q_SPEED, what));
    if (polar) CH_TRY(need_unit(p, CHUTE_I_Q_DIRECTION, what));
    double *buf = scratch(p, n, 3);
    if (!buf) return CHUTE_E_NOMEM;
    double *z = buf, *e = buf + n, *no = buf + 2 * n;
    int rc = heights_to_msl(p, n, h, z, what);
    int su = p->units[CHUTE_I_Q_SPEED];
    for (size_t i = 0; rc == CHUTE_OK && i < n; i++) {
        if (!isfinite(a[i]) || !isfinite(b[i])) {
            rc = chute_i_fail(&p->err, CHUTE_E_INVALID_ARG, "profile %s: level %zu: %s must be finite, got %g", what, i,
                              !isfinite(a[i]) ? (polar ? "direction_deg" : "east") : (polar ? "speed" : "north"),
                              !isfinite(a[i]) ? a[i] : b[i]);
        } else if (polar && b[i] < 0.0) {
            rc = chute_i_fail(&p->err, CHUTE_E_INVALID_ARG, "profile %s: level %zu: speed must be >= 0, got %g", what, i, b[i]);
        } else if (polar) {
            chute_i_wind_components(p->units[CHUTE_I_Q_DIRECTION], a[i], chute_i_to_si(CHUTE_I_Q_SPEED, su, b[i]), &e[i],
                                    &no[i]);
        } else {
            e[i] = chute_i_to_si(CHUTE_I_Q_SPEED, su, a[i]);
            no[i] = chute_i_to_si(CHUTE_I_Q_SPEED, su, b[i]);
        }
    }
    char label[64];
    snprintf(label, sizeof label, "profile %s", what);
    if (rc == CHUTE_OK) rc = chute_i_profile_set_wind_si(p, n, z, e, no, label);
    free(buf);
    return rc;
}

int chute_profile_set_wind_polar(chute_profile *p, size_t n, const double *height, const double *direction_deg,
                                 const double *speed)
{
    PROFILE_CHECK(p);
    return set_wind(p, n, height, direction_deg, speed, 1);
}

int chute_profile_set_wind_components(chute_profile *p, size_t n, const double *height, const double *east,
                                      const double *north)
{
    PROFILE_CHECK(p);
    return set_wind(p, n, height, east, north, 0);
}

int chute_profile_set_thermo(chute_profile *p, size_t n, const double *height, const double *temperature,
                             const double *pressure, const double *dewpoint, const double *rh)
{
    PROFILE_CHECK(p);
    const char *what = "thermo";
    if (n < 1) return chute_i_fail(&p->err, CHUTE_E_INVALID_ARG, "profile thermo: at least one level is needed, got 0");
    if (!temperature) return chute_i_fail(&p->err, CHUTE_E_INVALID_ARG, "profile thermo: temperature must not be NULL");
    if (dewpoint && rh)
        return chute_i_fail(&p->err, CHUTE_E_INVALID_ARG,
                            "profile thermo: give the dewpoint or the relative humidity, not both");
    CH_TRY(need_unit(p, CHUTE_I_Q_TEMPERATURE, what));
    if (pressure) CH_TRY(need_unit(p, CHUTE_I_Q_PRESSURE, what));
    if (dewpoint) CH_TRY(need_unit(p, CHUTE_I_Q_DEWPOINT, what));
    double *buf = scratch(p, n, 4);
    if (!buf) return CHUTE_E_NOMEM;
    double *z = buf, *t = buf + n, *pr = buf + 2 * n, *e = buf + 3 * n;
    int rc = heights_to_msl(p, n, height, z, what);
    for (size_t i = 0; rc == CHUTE_OK && i < n; i++) {
        t[i] = chute_i_to_si(CHUTE_I_Q_TEMPERATURE, p->units[CHUTE_I_Q_TEMPERATURE], temperature[i]);
        if (pressure) pr[i] = chute_i_to_si(CHUTE_I_Q_PRESSURE, p->units[CHUTE_I_Q_PRESSURE], pressure[i]);
        else chute_i_us76(z[i], NULL, &pr[i], NULL);
        e[i] = 0.0;
        if (!(t[i] > 0.0) || !isfinite(t[i])) {
            rc = chute_i_fail(&p->err, CHUTE_E_INVALID_ARG, "profile thermo: level %zu: temperature %g is not above 0 K", i,
                              temperature[i]);
        } else if (dewpoint) {
            double td = chute_i_to_si(CHUTE_I_Q_DEWPOINT, p->units[CHUTE_I_Q_DEWPOINT], dewpoint[i]);
            /* Readings are rounded (0.1 C): a dewpoint a little above the temperature is saturation. */
            if (!isfinite(td) || !(td > 0.0) || td > t[i] + 0.5)
                rc = chute_i_fail(&p->err, CHUTE_E_INVALID_ARG,
                                  "profile thermo: level %zu: dewpoint %g must be finite and not above the temperature %g",
                                  i, dewpoint[i], temperature[i]);
            else e[i] = chute_i_saturation_vapour_pressure(td < t[i] ? td : t[i]);
        } else if (rh) {
            if (!isfinite(rh[i]) || rh[i] < 0.0 || rh[i] > 100.0)
                rc = chute_i_fail(&p->err, CHUTE_E_INVALID_ARG,
                                  "profile thermo: level %zu: relative humidity must be in [0, 100] %%, got %g", i, rh[i]);
            else e[i] = rh[i] / 100.0 * chute_i_saturation_vapour_pressure(t[i]);
        }
    }
    if (rc == CHUTE_OK) rc = chute_i_profile_set_thermo_si(p, n, z, t, pr, e, "profile thermo");
    free(buf);
    return rc;
}

int chute_profile_get_wind(const chute_profile *p, size_t capacity, double *altitude_m, double *east_m_s,
                           double *north_m_s, size_t *n)
{
    if (!p || !n) return CHUTE_E_INVALID_ARG;
    if (p->wind.n == 0) {
        *n = 0;
        return CHUTE_OK;
    }
    double *cols[2] = {east_m_s, north_m_s};
    return chute_i_table_get(&p->wind, capacity, altitude_m, cols, n);
}

int chute_profile_set_vertical_wind(chute_profile *p, size_t n, const double *height, const double *up)
{
    PROFILE_CHECK(p);
    const char *what = "profile vertical wind";
    if (n == 0) { /* none: the vertical wind is 0 again */
        chute_i_table_free(&p->vert);
        return CHUTE_OK;
    }
    if (!up) return chute_i_fail(&p->err, CHUTE_E_INVALID_ARG, "%s: up must not be NULL", what);
    CH_TRY(need_unit(p, CHUTE_I_Q_SPEED, what));
    double *buf = scratch(p, n, 2);
    if (!buf) return CHUTE_E_NOMEM;
    double *z = buf, *w = buf + n;
    int rc = heights_to_msl(p, n, height, z, what);
    for (size_t i = 0; rc == CHUTE_OK && i < n; i++) {
        if (!isfinite(up[i]))
            rc = chute_i_fail(&p->err, CHUTE_E_INVALID_ARG, "%s: level %zu: up must be finite, got %g", what, i, up[i]);
        else
            w[i] = chute_i_to_si(CHUTE_I_Q_SPEED, p->units[CHUTE_I_Q_SPEED], up[i]);
    }
    if (rc == CHUTE_OK) rc = chute_i_profile_set_vertical_si(p, n, z, w, what);
    free(buf);
    return rc;
}

int chute_profile_get_vertical_wind(const chute_profile *p, size_t capacity, double *altitude_m, double *up_m_s,
                                    size_t *n)
{
    if (!p || !n) return CHUTE_E_INVALID_ARG;
    if (p->vert.n == 0) {
        *n = 0;
        return CHUTE_OK;
    }
    double *cols[1] = {up_m_s};
    return chute_i_table_get(&p->vert, capacity, altitude_m, cols, n);
}

int chute_profile_get_thermo(const chute_profile *p, size_t capacity, double *altitude_m, double *temperature_K,
                             double *pressure_Pa, double *vapour_pressure_Pa, double *density_kg_m3, size_t *n)
{
    if (!p || !n) return CHUTE_E_INVALID_ARG;
    if (p->thermo.n == 0) {
        *n = 0;
        return CHUTE_OK;
    }
    double *cols[PROF_NTHERMO] = {temperature_K, pressure_Pa, vapour_pressure_Pa};
    CH_TRY(chute_i_table_get(&p->thermo, capacity, altitude_m, cols, n));
    if (density_kg_m3) {
        if (capacity < *n) return CHUTE_E_BUFFER;
        const size_t m = p->thermo.n;
        for (size_t i = 0; i < m; i++)
            density_kg_m3[i] = chute_i_moist_density(p->thermo.y[PROF_P * m + i], p->thermo.y[PROF_T * m + i],
                                                     p->thermo.y[PROF_E * m + i]);
    }
    return CHUTE_OK;
}

int chute_wind_set_mean_profile(chute_wind *w, const chute_profile *p)
{
    if (!w) return CHUTE_E_INVALID_ARG;
    chute_i_clear(&w->err);
    if (!p) return chute_i_fail(&w->err, CHUTE_E_INVALID_ARG, "wind mean profile must not be NULL");
    if (p->wind.n == 0)
        return chute_i_fail(&w->err, CHUTE_E_STATE, "wind mean profile: the profile has no wind levels");
    const size_t n = p->wind.n;
    if (p->vert.n == 0) return chute_wind_set_mean_table(w, n, p->wind.x, p->wind.y, p->wind.y + n, NULL);
    /* With a vertical wind: one table on the union of both sets of levels, each column
     * linear between its own levels and held beyond them, as each alone would be. */
    const size_t m = p->vert.n;
    double *buf = n + m <= SIZE_MAX / 4 / sizeof(double) ? malloc(4 * (n + m) * sizeof *buf) : NULL;
    if (!buf) return chute_i_fail(&w->err, CHUTE_E_NOMEM, "wind mean profile: out of memory for %zu levels", n + m);
    double *z = buf, *e = buf + (n + m), *no = buf + 2 * (n + m), *up = buf + 3 * (n + m);
    size_t i = 0, j = 0, k = 0;
    while (i < n || j < m) {
        double zi = i < n ? p->wind.x[i] : HUGE_VAL, zj = j < m ? p->vert.x[j] : HUGE_VAL;
        z[k] = zi < zj ? zi : zj;
        if (zi <= zj) i++;
        if (zj <= zi) j++;
        e[k] = chute_i_table_eval_hold(&p->wind, 0, z[k]);
        no[k] = chute_i_table_eval_hold(&p->wind, 1, z[k]);
        up[k] = chute_i_table_eval_hold(&p->vert, 0, z[k]);
        k++;
    }
    int rc = chute_wind_set_mean_table(w, k, z, e, no, up);
    free(buf);
    return rc;
}
