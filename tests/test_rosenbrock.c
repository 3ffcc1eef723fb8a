/*
 * The 6-DOF Rosenbrock-W integrator (chute_sim_set_integrator, sim_rosenbrock.c):
 *   - ROS34PW2's published coefficients satisfy the order conditions of order 3 (embedded 2)
 *     and the method is L-stable (R(inf) = 0), the embedded one not (R(inf) = 0.48...);
 *   - the observed order on a smooth problem (a hanging payload's bounce and swing) is 3;
 *   - the analytic Jacobian (sim_jacobian.c) against central differences of the whole
 *     equations of motion, block by block, on case P in gusts;
 *   - case P lands within 1 cm of converged RK4, calm and in 2-D and 3-D gusts;
 *   - the settings: defaults, bounds, errors naming the parameter; RK4 stays the default.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#define CHUTE_EXPERIMENTAL
#include "chute/experimental.h"
#include "sim_internal.h"
#include "test_util.h"

void chute_i_ros_coefficients(double *gamma, double alpha[16], double gam[16], double b[4], double bhat[4]);

/* b^T (I - z B)^-1 1 with B = alpha + Gamma (lower triangular), at z -> inf: R(inf) = 1 - b^T B^-1 1. */
static double r_inf(const double *B, const double *b)
{
    double x[4];
    for (int i = 0; i < 4; i++) {
        double v = 1.0;
        for (int j = 0; j < i; j++) v -= B[i * 4 + j] * x[j];
        x[i] = v / B[i * 4 + i];
    }
    double s = 0.0;
    for (int i = 0; i < 4; i++) s += b[i] * x[i];
    return 1.0 - s;
}

static void test_order_conditions(void **state)
{
    (void)state;
    double g, al[16], ga[16], b[4], bh[4], B[16], a[4] = {0}, be[4] = {0};
    chute_i_ros_coefficients(&g, al, ga, b, bh);
    for (int i = 0; i < 16; i++) B[i] = al[i] + ga[i];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < i; j++) {
            a[i] += al[i * 4 + j];
            be[i] += B[i * 4 + j]; /* beta'_i: the off-diagonal row sum */
        }
    double s1 = 0, s2 = 0, s3 = 0, s4 = 0, e1 = 0, e2 = 0;
    for (int i = 0; i < 4; i++) {
        s1 += b[i];
        s2 += b[i] * be[i];
        s3 += b[i] * a[i] * a[i];
        for (int j = 0; j < i; j++) s4 += b[i] * B[i * 4 + j] * be[j];
        e1 += bh[i];
        e2 += bh[i] * be[i];
    }
    /* Hairer and Wanner, Table IV.7.1: the coefficients are given to 17 digits, so the
     * conditions hold to a few ulps of the sums' terms (|b_i| <= 1.6). */
    const double tol = 1e-14;
    assert_near(s1, 1.0, tol);
    assert_near(s2, 0.5 - g, tol);
    assert_near(s3, 1.0 / 3.0, tol);
    assert_near(s4, 1.0 / 6.0 - g + g * g, tol);
    assert_near(e1, 1.0, tol);
    assert_near(e2, 0.5 - g, tol);
    /* the embedded solution is not of order 3 (else it would estimate nothing) */
    double e3 = 0.0;
    for (int i = 0; i < 4; i++) e3 += bh[i] * a[i] * a[i];
    assert_true(fabs(e3 - 1.0 / 3.0) > 1e-3);
    /* L-stability of the main method; the embedded one is A- but not L-stable */
    assert_near(r_inf(B, b), 0.0, 1e-14);
    assert_near(fabs(r_inf(B, bh)), 0.48, 0.01);
}

/* The hanging payload of test_modes (two springs in series, a fixed anchor, vacuum), set
 * swinging and bouncing: smooth, mildly stiff (the bounce at 30 rad/s). */
