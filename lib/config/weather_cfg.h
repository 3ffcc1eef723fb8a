/*
 * The weather keys of the config: a measured or forecast profile (`profile:`),
 * a wind ensemble (`ensemble:`), wind uncertainty (`wind.direction_offset_deg`,
 * `wind.speed_factor`, `wind.perturbation`), the gust-zone rail (`wind.gust.extend_to_release`)
 * and the atmosphere of the day (`atmosphere.temperature_offset_K`, `atmosphere.model: profile`).
 * The rows are in schema.c; their conversions and rules in weather_cfg.c; the handles they
 * change in weather_build.c. Included by config.h (after cfg_table), which embeds cfg_weather
 * in cli_config: include config.h, not this file.
 */
#ifndef CLI_WEATHER_CFG_H
#define CLI_WEATHER_CFG_H
#include <stddef.h>

/* Where a profile comes from. */
typedef enum cfg_source_kind {
    CFG_SRC_NONE = 0,
    CFG_SRC_CSV,
    CFG_SRC_WYOMING,
    CFG_SRC_IGRA2,
    CFG_SRC_GRIB,
    CFG_SRC_ROWS
} cfg_source_kind;

/* Columns of inline profile rows. */
typedef enum cfg_row_columns { CFG_ROWS_DIRECTION_SPEED = 0, CFG_ROWS_U_V = 1 } cfg_row_columns;

#define CFG_NQUANTITIES 7 /* height, height_reference, speed, direction, temperature, pressure, dewpoint */

/* One profile source: the `profile` table, or one item of `ensemble`. */
typedef struct cfg_source {
    int kind;             /* cfg_source_kind */
    char *path;           /* resolved file (NULL for rows) */
    double date[4];       /* IGRA 2: year, month, day, hour (year 0: the first sounding) */
    double weight;        /* ensemble member weight (default 1) */
    int has_weight;
} cfg_source;

typedef struct cfg_weather {
    cfg_source profile;
    cfg_table rows;       /* inline rows: height -> (direction, speed) or (u, v) */
    int row_columns;      /* cfg_row_columns */
    char units[CFG_NQUANTITIES][16]; /* as declared in profile.units ("" = not declared) */
    double ground_altitude_m;        /* profile.ground_altitude_m (AGL heights), else the release's */
    double latitude_deg, longitude_deg; /* GRIB point, else the release's */
    char *grib_next;      /* second forecast file */
    double time_fraction; /* 0 = the first file, 1 = grib_next */
    int no_wind;          /* profile.wind: false */
    int grib_3d;          /* profile.grib_3d: the forecast as a 3-D wind field */
    int plausibility;     /* profile.plausibility: CHUTE_PLAUSIBILITY_EARTH (default) or _OFF */
    int wind_key;         /* target of profile.wind (its value is in no_wind) */

    size_t nmembers;
    cfg_source *members;

    double direction_offset_deg, speed_factor;
    double pert_sd_m_s, pert_correlation_m, pert_spacing_m;
    /* wind.turbulence: model (chute_turbulence_model), severity (0 none = w20/exceedance),
     * the standard's W20 and exceedance, constant scales (NaN = not given: the standard laws),
     * factor, spacing; defaults from the library (weather_cfg_default) */
    int turb_model, turb_severity;
    double turb_w20_m_s, turb_exceedance, turb_sigma_h, turb_sigma_v, turb_len_h, turb_len_v, turb_factor,
        turb_spacing_m;
    int extend_gusts;     /* wind.gust.extend_to_release */
    double temperature_offset_K;
} cfg_weather;

/* The key of a source kind under profile (and an ensemble item): "csv", ... "rows"; NULL for none. */
const char *weather_source_name(int kind);
/* Names of the quantities in profile.units, in the library's order. */
extern const char *const weather_quantities[CFG_NQUANTITIES];
/* The defaults of the weather keys (speed factor 1, spacing 25 m, member weight 1, NaN = "the release's"). */
void weather_cfg_default(cfg_weather *w);
void weather_cfg_free(cfg_weather *w);

#endif
