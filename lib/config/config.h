/*
 * The tool's configuration: everything a run needs, as plain resolved values.
 *
 * config_default() fills it with reference case P (taken from the library's own case-P
 * handles) and the library's defaults of its numerical settings (chute_param_get_info), so
 * the tool and the library never disagree; config_load() then overrides whatever a YAML
 * file gives, key by key as the schema (schema.h) says. Every key read from the file is remembered with its
 * line and column, so that errors found later (by the library's setters) can still name
 * file:line:column and the key.
 */
#ifndef CLI_CONFIG_H
#define CLI_CONFIG_H
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <chute/chute.h>

#define CFG_MAX_NUMBERS 16   /* longest plain list of numbers (outputs.radii_m) */
/* Largest |x|, |y| of the release and the target, m: any projected coordinate (Web Mercator
 * reaches 2e7 m), and far from overflow in the statistics (|x|^2 is summed). */
#define CFG_MAX_HORIZONTAL_M 1e8
/* Default of release.max_range_m (docs/reliability.md, "CLI: values"): the farthest a
 * target or a zone may be from the release. sim.time_limit_s (3600 s) at the largest
 * plausible wind (150 m/s, lib/mc/plausible.c) is 540 km of drift; 1000 km is nearly twice that. */
#define CFG_DEFAULT_MAX_RANGE_M 1e6

/* A short list of numbers. */
typedef struct cfg_numbers {
    size_t n;
    double v[CFG_MAX_NUMBERS];
} cfg_numbers;

/* A list of points [x, y, z]. */
typedef struct cfg_points {
    size_t n;
    double (*p)[3];
} cfg_points;

/* A piecewise-linear table: n rows, up to 4 value columns (NULL when absent). */
typedef struct cfg_table {
    size_t n;
    double *x;
    double *col[4];
} cfg_table;

#include "weather_cfg.h" /* cfg_weather (needs cfg_table, above) */
#include "deploy_cfg.h"  /* cfg_deploy (needs cfg_numbers, above) */
#include "plan_cfg.h"    /* cfg_plan: drop zones, release point (needs cfg_table) */

typedef enum cfg_coef_source { CFG_COEF_VARIANT, CFG_COEF_INLINE, CFG_COEF_CSV, CFG_COEF_PURE_DRAG } cfg_coef_source;

typedef struct cfg_line {
    size_t attach;            /* payload attach point index (bridles only) */
    double length_m, stiffness_N_m, damping_N_s_m;
    cfg_table law;            /* optional extension_m -> tension_N table (n = 0: linear) */
} cfg_line;

typedef struct cfg_input {
    int distribution;         /* chute_distribution */
    double a, b;              /* normal: mean, sd; uniform: low, high */
} cfg_input;

typedef enum cfg_mean_kind { CFG_MEAN_CONSTANT, CFG_MEAN_TABLE } cfg_mean_kind;

typedef struct cli_config {
    char *path;               /* config file as given; NULL for the built-in default */
    char *dir;                /* its directory, for relative paths ("." for the default) */

    struct {
        int variant;          /* 1..3: T1..T3 */
        double mass_kg, inertia[9], diameter_m, cp_offset_m, riser_attach_m[3];
        double added_lateral, added_axial;
        cfg_coef_source coef_source;
        char *coef_csv;       /* resolved path when coef_source == CFG_COEF_CSV */
        cfg_table coef;       /* alpha_deg -> c_t, c_n (always filled) */
        double tilt_deg[2];   /* initial tilt about +x, +y through the riser attach point */
        /* The drag-area shorthand (canopy_cfg.c): C_D S0 and C_D as given (NaN: not), the
         * factor the table is scaled by so that C_T(0) S0 = C_D S0, and case P's canopy the
         * derived sizes are scaled from. */
        double drag_area_m2, c_d, coef_scale;
        int diameter_derived;
        double ref_mass_kg, ref_inertia[9], ref_diameter_m, ref_cp_offset_m, ref_riser_attach_m[3];
    } canopy;

    struct {
        double mass_kg, inertia[9], c_d, area_m2;
        cfg_table coef;       /* optional tangent/normal table (n = 0: pure drag) */
        double coef_area_m2;  /* reference area of that table (set from area_m2 when not given) */
        cfg_points attach;    /* bridle attach points, body frame */
    } payload;

    struct {
        size_t nbridles;
        cfg_line *bridles;
        cfg_line riser;
        double confluence_mass_kg;
        double force_tol_N, max_stretch; /* simulation settings (chute_sim_set_solver, _set_max_stretch) */
        int max_iterations;
    } network;

    struct {
        int model;            /* chute_atmosphere_model */
        double density_kg_m3, temperature_K, pressure_Pa;
        cfg_table table;      /* altitude -> density, pressure, temperature (last two optional) */
        char *table_csv;
    } atmosphere;

    struct {
        cfg_mean_kind mean_kind;
        double mean_m_s[3];
        cfg_table mean_table; /* altitude -> east, north, up */
        char *mean_csv;
        double mean_scale;
        int gust_mode;        /* chute_gust_mode */
        double psi_m_s, zone_thickness_m, z_top_m, azimuth_deg;
    } wind;

    size_t ninputs;           /* chute_mc_input_count() of the library linked */
    cfg_input *inputs;        /* indexed by chute_mc_input */

    struct {
        char **hgt;           /* terrain.hgt: tiles or directories of them, resolved */
        size_t nhgt;
        char **geotiff;       /* terrain.geotiff: GDAL rasters or directories of them, resolved */
        size_t ngeotiff;
        int void_rule;        /* chute_terrain_void */
    } terrain;

    struct {
        double position_m[3], velocity_m_s[3];
        double ground_altitude_m;
        int has_geo;
        double latitude_deg, longitude_deg;
        /* As planners give the release (release_cfg.c resolves them into position_m and
         * velocity_m_s; the airspeed's wind is added when the model is built). */
        double altitude_ft, height_agl_m, height_agl_ft;
        double heading_deg;          /* NaN: not given */
        int heading_magnetic;        /* release.heading_reference: magnetic */
        double declination_deg;      /* magnetic declination, east positive: true = magnetic + declination */
        double ground_speed_m_s, ground_speed_kt, airspeed_m_s, airspeed_kt, vertical_speed_m_s;
        int airspeed;                /* velocity_m_s holds the air-relative velocity: add the wind at build */
        double max_range_m;   /* release.max_range_m: targets and zones farther away are refused */
    } release;

    struct {
        double x_m, y_m;
        int from_geo;         /* given as latitude/longitude */
        double latitude_deg, longitude_deg;
        size_t zone;          /* target.zone: the zone whose centroid is the target */
        int from_zone;        /* the target is a zone's centroid (given, or the default with zones) */
    } target;

    double gravity_m_s2, step_s, time_limit_s;
    int model;                /* chute_model: 6dof (0, the default) or 3dof */
    int integrator;           /* chute_integrator of the 6-DOF model: rk4 (0, the default) or rosenbrock */
    uint64_t max_steps;
    size_t samples;
    uint64_t seed;
    int threads;

    struct {
        char *dir;
        int plots;            /* write SVG plots */
        double record_interval_s;
        size_t convergence_points;
        cfg_numbers radii_m;
    } outputs;

    cfg_weather weather;      /* profile, ensemble, wind uncertainty, atmosphere of the day (weather_cfg.h) */
    cfg_deploy deploy;        /* stages, inflation, reefing, drogue, step control (deploy_cfg.h) */
    cfg_plan plan;            /* drop zones and the release-point solver (plan_cfg.h) */

    /* Where each key was read: "payload.mass_kg" -> line, column (1-based); option: the
     * command-line option that set it instead ("--threads"), or NULL. */
    size_t nmarks, capmarks;
    struct cfg_mark { char *key; int line, column; const char *option; } *marks;

    /* Where this config's messages go (config_msg): NULL is stderr, as the tool prints them;
     * libchute_config keeps them in its handle instead (lib/config), since a library may not
     * print. Per config, so two handles never share one. */
    void (*sink)(void *user, const char *text);
    void *sink_user;
} cli_config;

