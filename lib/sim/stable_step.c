/*
 * The stable step of classical RK4 for a simulation, from its stiffest line mode (step auto,
 * docs/model.md "Step control"), and the step control's plan: into how many sub-steps a step
 * at the current line load is cut (sim_dispatch.c takes them).
 *
 * Calls: nothing of the stepping (an analysis of the system and its current tensions).
 * Called by sim_dispatch.c (auto step, the plan), stages.c (is the step control due?).
 *
 * RK4 is stable on an undamped mode of angular frequency omega when omega dt <= 2 sqrt(2)
 * (the stability region's reach along the imaginary axis). The line modes are the fast
 * ones: small motions of the two rigid bodies (and of a massive confluence point) against
 * the lines' axial stiffness. With every line taut at its stiffness k (a line law: its
 * steepest segment), the elongation of line i for small displacements is
 *     de_i = u_i . (dr_b + dtheta_b x rho_i) - u_i . dx,
 * (u_i from the confluence point to the line's end on body b, rho_i the lever from b's mass
 * centre, dx the confluence point's displacement), so the stiffness matrix is
 *     K = sum_i k_i g_i g_i^T,   g_i = [u_i at b's translation, rho_i x u_i at its rotation, -u_i at x].
 * A massless confluence point is condensed out (K_bb - K_bx K_xx^-1 K_xb: it sits where the
 * forces balance); the mass matrix is diag(m_p, J_p, m_c, J_c[, m_x]) in inertial axes.
 * omega_max^2 is the largest eigenvalue of L^-1 K L^-T, M = L L^T (Cholesky), found by
 * cyclic Jacobi rotations (at most 15 x 15).
 *
 * Geometry: with a canopy, the hanging arrangement of chute_sim_set_level_release (payload
 * level, lines vertical above it), whatever the current state: a staged descent begins
 * with the canopy packed, and the estimate should describe the system, not the instant.
 * Without a canopy (a fixed anchor, case S), the current state. Added mass is left out: it
 * only adds inertia, so the estimate bounds every line mode's frequency from above. Line
 * tensions (the geometric stiffness T/L across a line) and damping are left out too: at the
 * strains of a descent they are small against k along the line.
 */
#include <string.h>
#include "sim_internal.h"
#include "vec3.h"

#define NDOF_MAX 15

/* Steepest slope of a line's law (its stiffness for a linear line). */
static double line_stiffness(const chute_i_line *l)
{
    if (!l->law.n) return l->k;
    double kmax = 0.0;
    for (size_t j = 0; j + 1 < l->law.n; j++) {
        double dx = l->law.x[j + 1] - l->law.x[j];
        double slope = (l->law.y[j + 1] - l->law.y[j]) / dx; /* column 0 of the table */
        if (slope > kmax) kmax = slope;
    }
    return kmax;
}

/* Cholesky of an n x n SPD matrix in place (lower triangle); -1 if not positive definite. */
static int cholesky(double *A, int n)
{
    for (int j = 0; j < n; j++) {
        double d = A[j * n + j];
        for (int k = 0; k < j; k++) d -= A[j * n + k] * A[j * n + k];
        if (!(d > 0.0)) return -1;
        d = sqrt(d);
        A[j * n + j] = d;
        for (int i = j + 1; i < n; i++) {
            double v = A[i * n + j];
            for (int k = 0; k < j; k++) v -= A[i * n + k] * A[j * n + k];
            A[i * n + j] = v / d;
        }
        for (int i = 0; i < j; i++) A[i * n + j] = 0.0;
    }
    return 0;
}

