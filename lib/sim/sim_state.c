/*
 * The simulation's state: body states, the level release, the confluence point, time, the
 * canopy tilt, the raw state vector, and the diagnostics read from the last evaluation of
 * the equations of motion (tensions, angle of attack) or from the state (energy); and the
 * snapshots of it that a failed step, an event search or a retried run return to.
 *
 * Calls: peaks.c (a new release resets the peaks). Called by every stepping file above it
 * (sim_internal.h draws the graph); chute_sim_update, which evaluates, is sim_dispatch.c's.
 */
#include <float.h>
#include <stdio.h>
#include <string.h>
#include "sim_internal.h"
#include "vec3.h"

#define SIM_CHECK(s) do { if (!(s)) return CHUTE_E_INVALID_ARG; chute_i_clear(&(s)->err); } while (0)

void chute_i_sim_state_changed(chute_sim *s)
{
    s->k1_valid = 0;
    s->zones_valid = 0;
    s->centroid_valid = 0;
    s->cache.valid = 0;
    s->node_given = 0;
    s->landed = 0;
    s->max_alpha_deg = 0.0;
    s->max_riser = s->max_riser_t = 0.0;
    chute_i_peaks_reset(&s->pk);
    s->st.started = 0; /* a new release: the stage sequence begins again at the next step */
    s->t = 0.0;
    s->advanced = 0;
    s->retries = 0;
    s->geo.on = 0; /* the geographic track begins again from the new state */
}

void chute_i_sim_keep_release(chute_sim *s)
{
    if (s->advanced) return;
    memcpy(s->rel_y, s->y, sizeof s->rel_y);
    v3_copy(s->rel_node, s->node);
    s->rel_t = s->t;
    s->rel_node_given = s->node_given;
    s->advanced = 1;
}

void chute_i_sim_back_to_release(chute_sim *s)
{
    if (!s->advanced) return;
    memcpy(s->y, s->rel_y, sizeof s->y);
    v3_copy(s->node, s->rel_node);
    double t = s->rel_t;
    int given = s->rel_node_given;
    chute_i_sim_state_changed(s); /* caches, landing, peaks, stage sequence: as after a setter */
    s->t = t;
    s->node_given = given;
}

void chute_i_body_point(const double *b, const double *R, const double p[3], double pos[3], double vel[3])
{
    double rp[3], wxp[3];
    m3_mul_v(rp, R, p);
    v3_add(pos, b, rp);
    v3_cross(wxp, b + 10, p);
    m3_mul_v(wxp, R, wxp);
    v3_add(vel, b + 3, wxp);
}

/* chute_i_check_vec3 under the name "<who> <what>", the name formatted only for a message:
 * every Monte Carlo sample sets its bodies' states, and formatting four names each time
 * was 4 % of a 3-DOF sample. */
static int check_body_vec(chute_sim *s, const char *who, const char *what, const double *v)
{
    if (v && isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2])) return CHUTE_OK;
    char name[64];
    snprintf(name, sizeof name, "%s %s", who, what);
    return chute_i_check_vec3(&s->err, name, v);
}

/* Validates a body state; on success writes it into block b (normalised quaternion). */
static int check_body(chute_sim *s, const char *who, const double r[3], const double q[4], const double v[3],
                      const double w[3], double qn[4])
{
    CH_TRY(check_body_vec(s, who, "position_m", r));
    CH_TRY(check_body_vec(s, who, "velocity_m_s", v));
    CH_TRY(check_body_vec(s, who, "omega_body_rad_s", w));
    if (!q) return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "%s quaternion must not be NULL", who);
    memcpy(qn, q, 4 * sizeof *qn);
    if (quat_normalize(qn) != 0)
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "%s quaternion must be finite and non-zero, got (%g, %g, %g, %g)",
                            who, q[0], q[1], q[2], q[3]);
    return CHUTE_OK;
}

static void put_body(chute_sim *s, double *b, const double r[3], const double qn[4], const double v[3],
                     const double w[3])
{
    v3_copy(b, r);
    v3_copy(b + 3, v);
    memcpy(b + 6, qn, 4 * sizeof *qn);
    v3_copy(b + 10, w);
    chute_i_sim_state_changed(s);
}

