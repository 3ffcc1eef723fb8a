/*
 * The config schema: every key of the YAML config, one row each (see schema.h), and the
 * queries on it. Keys appear here in the order the "known keys here" messages, `chute
 * config-keys` and the resolved config (summary.json's "config") list them.
 *
 * Adding a key is one row here plus the code that uses its value. For a number the wind
 * sampler takes, say wind.gust.decay_m:
 *
 *   1. config.h: its storage, a field of cli_config (double decay_m in the wind struct);
 *   2. here, in its table's rows, where it should appear:
 *        {.path = "wind.gust.decay_m", .type = CFG_NUMBER, GT(0), AT(wind.decay_m), INIT(100),
 *         .doc = "e-folding height of the gusts above z_top_m, m"},
 *      AT() says where the value lives; the bounds (GT, GE, IN, OPEN) are checked when it is
 *      read; INIT() is the tool's default (LIB("sim.name") instead takes the library's setting,
 *      its default and bounds); .def is the default as text when it is no plain value;
 *   3. its use: build.c (or weather_build.c, deploy_build.c) hands it to the library's setter
 *      and names the key when the setter refuses it;
 *   4. docs/cli.md: a line in the key table of its section (cli_dockeys checks it is there,
 *      with this row's default and bounds).
 *
 * Nothing else: reading the YAML, --set, `chute config-keys`, the defaults and the resolved
 * config JSON walk these rows. A key that the JSON shows only in some configurations, or in a
 * shape of its own, says so with DUMP() (schema.h, cfg_dump); an input that is resolved into
 * other keys (release.altitude_ft into release.position_m) is DUMP(NONE).
 */
#include "schema.h"
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "config_rules.h"
#include "weather_rules.h"
#include "deploy_rules.h"
#include "plan_rules.h"
#include "terrain_cfg.h"
#include "numlocale.h" /* numbers in the C locale whatever the caller's */

/* Shorthands for the rows. */
#define AT(f) .has_offset = 1, .base = CFG_IN_CONFIG, .offset = offsetof(cli_config, f)
#define ITEM(f) .has_offset = 1, .base = CFG_IN_ITEM, .offset = offsetof(cfg_line, f)
#define GT(x) .bounds = {CFG_GT, (x), 0}
#define GE(x) .bounds = {CFG_GE, (x), 0}
#define IN(lo, hi) .bounds = {CFG_GE | CFG_LE, (lo), (hi)}
#define OPEN(lo, hi) .bounds = {CFG_GT | CFG_LT, (lo), (hi)}
#define LIB(name) .setting = (name)
#define MEMBER(f) .has_offset = 1, .base = CFG_IN_ITEM, .offset = offsetof(cfg_source, f)
#define ZONE(f) .has_offset = 1, .base = CFG_IN_ITEM, .offset = offsetof(cfg_zone, f)
/* A list: its items' pointer, their number and type. */
#define LIST(f, nf, T) .has_offset = 1, .base = CFG_IN_CONFIG, .offset = offsetof(cli_config, f), \
                       .count_offset = offsetof(cli_config, nf), .item_size = sizeof(T)
/* The tool's own default: a value, or (INITS) a list of numbers. */
#define INIT(v) .has_init = 1, .init = (v)
#define INITS(...) .has_init = 1, .init_v = (const double[]){__VA_ARGS__}, \
                   .init_n = sizeof((const double[]){__VA_ARGS__}) / sizeof(double)
/* How the resolved config shows it (schema.h, cfg_dump). */
#define DUMP(how) .dump = CFG_DUMP_##how
/* The six triggers of a deployment stage ("drogue", CFG_STAGE_DROGUE): give one (a group). */
#define TRIGGERS(stage, S)                                                                                                       \
    {.path = "deployment." stage ".time_s", .type = CFG_NUMBER, GE(0), AT(deploy.trigger[S][0]),                                 \
     .group = "trigger", DUMP(IF_GIVEN), .def = "", .doc = "time since release, s"},                                             \
    {.path = "deployment." stage ".after_previous_s", .type = CFG_NUMBER, GE(0), AT(deploy.trigger[S][1]),                       \
     .group = "trigger", DUMP(IF_GIVEN), .def = "", .doc = "time since the previous stage (or release), s"},                     \
    {.path = "deployment." stage ".altitude_m", .type = CFG_NUMBER, AT(deploy.trigger[S][2]), .group = "trigger",                \
     DUMP(IF_GIVEN), .def = "", .doc = "payload mass centre descending to this altitude (above z = 0), m"},                      \
    {.path = "deployment." stage ".height_m", .type = CFG_NUMBER, GT(0), AT(deploy.trigger[S][3]),                               \
     .group = "trigger", DUMP(IF_GIVEN), .def = "", .doc = "payload mass centre descending to this height above the ground, m"}, \
    {.path = "deployment." stage ".dynamic_pressure_Pa", .type = CFG_NUMBER, GT(0), AT(deploy.trigger[S][4]),                    \
     .group = "trigger", DUMP(IF_GIVEN), .def = "", .doc = "payload dynamic pressure falling to this value, Pa"},                \
    {.path = "deployment." stage ".speed_m_s", .type = CFG_NUMBER, GT(0), AT(deploy.trigger[S][5]),                              \
     .group = "trigger", DUMP(IF_GIVEN), .def = "", .doc = "payload air speed falling to this value, m/s"}

static const cfg_choice void_rules[] = {{"refuse", CHUTE_TERRAIN_VOID_REFUSE}, {"fill", CHUTE_TERRAIN_VOID_FILL}, {NULL, 0}};
static const cfg_choice variants[] = {{"T1", 1}, {"T2", 2}, {"T3", 3}, {NULL, 0}};
static const cfg_choice models[] = {{"us1976", CHUTE_ATMOSPHERE_US1976},
                                    {"constant", CHUTE_ATMOSPHERE_CONSTANT},
                                    {"table", CHUTE_ATMOSPHERE_TABLE},
                                    {"profile", CHUTE_ATMOSPHERE_PROFILE},
                                    {NULL, 0}};
static const cfg_choice row_columns[] = {{"direction_speed", CFG_ROWS_DIRECTION_SPEED}, {"u_v", CFG_ROWS_U_V},
                                         {NULL, 0}};
static const cfg_choice gust_modes[] = {{"2d", CHUTE_GUST_2D}, {"3d", CHUTE_GUST_3D}, {"none", CHUTE_GUST_NONE},
                                        {NULL, 0}};

static const cfg_choice turb_models[] = {{"none", CHUTE_TURBULENCE_NONE}, {"dryden", CHUTE_TURBULENCE_DRYDEN},
                                         {"von_karman", CHUTE_TURBULENCE_VON_KARMAN}, {NULL, 0}};
static const cfg_choice turb_severities[] = {{"none", 0}, {"light", 1}, {"moderate", 2}, {"severe", 3}, {NULL, 0}};

static const cfg_choice carp_aims[] = {{"mean", CARP_AIM_MEAN}, {"max_p", CARP_AIM_MAX_P}, {NULL, 0}};
static const cfg_choice carp_points[] = {{"target", CARP_POINT_TARGET}, {"zone", CARP_POINT_ZONE}, {NULL, 0}};
static const cfg_choice heading_refs[] = {{"true", 0}, {"magnetic", 1}, {NULL, 0}};
static const cfg_choice plausibility[] = {{"earth", CHUTE_PLAUSIBILITY_EARTH}, {"off", CHUTE_PLAUSIBILITY_OFF},
                                           {NULL, 0}};
static const cfg_choice sim_models[] = {{"6dof", CHUTE_MODEL_6DOF}, {"3dof", CHUTE_MODEL_3DOF}, {NULL, 0}};
static const cfg_choice sim_integrators[] = {
    {"rk4", CHUTE_INTEGRATOR_RK4}, {"rosenbrock", CHUTE_INTEGRATOR_ROSENBROCK}, {NULL, 0}};

