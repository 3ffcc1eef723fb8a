/*
 * The equations of motion (paper Eqs. 1-21): gravity, aerodynamics of payload and canopy in
 * the wind at their positions, tension-only lines meeting at the confluence point (massless:
 * solved by Newton at every evaluation; or a point mass), rigid-body dynamics of both bodies.
 * This is the hot path: the order of every floating-point operation is part of the results.
 *
 * Calls: sim_state.c (a body point's motion), inflation.c (the drag areas), the confluence
 * solver and the wind and atmosphere models. Called by sim_step.c (RK4) and sim_modes.c.
 */
#include <stdio.h>
#include "atmosphere_density.h"
#include "sim_internal.h"
#include "vec3.h"

/* Density at altitude z; an altitude outside the atmosphere model is a failure. */
static int density(chute_sim *s, double z, double *rho)
{
    int rc = chute_i_atmosphere_density_exact(s->atm, z, rho);
    if (rc != CHUTE_OK)
        return chute_i_fail(&s->err, CHUTE_E_DIVERGED, "altitude %g m is outside the atmosphere model", z);
    return CHUTE_OK;
}


/* Wind on body b (0 payload, 1 canopy) at its position pos and time t: in its locked gust
 * zone when steps are split at zone crossings, else in the zone of its altitude. */
static int wind_at(chute_sim *s, int b, const double pos[3], double t, double w[3])
{
    if (!s->wind) {
        v3_set(w, 0, 0, 0);
        return CHUTE_OK;
    }
    int rc = chute_i_sim_wind_eval(s, s->wind, pos, t, s->split_zones && s->zones_valid ? s->zone[b] : (size_t)-1,
                                   w);
    if (rc != CHUTE_OK) {
        char why[256];
        chute_i_wind_failure_reason(s->wind, pos, t, why, sizeof why);
        return chute_i_fail(&s->err, rc, "the wind field failed for the %s at (%.6g, %.6g, %.6g) m, t = %.6g s%s",
                            b ? "canopy" : "payload", pos[0], pos[1], pos[2], t, why);
    }
    return CHUTE_OK;
}

void chute_i_sim_sync_zones(chute_sim *s)
{
    if (s->wind && chute_i_wind_has_zones(s->wind)) {
        s->zone[0] = chute_i_wind_zone_of(s->wind, s->y[2]);
        s->zone[1] = s->canopy ? chute_i_wind_zone_of(s->wind, s->y[s->oc + 2]) : 0;
    }
    s->zones_valid = 1;
}


/* Rotational dynamics in body axes (Eqs. 2, 6): J domega = M_b - omega x J omega. */
static void euler(const double *J, const double *Jinv, const double *w, const double Mb[3], double dw[3])
{
    double Jw[3], wJw[3], rhs[3];
    m3_mul_v(Jw, J, w);
    v3_cross(wJw, w, Jw);
    v3_sub(rhs, Mb, wJw);
    m3_mul_v(dw, Jinv, rhs);
}

