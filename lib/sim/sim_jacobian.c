/*
 * The Jacobian J = d(dy/dt)/dy of the 6-DOF equations of motion for the Rosenbrock-W
 * integrator (sim_rosenbrock.c), at the simulation's state, from the diagnostics of an
 * evaluation there (confluence point, tensions). Block by block (docs/model.md,
 * "Rosenbrock-W integrator"):
 *   - kinematics, exact: dr/dt = v; dq/dt = q (x) (0, omega) / 2 in q and in omega;
 *   - gyroscopic, exact: d/domega of -J^-1 (omega x J omega);
 *   - the lines, analytic: per taut line the stiffness K_i = f'_i u u^T + (T_i / L_i)(I - u u^T)
 *     (elastic and geometric) of the force on its end; through the massless confluence
 *     point's balance (H = sum K_i, dx = H^-1 sum K_j da_j) the condensed stiffness
 *     df_i / da_j = -K_i delta_ij + K_i H^-1 K_j, and a massive point's own rows; the ends
 *     a = r + R(q) p move with the bodies' positions and attitudes, and the moments
 *     (a - r) x f with the lever arms too;
 *   - the aerodynamic forces and moments (drag, normal force, the canopy's centre of pressure):
 *     central differences of the force laws alone (no line, no solve) in the air-relative
 *     velocity and the attitude, at the density and wind of the evaluation;
 *   - the rotation of the moments into body axes, d(R^T M)/dq, with the total moment.
 * Approximated (a W-method keeps its order with any matrix; docs/model.md measures the
 * effect): the line damping's dependence on the velocities (c dL/dt) and on the ends'
 * velocities; the canopy's added mass R D R^T taken at fixed attitude; the wind's and the
 * density's dependence on position; a drogue's drag (packed phase).
 */
#include <string.h>
#include "atmosphere_density.h"
#include "sim_internal.h"
#include "vec3.h"

/* [a x] as a row-major 3 x 3. */
static void cross_matrix(double X[9], const double a[3])
{
    X[0] = 0.0, X[1] = -a[2], X[2] = a[1];
    X[3] = a[2], X[4] = 0.0, X[5] = -a[0];
    X[6] = -a[1], X[7] = a[0], X[8] = 0.0;
}

/*
 * D = d(R(q) p)/dq (sigma = +1) or d(R(q)^T p)/dq (sigma = -1), 3 x 4 row-major, for R of
 * quat_to_matrix (normalised: R(q) = Q(q) / |q|^2 with Q(q) p = (w^2 - v.v) p + 2 (v.p) v
 * + 2 w v x p), so that D q = 0.
 */
static void rot_dq(double D[12], const double *q, const double p[3], double sigma)
{
    double w = q[0];
    const double *v = q + 1;
    double n2 = w * w + v3_dot(v, v), vp = v3_dot(v, p), vxp[3], g[3];
    v3_cross(vxp, v, p);
    for (int i = 0; i < 3; i++) g[i] = (w * w - v3_dot(v, v)) * p[i] + 2.0 * vp * v[i] + 2.0 * sigma * w * vxp[i];
    double P[9];
    cross_matrix(P, p);
    for (int i = 0; i < 3; i++) {
        double dw = 2.0 * w * p[i] + 2.0 * sigma * vxp[i];
        D[i * 4 + 0] = (dw - 2.0 * (g[i] / n2) * w) / n2;
        for (int j = 0; j < 3; j++) {
            double dv = -2.0 * p[i] * v[j] + 2.0 * v[i] * p[j] + (i == j ? 2.0 * vp : 0.0) - 2.0 * sigma * w * P[i * 3 + j];
            D[i * 4 + 1 + j] = (dv - 2.0 * (g[i] / n2) * v[j]) / n2;
        }
    }
}

/* One body's aerodynamics as a function of (v, q): the force, and the moment of a centre of
 * pressure l_p along +z_b (l_p = 0: none). */
typedef struct aero_body {
    const chute_i_table *coef; /* NULL: pure drag c_d S */
    double ct_scale, cn_scale, S, rho, c_d, l_p;
    double w[3];
} aero_body;