static const cfg_key rows[] = {
    {.path = "", .type = CFG_TABLE, .check = rule_check_file, .doc = "the whole file"},

    {.path = "canopy", .type = CFG_TABLE, .doc = "the canopy: a 6-DOF rigid body with added mass and C_T, C_N tables"},
    {.path = "canopy.variant", .type = CFG_ENUM, .choices = variants, AT(canopy.variant), .apply = rule_canopy_variant,
     .group = "coefficients", DUMP(VARIANT), .doc = "built-in case-P coefficient table (T1 stable, T2 pure drag, T3 trim at 20 deg)"},
    {.path = "canopy.coefficients_csv", .type = CFG_PATH, .apply = rule_canopy_csv, .group = "coefficients",
     AT(canopy.coef_csv), .doc = "C_T, C_N table file with header alpha_deg,c_t,c_n"},
    {.path = "canopy.mass_kg", .type = CFG_NUMBER, GT(0), AT(canopy.mass_kg), .doc = "canopy and suspension lines, kg"},
    {.path = "canopy.inertia_kg_m2", .type = CFG_INERTIA, AT(canopy.inertia),
     .doc = "inertia about the mass centre in body axes, symmetric positive definite"},
    {.path = "canopy.diameter_m", .type = CFG_NUMBER, GT(0), AT(canopy.diameter_m),
     .doc = "constructed diameter D0; S0 = pi D0^2 / 4"},
    {.path = "canopy.drag_area_m2", .type = CFG_NUMBER, GT(0), AT(canopy.drag_area_m2), .def = "",
     DUMP(DRAG_AREA), INIT(NAN), .doc = "C_D S0, m^2: scales the table (with diameter_m) or gives D0 = sqrt(4 C_D S0 / (pi C_T(0))), and then "
            "mass, inertia and geometry scaled from case P's canopy unless given"},
    {.path = "canopy.c_d", .type = CFG_NUMBER, GT(0), AT(canopy.c_d), .group = "coefficients", .def = "",
     DUMP(IF_SET), INIT(NAN), .doc = "a pure-drag canopy: C_T = c_d cos alpha, C_N = c_d sin alpha (T2's shape)"},
    {.path = "canopy.cp_offset_m", .type = CFG_NUMBER, AT(canopy.cp_offset_m),
     .doc = "centre of pressure above the mass centre along +z_b (toward the apex)"},
    {.path = "canopy.riser_attach_m", .type = CFG_VEC, .len = 3, AT(canopy.riser_attach_m),
     .doc = "end of the suspension lines, canopy body frame"},
    {.path = "canopy.added_mass", .type = CFG_TABLE, .doc = "added-mass factors on pi D0^3 rho / 12 (Eq. 4: 1, 0)"},
    {.path = "canopy.added_mass.lateral", .type = CFG_NUMBER, GE(0), AT(canopy.added_lateral),
     .doc = "factor of the lateral (body x, y) added mass"},
    {.path = "canopy.added_mass.axial", .type = CFG_NUMBER, GE(0), AT(canopy.added_axial),
     .doc = "factor of the axial (body z) added mass"},
    {.path = "canopy.tilt_deg", .type = CFG_VEC, .len = 2, AT(canopy.tilt_deg),
     .doc = "initial canopy tilt about +x, +y through its riser attach point"},
    {.path = "canopy.coefficients", .type = CFG_ROWS, .len = 3, .len_max = 3, .shape = "[alpha_deg, c_t, c_n]",
     AT(canopy.coef), .apply = rule_canopy_coefficients, .group = "coefficients", .def = "the variant's",
     .doc = "inline C_T, C_N table: alpha from 0, strictly increasing, within [0, 180]"},

    {.path = "payload", .type = CFG_TABLE, .check = rule_check_payload, .doc = "the payload: a 6-DOF rigid body"},
    {.path = "payload.mass_kg", .type = CFG_NUMBER, GT(0), AT(payload.mass_kg), .doc = "payload mass, kg"},
    {.path = "payload.inertia_kg_m2", .type = CFG_INERTIA, AT(payload.inertia),
     .doc = "inertia about the mass centre in body axes, symmetric positive definite"},
    {.path = "payload.drag", .type = CFG_TABLE, DUMP(IF_PAYLOAD_DRAG), .doc = "pure drag along the relative wind, at the mass centre"},
    {.path = "payload.drag.c_d", .type = CFG_NUMBER, GE(0), AT(payload.c_d), .doc = "drag coefficient"},
    {.path = "payload.drag.area_m2", .type = CFG_NUMBER, GE(0), AT(payload.area_m2), .doc = "reference area, m^2"},
    {.path = "payload.coefficients", .type = CFG_TABLE, .check = rule_check_payload_coefficients,
     DUMP(IF_PAYLOAD_TABLE), .doc = "tangent/normal table instead of pure drag (axis -z_b)"},
    {.path = "payload.coefficients.area_m2", .type = CFG_NUMBER, GE(0), AT(payload.coef_area_m2),
     .def = "payload.drag.area_m2", .doc = "reference area of the table, m^2"},
    {.path = "payload.coefficients.table", .type = CFG_ROWS, .len = 3, .len_max = 3, .shape = "[alpha_deg, c_t, c_n]",
     AT(payload.coef), .doc = "rows [alpha_deg, c_t, c_n], rules as for the canopy's"},
    {.path = "payload.attach_points_m", .type = CFG_POINTS, AT(payload.attach),
     .doc = "bridle attach points, payload body frame; replaces the whole list"},

    {.path = "network", .type = CFG_TABLE, .doc = "the bridles, the riser and the confluence point"},
    {.path = "network.bridles", .type = CFG_LIST, .apply = rule_bridles, .def = "case P's 4",
     LIST(network.bridles, network.nbridles, cfg_line), .doc = "list of bridles; replaces the whole list; a bridle's keys left out are case P's"},
    {.path = "network.bridles[i].attach", .type = CFG_SIZE, IN(0, 1000000), ITEM(attach), .def = "i",
     .doc = "payload attach point"},
    {.path = "network.bridles[i].length_m", .type = CFG_NUMBER, GT(0), ITEM(length_m), .doc = "unstretched length"},
    {.path = "network.bridles[i].stiffness_N_m", .type = CFG_NUMBER, GT(0), ITEM(stiffness_N_m),
     .doc = "linear stiffness"},
    {.path = "network.bridles[i].damping_N_s_m", .type = CFG_NUMBER, GE(0), ITEM(damping_N_s_m), .doc = "damping"},
    {.path = "network.bridles[i].law", .type = CFG_ROWS, .len = 2, .len_max = 2, .shape = "[extension_m, tension_N]",
     ITEM(law), DUMP(IF_SET), .doc = "stiffness table instead of the linear law: first row [0, 0], extrapolated with the last slope"},
    {.path = "network.riser", .type = CFG_TABLE, .doc = "the riser, from the confluence point to the canopy"},
    {.path = "network.riser.length_m", .type = CFG_NUMBER, GT(0), AT(network.riser.length_m),
     .doc = "unstretched length"},
    {.path = "network.riser.stiffness_N_m", .type = CFG_NUMBER, GT(0), AT(network.riser.stiffness_N_m),
     .doc = "linear stiffness"},
    {.path = "network.riser.damping_N_s_m", .type = CFG_NUMBER, GE(0), AT(network.riser.damping_N_s_m),
     .doc = "damping"},
    {.path = "network.riser.law", .type = CFG_ROWS, .len = 2, .len_max = 2, .shape = "[extension_m, tension_N]",
     AT(network.riser.law), DUMP(IF_SET), .doc = "stiffness table instead of the linear law, as for a bridle"},
    {.path = "network.confluence_mass_kg", .type = CFG_NUMBER, GE(0), AT(network.confluence_mass_kg),
     .doc = "0 = massless confluence point (force balance by Newton); > 0 = a point mass"},
    {.path = "network.solver", .type = CFG_TABLE, .doc = "Newton solver of the massless confluence point"},
    {.path = "network.solver.force_tol_N", .type = CFG_NUMBER, LIB("sim.solver_force_tol_N"),
     AT(network.force_tol_N), .doc = "force tolerance, N"},
    {.path = "network.solver.max_iterations", .type = CFG_INT, LIB("sim.solver_max_iterations"),
     AT(network.max_iterations), .doc = "most Newton iterations per solve"},
    {.path = "network.max_stretch", .type = CFG_NUMBER, LIB("sim.max_stretch"), AT(network.max_stretch),
     .doc = "a line longer than this times its length means the run diverged"},

    {.path = "atmosphere", .type = CFG_TABLE, .check = rule_check_atmosphere, .doc = "the atmosphere model"},
    {.path = "atmosphere.model", .type = CFG_ENUM, .choices = models, AT(atmosphere.model),
     INIT(CHUTE_ATMOSPHERE_US1976), .doc = "may be left out when the keys below make it plain"},
    {.path = "atmosphere.density_kg_m3", .type = CFG_NUMBER, GE(0), AT(atmosphere.density_kg_m3),
     DUMP(IF_CONSTANT), INIT(1.225), .doc = "model constant only"},
    {.path = "atmosphere.temperature_K", .type = CFG_NUMBER, GT(0), AT(atmosphere.temperature_K),
     DUMP(IF_CONSTANT), INIT(288.15), .doc = "model constant only"},
    {.path = "atmosphere.pressure_Pa", .type = CFG_NUMBER, GE(0), AT(atmosphere.pressure_Pa),
     DUMP(IF_CONSTANT), INIT(101325.0), .doc = "model constant only"},
    {.path = "atmosphere.table_csv", .type = CFG_PATH, .apply = rule_atmosphere_csv, .group = "table",
     AT(atmosphere.table_csv), DUMP(IF_TABLE), .doc = "the table as a file with header altitude_m,density_kg_m3[,pressure_Pa,temperature_K]"},
    {.path = "atmosphere.table", .type = CFG_ROWS, .len = 2, .len_max = 4,
     .shape = "[altitude_m, density_kg_m3] or [altitude_m, density_kg_m3, pressure_Pa, temperature_K]",
     AT(atmosphere.table), .apply = rule_atmosphere_table, .group = "table",
     DUMP(IF_TABLE), .doc = "model table only: altitude strictly increasing; without pressure, temperature: US1976's"},
    {.path = "atmosphere.temperature_offset_K", .type = CFG_NUMBER, IN(-100, 100), AT(weather.temperature_offset_K),
     DUMP(IF_US1976), .doc = "model us1976 only: a hot (+) or cold (-) day, standard pressure, gas-law density"},

    {.path = "wind", .type = CFG_TABLE, .doc = "mean wind and gusts"},
    {.path = "wind.mean", .type = CFG_WIND_MEAN, .apply = rule_wind_mean, .def = "[0, 0, 0]",
     .doc = "mean wind: constant, rows in altitude, or {csv: file with header altitude_m,east_m_s,north_m_s[,up_m_s]}"},
    {.path = "wind.mean_scale", .type = CFG_NUMBER, AT(wind.mean_scale), .doc = "factor on the mean wind"},
    {.path = "wind.gust", .type = CFG_TABLE, .doc = "zoned random gusts (the paper's Eqs. 29, 30)"},
    {.path = "wind.gust.mode", .type = CFG_ENUM, .choices = gust_modes, AT(wind.gust_mode),
     .doc = "2d: along the azimuth (Eq. 29); 3d: random direction (Eq. 30)"},
    {.path = "wind.gust.psi_m_s", .type = CFG_NUMBER, GE(0), AT(wind.psi_m_s),
     .doc = "gust magnitude: zone j blows psi (phi_j - 0.5)"},
    {.path = "wind.gust.zone_thickness_m", .type = CFG_NUMBER, GT(0), AT(wind.zone_thickness_m),
     .doc = "zone thickness d_l"},
    {.path = "wind.gust.z_top_m", .type = CFG_NUMBER, AT(wind.z_top_m),
     .doc = "top of the zones, above the ground; zone 0 holds above it"},
    {.path = "wind.gust.azimuth_deg", .type = CFG_NUMBER, AT(wind.azimuth_deg),
     .doc = "direction of the 2-D gust, clockwise from north (90 = east)"},
    {.path = "wind.gust.extend_to_release", .type = CFG_BOOL, AT(weather.extend_gusts),
     .doc = "a release above z_top_m raises z_top_m by whole zones instead of being refused"},
    {.path = "wind.direction_offset_deg", .type = CFG_NUMBER, IN(-360, 360), AT(weather.direction_offset_deg),
     .doc = "the mean wind turned clockwise (a wind from 270 becomes one from 270 + offset)"},
    {.path = "wind.speed_factor", .type = CFG_NUMBER, IN(0, 100), AT(weather.speed_factor),
     INIT(1), .doc = "factor on the horizontal mean wind speed"},
    {.path = "wind.perturbation", .type = CFG_TABLE,
     .doc = "altitude-correlated random wind, drawn per sample (first-order autoregressive in altitude)"},
    {.path = "wind.perturbation.sd_m_s", .type = CFG_NUMBER, IN(0, 100), AT(weather.pert_sd_m_s),
     .doc = "standard deviation of each horizontal component, m/s (0 = none)"},
    {.path = "wind.perturbation.correlation_length_m", .type = CFG_NUMBER, GE(0), AT(weather.pert_correlation_m),
     .doc = "correlation exp(-lag / length); 0 = independent nodes"},
    {.path = "wind.perturbation.spacing_m", .type = CFG_NUMBER, GE(0.1), AT(weather.pert_spacing_m),
     INIT(25), .doc = "altitude between nodes, linear in between"},
    {.path = "wind.turbulence", .type = CFG_TABLE,
     DUMP(IF_TURBULENCE), .doc = "continuous turbulence (MIL-F-8785C Dryden or von Karman), a frozen field of altitude drawn per sample"},
    {.path = "wind.turbulence.model", .type = CFG_ENUM, .choices = turb_models, AT(weather.turb_model),
     .doc = "the spectrum: dryden or von_karman (none = off)"},
    {.path = "wind.turbulence.severity", .type = CFG_ENUM, .choices = turb_severities, AT(weather.turb_severity),
     DUMP(IF_SET), .doc = "light (W20 15 kt, exceedance 1e-2), moderate (30 kt, 1e-3), severe (45 kt, 1e-5); "
            "w20_m_s and exceedance override"},
    {.path = "wind.turbulence.w20_m_s", .type = CFG_NUMBER, IN(0, 100), AT(weather.turb_w20_m_s),
     .def = "7.71667 (15 kt), or the severity's",
     DUMP(IF_SET), INIT(NAN), .doc = "mean wind at 20 ft: the low-altitude intensities (sigma_w = 0.1 W20)"},
    {.path = "wind.turbulence.exceedance", .type = CFG_NUMBER, IN(1e-6, 0.2), AT(weather.turb_exceedance),
     .def = "0.01, or the severity's",
     DUMP(IF_SET), INIT(NAN), .doc = "probability of exceedance of the medium/high-altitude intensity (above 2000 ft)"},
    {.path = "wind.turbulence.sigma_horizontal_m_s", .type = CFG_NUMBER, IN(0, 100), AT(weather.turb_sigma_h),
     .def = "the standard's laws", DUMP(IF_SET), INIT(NAN), .doc = "constant intensity of each horizontal component instead of the laws"},
    {.path = "wind.turbulence.sigma_vertical_m_s", .type = CFG_NUMBER, IN(0, 100), AT(weather.turb_sigma_v),
     .def = "the standard's laws", DUMP(IF_SET), INIT(NAN), .doc = "constant intensity of the vertical component"},
    {.path = "wind.turbulence.length_horizontal_m", .type = CFG_NUMBER, IN(0.1, 1e5), AT(weather.turb_len_h),
     .def = "the standard's laws", DUMP(IF_SET), INIT(NAN), .doc = "constant scale L of the horizontal components"},
    {.path = "wind.turbulence.length_vertical_m", .type = CFG_NUMBER, IN(0.1, 1e5), AT(weather.turb_len_v),
     .def = "the standard's laws", DUMP(IF_SET), INIT(NAN), .doc = "constant scale L of the vertical component"},
    {.path = "wind.turbulence.factor", .type = CFG_NUMBER, IN(0, 100), AT(weather.turb_factor),
     .doc = "factor on every intensity"},
    {.path = "wind.turbulence.spacing_m", .type = CFG_NUMBER, IN(0.01, 1000), AT(weather.turb_spacing_m),
     .doc = "altitude between the field's nodes, linear in between"},

    {.path = "profile", .type = CFG_TABLE, .check = rule_check_profile,
     DUMP(IF_PROFILE), .doc = "a measured or forecast profile: the mean wind and, with atmosphere.model: profile, the atmosphere"},
    {.path = "profile.csv", .type = CFG_PATH, .apply = rule_profile_source, .group = "source",
     AT(weather.profile.kind), DUMP(SOURCE), .doc = "CSV whose header names each column's unit (height_ft_msl, direction_from_deg, speed_kt, ...)"},
    {.path = "profile.wyoming", .type = CFG_PATH, .apply = rule_profile_source, .group = "source",
     AT(weather.profile.kind), DUMP(SOURCE), .doc = "University of Wyoming TEXT:LIST sounding (the text of the page)"},
    {.path = "profile.igra2", .type = CFG_PATH, .apply = rule_profile_source, .group = "source",
     AT(weather.profile.kind), DUMP(SOURCE), .doc = "IGRA 2 station data file (one sounding of it: profile.date)"},
    {.path = "profile.grib", .type = CFG_PATH, .apply = rule_profile_source, .group = "source",
     AT(weather.profile.kind), DUMP(SOURCE), .doc = "GRIB2 pressure-level forecast (UGRD, VGRD, HGT, TMP); needs a build with ecCodes"},
    {.path = "profile.date", .type = CFG_VEC, .len = 4, AT(weather.profile.date), .def = "the first sounding",
     DUMP(SOURCE_DATE), .doc = "IGRA 2: [year, month, day, hour UTC] of the sounding"},
    {.path = "profile.rows", .type = CFG_ROWS, .len = 3, .len_max = 3, .shape = "[height, direction, speed] or [height, u, v]",
     AT(weather.rows), .apply = rule_profile_rows, .group = "source", DUMP(IF_ROWS), .doc = "inline levels in profile.units"},
    {.path = "profile.row_columns", .type = CFG_ENUM, .choices = row_columns, AT(weather.row_columns),
     DUMP(IF_ROWS), .doc = "what profile.rows hold: direction_speed or u_v"},
    {.path = "profile.units", .type = CFG_TABLE, .doc = "units of the rows, and of CSV columns whose header names none"},
    {.path = "profile.units.height", .type = CFG_STRING, .apply = rule_profile_unit, AT(weather.units[0]), .def = "", DUMP(UNIT), .doc = "m, ft"},
    {.path = "profile.units.height_reference", .type = CFG_STRING, .apply = rule_profile_unit, AT(weather.units[1]), .def = "",
     DUMP(UNIT), .doc = "msl, agl (above profile.ground_altitude_m)"},
    {.path = "profile.units.speed", .type = CFG_STRING, .apply = rule_profile_unit, AT(weather.units[2]), .def = "", DUMP(UNIT), .doc = "m/s, kt, km/h, mph"},
    {.path = "profile.units.direction", .type = CFG_STRING, .apply = rule_profile_unit, AT(weather.units[3]), .def = "",
     DUMP(UNIT), .doc = "from (meteorological), to"},
    {.path = "profile.units.temperature", .type = CFG_STRING, .apply = rule_profile_unit, AT(weather.units[4]), .def = "", DUMP(UNIT), .doc = "K, C, F"},
    {.path = "profile.units.pressure", .type = CFG_STRING, .apply = rule_profile_unit, AT(weather.units[5]), .def = "", DUMP(UNIT), .doc = "Pa, hPa, inHg"},
    {.path = "profile.units.dewpoint", .type = CFG_STRING, .apply = rule_profile_unit, AT(weather.units[6]), .def = "", DUMP(UNIT), .doc = "K, C, F"},
    {.path = "profile.ground_altitude_m", .type = CFG_NUMBER, AT(weather.ground_altitude_m),
     .def = "release.ground_altitude_m", INIT(NAN), .doc = "what agl heights are above"},
    {.path = "profile.latitude_deg", .type = CFG_NUMBER, IN(-90, 90), AT(weather.latitude_deg),
     .def = "release.latitude_deg", DUMP(IF_GRIB), INIT(NAN), .doc = "GRIB2: where the profile is taken (bilinear between grid nodes)"},
    {.path = "profile.longitude_deg", .type = CFG_NUMBER, IN(-180, 360), AT(weather.longitude_deg),
     .def = "release.longitude_deg", DUMP(IF_GRIB), INIT(NAN), .doc = "GRIB2: where the profile is taken"},
    {.path = "profile.grib_next", .type = CFG_PATH, .apply = rule_profile_grib_next,
     AT(weather.grib_next), DUMP(IF_GRIB), .doc = "GRIB2: the next forecast time, for a wind linear in time between the two"},
    {.path = "profile.time_fraction", .type = CFG_NUMBER, IN(0, 1), AT(weather.time_fraction),
     DUMP(IF_GRIB), .doc = "GRIB2: the release time, 0 = profile.grib's validity time, 1 = profile.grib_next's"},
    {.path = "profile.grib_3d", .type = CFG_BOOL, AT(weather.grib_3d),
     DUMP(IF_GRIB), .doc = "GRIB2: the wind as the forecast's 3-D field (varies with the body's position; with profile.grib_next "
            "also in time along the descent), not the profile at a point"},
    {.path = "profile.wind", .type = CFG_BOOL, .apply = rule_profile_wind, AT(weather.wind_key),
     DUMP(PROFILE_WIND), INIT(1), .doc = "take the mean wind from the profile (false: only its atmosphere)"},
    {.path = "profile.plausibility", .type = CFG_ENUM, .choices = plausibility, AT(weather.plausibility),
     .def = "earth", DUMP(IF_SET), .doc = "earth: refuse weather the Earth cannot have (docs/reliability.md); off: only T, p > 0 (a planet)"},

    {.path = "ensemble", .type = CFG_LIST, .apply = rule_ensemble, .def = "none",
     LIST(weather.members, weather.nmembers, cfg_source), DUMP(IF_SET), .doc = "wind ensemble: each Monte Carlo sample takes one member's wind as its mean"},
    {.path = "ensemble[i].csv", .type = CFG_PATH, .apply = rule_profile_source, .group = "source",
     MEMBER(kind), DUMP(SOURCE), .doc = "a member as a CSV profile"},
    {.path = "ensemble[i].wyoming", .type = CFG_PATH, .apply = rule_profile_source, .group = "source",
     MEMBER(kind), DUMP(SOURCE), .doc = "a member as a Wyoming sounding"},
    {.path = "ensemble[i].igra2", .type = CFG_PATH, .apply = rule_profile_source, .group = "source",
     MEMBER(kind), DUMP(SOURCE), .doc = "a member as an IGRA 2 sounding"},
    {.path = "ensemble[i].date", .type = CFG_VEC, .len = 4, MEMBER(date), .def = "the first sounding",
     DUMP(SOURCE_DATE), .doc = "IGRA 2 member: [year, month, day, hour UTC]"},
    {.path = "ensemble[i].weight", .type = CFG_NUMBER, GE(0), MEMBER(weight), .def = "1",
     .doc = "relative probability of the member"},

    {.path = "uncertain", .type = CFG_TABLE, .doc = "inputs drawn per sample besides the gusts"},
    {.path = "uncertain.*", .type = CFG_DIST, .apply = rule_input, .def = "none",
     AT(inputs), .doc = "an uncertain input of the library (chute_mc_input_name)"},

    {.path = "release", .type = CFG_TABLE, .check = rule_check_release, .doc = "the release point and velocity"},
    {.path = "release.position_m", .type = CFG_VEC, .len = 3, AT(release.position_m), .group = "position",
     .doc = "payload mass centre at release"},
    {.path = "release.altitude_m", .type = CFG_NUMBER, AT(release.position_m[2]), .group = "position",
     DUMP(NONE), .doc = "the z of position_m alone"},
    {.path = "release.altitude_ft", .type = CFG_NUMBER, AT(release.altitude_ft), .group = "position", .def = "",
     DUMP(NONE), .doc = "release altitude above mean sea level in feet (instead of altitude_m)"},
    {.path = "release.height_agl_m", .type = CFG_NUMBER, GT(0), AT(release.height_agl_m), .group = "position", .def = "",
     DUMP(NONE), .doc = "release height above release.ground_altitude_m, metres"},
    {.path = "release.height_agl_ft", .type = CFG_NUMBER, GT(0), AT(release.height_agl_ft), .group = "position", .def = "",
     DUMP(NONE), .doc = "release height above release.ground_altitude_m, feet"},
    {.path = "release.velocity_m_s", .type = CFG_VEC, .len = 3, AT(release.velocity_m_s), .group = "velocity",
     .doc = "velocity of both bodies at release"},
    {.path = "release.ground_speed_m_s", .type = CFG_NUMBER, IN(0, 1000), AT(release.ground_speed_m_s),
     .group = "velocity", .def = "", DUMP(NONE), .doc = "with heading_deg: the release's speed over the ground, m/s"},
    {.path = "release.ground_speed_kt", .type = CFG_NUMBER, IN(0, 2000), AT(release.ground_speed_kt),
     .group = "velocity", .def = "", DUMP(NONE), .doc = "with heading_deg: the release's speed over the ground, knots"},
    {.path = "release.airspeed_m_s", .type = CFG_NUMBER, IN(0, 1000), AT(release.airspeed_m_s), .group = "velocity",
     .def = "", DUMP(NONE), .doc = "with heading_deg: true airspeed, m/s; the mean wind at the release point is added"},
    {.path = "release.airspeed_kt", .type = CFG_NUMBER, IN(0, 2000), AT(release.airspeed_kt), .group = "velocity",
     .def = "", DUMP(NONE), .doc = "with heading_deg: true airspeed, knots; the mean wind at the release point is added"},
    {.path = "release.vertical_speed_m_s", .type = CFG_NUMBER, IN(-1000, 1000), AT(release.vertical_speed_m_s),
     DUMP(NONE), .doc = "with a speed: the release's vertical velocity, up positive"},
    {.path = "release.ground_altitude_m", .type = CFG_NUMBER, AT(release.ground_altitude_m),
     .doc = "landing = the payload mass centre reaching it; bottom of the gust zones"},
    {.path = "release.latitude_deg", .type = CFG_NUMBER, .def = "", OPEN(-89, 89), AT(release.latitude_deg),
     DUMP(IF_RELEASE_GEO), .doc = "WGS84 latitude of the release point (targets and zones in its tangent plane: |latitude| < 89)"},
    {.path = "release.longitude_deg", .type = CFG_NUMBER, .def = "", IN(-180, 180), AT(release.longitude_deg),
     DUMP(IF_RELEASE_GEO), .doc = "WGS84 longitude of the release point"},
    {.path = "release.heading_deg", .type = CFG_NUMBER, IN(-360, 360), AT(release.heading_deg), .def = "",
     DUMP(HEADING), INIT(NAN), .doc = "with a speed: the aircraft's heading, clockwise from north (true unless heading_reference: magnetic); "
            "track over the ground with ground_speed, heading through the air with airspeed"},
    {.path = "release.heading_reference", .type = CFG_ENUM, .choices = heading_refs, AT(release.heading_magnetic),
     DUMP(NONE), .doc = "north of release.heading_deg and carp.heading_deg: true or magnetic (then magnetic_declination_deg)"},
    {.path = "release.magnetic_declination_deg", .type = CFG_NUMBER, IN(-180, 180), AT(release.declination_deg),
     DUMP(NONE), .doc = "magnetic declination at the site, east positive: true heading = magnetic heading + declination"},
    {.path = "release.max_range_m", .type = CFG_NUMBER, IN(1, 2.1e7), AT(release.max_range_m),
     DUMP(NONE), INIT(CFG_DEFAULT_MAX_RANGE_M), .doc = "a target or zone vertex farther from the release is refused (a typing error: [lon, lat] for [lat, lon]); raise it to allow one"},

    {.path = "terrain", .type = CFG_TABLE, DUMP(NONE), .doc = "land on a DEM instead of the constant ground altitude"},
    {.path = "terrain.hgt", .type = CFG_PATH, .apply = rule_terrain_hgt, .def = "none",
     .doc = "SRTM/NASADEM .hgt tiles: a file, a directory (its *.hgt) or a list of them; placed by release.latitude_deg/longitude_deg"},
    {.path = "terrain.geotiff", .type = CFG_PATH, .apply = rule_terrain_geotiff, .def = "none",
     .doc = "GeoTIFF DEMs (any raster GDAL reads, geographic, north-up: Copernicus GLO-30, USGS 3DEP): a file, a directory (its *.tif, *.tiff) or a list; needs the GDAL component"},
    {.path = "terrain.void", .type = CFG_ENUM, .choices = void_rules, AT(terrain.void_rule), .def = "refuse",
     .doc = "refuse, fill (inverse-distance mean of the nearest valid samples along the row and column): .hgt voids and GeoTIFF no-data alike"},

    {.path = "target", .type = CFG_TABLE, .check = rule_check_target,
     .doc = "point the CEP and the fractions within radii are measured from"},
    /* Within CFG_MAX_HORIZONTAL_M (config.h), as the release's x, y. */
    {.path = "target.x_m", .type = CFG_NUMBER, IN(-CFG_MAX_HORIZONTAL_M, CFG_MAX_HORIZONTAL_M), AT(target.x_m),
     .def = "release x", .doc = "east"},
    {.path = "target.y_m", .type = CFG_NUMBER, IN(-CFG_MAX_HORIZONTAL_M, CFG_MAX_HORIZONTAL_M), AT(target.y_m),
     .def = "release y", .doc = "north"},
    {.path = "target.latitude_deg", .type = CFG_NUMBER, .def = "", OPEN(-89, 89), AT(target.latitude_deg),
     DUMP(IF_TARGET_GEO), .doc = "instead of x_m, y_m, with a geographic release"},
    {.path = "target.longitude_deg", .type = CFG_NUMBER, .def = "", IN(-180, 180), AT(target.longitude_deg),
     DUMP(IF_TARGET_GEO), .doc = "instead of x_m, y_m, with a geographic release"},
    {.path = "target.zone", .type = CFG_SIZE, IN(0, 1000000), AT(target.zone), .def = "0 when zones are given",
     DUMP(TARGET_ZONE), .doc = "instead of a point: the centroid of zones[zone]; with zones and no target key, zone 0's"},

    {.path = "deployment", .type = CFG_TABLE, .check = rule_check_deployment,
     DUMP(IF_GIVEN), .doc = "stages of the descent (docs/model.md, Stages); without it the canopy is fully open at release"},
    {.path = "deployment.drogue", .type = CFG_TABLE, .check = rule_check_drogue,
     DUMP(IF_STAGE), .doc = "a drogue: a drag area pulling at a payload point, released at the deploy (or line stretch)"},
    {.path = "deployment.drogue.cd_area_m2", .type = CFG_NUMBER, GT(0), AT(deploy.drogue_cd_area_m2), .def = "",
     .group = "drag", .doc = "drag area C_D S of the drogue, m^2"},
    {.path = "deployment.drogue.c_d", .type = CFG_NUMBER, GT(0), AT(deploy.drogue_c_d), .group = "drag", .def = "",
     DUMP(NONE), .doc = "instead of cd_area_m2: the drogue's drag coefficient, with diameter_m"},
    {.path = "deployment.drogue.diameter_m", .type = CFG_NUMBER, GT(0), AT(deploy.drogue_diameter_m), .def = "",
     DUMP(NONE), .doc = "with c_d: the drogue's nominal diameter, m (C_D S = c_d pi d^2 / 4)"},
    {.path = "deployment.drogue.fill_time_s", .type = CFG_NUMBER, GE(0), AT(deploy.drogue_fill_time_s),
     .doc = "the drag area grows linearly over this time, s (0: at once)"},
    {.path = "deployment.drogue.attach_m", .type = CFG_VEC, .len = 3, AT(deploy.drogue_attach_m),
     .doc = "where its line pulls, payload body frame"},
    TRIGGERS("drogue", CFG_STAGE_DROGUE),
    {.path = "deployment.deploy", .type = CFG_TABLE, .check = rule_check_deploy,
     DUMP(IF_STAGE), .doc = "the main's deployment begins: the drogue is released (optional: else at line stretch)"},
    TRIGGERS("deploy", CFG_STAGE_DEPLOY),
    {.path = "deployment.line_stretch", .type = CFG_TABLE, .check = rule_check_line_stretch,
     DUMP(IF_STAGE), .doc = "the canopy body is laid out at the end of the lines behind the payload and starts to fill"},
    TRIGGERS("line_stretch", CFG_STAGE_LINE_STRETCH),
    {.path = "deployment.inflation", .type = CFG_TABLE,
     .doc = "the fill from line stretch: S/S0 = (t / t_f)^exponent; without it the canopy opens at once"},
    {.path = "deployment.inflation.fill_time_s", .type = CFG_NUMBER, GT(0), AT(deploy.fill_time_s), .group = "fill", .def = "",
     DUMP(FILL), .doc = "fill time t_f, s"},
    {.path = "deployment.inflation.fill_distance", .type = CFG_NUMBER, GT(0), AT(deploy.fill_distance), .def = "",
     .group = "fill", DUMP(IF_GIVEN), .doc = "Knacke's fill distance n: t_f = n D0 / v at line stretch"},
    {.path = "deployment.inflation.exponent", .type = CFG_NUMBER, OPEN(0, 100), AT(deploy.exponent),
     INIT(1), .doc = "shape exponent of the drag-area growth (1 linear, 2 quadratic)"},
    {.path = "deployment.reefing", .type = CFG_TABLE, .check = rule_check_reefing,
     DUMP(IF_REEFING), .doc = "reefing stages: hold each fraction until its disreef, then fill to the next (1 after the last)"},
    {.path = "deployment.reefing.fractions", .type = CFG_NUMBERS, .bounds = {CFG_GT | CFG_LE, 0, 1},
     AT(deploy.reef_fraction), .doc = "reefed area fractions S/S0, non-decreasing, in (0, 1]"},
    {.path = "deployment.reefing.fill_times_s", .type = CFG_NUMBERS, GT(0), AT(deploy.reef_fill_time_s),
     .doc = "fill time after each disreef, s"},
    {.path = "deployment.reefing.disreef_after_s", .type = CFG_NUMBERS, GE(0), AT(deploy.reef_after_s),
     .doc = "each disreef this long after the previous stage (the line stretch, then the last disreef), s"},

    {.path = "model", .type = CFG_ENUM, .choices = sim_models, AT(model), .def = "6dof",
     .doc = "6dof: two rigid bodies and the lines; 3dof: one point mass, adaptive step (docs/model.md)"},
    {.path = "integrator", .type = CFG_ENUM, .choices = sim_integrators, AT(integrator), .def = "rk4",
     DUMP(IF_GIVEN), .doc = "6dof only. rk4: classical RK4 at step_s; rosenbrock: L-stable ROS34PW2 with error control, "
            "step_s its grid (docs/model.md, Rosenbrock-W integrator)"},
    {.path = "gravity_m_s2", .type = CFG_NUMBER, LIB("sim.gravity_m_s2"), AT(gravity_m_s2), .doc = "gravity"},
    {.path = "step_s", .type = CFG_NUMBER, LIB("sim.step_s"), AT(step_s), .apply = rule_step, .def = "auto",
     DUMP(STEP), .doc = "RK4 step, s, or auto: the stable step of the stiffest line mode, capped at the library's default "
            "(docs/model.md, Step control)"},
    {.path = "step_retries", .type = CFG_INT, IN(0, 30), AT(deploy.retries),
     INIT(3), .doc = "a diverging sample runs again at half the step, up to this many times"},
    {.path = "time_limit_s", .type = CFG_NUMBER, LIB("sim.time_limit_s"), AT(time_limit_s),
     .doc = "a sample that has not landed by then fails with time_limit"},
    {.path = "max_steps", .type = CFG_U64, LIB("sim.max_steps"), AT(max_steps),
     .doc = "most steps one descent may take: time_limit_s / step_s above it is refused"},
    {.path = "samples", .type = CFG_SIZE, LIB("mc.samples"), AT(samples), .doc = "Monte Carlo samples"},
    {.path = "seed", .type = CFG_U64, LIB("mc.seed"), AT(seed), .doc = "master seed"},
    {.path = "threads", .type = CFG_INT, LIB("mc.threads"), AT(threads), .doc = "worker threads, 0 = all processors"},

    {.path = "outputs", .type = CFG_TABLE, .doc = "what the tool writes"},
    {.path = "outputs.dir", .type = CFG_STRING, AT(outputs.dir), .def = "chute-out",
     DUMP(NONE), .doc = "output directory, relative to the working directory (--out overrides)"},
    {.path = "outputs.plots", .type = CFG_BOOL, AT(outputs.plots), INIT(1), .doc = "write the SVG plots"},
    {.path = "outputs.record_interval_s", .type = CFG_NUMBER, GT(0), AT(outputs.record_interval_s),
     INIT(0.05), .doc = "trajectory rows of chute sim (rounded to whole steps)"},
    {.path = "outputs.convergence_points", .type = CFG_SIZE, IN(2, 100000), AT(outputs.convergence_points),
     INIT(60), .doc = "rows of convergence.csv (log-spaced N)"},
    {.path = "outputs.radii_m", .type = CFG_NUMBERS, GT(0), AT(outputs.radii_m),
     INITS(10, 25, 50, 100, 200), .doc = "radii about the target for the fractions in summary.json"},

    /* Mission planning: plan_cfg.c. */
    {.path = "zones", .type = CFG_LIST, .apply = rule_zones, .def = "none",
     LIST(plan.zones, plan.nzones, cfg_zone), DUMP(IF_SET), .doc = "drop zones: polygons (concave allowed); P(landing inside) with its 95 % Wilson interval"},
    {.path = "zones[i].name", .type = CFG_STRING, ZONE(name), .def = "zone i", DUMP(ZONE_NAME), .doc = "name for the outputs"},
    {.path = "zones[i].points_m", .type = CFG_ROWS, .len = 2, .len_max = 2, .shape = "[x_m, y_m]", ZONE(points_m),
     .group = "points", .def = "", DUMP(ZONE_POINTS), .doc = "vertices east, north in metres (at least 3, any orientation)"},
    {.path = "zones[i].points_deg", .type = CFG_ROWS, .len = 2, .len_max = 2, .shape = "[latitude_deg, longitude_deg]",
     ZONE(points_deg), .group = "points", .def = "", DUMP(NONE), .doc = "vertices as WGS84 latitude, longitude (needs a geographic release)"},
    {.path = "carp", .type = CFG_TABLE, .check = rule_check_carp,
     DUMP(IF_GIVEN), .doc = "chute carp: the computed air release point and the release window along the aircraft's track"},
    {.path = "carp.heading_deg", .type = CFG_NUMBER, IN(-360, 360), AT(plan.carp.heading_deg),
     .def = "release velocity's",
     INIT(NAN), .doc = "aircraft track, clockwise from north (true unless release.heading_reference: magnetic)"},
    {.path = "carp.ground_speed_m_s", .type = CFG_NUMBER, IN(0, 1000), AT(plan.carp.ground_speed_m_s),
     .group = "speed", .def = "release velocity's",
     INIT(NAN), .doc = "aircraft ground speed: the release velocity's horizontal part along the track (0: no times)"},
    {.path = "carp.ground_speed_kt", .type = CFG_NUMBER, IN(0, 2000), AT(plan.carp.ground_speed_kt),
     .group = "speed", .def = "", DUMP(NONE), INIT(NAN), .doc = "aircraft ground speed in knots"},
    {.path = "carp.threshold", .type = CFG_NUMBER, OPEN(0, 1), AT(plan.carp.threshold),
     INIT(0.9), .doc = "the release window is where P(in zone) >= threshold"},
    {.path = "carp.aim", .type = CFG_ENUM, .choices = carp_aims, AT(plan.carp.aim),
     INIT(CARP_AIM_MEAN), .doc = "mean: the mean landing on the aim point; max_p: the along-track point of highest P(in zone)"},
    {.path = "carp.aim_point", .type = CFG_ENUM, .choices = carp_points, AT(plan.carp.aim_point),
     .def = "target if given, else zone", INIT(-1), .doc = "target: the target key; zone: the centroid of carp.zone"},
    {.path = "carp.zone", .type = CFG_SIZE, IN(0, 1000000), AT(plan.carp.zone),
     .doc = "the zone (index into zones) of P and the window"},
    {.path = "carp.half_length_m", .type = CFG_NUMBER, OPEN(0, 1e6), AT(plan.carp.half_length_m),
     INIT(2000), .doc = "the along-track grid reaches this far before and after the CARP"},
    {.path = "carp.step_m", .type = CFG_NUMBER, OPEN(0, 1e5), AT(plan.carp.step_m), INIT(5), .doc = "along-track grid step"},
    {.path = "carp.max_iterations", .type = CFG_INT, IN(2, 100), AT(plan.carp.max_iterations),
     INIT(10), .doc = "most Monte Carlo runs of the fixed-point iteration when the wind varies in space"},
    {.path = "carp.tolerance_m", .type = CFG_NUMBER, GT(0), AT(plan.carp.tolerance_m),
     INIT(0.01), .doc = "the iteration stops when the mean landing is this close to the aim point"},
};

