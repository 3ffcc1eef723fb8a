/*
 * One Monte Carlo sample (the chute_mc handle is in mc_internal.h): its random inputs,
 * its wind, its initial state, its outcome.
 *
 * Random numbers: every random input of sample i is a pure function of (seed, i), drawn
 * from the counter-based generator of random.c, so that a sample's result does not depend
 * on the thread count, on the scheduling, on the range of samples run, or on which samples
 * ran before it on the same worker, and any sample can be re-run alone to the bit:
 *
 *   stream 2 i      the gust zones of sample i: chute_wind_draw(wind, seed, 2 i)
 *                   (wind.c uses the counters of that stream for phi_j, theta_j);
 *   stream 2 i + 1  the other uncertain inputs of sample i. Input k owns the two counters
 *                   2 k and 2 k + 1 of that stream:
 *                     normal   a + b * chute_i_normal(seed, 2 i + 1, k)   (Box-Muller on the
 *                              uniforms at counters 2 k and 2 k + 1)
 *                     uniform  a + (b - a) * chute_i_uniform(seed, 2 i + 1, 2 k)
 *                   Giving a uniform input the counter 2 k (not k) keeps the inputs
 *                   independent: with counter k a uniform input 2 m would reuse the first
 *                   uniform of a normal input m.
 *
 * Adding an uncertain input, or changing the distribution of one, never changes the
 * numbers drawn for the others, nor the winds.
 *
 * Since 1.2 "seed" above is per group (mc_seeds.c): input k may take its numbers from a seed
 * of its own, and the wind (stream 2 i, and the ensemble member) from another; unset, both
 * are the run's seed. Input k of sample i with seed s' is then exactly input k of sample i
 * of a run with seed s': the pick-freeze matrices AB_k of the Sobol estimator.
 *
 * One function, chute_i_mc_prepare(), turns a simulation that is a copy of the base
 * (fresh, or reused from the previous sample of a worker) into sample i: it builds the
 * sample's wind, applies the inputs and resets the whole initial state. chute_mc_run,
 * chute_mc_run_sample and chute_mc_sample_sim all go through it.
 *
 * Thread contract: everything here reads the handle and writes only the simulation, the
 * scratch and the error record it is given, so chute_mc_run_sample and chute_mc_sample_sim
 * (const queries) may run on one handle from several threads at once.
 */
#include <math.h>
#include <string.h>

#include "mc_internal.h"
#include "terrain.h"
#include "random.h"

#define MC_DEG 0.017453292519943295 /* pi / 180 */

const char *const chute_i_mc_input_names[MC_NINPUTS] = {
    "payload_mass_kg", "ct_scale", "cn_scale",
    "release_x_m", "release_y_m", "release_z_m",
    "release_vx_m_s", "release_vy_m_s", "release_vz_m_s",
    "tilt_x_deg", "tilt_y_deg", "wind_scale", "wind_direction_offset_deg", "wind_speed_factor",
    "drag_area_scale", "turbulence_factor", "wind_vertical_m_s",
};

static uint64_t wind_stream(size_t i) { return 2 * (uint64_t)i; }
static uint64_t input_stream(size_t i) { return 2 * (uint64_t)i + 1; }

void chute_i_mc_draw_inputs(const chute_mc *mc, size_t i, double v[MC_NINPUTS])
{
    for (int k = 0; k < MC_NINPUTS; k++) {
        const mc_input *in = &mc->inputs[k];
        switch (in->dist) {
        case CHUTE_DIST_NORMAL:
            v[k] = in->a + in->b * chute_i_normal(chute_i_mc_input_seed(mc, k), input_stream(i), (uint64_t)k);
            break;
        case CHUTE_DIST_UNIFORM:
            v[k] = in->a + (in->b - in->a) * chute_i_uniform(chute_i_mc_input_seed(mc, k), input_stream(i),
                                                             2 * (uint64_t)k);
            break;
        default:
            v[k] = mc->base_value[k];
            break;
        }
    }
}

int chute_mc_sample_inputs(const chute_mc *mc, size_t sample, double *values, size_t capacity, size_t *count)
{
    if (!mc || (!values && capacity > 0)) return CHUTE_E_INVALID_ARG;
    if (count) *count = MC_NINPUTS;
    if (capacity == 0) return CHUTE_OK;
    double v[MC_NINPUTS];
    chute_i_mc_draw_inputs(mc, sample, v);
    memcpy(values, v, (capacity < MC_NINPUTS ? capacity : MC_NINPUTS) * sizeof *v);
    return CHUTE_OK;
}

