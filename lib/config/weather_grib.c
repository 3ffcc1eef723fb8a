/* GRIB2 through the optional chute_grib component, or a clear refusal (weather_grib.h). */
#include "weather_grib.h"
#include <stdio.h>
#ifdef CHUTE_CLI_HAVE_GRIB
#include <chute/grib.h>
#endif

int cli_grib_available(void)
{
#ifdef CHUTE_CLI_HAVE_GRIB
    return 1;
#else
    return 0;
#endif
}

int cli_grib_profile(chute_profile *p, const char *path, const char *next, double fraction, double lat_deg,
                     double lon_deg, char *err, size_t size)
{
#ifdef CHUTE_CLI_HAVE_GRIB
    return chute_grib_read_profile(p, path, next, fraction, lat_deg, lon_deg, err, size);
#else
    (void)p;
    (void)next;
    (void)fraction;
    (void)lat_deg;
    (void)lon_deg;
    snprintf(err, size,
             "%s: this chute was built without GRIB2 support, the optional ecCodes component "
             "(Debian: apt-get install libeccodes-dev, then configure and build again)",
             path);
    return CHUTE_E_UNSUPPORTED;
#endif
}

#ifdef CHUTE_CLI_HAVE_GRIB
const chute_wind_field_fn cli_grib_field_fn = chute_grib_field_wind;
#else
/* Never installed: cli_grib_field_create fails first. */
static int no_field(void *user, double x, double y, double z, double t, double w[3])
{
    (void)user, (void)x, (void)y, (void)z, (void)t;
    w[0] = w[1] = w[2] = 0.0;
    return 1;
}
const chute_wind_field_fn cli_grib_field_fn = no_field;
#endif

#ifdef CHUTE_CLI_HAVE_GRIB
const chute_wind_field_geo_fn cli_grib_field_geo_fn = chute_grib_field_wind_geo;
#else
static int no_field_geo(void *user, double lat, double lon, double x, double y, double z, double t, double w[3])
{
    (void)user, (void)lat, (void)lon, (void)x, (void)y, (void)z, (void)t;
    w[0] = w[1] = w[2] = 0.0;
    return 1;
}
const chute_wind_field_geo_fn cli_grib_field_geo_fn = no_field_geo;
#endif

#ifdef CHUTE_CLI_HAVE_GRIB
const chute_wind_field_reason_fn cli_grib_field_reason = chute_grib_field_reason;
#else
static void no_reason(void *user, double x, double y, double z, double t, char *buf, size_t size)
{
    (void)user, (void)x, (void)y, (void)z, (void)t;
    if (size) buf[0] = '\0';
}
const chute_wind_field_reason_fn cli_grib_field_reason = no_reason;
#endif

int cli_grib_field_create(const char *path, const char *next, double fraction, double lat_deg, double lon_deg,
                          double x0_m, double y0_m, void **field, char *err, size_t size)
{
    *field = NULL;
#ifdef CHUTE_CLI_HAVE_GRIB
    chute_grib_field *f = NULL;
    int rc;
    if (!next) {
        rc = chute_grib_field_create(path, lat_deg, lon_deg, x0_m, y0_m, &f, err, size);
    } else {
        /* The release is `fraction` of the way from the first file's validity time to the second's. */
        double t0 = 0.0, t1 = 0.0;
        rc = chute_grib_valid_time(path, &t0, err, size);
        if (rc == CHUTE_OK) rc = chute_grib_valid_time(next, &t1, err, size);
        if (rc == CHUTE_OK && !(t1 > t0)) {
            snprintf(err, size, "%s: valid %.0f s after %s: the next forecast must be valid later", next, t1 - t0,
                     path);
            rc = CHUTE_E_INVALID_ARG;
        }
        const char *const paths[2] = {path, next};
        if (rc == CHUTE_OK)
            rc = chute_grib_field_create_series(paths, 2, t0 + fraction * (t1 - t0), lat_deg, lon_deg, x0_m, y0_m, &f,
                                                err, size);
    }
    *field = f;
    return rc;
#else
    (void)next, (void)fraction, (void)lat_deg, (void)lon_deg, (void)x0_m, (void)y0_m;
    return cli_grib_profile(NULL, path, NULL, 0.0, 0.0, 0.0, err, size);
#endif
}

void cli_grib_field_destroy(void *field)
{
#ifdef CHUTE_CLI_HAVE_GRIB
    chute_grib_field_destroy(field);
#else
    (void)field;
#endif
}