static chute_sim *hanging(double tilt)
{
    chute_payload *p;
    chute_network *n;
    chute_atmosphere *a;
    chute_sim *s;
    const double J[9] = {0.9, 0, 0, 0, 0.9, 0, 0, 0, 0.5}, up[3] = {0.0, 0.0, 0.4}, anchor[3] = {0.0, 0.0, 100.0};
    assert_ok(chute_payload_create(&p, NULL, 0));
    assert_ok(chute_payload_set_mass(p, 12.0));
    assert_ok(chute_payload_set_inertia(p, J));
    assert_ok(chute_payload_add_attach_point(p, up, NULL));
    assert_ok(chute_network_create(&n, NULL, 0));
    assert_ok(chute_network_add_bridle(n, 0, 1.0, 3.0e4, 0.0, NULL));
    assert_ok(chute_network_set_riser(n, 2.0, 1.5e4, 0.0));
    assert_ok(chute_network_set_fixed_anchor(n, anchor));
    assert_ok(chute_atmosphere_create(&a, NULL, 0));
    assert_ok(chute_atmosphere_set_constant(a, 0.0, 288.15, 0.0));
    assert_ok(chute_sim_create(NULL, p, n, a, NULL, &s, NULL, 0));
    chute_payload_destroy(p);
    chute_network_destroy(n);
    chute_atmosphere_destroy(a);
    /* Below the anchor, the lines (3 m) stretched 5 mm beyond the weight's 11.8 mm
     * (k_eff = 1e4 N/m), moving aside at 0.3 m/s: the bounce stays inside the stretch,
     * every line taut throughout (a slack line would be a kink in the equations, not a
     * smooth problem), and the pendulum swings. */
    double dz = 3.0 + 12.0 * 9.80665 / 1.0e4 + 0.005;
    const double pos[3] = {0.0, 0.0, 100.0 - dz - 0.4}, q[4] = {cos(tilt / 2), 0.0, sin(tilt / 2), 0.0},
                 zero[3] = {0, 0, 0}, v[3] = {0.3, 0.0, 0.0};
    assert_ok(chute_sim_set_payload_state(s, pos, q, v, zero));
    return s;
}

/* Final state after T in n equal steps of one internal step each: the step limits pin
 * the step (min just below, max at dt) and a loose tolerance accepts it. */
static void fixed_steps(chute_sim *s, double T, int n, double *out)
{
    const double atol[4] = {1e3, 1e3, 1e3, 1e3};
    assert_ok(chute_sim_set_integrator(s, CHUTE_INTEGRATOR_ROSENBROCK));
    assert_ok(chute_sim_set_rosenbrock_tolerance(s, 0.1, atol));
    s->ros_h = T / n; /* the first step too */
    for (int i = 0; i < n; i++) assert_ok(chute_sim_step(s, T / n));
    size_t ny;
    assert_ok(chute_sim_get_state_vector(s, out, CH_MAX_STATE, &ny));
}

static void test_observed_order(void **state)
{
    (void)state;
    const double T = 0.4;
    double ref[CH_MAX_STATE], y[3][CH_MAX_STATE];
    chute_sim *s = hanging(0.0);
    /* the reference: RK4 at a step 1/16 of the finest below (error ~ 1e-5 of the finest's) */
    for (int i = 0; i < 1280; i++) assert_ok(chute_sim_step(s, T / 1280));
    size_t ny;
    assert_ok(chute_sim_get_state_vector(s, ref, CH_MAX_STATE, &ny));
    chute_sim_destroy(s);
    double e[3];
    for (int k = 0; k < 3; k++) {
        s = hanging(0.0);
        fixed_steps(s, T, 20 << k, y[k]);
        chute_sim_destroy(s);
        double m = 0.0;
        for (int i = 0; i < 3; i++) m = fmax(m, fabs(y[k][i] - ref[i]));
        e[k] = m;
    }
    double p1 = log2(e[0] / e[1]), p2 = log2(e[1] / e[2]);
    printf("observed order: %.2f %.2f (position errors %.3g %.3g %.3g m)\n", p1, p2, e[0], e[1], e[2]);
    /* order 3: halving the step divides the error by 8; the band leaves room for the
     * pre-asymptotic first halving (the bounce at ~30 rad/s is h omega = 0.6 at 20 steps) */
    assert_true(p2 > 2.6 && p2 < 3.6);
}

/* Relative Frobenius error of the analytic Jacobian's block rows x cols against FD. */
static double block_error(const double *Ja, const double *Jf, size_t n, const size_t *rows, size_t nr,
                          const size_t *cols, size_t nc)
{
    double d2 = 0.0, f2 = 0.0;
    for (size_t i = 0; i < nr; i++)
        for (size_t j = 0; j < nc; j++) {
            double a = Ja[rows[i] * n + cols[j]], f = Jf[rows[i] * n + cols[j]];
            d2 += (a - f) * (a - f);
            f2 += f * f;
        }
    return f2 > 0.0 ? sqrt(d2 / f2) : sqrt(d2);
}

