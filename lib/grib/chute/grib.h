/*
 * libchute_grib - GRIB2 forecasts for libchute (optional component, built when ecCodes is
 * found; pkg-config chute-grib, CMake chute::chute_grib). Installed as <chute/grib.h>; <chute_grib.h>, the spelling
 * of 1.0-1.2, still works (a one-line include of this header, deprecated).
 *
 * Reads GFS-like pressure-level files: u and v wind (UGRD, VGRD; ecCodes shortName u, v),
 * geopotential height (HGT, gh) and temperature (TMP, t) on isobaric levels
 * (typeOfLevel isobaricInhPa), on a regular latitude/longitude grid. The profile at a point
 * is bilinear in latitude and longitude between the four grid nodes around it, level by
 * level; with a second file, linear in time between the two. Heights are geopotential and
 * become geometric altitude (z = r0 H / (r0 - H), r0 = 6356766 m); pressure is the level's.
 */
#ifndef CHUTE_GRIB_H
#define CHUTE_GRIB_H
#include <chute/chute.h>
#ifdef __cplusplus
extern "C" {
#endif

/**
 * Fills profile with the wind and thermodynamic levels at (latitude_deg, longitude_deg) of
 * the forecast in path; when path_next is not NULL, (1 - fraction) path + fraction path_next
 * (fraction in [0, 1]; both files must have the same levels). Every isobaric level that has
 * all four fields is used. Declares the profile's units (m, msl, m/s, K, Pa). CHUTE_OK, or
 * CHUTE_E_IO / CHUTE_E_PARSE (a field missing, a point outside the grid, a grid that is not
 * regular_ll) / CHUTE_E_INVALID_ARG with the reason in errbuf.
 */
CHUTE_API int chute_grib_read_profile(chute_profile *profile, const char *path, const char *path_next,
                                      double fraction, double latitude_deg, double longitude_deg, char *errbuf,
                                      size_t errbuf_size);
/**
 * A forecast kept whole as a 3-D wind field, so that the wind varies with the body's
 * position: pass chute_grib_field_wind and the field to chute_wind_set_mean_field. The
 * simulation point (x0_m, y0_m) is at (lat0_deg, lon0_deg); positions map to latitude and
 * longitude on the local tangent plane there (WGS84 radii of curvature). At each isobaric
 * level u, v and the surface's geometric height are bilinear in latitude/longitude; in the
 * vertical u, v are linear in height between the two levels around the body, held beyond
 * the lowest and highest. One file is one forecast time, a steady wind (for several, see
 * chute_grib_field_create_series). The field is read-only once made: any number
 * of threads may evaluate it (every Monte Carlo worker does). A position outside the grid
 * makes chute_grib_field_wind return 1, which stops the simulation with CHUTE_E_CALLBACK.
 */
typedef struct chute_grib_field chute_grib_field;
CHUTE_API int chute_grib_field_create(const char *path, double lat0_deg, double lon0_deg, double x0_m, double y0_m,
                                      chute_grib_field **out, char *errbuf, size_t errbuf_size);
CHUTE_API void chute_grib_field_destroy(chute_grib_field *field);
/**
 * A forecast in four dimensions: n_paths files (1 to 1000), each one validity time on one
 * shared grid, kept as a field whose wind is linear in time between the two forecasts around
 * the body's time T = release_time_s + t, t the simulation time (and in space as above):
 *   w = (1 - r) w_k + r w_k+1,   r = (T - T_k) / (T_k+1 - T_k).
 * Times are seconds since 1970-01-01 00:00 UTC; a file's validity time is its messages'
 * reference time (dataDate, dataTime) plus their forecast step (forecastTime in minutes,
 * hours, days or seconds), and every message of one file must share it. release_time_s
 * must lie within the series' first and last validity times (ignored for one file, whose
 * wind is steady), and a body whose time leaves them stops the simulation with
 * CHUTE_E_CALLBACK, as a position outside the grid does. Files are sorted by time; two at
 * the same time, or grids that differ, are refused (CHUTE_E_PARSE).
 */
CHUTE_API int chute_grib_field_create_series(const char *const *paths, size_t n_paths, double release_time_s,
                                             double lat0_deg, double lon0_deg, double x0_m, double y0_m,
                                             chute_grib_field **out, char *errbuf, size_t errbuf_size);
/**
 * The field's validity times in increasing order (seconds since 1970 UTC) into valid_s
 * (capacity entries; NULL asks for the count only: CHUTE_E_BUFFER, writing no time, when
 * too small), their number into *count, and the validity time of simulation time 0 into
 * *release_s (may be NULL). A field of one file (a steady wind) has no time read: NaN.
 * A query: the field is not changed.
 */
CHUTE_API int chute_grib_field_get_times(const chute_grib_field *field, size_t capacity, double *valid_s,
                                         size_t *count, double *release_s);
/**
 * The validity time of the first message of the GRIB2 file at path, seconds since
 * 1970-01-01 00:00 UTC (dataDate, dataTime plus forecastTime): for placing a release
 * between two forecasts before the field is made.
 */
CHUTE_API int chute_grib_valid_time(const char *path, double *valid_s, char *errbuf, size_t errbuf_size);

/** A chute_wind_field_fn: user is the chute_grib_field. */
CHUTE_API int chute_grib_field_wind(void *user, double x_m, double y_m, double z_m, double t_s, double wind_m_s[3]);
/**
 * A chute_wind_field_geo_fn (since libchute_grib 1.3) for chute_wind_set_mean_field_geo: the
 * same field sampled at the given latitude and longitude (x_m, y_m unused), so that a
 * simulation with a geographic origin reads the forecast where the body is on the ellipsoid.
 */
CHUTE_API int chute_grib_field_wind_geo(void *user, double lat_deg, double lon_deg, double x_m, double y_m,
                                        double z_m, double t_s, double wind_m_s[3]);
/**
 * A chute_wind_field_reason_fn for chute_wind_set_mean_field_reason (since libchute_grib 1.1):
 * where the position is (latitude, longitude) and the latitudes and longitudes the grid
 * covers, when it lies outside the grid ("the body left the GRIB2 grid of f.grib2 at ...").
 */
CHUTE_API void chute_grib_field_reason(void *user, double x_m, double y_m, double z_m, double t_s, char *buf,
                                       size_t size);

/** "ecCodes 2.28.0": the decoder this component was built with. */
CHUTE_API const char *chute_grib_decoder_version(void);

#ifdef __cplusplus
}
#endif
#endif
