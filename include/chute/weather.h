/*
 * libchute - weather as planners have it: measured or forecast profiles in their own units
 * and conventions (docs/model.md, "Weather inputs").
 *
 * A chute_profile holds wind levels (altitude, east, north) and thermodynamic levels
 * (altitude, temperature, pressure, humidity), stored in SI: geometric altitude above mean
 * sea level (m), m/s, K, Pa. Values come in the units the data was written in, which are
 * always declared, never guessed:
 *
 *   quantity            units                       meaning
 *   "height"            m, ft                       of the height column
 *   "height_reference"  msl, agl                    agl adds the ground altitude
 *   "speed"             m/s, kt, km/h, mph          of speeds and of u/v components
 *   "direction"         from, to                    degrees clockwise from north; "from" is
 *                                                   the meteorological convention
 *   "temperature"       K, C, F
 *   "pressure"          Pa, hPa, inHg
 *   "dewpoint"          K, C, F
 *
 * (1 ft = 0.3048 m, 1 kt = 1852/3600 m/s, 1 mph = 0.44704 m/s, 1 inHg = 3386.389 Pa.)
 * A wind from 270 deg at 10 kt blows east: east = +5.144444 m/s, north = 0.
 *
 * Readers fill a profile from files: a CSV whose header names each column's unit, the
 * University of Wyoming TEXT:LIST sounding, and IGRA 2 station files; their errors name
 * file:line. A profile then sets a wind's mean (chute_wind_set_mean_profile, wind.h) and an
 * atmosphere (chute_atmosphere_set_profile, atmosphere.h), or is one member of a Monte Carlo
 * ensemble (chute_mc_set_wind_ensemble, mc.h). Those setters are declared with their concept;
 * this header includes the three headers, so including it alone still declares them.
 */
