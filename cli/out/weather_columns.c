/*
 * The profile columns of `chute wind` and `chute atmosphere` in the units the profile was
 * given in (weather_build.h). Printing, so part of the tool, not of the config reader that
 * libchute_config shares (lib/config: chute_config_core).
 */
#include "weather_build.h"
#include <math.h>
#include <stdio.h>
#include <string.h>

/* ---------------------------------------------------------------- printing in the input's units */

/* The units a profile was given in: declared, else the source's own, else SI. */
static const char *unit_of(const cli_config *cfg, int q)
{
    const cfg_weather *wc = &cfg->weather;
    if (wc->units[q][0]) return wc->units[q];
    int wy = wc->profile.kind == CFG_SRC_WYOMING, ig = wc->profile.kind == CFG_SRC_IGRA2;
    switch (q) {
    case 0: return "m";
    case 1: return "msl";
    case 2: return wy ? "kt" : "m/s";
    case 3: return "from";
    case 4: return wy || ig ? "C" : "K";
    case 5: return wy || ig ? "hPa" : "Pa";
    default: return "";
    }
}

static const char *header_name(const char *unit)
{
    return strcmp(unit, "m/s") == 0 ? "m_s" : strcmp(unit, "km/h") == 0 ? "km_h" : unit;
}

static double speed_in(const char *unit, double v)
{
    if (strcmp(unit, "kt") == 0) return v / (1852.0 / 3600.0);
    if (strcmp(unit, "km/h") == 0) return v * 3.6;
    if (strcmp(unit, "mph") == 0) return v / 0.44704;
    return v;
}

int weather_has_columns(const cli_config *cfg) { return cfg->weather.profile.kind != CFG_SRC_NONE; }

/* Sources whose heights are geopotential (converted to geometric altitude when read). */
static int geopotential_source(const cli_config *cfg)
{
    int k = cfg->weather.profile.kind;
    return k == CFG_SRC_WYOMING || k == CFG_SRC_IGRA2 || k == CFG_SRC_GRIB;
}

/* Geopotential height of geometric altitude z, US 1976 eq. 18 (the readers' conversion inverted). */
static double geopotential_of(double z)
{
    const double r0 = 6356766.0;
    return r0 * z / (r0 + z);
}

int weather_wind_has_applied(const cli_config *cfg, int sample)
{
    const cfg_weather *wc = &cfg->weather;
    return weather_has_columns(cfg) && (sample || wc->direction_offset_deg != 0.0 || wc->speed_factor != 1.0 ||
                                        cfg->wind.mean_scale != 1.0 || wc->no_wind);
}

void weather_wind_header(const cli_config *cfg, int applied)
{
    if (!weather_has_columns(cfg)) return;
    const char *hu = unit_of(cfg, 0), *ref = unit_of(cfg, 1), *dir = unit_of(cfg, 3), *su = header_name(unit_of(cfg, 2));
    printf(",height_%s_%s", hu, ref);
    if (geopotential_source(cfg)) printf(",geopotential_height_%s_%s", hu, ref);
    printf(",direction_%s_deg,speed_%s", dir, su);
    if (applied) printf(",applied_direction_%s_deg,applied_speed_%s", dir, su);
}

/* Direction (from or to, as the profile gives them) and speed of v in the profile's units. */
static void polar(const cli_config *cfg, const double v[3], double *d, double *s)
{
    double sp = hypot(v[0], v[1]);
    int to = strcmp(unit_of(cfg, 3), "to") == 0;
    double a = sp > 0.0 ? atan2(to ? v[0] : -v[0], to ? v[1] : -v[1]) * (180.0 / 3.14159265358979323846) : 0.0;
    if (a < 0.0) a += 360.0;
    *d = a;
    *s = speed_in(unit_of(cfg, 2), sp);
}

void weather_wind_row(const cli_config *cfg, double z, const double source[3], const double applied[3])
{
    if (!weather_has_columns(cfg)) return;
    const cfg_weather *wc = &cfg->weather;
    double ground = isfinite(wc->ground_altitude_m) ? wc->ground_altitude_m : cfg->release.ground_altitude_m;
    int agl = strcmp(unit_of(cfg, 1), "agl") == 0, ft = strcmp(unit_of(cfg, 0), "ft") == 0;
    double h = agl ? z - ground : z;
    if (ft) h /= 0.3048;
    printf(",%.10g", h);
    if (geopotential_source(cfg)) {
        double g = agl ? geopotential_of(z) - geopotential_of(ground) : geopotential_of(z);
        printf(",%.10g", ft ? g / 0.3048 : g);
    }
    double d, sp;
    if (source) {
        polar(cfg, source, &d, &sp);
        printf(",%.10g,%.10g", d, sp);
    } else {
        printf(",,"); /* a profile without wind levels: nothing was read */
    }
    if (applied) {
        polar(cfg, applied, &d, &sp);
        printf(",%.10g,%.10g", d, sp);
    }
}

int weather_atm_has_columns(const cli_config *cfg)
{
    return weather_has_columns(cfg) && cfg->atmosphere.model == CHUTE_ATMOSPHERE_PROFILE;
}

void weather_atm_header(const cli_config *cfg)
{
    if (!weather_atm_has_columns(cfg)) return;
    printf(",temperature_%s,pressure_%s", unit_of(cfg, 4), unit_of(cfg, 5));
}

void weather_atm_row(const cli_config *cfg, double t, double p)
{
    if (!weather_atm_has_columns(cfg)) return;
    const char *tu = unit_of(cfg, 4), *pu = unit_of(cfg, 5);
    double tv = strcmp(tu, "C") == 0 ? t - 273.15 : strcmp(tu, "F") == 0 ? (t - 273.15) * 1.8 + 32.0 : t;
    double pv = strcmp(pu, "hPa") == 0 ? p / 100.0 : strcmp(pu, "inHg") == 0 ? p / 3386.389 : p;
    printf(",%.10g,%.10g", tv, pv);
}
