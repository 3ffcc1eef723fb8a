/*
 * Atmosphere models: U.S. Standard Atmosphere 1976 (default), a constant atmosphere and a
 * user table of altitude vs density (and optionally pressure and temperature).
 *
 * Reference: NOAA/NASA/USAF, "U.S. Standard Atmosphere, 1976", NOAA-S/T 76-1562
 * (NASA-TM-X-74335), U.S. Government Printing Office, Washington, D.C., 1976. Equation and
 * table numbers below are that document's. Only the lower part (geometric 0..86 km, plus the
 * -5 km extension the document's tables start at) is modelled: above 86 km the standard is no
 * longer a homogeneous hydrostatic gas and a parachute never descends from there.
 *
 * No function here keeps or initialises global mutable state: the layer table is static const,
 * so any number of handles may be used from any number of threads (one handle per thread).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "internal.h"
#include "table.h"
#include "atmosphere_day.h"
#include "atmosphere_density.h"
#include "profile.h"
#include "chute/weather.h"

/* Table columns of the user-table model (chute_i_table stores them column-major). */
enum { COL_DENSITY = 0, COL_PRESSURE = 1, COL_TEMPERATURE = 2, NCOLS = 3 };

struct chute_atmosphere {
    chute_i_error err;
    int model;                  /* chute_atmosphere_model */
    /* CHUTE_ATMOSPHERE_CONSTANT */
    double const_density, const_temperature, const_pressure;
    /* CHUTE_ATMOSPHERE_TABLE: altitude rows and the three columns; a column the user left
     * NULL is filled with zeros and flagged here, and US1976 is evaluated in its place. */
    chute_i_table table;
    int table_has_pressure, table_has_temperature;
    /* CHUTE_ATMOSPHERE_US1976 of a hot or cold day: the standard's pressure at the altitude,
     * its temperature plus t_offset, the density of the ideal gas at those (0: the standard). */
    double t_offset;
    /* CHUTE_ATMOSPHERE_PROFILE: the levels of a sounding or forecast (atmosphere_day.c). */
    chute_i_atm_day day;
};

/* ------------------------------------------------------------------------------------------ */
/* U.S. Standard Atmosphere 1976, 86 km and below                                              */
/* ------------------------------------------------------------------------------------------ */

/* Defining constants (Table 2 and Sec. 1.2 of the standard). R* is the standard's own value,
 * 8.31432 J/(mol K), not the CODATA one: the tables are computed with it. */
#define US76_R0 6356766.0       /* effective Earth radius for eq. 18, m */
#define US76_G0 9.80665         /* g0' of the geopotential metre, m^2/(s^2 m') */
#define US76_RSTAR 8.31432      /* universal gas constant, J/(mol K) */
#define US76_M0 0.0289644       /* sea-level mean molar mass of air, kg/mol */
#define US76_GAMMA 1.4          /* ratio of specific heats, eq. 50 */
#define US76_ZMIN (-5000.0)     /* geometric range of the lower-atmosphere tables, m */
#define US76_ZMAX 86000.0

/* One layer of Table 4: base geopotential height H_b (m'), molecular-scale temperature
 * gradient L_M,b (K/m'), and the base values T_M,b (K) and P_b (Pa).
 *
 * The base pressures are the chain of eqs. 33a/33b evaluated from P0 = 101325 Pa through the
 * layers below, in double precision (printed with %.17g from exactly the formulas of
 * us76_eval below). They agree with every digit of the P_b the standard prints (22632.06,
 * 5474.889, 868.0187, 110.9063, 66.93887, 3.956420 Pa). Writing them as literals keeps the
 * table const and computed once, before compilation; the test suite checks that pressure is
 * continuous across every layer boundary, which would fail if one literal were off. */
typedef struct us76_layer {
    double h_base, lapse, t_base, p_base;
} us76_layer;

static const us76_layer US76_LAYERS[7] = {
    {0.0, -0.0065, 288.15, 101325.0},
    {11000.0, 0.0, 216.65, 22632.063973462919},
    {20000.0, 0.001, 216.65, 5474.8886696777763},
    {32000.0, 0.0028, 228.65, 868.01868475522826},
    {47000.0, 0.0, 270.65, 110.90630555496598},
    {51000.0, -0.0028, 270.65, 66.938873118687326},
    {71000.0, -0.002, 214.65, 3.9564204280407305},
};