/* Massless confluence point (Eq. 21): warm start, predictor and Newton solve (inlined into
 * both forms of rhs_open, as it was into the one equations-of-motion function before). */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline int solve_node(chute_sim *s, double t, double node_v[3])
{
    const chute_network *net = s->net;
    size_t nb = net->nbridles;
    /* Predictor: move the warm start with the mean of the line ends since the last solve,
     * so that Newton only corrects for the network's deformation, not its travel. */
    double cen[3] = {0, 0, 0};
    for (size_t i = 0; i < s->nlines; i++) v3_axpy(cen, 1.0 / (double)s->nlines, s->cl[i].end);
    if (s->centroid_valid && chute_i_confluence_predict(&s->cache, s->cl, s->nlines, s->node)) {
        /* first-order response of the node to the ends' motion */
    } else if (s->centroid_valid) {
        for (int k = 0; k < 3; k++) s->node[k] += cen[k] - s->ends_centroid[k];
    } else if (!s->node_given) {
        /* Cold start: one riser length from its upper end toward the bridles' ends. */
        double top[3], c[3] = {0, 0, 0}, d[3];
        v3_copy(top, s->cl[nb].end);
        for (size_t i = 0; i < nb; i++) v3_axpy(c, 1.0 / (double)nb, s->cl[i].end);
        v3_sub(d, c, top);
        double dn = v3_norm(d);
        if (dn > 0.0) {
            v3_copy(s->node, top);
            v3_axpy(s->node, net->riser.L0 / dn, d);
        } else {
            v3_copy(s->node, c);
        }
    }
    v3_copy(s->ends_centroid, cen);
    s->centroid_valid = 1;
    chute_i_conf_stats st = {0, 0.0, 0};
    int rc = chute_i_confluence_solve_cached(s->cl, s->nlines, s->force_tol, s->max_iter, s->node, node_v, &st,
                                             &s->cache);
    s->counter[CHUTE_COUNTER_NEWTON_ITERATIONS] += (uint64_t)st.iterations;
    if (st.inexact) s->counter[CHUTE_COUNTER_INEXACT_SOLVES]++;
    if (rc == CHUTE_E_DIVERGED)
        return chute_i_fail(&s->err, CHUTE_E_DIVERGED, "a line end became non-finite at t = %.6g s", t);
    if (rc != CHUTE_OK)
        return chute_i_fail(&s->err, CHUTE_E_SOLVER,
                            "confluence-point Newton solver did not converge at t = %.6g s: residual %.3g N after %d "
                            "iterations", t, st.residual, st.iterations);
    return CHUTE_OK;
}

/*
 * The payload's aerodynamics (Eq. 15) at its mass centre, added to Fp (which holds its
 * gravity): density, wind and air-relative velocity at the payload come back for the rest of
 * the evaluation. Shared by the packed and the open equations of motion.
 */
static inline int payload_aero(chute_sim *s, const double *P, const double *Rp, double t, double Fp[3], double *rho,
                               double w[3], double vair[3])
{
    const chute_payload *pl = s->payload;
    CH_TRY(density(s, P[2], rho));
    s->rho_payload = *rho;
    CH_TRY(wind_at(s, 0, P, t, w));
    v3_copy(s->wind_payload, w);
    v3_sub(vair, P + 3, w);
    if (pl->coef.n) {
        double Fa[3];
        chute_i_axial_normal_force(&pl->coef, &s->coef_hint[0], 1.0, 1.0, pl->area, *rho, Rp, vair, Fa);
        v3_add(Fp, Fp, Fa);
    } else {
        v3_axpy(Fp, -0.5 * *rho * pl->c_d * pl->area * v3_norm(vair), vair);
    }
    return CHUTE_OK;
}

/*
 * Before line stretch (stages.c): the payload flies alone, carrying the packed canopy (and a
 * massive confluence point) as added mass (m = m_p + m_c [+ m_x]) with its own inertia J_p
 * (the pack's inertia left out) and its own aerodynamics; a deployed drogue pulls at its
 * attach point with F = -1/2 rho (C_D S)(t) |v_a| v_a, v_a the attach point's velocity
 * through the air (the wind at the payload). The canopy's and confluence point's blocks move
 * with the payload's translation (same derivatives), so that they sit on it when the lines
 * stretch; no line carries tension.
 */
#if defined(__GNUC__)
__attribute__((noinline))
#endif
static int packed_rhs(chute_sim *s, double t, const double *y, double *dy)
{
    const chute_payload *pl = s->payload;
    const double *P = y;
    double Rp[9];
    quat_to_matrix(Rp, P + 6);
    double m = pl->mass + s->canopy->mass + (s->massive_node ? s->net->confluence_mass : 0.0);
    double Fp[3] = {0.0, 0.0, -m * s->g}, Mp[3] = {0, 0, 0}, rho, w[3], vair[3];
    CH_TRY(payload_aero(s, P, Rp, t, Fp, &rho, w, vair));
    double cda = chute_i_drogue_area(s, t);
    if (cda > 0.0) {
        double pa[3], va[3], arm[3], Fd[3], md[3];
        chute_i_body_point(P, Rp, s->drogue_attach, pa, va);
        v3_sub(va, va, w);
        v3_scale(Fd, va, -0.5 * rho * cda * v3_norm(va));
        v3_add(Fp, Fp, Fd);
        v3_sub(arm, pa, P);
        v3_cross(md, arm, Fd);
        v3_add(Mp, Mp, md);
    }
    v3_copy(dy, P + 3);
    v3_scale(dy + 3, Fp, 1.0 / m);
    quat_derivative(dy + 6, P + 6, P + 10);
    double Mb[3];
    m3_tmul_v(Mb, Rp, Mp);
    euler(pl->J, pl->Jinv, P + 10, Mb, dy + 10);
    double *dc = dy + s->oc;
    v3_copy(dc, y + s->oc + 3);
    v3_copy(dc + 3, dy + 3);
    for (int k = 6; k < CH_BODY; k++) dc[k] = 0.0;
    if (s->massive_node) {
        v3_copy(dy + s->on, y + s->on + 3);
        v3_copy(dy + s->on + 3, dy + 3);
    } else {
        v3_copy(s->node, P);
    }
    for (size_t i = 0; i < s->nlines; i++) s->tension[i] = 0.0;
    s->alpha_deg = 0.0;
    s->canopy_force2 = 0.0;
    return CHUTE_OK;
}

