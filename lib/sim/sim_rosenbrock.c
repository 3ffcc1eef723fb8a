/*
 * The 6-DOF model's Rosenbrock-W integrator (chute_sim_set_integrator): ROS34PW2 of Rang and
 * Angermann (BIT Numerical Mathematics 45, 761-787, 2005), 4 stages, order 3, L-stable, with an
 * embedded order-2 solution for the error estimate. A W-method keeps its order with any matrix
 * in place of the exact Jacobian, so the time derivative of f (the fill schedule, the wind's
 * time dependence) may be left out and the Jacobian (sim_jacobian.c) need only be close.
 *
 * The method in the published form (Hairer and Wanner, Solving ODEs II, Sec. IV.7):
 *   (I - h gamma J) k_i = h f(t + alpha_i h, y + sum_j<i alpha_ij k_j) + h J sum_j<i gamma_ij k_j
 *   y1 = y + sum b_i k_i,  embedded y1^ = y + sum b^_i k_i,
 * is integrated in the transformed variables u_i = sum_j<=i gamma_ij k_j, which need no
 * product of J with a vector:
 *   (I / (h gamma) - J) u_i = f(t + alpha_i h, y + sum a_ij u_j) + sum_j<i (c_ij / h) u_j,
 *   y1 = y + sum m_j u_j,  with a = A G^-1, c = diag(1 / gamma) - G^-1, m = b^T G^-1;
 * the transformed coefficients are computed from the published ones once (method_init).
 *
 * The linear system is reduced before it is factored: the position rows (dr/dt = v) and the
 * quaternion rows (dq/dt = Omega(omega) q / 2, a skew 4 x 4 in q) are eliminated exactly, so
 * that only the velocity and angular-rate unknowns (6 per body, 3 for a massive confluence
 * point) are solved by LU with partial pivoting.
 *
 * Step control: the error e = y1 - y1^ in the weighted RMS norm of the tolerances
 * (chute_sim_set_rosenbrock_tolerance); a step with norm <= 1 is accepted and the next one is
 * h * 0.9 err^(-0.7/3) err_prev^(0.4/3) (the PI controller; embedded order 2: Hairer and
 * Wanner, Sec. IV.8), a rejected one is cut by max(0.2, 0.9 err^(-1/3)) <= 0.5; growth at
 * most 4x. Steps end on the caller's grid: chute_i_ros_advance(s, dt) reaches t + dt
 * exactly, the last step shortened, and the step the control wanted is kept for the next
 * call. Gust-zone crossings are predicted inside each step, which then ends there.
 */
#include <stdio.h>
#include <string.h>
#include "sim_internal.h"
#include "vec3.h"

/* ---------------------------------------------------------------- coefficients */

#define ROS_S 4
/* Accepted steps a Jacobian is held for (a W-method keeps its order with an old one): 3
 * saved 17 % of the instructions of case P in gusts against 1, at the same landings. */
#ifndef ROS_JKEEP
#define ROS_JKEEP 3
#endif
/* Rang and Angermann (2005), Table 4 (ROS34PW2): gamma, alpha_ij, gamma_ij, b_i, b^_i. */
static const double ros_gamma = 4.3586652150845900e-01;
static const double ros_alpha[ROS_S][ROS_S] = {
    {0, 0, 0, 0},
    {8.7173304301691801e-01, 0, 0, 0},
    {8.4457060015369423e-01, -1.1299064236484185e-01, 0, 0},
    {0, 0, 1.0, 0},
};
static const double ros_gam[ROS_S][ROS_S] = {
    {4.3586652150845900e-01, 0, 0, 0},
    {-8.7173304301691801e-01, 4.3586652150845900e-01, 0, 0},
    {-9.0338057013044082e-01, 5.4180672388095326e-02, 4.3586652150845900e-01, 0},
    {2.4212380706095346e-01, -1.2232505839045147e+00, 5.4526025533510214e-01, 4.3586652150845900e-01},
};
static const double ros_b[ROS_S] = {2.4212380706095346e-01, -1.2232505839045147e+00, 1.5452602553351020e+00,
                                    4.3586652150845900e-01};