/* Speed of sound of the standard's air (gamma, R*, M0 of eq. 50) at temperature t, also
 * used by the constant and table models: they change the state, not the gas. */
static double sound_speed(double t) { return sqrt(US76_GAMMA * US76_RSTAR * t / US76_M0); }

/*
 * US1976 at geometric altitude z in [US76_ZMIN, US76_ZMAX] (the caller checks the range).
 *
 * Temperature between 80 and 86 km: there the standard's kinetic temperature is
 * T = T_M * M/M0 (eq. 22, with M/M0 from Table 8 falling from 1 at 80 km to 0.999579 at
 * 86 km), i.e. up to 0.042 % below the molecular-scale temperature T_M. We return T_M as the
 * temperature over the whole range, on purpose:
 *   - Table I of the standard prints T_M-based temperatures below 86 km (188.893 K at 85 km,
 *     which is T_M; the kinetic value would be 188.835 K), so the returned values match the
 *     published tables;
 *   - density (eq. 42, rho = P M0 / (R* T_M)) and speed of sound (eq. 50, uses T_M) are
 *     defined through T_M, so they are exact either way, and the temperature a caller gets
 *     stays consistent with the returned density and pressure through the gas law with M0;
 *   - 0.04 % of temperature above 80 km is irrelevant to a parachute descent.
 */
static void us76_eval(double z, double *rho, double *p, double *t, double *a)
{
    /* Eq. 18: geopotential height, Gamma = 1 m'/m. */
    const double h = US76_R0 * z / (US76_R0 + z);
    /* Last layer whose base is at or below h. Layer 0 also serves -5..0 km (the standard
     * extends eq. 33a down to -5 km'), layer 6 serves the 5 cm above H7 = 84852 m' that
     * z = 86 km maps to (eq. 18 gives 84852.05 m'). */
    int b = 0;
    while (b < 6 && h >= US76_LAYERS[b + 1].h_base) b++;
    const us76_layer *ly = &US76_LAYERS[b];
    const double dh = h - ly->h_base;
    const double tm = ly->t_base + ly->lapse * dh; /* eq. 23 */
    double pressure;
    if (ly->lapse == 0.0) /* eq. 33b, isothermal layer */
        pressure = ly->p_base * exp(-US76_G0 * US76_M0 * dh / (US76_RSTAR * ly->t_base));
    else                  /* eq. 33a, constant-gradient layer */
        pressure = ly->p_base * pow(ly->t_base / tm, US76_G0 * US76_M0 / (US76_RSTAR * ly->lapse));
    if (rho) *rho = pressure * US76_M0 / (US76_RSTAR * tm); /* eq. 42 */
    if (p) *p = pressure;
    if (t) *t = tm;
    if (a) *a = sound_speed(tm); /* eq. 50 */
}

/* Density alone with the arithmetic of chute_atmosphere_at (the same value to the bit),
 * without its other outputs and dispatch: the 6-DOF equations of motion's. */
int chute_i_atmosphere_density_exact(const chute_atmosphere *atm, double z, double *rho)
{
    if (atm->model != CHUTE_ATMOSPHERE_US1976 || atm->t_offset != 0.0)
        return chute_atmosphere_at(atm, z, rho, NULL, NULL, NULL);
    if (!(z >= US76_ZMIN && z <= US76_ZMAX)) return CHUTE_E_INVALID_ARG; /* NaN too */
    us76_eval(z, rho, NULL, NULL, NULL);
    return CHUTE_OK;
}

/* The 1976 density at geopotential height h by exp/log of the layer law; *layer and *tm get
 * the layer index and the molecular temperature (shared by the plain and the anchored density). */