int chute_sim_set_canopy_state(chute_sim *s, const double r[3], const double q[4], const double v[3],
                               const double w[3])
{
    SIM_CHECK(s);
    if (!s->canopy) return chute_i_fail(&s->err, CHUTE_E_STATE, "this simulation has no canopy");
    double qn[4];
    CH_TRY(check_body(s, "canopy", r, q, v, w, qn));
    put_body(s, s->y + s->oc, r, qn, v, w);
    return CHUTE_OK;
}

int chute_sim_set_payload_state(chute_sim *s, const double r[3], const double q[4], const double v[3],
                                const double w[3])
{
    SIM_CHECK(s);
    double qn[4];
    CH_TRY(check_body(s, "payload", r, q, v, w, qn));
    put_body(s, s->y, r, qn, v, w);
    return CHUTE_OK;
}

static void put_confluence(chute_sim *s, const double r[3], const double v[3])
{
    v3_copy(s->node, r);
    if (s->massive_node) {
        v3_copy(s->y + s->on, r);
        if (v) v3_copy(s->y + s->on + 3, v);
        else v3_set(s->y + s->on + 3, 0, 0, 0);
    }
    chute_i_sim_state_changed(s);
    s->node_given = 1;
}

int chute_sim_set_confluence_state(chute_sim *s, const double r[3], const double v[3])
{
    SIM_CHECK(s);
    CH_TRY(chute_i_check_vec3(&s->err, "confluence position_m", r));
    if (v) CH_TRY(chute_i_check_vec3(&s->err, "confluence velocity_m_s", v));
    put_confluence(s, r, v);
    return CHUTE_OK;
}

/*
 * The arithmetic is that of the command-line tool's release before it moved here (its
 * landings are pinned to the bit): h = min over bridles of a_z + sqrt(L^2 - (a_x^2 + a_y^2)),
 * the confluence point at p + (0, 0, h), the canopy at conf - riser_attach + (0, 0, L_riser).
 */
int chute_sim_set_level_release(chute_sim *s, const double p[3], const double v[3])
{
    SIM_CHECK(s);
    CH_TRY(chute_i_check_vec3(&s->err, "release payload_position_m", p));
    CH_TRY(chute_i_check_vec3(&s->err, "release velocity_m_s", v));
    double h = INFINITY;
    for (size_t i = 0; i < s->net->nbridles; i++) {
        const chute_i_line *b = &s->net->bridles[i];
        const double *a = s->payload->attach + 3 * b->attach;
        double horiz2 = a[0] * a[0] + a[1] * a[1];
        if (b->L0 * b->L0 <= horiz2)
            return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                                "level release: bridle %zu (%g m) is too short to reach above the payload's mass "
                                "centre from attach point %zu (horizontal distance %g m)",
                                i, b->L0, b->attach, sqrt(horiz2));
        double hi = a[2] + sqrt(b->L0 * b->L0 - horiz2);
        if (hi < h) h = hi;
    }
    const double q[4] = {1, 0, 0, 0}, zero[3] = {0, 0, 0};
    double conf[3] = {p[0], p[1], p[2] + h};
    put_body(s, s->y, p, q, v, zero);
    if (s->canopy) {
        const double *ra = s->canopy->attach;
        double can[3] = {conf[0] - ra[0], conf[1] - ra[1], conf[2] + s->net->riser.L0 - ra[2]};
        put_body(s, s->y + s->oc, can, q, v, zero);
    }
    put_confluence(s, conf, v);
    return CHUTE_OK;
}

int chute_sim_get_confluence_state(const chute_sim *s, double r[3], double v[3])
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (r) v3_copy(r, s->massive_node ? s->y + s->on : s->node);
    if (v) v3_copy(v, s->massive_node ? s->y + s->on + 3 : s->y + 3);
    return CHUTE_OK;
}

int chute_sim_set_time(chute_sim *s, double t)
{
    SIM_CHECK(s);
    CH_TRY(chute_i_check_finite(&s->err, "time_s", t));
    s->t = t;
    s->k1_valid = 0;
    s->st.started = 0; /* the release time is the time the sequence begins at */
    s->advanced = 0;   /* and the state at that time is the release */
    return CHUTE_OK;
}