/* Case-P defaults (canopy T1, 3-D gust psi 8, 1000 samples, seed 1). 0 or -1 (out of memory). */
int config_default(cli_config *cfg);
/* The same, with the messages going to sink (NULL: stderr) from the start. */
int config_default_to(cli_config *cfg, void (*sink)(void *user, const char *text), void *user);
/* Reads a YAML file over the defaults. 0, or -1 after printing errors to stderr. */
int config_load(cli_config *cfg, const char *path);
void config_free(cli_config *cfg);
/*
 * Overrides one key after the file (config_set.c): key a dotted path ("wind.gust.psi_m_s"),
 * value YAML flow text ("4", "[0, 0, 1500]"), checked as the file's keys are, every message
 * naming label ("--set wind.gust.psi_m_s=-1"). 0, or -1 after telling the sink (cfg may then
 * hold part of the value: reload it to go on).
 */
int config_set(cli_config *cfg, const char *key, const char *value, const char *label);
/*
 * After the last override: the rules between keys that separate overrides may each
 * complete (release.heading_deg and a speed), which config_set alone leaves for now.
 * 0, or -1 after telling the sink.
 */
int config_overrides_done(cli_config *cfg);

/* Prints "file:line:col: key: message" (or "file: key: message" for a key not in the file). */
void config_error(const cli_config *cfg, const char *key, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
/* The same, at the place where the key `where` was read (for a rule between keys). */
void config_error_at(const cli_config *cfg, const char *where, const char *key, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
/* Text for the config's message sink (stderr unless a sink is set); pieces may be sent one by
 * one, every message ends with a newline. cfg may be NULL (stderr). */
void config_msg(const cli_config *cfg, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
void config_vmsg(const cli_config *cfg, const char *fmt, va_list ap);
/* The file's name for messages ("(built-in default)" without a file). */
const char *config_name(const cli_config *cfg);

/* Case-P canopy variant name "T1".."T3". */
const char *config_variant_name(int variant);
/* "2d", "3d", "none". */
const char *config_gust_name(int mode);

/* Key marks: config_yaml.c records where each key was read; messages look them up, and the
 * rules between keys ask whether a key was given at all. */
int config_add_mark(cli_config *cfg, const char *key, int line, int column);
/* The key was set by a command-line option ("--threads", "--set k=v"; copied): later messages about it name the option. */
int config_add_option_mark(cli_config *cfg, const char *key, const char *option);
const struct cfg_mark *config_find_mark(const cli_config *cfg, const char *key);

/* Table helpers shared with the builders. */
int cfg_table_alloc(cfg_table *t, size_t n, int ncols);
void cfg_table_free(cfg_table *t);

/* Switches the canopy to built-in case-P variant 1..3 (coefficients only). 0 or -1. */
int config_set_variant(cli_config *cfg, int variant);

/* One-line description for plot titles: "canopy T1, 3-D gust psi 8 m/s". */
void config_describe(const cli_config *cfg, char *buf, size_t size);

#endif