static double us76_density_exp(double h, int *layer, double *tm_out)
{
    int b = 0;
    while (b < 6 && h >= US76_LAYERS[b + 1].h_base) b++;
    const us76_layer *ly = &US76_LAYERS[b];
    const double dh = h - ly->h_base;
    const double tm = ly->t_base + ly->lapse * dh;
    double pressure;
    if (ly->lapse == 0.0)
        pressure = ly->p_base * exp(-US76_G0 * US76_M0 * dh / (US76_RSTAR * ly->t_base));
    else
        pressure = ly->p_base * exp(US76_G0 * US76_M0 / (US76_RSTAR * ly->lapse) * log(ly->t_base / tm));
    *layer = b;
    *tm_out = tm;
    return pressure * US76_M0 / (US76_RSTAR * tm);
}

/*
 * Density alone, for the 3-DOF model's hot path (pointmass.c): US1976 without a temperature
 * offset as us76_eval but with eq. 33a as exp(e log(T_b / T_M)) instead of pow (the same
 * value to a few ulp, at a third of the cost); every other case as chute_atmosphere_at.
 * The 6-DOF model keeps chute_atmosphere_at: its landings are pinned to the bit.
 */
int chute_i_atmosphere_density(const chute_atmosphere *atm, double z, double *rho)
{
    if (atm->model != CHUTE_ATMOSPHERE_US1976 || atm->t_offset != 0.0)
        return chute_atmosphere_at(atm, z, rho, NULL, NULL, NULL);
    if (!(z >= US76_ZMIN && z <= US76_ZMAX)) return CHUTE_E_INVALID_ARG;
    const double h = US76_R0 * z / (US76_R0 + z);
    int b;
    double tm;
    *rho = us76_density_exp(h, &b, &tm);
    return CHUTE_OK;
}

int chute_i_atmosphere_density_near(const chute_atmosphere *atm, double z, chute_i_rho_anchor *a, double *rho)
{
    if (atm->model != CHUTE_ATMOSPHERE_US1976 || atm->t_offset != 0.0)
        return chute_atmosphere_at(atm, z, rho, NULL, NULL, NULL);
    if (!(z >= US76_ZMIN && z <= US76_ZMAX)) return CHUTE_E_INVALID_ARG;
    const double h = US76_R0 * z / (US76_R0 + z);
    /* A new anchor: the full evaluation at h0, h itself for a first one; a point that left
     * its anchor's reach sets the next one ahead of it, 0.99 of the reach on (in its layer),
     * so that it lasts the whole reach, not half of it. */
    int b = 0;
    while (b < 6 && h >= US76_LAYERS[b + 1].h_base) b++;
    const us76_layer *ly = &US76_LAYERS[b];
    /* layer 0 also serves the 5 km below its base (us76_eval) */
    double base = b > 0 ? ly->h_base : -HUGE_VAL, top = b < 6 ? US76_LAYERS[b + 1].h_base : HUGE_VAL;
    double h0 = h;
    if (a->zlo < a->zhi && (z < a->zlo || z >= a->zhi)) {
        h0 = z < a->zlo ? h - 0.99 * CH_RHO_REACH : h + 0.99 * CH_RHO_REACH;
        if (h0 < base) h0 = base;
        if (h0 >= top || US76_R0 * h0 / (US76_R0 - h0) < US76_ZMIN) h0 = h;
    }
    int b0;
    double tm, rho0 = us76_density_exp(h0, &b0, &tm);
    double lo = h0 - CH_RHO_REACH > base ? h0 - CH_RHO_REACH : base;
    double hi = h0 + CH_RHO_REACH < top ? h0 + CH_RHO_REACH : top;
    /* Eq. 18 inverted, z = R0 h / (R0 - h); an ulp past a layer's edge changes nothing. */
    const double z0 = h0 == h ? z : US76_R0 * h0 / (US76_R0 - h0);
    a->zlo = US76_R0 * lo / (US76_R0 - lo);
    a->zhi = US76_R0 * hi / (US76_R0 - hi);
    if (a->zlo < US76_ZMIN) a->zlo = US76_ZMIN;
    if (a->zhi > US76_ZMAX) a->zhi = US76_ZMAX;
    a->z0 = z0;
    /* Eq. 18 about z0: dh = A d / (1 + e d), e = 1 / (R0 + z0), A = (R0 e)^2; the layer's u per
     * unit dh (L / T_anchor, or -c isothermal) and its series' coefficients k. */
    double k[6], s;
    k[0] = 1.0;
    if (ly->lapse != 0.0) {
        const double n = -(1.0 + US76_G0 * US76_M0 / (US76_RSTAR * ly->lapse));
        s = ly->lapse / tm;
        k[1] = n;
        for (int i = 2; i < 6; i++) k[i] = k[i - 1] * (n - (i - 1)) / i;
    } else {
        s = -US76_G0 * US76_M0 / (US76_RSTAR * ly->t_base);
        for (int i = 1; i < 6; i++) k[i] = k[i - 1] / i;
    }
    const double e = 1.0 / (US76_R0 + z0), A = US76_R0 * e * US76_R0 * e;
    double u[6] = {0.0, s * A, 0, 0, 0, 0}, P[6] = {k[5], 0, 0, 0, 0, 0};
    for (int j = 2; j < 6; j++) u[j] = -e * u[j - 1];
    for (int i = 4; i >= 0; i--) { /* Horner: P = P u + k_i, truncated to degree 5 */
        double r[6] = {k[i], 0, 0, 0, 0, 0};
        for (int m = 0; m < 6; m++)
            for (int j = 1; m + j < 6; j++) r[m + j] += P[m] * u[j];
        memcpy(P, r, sizeof r);
    }
    for (int j = 0; j < 6; j++) a->c[j] = rho0 * P[j];
    a->c[0] = rho0;
    const double d = z - z0, *c = a->c;
    *rho = c[0] + d * (c[1] + d * (c[2] + d * (c[3] + d * (c[4] + d * c[5]))));
    return CHUTE_OK;
}