#define NROWS (sizeof rows / sizeof rows[0])

const cfg_key *schema_rows(size_t *n)
{
    *n = NROWS;
    return rows;
}

const cfg_key *schema_find(const char *path)
{
    for (size_t i = 0; i < NROWS; i++)
        if (strcmp(rows[i].path, path) == 0) return &rows[i];
    return NULL;
}

/* Length of the parent part of a path: "a.b.c" -> 3 ("a.b"), "a" -> 0. */
static size_t parent_len(const char *path)
{
    const char *dot = strrchr(path, '.');
    return dot ? (size_t)(dot - path) : 0;
}

static const char *last_part(const char *path)
{
    const char *dot = strrchr(path, '.');
    return dot ? dot + 1 : path;
}

static int is_child(const cfg_key *k, const char *parent)
{
    size_t n = parent_len(k->path), p = strlen(parent);
    return k->path[0] && n == p && strncmp(k->path, parent, n) == 0;
}

static int is_wildcard(const cfg_key *k) { return strcmp(last_part(k->path), "*") == 0; }

const char *schema_wildcard_name(const cfg_key *k, size_t i)
{
    /* "uncertain.*": the library's uncertain inputs, however many this library has. */
    if (strcmp(k->path, "uncertain.*") == 0)
        return i < (size_t)chute_mc_input_count() ? chute_mc_input_name((int)i) : NULL;
    return NULL;
}

