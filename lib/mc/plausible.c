/*
 * Plausible weather (include/chute/weather.h, docs/reliability.md "Plausible weather"): the
 * one place where the library states what weather the Earth's atmosphere can have. The
 * physical ranges of internal.h (T in [1, 1e4] K, density up to 1e4 kg/m^3) keep the
 * arithmetic sane; these bands catch a sounding that is wrong (a temperature in the wrong
 * unit, pressure and height columns swapped, a forecast field corrupted) and would still run.
 *
 * The bands, with the records that set them:
 *   temperature below 50 km   150 .. 350 K   coldest air measured: about 180 K (tropical
 *                                            tropopause, polar stratosphere, -89 C at Vostok);
 *                                            hottest: 330 K (56.7 C, Death Valley)
 *   temperature from 50 km     90 .. 400 K   the polar summer mesopause, about 100 K
 *   density below 50 km       0.5 .. 2 x the U.S. 1976 density at the altitude (the air's
 *                                            day-to-day and seasonal range is about +-30 %)
 *   density from 50 km        0.2 .. 5 x
 *   horizontal wind           150 m/s        the strongest jet streams measured, about 110 m/s
 * and pressure falls with height (hydrostatics), heights strictly increase, and the vapour
 * pressure does not exceed saturation at the temperature (a dewpoint above the temperature).
 */
#include <string.h>
#include "chute/weather.h"
#include "internal.h"
#include "numlocale.h"
#include "profile.h"
#include "units.h"

#define SPLIT_M 50000.0
static const struct { double t_min, t_max, rho_lo, rho_hi; } band[2] = {
    {150.0, 350.0, 0.5, 2.0},  /* below SPLIT_M */
    {90.0, 400.0, 0.2, 5.0},   /* from SPLIT_M */
};
#define WIND_MAX_M_S 150.0

int chute_weather_plausible_limits(double z, double *t_min, double *t_max, double *rho_min, double *rho_max,
                                   double *wind_max)
{
    if (!isfinite(z)) return CHUTE_E_INVALID_ARG;
    int k = z >= SPLIT_M;
    double rho76;
    chute_i_us76(z, &rho76, NULL, NULL);
    if (t_min) *t_min = band[k].t_min;
    if (t_max) *t_max = band[k].t_max;
    if (rho_min) *rho_min = band[k].rho_lo * rho76;
    if (rho_max) *rho_max = band[k].rho_hi * rho76;
    if (wind_max) *wind_max = WIND_MAX_M_S;
    return CHUTE_OK;
}

static int say(char *errbuf, size_t size, const char *fmt, ...) CH_PRINTF(3, 4);
static int say(char *errbuf, size_t size, const char *fmt, ...)
{
    if (errbuf && size) {
        va_list ap;
        va_start(ap, fmt);
        chute_i_vsnprintf(errbuf, size, fmt, ap);
        va_end(ap);
    }
    return CHUTE_E_INVALID_ARG;
}

/* The physical ranges of the handles the levels go to (internal.h), in both modes: a value
 * the wind or the atmosphere would refuse later, by its index in a table ("wind mean
 * east_m_s[0]"), is refused here, where the reader knows its line. */
static int physical(char *errbuf, size_t size, double t, double p, double east, double north)
{
    if (!isnan(east) && !(fabs(east) <= CH_SPEED_MAX_M_S))
        return say(errbuf, size, "wind east %.6g m/s is beyond +-%g m/s", east, CH_SPEED_MAX_M_S);
    if (!isnan(north) && !(fabs(north) <= CH_SPEED_MAX_M_S))
        return say(errbuf, size, "wind north %.6g m/s is beyond +-%g m/s", north, CH_SPEED_MAX_M_S);
    if (!isnan(t) && !(t >= CH_TEMPERATURE_MIN_K && t <= CH_TEMPERATURE_MAX_K))
        return say(errbuf, size, "temperature %.6g K is outside [%g, %g] K", t, CH_TEMPERATURE_MIN_K,
                   CH_TEMPERATURE_MAX_K);
    if (!isnan(p) && !(p > 0.0 && p <= CH_PRESSURE_MAX_PA))
        return say(errbuf, size, "pressure %.6g Pa is outside (0, %g] Pa", p, CH_PRESSURE_MAX_PA);
    return CHUTE_OK;
}