/* Largest eigenvalue of a symmetric n x n matrix (destroyed) by cyclic Jacobi rotations. */
static double max_eigenvalue(double *A, int n)
{
    for (int sweep = 0; sweep < 60; sweep++) {
        double off = 0.0, diag = 0.0;
        for (int i = 0; i < n; i++) {
            diag += A[i * n + i] * A[i * n + i];
            for (int j = i + 1; j < n; j++) off += A[i * n + j] * A[i * n + j];
        }
        if (off <= 1e-30 * diag || off == 0.0) break;
        for (int p = 0; p < n; p++)
            for (int q = p + 1; q < n; q++) {
                double apq = A[p * n + q];
                if (apq == 0.0) continue;
                double theta = (A[q * n + q] - A[p * n + p]) / (2.0 * apq);
                double t = (theta >= 0.0 ? 1.0 : -1.0) / (fabs(theta) + sqrt(theta * theta + 1.0));
                double c = 1.0 / sqrt(t * t + 1.0), sn = t * c;
                for (int k = 0; k < n; k++) { /* columns p, q */
                    double akp = A[k * n + p], akq = A[k * n + q];
                    A[k * n + p] = c * akp - sn * akq;
                    A[k * n + q] = sn * akp + c * akq;
                }
                for (int k = 0; k < n; k++) { /* rows p, q */
                    double apk = A[p * n + k], aqk = A[q * n + k];
                    A[p * n + k] = c * apk - sn * aqk;
                    A[q * n + k] = sn * apk + c * aqk;
                }
            }
    }
    double m = 0.0;
    for (int i = 0; i < n; i++)
        if (A[i * n + i] > m) m = A[i * n + i];
    return m;
}

/* Inertia J (body axes) of a body with rotation R, in inertial axes: R J R^T. */
static void inertial_inertia(const double *R, const double *J, double out[9])
{
    double RJ[9];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            RJ[i * 3 + j] = 0.0;
            for (int k = 0; k < 3; k++) RJ[i * 3 + j] += R[i * 3 + k] * J[k * 3 + j];
        }
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            out[i * 3 + j] = 0.0;
            for (int k = 0; k < 3; k++) out[i * 3 + j] += RJ[i * 3 + k] * R[j * 3 + k];
        }
}

/* The geometry the estimate uses: body poses and the confluence point (see the top). */
typedef struct geometry {
    double rp[3], Rp[9], rc[3], Rc[9], x[3];
} geometry;

static void hanging_geometry(const chute_sim *s, geometry *g)
{
    static const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    double h = HUGE_VAL;
    for (size_t i = 0; i < s->net->nbridles; i++) {
        const chute_i_line *b = &s->net->bridles[i];
        const double *a = s->payload->attach + 3 * b->attach;
        double disc = b->L0 * b->L0 - (a[0] * a[0] + a[1] * a[1]);
        double hi = a[2] + sqrt(disc > 0.0 ? disc : 0.0);
        if (hi < h) h = hi;
    }
    v3_set(g->rp, 0, 0, 0);
    memcpy(g->Rp, I, sizeof I);
    memcpy(g->Rc, I, sizeof I);
    v3_set(g->x, 0, 0, h);
    const double *ra = s->canopy->attach;
    v3_set(g->rc, -ra[0], -ra[1], h + s->net->riser.L0 - ra[2]);
}

/* Node balance of the hanging geometry under a unit riser pull: each bridle's share of the
 * riser tension (the elastic response of the node, payload held: T_b = k_b (-u_b . dx),
 * K_xx dx = the riser's direction), into share[]; 0 for the riser itself. */
static void bridle_shares(const chute_sim *s, const geometry *g, int canopy, double *share)
{
    double Kxx[9] = {0}, ur[3] = {0, 0, 1}, u[64 * 3];
    size_t nb = s->net->nbridles;
    for (size_t i = 0; i < s->nlines && i < 64; i++) share[i] = 0.0;
    if (canopy || !s->net->has_anchor) {
        v3_set(ur, 0, 0, 1);
    } else {
        v3_sub(ur, s->net->anchor, g->x);
        double n = v3_norm(ur);
        if (n > 0.0) v3_scale(ur, ur, 1.0 / n);
    }
    for (size_t i = 0; i < nb && i < 64; i++) {
        double rho[3], end[3];
        m3_mul_v(rho, g->Rp, s->payload->attach + 3 * s->net->bridles[i].attach);
        v3_add(end, g->rp, rho);
        v3_sub(u + 3 * i, end, g->x);
        double L = v3_norm(u + 3 * i);
        if (L > 0.0) v3_scale(u + 3 * i, u + 3 * i, 1.0 / L);
        double k = line_stiffness(&s->net->bridles[i]);
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++) Kxx[a * 3 + b] += k * u[3 * i + a] * u[3 * i + b];
    }
    double Ki[9], dx[3];
    if (m3_inverse(Ki, Kxx) == 0.0) return;
    m3_mul_v(dx, Ki, ur);
    for (size_t i = 0; i < nb && i < 64; i++) {
        double T = -line_stiffness(&s->net->bridles[i]) * v3_dot(u + 3 * i, dx);
        share[i] = T > 0.0 ? T : 0.0;
    }
    share[s->nlines - 1] = 1.0;
}