const cfg_key *schema_child(const char *parent_path, const char *name)
{
    for (size_t i = 0; i < NROWS; i++) {
        const cfg_key *k = &rows[i];
        if (!is_child(k, parent_path)) continue;
        if (!is_wildcard(k)) {
            if (strcmp(last_part(k->path), name) == 0) return k;
            continue;
        }
        const char *s;
        for (size_t j = 0; (s = schema_wildcard_name(k, j)) != NULL; j++)
            if (strcmp(s, name) == 0) return k;
    }
    return NULL;
}

void schema_each_child(const char *parent_path, void (*fn)(void *user, const cfg_key *k, const char *name),
                       void *user)
{
    for (size_t i = 0; i < NROWS; i++) {
        const cfg_key *k = &rows[i];
        if (!is_child(k, parent_path)) continue;
        if (!is_wildcard(k)) {
            fn(user, k, last_part(k->path));
            continue;
        }
        const char *s;
        for (size_t j = 0; (s = schema_wildcard_name(k, j)) != NULL; j++) fn(user, k, s);
    }
}

int schema_param(const cfg_key *k)
{
    int p;
    if (!k->setting || chute_param_find(k->setting, &p) != CHUTE_OK) return -1;
    return p;
}

static int is_integer_type(cfg_type t) { return t == CFG_INT || t == CFG_SIZE || t == CFG_U64; }

