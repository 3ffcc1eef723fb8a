/*
 * GRIB2 profiles for the tool: the optional chute_grib component when the build has it
 * (CHUTE_CLI_HAVE_GRIB), else a clear CHUTE_E_UNSUPPORTED. weather_grib.c.
 */
#ifndef CLI_WEATHER_GRIB_H
#define CLI_WEATHER_GRIB_H
#include <stddef.h>
#include <chute/chute.h>

/* Whether this build reads GRIB2. */
int cli_grib_available(void);
/*
 * The profile at (lat, lon) of the pressure-level forecast in path (linear in time toward
 * next by fraction when next is not NULL). CHUTE_OK, or a status with the reason in err;
 * CHUTE_E_UNSUPPORTED in a build without ecCodes.
 */
int cli_grib_profile(chute_profile *p, const char *path, const char *next, double fraction, double lat_deg,
                     double lon_deg, char *err, size_t size);
/*
 * The forecast in path as a 3-D wind field whose simulation point (x0, y0) is at (lat, lon);
 * with next (not NULL), a 4-D field linear in time from path's validity time to next's,
 * the release `fraction` of the way between them. *field for cli_grib_field_fn (a
 * chute_wind_field_fn). CHUTE_E_UNSUPPORTED without ecCodes.
 */
int cli_grib_field_create(const char *path, const char *next, double fraction, double lat_deg, double lon_deg,
                          double x0_m, double y0_m, void **field, char *err, size_t size);
extern const chute_wind_field_fn cli_grib_field_fn;
/* The field at the body's latitude/longitude (the release is geographic): chute_wind_set_mean_field_geo. */
extern const chute_wind_field_geo_fn cli_grib_field_geo_fn;
/* Why the field failed at a position (the body left the grid): chute_wind_set_mean_field_reason. */
extern const chute_wind_field_reason_fn cli_grib_field_reason;
void cli_grib_field_destroy(void *field);
#endif