int chute_sim_get_time(const chute_sim *s, double *t)
{
    if (!s || !t) return CHUTE_E_INVALID_ARG;
    *t = s->t;
    return CHUTE_OK;
}

static void get_body(const double *b, double r[3], double q[4], double v[3], double w[3])
{
    if (r) v3_copy(r, b);
    if (v) v3_copy(v, b + 3);
    if (q) memcpy(q, b + 6, 4 * sizeof *q);
    if (w) v3_copy(w, b + 10);
}

int chute_sim_get_canopy_state(const chute_sim *s, double r[3], double q[4], double v[3], double w[3])
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (!s->canopy) return CHUTE_E_STATE;
    get_body(s->y + s->oc, r, q, v, w);
    return CHUTE_OK;
}

int chute_sim_get_payload_state(const chute_sim *s, double r[3], double q[4], double v[3], double w[3])
{
    if (!s) return CHUTE_E_INVALID_ARG;
    get_body(s->y, r, q, v, w);
    return CHUTE_OK;
}

int chute_sim_get_state_vector(const chute_sim *s, double *state, size_t capacity, size_t *n)
{
    if (!s || !n) return CHUTE_E_INVALID_ARG;
    *n = s->ny;
    if (!state) return CHUTE_OK;
    if (capacity < s->ny) return CHUTE_E_BUFFER;
    memcpy(state, s->y, s->ny * sizeof *state);
    return CHUTE_OK;
}

int chute_sim_set_state_vector(chute_sim *s, const double *state, size_t n)
{
    SIM_CHECK(s);
    if (!state) return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "state vector must not be NULL");
    if (n != s->ny)
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "state vector length must be %zu, got %zu", s->ny, n);
    CH_TRY(chute_i_check_array_finite(&s->err, "state", n, state));
    /* Checked on a copy: a rejected vector leaves the state as it was. */
    double y[CH_MAX_STATE];
    memcpy(y, state, n * sizeof *state);
    if (quat_normalize(y + 6) != 0)
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "state vector: the payload quaternion state[6..9] is zero");
    if (s->canopy && quat_normalize(y + s->oc + 6) != 0)
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "state vector: the canopy quaternion state[%zu..%zu] is zero",
                            s->oc + 6, s->oc + 9);
    memcpy(s->y, y, n * sizeof *y);
    if (s->massive_node) v3_copy(s->node, s->y + s->on);
    s->k1_valid = 0;
    s->landed = 0;
    s->centroid_valid = 0; /* keep the node as a warm start, without a predictor jump */
    s->cache.valid = 0;
    s->zones_valid = 0;
    s->node_given = 1;
    return CHUTE_OK;
}

int chute_sim_tilt_canopy(chute_sim *s, const double axis[3], double angle)
{
    SIM_CHECK(s);
    if (!s->canopy) return chute_i_fail(&s->err, CHUTE_E_STATE, "this simulation has no canopy");
    CH_TRY(chute_i_check_vec3(&s->err, "tilt axis", axis));
    CH_TRY(chute_i_check_finite(&s->err, "tilt angle_rad", angle));
    double n = v3_norm(axis);
    if (axis[0] == 0.0 && axis[1] == 0.0 && axis[2] == 0.0)
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "tilt axis must not be zero");
    /* The axis is divided by its norm below, computed as sqrt(a.a): when a.a overflows (a norm
     * above 2^512 = 1.3e154) that would be a rotation by nothing, and when it is denormal or 0
     * (a norm below 2^-511 = 1.5e-154) a wrong direction or an infinite quaternion. */
    if (!isfinite(n) || !(v3_dot(axis, axis) >= DBL_MIN))
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                            "tilt axis (%g, %g, %g) must have a norm in [1.5e-154, 1.3e+154] (it is a direction), "
                            "got %g", axis[0], axis[1], axis[2], n);
    double *b = s->y + s->oc, R[9], A[3], rel[3];
    quat_to_matrix(R, b + 6);
    m3_mul_v(A, R, s->canopy->attach);
    v3_add(A, A, b); /* the riser attach point, inertial */
    double h = 0.5 * angle, sh = sin(h) / n;
    double qr[4] = {cos(h), axis[0] * sh, axis[1] * sh, axis[2] * sh}, Rr[9];
    quat_to_matrix(Rr, qr);
    v3_sub(rel, b, A);
    m3_mul_v(rel, Rr, rel);
    v3_add(b, A, rel);
    double qn[4];
    quat_mul(qn, qr, b + 6);
    quat_normalize(qn);
    memcpy(b + 6, qn, sizeof qn);
    s->k1_valid = 0;
    s->zones_valid = 0;
    return CHUTE_OK;
}