static chute_sim *case_p(int gust, int integrator)
{
    chute_wind *w = NULL;
    chute_sim *s = NULL;
    char err[256];
    if (gust) assert_ok(chute_case_p_wind_create(gust == 2 ? CHUTE_GUST_2D : CHUTE_GUST_3D, 8.0, &w, err, sizeof err));
    assert_ok(chute_case_p_create(1, w, &s, err, sizeof err));
    if (w) assert_ok(chute_sim_draw_wind(s, 1, 0));
    chute_wind_destroy(w);
    assert_ok(chute_sim_set_integrator(s, integrator));
    return s;
}

static void test_jacobian_blocks(void **state)
{
    (void)state;
    chute_sim *s = case_p(1, CHUTE_INTEGRATOR_RK4);
    for (int i = 0; i < 500; i++) assert_ok(chute_sim_step(s, 0.01)); /* 5 s: settled, in gusts */
    s->k1_valid = 0;
    assert_ok(chute_i_sim_ensure_k1(s)); /* the diagnostics of the current state */
    const size_t n = s->ny;
    double Ja[CH_MAX_STATE * CH_MAX_STATE], Jf[CH_MAX_STATE * CH_MAX_STATE];
    assert_ok(chute_i_sim_jacobian(s, s->t, Ja));
    chute_sim *c = NULL;
    assert_ok(chute_sim_clone(s, &c, NULL, 0));
    c->zones_valid = 0;
    assert_ok(chute_i_sim_fd_jacobian(c, Jf));
    chute_sim_destroy(c);
    const size_t kin[] = {0, 1, 2, 6, 7, 8, 9, 13, 14, 15, 19, 20, 21, 22};
    const size_t dyn[] = {3, 4, 5, 10, 11, 12, 16, 17, 18, 23, 24, 25};
    const size_t posatt[] = {0, 1, 2, 6, 7, 8, 9, 13, 14, 15, 19, 20, 21, 22};
    const size_t vel[] = {3, 4, 5, 16, 17, 18}, rate[] = {10, 11, 12, 23, 24, 25};
    size_t all[CH_MAX_STATE];
    for (size_t i = 0; i < n; i++) all[i] = i;
    double e_kin = block_error(Ja, Jf, n, kin, 14, all, n);
    double e_line = block_error(Ja, Jf, n, dyn, 12, posatt, 14);
    double e_vel = block_error(Ja, Jf, n, dyn, 12, vel, 6);
    double e_rate = block_error(Ja, Jf, n, dyn, 12, rate, 6);
    double e_all = block_error(Ja, Jf, n, all, n, all, n);
    printf("Jacobian relative errors (Frobenius, case P T1, 3-D gusts, t = 5 s): kinematics %.2e, "
           "forces/moments in positions and attitudes %.2e, in velocities %.2e, in rates %.2e, whole %.2e\n",
           e_kin, e_line, e_vel, e_rate, e_all);
    /* Kinematics and the rate columns (gyroscopic; no line damping in case P) are exact: the
     * differences' own error (h^2 f''' / 6 at h = 1e-6 relative, plus round-off eps / h ~ 1e-10)
     * bounds them. The position/attitude block leaves out the density's and the wind's
     * gradients (about 1e-4 of the line stiffness: dRho/dz ~ 1e-4 rho per m) and the added
     * mass's turn with the attitude (am_lateral != am_axial: a few percent of the canopy's
     * attitude columns); the velocity block is the force laws' own (forward) differences. */
    assert_true(e_kin < 1e-6);
    assert_true(e_rate < 1e-5);
    assert_true(e_line < 2e-3);
    assert_true(e_vel < 1e-5); /* forward differences of the force laws: ~1e-7 */
    assert_true(e_all < 2e-3);
    chute_sim_destroy(s);
}

/* Landing and peak riser tension of case P. */
static void land(int gust, int integrator, double dt, double out[4])
{
    chute_sim *s = case_p(gust, integrator);
    assert_ok(chute_sim_run_to_landing(s, dt, 600.0));
    double t, p[3];
    assert_ok(chute_sim_get_landing(s, &t, p, NULL));
    double pk;
    assert_ok(chute_sim_get_peak(s, CHUTE_PEAK_RISER_TENSION, &pk, NULL, NULL));
    out[0] = p[0], out[1] = p[1], out[2] = t, out[3] = pk;
    chute_sim_destroy(s);
}

