/*
 * Units and conventions of weather data: see units.h for the definitions used. The factors
 * are the units' definitions (NIST SP 811, appendix B), so a conversion is exact to the
 * rounding of one multiplication.
 */
#include <math.h>
#include <string.h>
#include <strings.h>
#include "units.h"

static const char *const quantity_names[CHUTE_I_Q_COUNT] = {
    "height", "height_reference", "speed", "direction", "temperature", "pressure", "dewpoint",
};

/* Accepted spellings of each unit, the canonical one first. */
typedef struct unit_row {
    int q, code;
    const char *names[5];
} unit_row;

static const unit_row units[] = {
    {CHUTE_I_Q_HEIGHT, CHUTE_I_M, {"m", "metre", "meter", NULL}},
    {CHUTE_I_Q_HEIGHT, CHUTE_I_FT, {"ft", "feet", "foot", NULL}},
    {CHUTE_I_Q_REFERENCE, CHUTE_I_MSL, {"msl", "amsl", NULL}},
    {CHUTE_I_Q_REFERENCE, CHUTE_I_AGL, {"agl", NULL}},
    {CHUTE_I_Q_SPEED, CHUTE_I_M_S, {"m/s", "m_s", "mps", NULL}},
    {CHUTE_I_Q_SPEED, CHUTE_I_KT, {"kt", "knot", "knots", "kn", NULL}},
    {CHUTE_I_Q_SPEED, CHUTE_I_KM_H, {"km/h", "km_h", "kph", NULL}},
    {CHUTE_I_Q_SPEED, CHUTE_I_MPH, {"mph", NULL}},
    {CHUTE_I_Q_DIRECTION, CHUTE_I_FROM, {"from", NULL}},
    {CHUTE_I_Q_DIRECTION, CHUTE_I_TO, {"to", NULL}},
    {CHUTE_I_Q_TEMPERATURE, CHUTE_I_K, {"K", NULL}},
    {CHUTE_I_Q_TEMPERATURE, CHUTE_I_C, {"C", "degC", NULL}},
    {CHUTE_I_Q_TEMPERATURE, CHUTE_I_F, {"F", "degF", NULL}},
    {CHUTE_I_Q_PRESSURE, CHUTE_I_PA, {"Pa", NULL}},
    {CHUTE_I_Q_PRESSURE, CHUTE_I_HPA, {"hPa", "mb", "mbar", NULL}},
    {CHUTE_I_Q_PRESSURE, CHUTE_I_INHG, {"inHg", NULL}},
    {CHUTE_I_Q_DEWPOINT, CHUTE_I_K, {"K", NULL}},
    {CHUTE_I_Q_DEWPOINT, CHUTE_I_C, {"C", "degC", NULL}},
    {CHUTE_I_Q_DEWPOINT, CHUTE_I_F, {"F", "degF", NULL}},
};
#define NUNITS (sizeof units / sizeof units[0])

static const char *const unit_lists[CHUTE_I_Q_COUNT] = {
    "m, ft", "msl, agl", "m/s, kt, km/h, mph", "from, to", "K, C, F", "Pa, hPa, inHg", "K, C, F",
};

const char *chute_i_quantity_name(int q) { return q >= 0 && q < CHUTE_I_Q_COUNT ? quantity_names[q] : NULL; }

int chute_i_quantity_find(const char *name)
{
    if (!name) return -1;
    for (int q = 0; q < CHUTE_I_Q_COUNT; q++)
        if (strcmp(quantity_names[q], name) == 0) return q;
    return -1;
}

/* Temperatures and pressures are case-sensitive (K, C, F; Pa vs PA is harmless but "mPa" is
 * not "MPa"): only the word-like units (heights, speeds, references, directions) ignore case. */
static int case_blind(int q) { return q == CHUTE_I_Q_HEIGHT || q == CHUTE_I_Q_REFERENCE || q == CHUTE_I_Q_SPEED || q == CHUTE_I_Q_DIRECTION; }

