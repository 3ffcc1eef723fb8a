/*
 * The weather keys into library handles (weather_build.c), called by build.c. Each returns
 * 0, or -1 after printing "file:line:col: key: message".
 */
#ifndef CLI_WEATHER_BUILD_H
#define CLI_WEATHER_BUILD_H
#include <chute/chute.h>
#include "config.h"

/* The configured profile, read by the library (NULL when there is none), and with
 * profile.grib_3d the GRIB2 3-D wind field (else NULL; the caller frees it with
 * cli_grib_field_destroy once no wind uses it). */
int weather_load(const cli_config *cfg, chute_profile **out, void **grib_field);
/* Temperature offset of US 1976, or the atmosphere of the day from the profile. */
int weather_atmosphere(const cli_config *cfg, chute_atmosphere *a, const chute_profile *p);
/* Mean wind from the profile, direction offset and speed factor; the perturbation in the sampler. */
int weather_wind(const cli_config *cfg, chute_wind *w, const chute_profile *p, void *grib_field, int sampler);
/* A release above the gust zones: refused with what to set, or the zones extended. */
int weather_gust_cover(const cli_config *cfg, const chute_sim *sim, chute_wind *sampler);
/* The nominal wind of an ensemble (none: nothing done): the members' weighted mean as w's
 * mean wind; say: a note on stderr that it is. */
int weather_ensemble_mean(const cli_config *cfg, chute_wind *w, int say);
/* The ensemble's members into the Monte Carlo run. */
int weather_mc(const cli_config *cfg, chute_mc *mc);

/* Extra CSV columns of `chute wind` / `chute atmosphere`: the values in the input's units.
 * The wind's: the height (geometric, and geopotential for a source that gives that), the
 * source's wind as read (source: the profile alone, NULL without wind levels) and, when
 * weather_wind_has_applied (a --sample, the wind turned, stretched or scaled), the wind the
 * descent meets in its own columns. */
int weather_has_columns(const cli_config *cfg);
int weather_wind_has_applied(const cli_config *cfg, int sample);
void weather_wind_header(const cli_config *cfg, int applied);
void weather_wind_row(const cli_config *cfg, double z, const double source[3], const double applied[3]);
int weather_atm_has_columns(const cli_config *cfg);
void weather_atm_header(const cli_config *cfg);
void weather_atm_row(const cli_config *cfg, double t, double p);
#endif