/* ------------------------------------------------------------------------------------------ */
/* Handle                                                                                      */
/* ------------------------------------------------------------------------------------------ */

int chute_atmosphere_create(chute_atmosphere **out, char *errbuf, size_t errbuf_size)
{
    if (!out)
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG,
                                   "chute_atmosphere_create: out must not be NULL");
    *out = NULL;
    chute_atmosphere *atm = calloc(1, sizeof *atm);
    if (!atm) return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory creating an atmosphere");
    /* calloc gives an empty table (n = 0, NULL arrays) and an empty message. */
    atm->model = CHUTE_ATMOSPHERE_US1976;
    *out = atm;
    return CHUTE_OK;
}

int chute_atmosphere_clone(const chute_atmosphere *src, chute_atmosphere **out, char *errbuf, size_t errbuf_size)
{
    if (out) *out = NULL;
    if (!src || !out)
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG, "chute_atmosphere_clone: %s must not be NULL",
                                   !src ? "src" : "out");
    *out = NULL;
    chute_atmosphere *dst = malloc(sizeof *dst);
    if (!dst) return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory copying an atmosphere");
    *dst = *src;
    /* The struct copy shares the table arrays: give the clone its own. */
    if (chute_i_table_copy(&dst->table, &src->table) != CHUTE_OK) {
        free(dst);
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory copying an atmosphere");
    }
    if (chute_i_atm_day_copy(&dst->day, &src->day) != CHUTE_OK) {
        chute_i_table_free(&dst->table);
        free(dst);
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory copying an atmosphere");
    }
    *out = dst;
    return CHUTE_OK;
}

void chute_atmosphere_destroy(chute_atmosphere *atm)
{
    if (!atm) return;
    chute_i_table_free(&atm->table);
    chute_i_atm_day_free(&atm->day);
    free(atm);
}

const char *chute_atmosphere_last_error(const chute_atmosphere *atm)
{
    return atm ? atm->err.msg : "atmosphere is NULL";
}

int chute_atmosphere_get_model(const chute_atmosphere *atm, int *model)
{
    if (!atm || !model) return CHUTE_E_INVALID_ARG;
    *model = atm->model;
    return CHUTE_OK;
}

