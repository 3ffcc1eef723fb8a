/*
 * libchute - wind: a mean profile V_m(z) plus zoned random gusts (paper Eqs. 23-30).
 *
 * Gust zones of thickness d_l are counted down from z_top: zone j covers
 * z_top - (j+1) d_l <= z < z_top - j d_l (j = 0 .. nzones-1, nzones = ceil((z_top - z_ground)/d_l)).
 * Above z_top zone 0 holds, below the last zone the last holds.
 *   2-D (Eq. 29): zone j blows psi (phi_j - 0.5) along the gust azimuth (default +x, east).
 *   3-D (Eq. 30): zone j blows psi (phi_j - 0.5) (cos 2 pi theta_j, sin 2 pi theta_j, 0).
 * phi_j, theta_j are uniform on [0, 1), drawn by the portable counter-based generator of
 * chute_random_uniform() from (seed, stream): the same seed gives the same zones everywhere.
 *
 * The mean wind is a constant, a table in altitude, or a user field: a callback of position
 * and time that a mission tool plugs in (its own forecast grid). The gusts add to any of them.
 */
#ifndef CHUTE_WIND_H
#define CHUTE_WIND_H
#include "common.h"
#ifdef __cplusplus
extern "C" {
#endif

typedef struct chute_wind chute_wind;

typedef enum chute_gust_mode {
    CHUTE_GUST_NONE = 0,
    CHUTE_GUST_2D = 2,
    CHUTE_GUST_3D = 3
} chute_gust_mode;

/** Kind of mean wind (chute_wind_get_mean_kind). */
typedef enum chute_mean_wind_kind {
    CHUTE_MEAN_WIND_CONSTANT = 0,
    CHUTE_MEAN_WIND_TABLE = 1,
    CHUTE_MEAN_WIND_FIELD = 2
} chute_mean_wind_kind;

/**
 * A user wind field: writes the mean wind (east, north, up; m/s) at inertial position
 * (x east, y north, z altitude; m) and time t (s) into wind[3]; returns 0, or non-zero when
 * it cannot (outside its grid, say): the simulation then stops with CHUTE_E_CALLBACK.
 * Thread contract: it may be called from several threads at once (every Monte Carlo worker
 * evaluates it), so it must not modify shared state without its own synchronisation. It is
 * called at every stage of every step: keep it fast.
 */
typedef int (*chute_wind_field_fn)(void *user, double x_m, double y_m, double z_m, double t_s, double wind_m_s[3]);

/** New calm wind: no mean wind, no gusts. */
CHUTE_API int chute_wind_create(chute_wind **out, char *errbuf, size_t errbuf_size);
/** Deep copy (a field's user pointer is copied, not what it points to). */
CHUTE_API int chute_wind_clone(const chute_wind *src, chute_wind **out, char *errbuf, size_t errbuf_size);
CHUTE_API void chute_wind_destroy(chute_wind *wind);
CHUTE_API const char *chute_wind_last_error(const chute_wind *wind);

/** Constant mean wind (east, north, up), m/s. Replaces any table or field. */
CHUTE_API int chute_wind_set_mean_constant(chute_wind *wind, const double velocity_m_s[3]);
/** The constant mean wind (CHUTE_E_STATE when the mean is a table or a field). */
CHUTE_API int chute_wind_get_mean_constant(const chute_wind *wind, double velocity_m_s[3]);
/**
 * Mean wind table: altitude (m, strictly increasing, n >= 1) to east, north, up (m/s; up may
 * be NULL for 0). Linear between rows, held constant beyond the ends.
 */
CHUTE_API int chute_wind_set_mean_table(chute_wind *wind, size_t n, const double *altitude_m,
                                        const double *east_m_s, const double *north_m_s, const double *up_m_s);
/** The mean wind table (CHUTE_E_STATE for another kind); array rules as in chute_canopy_get_coefficients. */
CHUTE_API int chute_wind_get_mean_table(const chute_wind *wind, size_t capacity, double *altitude_m, double *east_m_s,
                                        double *north_m_s, double *up_m_s, size_t *n);
/** User wind field as the mean wind (fn must not be NULL; user is passed back to it). */
CHUTE_API int chute_wind_set_mean_field(chute_wind *wind, chute_wind_field_fn fn, void *user);
/** The field and its user pointer (CHUTE_E_STATE for another kind). */
CHUTE_API int chute_wind_get_mean_field(const chute_wind *wind, chute_wind_field_fn *fn, void **user);
/**
 * Why a user wind field failed at a position (since 1.3): writes one sentence into buf
 * (size bytes, NUL-terminated), e.g. "the body left the forecast grid: ...", given the
 * field's user pointer and the position and time at which it returned non-zero. Called only
 * after a failure, from the thread that evaluated it; the same thread contract as the field.
 */
typedef void (*chute_wind_field_reason_fn)(void *user, double x_m, double y_m, double z_m, double t_s, char *buf,
                                           size_t size);
/**
 * Sets the reason function of the mean field (NULL: none): a simulation that stops because
 * the field failed (CHUTE_E_CALLBACK) adds its sentence to the message naming the body and
 * position. CHUTE_E_STATE when the mean wind is not a field; replacing the mean clears it.
 */
CHUTE_API int chute_wind_set_mean_field_reason(chute_wind *wind, chute_wind_field_reason_fn fn);
/**
 * A geographic wind field (since 1.3): the same as a chute_wind_field_fn, also given the
 * latitude and longitude (degrees, WGS84, longitude in [-180, 180]) of the evaluated point
 * on the payload's track (chute/geodesy.h: the track's last point moved along the chord to
 * the point), so that a field given on a latitude/longitude grid is sampled where the body
 * is on the ellipsoid rather than at a flat conversion of x and y.
 */
typedef int (*chute_wind_field_geo_fn)(void *user, double lat_deg, double lon_deg, double x_m, double y_m,
                                       double z_m, double t_s, double wind_m_s[3]);
/**
 * Gives the mean field a geographic variant (since 1.3; NULL: none), called with the field's
 * user pointer instead of the field by a simulation that has a geographic origin
 * (chute_sim_set_geo_origin) and a live track; without an origin, after the track stopped
 * near a pole, and in chute_wind_at the field itself is called, as before. CHUTE_E_STATE
 * when the mean wind is not a field; replacing the mean clears it.
 */
CHUTE_API int chute_wind_set_mean_field_geo(chute_wind *wind, chute_wind_field_geo_fn fn);
/** The geographic variant of the mean field (NULL when none); CHUTE_E_STATE for another kind. */
CHUTE_API int chute_wind_get_mean_field_geo(const chute_wind *wind, chute_wind_field_geo_fn *fn);
/** Which kind of mean wind is set (chute_mean_wind_kind). */
CHUTE_API int chute_wind_get_mean_kind(const chute_wind *wind, int *kind);
/** Factor on the mean wind (uncertain input), finite. Default 1. */
CHUTE_API int chute_wind_set_mean_scale(chute_wind *wind, double scale);
CHUTE_API int chute_wind_get_mean_scale(const chute_wind *wind, double *scale);

/**
 * Gust model: mode, magnitude psi >= 0 (m/s), zone thickness d_l > 0 (m), top of the zones
 * z_top (m), lowest altitude the zones must reach z_bottom < z_top (m, normally the ground).
 * Zone values are reset to calm until drawn or set.
 */
CHUTE_API int chute_wind_set_gust(chute_wind *wind, int mode, double psi_m_s, double zone_thickness_m,
                                  double z_top_m, double z_bottom_m);
CHUTE_API int chute_wind_get_gust(const chute_wind *wind, int *mode, double *psi_m_s, double *zone_thickness_m,
                                   double *z_top_m, double *z_bottom_m);
/** Azimuth of the 2-D gust, degrees clockwise from north (90 = east, the default). */
CHUTE_API int chute_wind_set_gust_azimuth(chute_wind *wind, double azimuth_deg);
CHUTE_API int chute_wind_get_gust_azimuth(const chute_wind *wind, double *azimuth_deg);
CHUTE_API int chute_wind_get_zone_count(const chute_wind *wind, size_t *count);
/** Draws every zone's phi (and theta) from (seed, stream). */
CHUTE_API int chute_wind_draw(chute_wind *wind, uint64_t seed, uint64_t stream);
/** Sets the gust velocity of zone j directly (east, north), m/s. */
CHUTE_API int chute_wind_set_zone(chute_wind *wind, size_t zone, double east_m_s, double north_m_s);
/** Gust velocity of zone j (east, north, up), m/s. */
CHUTE_API int chute_wind_get_zone(const chute_wind *wind, size_t zone, double velocity_m_s[3]);

/**
 * Total wind (mean x scale + gust) at an inertial position (x east, y north, z altitude; m)
 * and time t, m/s (east, north, up). A query: status only, several threads may call it.
 * CHUTE_E_CALLBACK when a user field failed.
 */
CHUTE_API int chute_wind_at(const chute_wind *wind, const double position_m[3], double time_s, double velocity_m_s[3]);

/**
 * Direction offset of the mean wind, degrees in [-360, 360] (uncertain input
 * wind_direction_offset_deg): the horizontal mean (east, north) is turned clockwise seen from
 * above, so a wind from 270 deg with +10 becomes a wind from 280 deg. Default 0.
 */
CHUTE_API int chute_wind_set_mean_direction_offset(chute_wind *wind, double offset_deg);
CHUTE_API int chute_wind_get_mean_direction_offset(const chute_wind *wind, double *offset_deg);
/** Factor on the horizontal mean wind speed, in [0, 100] (uncertain input wind_speed_factor). Default 1. */
CHUTE_API int chute_wind_set_mean_speed_factor(chute_wind *wind, double factor);
CHUTE_API int chute_wind_get_mean_speed_factor(const chute_wind *wind, double *factor);
/**
 * A vertical wind added to the mean's, m/s up, |up_m_s| <= 100 (uncertain input
 * wind_vertical_m_s; since 1.3): after the scale and the turn, at every height. Default 0.
 */
CHUTE_API int chute_wind_set_mean_vertical_offset(chute_wind *wind, double up_m_s);
CHUTE_API int chute_wind_get_mean_vertical_offset(const chute_wind *wind, double *up_m_s);
/**
 * Altitude-correlated random perturbation added to the wind (docs/model.md, "Wind
 * uncertainty"): on nodes every spacing_m from z_bottom_m up to (at least) z_top_m, each
 * horizontal component is a first-order autoregressive process in altitude with standard
 * deviation sd_m_s and correlation exp(-lag / correlation_length_m) (0: independent nodes),
 * linear between nodes and held beyond the ends. Drawn by chute_wind_draw (so per Monte Carlo
 * sample), on counters of the stream that the gust zones do not use; zero until drawn.
 * sd_m_s = 0 removes it. sd in [0, 100] m/s, spacing >= 0.1 m, at most 10^7 nodes.
 */
CHUTE_API int chute_wind_set_perturbation(chute_wind *wind, double sd_m_s, double correlation_length_m,
                                          double spacing_m, double z_bottom_m, double z_top_m);
CHUTE_API int chute_wind_get_perturbation(const chute_wind *wind, double *sd_m_s, double *correlation_length_m,
                                          double *spacing_m, double *z_bottom_m, double *z_top_m);

/* ---- 1.3: continuous turbulence (docs/model.md, "Continuous turbulence") ---- */

/** Spectrum of the continuous turbulence (chute_wind_set_turbulence). */
typedef enum chute_turbulence_model {
    CHUTE_TURBULENCE_NONE = 0,       /**< off (default) */
    CHUTE_TURBULENCE_DRYDEN = 1,     /**< MIL-F-8785C Dryden forms */
    CHUTE_TURBULENCE_VON_KARMAN = 2  /**< MIL-F-8785C von Karman forms */
} chute_turbulence_model;

/**
 * Continuous turbulence added to the wind: a frozen random field of altitude with three
 * components (east, north, up) on nodes every spacing_m from z_ground_m (the ground of the
 * altitude laws) up to (at least) z_top_m, linear between nodes and held beyond the ends.
 * Along altitude the vertical component has the longitudinal spectrum of its model and the
 * horizontal ones the lateral spectrum. Each component is generated exactly on the nodes
 * (sums of Ornstein-Uhlenbeck and second-order Dryden processes in a coordinate stretched by
 * the altitude-dependent scale); drawn by chute_wind_draw on counters the gusts and the
 * perturbation do not use; zero until drawn. The intensities and scales follow the
 * standard's laws (chute_wind_set_turbulence_standard, the default: W20 = 15 kt,
 * exceedance 1e-2) or constants (chute_wind_set_turbulence_scales). Gusts and a perturbation
 * may be set too: they add. model CHUTE_TURBULENCE_NONE removes it (the nodes are freed).
 * z_ground_m, z_top_m within the altitude limits, z_ground_m < z_top_m; spacing_m in
 * [0.01, 1000] m; at most 10^7 nodes. Defaults: ground 0 m, top 1100 m, spacing 1 m.
 */
CHUTE_API int chute_wind_set_turbulence(chute_wind *wind, int model, double z_ground_m, double z_top_m,
                                        double spacing_m);
CHUTE_API int chute_wind_get_turbulence(const chute_wind *wind, int *model, double *z_ground_m, double *z_top_m,
                                        double *spacing_m);
/**
 * The standard's altitude laws (MIL-F-8785C, MIL-HDBK-1797): below 1000 ft above z_ground
 * sigma_w = 0.1 W20, sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4, L_w = h,
 * L_u = L_v = h / (0.177 + 0.000823 h)^1.2 (h in ft, at least 10 ft); above 2000 ft the
 * intensity of probability of exceedance `exceedance` and L = 1750 ft (Dryden) or 2500 ft
 * (von Karman); linear in h between. w20_m_s in [0, 100] m/s (the mean wind at 20 ft;
 * light 15 kt, moderate 30 kt, severe 45 kt), exceedance in [1e-6, 0.2] (light 1e-2,
 * moderate 1e-3, severe 1e-5). Selects the standard laws.
 */
CHUTE_API int chute_wind_set_turbulence_standard(chute_wind *wind, double w20_m_s, double exceedance);
CHUTE_API int chute_wind_get_turbulence_standard(const chute_wind *wind, double *w20_m_s, double *exceedance);
/**
 * Constant intensities and scales instead of the standard's laws: sigma of each horizontal
 * component and of the vertical one (m/s, [0, 100]) and their scales L (m, [0.1, 10^5]).
 */
CHUTE_API int chute_wind_set_turbulence_scales(chute_wind *wind, double sigma_horizontal_m_s,
                                               double sigma_vertical_m_s, double length_horizontal_m,
                                               double length_vertical_m);
/** The constant scales; *constant is 1 when they are in use, 0 when the standard laws are. */
CHUTE_API int chute_wind_get_turbulence_scales(const chute_wind *wind, int *constant, double *sigma_horizontal_m_s,
                                               double *sigma_vertical_m_s, double *length_horizontal_m,
                                               double *length_vertical_m);
/** Factor on every turbulence intensity (uncertain input), in [0, 100]; applied when evaluated. Default 1. */
CHUTE_API int chute_wind_set_turbulence_factor(chute_wind *wind, double factor);
CHUTE_API int chute_wind_get_turbulence_factor(const chute_wind *wind, double *factor);
/**
 * The laws at altitude z_m: sigma (m/s) and L (m) of the east, north and up components,
 * the factor applied (the model's scales; CHUTE_E_STATE when the turbulence is off).
 */
CHUTE_API int chute_wind_turbulence_intensity(const chute_wind *wind, double z_m, double sigma_m_s[3],
                                              double length_m[3]);

/**
 * The library's portable random generator: a uniform double in [0, 1) that depends only on
 * (seed, stream, counter). It is SplitMix64's finaliser applied to a key built from the
 * three (docs/model.md gives the exact formula), so any language can reproduce it.
 */
CHUTE_API double chute_random_uniform(uint64_t seed, uint64_t stream, uint64_t counter);

/* The mean wind from a measured or forecast profile (chute_profile: weather.h). */
/**
 * Mean wind from the profile's wind levels (a table in altitude MSL: linear between levels,
 * held at the end values beyond the lowest and the highest level). CHUTE_E_STATE when the
 * profile has no wind levels.
 */
CHUTE_API int chute_wind_set_mean_profile(chute_wind *wind, const chute_profile *profile);

#ifdef __cplusplus
}
#endif
#endif