cfg_bounds schema_bounds(const cfg_key *k)
{
    int p = schema_param(k);
    if (p < 0) return k->bounds;
    double lo, hi;
    int flags;
    chute_param_get_info(p, NULL, &lo, &hi, &flags);
    cfg_bounds b = {0, lo, hi};
    b.flags |= (flags & CHUTE_PARAM_MIN_EXCLUSIVE) ? CFG_GT : CFG_GE;
    b.flags |= (flags & CHUTE_PARAM_MAX_EXCLUSIVE) ? CFG_LT : CFG_LE;
    return b;
}

/* A number for messages: whole numbers in full (1099511627776, not 1.09951e+12). */
static void number_text(char *buf, size_t size, double v)
{
    if (v == floor(v) && fabs(v) < 1e18) chute_i_snprintf(buf, size, "%.0f", v);
    else chute_i_snprintf(buf, size, "%.15g", v);
}

void schema_bounds_text(const cfg_key *k, char *buf, size_t size)
{
    buf[0] = '\0';
    if (k->type == CFG_ENUM) {
        size_t used = 0;
        for (const cfg_choice *c = k->choices; c->name && used < size; c++)
            used += (size_t)snprintf(buf + used, size - used, "%s%s", c == k->choices ? "" : ", ", c->name);
        return;
    }
    cfg_bounds b = schema_bounds(k);
    if (!b.flags) return;
    char lo[32], hi[32];
    number_text(lo, sizeof lo, b.lo);
    number_text(hi, sizeof hi, b.hi);
    if (is_integer_type(k->type) && (b.flags & (CFG_LT | CFG_LE))) {
        /* Whole numbers: inclusive ends. 2^64 - 1 is not a double: print it exactly. */
        double l = (b.flags & CFG_GT) ? floor(b.lo) + 1 : ceil(b.lo);
        double h = (b.flags & CFG_LT) ? ceil(b.hi) - 1 : floor(b.hi);
        number_text(lo, sizeof lo, l);
        if (k->type == CFG_U64 && h >= 18446744073709551615.0) snprintf(hi, sizeof hi, "18446744073709551615");
        else number_text(hi, sizeof hi, h);
        snprintf(buf, size, "%s .. %s", lo, hi);
    } else if ((b.flags & (CFG_GT | CFG_GE)) && (b.flags & (CFG_LT | CFG_LE))) {
        snprintf(buf, size, "%c%s, %s%c", (b.flags & CFG_GT) ? '(' : '[', lo, hi, (b.flags & CFG_LT) ? ')' : ']');
    } else if (b.flags & (CFG_GT | CFG_GE)) {
        snprintf(buf, size, "%s %s", (b.flags & CFG_GT) ? ">" : ">=", lo);
    } else {
        snprintf(buf, size, "%s %s", (b.flags & CFG_LT) ? "<" : "<=", hi);
    }
    if (k->type == CFG_NUMBERS) {
        char each[96];
        snprintf(each, sizeof each, "each %s, at most %d", buf, CFG_MAX_NUMBERS);
        snprintf(buf, size, "%s", each);
    }
}