/*
 * The stable step with the riser at tension T_r (the bridles at their shares of it): the
 * stiffness matrix also holds each line's geometric stiffness, (T/L)(I - u u^T) on the
 * motion of its end across it, and the change of the line force's moment when its body
 * turns, (F . rho)(I - ...) (a pendulum's stiffness). At the riser's attach point 19 m from
 * the canopy's mass centre on a 2 m riser, the first of these is what limits the step during
 * an opening: omega^2 ~ (T/L) l^2 / J (docs/model.md, "Step control").
 */
static int stable_step_at(const chute_sim *s, double T_r, double *dt)
{
    geometry g;
    int canopy = s->canopy != NULL;
    if (canopy) {
        hanging_geometry(s, &g);
    } else {
        v3_copy(g.rp, s->y);
        quat_to_matrix(g.Rp, s->y + 6);
        v3_copy(g.x, s->massive_node ? s->y + s->on : s->node);
    }
    /* DOFs: payload 0-5, canopy 6-11 (if any), the confluence point last (3). */
    int nb = canopy ? 12 : 6, n = nb + 3;
    double K[NDOF_MAX * NDOF_MAX] = {0}, share[64];
    if (s->nlines > 64) return CHUTE_E_STATE;
    bridle_shares(s, &g, canopy, share);
    for (size_t i = 0; i < s->nlines; i++) {
        const chute_i_line *l = s->cl[i].line;
        int is_riser = i + 1 == s->nlines;
        double end[3], rho[3], gi[NDOF_MAX] = {0};
        int off = -1;
        if (!is_riser) {
            m3_mul_v(rho, g.Rp, s->payload->attach + 3 * l->attach);
            v3_add(end, g.rp, rho);
            off = 0;
        } else if (canopy) {
            m3_mul_v(rho, g.Rc, s->canopy->attach);
            v3_add(end, g.rc, rho);
            off = 6;
        } else {
            v3_copy(end, s->net->anchor);
        }
        double u[3];
        v3_sub(u, end, g.x);
        double L = v3_norm(u);
        if (!(L > 0.0)) continue;
        v3_scale(u, u, 1.0 / L);
        if (off >= 0) {
            double ru[3];
            v3_cross(ru, rho, u);
            for (int k = 0; k < 3; k++) {
                gi[off + k] = u[k];
                gi[off + 3 + k] = ru[k];
            }
        }
        for (int k = 0; k < 3; k++) gi[nb + k] = -u[k];
        double k = line_stiffness(l);
        for (int a = 0; a < n; a++)
            for (int b = 0; b < n; b++) K[a * n + b] += k * gi[a] * gi[b];
        double T = T_r * share[i];
        if (!(T > 0.0)) continue;
        /* Across the line: (T / L) |P (da - dx)|^2 / 2, da = dr + dtheta x rho, P = I - u u^T.
         * The map from the DOFs to da - dx is D (3 x n); K += (T / L) D^T P D. */
        double D[3 * NDOF_MAX] = {0};
        for (int r = 0; r < 3; r++) {
            D[r * n + nb + r] = -1.0;
            if (off < 0) continue;
            D[r * n + off + r] = 1.0;
            /* (dtheta x rho)_r = sum_c [-rho]x_{rc} dtheta_c */
            const double rx[9] = {0, rho[2], -rho[1], -rho[2], 0, rho[0], rho[1], -rho[0], 0};
            for (int c = 0; c < 3; c++) D[r * n + off + 3 + c] = rx[r * 3 + c];
        }
        double P[9];
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++) P[a * 3 + b] = (a == b) - u[a] * u[b];
        for (int a = 0; a < n; a++)
            for (int b = 0; b < n; b++) {
                double v = 0.0;
                for (int p = 0; p < 3; p++)
                    for (int q = 0; q < 3; q++) v += D[p * n + a] * P[p * 3 + q] * D[q * n + b];
                K[a * n + b] += T / L * v;
            }
        /* The force F = -T u at lever rho of a turning body: energy (F.rho |dth|^2 - (F.dth)(rho.dth)) / 2. */
        if (off >= 0) {
            double F[3], Fr;
            v3_scale(F, u, -T);
            Fr = v3_dot(F, rho);
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < 3; b++)
                    K[(off + 3 + a) * n + off + 3 + b] += Fr * (a == b) - 0.5 * (F[a] * rho[b] + rho[a] * F[b]);
        }
    }
    /* Mass matrix, block diagonal, inertial axes. */
    double M[NDOF_MAX * NDOF_MAX] = {0}, Jw[9];
    int m = s->massive_node ? n : nb;
    for (int k = 0; k < 3; k++) M[k * m + k] = s->payload->mass;
    inertial_inertia(g.Rp, s->payload->J, Jw);
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) M[(3 + a) * m + 3 + b] = Jw[a * 3 + b];
    if (canopy) {
        for (int k = 0; k < 3; k++) M[(6 + k) * m + 6 + k] = s->canopy->mass;
        inertial_inertia(g.Rc, s->canopy->J, Jw);
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++) M[(9 + a) * m + 9 + b] = Jw[a * 3 + b];
    }
    if (s->massive_node)
        for (int k = 0; k < 3; k++) M[(nb + k) * m + nb + k] = s->net->confluence_mass;
    /* The stiffness on the DOFs that carry mass: condense a massless confluence point. */
    double Ke[NDOF_MAX * NDOF_MAX];
    if (s->massive_node) {
        memcpy(Ke, K, sizeof Ke);
    } else {
        double Kxx[9], Kxi[9];
        double tr = 0.0;
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++) Kxx[a * 3 + b] = K[(nb + a) * n + nb + b];
        for (int a = 0; a < 3; a++) tr += Kxx[a * 4];
        for (int a = 0; a < 3; a++) Kxx[a * 4] += 1e-12 * tr; /* lines in one plane: a soft direction */
        if (m3_inverse(Kxi, Kxx) == 0.0) return CHUTE_E_STATE;
        for (int a = 0; a < nb; a++)
            for (int b = 0; b < nb; b++) {
                double v = K[a * n + b];
                for (int p = 0; p < 3; p++)
                    for (int q = 0; q < 3; q++) v -= K[a * n + nb + p] * Kxi[p * 3 + q] * K[(nb + q) * n + b];
                Ke[a * m + b] = v;
            }
    }
    /* C = L^-1 Ke L^-T. */
    if (cholesky(M, m) != 0) return CHUTE_E_STATE;
    double X[NDOF_MAX * NDOF_MAX], C[NDOF_MAX * NDOF_MAX];
    for (int col = 0; col < m; col++) /* X = L^-1 Ke, column by column (forward substitution) */
        for (int i = 0; i < m; i++) {
            double v = Ke[i * m + col];
            for (int k = 0; k < i; k++) v -= M[i * m + k] * X[k * m + col];
            X[i * m + col] = v / M[i * m + i];
        }
    for (int row = 0; row < m; row++) /* C = X L^-T: C^T = L^-1 X^T, row by row */
        for (int i = 0; i < m; i++) {
            double v = X[row * m + i];
            for (int k = 0; k < i; k++) v -= M[i * m + k] * C[row * m + k];
            C[row * m + i] = v / M[i * m + i];
        }
    for (int a = 0; a < m; a++) /* symmetric up to round-off: use the mean */
        for (int b = a + 1; b < m; b++) C[a * m + b] = C[b * m + a] = 0.5 * (C[a * m + b] + C[b * m + a]);
    double lmax = max_eigenvalue(C, m);
    if (!(lmax > 0.0) || !isfinite(lmax)) return CHUTE_E_STATE;
    *dt = 2.0 * sqrt(2.0) / sqrt(lmax);
    return CHUTE_OK;
}

