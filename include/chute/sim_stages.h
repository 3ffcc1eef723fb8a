/*
 * libchute - the stages of a descent: stage kinds and triggers, the inflation schedule,
 * reefing, the drogue, and when each stage fired.
 * Part of the simulation's API (sim.h includes it; it includes sim.h for the handle).
 */
#ifndef CHUTE_SIM_STAGES_H
#define CHUTE_SIM_STAGES_H
#include "sim.h"
#ifdef __cplusplus
extern "C" {
#endif

/* ================================================================ 1.1: stages
 *
 * A descent is a sequence of stages (docs/model.md, "Stages"). Without stages (the default,
 * and the paper's system) the canopy is fully open from the start, as in 1.0. With stages,
 * the descent starts with the canopy packed on the payload: the payload flies alone with
 * the canopy's mass added (and, once deployed, a drogue); at line stretch the canopy becomes
 * a body of its own at the end of the lines, behind the payload along its air-relative
 * velocity, and inflates; reefed canopies hold fractions of their area until disreefed.
 * Each stage fires when its trigger is met, at the instant it is met: time triggers cut
 * the step there, state triggers are located inside the step that crosses them.
 */

/** What a stage does. Order in a sequence: [drogue] [deploy] [line_stretch [disreef...]]. */
typedef enum chute_stage_kind {
    CHUTE_STAGE_DROGUE = 0,     /**< the drogue opens (chute_sim_set_drogue) */
    CHUTE_STAGE_DEPLOY,         /**< the main's deployment begins: the drogue is released */
    CHUTE_STAGE_LINE_STRETCH,   /**< the canopy body is created at the end of the lines and starts to fill */
    CHUTE_STAGE_DISREEF         /**< a reefing line is cut: the canopy fills to the next fraction */
} chute_stage_kind;
CHUTE_API int chute_stage_kind_count(void);
/** "drogue", "deploy", "line_stretch", "disreef"; NULL for an invalid value. */
CHUTE_API const char *chute_stage_kind_name(int kind);
CHUTE_API int chute_stage_kind_find(const char *name, int *kind);

/** When a stage fires: the first instant, after the previous stage, at which this holds. */
typedef enum chute_trigger_kind {
    CHUTE_TRIGGER_TIME = 0,           /**< time since release >= value, s (release: the run's start) */
    CHUTE_TRIGGER_AFTER_PREVIOUS,     /**< time since the previous stage (or release) >= value, s */
    CHUTE_TRIGGER_ALTITUDE,           /**< payload mass centre at or below value, m (above z = 0, MSL) */
    CHUTE_TRIGGER_HEIGHT,             /**< payload mass centre at or below value, m above the ground altitude */
    CHUTE_TRIGGER_DYNAMIC_PRESSURE,   /**< payload dynamic pressure at or below value, Pa */
    CHUTE_TRIGGER_SPEED               /**< payload air speed at or below value, m/s */
} chute_trigger_kind;
CHUTE_API int chute_trigger_kind_count(void);
/** "time_s", "after_previous_s", "altitude_m", "height_m", "dynamic_pressure_Pa", "speed_m_s". */
CHUTE_API const char *chute_trigger_kind_name(int trigger);
CHUTE_API int chute_trigger_kind_find(const char *name, int *trigger);

/**
 * Appends a stage. CHUTE_E_INVALID_ARG names what is wrong: a stage out of order (see
 * chute_stage_kind), a second drogue, deployment or line stretch, more disreefs than
 * chute_sim_get_stage_limit allows, a time trigger earlier than an earlier stage's, an
 * altitude or height trigger above an earlier stage's of the same kind, a trigger that can
 * never fire (a time < 0, a dynamic pressure or speed <= 0, a height <= 0). Changing the
 * stages resets the stage state (as setting a body state does).
 */
CHUTE_API int chute_sim_add_stage(chute_sim *sim, int kind, int trigger, double value);
CHUTE_API int chute_sim_clear_stages(chute_sim *sim);
CHUTE_API int chute_sim_get_stage_count(const chute_sim *sim, size_t *count);
/** Stage index (0 = first added): its kind, trigger and value (any output may be NULL). */
CHUTE_API int chute_sim_get_stage(const chute_sim *sim, size_t index, int *kind, int *trigger, double *value);
/** Most stages of a sequence (a drogue, a deployment, a line stretch and the disreefs). */
CHUTE_API int chute_sim_get_stage_limit(size_t *max_stages);

/** How the canopy fills after line stretch (and after each disreef). */
typedef enum chute_fill_kind {
    CHUTE_FILL_INSTANT = 0,   /**< the area jumps to its target at line stretch (no inflation) */
    CHUTE_FILL_TIME,          /**< over a fill time t_f = value, s */
    CHUTE_FILL_DISTANCE       /**< over t_f = value D0 / v (Knacke's fill distance; v = payload air speed then) */
} chute_fill_kind;
/**
 * The first fill, from line stretch: S/S0 = f ((t - t_ls) / t_f)^n up to the first reefed
 * fraction f (1 unreefed), n = exponent > 0 (1 linear, 2 quadratic, ...). Added mass grows
 * as (S/S0)^1.5 (~ D^3), the coefficient forces as S. Default: CHUTE_FILL_INSTANT.
 * value must be > 0 for a fill time or distance (and is ignored for instant).
 */
CHUTE_API int chute_sim_set_inflation(chute_sim *sim, int fill_kind, double value, double exponent);
CHUTE_API int chute_sim_get_inflation(const chute_sim *sim, int *fill_kind, double *value, double *exponent);
/**
 * Reefing: n stages (0 = none, at most the disreef part of the stage limit). The canopy
 * fills to fraction[0] and holds it until the first disreef stage, then fills from there to
 * fraction[1] (1 after the last) over fill_time_s[0] with the same exponent; and so on.
 * Fractions in (0, 1], non-decreasing; fill times > 0. The number of disreef stages must
 * equal n when a run starts.
 */
CHUTE_API int chute_sim_set_reefing(chute_sim *sim, size_t n, const double *fraction, const double *fill_time_s);
/** Item arrays (docs/api.md): *n gets the count; either array may be NULL. */
CHUTE_API int chute_sim_get_reefing(const chute_sim *sim, size_t capacity, double *fraction, double *fill_time_s,
                                    size_t *n);
/**
 * The drogue: a drag area C_D S (m^2) that fills linearly over fill_time_s (0 = at once)
 * from the drogue stage to the deployment (or line stretch), acting as a point force along
 * the relative wind at attach_m (payload body frame): the quasi-static pull of a massless
 * drogue on a tension-only line. Default: none (area 0).
 */
CHUTE_API int chute_sim_set_drogue(chute_sim *sim, double cd_area_m2, double fill_time_s, const double attach_m[3]);
CHUTE_API int chute_sim_get_drogue(const chute_sim *sim, double *cd_area_m2, double *fill_time_s, double attach_m[3]);

/**
 * When stage index fired in the last run (or since the state was set): time and payload
 * altitude. CHUTE_E_STATE if it has not fired.
 */
CHUTE_API int chute_sim_get_stage_time(const chute_sim *sim, size_t index, double *time_s, double *altitude_m);
/** When the canopy reached its full area (after line stretch and the last disreef); CHUTE_E_STATE before. */
CHUTE_API int chute_sim_get_full_inflation_time(const chute_sim *sim, double *time_s, double *altitude_m);
/** Stages fired so far and the canopy's area fraction S/S0 now (1 without stages). */
CHUTE_API int chute_sim_get_stage_state(const chute_sim *sim, size_t *fired, double *area_fraction);

#ifdef __cplusplus
}
#endif
#endif