const char *schema_type_name(const cfg_key *k, char *buf, size_t size)
{
    switch (k->type) {
    case CFG_TABLE: return "table";
    case CFG_LIST: return "list of tables";
    case CFG_NUMBER: return "number";
    case CFG_INT:
    case CFG_SIZE:
    case CFG_U64: return "integer";
    case CFG_BOOL: return "bool";
    case CFG_STRING: return "string";
    case CFG_PATH: return "path";
    case CFG_ENUM: return "enum";
    case CFG_VEC: snprintf(buf, size, "vec%zu", k->len); return buf;
    case CFG_INERTIA: return "inertia (3 or 9 numbers)";
    case CFG_ROWS:
        if (k->len == k->len_max) snprintf(buf, size, "rows of %zu", k->len);
        else snprintf(buf, size, "rows of %zu to %zu", k->len, k->len_max);
        return buf;
    case CFG_POINTS: return "list of vec3";
    case CFG_NUMBERS: return "list of numbers";
    case CFG_DIST: return "distribution";
    case CFG_WIND_MEAN: return "vec3, rows of 3 to 4, or {csv: path}";
    }
    return "?";
}

void *schema_target(const cfg_key *k, cli_config *cfg, void *item)
{
    if (!k->has_offset) return NULL;
    char *base = k->base == CFG_IN_ITEM ? (char *)item : (char *)cfg;
    return base ? base + k->offset : NULL;
}