void chute_i_mc_scratch_free(mc_scratch *scratch)
{
    chute_wind_destroy(scratch->wind);
    scratch->wind = NULL;
}

static int is_varied(const chute_mc *mc, int k) { return mc->inputs[k].dist != CHUTE_DIST_NONE; }

/* A drawn input the model rejected: the sample is invalid_input. */
static int bad_input(chute_i_error *why, const chute_sim *sim, size_t i, int input, double value, int rc,
                     int32_t *sample_status)
{
    *sample_status = CHUTE_SAMPLE_INVALID_INPUT;
    return chute_i_fail(why, rc, "sample %zu: %s = %g was rejected: %s", i, chute_i_mc_input_names[input], value,
                        chute_sim_last_error(sim));
}

/* A failure that is not the sample's own (memory): the sample is not run. */
static int not_prepared(chute_i_error *why, size_t i, int rc, const char *reason, int32_t *sample_status)
{
    *sample_status = CHUTE_SAMPLE_NOT_RUN;
    return chute_i_fail(why, rc, "sample %zu could not be prepared: %s", i, reason);
}

/*
 * The sample's wind. Without a hook and a wind scale input, the gusts are drawn in the
 * simulation's own copy of the wind (nothing else of it changes from sample to sample, and
 * the draw overwrites every zone): no allocation. Otherwise the wind is built in the
 * scratch copy and installed with chute_sim_set_wind:
 *   - wind scale only: the scratch persists between samples, since the draw rewrites every
 *     zone and the scale is set for every sample;
 *   - a hook: the scratch is a fresh copy of the run's wind for every sample, so that
 *     whatever the hook changed for one sample never leaks into the next one run on the
 *     same worker (the results must not depend on the scheduling). A calm run gives the
 *     hook a calm wind, so that it can install one per sample.
 * The order is draw, hook, scale: the hook sees the drawn gusts, and the wind scale input
 * scales whichever mean wind the hook left.
 * The same content gives the same numbers whichever copy holds it.
 */