int chute_i_unit_find(int q, const char *unit)
{
    if (!unit) return -1;
    for (size_t i = 0; i < NUNITS; i++) {
        if (units[i].q != q) continue;
        for (int k = 0; k < 5 && units[i].names[k]; k++)
            if (case_blind(q) ? strcasecmp(units[i].names[k], unit) == 0 : strcmp(units[i].names[k], unit) == 0)
                return units[i].code;
    }
    return -1;
}

const char *chute_i_unit_name(int q, int unit)
{
    for (size_t i = 0; i < NUNITS; i++)
        if (units[i].q == q && units[i].code == unit) return units[i].names[0];
    return NULL;
}

const char *chute_i_unit_list(int q) { return q >= 0 && q < CHUTE_I_Q_COUNT ? unit_lists[q] : ""; }

#define FT 0.3048
#define KT (1852.0 / 3600.0)
#define MPH 0.44704
#define INHG 3386.389

double chute_i_to_si(int q, int u, double v)
{
    switch (q) {
    case CHUTE_I_Q_HEIGHT: return u == CHUTE_I_FT ? v * FT : v;
    case CHUTE_I_Q_SPEED:
        return u == CHUTE_I_KT ? v * KT : u == CHUTE_I_KM_H ? v / 3.6 : u == CHUTE_I_MPH ? v * MPH : v;
    case CHUTE_I_Q_TEMPERATURE:
    case CHUTE_I_Q_DEWPOINT:
        return u == CHUTE_I_C ? v + 273.15 : u == CHUTE_I_F ? (v - 32.0) * 5.0 / 9.0 + 273.15 : v;
    case CHUTE_I_Q_PRESSURE: return u == CHUTE_I_HPA ? v * 100.0 : u == CHUTE_I_INHG ? v * INHG : v;
    default: return v;
    }
}

double chute_i_from_si(int q, int u, double v)
{
    switch (q) {
    case CHUTE_I_Q_HEIGHT: return u == CHUTE_I_FT ? v / FT : v;
    case CHUTE_I_Q_SPEED:
        return u == CHUTE_I_KT ? v / KT : u == CHUTE_I_KM_H ? v * 3.6 : u == CHUTE_I_MPH ? v / MPH : v;
    case CHUTE_I_Q_TEMPERATURE:
    case CHUTE_I_Q_DEWPOINT:
        return u == CHUTE_I_C ? v - 273.15 : u == CHUTE_I_F ? (v - 273.15) * 9.0 / 5.0 + 32.0 : v;
    case CHUTE_I_Q_PRESSURE: return u == CHUTE_I_HPA ? v / 100.0 : u == CHUTE_I_INHG ? v / INHG : v;
    default: return v;
    }
}

void chute_i_sincos_deg(double deg, double *s, double *c)
{
    double q = deg / 90.0;
    if (q == floor(q) && fabs(q) < 1e15) {
        static const double sn[4] = {0, 1, 0, -1}, cs[4] = {1, 0, -1, 0};
        long k = (long)fmod(q, 4.0);
        if (k < 0) k += 4;
        *s = sn[k];
        *c = cs[k];
        return;
    }
    double r = deg * (3.14159265358979323846 / 180.0);
    *s = sin(r);
    *c = cos(r);
}

void chute_i_wind_components(int convention, double d_deg, double s, double *east, double *north)
{
    double sn, cs;
    chute_i_sincos_deg(d_deg, &sn, &cs);
    double sign = convention == CHUTE_I_TO ? 1.0 : -1.0;
    /* 0.0 * -1 is -0.0: add 0.0 so that a calm or a compass-point wind prints as 0, not -0. */
    *east = sign * s * sn + 0.0;
    *north = sign * s * cs + 0.0;
}

double chute_i_geometric_from_geopotential(double h)
{
    const double r0 = 6356766.0;
    return r0 * h / (r0 - h);
}

double chute_i_saturation_vapour_pressure(double t_k)
{
    double tc = t_k - 273.15;
    return 611.2 * exp(17.67 * tc / (tc + 243.5));
}

double chute_i_moist_density(double p_pa, double t_k, double e_pa)
{
    double tv = p_pa > 0.0 ? t_k / (1.0 - (e_pa / p_pa) * (1.0 - CHUTE_I_EPSILON)) : t_k;
    return p_pa / (CHUTE_I_R_DRY * tv);
}