int chute_i_stable_step(const chute_sim *s, double *dt) { return stable_step_at(s, 0.0, dt); }

int chute_i_stable_step_at(const chute_sim *s, double T_r, double *dt) { return stable_step_at(s, T_r, dt); }

/* ---------------------------------------------------------------- public */

/* The tension the auto step is chosen for: the riser holding the payload's weight in a
 * steady descent (the stable step hardly changes below it: the elastic modes dominate). */
static double reference_tension(const chute_sim *s) { return s->payload->mass * s->g; }

int chute_sim_estimate_stable_step(const chute_sim *s, double *dt)
{
    if (!s || !dt) return CHUTE_E_INVALID_ARG;
    return stable_step_at(s, reference_tension(s), dt);
}


/* ---------------------------------------------------------------- step control */


int chute_sim_get_auto_step(const chute_sim *s, double *dt)
{
    if (!s || !dt) return CHUTE_E_INVALID_ARG;
    if (s->integrator == CHUTE_INTEGRATOR_ROSENBROCK && s->model == CHUTE_MODEL_6DOF) return *dt = CHUTE_ROSENBROCK_AUTO_GRID_S, CHUTE_OK;
    double stable;
    CH_TRY(stable_step_at(s, reference_tension(s), &stable));
    /* The default step is the accuracy the project measured (docs/performance.md: case P lands
     * within 2 mm of the converged point at 0.01 s); stability may ask for less, never more. */
    double def = chute_i_param_default(CHUTE_PARAM_SIM_STEP), a = CHUTE_AUTO_STEP_FRACTION * stable;
    *dt = a < def ? a : def;
    return CHUTE_OK;
}