int chute_atmosphere_get_altitude_range(const chute_atmosphere *atm, double *min_m, double *max_m)
{
    if (!atm) return CHUTE_E_INVALID_ARG;
    int us = atm->model == CHUTE_ATMOSPHERE_US1976;
    if (min_m) *min_m = us ? US76_ZMIN : -HUGE_VAL;
    if (max_m) *max_m = us || atm->model == CHUTE_ATMOSPHERE_PROFILE ? US76_ZMAX : HUGE_VAL;
    return CHUTE_OK;
}

int chute_atmosphere_get_constant(const chute_atmosphere *atm, double *density_kg_m3, double *temperature_K,
                                  double *pressure_Pa)
{
    if (!atm) return CHUTE_E_INVALID_ARG;
    if (atm->model != CHUTE_ATMOSPHERE_CONSTANT) return CHUTE_E_STATE;
    if (density_kg_m3) *density_kg_m3 = atm->const_density;
    if (temperature_K) *temperature_K = atm->const_temperature;
    if (pressure_Pa) *pressure_Pa = atm->const_pressure;
    return CHUTE_OK;
}

int chute_atmosphere_get_table(const chute_atmosphere *atm, size_t capacity, double *altitude_m,
                               double *density_kg_m3, double *pressure_Pa, double *temperature_K, size_t *n)
{
    if (!atm || !n) return CHUTE_E_INVALID_ARG;
    if (atm->model != CHUTE_ATMOSPHERE_TABLE) return CHUTE_E_STATE;
    double *cols[NCOLS];
    cols[COL_DENSITY] = density_kg_m3;
    cols[COL_PRESSURE] = pressure_Pa;
    cols[COL_TEMPERATURE] = temperature_K;
    CH_TRY(chute_i_table_get(&atm->table, capacity, altitude_m, cols, n));
    /* A column the caller of set_table left out was never data: NaN says so. */
    for (size_t i = 0; i < *n; i++) {
        if (pressure_Pa && !atm->table_has_pressure) pressure_Pa[i] = NAN;
        if (temperature_K && !atm->table_has_temperature) temperature_K[i] = NAN;
    }
    return CHUTE_OK;
}

int chute_atmosphere_set_us1976(chute_atmosphere *atm)
{
    if (!atm) return CHUTE_E_INVALID_ARG;
    chute_i_clear(&atm->err);
    /* The table of a previous table model is dropped: it would only hold memory. */
    chute_i_table_free(&atm->table);
    chute_i_atm_day_free(&atm->day);
    atm->t_offset = 0.0;
    atm->model = CHUTE_ATMOSPHERE_US1976;
    return CHUTE_OK;
}

int chute_atmosphere_set_constant(chute_atmosphere *atm, double density_kg_m3, double temperature_K,
                                  double pressure_Pa)
{
    if (!atm) return CHUTE_E_INVALID_ARG;
    chute_i_clear(&atm->err);
    /* All checks come before any change, so a failed call leaves the old model in place. */
    CH_TRY(chute_i_check_range(&atm->err, "density_kg_m3", density_kg_m3, 0.0, CH_DENSITY_MAX_KG_M3, "kg/m^3"));
    CH_TRY(chute_i_check_range(&atm->err, "temperature_K", temperature_K, CH_TEMPERATURE_MIN_K, CH_TEMPERATURE_MAX_K,
                               "K"));
    CH_TRY(chute_i_check_range(&atm->err, "pressure_Pa", pressure_Pa, 0.0, CH_PRESSURE_MAX_PA, "Pa"));
    chute_i_table_free(&atm->table);
    chute_i_atm_day_free(&atm->day);
    atm->const_density = density_kg_m3;
    atm->const_temperature = temperature_K;
    atm->const_pressure = pressure_Pa;
    atm->model = CHUTE_ATMOSPHERE_CONSTANT;
    return CHUTE_OK;
}