static const double ros_bhat[ROS_S] = {3.7810903145819369e-01, -9.6042292212423178e-02, 5.0e-01,
                                       2.1793326075422950e-01};

typedef struct ros_method {
    double a[ROS_S][ROS_S], c[ROS_S][ROS_S], m[ROS_S], e[ROS_S], alpha[ROS_S];
} ros_method;

/* The transformed coefficients from the published ones (computed, not transcribed). */
static void method_init(ros_method *M)
{
    double gi[ROS_S][ROS_S] = {{0}}; /* G^-1, lower triangular */
    for (int i = 0; i < ROS_S; i++) {
        gi[i][i] = 1.0 / ros_gam[i][i];
        for (int j = i - 1; j >= 0; j--) {
            double sum = 0.0;
            for (int k = j; k < i; k++) sum += ros_gam[i][k] * gi[k][j];
            gi[i][j] = -sum / ros_gam[i][i];
        }
    }
    memset(M, 0, sizeof *M);
    for (int i = 0; i < ROS_S; i++) {
        for (int j = 0; j < ROS_S; j++) {
            double s = 0.0;
            for (int k = 0; k < ROS_S; k++) s += ros_alpha[i][k] * gi[k][j];
            M->a[i][j] = j < i ? s : 0.0;
            M->c[i][j] = j < i ? -gi[i][j] : 0.0;
        }
        double mi = 0.0, ei = 0.0;
        for (int k = 0; k < ROS_S; k++) {
            mi += ros_b[k] * gi[k][i];
            ei += (ros_b[k] - ros_bhat[k]) * gi[k][i];
        }
        M->m[i] = mi;
        M->e[i] = ei;
        double al = 0.0;
        for (int k = 0; k < i; k++) al += ros_alpha[i][k];
        M->alpha[i] = al;
    }
}

/* Exposed to the tests: the published coefficients (order conditions). */
void chute_i_ros_coefficients(double *gamma, double alpha[16], double gam[16], double b[4], double bhat[4]);
void chute_i_ros_coefficients(double *gamma, double alpha[16], double gam[16], double b[4], double bhat[4])
{
    *gamma = ros_gamma;
    memcpy(alpha, ros_alpha, sizeof ros_alpha);
    memcpy(gam, ros_gam, sizeof ros_gam);
    memcpy(b, ros_b, sizeof ros_b);
    memcpy(bhat, ros_bhat, sizeof ros_bhat);
}

/* ---------------------------------------------------------------- settings */

#define SIM_CHECK(s) do { if (!(s)) return CHUTE_E_INVALID_ARG; chute_i_clear(&(s)->err); } while (0)

/*
 * Defaults, measured on case P (docs/validation.md): a landing within 1 cm of converged RK4
 * after ~50 s needs positions to 1e-5 m and velocities to 1e-4 m/s (+ 1e-5 relative) per
 * step in 2-D gusts, where the canopy's plane swing takes its angle of attack through 0 (a
 * kink of the coefficient tables in |alpha|) twice a period. The attitude (1e-3) and the
 * rates (0.1 rad/s) are held loosely: their error is dominated by the canopy's pitch ring on
 * the riser (~180 rad/s), which the L-stable method damps and which does not move the
 * landing; held to 1e-3 rad/s it would resolve that ring and keep the step at RK4's.
 */
#define ROS_RTOL 1e-5
static const double ros_atol_default[4] = {1e-5, 1e-4, 1e-3, 1e-1};
#define ROS_HMIN 1e-7
#define ROS_HMAX 1.0