/* ---------------------------------------------------------------- diagnostics */

int chute_sim_get_line_count(const chute_sim *s, size_t *count)
{
    if (!s || !count) return CHUTE_E_INVALID_ARG;
    *count = s->nlines;
    return CHUTE_OK;
}

int chute_sim_get_line_tensions(const chute_sim *s, size_t capacity, double *T, int *slack)
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (capacity < s->nlines) return CHUTE_E_BUFFER;
    for (size_t i = 0; i < s->nlines; i++) {
        if (T) T[i] = s->tension[i];
        if (slack) {
            /* Round-off of a line resting at its unstretched length gives tensions of order
             * k eps L0 (e.g. 4e-10 N for 1e6 N/m and 2 m): such a line is slack. */
            const chute_i_line *l = s->cl[i].line;
            double k = l->k;
            if (l->law.n) chute_i_table_eval_extrap(&l->law, 0, l->law.x[l->law.n - 1], &k);
            slack[i] = s->tension[i] <= s->force_tol + 64.0 * DBL_EPSILON * k * l->L0;
        }
    }
    return CHUTE_OK;
}

int chute_sim_get_canopy_alpha(const chute_sim *s, double *alpha_deg)
{
    if (!s || !alpha_deg) return CHUTE_E_INVALID_ARG;
    *alpha_deg = s->alpha_deg;
    return CHUTE_OK;
}

int chute_sim_get_max_alpha(const chute_sim *s, double *alpha_deg)
{
    if (!s || !alpha_deg) return CHUTE_E_INVALID_ARG;
    *alpha_deg = s->max_alpha_deg;
    return CHUTE_OK;
}

static double body_kinetic(const double *b, double m, const double *J)
{
    double Jw[3];
    m3_mul_v(Jw, J, b + 10);
    return 0.5 * m * v3_dot(b + 3, b + 3) + 0.5 * v3_dot(b + 10, Jw);
}

int chute_sim_get_energy(const chute_sim *s, double *kin, double *grav, double *strain)
{
    if (!s) return CHUTE_E_INVALID_ARG;
    double K = body_kinetic(s->y, s->payload->mass, s->payload->J);
    double G = s->payload->mass * s->g * s->y[2];
    if (s->canopy) {
        K += body_kinetic(s->y + s->oc, s->canopy->mass, s->canopy->J);
        G += s->canopy->mass * s->g * s->y[s->oc + 2];
    }
    if (s->massive_node) {
        double m = s->net->confluence_mass;
        K += 0.5 * m * v3_dot(s->y + s->on + 3, s->y + s->on + 3);
        G += m * s->g * s->y[s->on + 2];
    }
    /* Strain energy from the current line lengths: recompute the line ends at this state
     * (none while the canopy is packed: the lines are not laid out yet). */
    double E = 0.0, Rp[9], Rc[9], end[3], vel[3];
    size_t nlines = s->staged && s->st.phase == CH_PHASE_PACKED ? 0 : s->nlines;
    quat_to_matrix(Rp, s->y + 6);
    if (s->canopy) quat_to_matrix(Rc, s->y + s->oc + 6);
    const double *node = s->massive_node ? s->y + s->on : s->node;
    for (size_t i = 0; i < nlines; i++) {
        const chute_i_line *l = s->cl[i].line;
        if (i < s->net->nbridles) chute_i_body_point(s->y, Rp, s->payload->attach + 3 * l->attach, end, vel);
        else if (s->canopy) chute_i_body_point(s->y + s->oc, Rc, s->canopy->attach, end, vel);
        else v3_copy(end, s->net->anchor);
        double d[3];
        v3_sub(d, end, node);
        E += chute_i_line_energy(l, v3_norm(d) - l->L0);
    }
    if (kin) *kin = K;
    if (grav) *grav = G;
    if (strain) *strain = E;
    return CHUTE_OK;
}