static void aero_eval(const aero_body *a, const double v[3], const double q[4], double F[3], double M[3])
{
    double R[9], va[3];
    quat_to_matrix(R, q);
    v3_sub(va, v, a->w);
    if (a->coef) {
        size_t hint = 0;
        (void)chute_i_axial_normal_force(a->coef, &hint, a->ct_scale, a->cn_scale, a->S, a->rho, R, va, F);
    } else {
        v3_scale(F, va, -0.5 * a->rho * a->c_d * a->S * v3_norm(va));
    }
    double zb[3] = {R[2] * a->l_p, R[5] * a->l_p, R[8] * a->l_p};
    v3_cross(M, zb, F);
}

/* dF (3 x 7) and dM (3 x 7) in (v, q) by forward differences from F0, M0 at (v, q): the
 * W-method needs the Jacobian to a few digits, and a relative step of 1e-7 (the velocity;
 * 1e-8 the unit quaternion) gives about 7 against eps / h + h |f''| / 2. */
static void aero_jac(const aero_body *a, const double v[3], const double q[4], const double F0[3], const double M0[3],
                     double dF[21], double dM[21])
{
    double vv[3], qq[4], Fp[3], Mp[3];
    double V = v3_norm(v);
    v3_copy(vv, v);
    memcpy(qq, q, sizeof qq);
    for (int j = 0; j < 7; j++) {
        double h = j < 3 ? 1e-7 * (V > 1.0 ? V : 1.0) : 1e-8;
        double *x = j < 3 ? vv + j : qq + (j - 3), x0 = *x;
        *x = x0 + h;
        aero_eval(a, vv, qq, Fp, Mp);
        double hp = *x - x0;
        *x = x0;
        for (int i = 0; i < 3; i++) {
            dF[i * 7 + j] = (Fp[i] - F0[i]) / hp;
            dM[i * 7 + j] = (Mp[i] - M0[i]) / hp;
        }
    }
}

#define MAXL 16 /* lines handled analytically; a larger network gets no line block */