static int prepare_wind(const chute_mc *mc, size_t i, chute_sim *sim, mc_scratch *sc, const double v[MC_NINPUTS],
                        int32_t *sample_status, chute_i_error *why)
{
    const int scaled = mc->has_wind && is_varied(mc, CHUTE_INPUT_WIND_SCALE);
    /* Wind uncertainty and ensembles (docs/model.md, "Wind uncertainty", "Ensembles"): they
     * too need the sample's own copy of the wind. */
    const int turned = mc->has_wind && (is_varied(mc, CHUTE_INPUT_WIND_DIRECTION_OFFSET_DEG) ||
                                        is_varied(mc, CHUTE_INPUT_WIND_SPEED_FACTOR) ||
                                        is_varied(mc, CHUTE_INPUT_TURBULENCE_FACTOR));
    const int ensemble = mc->nmembers > 0;
    if (!mc->hook && !scaled && !turned && !ensemble) {
        if (!mc->has_wind) return CHUTE_OK;
        int rc = chute_sim_draw_wind(sim, chute_i_mc_wind_seed(mc), wind_stream(i));
        if (rc != CHUTE_OK) return not_prepared(why, i, rc, chute_sim_last_error(sim), sample_status);
        return CHUTE_OK;
    }
    if (mc->hook || !sc->wind) {
        chute_i_mc_scratch_free(sc);
        const chute_wind *base_wind = NULL;
        chute_sim_get_wind(mc->base, &base_wind);
        char msg[CH_ERRMSG_SIZE] = "";
        int rc = base_wind ? chute_wind_clone(base_wind, &sc->wind, msg, sizeof msg)
                           : chute_wind_create(&sc->wind, msg, sizeof msg);
        if (rc != CHUTE_OK) return not_prepared(why, i, rc, msg, sample_status);
    }
    chute_wind *w = sc->wind;
    int rc;
    if (ensemble) {
        const chute_i_table *m = &mc->members[chute_i_mc_member(mc, i)];
        if ((rc = chute_wind_set_mean_table(w, m->n, m->x, m->y, m->y + m->n, NULL)) != CHUTE_OK)
            return not_prepared(why, i, rc, chute_wind_last_error(w), sample_status);
    }
    if (mc->has_wind && (rc = chute_wind_draw(w, chute_i_mc_wind_seed(mc), wind_stream(i))) != CHUTE_OK)
        return not_prepared(why, i, rc, chute_wind_last_error(w), sample_status);
    if (mc->hook) {
        int h = mc->hook(mc->hook_user, i, w);
        if (h != 0) {
            *sample_status = CHUTE_SAMPLE_CALLBACK_FAILED;
            return chute_i_fail(why, CHUTE_E_CALLBACK, "sample %zu: the wind hook returned %d", i, h);
        }
    }
    if (scaled && (rc = chute_wind_set_mean_scale(w, v[CHUTE_INPUT_WIND_SCALE])) != CHUTE_OK) {
        *sample_status = CHUTE_SAMPLE_INVALID_INPUT;
        return chute_i_fail(why, rc, "sample %zu: %s = %g was rejected: %s", i,
                            chute_i_mc_input_names[CHUTE_INPUT_WIND_SCALE], v[CHUTE_INPUT_WIND_SCALE],
                            chute_wind_last_error(w));
    }
    if (mc->has_wind && is_varied(mc, CHUTE_INPUT_WIND_VERTICAL) &&
        (rc = chute_wind_set_mean_vertical_offset(w, v[CHUTE_INPUT_WIND_VERTICAL])) != CHUTE_OK) {
        *sample_status = CHUTE_SAMPLE_INVALID_INPUT;
        return chute_i_fail(why, rc, "sample %zu: %s = %g was rejected: %s", i,
                            chute_i_mc_input_names[CHUTE_INPUT_WIND_VERTICAL], v[CHUTE_INPUT_WIND_VERTICAL],
                            chute_wind_last_error(w));
    }
    static const int turn_inputs[3] = {CHUTE_INPUT_WIND_DIRECTION_OFFSET_DEG, CHUTE_INPUT_WIND_SPEED_FACTOR,
                                       CHUTE_INPUT_TURBULENCE_FACTOR};
    for (int k = 0; turned && k < 3; k++) {
        int in = turn_inputs[k];
        if (!is_varied(mc, in)) continue;
        rc = in == CHUTE_INPUT_WIND_SPEED_FACTOR   ? chute_wind_set_mean_speed_factor(w, v[in])
             : in == CHUTE_INPUT_TURBULENCE_FACTOR ? chute_wind_set_turbulence_factor(w, v[in])
                                                   : chute_wind_set_mean_direction_offset(w, v[in]);
        if (rc != CHUTE_OK) {
            *sample_status = CHUTE_SAMPLE_INVALID_INPUT;
            return chute_i_fail(why, rc, "sample %zu: %s = %g was rejected: %s", i, chute_i_mc_input_names[in], v[in],
                                chute_wind_last_error(w));
        }
    }
    if ((rc = chute_sim_set_wind(sim, w)) != CHUTE_OK)
        return not_prepared(why, i, rc, chute_sim_last_error(sim), sample_status);
    return CHUTE_OK;
}

/*
 * Every piece of per-sample state is overwritten here: the wind, each varied input, and the
 * complete initial state (both bodies, confluence point, time). Inputs that are not varied
 * are never touched, so they keep the base's values.
 */