void chute_i_ros_defaults(chute_sim *s)
{
    s->ros_rtol = ROS_RTOL;
    memcpy(s->ros_atol, ros_atol_default, sizeof s->ros_atol);
    s->ros_hmin = ROS_HMIN;
    s->ros_hmax = ROS_HMAX;
    s->ros_h = 0.0;
    s->ros_errprev = 1.0;
    s->ros_diag_ok = 0;
}

static const char *const integrator_names[] = {"rk4", "rosenbrock"};
#define CH_INTEGRATORS ((int)(sizeof integrator_names / sizeof integrator_names[0]))
_Static_assert(CHUTE_INTEGRATOR_ROSENBROCK + 1 == CH_INTEGRATORS, "integrator_names follows chute_integrator");

int chute_integrator_count(void) { return CH_INTEGRATORS; }

const char *chute_integrator_name(int i) { return i >= 0 && i < CH_INTEGRATORS ? integrator_names[i] : NULL; }

int chute_integrator_find(const char *name, int *integrator)
{
    return chute_i_find_name(integrator_names, CH_INTEGRATORS, name, integrator);
}

int chute_sim_set_integrator(chute_sim *s, int integrator)
{
    SIM_CHECK(s);
    if (integrator < 0 || integrator >= CH_INTEGRATORS)
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "integrator must be 0 .. %d (chute_integrator), got %d",
                            CH_INTEGRATORS - 1, integrator);
    s->integrator = integrator;
    s->ros_h = 0.0;
    s->ros_diag_ok = 0;
    return CHUTE_OK;
}

int chute_sim_get_integrator(const chute_sim *s, int *integrator)
{
    if (!s || !integrator) return CHUTE_E_INVALID_ARG;
    *integrator = s->integrator;
    return CHUTE_OK;
}

static const char *const atol_names[4] = {"rosenbrock atol position_m", "rosenbrock atol velocity_m_s",
                                          "rosenbrock atol quaternion", "rosenbrock atol rate_rad_s"};

int chute_sim_set_rosenbrock_tolerance(chute_sim *s, double rtol, const double atol[4])
{
    SIM_CHECK(s);
    CH_TRY(chute_i_check_range(&s->err, "rosenbrock rtol", rtol, 0.0, 0.1, ""));
    if (!(rtol > 0.0))
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "rosenbrock rtol must be > 0, got %g", rtol);
    if (!atol) return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "rosenbrock atol must not be NULL");
    for (int b = 0; b < 4; b++) CH_TRY(chute_i_check_positive(&s->err, atol_names[b], atol[b]));
    s->ros_rtol = rtol;
    memcpy(s->ros_atol, atol, sizeof s->ros_atol);
    return CHUTE_OK;
}

int chute_sim_get_rosenbrock_tolerance(const chute_sim *s, double *rtol, double atol[4])
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (rtol) *rtol = s->ros_rtol;
    if (atol) memcpy(atol, s->ros_atol, sizeof s->ros_atol);
    return CHUTE_OK;
}

int chute_sim_set_rosenbrock_step_limits(chute_sim *s, double min_s, double max_s)
{
    SIM_CHECK(s);
    CH_TRY(chute_i_check_positive(&s->err, "rosenbrock min_step_s", min_s));
    CH_TRY(chute_i_check_positive(&s->err, "rosenbrock max_step_s", max_s));
    if (!(min_s < max_s))
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                            "rosenbrock min_step_s = %g s must be below max_step_s = %g s", min_s, max_s);
    s->ros_hmin = min_s;
    s->ros_hmax = max_s;
    return CHUTE_OK;
}

int chute_sim_get_rosenbrock_step_limits(const chute_sim *s, double *min_s, double *max_s)
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (min_s) *min_s = s->ros_hmin;
    if (max_s) *max_s = s->ros_hmax;
    return CHUTE_OK;
}