int chute_atmosphere_set_table(chute_atmosphere *atm, size_t n, const double *altitude_m,
                               const double *density_kg_m3, const double *pressure_Pa,
                               const double *temperature_K)
{
    if (!atm) return CHUTE_E_INVALID_ARG;
    chute_i_clear(&atm->err);
    /* n >= 2, non-NULL, finite and strictly increasing altitudes. */
    /* The range first: 1e200 + 1 == 1e200 would otherwise read as "not increasing". */
    CH_TRY(chute_i_check_array_range(&atm->err, "altitude_m", n, altitude_m, CH_ALTITUDE_MIN_M, CH_ALTITUDE_MAX_M, "m"));
    CH_TRY(chute_i_check_table_x(&atm->err, "altitude_m", n, altitude_m, 2));
    if (!density_kg_m3)
        return chute_i_fail(&atm->err, CHUTE_E_INVALID_ARG, "density_kg_m3 must not be NULL");
    /* Each element is named "column[i]", so the message points at the bad row. */
    CH_TRY(chute_i_check_array_range(&atm->err, "density_kg_m3", n, density_kg_m3, 0.0, CH_DENSITY_MAX_KG_M3,
                                     "kg/m^3"));
    if (pressure_Pa)
        CH_TRY(chute_i_check_array_range(&atm->err, "pressure_Pa", n, pressure_Pa, 0.0, CH_PRESSURE_MAX_PA, "Pa"));
    if (temperature_K)
        CH_TRY(chute_i_check_array_range(&atm->err, "temperature_K", n, temperature_K, CH_TEMPERATURE_MIN_K,
                                         CH_TEMPERATURE_MAX_K, "K"));

    /* Build the new table aside and swap it in only once it exists, so that running out of
     * memory also leaves the previous configuration intact. */
    const double *cols[NCOLS];
    cols[COL_DENSITY] = density_kg_m3;
    cols[COL_PRESSURE] = pressure_Pa;       /* NULL columns become zeros, flagged below */
    cols[COL_TEMPERATURE] = temperature_K;
    chute_i_table fresh = {0, 0, NULL, NULL};
    if (chute_i_table_set(&fresh, n, NCOLS, altitude_m, cols) != CHUTE_OK)
        return chute_i_fail(&atm->err, CHUTE_E_NOMEM, "out of memory for a %zu-row atmosphere table", n);
    chute_i_table_free(&atm->table);
    chute_i_atm_day_free(&atm->day);
    atm->table = fresh;
    atm->table_has_pressure = pressure_Pa != NULL;
    atm->table_has_temperature = temperature_K != NULL;
    atm->model = CHUTE_ATMOSPHERE_TABLE;
    return CHUTE_OK;
}

/* ------------------------------------------------------------------------------------------ */
/* Evaluation                                                                                  */
/* ------------------------------------------------------------------------------------------ */

int chute_atmosphere_at(const chute_atmosphere *atm, double altitude_m, double *density_kg_m3,
                        double *pressure_Pa, double *temperature_K, double *speed_of_sound_m_s)
{
    /* A query on a const handle: it reports by status only and writes nothing, so any
     * number of threads may evaluate one atmosphere (every Monte Carlo worker does). */
    if (!atm || !isfinite(altitude_m)) return CHUTE_E_INVALID_ARG;

    double rho = 0.0, p = 0.0, t = 0.0;
    switch (atm->model) {
    case CHUTE_ATMOSPHERE_US1976:
        if (altitude_m < US76_ZMIN || altitude_m > US76_ZMAX) return CHUTE_E_INVALID_ARG;
        if (atm->t_offset == 0.0) {
            us76_eval(altitude_m, density_kg_m3, pressure_Pa, temperature_K, speed_of_sound_m_s);
            return CHUTE_OK;
        }
        /* A hot or cold day: the standard pressure, the offset temperature, the gas law. */
        us76_eval(altitude_m, NULL, &p, &t, NULL);
        t += atm->t_offset;
        rho = p * US76_M0 / (US76_RSTAR * t);
        break;
    case CHUTE_ATMOSPHERE_PROFILE: {
        int rc = chute_i_atm_day_eval(&atm->day, altitude_m, &rho, &p, &t);
        if (rc != CHUTE_OK) return rc;
        break;
    }
    case CHUTE_ATMOSPHERE_CONSTANT:
        rho = atm->const_density;
        p = atm->const_pressure;
        t = atm->const_temperature;
        break;
    case CHUTE_ATMOSPHERE_TABLE: {
        const chute_i_table *tb = &atm->table;
        rho = chute_i_table_eval_hold(tb, COL_DENSITY, altitude_m);
        /* A column the user did not give comes from US1976 at this very altitude (clamped
         * into its range) rather than from US1976 sampled at the rows: pressure is close to
         * exponential in altitude, and linear interpolation between sparse rows would be off
         * by percents where the exact value costs nothing. */
        if (!atm->table_has_pressure || !atm->table_has_temperature) {
            double zc = altitude_m < US76_ZMIN ? US76_ZMIN : altitude_m > US76_ZMAX ? US76_ZMAX : altitude_m;
            us76_eval(zc, NULL, &p, &t, NULL);
        }
        if (atm->table_has_pressure) p = chute_i_table_eval_hold(tb, COL_PRESSURE, altitude_m);
        if (atm->table_has_temperature) t = chute_i_table_eval_hold(tb, COL_TEMPERATURE, altitude_m);
        break;
    }
    default:
        /* Unreachable through the API; fail rather than return garbage if memory is corrupt. */
        return CHUTE_E_STATE;
    }
    if (density_kg_m3) *density_kg_m3 = rho;
    if (pressure_Pa) *pressure_Pa = p;
    if (temperature_K) *temperature_K = t;
    if (speed_of_sound_m_s) *speed_of_sound_m_s = sound_speed(t);
    return CHUTE_OK;
}