/*
 * The equations of motion once the canopy is a body. ext is a compile-time constant: the
 * fully open system without step control (ext = 0, the paper's and 1.0's) is compiled
 * without a trace of the stages (no area fraction, no load diagnostic), so that its hot
 * path costs what it did; ext = 1 adds them.
 */
#if defined(__GNUC__)
__attribute__((always_inline))
#endif
static inline int rhs_open(chute_sim *s, double t, const double *y, double *dy, const int ext)
{
    s->counter[CHUTE_COUNTER_RHS_EVALUATIONS]++;
    const chute_payload *pl = s->payload;
    const double *P = y;
    double Rp[9];
    quat_to_matrix(Rp, P + 6);

    /* Payload: gravity (Eq. 16) and aerodynamics (Eq. 15) at the mass centre. */
    double Fp[3] = {0.0, 0.0, -pl->mass * s->g}, Mp[3] = {0, 0, 0}, rho, w[3], vair[3];
    CH_TRY(payload_aero(s, P, Rp, t, Fp, &rho, w, vair));

    /* Line ends: payload attach points and the riser's upper end. */
    const chute_network *net = s->net;
    size_t nb = net->nbridles;
    for (size_t i = 0; i < nb; i++)
        chute_i_body_point(P, Rp, pl->attach + 3 * net->bridles[i].attach, s->cl[i].end, s->cl[i].vel);
    const double *C = s->canopy ? y + s->oc : NULL;
    double Rc[9];
    if (C) {
        quat_to_matrix(Rc, C + 6);
        chute_i_body_point(C, Rc, s->canopy->attach, s->cl[nb].end, s->cl[nb].vel);
    } else {
        v3_copy(s->cl[nb].end, net->anchor);
        v3_set(s->cl[nb].vel, 0, 0, 0);
    }

    /* Confluence point: massless balance (Eq. 21) or a point mass. */
    double node_v[3];
    if (s->massive_node) {
        v3_copy(s->node, y + s->on);
        v3_copy(node_v, y + s->on + 3);
    } else {
        CH_TRY(solve_node(s, t, node_v));
    }

    /* Line forces (Eq. 17): tension T along u from the node to the line's end; the end feels -T u. */
    double Fnode[3] = {0, 0, 0}, Fr[3] = {0, 0, 0};
    for (size_t i = 0; i < s->nlines; i++) {
        const chute_i_line *l = s->cl[i].line;
        double d[3];
        v3_sub(d, s->cl[i].end, s->node);
        double L = v3_norm(d);
        if (!(L <= s->max_stretch * l->L0)) {
            char who[32];
            if (i == nb) snprintf(who, sizeof who, "riser");
            else snprintf(who, sizeof who, "bridle %zu", i);
            return chute_i_fail(&s->err, CHUTE_E_DIVERGED,
                                "%s stretched to %.4g m, %.3g times its unstretched %.4g m, at t = %.6g s", who, L,
                                L / l->L0, l->L0, t);
        }
        double T = 0.0;
        if (L > l->L0) {
            double u[3], rel[3];
            v3_scale(u, d, 1.0 / L);
            v3_sub(rel, s->cl[i].vel, node_v);
            T = chute_i_line_tension(l, L, l->c > 0.0 ? v3_dot(u, rel) : 0.0, NULL);
            v3_axpy(Fnode, T, u);
            double f[3], arm[3], m[3];
            v3_scale(f, u, -T);
            if (i < nb) {
                v3_add(Fp, Fp, f);
                v3_sub(arm, s->cl[i].end, P); /* Eq. 20 with the lever from the mass centre */
                v3_cross(m, arm, f);
                v3_add(Mp, Mp, m);
            } else {
                v3_copy(Fr, f);
            }
        }
        s->tension[i] = T;
    }

    /* Payload equations (Eqs. 5, 6). */
    v3_copy(dy, P + 3);
    v3_scale(dy + 3, Fp, 1.0 / pl->mass);
    quat_derivative(dy + 6, P + 6, P + 10);
    double Mb[3];
    m3_tmul_v(Mb, Rp, Mp);
    euler(pl->J, pl->Jinv, P + 10, Mb, dy + 10);

    if (C) {
        const chute_canopy *cp = s->canopy;
        double rc_, wc[3], va[3], Fa[3], F[3] = {0.0, 0.0, -cp->mass * s->g}, M[3] = {0, 0, 0};
        CH_TRY(density(s, C[2], &rc_));
        CH_TRY(wind_at(s, 1, C, t, wc));
        v3_sub(va, C + 3, wc);
        /* While it inflates (stages), the canopy's drag area is f S0 and its enclosed air
         * f^1.5 of the full (~ D^3); fully open (always without stages) f = 1. */
        double f = ext && s->staged ? chute_i_area_fraction(s, t) : 1.0;
        s->alpha_deg = chute_i_axial_normal_force(&cp->coef, &s->coef_hint[1], cp->ct_scale, cp->cn_scale, ext ? f * cp->S0 : cp->S0, rc_, Rc,
                                          va, Fa);
        if (ext && s->step_control) s->canopy_force2 = v3_dot(Fa, Fa);
        v3_add(F, F, Fa);
        /* Aerodynamic moment about the mass centre: force at the centre of pressure (Eq. 13). */
        double zb[3] = {Rc[2], Rc[5], Rc[8]}, arm[3], m[3];
        v3_scale(arm, zb, cp->l_p);
        v3_cross(m, arm, Fa);
        v3_add(M, M, m);
        /* Riser force at the attach point. */
        v3_add(F, F, Fr);
        v3_sub(arm, s->cl[nb].end, C);
        v3_cross(m, arm, Fr);
        v3_add(M, M, m);
        /* Eqs. 1, 3, 4: inertial acceleration in body axes is M_p^-1 R^T F, with the enclosed
         * air added laterally (and axially if asked), taken at the canopy's altitude. */
        double ma = 3.14159265358979323846 * cp->D0 * cp->D0 * cp->D0 * rc_ / 12.0;
        if (ext && f != 1.0) ma *= f * sqrt(f);
        double Fb[3], ab[3];
        m3_tmul_v(Fb, Rc, F);
        ab[0] = Fb[0] / (cp->mass + cp->am_lateral * ma);
        ab[1] = Fb[1] / (cp->mass + cp->am_lateral * ma);
        ab[2] = Fb[2] / (cp->mass + cp->am_axial * ma);
        double *dc = dy + s->oc;
        v3_copy(dc, C + 3);
        m3_mul_v(dc + 3, Rc, ab);
        quat_derivative(dc + 6, C + 6, C + 10);
        m3_tmul_v(Mb, Rc, M);
        euler(cp->J, cp->Jinv, C + 10, Mb, dc + 10);
    } else {
        s->alpha_deg = 0.0;
    }

    if (s->massive_node) {
        double m = net->confluence_mass;
        v3_copy(dy + s->on, y + s->on + 3);
        v3_scale(dy + s->on + 3, Fnode, 1.0 / m);
        dy[s->on + 5] -= s->g;
    }
    return CHUTE_OK;
}

int chute_i_sim_rhs(chute_sim *s, double t, const double *y, double *dy)
{
    if (!(s->staged | s->step_control)) return rhs_open(s, t, y, dy, 0);
    if (s->staged && s->st.phase == CH_PHASE_PACKED) {
        s->counter[CHUTE_COUNTER_RHS_EVALUATIONS]++;
        return packed_rhs(s, t, y, dy);
    }
    return rhs_open(s, t, y, dy, 1);
}