int chute_sim_get_rosenbrock_stats(const chute_sim *s, uint64_t *rejected, uint64_t *jacobians)
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (rejected) *rejected = s->ros_rejected;
    if (jacobians) *jacobians = s->ros_jacobians;
    return CHUTE_OK;
}

/* ---------------------------------------------------------------- the reduced linear system */

/*
 * The unknowns of (c I - J) x = r kept after the elimination: for each body its velocity
 * (3) and angular rate (3), then a massive confluence point's velocity (3). pos[k] is the
 * position row eliminated into dynamic unknown k (-1: none, a rate), quat[b] the first
 * quaternion row of body b.
 */
typedef struct ros_system {
    size_t ny, m, nb;
    size_t dyn[CH_MAX_STATE];        /* state index of reduced unknown k */
    size_t posrow[CH_MAX_STATE];     /* the position rows (r' = v): rows eliminated by v */
    size_t npos;
    size_t qrow[2], wrow[2];         /* per body: first quaternion row, first rate row */
    double c;                        /* 1 / (h gamma) */
    double Qm[2][16];                /* (c I - J_qq)^-1 per body */
    double QW[2][12];                /* (c I - J_qq)^-1 J_qw per body (4 x 3) */
    double LU[CH_MAX_STATE * CH_MAX_STATE];
    int piv[CH_MAX_STATE];
    /* the eliminated unknowns' part of each reduced row's right-hand side: row k takes
     * G[k] . (b_r of the position rows, Qm b_q of the quaternion rows) (J / c and J) */
    size_t ng;
    double G[CH_MAX_STATE * CH_MAX_STATE];
} ros_system;

static void layout(const chute_sim *s, ros_system *S)
{
    S->ny = s->ny;
    S->nb = s->canopy ? 2 : 1;
    size_t k = 0, np = 0;
    for (size_t b = 0; b < S->nb; b++) {
        size_t o = b ? s->oc : 0;
        for (int i = 0; i < 3; i++) S->dyn[k++] = o + 3 + i;
        for (int i = 0; i < 3; i++) S->dyn[k++] = o + 10 + i;
        for (int i = 0; i < 3; i++) S->posrow[np++] = o + i;
        S->qrow[b] = o + 6;
        S->wrow[b] = o + 10;
    }
    if (s->massive_node) {
        for (int i = 0; i < 3; i++) S->dyn[k++] = s->on + 3 + i;
        for (int i = 0; i < 3; i++) S->posrow[np++] = s->on + i;
    }
    S->m = k;
    S->npos = np;
}

/* LU with partial pivoting of the m x m matrix a (in place); -1 if singular. */
static int lu_factor(size_t m, double *a, int *piv)
{
    for (size_t k = 0; k < m; k++) {
        size_t p = k;
        double best = fabs(a[k * m + k]);
        for (size_t i = k + 1; i < m; i++)
            if (fabs(a[i * m + k]) > best) best = fabs(a[i * m + k]), p = i;
        if (!(best > 0.0) || !isfinite(best)) return -1;
        piv[k] = (int)p;
        if (p != k)
            for (size_t j = 0; j < m; j++) {
                double t = a[k * m + j];
                a[k * m + j] = a[p * m + j];
                a[p * m + j] = t;
            }
        double inv = 1.0 / a[k * m + k];
        for (size_t i = k + 1; i < m; i++) {
            double f = a[i * m + k] * inv;
            a[i * m + k] = f;
            if (f != 0.0)
                for (size_t j = k + 1; j < m; j++) a[i * m + j] -= f * a[k * m + j];
        }
    }
    return 0;
}

static void lu_solve(size_t m, const double *a, const int *piv, double *x)
{
    for (size_t k = 0; k < m; k++) {
        size_t p = (size_t)piv[k];
        if (p != k) {
            double t = x[k];
            x[k] = x[p];
            x[p] = t;
        }
        for (size_t i = k + 1; i < m; i++) x[i] -= a[i * m + k] * x[k];
    }
    for (size_t k = m; k-- > 0;) {
        double v = x[k];
        for (size_t j = k + 1; j < m; j++) v -= a[k * m + j] * x[j];
        x[k] = v / a[k * m + k];
    }
}