int chute_i_mc_prepare(const chute_mc *mc, size_t i, chute_sim *sim, mc_scratch *scratch, int32_t *sample_status,
                       chute_i_error *why)
{
    *sample_status = CHUTE_SAMPLE_NOT_RUN;
    chute_i_clear(why);
    double v[MC_NINPUTS];
    chute_i_mc_draw_inputs(mc, i, v);

    CH_TRY(prepare_wind(mc, i, sim, scratch, v, sample_status, why));
    if (is_varied(mc, CHUTE_INPUT_PAYLOAD_MASS)) {
        int rc = chute_sim_set_payload_mass(sim, v[CHUTE_INPUT_PAYLOAD_MASS]);
        if (rc != CHUTE_OK)
            return bad_input(why, sim, i, CHUTE_INPUT_PAYLOAD_MASS, v[CHUTE_INPUT_PAYLOAD_MASS], rc, sample_status);
    }
    const int drag = is_varied(mc, CHUTE_INPUT_DRAG_AREA_SCALE);
    if (mc->has_canopy && (is_varied(mc, CHUTE_INPUT_CT_SCALE) || is_varied(mc, CHUTE_INPUT_CN_SCALE) || drag)) {
        /* A drag area scaled by f is both coefficients scaled by f (S0 and the inertia stay). */
        const double f = v[CHUTE_INPUT_DRAG_AREA_SCALE];
        int rc = drag && !(f > 0.0) ? CHUTE_E_INVALID_ARG
                                    : chute_sim_set_canopy_coefficient_scales(sim, v[CHUTE_INPUT_CT_SCALE] * (drag ? f : 1.0),
                                                                              v[CHUTE_INPUT_CN_SCALE] * (drag ? f : 1.0));
        if (rc != CHUTE_OK) {
            int bad = drag && !(f > 0.0)                                                       ? CHUTE_INPUT_DRAG_AREA_SCALE
                    : (is_varied(mc, CHUTE_INPUT_CT_SCALE) && !(v[CHUTE_INPUT_CT_SCALE] > 0.0)) ? CHUTE_INPUT_CT_SCALE
                                                                                               : CHUTE_INPUT_CN_SCALE;
            return bad_input(why, sim, i, bad, v[bad], rc, sample_status);
        }
    }

    /* Initial state: the base's, shifted by the release offsets (both bodies and the
     * confluence point move together, so no line changes length). */
    const double dp[3] = {v[CHUTE_INPUT_RELEASE_X], v[CHUTE_INPUT_RELEASE_Y], v[CHUTE_INPUT_RELEASE_Z]};
    const double dv[3] = {v[CHUTE_INPUT_RELEASE_VX], v[CHUTE_INPUT_RELEASE_VY], v[CHUTE_INPUT_RELEASE_VZ]};
    mc_body p = mc->base_payload, c = mc->base_canopy;
    double conf[3], conf_vel[3];
    for (int d = 0; d < 3; d++) {
        p.pos[d] += dp[d];
        p.vel[d] += dv[d];
        c.pos[d] += dp[d];
        c.vel[d] += dv[d];
        conf[d] = mc->base_confluence[d] + dp[d];
        conf_vel[d] = mc->base_confluence_vel[d] + dv[d];
    }
    int rc = chute_sim_set_payload_state(sim, p.pos, p.quat, p.vel, p.omega);
    if (rc == CHUTE_OK && mc->has_canopy) rc = chute_sim_set_canopy_state(sim, c.pos, c.quat, c.vel, c.omega);
    if (rc == CHUTE_OK) rc = chute_sim_set_confluence_state(sim, conf, conf_vel);
    if (rc != CHUTE_OK) {
        /* Only the release offsets change these states; report the first one varied. */
        for (int k = CHUTE_INPUT_RELEASE_X; k <= CHUTE_INPUT_RELEASE_VZ; k++)
            if (is_varied(mc, k)) return bad_input(why, sim, i, k, v[k], rc, sample_status);
        return not_prepared(why, i, rc, chute_sim_last_error(sim), sample_status);
    }
    if (mc->has_canopy && is_varied(mc, CHUTE_INPUT_TILT_X_DEG)) {
        static const double ax[3] = {1.0, 0.0, 0.0};
        rc = chute_sim_tilt_canopy(sim, ax, v[CHUTE_INPUT_TILT_X_DEG] * MC_DEG);
        if (rc != CHUTE_OK)
            return bad_input(why, sim, i, CHUTE_INPUT_TILT_X_DEG, v[CHUTE_INPUT_TILT_X_DEG], rc, sample_status);
    }
    if (mc->has_canopy && is_varied(mc, CHUTE_INPUT_TILT_Y_DEG)) {
        static const double ay[3] = {0.0, 1.0, 0.0};
        rc = chute_sim_tilt_canopy(sim, ay, v[CHUTE_INPUT_TILT_Y_DEG] * MC_DEG);
        if (rc != CHUTE_OK)
            return bad_input(why, sim, i, CHUTE_INPUT_TILT_Y_DEG, v[CHUTE_INPUT_TILT_Y_DEG], rc, sample_status);
    }
    rc = chute_sim_set_time(sim, mc->base_time);
    if (rc != CHUTE_OK) return not_prepared(why, i, rc, chute_sim_last_error(sim), sample_status);
    return CHUTE_OK;
}