int chute_i_sim_jacobian(chute_sim *s, double t, double *J)
{
    const size_t n = s->ny, nb = s->canopy ? 2 : 1;
    const double *y = s->y;
    memset(J, 0, n * n * sizeof *J);
    const int packed = s->staged && s->st.phase == CH_PHASE_PACKED;
    const size_t off[2] = {0, s->oc};
    double R[2][9];
    for (size_t b = 0; b < nb; b++) quat_to_matrix(R[b], y + off[b] + 6);

    /* Kinematics and gyroscopic terms. */
    for (size_t b = 0; b < nb; b++) {
        size_t o = off[b];
        for (int i = 0; i < 3; i++) J[(o + i) * n + o + 3 + i] = 1.0;
        if (packed && b == 1) continue; /* the packed canopy's attitude and rate are frozen */
        const double *q = y + o + 6, *w = y + o + 10;
        size_t qr = o + 6, wr = o + 10;
        const double A[16] = {0, -w[0], -w[1], -w[2], w[0], 0, w[2], -w[1],
                              w[1], -w[2], 0, w[0], w[2], w[1], -w[0], 0};
        const double W[12] = {-q[1], -q[2], -q[3], q[0], -q[3], q[2], q[3], q[0], -q[1], -q[2], q[1], q[0]};
        for (int i = 0; i < 4; i++) {
            for (int j = 0; j < 4; j++) J[(qr + i) * n + qr + j] = 0.5 * A[i * 4 + j];
            for (int j = 0; j < 3; j++) J[(qr + i) * n + wr + j] = 0.5 * W[i * 3 + j];
        }
        const double *Jb = b ? s->canopy->J : s->payload->J, *Ji = b ? s->canopy->Jinv : s->payload->Jinv;
        double Jw[3], X[9], Y[9], G[9];
        m3_mul_v(Jw, Jb, w);
        cross_matrix(X, w);
        cross_matrix(Y, Jw);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                double v = -Y[i * 3 + j];
                for (int k = 0; k < 3; k++) v += X[i * 3 + k] * Jb[k * 3 + j];
                G[i * 3 + j] = v;
            }
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                double v = 0.0;
                for (int k = 0; k < 3; k++) v -= Ji[i * 3 + k] * G[k * 3 + j];
                J[(wr + i) * n + wr + j] = v;
            }
    }
    if (s->massive_node)
        for (int i = 0; i < 3; i++) J[(s->on + i) * n + s->on + 3 + i] = 1.0;

    /* The columns a force or moment can depend on: the bodies' positions and attitudes (the
     * lines), their velocities (the air), a massive confluence point's position; the loops
     * below run over these only (the rest of each row is zero). */
    size_t lc[CH_MAX_STATE], nlc = 0, fc[CH_MAX_STATE], nfc = 0;
    for (size_t b = 0; b < nb; b++) {
        for (size_t k = 0; k < 3; k++) lc[nlc++] = off[b] + k;
        for (size_t k = 6; k < 10; k++) lc[nlc++] = off[b] + k;
    }
    if (s->massive_node)
        for (size_t k = 0; k < 3; k++) lc[nlc++] = s->on + k;
    memcpy(fc, lc, nlc * sizeof *lc);
    nfc = nlc;
    for (size_t b = 0; b < nb; b++)
        for (size_t k = 3; k < 6; k++) fc[nfc++] = off[b] + k;

    /* Force and moment derivatives of each body (3 x n each), then into the rows. */
    double dF[2][3 * CH_MAX_STATE], dM[2][3 * CH_MAX_STATE], Mtot[2][3] = {{0}};
    memset(dF, 0, sizeof dF);
    memset(dM, 0, sizeof dM);
    double dFn[3 * CH_MAX_STATE]; /* a massive confluence point's force */
    memset(dFn, 0, sizeof dFn);

    /* The payload's aerodynamics (at its mass centre: no moment). */
    const chute_payload *pl = s->payload;
    {
        aero_body a = {pl->coef.n ? &pl->coef : NULL, 1.0, 1.0, pl->area, s->rho_payload, pl->c_d, 0.0, {0, 0, 0}};
        v3_copy(a.w, s->wind_payload);
        double aF[21], aM[21], F0[3], M0[3];
        aero_eval(&a, y + 3, y + 6, F0, M0);
        aero_jac(&a, y + 3, y + 6, F0, M0, aF, aM);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 7; j++) dF[0][i * n + (j < 3 ? 3 + j : 6 + (j - 3))] += aF[i * 7 + j];
    }

    if (packed) {
        double m = pl->mass + s->canopy->mass + (s->massive_node ? s->net->confluence_mass : 0.0);
        for (int i = 0; i < 3; i++)
            for (size_t j = 0; j < n; j++) {
                double v = dF[0][i * n + j] / m;
                J[(3 + i) * n + j] = v;
                J[(s->oc + 3 + i) * n + j] = v; /* the canopy moves with the payload */
                if (s->massive_node) J[(s->on + 3 + i) * n + j] = v;
            }
        return CHUTE_OK;
    }

    /* The lines. */
    const chute_network *net = s->net;
    const size_t nl = s->nlines, nbr = net->nbridles;
    if (nl <= MAXL) {
        double K[MAXL][9], f[MAXL][3], rho_[MAXL][3], Dq[MAXL][12], H[9] = {0}, x[3];
        int body[MAXL];
        v3_copy(x, s->massive_node ? y + s->on : s->node);
        for (size_t i = 0; i < nl; i++) {
            const chute_i_line *l = i < nbr ? &net->bridles[i] : &net->riser;
            double p[3], a[3], dummy[3];
            body[i] = i < nbr ? 0 : (s->canopy ? 1 : -1);
            if (body[i] >= 0) {
                const double *B = y + off[body[i]];
                v3_copy(p, i < nbr ? pl->attach + 3 * l->attach : s->canopy->attach);
                chute_i_body_point(B, R[body[i]], p, a, dummy);
                m3_mul_v(rho_[i], R[body[i]], p);
                rot_dq(Dq[i], B + 6, p, 1.0);
            } else {
                v3_copy(a, net->anchor);
                v3_set(rho_[i], 0, 0, 0);
            }
            double d[3], T = s->tension[i];
            v3_sub(d, a, x);
            double L = v3_norm(d);
            memset(K[i], 0, sizeof K[i]);
            v3_set(f[i], 0, 0, 0);
            if (T > 0.0 && L > l->L0) {
                double u[3], k;
                v3_scale(u, d, 1.0 / L);
                chute_i_line_tension(l, L, 0.0, &k);
                if (!(k >= 0.0)) k = 0.0;
                double tl = T / L;
                for (int r = 0; r < 3; r++)
                    for (int c = 0; c < 3; c++) K[i][r * 3 + c] = (k - tl) * u[r] * u[c] + (r == c ? tl : 0.0);
                v3_scale(f[i], u, -T);
            }
            for (int r = 0; r < 9; r++) H[r] += K[i][r];
        }
        /* HiK_j = H^-1 K_j (massless), and da_j/dy as columns (3 x 7 at the body's r, q). */
        double Hi[9] = {0};
        int coupled = 0;
        if (!s->massive_node) {
            double det = m3_inverse(Hi, H);
            double hn = 0.0;
            for (int r = 0; r < 9; r++) hn += fabs(H[r]);
            coupled = hn > 0.0 && fabs(det) > 1e-12 * hn * hn * hn;
        }
        /* Per line j: E_j = K_j da_j/dy restricted to its body's columns (3 x n, sparse). */
        double KE[MAXL][3 * CH_MAX_STATE], sumKE[3 * CH_MAX_STATE];
        memset(sumKE, 0, sizeof sumKE);
        for (size_t j = 0; j < nl; j++) {
            memset(KE[j], 0, sizeof KE[j]);
            if (body[j] < 0) continue;
            size_t o = off[body[j]];
            for (int r = 0; r < 3; r++) {
                for (int c = 0; c < 3; c++) KE[j][r * n + o + c] = K[j][r * 3 + c];
                for (int c = 0; c < 4; c++) {
                    double v = 0.0;
                    for (int k = 0; k < 3; k++) v += K[j][r * 3 + k] * Dq[j][k * 4 + c];
                    KE[j][r * n + o + 6 + c] = v;
                }
            }
            for (int r = 0; r < 3; r++)
                for (size_t k = 0; k < nlc; k++) sumKE[r * n + lc[k]] += KE[j][r * n + lc[k]];
        }
        /* dx/dy = H^-1 sum_j K_j da_j/dy (massless) */
        double dX[3 * CH_MAX_STATE];
        memset(dX, 0, sizeof dX);
        if (coupled)
            for (int r = 0; r < 3; r++)
                for (size_t kc = 0; kc < nlc; kc++) {
                    size_t c = lc[kc];
                    double v = 0.0;
                    for (int k = 0; k < 3; k++) v += Hi[r * 3 + k] * sumKE[k * n + c];
                    dX[r * n + c] = v;
                }
        if (s->massive_node)
            for (int r = 0; r < 3; r++) dX[r * n + s->on + r] = 1.0;
        for (size_t i = 0; i < nl; i++) {
            /* df_i/dy = -K_i (da_i/dy - dx/dy) */
            double dfi[3 * CH_MAX_STATE];
            for (int r = 0; r < 3; r++)
                for (size_t kc = 0; kc < nlc; kc++) {
                    size_t c = lc[kc];
                    double v = -KE[i][r * n + c];
                    for (int k = 0; k < 3; k++) v += K[i][r * 3 + k] * dX[k * n + c];
                    dfi[r * n + c] = v;
                }
            if (s->massive_node)
                for (int r = 0; r < 3; r++)
                    for (size_t kc = 0; kc < nlc; kc++) dFn[r * n + lc[kc]] -= dfi[r * n + lc[kc]];
            int b = body[i];
            if (b < 0) continue;
            double X[9];
            cross_matrix(X, rho_[i]);
            double m[3];
            v3_cross(m, rho_[i], f[i]);
            v3_add(Mtot[b], Mtot[b], m);
            for (int r = 0; r < 3; r++)
                for (size_t kc = 0; kc < nlc; kc++) {
                    size_t c = lc[kc];
                    dF[b][r * n + c] += dfi[r * n + c];
                    double v = 0.0;
                    for (int k = 0; k < 3; k++) v += X[r * 3 + k] * dfi[k * n + c];
                    dM[b][r * n + c] += v;
                }
            /* the lever arm turning with the body: -[f x] d(R p)/dq */
            double Fx[9];
            cross_matrix(Fx, f[i]);
            size_t o = off[b] + 6;
            for (int r = 0; r < 3; r++)
                for (int c = 0; c < 4; c++) {
                    double v = 0.0;
                    for (int k = 0; k < 3; k++) v += Fx[r * 3 + k] * Dq[i][k * 4 + c];
                    dM[b][r * n + o + c] -= v;
                }
        }
    }

    /* The canopy's aerodynamics and added mass. */
    double Dm[3] = {0, 0, 0};
    if (s->canopy) {
        const chute_canopy *cp = s->canopy;
        const double *C = y + s->oc;
        double rc, wc[3];
        if (chute_i_atmosphere_density_exact(s->atm, C[2], &rc) != CHUTE_OK) rc = s->rho_payload;
        v3_copy(wc, s->wind_payload);
        if (s->wind) {
            int rcw = chute_i_sim_wind_eval(s, s->wind, C, t,
                                            s->split_zones && s->zones_valid ? s->zone[1] : (size_t)-1, wc);
            if (rcw != CHUTE_OK) v3_copy(wc, s->wind_payload);
        }
        double fr = s->staged ? chute_i_area_fraction(s, t) : 1.0;
        aero_body a = {&cp->coef, cp->ct_scale, cp->cn_scale, fr * cp->S0, rc, 0.0, cp->l_p, {0, 0, 0}};
        v3_copy(a.w, wc);
        double aF[21], aM[21], F0[3], M0[3];
        aero_eval(&a, C + 3, C + 6, F0, M0);
        aero_jac(&a, C + 3, C + 6, F0, M0, aF, aM);
        v3_add(Mtot[1], Mtot[1], M0);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 7; j++) {
                size_t col = s->oc + (j < 3 ? 3 + j : 6 + (j - 3));
                dF[1][i * n + col] += aF[i * 7 + j];
                dM[1][i * n + col] += aM[i * 7 + j];
            }
        double ma = 3.14159265358979323846 * cp->D0 * cp->D0 * cp->D0 * rc / 12.0;
        if (fr != 1.0) ma *= fr * sqrt(fr);
        Dm[0] = Dm[1] = 1.0 / (cp->mass + cp->am_lateral * ma);
        Dm[2] = 1.0 / (cp->mass + cp->am_axial * ma);
    }

    /* Rows: accelerations and angular accelerations. */
    for (size_t b = 0; b < nb; b++) {
        size_t o = off[b];
        const double *Rb = R[b], *Ji = b ? s->canopy->Jinv : pl->Jinv;
        /* velocity rows: payload F / m; canopy R Dm R^T F */
        for (size_t kc = 0; kc < nfc; kc++) {
            size_t c = fc[kc];
            double g[3] = {dF[b][c], dF[b][n + c], dF[b][2 * n + c]}, a[3];
            if (b == 0) {
                v3_scale(a, g, 1.0 / pl->mass);
            } else {
                double gb[3];
                m3_tmul_v(gb, Rb, g);
                for (int k = 0; k < 3; k++) gb[k] *= Dm[k];
                m3_mul_v(a, Rb, gb);
            }
            for (int i = 0; i < 3; i++) J[(o + 3 + i) * n + c] = a[i];
        }
        /* rate rows: J^-1 (R^T dM + d(R^T M)/dq) */
        double DT[12];
        rot_dq(DT, y + o + 6, Mtot[b], -1.0);
        for (size_t kc = 0; kc < nfc; kc++) {
            size_t c = fc[kc];
            double g[3] = {dM[b][c], dM[b][n + c], dM[b][2 * n + c]}, gb[3], a[3];
            m3_tmul_v(gb, Rb, g);
            if (c >= o + 6 && c < o + 10)
                for (int k = 0; k < 3; k++) gb[k] += DT[k * 4 + (c - o - 6)];
            m3_mul_v(a, Ji, gb);
            for (int i = 0; i < 3; i++) J[(o + 10 + i) * n + c] += a[i];
        }
    }
    if (s->massive_node) {
        double m = net->confluence_mass;
        for (int i = 0; i < 3; i++)
            for (size_t kc = 0; kc < nlc; kc++) J[(s->on + 3 + i) * n + lc[kc]] = dFn[i * n + lc[kc]] / m;
    }
    return CHUTE_OK;
}