int chute_weather_check_level(int mode, double z, double t, double p, double e, double east, double north,
                              char *errbuf, size_t size)
{
    if (errbuf && size) errbuf[0] = '\0';
    if (mode != CHUTE_PLAUSIBILITY_EARTH && mode != CHUTE_PLAUSIBILITY_OFF)
        return say(errbuf, size, "plausibility mode %d is not CHUTE_PLAUSIBILITY_EARTH (0) or _OFF (1)", mode);
    if (!isfinite(z)) return say(errbuf, size, "altitude %g m is not finite", z);
    if (!(z >= CH_ALTITUDE_MIN_M && z <= CH_ALTITUDE_MAX_M))
        return say(errbuf, size, "altitude %.6g m is outside [%g, %g] m", z, CH_ALTITUDE_MIN_M, CH_ALTITUDE_MAX_M);
    if (mode == CHUTE_PLAUSIBILITY_OFF) return physical(errbuf, size, t, p, east, north);
    double tlo, thi, rlo, rhi, wmax;
    chute_weather_plausible_limits(z, &tlo, &thi, &rlo, &rhi, &wmax);
    const char *where = z < SPLIT_M ? "below 50 km" : "from 50 km up";
    if (!isnan(t) && !(t >= tlo && t <= thi))
        return say(errbuf, size, "temperature %.6g K (%.6g C) is outside the plausible %g .. %g K %s", t, t - 273.15,
                   tlo, thi, where);
    if (!isnan(t) && !isnan(e) && e > 0.0) {
        double es = chute_i_saturation_vapour_pressure(t);
        if (e > es * (1.0 + 1e-9))
            return say(errbuf, size,
                       "vapour pressure %.6g Pa is above saturation at the temperature %.6g K (%.6g Pa): a dewpoint "
                       "above the temperature",
                       e, t, es);
    }
    if (!isnan(t) && !isnan(p)) {
        double rho = chute_i_moist_density(p, t, isnan(e) ? 0.0 : e);
        if (!(rho >= rlo && rho <= rhi))
            return say(errbuf, size,
                       "density %.4g kg/m^3 (pressure %.6g Pa, temperature %.6g K) at %.6g m is outside the plausible "
                       "%.3g .. %.3g kg/m^3 there (%g .. %g times the U.S. 1976 density)",
                       rho, p, t, z, rlo, rhi, band[z >= SPLIT_M].rho_lo, band[z >= SPLIT_M].rho_hi);
    }
    if (!isnan(east) && !isnan(north)) {
        double s = hypot(east, north);
        if (!(s <= wmax))
            return say(errbuf, size, "wind speed %.6g m/s (east %.6g, north %.6g) is above the plausible %g m/s", s,
                       east, north, wmax);
    }
    return physical(errbuf, size, t, p, east, north);
}

int chute_profile_set_plausibility(chute_profile *p, int mode)
{
    if (!p) return CHUTE_E_INVALID_ARG;
    chute_i_clear(&p->err);
    if (mode != CHUTE_PLAUSIBILITY_EARTH && mode != CHUTE_PLAUSIBILITY_OFF)
        return chute_i_fail(&p->err, CHUTE_E_INVALID_ARG,
                            "profile plausibility must be CHUTE_PLAUSIBILITY_EARTH (0) or CHUTE_PLAUSIBILITY_OFF (1), got %d",
                            mode);
    p->plausibility = mode;
    return CHUTE_OK;
}

int chute_profile_get_plausibility(const chute_profile *p, int *mode)
{
    if (!p || !mode) return CHUTE_E_INVALID_ARG;
    *mode = p->plausibility;
    return CHUTE_OK;
}