#ifndef CHUTE_WEATHER_H
#define CHUTE_WEATHER_H
#include "atmosphere.h"
#include "mc.h"
#include "wind.h"
#ifdef __cplusplus
extern "C" {
#endif

/* chute_profile is declared in common.h: wind.h, atmosphere.h and mc.h take one too. */

/** New empty profile: no levels, no units declared, ground altitude 0 m. */
CHUTE_API int chute_profile_create(chute_profile **out, char *errbuf, size_t errbuf_size);
CHUTE_API int chute_profile_clone(const chute_profile *src, chute_profile **out, char *errbuf, size_t errbuf_size);
CHUTE_API void chute_profile_destroy(chute_profile *profile);
CHUTE_API const char *chute_profile_last_error(const chute_profile *profile);

/**
 * Declares the unit of a quantity (table above) for the values given afterwards to the
 * set_* functions and for CSV columns whose header names no unit. An unknown quantity or
 * unit is CHUTE_E_INVALID_ARG with a message naming it and the known ones.
 */
CHUTE_API int chute_profile_set_unit(chute_profile *profile, const char *quantity, const char *unit);
/** The declared unit's canonical name into buf ("" when not declared). CHUTE_E_BUFFER if too small. */
CHUTE_API int chute_profile_get_unit(const chute_profile *profile, const char *quantity, char *buf, size_t size);
/** Ground altitude above mean sea level (m), added to heights given above ground level. */
CHUTE_API int chute_profile_set_ground_altitude(chute_profile *profile, double altitude_m);
/** The ground altitude; *from_data (may be NULL) is 1 when a reader took it from the file (station elevation). */
CHUTE_API int chute_profile_get_ground_altitude(const chute_profile *profile, double *altitude_m, int *from_data);

/**
 * Wind levels from direction and speed, in the declared units (height, height_reference,
 * speed, direction). Heights strictly increasing once converted, n >= 1, speeds >= 0, all
 * finite. Replaces the wind levels.
 */
CHUTE_API int chute_profile_set_wind_polar(chute_profile *profile, size_t n, const double *height,
                                           const double *direction_deg, const double *speed);
/** Wind levels from components toward east (u) and north (v), in the declared height and speed units. */
CHUTE_API int chute_profile_set_wind_components(chute_profile *profile, size_t n, const double *height,
                                                const double *east, const double *north);
/**
 * Thermodynamic levels in the declared units: temperature (required), pressure (NULL: the
 * U.S. 1976 pressure at each level's altitude), and at most one of dewpoint and relative
 * humidity in percent (both NULL: dry air). Replaces the thermodynamic levels.
 */
CHUTE_API int chute_profile_set_thermo(chute_profile *profile, size_t n, const double *height,
                                       const double *temperature, const double *pressure, const double *dewpoint,
                                       const double *relative_humidity_pct);

/**
 * Vertical wind levels (since 1.3), up positive, in the declared height and speed units:
 * linear between levels, held beyond them, as the horizontal wind. Levels of their own
 * (a profile may have fewer of them than wind levels, or none: then the vertical wind is
 * 0). Replaces the vertical wind levels; n = 0 removes them.
 */
CHUTE_API int chute_profile_set_vertical_wind(chute_profile *profile, size_t n, const double *height, const double *up);
/** Vertical wind levels in SI: altitude MSL (m), up (m/s); *n = 0 when the profile has none (1.3). */
CHUTE_API int chute_profile_get_vertical_wind(const chute_profile *profile, size_t capacity, double *altitude_m,
                                              double *up_m_s, size_t *n);
/** Wind levels in SI: altitude MSL (m), east, north (m/s); array rules as in chute_canopy_get_coefficients. */
CHUTE_API int chute_profile_get_wind(const chute_profile *profile, size_t capacity, double *altitude_m,
                                     double *east_m_s, double *north_m_s, size_t *n);
/**
 * Thermodynamic levels in SI: altitude MSL (m), temperature (K), pressure (Pa), vapour
 * pressure (Pa, 0 for dry air) and the moist-air density (kg/m^3) at each level.
 */
CHUTE_API int chute_profile_get_thermo(const chute_profile *profile, size_t capacity, double *altitude_m,
                                       double *temperature_K, double *pressure_Pa, double *vapour_pressure_Pa,
                                       double *density_kg_m3, size_t *n);

/**
 * Plausibility of the weather a profile takes (docs/reliability.md, "Plausible weather"):
 * with CHUTE_PLAUSIBILITY_EARTH (the default) every level given to the set_* functions or
 * read from a file must be weather the Earth's atmosphere can have, else CHUTE_E_INVALID_ARG
 * (set_*) or CHUTE_E_PARSE (readers, with file:line) naming the level and the value: a
 * temperature and a density (from p, T and the humidity) within the bands of
 * chute_weather_plausible_limits at the level's altitude, a dewpoint not above the
 * temperature, a horizontal wind speed within its limit, pressure falling with height,
 * heights strictly increasing (a height repeated is refused, not dropped). CHUTE_PLAUSIBILITY_OFF
 * keeps only the physical ranges of the library (docs/api.md, "Physical ranges": finite values,
 * altitudes in [-1e4, 1e6] m, wind components within +-300 m/s, T in [1, 1e4] K, p in (0, 1e8]
 * Pa; for a planet or an exotic case) and, as before these checks, uses the first of levels at
 * one height. The mode is kept by
 * chute_profile_clone; levels already in the profile are not checked again.
 */
enum { CHUTE_PLAUSIBILITY_EARTH = 0, CHUTE_PLAUSIBILITY_OFF = 1 };
CHUTE_API int chute_profile_set_plausibility(chute_profile *profile, int mode);
CHUTE_API int chute_profile_get_plausibility(const chute_profile *profile, int *mode);
/**
 * The Earth bands at altitude_m (MSL): temperature [t_min_K, t_max_K], density
 * [rho_min_kg_m3, rho_max_kg_m3] (a factor band around the U.S. 1976 density there), the
 * largest horizontal wind speed. Any output may be NULL. CHUTE_E_INVALID_ARG for a
 * non-finite altitude.
 */
CHUTE_API int chute_weather_plausible_limits(double altitude_m, double *t_min_K, double *t_max_K,
                                             double *rho_min_kg_m3, double *rho_max_kg_m3, double *wind_max_m_s);
/**
 * Checks one level against the bands of mode (CHUTE_PLAUSIBILITY_EARTH or _OFF): altitude
 * MSL (m), temperature (K), pressure (Pa), vapour pressure (Pa, 0 for dry air), wind east and
 * north (m/s); a NaN stands for a value the level does not have. CHUTE_OK, or
 * CHUTE_E_INVALID_ARG with the value and the band in errbuf ("temperature 1273 K is outside
 * the plausible 150 .. 350 K below 50 km"). The readers and setters use it; a reader of
 * another format (libchute_grib) checks its levels with it before giving them.
 */
CHUTE_API int chute_weather_check_level(int mode, double altitude_m, double temperature_K, double pressure_Pa,
                                        double vapour_pressure_Pa, double east_m_s, double north_m_s, char *errbuf,
                                        size_t errbuf_size);

/**
 * Reads a CSV profile. The header names the columns, each with its unit as a suffix (or
 * without one when chute_profile_set_unit declared it):
 *   height_m | height_ft, optionally followed by _msl or _agl (else the declared reference);
 *   direction_from_deg | direction_to_deg with speed_<unit>  (m_s, kt, km_h, mph), or
 *   u_<unit> and v_<unit> (east_m_s, north_m_s too);
 *   temperature_<K|C|F>, pressure_<Pa|hPa|inHg>, dewpoint_<K|C|F>, rh_pct;
 *   w_<unit> (or up_<unit>), the vertical wind, up positive (since 1.3).
 * An empty field is a missing value: that level is left out of what needs it. Errors are
 * CHUTE_E_IO / CHUTE_E_PARSE with "file:line:column: ..." in chute_profile_last_error.
 */
CHUTE_API int chute_profile_read_csv(chute_profile *profile, const char *path);
/**
 * Reads a University of Wyoming TEXT:LIST sounding (the text of the page): the column
 * header PRES HGHT TEMP DWPT ... DRCT SKNT with its units line (hPa m C C ... deg knot;
 * other units are refused), fixed-width columns where a blank field is missing. HGHT is
 * geopotential and converted to geometric altitude; "Station elevation:" sets the ground.
 */
CHUTE_API int chute_profile_read_wyoming(chute_profile *profile, const char *path);
/**
 * Reads one sounding of an IGRA 2 station data file: the first whose header has the given
 * year, month, day and hour (UTC), or the first of the file when year is 0. GPH is
 * geopotential (converted), -9999 and -8888 are missing, the surface level (minor type 1)
 * sets the ground.
 */
CHUTE_API int chute_profile_read_igra2(chute_profile *profile, const char *path, int year, int month, int day,
                                       int hour);

#ifdef __cplusplus
}
#endif
#endif