/* ------------------------------------------------------------------------------------------ */
/* The atmosphere of the day (include/chute/weather.h, atmosphere.h)                           */
/* ------------------------------------------------------------------------------------------ */

void chute_i_us76(double z, double *rho, double *p, double *t)
{
    double zc = z < US76_ZMIN ? US76_ZMIN : z > US76_ZMAX ? US76_ZMAX : z;
    us76_eval(zc, rho, p, t, NULL);
}

int chute_atmosphere_set_us1976_offset(chute_atmosphere *atm, double temperature_offset_K)
{
    if (!atm) return CHUTE_E_INVALID_ARG;
    chute_i_clear(&atm->err);
    /* The standard's coldest temperature below 86 km is 186.9 K: +-100 K keeps T > 0 with room. */
    if (!isfinite(temperature_offset_K) || fabs(temperature_offset_K) > 100.0)
        return chute_i_fail(&atm->err, CHUTE_E_INVALID_ARG,
                            "atmosphere temperature_offset_K must be finite and within [-100, 100] K, got %g",
                            temperature_offset_K);
    chute_i_table_free(&atm->table);
    chute_i_atm_day_free(&atm->day);
    atm->t_offset = temperature_offset_K;
    atm->model = CHUTE_ATMOSPHERE_US1976;
    return CHUTE_OK;
}

int chute_atmosphere_get_temperature_offset(const chute_atmosphere *atm, double *temperature_offset_K)
{
    if (!atm || !temperature_offset_K) return CHUTE_E_INVALID_ARG;
    if (atm->model != CHUTE_ATMOSPHERE_US1976) return CHUTE_E_STATE;
    *temperature_offset_K = atm->t_offset;
    return CHUTE_OK;
}

int chute_atmosphere_set_profile(chute_atmosphere *atm, const chute_profile *profile)
{
    if (!atm) return CHUTE_E_INVALID_ARG;
    chute_i_clear(&atm->err);
    if (!profile) return chute_i_fail(&atm->err, CHUTE_E_INVALID_ARG, "atmosphere profile must not be NULL");
    chute_i_atm_day fresh;
    memset(&fresh, 0, sizeof fresh);
    int rc = chute_i_atm_day_set(&fresh, profile);
    if (rc == CHUTE_E_STATE)
        return chute_i_fail(&atm->err, rc, "atmosphere profile: the profile has no temperature levels");
    if (rc != CHUTE_OK) return chute_i_fail(&atm->err, rc, "out of memory for the atmosphere of the day");
    chute_i_table_free(&atm->table);
    chute_i_atm_day_free(&atm->day);
    atm->day = fresh;
    atm->t_offset = 0.0;
    atm->model = CHUTE_ATMOSPHERE_PROFILE;
    return CHUTE_OK;
}