/* The stage-time columns: the time each kind of stage fired (NaN if none or not reached). */
static void stage_times(const chute_sim *sim, mc_result *r)
{
    size_t n = 0;
    chute_sim_get_stage_count(sim, &n);
    double t_ls = NAN, t_dep = NAN;
    for (size_t k = 0; k < n; k++) {
        int kind;
        double t;
        if (chute_sim_get_stage(sim, k, &kind, NULL, NULL) != CHUTE_OK ||
            chute_sim_get_stage_time(sim, k, &t, NULL) != CHUTE_OK)
            continue;
        if (kind == CHUTE_STAGE_DROGUE) r->col[CHUTE_MC_T_DROGUE] = t;
        if (kind == CHUTE_STAGE_DEPLOY) t_dep = t;
        if (kind == CHUTE_STAGE_LINE_STRETCH) t_ls = t;
    }
    r->col[CHUTE_MC_T_LINE_STRETCH] = t_ls;
    r->col[CHUTE_MC_T_DEPLOY] = isnan(t_dep) ? t_ls : t_dep; /* no deploy stage: it begins at line stretch */
    double t_full;
    if (chute_sim_get_full_inflation_time(sim, &t_full, NULL) == CHUTE_OK) r->col[CHUTE_MC_T_FULL_OPEN] = t_full;
}

/* Outcome of chute_sim_run_to_landing; -1 for a status that is no outcome of the sample. */
static int32_t status_of_run(int rc)
{
    switch (rc) {
    case CHUTE_OK: return CHUTE_SAMPLE_OK;
    case CHUTE_E_DIVERGED: return CHUTE_SAMPLE_DIVERGED;
    case CHUTE_E_SOLVER: return CHUTE_SAMPLE_SOLVER_FAILED;
    case CHUTE_E_TIME_LIMIT: return CHUTE_SAMPLE_TIME_LIMIT;
    case CHUTE_E_CALLBACK: return CHUTE_SAMPLE_CALLBACK_FAILED;  /* the wind field failed */
    default: return -1;
    }
}

int chute_i_mc_run_one(const chute_mc *mc, size_t i, chute_sim *sim, mc_scratch *scratch, mc_result *r,
                       chute_i_error *why)
{
    for (int c = 0; c < MC_NCOLUMNS; c++) r->col[c] = NAN;
    r->status = CHUTE_SAMPLE_NOT_RUN;
    int32_t st;
    int rc = chute_i_mc_prepare(mc, i, sim, scratch, &st, why);
    if (rc != CHUTE_OK) {
        r->status = st;
        return st == CHUTE_SAMPLE_NOT_RUN ? rc : CHUTE_OK;
    }
    /* 1.0's plain run unless the step control is asked for (the same numbers either way for
     * a sample that lands at its first attempt at a fixed step). */
    double dt_used = mc->dt;
    if (mc->auto_step || mc->retries > 0)
        rc = chute_sim_run_to_landing_retry(sim, mc->auto_step ? CHUTE_STEP_AUTO : mc->dt, mc->t_max, mc->retries,
                                            &dt_used);
    else
        rc = chute_sim_run_to_landing(sim, mc->dt, mc->t_max);
    if (rc == CHUTE_E_CANCELLED) return rc;
    st = rc == CHUTE_E_INVALID_ARG && chute_i_sim_off_terrain(sim) ? CHUTE_SAMPLE_OFF_TERRAIN : status_of_run(rc);
    if (st < 0) return chute_i_fail(why, rc, "sample %zu could not be run: %s", i, chute_sim_last_error(sim));
    /* The largest alpha and tension and the step are reported for failed samples too (how far
     * they got, and at what step). */
    chute_sim_get_max_alpha(sim, &r->col[CHUTE_MC_MAX_ALPHA]);
    chute_sim_get_max_riser_tension(sim, &r->col[CHUTE_MC_MAX_RISER_TENSION], NULL);
    chute_sim_get_peak(sim, CHUTE_PEAK_RISER_TENSION, NULL, NULL, &r->col[CHUTE_MC_MAX_RISER_TENSION_ERROR]);
    chute_sim_get_peak(sim, CHUTE_PEAK_G_LOAD, &r->col[CHUTE_MC_MAX_G_LOAD], &r->col[CHUTE_MC_T_MAX_G_LOAD], NULL);
    chute_sim_get_peak(sim, CHUTE_PEAK_DYNAMIC_PRESSURE, &r->col[CHUTE_MC_MAX_DYNAMIC_PRESSURE], NULL, NULL);
    r->col[CHUTE_MC_STEP] = dt_used;
    stage_times(sim, r);
    if (rc == CHUTE_OK) {
        double t, pos[3], vel[3];
        rc = chute_sim_get_landing(sim, &t, pos, vel);
        if (rc != CHUTE_OK)
            return chute_i_fail(why, rc, "sample %zu: no landing to read: %s", i, chute_sim_last_error(sim));
        r->col[CHUTE_MC_LAND_X] = pos[0];
        r->col[CHUTE_MC_LAND_Y] = pos[1];
        r->col[CHUTE_MC_LAND_TIME] = t;
        r->col[CHUTE_MC_IMPACT_SPEED] = sqrt(vel[0] * vel[0] + vel[1] * vel[1] + vel[2] * vel[2]);
        chute_sim_get_landing_ground(sim, &r->col[CHUTE_MC_LAND_Z], NULL, &r->col[CHUTE_MC_LAND_SLOPE]);
        chute_sim_get_landing_geo(sim, &r->col[CHUTE_MC_LAND_LAT], &r->col[CHUTE_MC_LAND_LON]); /* NaN: no origin */
    } else {
        chute_i_fail(why, rc, "sample %zu: %s: %s", i, chute_sample_status_name(st), chute_sim_last_error(sim));
    }
    r->status = st;
    return CHUTE_OK;
}