/* The velocity column of position row r (r' = v): the state index r + 3. */
#define VEL_OF(r) ((r) + 3)

/*
 * Forms and factors the reduced matrix for c = 1 / (h gamma). Position rows: c dr - dv = b_r,
 * so dr = (b_r + dv) / c. Quaternion rows: (c I - A) dq - W dw = b_q with A = J_qq (skew:
 * A^2 = -|a|^2 I, a its first row), so dq = Qm (b_q + W dw), Qm = (c I + A) / (c^2 + |a|^2).
 */
static int factor(ros_system *S, const double *J, double c)
{
    const size_t n = S->ny, m = S->m;
    S->c = c;
    for (size_t b = 0; b < S->nb; b++) {
        size_t q = S->qrow[b], w = S->wrow[b];
        double a2 = 0.0;
        for (int j = 0; j < 4; j++) a2 += J[q * n + q + j] * J[q * n + q + j];
        double den = c * c + a2;
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++) S->Qm[b][i * 4 + j] = ((i == j ? c : 0.0) + J[(q + i) * n + q + j]) / den;
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 3; j++) {
                double v = 0.0;
                for (int k = 0; k < 4; k++) v += S->Qm[b][i * 4 + k] * J[(q + k) * n + w + j];
                S->QW[b][i * 3 + j] = v;
            }
    }
    /* column index of the reduced unknown of state index x (-1 if eliminated) */
    int red[CH_MAX_STATE];
    for (size_t i = 0; i < n; i++) red[i] = -1;
    for (size_t k = 0; k < m; k++) red[S->dyn[k]] = (int)k;
    for (size_t k = 0; k < m; k++) {
        size_t row = S->dyn[k];
        double *A = S->LU + k * m;
        for (size_t j = 0; j < m; j++) A[j] = -J[row * n + S->dyn[j]];
        A[k] += c;
        /* position columns: -J_row,r dr = -J_row,r dv / c (+ constant) */
        for (size_t p = 0; p < S->npos; p++) {
            size_t r = S->posrow[p];
            double jr = J[row * n + r];
            if (jr != 0.0) A[red[VEL_OF(r)]] -= jr / c;
        }
        /* quaternion columns: -J_row,q dq = -J_row,q QW dw (+ constant) */
        for (size_t b = 0; b < S->nb; b++) {
            size_t q = S->qrow[b], w = S->wrow[b];
            for (int j = 0; j < 3; j++) {
                double v = 0.0;
                for (int i = 0; i < 4; i++) v += J[row * n + q + i] * S->QW[b][i * 3 + j];
                A[red[w + j]] -= v;
            }
        }
    }
    S->ng = S->npos + 4 * S->nb;
    for (size_t k = 0; k < m; k++) {
        size_t row = S->dyn[k];
        double *g = S->G + k * S->ng;
        for (size_t p = 0; p < S->npos; p++) g[p] = J[row * n + S->posrow[p]] / c;
        for (size_t b = 0; b < S->nb; b++)
            for (int i = 0; i < 4; i++) g[S->npos + 4 * b + (size_t)i] = J[row * n + S->qrow[b] + (size_t)i];
    }
    return lu_factor(m, S->LU, S->piv);
}

