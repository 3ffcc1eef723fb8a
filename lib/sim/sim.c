/*
 * The simulation handle: construction from copies of the components, the borrowed views of
 * those copies, the setters that change them in place, the numerical settings (defaults and
 * bounds from params.c), work counters and the names of the record columns. The physics is
 * in sim_rhs.c, the integration in sim_step.c, the steps, runs and the model's choice in
 * sim_dispatch.c (sim_internal.h).
 *
 * Calls: nothing of the stepping (a new simulation's model table is the 6-DOF one, taken by
 * address). Called by the stepping where it needs a copy (peaks_opening.c, pointmass.c).
 */
#include <stdlib.h>
#include <string.h>
#include "sim_internal.h"

/* The private counts must follow the public enumerations. */
_Static_assert(CHUTE_REC_AREA_FRACTION + 1 == CH_REC_COLUMNS, "CH_REC_COLUMNS is the number of chute_record_column");
_Static_assert(CHUTE_COUNTER_INEXACT_SOLVES + 1 == CH_COUNTERS, "CH_COUNTERS is the number of chute_counter");

static const char *const column_names[CH_REC_COLUMNS] = {
    "time_s", "payload_x_m", "payload_y_m", "payload_z_m", "payload_vx_m_s", "payload_vy_m_s", "payload_vz_m_s",
    "canopy_x_m", "canopy_y_m", "canopy_z_m", "canopy_vx_m_s", "canopy_vy_m_s", "canopy_vz_m_s",
    "canopy_alpha_deg", "confluence_x_m", "confluence_y_m", "confluence_z_m", "riser_tension_N",
    "wind_x_m_s", "wind_y_m_s", "stage", "area_fraction"};

int chute_record_column_count(void) { return CH_REC_COLUMNS; }

const char *chute_record_column_name(int c) { return c >= 0 && c < CH_REC_COLUMNS ? column_names[c] : NULL; }

int chute_record_column_find(const char *name, int *column)
{
    return chute_i_find_name(column_names, CH_REC_COLUMNS, name, column);
}

static const char *const counter_names[CH_COUNTERS] = {"steps", "rhs_evaluations", "newton_iterations",
                                                       "inexact_solves"};

int chute_counter_count(void) { return CH_COUNTERS; }

const char *chute_counter_name(int c) { return c >= 0 && c < CH_COUNTERS ? counter_names[c] : NULL; }

/* ---------------------------------------------------------------- construction */

static void free_parts(chute_sim *s)
{
    chute_canopy_destroy(s->canopy);
    chute_payload_destroy(s->payload);
    chute_network_destroy(s->net);
    chute_atmosphere_destroy(s->atm);
    chute_wind_destroy(s->wind);
    chute_i_terrain_release(s->terrain);
    s->terrain = NULL;
    free(s->cl);
    free(s->tension);
    free(s->cache.lin);
    free(s->cache.ends);
    chute_i_snapshot *snaps[3] = {&s->snap, &s->sub, &s->start};
    for (int k = 0; k < 3; k++) {
        free(snaps[k]->cache_lin);
        free(snaps[k]->cache_ends);
        free(snaps[k]->tension);
    }
}

/* Per-line arrays (the handle's pointers must be NULL or owned before the call). */
static int alloc_scratch(chute_sim *s)
{
    size_t n = s->nlines;
    s->cl = calloc(n, sizeof *s->cl);
    s->tension = calloc(n, sizeof *s->tension);
    s->cache.lin = calloc(5 * n, sizeof *s->cache.lin);
    s->cache.ends = calloc(3 * n, sizeof *s->cache.ends);
    if (!s->cl || !s->tension || !s->cache.lin || !s->cache.ends) return CHUTE_E_NOMEM;
    chute_i_snapshot *snaps[3] = {&s->snap, &s->sub, &s->start};
    for (int k = 0; k < 3; k++) {
        snaps[k]->cache_lin = calloc(5 * n, sizeof *snaps[k]->cache_lin);
        snaps[k]->cache_ends = calloc(3 * n, sizeof *snaps[k]->cache_ends);
        snaps[k]->tension = calloc(n, sizeof *snaps[k]->tension);
        if (!snaps[k]->cache_lin || !snaps[k]->cache_ends || !snaps[k]->tension) return CHUTE_E_NOMEM;
    }
    for (size_t i = 0; i < s->net->nbridles; i++) s->cl[i].line = &s->net->bridles[i];
    s->cl[n - 1].line = &s->net->riser;
    return CHUTE_OK;
}