/* A copy of the base for one sample; the reason in why on failure. */
static int clone_base(const chute_mc *mc, chute_sim **sim, chute_i_error *why)
{
    char msg[CH_ERRMSG_SIZE] = "";
    int rc = chute_sim_clone(mc->base, sim, msg, sizeof msg);
    if (rc != CHUTE_OK) return chute_i_fail(why, rc, "copying the base simulation: %s", msg);
    return CHUTE_OK;
}

int chute_mc_sample_sim(const chute_mc *mc, size_t sample, chute_sim **out, char *errbuf, size_t errbuf_size)
{
    if (out) *out = NULL;
    if (!mc || !out) {
        chute_i_copy_message(errbuf, errbuf_size, !mc ? "chute_mc_sample_sim: mc must not be NULL"
                                                      : "chute_mc_sample_sim: out must not be NULL");
        return CHUTE_E_INVALID_ARG;
    }
    chute_i_error why = {""};
    if (sample >= MC_MAX_INDEX) {
        chute_i_fail(&why, CHUTE_E_INVALID_ARG, "sample index must be below 2^63, got %zu", sample);
        chute_i_copy_message(errbuf, errbuf_size, why.msg);
        return CHUTE_E_INVALID_ARG;
    }
    chute_sim *sim = NULL;
    mc_scratch sc = {NULL};
    int32_t st;
    int rc = clone_base(mc, &sim, &why);
    if (rc == CHUTE_OK) rc = chute_i_mc_prepare(mc, sample, sim, &sc, &st, &why);
    chute_i_mc_scratch_free(&sc);
    if (rc != CHUTE_OK) {
        chute_sim_destroy(sim);
        chute_i_copy_message(errbuf, errbuf_size, why.msg);
        return rc;
    }
    chute_i_copy_message(errbuf, errbuf_size, "");
    *out = sim;
    return CHUTE_OK;
}

int chute_mc_run_sample(const chute_mc *mc, size_t sample, double *row, size_t capacity, int32_t *status,
                        char *errbuf, size_t errbuf_size)
{
    if (status) *status = CHUTE_SAMPLE_NOT_RUN;
    chute_i_error why = {""};
    if (!mc || (!row && capacity > 0)) {
        chute_i_copy_message(errbuf, errbuf_size, !mc ? "chute_mc_run_sample: mc must not be NULL"
                                                      : "chute_mc_run_sample: row is NULL with a capacity > 0");
        return CHUTE_E_INVALID_ARG;
    }
    if (sample >= MC_MAX_INDEX) {
        chute_i_fail(&why, CHUTE_E_INVALID_ARG, "sample index must be below 2^63, got %zu", sample);
        chute_i_copy_message(errbuf, errbuf_size, why.msg);
        return CHUTE_E_INVALID_ARG;
    }
    chute_sim *sim = NULL;
    mc_scratch sc = {NULL};
    mc_result r;
    for (int c = 0; c < MC_NCOLUMNS; c++) r.col[c] = NAN;
    r.status = CHUTE_SAMPLE_NOT_RUN;
    int rc = clone_base(mc, &sim, &why);
    /* The clone has no progress callback and no interrupt can reach it: never cancelled. */
    if (rc == CHUTE_OK) rc = chute_i_mc_run_one(mc, sample, sim, &sc, &r, &why);
    chute_i_mc_scratch_free(&sc);
    chute_sim_destroy(sim);
    size_t m = capacity < MC_NCOLUMNS ? capacity : MC_NCOLUMNS;
    if (m) memcpy(row, r.col, m * sizeof *row);
    if (status) *status = r.status;
    /* A failed sample is an outcome, reported in the status (and why in errbuf). */
    chute_i_copy_message(errbuf, errbuf_size, why.msg);
    return rc;
}