/* Solves (c I - J) x = rhs (length ny) into x, with the matrix factor() prepared. */
static void solve(const ros_system *S, const double *rhs, double *x)
{
    const size_t m = S->m, ng = S->ng;
    const double c = S->c;
    double w[CH_MAX_STATE]; /* b_r of the position rows, then Qm b_q per body */
    for (size_t p = 0; p < S->npos; p++) w[p] = rhs[S->posrow[p]];
    double *qb = w + S->npos;
    for (size_t b = 0; b < S->nb; b++)
        for (int i = 0; i < 4; i++) {
            double v = 0.0;
            for (int k = 0; k < 4; k++) v += S->Qm[b][i * 4 + k] * rhs[S->qrow[b] + k];
            qb[4 * b + (size_t)i] = v;
        }
    double z[CH_MAX_STATE];
    for (size_t k = 0; k < m; k++) {
        const double *g = S->G + k * ng;
        double v = rhs[S->dyn[k]];
        for (size_t j = 0; j < ng; j++) v += g[j] * w[j];
        z[k] = v;
    }
    lu_solve(m, S->LU, S->piv, z);
    for (size_t k = 0; k < m; k++) x[S->dyn[k]] = z[k];
    for (size_t p = 0; p < S->npos; p++) {
        size_t r = S->posrow[p];
        x[r] = (rhs[r] + x[VEL_OF(r)]) / c;
    }
    for (size_t b = 0; b < S->nb; b++) {
        size_t q = S->qrow[b], wr = S->wrow[b];
        for (int i = 0; i < 4; i++) {
            double v = qb[4 * b + (size_t)i];
            for (int j = 0; j < 3; j++) v += S->QW[b][i * 3 + j] * x[wr + j];
            x[q + i] = v;
        }
    }
}

/* ---------------------------------------------------------------- the step */

/* Tolerance weight of state entry i (block from its offset in the body). */
static double weight(const chute_sim *s, size_t i, double y0, double y1)
{
    size_t o = i;
    if (s->massive_node && i >= s->on) o = i - s->on; /* position 0..2, velocity 3..5 */
    else if (s->canopy && i >= s->oc) o = i - s->oc;
    int blk = o < 3 ? 0 : (o < 6 ? 1 : (o < 10 ? 2 : 3));
    if (blk == 0) return s->ros_atol[0];
    double a = fabs(y0) > fabs(y1) ? fabs(y0) : fabs(y1);
    return s->ros_atol[blk] + s->ros_rtol * a;
}

static int state_finite(const double *y, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(y[i])) return 0;
    return 1;
}


/* Are the diagnostics (node, tensions) those of an evaluation at the current state? */
static int diag_current(const chute_sim *s)
{
    return s->ros_diag_ok && s->k1_valid && s->ros_diag_t == s->t && memcmp(s->ros_diag_y, s->y, s->ny * sizeof *s->y) == 0;
}

static void diag_mark(chute_sim *s)
{
    s->ros_diag_ok = 1;
    s->ros_diag_t = s->t;
    memcpy(s->ros_diag_y, s->y, s->ny * sizeof *s->y);
}