/* Copies of the components (canopy and wind may be NULL). */
static int copy_parts(chute_sim *s, const chute_canopy *canopy, const chute_payload *payload,
                      const chute_network *network, const chute_atmosphere *atmosphere, const chute_wind *wind)
{
    if (chute_payload_clone(payload, &s->payload, NULL, 0) || chute_network_clone(network, &s->net, NULL, 0) ||
        chute_atmosphere_clone(atmosphere, &s->atm, NULL, 0) ||
        (canopy && chute_canopy_clone(canopy, &s->canopy, NULL, 0)) ||
        (wind && chute_wind_clone(wind, &s->wind, NULL, 0)))
        return CHUTE_E_NOMEM;
    return CHUTE_OK;
}

int chute_sim_create(const chute_canopy *canopy, const chute_payload *payload, const chute_network *network,
                     const chute_atmosphere *atmosphere, const chute_wind *wind, chute_sim **out, char *errbuf,
                     size_t errbuf_size)
{
    if (out) *out = NULL;
    if (!out || !payload || !network || !atmosphere)
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG, "chute_sim_create: %s must not be NULL",
                                   !out ? "out" : !payload ? "payload" : !network ? "network" : "atmosphere");
    if (network->nbridles == 0)
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG,
                                   "the network has no bridles: add at least one");
    for (size_t i = 0; i < network->nbridles; i++)
        if (network->bridles[i].attach >= payload->nattach)
            return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG,
                                       "bridle %zu uses payload attach point %zu, but the payload has %zu", i,
                                       network->bridles[i].attach, payload->nattach);
    if (!canopy && !network->has_anchor)
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG,
                                   "no canopy and no fixed anchor: the riser must end somewhere");
    chute_sim *s = calloc(1, sizeof *s);
    if (!s) return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory creating a simulation");
    atomic_init(&s->interrupt, 0);
    atomic_init(&s->running, 0);
    if (copy_parts(s, canopy, payload, network, atmosphere, wind) != CHUTE_OK) goto nomem;
    s->g = chute_i_param_default(CHUTE_PARAM_SIM_GRAVITY);
    s->force_tol = chute_i_param_default(CHUTE_PARAM_SIM_SOLVER_FORCE_TOL);
    s->max_iter = (int)chute_i_param_default(CHUTE_PARAM_SIM_SOLVER_MAX_ITERATIONS);
    s->max_stretch = chute_i_param_default(CHUTE_PARAM_SIM_MAX_STRETCH);
    s->max_steps = (uint64_t)chute_i_param_default(CHUTE_PARAM_SIM_MAX_STEPS);
    s->split_zones = 1;
    s->fill_kind = CHUTE_FILL_INSTANT;
    s->model = CHUTE_MODEL_6DOF;
    s->ops = &chute_i_model_6dof; /* chute_sim_set_model (sim_dispatch.c) chooses another */
    s->pm_rtol = CH_PM_RTOL;
    s->pm_atol = CH_PM_ATOL;
    chute_i_ros_defaults(s);
    s->fill_exponent = 1.0;
    s->massive_node = s->net->confluence_mass > 0.0;
    s->oc = CH_BODY;
    s->ny = CH_BODY + (canopy ? CH_BODY : 0);
    s->on = s->ny;
    if (s->massive_node) s->ny += 6;
    s->nlines = s->net->nbridles + 1;
    if (alloc_scratch(s) != CHUTE_OK) goto nomem;
    /* at rest at the origin, level */
    s->y[6] = 1.0;
    if (s->canopy) s->y[s->oc + 6] = 1.0;
    *out = s;
    return CHUTE_OK;
nomem:
    free_parts(s);
    free(s);
    return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory creating a simulation");
}

int chute_sim_clone(const chute_sim *src, chute_sim **out, char *errbuf, size_t errbuf_size)
{
    if (out) *out = NULL;
    if (!src || !out)
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG, "chute_sim_clone: %s must not be NULL",
                                   !src ? "src" : "out");
    chute_sim *s = malloc(sizeof *s);
    if (!s) return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory copying a simulation");
    memcpy(s, src, sizeof *s);
    atomic_init(&s->interrupt, 0); /* an interrupt belongs to the run of the original */
    atomic_init(&s->running, 0);   /* so does a run in progress */
    s->canopy = NULL;
    s->payload = NULL;
    s->net = NULL;
    s->atm = NULL;
    s->wind = NULL;
    s->terrain = chute_i_terrain_retain(src->terrain); /* shared, immutable */
    s->cl = NULL;
    s->tension = NULL;
    s->cache.lin = s->cache.ends = NULL;
    s->snap.cache_lin = s->snap.cache_ends = s->snap.tension = NULL;
    s->sub.cache_lin = s->sub.cache_ends = s->sub.tension = NULL;
    s->start.cache_lin = s->start.cache_ends = s->start.tension = NULL;
    if (copy_parts(s, src->canopy, src->payload, src->net, src->atm, src->wind) != CHUTE_OK ||
        alloc_scratch(s) != CHUTE_OK) {
        free_parts(s);
        free(s);
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory copying a simulation");
    }
    memcpy(s->tension, src->tension, s->nlines * sizeof *s->tension);
    memcpy(s->cache.lin, src->cache.lin, 5 * s->nlines * sizeof *s->cache.lin);
    memcpy(s->cache.ends, src->cache.ends, 3 * s->nlines * sizeof *s->cache.ends);
    /* Callbacks and buffers belong to the caller of the original. */
    s->rec_fn = NULL;
    s->rec_user = NULL;
    s->buf = NULL;
    s->buf_cap = 0;
    s->rec_rows = 0;
    s->prog_fn = NULL;
    s->prog_user = NULL;
    *out = s;
    return CHUTE_OK;
}