static void test_case_p_landings(void **state)
{
    (void)state;
    /* calm, 2-D gusts (the plane swing takes alpha through 0: the hardest for the error
     * control) and 3-D gusts, seed 1 */
    for (int gust = 0; gust <= 3; gust += 1 + (gust == 0)) {
        double ref[4], ros[4];
        /* RK4 at 1 ms: its landings at 10, 2 and 1 ms agree to 4 mm (docs/validation.md) */
        land(gust, CHUTE_INTEGRATOR_RK4, 0.001, ref);
        land(gust, CHUTE_INTEGRATOR_ROSENBROCK, CHUTE_ROSENBROCK_AUTO_GRID_S, ros);
        double d = hypot(ros[0] - ref[0], ros[1] - ref[1]);
        printf("case P T1 %s: landing %.2f mm from RK4 at 1 ms, t %+.2e s, peak riser %+.2f %%\n",
               gust == 3 ? "3-D gusts" : gust == 2 ? "2-D gusts" : "calm", 1e3 * d, ros[2] - ref[2], 100.0 * (ros[3] / ref[3] - 1.0));
        assert_true(d < 0.01);                  /* 1 cm: the aim */
        assert_true(fabs(ros[2] - ref[2]) < 2e-3); /* 1 cm of height at ~5 m/s */
        /* The peak, sampled at the internal steps' ends (a parabola through the last three,
     * peaks.c): measured 0.16-0.17 % low; 0.5 % is the aim. */
        assert_true(fabs(ros[3] / ref[3] - 1.0) < 0.005);
    }
}

static void test_settings(void **state)
{
    (void)state;
    chute_sim *s = case_p(0, CHUTE_INTEGRATOR_RK4);
    int it = -1;
    chute_sim *fresh = NULL;
    char err[256];
    assert_ok(chute_case_p_create(1, NULL, &fresh, err, sizeof err));
    assert_ok(chute_sim_get_integrator(fresh, &it));
    assert_int_equal(it, CHUTE_INTEGRATOR_RK4);
    chute_sim_destroy(fresh);
    assert_int_equal(chute_integrator_count(), 2);
    assert_string_equal(chute_integrator_name(CHUTE_INTEGRATOR_ROSENBROCK), "rosenbrock");
    assert_null(chute_integrator_name(2));
    assert_ok(chute_integrator_find("rk4", &it));
    assert_int_equal(it, CHUTE_INTEGRATOR_RK4);
    assert_status(chute_sim_set_integrator(s, 2), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "integrator");
    double rtol, atol[4];
    assert_ok(chute_sim_get_rosenbrock_tolerance(s, &rtol, atol));
    assert_near(rtol, 1e-5, 0.0);
    assert_near(atol[0], 1e-5, 0.0);
    assert_near(atol[3], 0.1, 0.0);
    const double bad[4] = {1e-5, -1.0, 1e-3, 0.1};
    assert_status(chute_sim_set_rosenbrock_tolerance(s, 1e-5, bad), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "atol velocity_m_s");
    assert_status(chute_sim_set_rosenbrock_tolerance(s, 0.5, atol), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "rtol");
    assert_status(chute_sim_set_rosenbrock_tolerance(s, NAN, atol), CHUTE_E_INVALID_ARG);
    assert_status(chute_sim_set_rosenbrock_step_limits(s, 0.1, 0.01), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "min_step_s");
    assert_ok(chute_sim_set_rosenbrock_step_limits(s, 1e-6, 0.5));
    double lo, hi;
    assert_ok(chute_sim_get_rosenbrock_step_limits(s, &lo, &hi));
    assert_near(lo, 1e-6, 0.0);
    assert_near(hi, 0.5, 0.0);
    /* a step limit the control cannot meet: a clear failure, the state as it was */
    assert_ok(chute_sim_set_integrator(s, CHUTE_INTEGRATOR_ROSENBROCK));
    assert_ok(chute_sim_set_rosenbrock_step_limits(s, 0.2, 0.5));
    double y0[CH_MAX_STATE], y1[CH_MAX_STATE];
    size_t ny;
    assert_ok(chute_sim_get_state_vector(s, y0, CH_MAX_STATE, &ny));
    s->ros_h = 0.3;
    assert_status(chute_sim_step(s, 0.3), CHUTE_E_DIVERGED); /* the minimum, or a line torn on the way */
    assert_ok(chute_sim_get_state_vector(s, y1, CH_MAX_STATE, &ny));
    assert_memory_equal(y0, y1, ny * sizeof *y0);
    /* the auto step of the Rosenbrock integrator is its grid */
    double dt;
    assert_ok(chute_sim_get_auto_step(s, &dt));
    assert_near(dt, CHUTE_ROSENBROCK_AUTO_GRID_S, 0.0);
    chute_sim_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_order_conditions), cmocka_unit_test(test_observed_order),
        cmocka_unit_test(test_jacobian_blocks),  cmocka_unit_test(test_case_p_landings),
        cmocka_unit_test(test_settings),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