/* Appends "a, b, c" to buf (numbers separated by ", "). */
static void numbers_text(char *buf, size_t size, size_t n, const double *v)
{
    size_t used = strlen(buf);
    for (size_t i = 0; i < n && used < size; i++)
        used += (size_t)chute_i_snprintf(buf + used, size - used, "%s%.15g", i ? ", " : "", v[i]);
}

void schema_value_text(const cfg_key *k, const cli_config *cfg, char *buf, size_t size)
{
    buf[0] = '\0';
    if (k->def) {
        snprintf(buf, size, "%s", k->def);
        return;
    }
    /* A list item's keys default to case P's first bridle. */
    void *item = cfg->network.nbridles ? (void *)&cfg->network.bridles[0] : NULL;
    const void *t = schema_target(k, (cli_config *)cfg, item);
    if (!t) return;
    switch (k->type) {
    case CFG_NUMBER: chute_i_snprintf(buf, size, "%.15g", *(const double *)t); break;
    case CFG_INT: snprintf(buf, size, "%d", *(const int *)t); break;
    case CFG_SIZE: snprintf(buf, size, "%zu", *(const size_t *)t); break;
    case CFG_U64: snprintf(buf, size, "%llu", (unsigned long long)*(const uint64_t *)t); break;
    case CFG_BOOL: snprintf(buf, size, "%s", *(const int *)t ? "true" : "false"); break;
    case CFG_STRING: snprintf(buf, size, "%s", *(char *const *)t ? *(char *const *)t : ""); break;
    case CFG_ENUM:
        for (const cfg_choice *c = k->choices; c->name; c++)
            if (c->value == *(const int *)t) snprintf(buf, size, "%s", c->name);
        break;
    case CFG_VEC:
        snprintf(buf, size, "[");
        numbers_text(buf, size, k->len, t);
        strncat(buf, "]", size - strlen(buf) - 1);
        break;
    case CFG_INERTIA: {
        const double *m = t;
        int diagonal = m[1] == 0 && m[2] == 0 && m[3] == 0 && m[5] == 0 && m[6] == 0 && m[7] == 0;
        const double d[3] = {m[0], m[4], m[8]};
        snprintf(buf, size, "[");
        numbers_text(buf, size, diagonal ? 3 : 9, diagonal ? d : m);
        strncat(buf, "]", size - strlen(buf) - 1);
        break;
    }
    case CFG_ROWS: {
        const cfg_table *tab = t;
        if (tab->n) snprintf(buf, size, "%zu rows", tab->n);
        break;
    }
    case CFG_POINTS: {
        const cfg_points *p = t;
        snprintf(buf, size, "[");
        for (size_t i = 0; i < p->n; i++) {
            strncat(buf, i ? ", [" : "[", size - strlen(buf) - 1);
            numbers_text(buf, size, 3, p->p[i]);
            strncat(buf, "]", size - strlen(buf) - 1);
        }
        strncat(buf, "]", size - strlen(buf) - 1);
        break;
    }
    case CFG_NUMBERS: {
        const cfg_numbers *nv = t;
        snprintf(buf, size, "[");
        numbers_text(buf, size, nv->n, nv->v);
        strncat(buf, "]", size - strlen(buf) - 1);
        break;
    }
    default: break;
    }
}

