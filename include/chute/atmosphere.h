/* libchute - atmosphere models. */
#ifndef CHUTE_ATMOSPHERE_H
#define CHUTE_ATMOSPHERE_H
#include "common.h"
#ifdef __cplusplus
extern "C" {
#endif

typedef struct chute_atmosphere chute_atmosphere;

typedef enum chute_atmosphere_model {
    CHUTE_ATMOSPHERE_US1976 = 0,   /**< U.S. Standard Atmosphere 1976, 0..86 km geometric (default) */
    CHUTE_ATMOSPHERE_CONSTANT = 1, /**< constant density (and pressure, temperature) */
    CHUTE_ATMOSPHERE_TABLE = 2,    /**< user table of altitude vs density (pressure, temperature) */
    CHUTE_ATMOSPHERE_PROFILE = 3   /**< levels of a sounding or forecast (chute_atmosphere_set_profile, weather.h) */
} chute_atmosphere_model;

/** New atmosphere, U.S. Standard Atmosphere 1976. Fails only when out of memory. */
CHUTE_API int chute_atmosphere_create(chute_atmosphere **out, char *errbuf, size_t errbuf_size);
/** Deep copy. */
CHUTE_API int chute_atmosphere_clone(const chute_atmosphere *src, chute_atmosphere **out, char *errbuf,
                                     size_t errbuf_size);
/** Frees the handle; NULL is accepted. */
CHUTE_API void chute_atmosphere_destroy(chute_atmosphere *atm);
/** Message of the last failed setter on this handle ("" after a success). Never NULL. */
CHUTE_API const char *chute_atmosphere_last_error(const chute_atmosphere *atm);

CHUTE_API int chute_atmosphere_set_us1976(chute_atmosphere *atm);
/** Constant atmosphere. density_kg_m3 >= 0 (0 = vacuum), temperature_K > 0, pressure_Pa >= 0. */
CHUTE_API int chute_atmosphere_set_constant(chute_atmosphere *atm, double density_kg_m3,
                                            double temperature_K, double pressure_Pa);
/**
 * Tabulated atmosphere, linear in altitude between rows, held constant beyond the ends.
 * altitude_m strictly increasing, n >= 2, density >= 0. pressure_Pa and temperature_K may
 * be NULL (then US1976 values at each altitude are used for them).
 */
CHUTE_API int chute_atmosphere_set_table(chute_atmosphere *atm, size_t n, const double *altitude_m,
                                         const double *density_kg_m3, const double *pressure_Pa,
                                         const double *temperature_K);
CHUTE_API int chute_atmosphere_get_model(const chute_atmosphere *atm, int *model);
/** Constant model's values (CHUTE_E_STATE for another model). Any output may be NULL. */
CHUTE_API int chute_atmosphere_get_constant(const chute_atmosphere *atm, double *density_kg_m3, double *temperature_K,
                                            double *pressure_Pa);
/**
 * Table model's rows (CHUTE_E_STATE for another model); array rules as in
 * chute_canopy_get_coefficients. A column set_table was given as NULL comes back as NaN.
 */
CHUTE_API int chute_atmosphere_get_table(const chute_atmosphere *atm, size_t capacity, double *altitude_m,
                                         double *density_kg_m3, double *pressure_Pa, double *temperature_K, size_t *n);

/**
 * Altitudes where chute_atmosphere_at answers, m: [-5000, 86000] for US1976; the constant
 * and table models answer everywhere (-HUGE_VAL, +HUGE_VAL; a table holds its end rows).
 */
CHUTE_API int chute_atmosphere_get_altitude_range(const chute_atmosphere *atm, double *min_m, double *max_m);

/**
 * Properties at geometric altitude z (m). Any output pointer may be NULL.
 * US1976 is defined on [-5000, 86000] m (the 1976 tables start at -5 km); outside it
 * returns CHUTE_E_INVALID_ARG. A query: writes nothing into the handle (status only), so
 * several threads may call it on one handle.
 */
CHUTE_API int chute_atmosphere_at(const chute_atmosphere *atm, double altitude_m, double *density_kg_m3,
                                  double *pressure_Pa, double *temperature_K, double *speed_of_sound_m_s);

/**
 * U.S. Standard Atmosphere 1976 of a hot or cold day: at geometric altitude z the pressure is
 * the standard's p76(z), the temperature T76(z) + temperature_offset_K, and the density the
 * ideal-gas law's at those, rho = p76 M0 / (R* (T76 + dT)) (so a +15 K day at 1000 m has the
 * standard pressure and a lower density). Offset within [-100, 100] K; 0 is the standard
 * itself, bit for bit. The model is CHUTE_ATMOSPHERE_US1976; chute_atmosphere_set_us1976
 * resets the offset to 0.
 */
CHUTE_API int chute_atmosphere_set_us1976_offset(chute_atmosphere *atm, double temperature_offset_K);
/** The offset of the U.S. 1976 model (0 for the standard; CHUTE_E_STATE for another model). */
CHUTE_API int chute_atmosphere_get_temperature_offset(const chute_atmosphere *atm, double *temperature_offset_K);

/* The atmosphere of the day from a measured or forecast profile (chute_profile: weather.h). */
/**
 * Atmosphere of the day from the profile's thermodynamic levels (model CHUTE_ATMOSPHERE_PROFILE):
 * temperature and vapour pressure linear and ln(pressure) linear in altitude between levels,
 * density of moist air from them (virtual temperature); above the highest level the
 * U.S. 1976 atmosphere offset to match it there (T = T76 + dT, p = p_top p76 / p76(z_top),
 * constant e / p); below the lowest level its values held. CHUTE_E_STATE without levels.
 */
CHUTE_API int chute_atmosphere_set_profile(chute_atmosphere *atmosphere, const chute_profile *profile);

#ifdef __cplusplus
}
#endif
#endif
