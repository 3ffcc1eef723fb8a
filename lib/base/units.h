/*
 * Units and conventions of weather data (internal; docs/model.md, "Weather inputs").
 *
 * Every conversion here is exact to the definition of the unit: 1 ft = 0.3048 m,
 * 1 kt = 1852/3600 m/s, 1 mph = 0.44704 m/s, 1 km/h = 1/3.6 m/s, 1 inHg = 3386.389 Pa
 * (conventional inch of mercury), 1 hPa = 100 Pa, T(K) = T(C) + 273.15 = (T(F) - 32) 5/9 + 273.15.
 * A unit is always named by the data (file header or configuration), never guessed: an
 * unknown name is an error that names it and lists the known ones.
 */
#ifndef CHUTE_UNITS_H
#define CHUTE_UNITS_H
#include <stddef.h>

/* The quantities a profile column can have. */
typedef enum chute_i_quantity {
    CHUTE_I_Q_HEIGHT = 0,      /* m, ft */
    CHUTE_I_Q_REFERENCE,       /* msl, agl: what a height is measured from */
    CHUTE_I_Q_SPEED,           /* m/s, kt, km/h, mph */
    CHUTE_I_Q_DIRECTION,       /* from (meteorological), to */
    CHUTE_I_Q_TEMPERATURE,     /* K, C, F */
    CHUTE_I_Q_PRESSURE,        /* Pa, hPa, inHg */
    CHUTE_I_Q_DEWPOINT,        /* K, C, F */
    CHUTE_I_Q_COUNT
} chute_i_quantity;

/* Unit codes of each quantity (value of a units[] entry). -1 = not declared. */
enum { CHUTE_I_U_UNSET = -1 };
enum { CHUTE_I_M = 0, CHUTE_I_FT = 1 };
enum { CHUTE_I_MSL = 0, CHUTE_I_AGL = 1 };
enum { CHUTE_I_M_S = 0, CHUTE_I_KT = 1, CHUTE_I_KM_H = 2, CHUTE_I_MPH = 3 };
enum { CHUTE_I_FROM = 0, CHUTE_I_TO = 1 };
enum { CHUTE_I_K = 0, CHUTE_I_C = 1, CHUTE_I_F = 2 };
enum { CHUTE_I_PA = 0, CHUTE_I_HPA = 1, CHUTE_I_INHG = 2 };

/* "height", "height_reference", "speed", ...; NULL past the end. */
const char *chute_i_quantity_name(int q);
/* The quantity of a name; -1 if unknown. */
int chute_i_quantity_find(const char *name);
/* Unit code of `unit` for quantity q (spellings such as "m/s", "m_s", "kt", "knot"); -1 if unknown. */
int chute_i_unit_find(int q, const char *unit);
/* The canonical name of a unit code ("kt"), NULL if invalid. */
const char *chute_i_unit_name(int q, int unit);
/* "m, ft" etc., for messages. */
const char *chute_i_unit_list(int q);

/* To SI (m, m/s, K, Pa) from a value in unit u of quantity q (height, speed, temperature,
 * pressure, dewpoint). */
double chute_i_to_si(int q, int u, double v);
/* From SI to unit u. */
double chute_i_from_si(int q, int u, double v);

/*
 * Sine and cosine of an angle in degrees, exact at multiples of 90 degrees (so that a wind
 * from 270 deg has no 1e-16 north component).
 */
void chute_i_sincos_deg(double deg, double *s, double *c);
/*
 * East and north components (m/s) of a wind of speed s (m/s) whose direction is d degrees
 * clockwise from north, where the wind comes FROM (convention CHUTE_I_FROM) or blows TO:
 *   FROM: east = -s sin d, north = -s cos d;  TO: east = s sin d, north = s cos d.
 */
void chute_i_wind_components(int convention, double d_deg, double s, double *east, double *north);

/*
 * Geometric altitude (m) of a geopotential height H (geopotential metres), US 1976 eq. 18
 * inverted: z = r0 H / (r0 - H), r0 = 6356766 m. Soundings and forecasts give heights as
 * geopotential; the simulation's altitude is geometric.
 */
double chute_i_geometric_from_geopotential(double h);

/* Humidity and density (docs/model.md, "Density of moist air"). */
/* Saturation vapour pressure over water, Pa, at temperature t (K): Bolton (1980) eq. 10,
 * e_s = 611.2 exp(17.67 T_C / (T_C + 243.5)). */
double chute_i_saturation_vapour_pressure(double t_k);
/* Density of moist air, kg/m^3: rho = p / (R_d T_v), T_v = T / (1 - (e/p)(1 - eps)),
 * eps = 0.622, R_d = R* / M0 of US 1976 (so that dry air gives the standard's density). */
double chute_i_moist_density(double p_pa, double t_k, double e_pa);
#define CHUTE_I_R_DRY (8.31432 / 0.0289644)
#define CHUTE_I_EPSILON 0.622
#endif