void chute_sim_destroy(chute_sim *s)
{
    if (!s) return;
    free_parts(s);
    free(s);
}

const char *chute_sim_last_error(const chute_sim *s)
{
    if (!s) return "simulation is NULL";
    /* A run in progress owns the message buffer; a second run refused meanwhile wrote nothing
     * and says why here. acquire: a finished run's message is complete once the flag is clear. */
    if (atomic_load_explicit(&((chute_sim *)s)->running, memory_order_acquire))
        return "chute_sim_run_to_landing: a run of this simulation is in progress (started on another thread); "
               "one run at a time per handle: wait for it to return, or use a clone";
    return s->err.msg;
}

#define SIM_CHECK(s) do { if (!(s)) return CHUTE_E_INVALID_ARG; chute_i_clear(&(s)->err); } while (0)

/* ---------------------------------------------------------------- components */

int chute_sim_get_canopy(const chute_sim *s, const chute_canopy **c)
{
    if (!s || !c) return CHUTE_E_INVALID_ARG;
    *c = s->canopy;
    return CHUTE_OK;
}

int chute_sim_get_payload(const chute_sim *s, const chute_payload **p)
{
    if (!s || !p) return CHUTE_E_INVALID_ARG;
    *p = s->payload;
    return CHUTE_OK;
}

int chute_sim_get_network(const chute_sim *s, const chute_network **n)
{
    if (!s || !n) return CHUTE_E_INVALID_ARG;
    *n = s->net;
    return CHUTE_OK;
}

int chute_sim_get_atmosphere(const chute_sim *s, const chute_atmosphere **a)
{
    if (!s || !a) return CHUTE_E_INVALID_ARG;
    *a = s->atm;
    return CHUTE_OK;
}

int chute_sim_get_wind(const chute_sim *s, const chute_wind **w)
{
    if (!s || !w) return CHUTE_E_INVALID_ARG;
    *w = s->wind;
    return CHUTE_OK;
}

/* The wind changed: the cached first stage and the bodies' locked zones are stale. */
static void wind_changed(chute_sim *s)
{
    s->k1_valid = 0;
    s->zones_valid = 0;
}

int chute_sim_set_wind(chute_sim *s, const chute_wind *w)
{
    SIM_CHECK(s);
    chute_wind *nw = NULL;
    if (w && chute_wind_clone(w, &nw, NULL, 0) != CHUTE_OK)
        return chute_i_fail(&s->err, CHUTE_E_NOMEM, "out of memory copying the wind");
    chute_wind_destroy(s->wind);
    s->wind = nw;
    wind_changed(s);
    return CHUTE_OK;
}

int chute_sim_draw_wind(chute_sim *s, uint64_t seed, uint64_t stream)
{
    SIM_CHECK(s);
    if (!s->wind) return CHUTE_OK; /* calm air has no gust zones: nothing to draw, as chute_wind_draw without gusts */
    int rc = chute_wind_draw(s->wind, seed, stream);
    if (rc) return chute_i_fail(&s->err, rc, "%s", chute_wind_last_error(s->wind));
    wind_changed(s);
    return CHUTE_OK;
}

int chute_sim_set_payload_mass(chute_sim *s, double m)
{
    SIM_CHECK(s);
    int rc = chute_payload_set_mass(s->payload, m);
    if (rc) return chute_i_fail(&s->err, rc, "%s", chute_payload_last_error(s->payload));
    s->k1_valid = 0;
    s->ctl_valid = 0; /* the stable steps depend on the mass */
    return CHUTE_OK;
}

int chute_sim_set_canopy_coefficient_scales(chute_sim *s, double ct, double cn)
{
    SIM_CHECK(s);
    if (!s->canopy) return chute_i_fail(&s->err, CHUTE_E_STATE, "this simulation has no canopy");
    int rc = chute_canopy_set_coefficient_scales(s->canopy, ct, cn);
    if (rc) return chute_i_fail(&s->err, rc, "%s", chute_canopy_last_error(s->canopy));
    s->k1_valid = 0;
    return CHUTE_OK;
}

/* ---------------------------------------------------------------- settings */