/* Does dt keep the margin at riser tension T? */
static int step_ok_at(const chute_sim *s, double T, double dt, int *rc)
{
    double st;
    *rc = stable_step_at(s, T, &st);
    return *rc == CHUTE_OK && CHUTE_AUTO_STEP_FRACTION * st >= dt;
}

int chute_i_step_control_prepare(chute_sim *s, double dt)
{
    if (s->ctl_valid && s->ctl_dt == dt && s->ctl_mass == s->payload->mass) return CHUTE_OK;
    /* tcrit: the largest tension at which dt keeps the margin, by bisection between a tension
     * that keeps it and one that does not (to 1/64 of the bracket, rounded down: a cut a
     * little early costs a few sub-steps, one too late may diverge). */
    int rc;
    double lo = 0.0, hi = reference_tension(s) > 1.0 ? reference_tension(s) : 1.0;
    if (!step_ok_at(s, lo, dt, &rc)) {
        if (rc) return rc;
        lo = -1.0; /* dt is too large even without tension: every step is cut */
    } else {
        int k = 0;
        while (step_ok_at(s, hi, dt, &rc) && k++ < 60) lo = hi, hi *= 2.0;
        if (rc) return rc;
        for (int it = 0; it < 6; it++) {
            double mid = 0.5 * (lo + hi);
            if (step_ok_at(s, mid, dt, &rc)) lo = mid;
            else hi = mid;
            if (rc) return rc;
        }
    }
    s->ctl_tcrit = lo;
    s->ctl_dt = dt;
    s->ctl_mass = s->payload->mass;
    for (int k = 0; k < CH_CTL_TABLE; k++) s->ctl_table[k] = NAN;
    s->ctl_valid = 1;
    return CHUTE_OK;
}

/* The load the riser is under or about to take: its tension, or the canopy's aerodynamic
 * force that pulls on it (at a fully open canopy's release, or an instant inflation, the
 * force is there before the riser has stretched). */
static double riser_load(const chute_sim *s)
{
    double T = s->tension[s->nlines - 1], F = sqrt(s->canopy_force2);
    return F > T ? F : T;
}

int chute_i_step_control_due(const chute_sim *s)
{
    return s->tension[s->nlines - 1] > s->ctl_tcrit || s->canopy_force2 > s->ctl_tcrit * s->ctl_tcrit;
}

int chute_i_step_control_plan(chute_sim *s, double dt, long *m, double *h)
{
    double T = riser_load(s), base = s->ctl_tcrit > 1.0 ? s->ctl_tcrit : 1.0;
    /* The table entry at or above T: its stable step is one for T (it only shrinks as T grows). */
    int k = T > base ? (int)ceil(log(T / base) / log(CH_CTL_RATIO)) : 0;
    if (k >= CH_CTL_TABLE) k = CH_CTL_TABLE - 1;
    if (!isfinite(s->ctl_table[k])) {
        double st;
        int rc = stable_step_at(s, base * pow(CH_CTL_RATIO, k), &st);
        if (rc) return chute_i_fail(&s->err, rc, "step control: no stable step at riser tension %g N", T);
        s->ctl_table[k] = CHUTE_AUTO_STEP_FRACTION * st;
    }
    double n = ceil(dt / s->ctl_table[k]);
    if (!(n >= 1.0)) n = 1.0;
    if (n > 1e6) n = 1e6;
    *m = (long)n;
    *h = dt / (double)*m;
    return CHUTE_OK;
}