int chute_i_ros_advance(chute_sim *s, double dt)
{
    /* The transformed coefficients, computed here (a few hundred operations per grid step)
     * rather than cached in a static that threads would race to fill. */
    ros_method Mc;
    method_init(&Mc);
    const ros_method *M = &Mc;
    const size_t n = s->ny;
    if (!s->zones_valid || !s->k1_valid || !diag_current(s)) {
        if (!s->zones_valid) chute_i_sim_sync_zones(s);
        s->k1_valid = 0;
        CH_TRY(chute_i_sim_ensure_k1(s));
        diag_mark(s);
    }
    const double t_end = s->t + dt;
    double hmax = s->ros_hmax < dt ? s->ros_hmax : dt;
    double h = s->ros_h > 0.0 ? s->ros_h : 0.0;
    if (!(h > 0.0)) {
        /* A first step from the rates: 1 % of the time a velocity or rate takes to change by
         * its tolerance-weighted size, at most 1 ms (the line snatch is that fast). */
        double d = 0.0;
        for (size_t i = 0; i < n; i++) {
            double r = s->k1[i] / weight(s, i, s->y[i], s->y[i]);
            d += r * r;
        }
        d = sqrt(d / (double)n);
        h = d > 0.0 ? 0.01 / d : 1e-3;
        if (h > 1e-3) h = 1e-3;
        if (h < s->ros_hmin) h = s->ros_hmin;
    }
    const int zoned = s->split_zones && s->wind && chute_i_wind_has_zones(s->wind);
    const size_t nbodies = s->canopy ? 2 : 1;
    double J[CH_MAX_STATE * CH_MAX_STATE];
    ros_system S;
    layout(s, &S);
    int have_j = 0, jage = 0; /* the Jacobian is held for up to ROS_JKEEP accepted steps */
    double h_fact = 0.0;      /* the step the matrix was last factored for */
    while (s->t < t_end) {
        double rem = t_end - s->t;
        int last = 0;
        if (h > hmax) h = hmax;
        double hw = h; /* the step the control asked for */
        if (h >= rem * (1.0 - 1e-9)) {
            h = rem;
            last = 1;
        } else if (h > 0.5 * rem) {
            h = 0.5 * rem; /* two even steps instead of a long and a sliver */
        }
        /* A gust-zone crossing inside the step: the step ends there (predicted from the state
         * and its rate over this step, exact to third order in it), the body moves to the
         * next zone and the step's last evaluation sees that zone's wind. */
        size_t zbody = 0;
        int zdir = 0, cross = 0;
        if (zoned) {
            double tau = chute_i_events_predict(s, chute_i_zone_events, nbodies, h, &zbody, &zdir);
            if (tau < h - 1e-9 * h) {
                h = tau;
                cross = 1;
                last = 0;
            }
        }
        if (!have_j) {
            CH_TRY(chute_i_sim_jacobian(s, s->t, J));
            s->ros_jacobians++;
            have_j = 1;
            jage = 0;
            h_fact = 0.0;
        }
        if (h != h_fact && factor(&S, J, 1.0 / (h * ros_gamma)) != 0)
            return chute_i_fail(&s->err, CHUTE_E_DIVERGED,
                                "the Rosenbrock step's matrix is singular at t = %.6g s (h = %g s)", s->t, h);
        h_fact = h;
        double u[ROS_S][CH_MAX_STATE], yt[CH_MAX_STATE] = {0}, rhs[CH_MAX_STATE], f[CH_MAX_STATE];
        const double t0 = s->t;
        int rc = CHUTE_OK;
        for (int i = 0; i < ROS_S && rc == CHUTE_OK; i++) {
            if (i == 0) {
                memcpy(f, s->k1, n * sizeof *f);
            } else {
                for (size_t k = 0; k < n; k++) {
                    double v = s->y[k];
                    for (int j = 0; j < i; j++) v += M->a[i][j] * u[j][k];
                    yt[k] = v;
                }
                rc = chute_i_sim_rhs(s, t0 + M->alpha[i] * h, yt, f);
                if (rc != CHUTE_OK) break;
            }
            for (size_t k = 0; k < n; k++) {
                double v = f[k];
                for (int j = 0; j < i; j++) v += (M->c[i][j] / h) * u[j][k];
                rhs[k] = v;
            }
            solve(&S, rhs, u[i]);
        }
        double err = HUGE_VAL;
        if (rc == CHUTE_OK) {
            double e2 = 0.0;
            for (size_t k = 0; k < n; k++) {
                double v = s->y[k], e = 0.0;
                for (int j = 0; j < ROS_S; j++) {
                    v += M->m[j] * u[j][k];
                    e += M->e[j] * u[j][k];
                }
                yt[k] = v;
                double r = e / weight(s, k, s->y[k], v);
                e2 += r * r;
            }
            err = sqrt(e2 / (double)n);
            if (!isfinite(err) || !state_finite(yt, n)) err = HUGE_VAL;
        } else if (rc != CHUTE_E_DIVERGED && rc != CHUTE_E_SOLVER) {
            return rc; /* a failure of the inputs (wind, terrain): not the step's */
        }
        int accept = err <= 1.0;
        double fy[CH_MAX_STATE];
        if (accept) {
            if (quat_normalize(yt + 6) != 0 || (s->canopy && quat_normalize(yt + s->oc + 6) != 0)) accept = 0;
        }
        size_t zone_was = s->zone[zbody];
        if (accept) {
            if (cross) s->zone[zbody] = zdir > 0 ? s->zone[zbody] + 1 : s->zone[zbody] - 1;
            rc = chute_i_sim_rhs(s, last ? t_end : t0 + h, yt, fy);
            if (rc != CHUTE_OK) s->zone[zbody] = zone_was;
            if (rc != CHUTE_OK && rc != CHUTE_E_DIVERGED && rc != CHUTE_E_SOLVER) return rc;
            if (rc != CHUTE_OK) accept = 0, err = HUGE_VAL;
        }
        /* accepted: the PI controller (Gustafsson; Hairer and Wanner, Sec. IV.8, k = 3), which
         * follows a smooth error without the grow-reject cycle; rejected: the plain one */
        double ep = s->ros_errprev > 1e-4 ? s->ros_errprev : 1e-4;
        double fac = !(err > 0.0) ? 4.0
                     : (accept ? 0.9 * pow(err, -0.7 / 3.0) * pow(ep, 0.4 / 3.0) : 0.9 * pow(err, -1.0 / 3.0));
        if (fac > 4.0) fac = 4.0;
        if (fac < 0.2) fac = 0.2;
        if (!accept) {
            if (h <= s->ros_hmin * (1.0 + 1e-12)) {
                s->ros_diag_ok = 0;
                if (rc != CHUTE_OK) return rc;
                return chute_i_fail(&s->err, CHUTE_E_DIVERGED,
                                    "the Rosenbrock step fell below its minimum %g s at t = %.6g s (error %.3g of the "
                                    "tolerance)", s->ros_hmin, t0, err);
            }
            chute_i_clear(&s->err);
            if (jage > 0) have_j = 0; /* a held Jacobian: rebuilt here before the step is cut */
            h *= fac > 0.5 ? 0.5 : fac;
            if (h < s->ros_hmin) h = s->ros_hmin;
            continue;
        }
        s->ros_errprev = err;
        memcpy(s->y, yt, n * sizeof *yt);
        memcpy(s->k1, fy, n * sizeof *fy);
        s->t = last ? t_end : t0 + h;
        diag_mark(s);
        s->counter[CHUTE_COUNTER_STEPS]++;
        chute_i_sim_sample_peaks(s);
        if (zoned) {
            /* a crossing the prediction missed (by more than 1e-4 of a zone): lock again */
            int missed = 0;
            for (size_t b = 0; b < nbodies; b++) {
                double z = s->y[b ? s->oc + 2 : 2], below, above, slack = 1e-4 * s->wind->d_l;
                chute_i_wind_zone_bounds(s->wind, s->zone[b], &below, &above);
                if (z < below - slack || z > above + slack) missed = 1;
            }
            if (missed) {
                chute_i_sim_sync_zones(s);
                CH_TRY(chute_i_sim_rhs(s, s->t, s->y, s->k1));
                diag_mark(s);
            }
        }
        if (++jage >= ROS_JKEEP) have_j = 0;
        /* the step the control wants next; a last step cut to the grid does not shrink it.
         * With the Jacobian held, a growth below 20 % keeps the step and its factors. */
        double hn = h * fac;
        if (have_j && fac > 1.0 && fac < 1.2) hn = h;
        /* a last step cut to a sliver of what the control asked for says little about the
         * next one: the request stands */
        s->ros_h = (last || cross) && h < 0.5 * hw ? hw : hn;
        if (last) break;
        h = cross && h < 0.5 * hw ? hw : hn;
    }
    return CHUTE_OK;
}