int chute_sim_set_gravity(chute_sim *s, double g)
{
    SIM_CHECK(s);
    CH_TRY(chute_i_check_param(&s->err, CHUTE_PARAM_SIM_GRAVITY, NULL, g));
    s->g = g;
    s->k1_valid = 0;
    return CHUTE_OK;
}

int chute_sim_get_gravity(const chute_sim *s, double *g)
{
    if (!s || !g) return CHUTE_E_INVALID_ARG;
    *g = s->g;
    return CHUTE_OK;
}

int chute_sim_set_ground_altitude(chute_sim *s, double z)
{
    SIM_CHECK(s);
    CH_TRY(chute_i_check_finite(&s->err, "ground_altitude_m", z));
    s->ground = z;
    return CHUTE_OK;
}

int chute_sim_set_terrain(chute_sim *s, const chute_terrain *t)
{
    SIM_CHECK(s);
    if (t && chute_i_terrain_zmax(t) == -HUGE_VAL)
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "terrain: it has no tiles, grid or function to land on");
    const chute_terrain *nt = chute_i_terrain_retain(t);
    chute_i_terrain_release(s->terrain);
    s->terrain = nt;
    s->landed = 0;
    return CHUTE_OK;
}

int chute_sim_get_terrain(const chute_sim *s, const chute_terrain **t)
{
    if (!s || !t) return CHUTE_E_INVALID_ARG;
    *t = s->terrain;
    return CHUTE_OK;
}

int chute_sim_get_ground_altitude(const chute_sim *s, double *z)
{
    if (!s || !z) return CHUTE_E_INVALID_ARG;
    *z = s->ground;
    return CHUTE_OK;
}

int chute_sim_set_solver(chute_sim *s, double force_tol, int max_iterations)
{
    SIM_CHECK(s);
    CH_TRY(chute_i_check_param(&s->err, CHUTE_PARAM_SIM_SOLVER_FORCE_TOL, NULL, force_tol));
    CH_TRY(chute_i_check_param(&s->err, CHUTE_PARAM_SIM_SOLVER_MAX_ITERATIONS, NULL, (double)max_iterations));
    s->force_tol = force_tol;
    s->max_iter = max_iterations;
    s->k1_valid = 0; /* the diagnostics were solved to the old tolerance */
    return CHUTE_OK;
}

int chute_sim_get_solver(const chute_sim *s, double *force_tol, int *max_iterations)
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (force_tol) *force_tol = s->force_tol;
    if (max_iterations) *max_iterations = s->max_iter;
    return CHUTE_OK;
}

int chute_sim_set_max_stretch(chute_sim *s, double max_stretch)
{
    SIM_CHECK(s);
    CH_TRY(chute_i_check_param(&s->err, CHUTE_PARAM_SIM_MAX_STRETCH, NULL, max_stretch));
    s->max_stretch = max_stretch;
    return CHUTE_OK;
}

int chute_sim_get_max_stretch(const chute_sim *s, double *max_stretch)
{
    if (!s || !max_stretch) return CHUTE_E_INVALID_ARG;
    *max_stretch = s->max_stretch;
    return CHUTE_OK;
}

int chute_sim_set_max_steps(chute_sim *s, uint64_t max_steps)
{
    SIM_CHECK(s);
    /* The bound (1e15) is far below 2^53: every accepted value is exact as a double. */
    CH_TRY(chute_i_check_param(&s->err, CHUTE_PARAM_SIM_MAX_STEPS, NULL, (double)max_steps));
    s->max_steps = max_steps;
    return CHUTE_OK;
}

int chute_sim_get_max_steps(const chute_sim *s, uint64_t *max_steps)
{
    if (!s || !max_steps) return CHUTE_E_INVALID_ARG;
    *max_steps = s->max_steps;
    return CHUTE_OK;
}

int chute_sim_set_zone_splitting(chute_sim *s, int on)
{
    SIM_CHECK(s);
    s->split_zones = on != 0;
    return CHUTE_OK;
}

int chute_sim_get_zone_splitting(const chute_sim *s, int *on)
{
    if (!s || !on) return CHUTE_E_INVALID_ARG;
    *on = s->split_zones;
    return CHUTE_OK;
}

/* ---------------------------------------------------------------- counters */

int chute_sim_get_counter(const chute_sim *s, int counter, uint64_t *value)
{
    if (!s || !value || counter < 0 || counter >= CH_COUNTERS) return CHUTE_E_INVALID_ARG;
    *value = s->counter[counter];
    return CHUTE_OK;
}

int chute_sim_reset_counters(chute_sim *s)
{
    SIM_CHECK(s);
    memset(s->counter, 0, sizeof s->counter);
    s->ros_rejected = s->ros_jacobians = 0;
    return CHUTE_OK;
}