/* The tool's own default of row k (INIT, INITS) into t. */
static void set_init(const cfg_key *k, void *t)
{
    double v = k->init;
    switch (k->type) {
    case CFG_NUMBER: *(double *)t = v; break;
    case CFG_INT:
    case CFG_BOOL:
    case CFG_ENUM: *(int *)t = (int)v; break;
    case CFG_SIZE: *(size_t *)t = (size_t)v; break;
    case CFG_U64: *(uint64_t *)t = (uint64_t)v; break;
    case CFG_NUMBERS: {
        cfg_numbers *nv = t;
        nv->n = k->init_n < CFG_MAX_NUMBERS ? k->init_n : CFG_MAX_NUMBERS;
        memcpy(nv->v, k->init_v, nv->n * sizeof *nv->v);
        break;
    }
    default: break;
    }
}

int schema_set_defaults(cli_config *cfg)
{
    for (size_t i = 0; i < NROWS; i++) {
        const cfg_key *k = &rows[i];
        if (k->has_init && k->base == CFG_IN_CONFIG && schema_target(k, cfg, NULL))
            set_init(k, schema_target(k, cfg, NULL));
        if (!k->setting) continue;
        int p = schema_param(k);
        double v;
        void *t = schema_target(k, cfg, NULL);
        if (p < 0 || !t || chute_param_get_info(p, &v, NULL, NULL, NULL) != CHUTE_OK) {
            config_msg(cfg, "chute: the library has no setting %s (key %s)\n", k->setting, k->path);
            return -1;
        }
        switch (k->type) {
        case CFG_NUMBER: *(double *)t = v; break;
        case CFG_INT: *(int *)t = (int)v; break;
        case CFG_SIZE: *(size_t *)t = (size_t)v; break;
        case CFG_U64: *(uint64_t *)t = v >= 18446744073709551615.0 ? UINT64_MAX : (uint64_t)v; break;
        default:
            config_msg(cfg, "chute: key %s: a library setting must be a number\n", k->path);
            return -1;
        }
    }
    return 0;
}