/* ---------------------------------------------------------------- snapshots */

void chute_i_sim_save_to(chute_sim *s, chute_i_snapshot *p)
{
    size_t n = s->nlines;
    memcpy(p->y, s->y, sizeof p->y);
    memcpy(p->k1, s->k1, sizeof p->k1);
    v3_copy(p->node, s->node);
    v3_copy(p->centroid, s->ends_centroid);
    p->t = s->t;
    p->zone[0] = s->zone[0];
    p->zone[1] = s->zone[1];
    p->zones_valid = s->zones_valid;
    p->k1_valid = s->k1_valid;
    p->centroid_valid = s->centroid_valid;
    p->geo = s->geo;
    p->alpha_deg = s->alpha_deg;
    p->max_alpha_deg = s->max_alpha_deg;
    p->max_riser = s->max_riser;
    p->max_riser_t = s->max_riser_t;
    p->pk = s->pk;
    p->canopy_force2 = s->canopy_force2;
    if (s->staged) p->st = s->st;
    v3_copy(p->wind_payload, s->wind_payload);
    p->cache_valid = s->cache.valid;
    memcpy(p->cache_H, s->cache.H, sizeof p->cache_H);
    memcpy(p->cache_LD, s->cache.LD, sizeof p->cache_LD);
    memcpy(p->cache_lin, s->cache.lin, 5 * n * sizeof *p->cache_lin);
    memcpy(p->cache_ends, s->cache.ends, 3 * n * sizeof *p->cache_ends);
    memcpy(p->tension, s->tension, n * sizeof *p->tension);
}

void chute_i_sim_save(chute_sim *s) { chute_i_sim_save_to(s, &s->snap); }

void chute_i_sim_restore_from(chute_sim *s, const chute_i_snapshot *p, int exact)
{
    size_t n = s->nlines;
    memcpy(s->y, p->y, sizeof p->y);
    memcpy(s->k1, p->k1, sizeof p->k1);
    v3_copy(s->node, p->node);
    v3_copy(s->ends_centroid, p->centroid);
    s->t = p->t;
    s->zone[0] = p->zone[0];
    s->zone[1] = p->zone[1];
    s->zones_valid = p->zones_valid;
    s->k1_valid = p->k1_valid;
    s->geo = p->geo;
    if (s->staged) s->st = p->st; /* where the sequence was is part of the state */
    if (!exact) {
        /* Restart: the solver starts from the saved node with the centroid predictor, as the
         * landing search always has (its landings are pinned to the bit; the cached
         * linearisation would serve as well but would change the Newton warm starts). */
        s->cache.valid = 0;
        return;
    }
    s->centroid_valid = p->centroid_valid;
    s->alpha_deg = p->alpha_deg;
    s->max_alpha_deg = p->max_alpha_deg;
    s->max_riser = p->max_riser;
    s->max_riser_t = p->max_riser_t;
    s->pk = p->pk;
    s->canopy_force2 = p->canopy_force2;
    v3_copy(s->wind_payload, p->wind_payload);
    s->cache.valid = p->cache_valid;
    memcpy(s->cache.H, p->cache_H, sizeof p->cache_H);
    memcpy(s->cache.LD, p->cache_LD, sizeof p->cache_LD);
    memcpy(s->cache.lin, p->cache_lin, 5 * n * sizeof *s->cache.lin);
    memcpy(s->cache.ends, p->cache_ends, 3 * n * sizeof *s->cache.ends);
    memcpy(s->tension, p->tension, n * sizeof *s->tension);
}

void chute_i_sim_restore(chute_sim *s, int exact) { chute_i_sim_restore_from(s, &s->snap, exact); }
