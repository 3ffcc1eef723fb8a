/*
 * libchute - the peak loads of a run: the opening shock as a planner reads it (peak riser
 * tension, g load, dynamic pressure, angle of attack).
 * Part of the simulation's API (sim.h includes it; it includes sim.h for the handle).
 */
#ifndef CHUTE_SIM_PEAKS_H
#define CHUTE_SIM_PEAKS_H
#include "sim.h"
#ifdef __cplusplus
extern "C" {
#endif

/** Largest riser tension at step ends since the state was last set (N) and when (s). */
CHUTE_API int chute_sim_get_max_riser_tension(const chute_sim *sim, double *tension_N, double *time_s);

/**
 * 1.3: the opening shock as a planner reads it. The peaks of the last run (or of the steps
 * since the state was last set), in this order; new ones are added at the end.
 */
typedef enum chute_peak {
    CHUTE_PEAK_RISER_TENSION = 0, /**< riser tension, N (3-DOF: the canopy's drag) */
    CHUTE_PEAK_G_LOAD,            /**< the payload's specific force |a - g| over g (what an accelerometer
                                       on it reads; 1 in a steady descent), g */
    CHUTE_PEAK_DYNAMIC_PRESSURE,  /**< 1/2 rho |v - w|^2 at the payload, Pa */
    CHUTE_PEAK_ALPHA              /**< canopy angle of attack, degrees (0 in 3-DOF) */
} chute_peak;
/** 1.3: number of peak quantities of this library. */
CHUTE_API int chute_peak_count(void);
/** 1.3: "riser_tension_N", "g_load", "dynamic_pressure_Pa", "alpha_deg"; NULL for an invalid index. */
CHUTE_API const char *chute_peak_name(int peak);
/**
 * 1.3: a peak (value, time of it and its estimated error, each may be NULL). Step ends sample
 * the peaks and a sampled peak's error is the distance to the parabola's vertex through it
 * and its neighbours; under step auto an opening (from the step in which a stage fired until
 * the loads have settled) is integrated again beside the run with steps chosen by step
 * doubling, and its peaks are located on those steps (the run's trajectory is not changed).
 * The 3-DOF model locates its peaks inside its steps. docs/model.md, "Opening loads".
 * CHUTE_E_INVALID_ARG for an unknown peak.
 */
CHUTE_API int chute_sim_get_peak(const chute_sim *sim, int peak, double *value, double *time_s, double *est_error);

#ifdef __cplusplus
}
#endif
#endif
