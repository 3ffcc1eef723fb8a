/*
 * Tests of lib/mc/stats.c (include/chute/stats.h): hand-computed small sets, closed-form
 * ellipses, and a large circular-normal sample whose CEP and circle fractions are known
 * analytically. The sample comes from a deterministic SplitMix64 + Box-Muller generator
 * defined here, so the test does not depend on the library's own random module.
 */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>
#include "test_util.h"
#include "chute/stats.h"

#define PI 3.14159265358979323846

/* ------------------------------------------------------------------------------------ */
/* Deterministic generator                                                              */

/* rng and rng_next: test_util.h */

/* Uniform in (0, 1]: never 0, so log() below is finite. */
static double rng_uniform(rng *r) { return ((double)(rng_next(r) >> 11) + 1.0) * 0x1.0p-53; }

/* n points of a circular normal N((mx, my), sigma^2 I) by Box-Muller. */
static void normal_sample(uint64_t seed, size_t n, double mx, double my, double sigma, double *x, double *y)
{
    rng r = {seed};
    for (size_t i = 0; i < n; i++) {
        const double rad = sigma * sqrt(-2.0 * log(rng_uniform(&r))), th = 2.0 * PI * rng_uniform(&r);
        x[i] = mx + rad * cos(th);
        y[i] = my + rad * sin(th);
    }
}

/* ------------------------------------------------------------------------------------ */
/* Mean, covariance, summary                                                             */

/* x = {2, 4, 4, 6}, y = {1, 3, 2, 6}: mean (4, 3); deviations dx = (-2, 0, 0, 2),
 * dy = (-2, 0, -1, 3); sums dx^2 = 8, dx dy = 10, dy^2 = 14; over n - 1 = 3. */
static const double HX[4] = {2, 4, 4, 6}, HY[4] = {1, 3, 2, 6};

static void test_mean_cov_hand(void **state)
{
    (void)state;
    double m[2], c[3];
    /* All values are exact small integers or their ratios: only the final division and
     * sqrt round, so 1e-14 (a few ulp of O(1) numbers) is ample. */
    assert_ok(chute_stats_mean_cov(4, HX, HY, m, c));
    assert_near(m[0], 4.0, 1e-14);
    assert_near(m[1], 3.0, 1e-14);
    assert_near(c[0], 8.0 / 3.0, 1e-14);
    assert_near(c[1], 10.0 / 3.0, 1e-14);
    assert_near(c[2], 14.0 / 3.0, 1e-14);
    assert_ok(chute_stats_mean_cov(4, HX, HY, NULL, NULL));
    assert_ok(chute_stats_mean_cov(4, HX, HY, NULL, c));
    assert_near(c[1], 10.0 / 3.0, 1e-14);

    /* The same set shifted by 1e8: every coordinate, the mean and every deviation are
     * still exact in double, so a numerically stable (two-pass) algorithm returns the same
     * covariance to rounding of the final division; the one-pass sum-of-squares formula
     * would lose all digits (squares ~1e16 with ulp 2). */
    double sx[4], sy[4];
    for (int i = 0; i < 4; i++) {
        sx[i] = HX[i] + 1e8;
        sy[i] = HY[i] - 1e8;
    }
    assert_ok(chute_stats_mean_cov(4, sx, sy, m, c));
    assert_near(m[0], 1e8 + 4.0, 1e-7); /* ulp(1e8) = 1.5e-8 */
    assert_near(m[1], -1e8 + 3.0, 1e-7);
    assert_near(c[0], 8.0 / 3.0, 1e-12);
    assert_near(c[1], 10.0 / 3.0, 1e-12);
    assert_near(c[2], 14.0 / 3.0, 1e-12);
}

static void test_summarize_hand(void **state)
{
    (void)state;
    chute_stats_summary s = CHUTE_STATS_SUMMARY_INIT;
    /* target NULL = origin */
    assert_ok(chute_stats_summarize(4, HX, HY, NULL, &s));
    assert_int_equal(s.n, 4);
    const double sdx = sqrt(8.0 / 3.0), sdy = sqrt(14.0 / 3.0);
    assert_near(s.mean[0], 4.0, 1e-14);
    assert_near(s.mean[1], 3.0, 1e-14);
    assert_near(s.std[0], sdx, 1e-14);
    assert_near(s.std[1], sdy, 1e-14);
    assert_near(s.cov[1], 10.0 / 3.0, 1e-14);
    assert_near(s.se_mean[0], sdx / 2.0, 1e-14);          /* std / sqrt(4) */
    assert_near(s.se_mean[1], sdy / 2.0, 1e-14);
    assert_near(s.se_std[0], sdx / sqrt(6.0), 1e-14);     /* std / sqrt(2 (4 - 1)) */
    assert_near(s.se_std[1], sdy / sqrt(6.0), 1e-14);
    assert_near(s.target[0], 0.0, 0.0);
    assert_near(s.target[1], 0.0, 0.0);
    /* Radii about the mean (4, 3): sqrt 8, 0, 1, sqrt 13 -> sorted 0, 1, sqrt 8, sqrt 13;
     * median (1 + sqrt 8) / 2. n = 4: ranks 2 -+ 1.96 -> floor 0.04 = 0 -> 1 and
     * ceil 3.96 = 4, so se = (sqrt 13 - 0) / 3.92. */
    assert_near(s.cep_mean, 0.5 * (1.0 + sqrt(8.0)), 1e-14);
    assert_near(s.se_cep_mean, sqrt(13.0) / (2.0 * 1.959964), 1e-14);
    /* Radii about the origin: sqrt 5, 5, sqrt 20, sqrt 72 -> median (sqrt 20 + 5) / 2,
     * se = (sqrt 72 - sqrt 5) / 3.92. */
    assert_near(s.cep_target, 0.5 * (sqrt(20.0) + 5.0), 1e-14);
    assert_near(s.se_cep_target, (sqrt(72.0) - sqrt(5.0)) / (2.0 * 1.959964), 1e-14);

    /* Explicit target (4, 3) = the mean: both CEPs agree. */
    const double t[2] = {4.0, 3.0};
    assert_ok(chute_stats_summarize(4, HX, HY, t, &s));
    assert_near(s.target[0], 4.0, 0.0);
    assert_near(s.target[1], 3.0, 0.0);
    assert_near(s.cep_target, s.cep_mean, 1e-14);
    assert_near(s.se_cep_target, s.se_cep_mean, 1e-14);
}

/*
 * The extensible summary (stats.h): the 1.0 layout, spelled out here member by member as a
 * program built against the 1.0 headers sees it, must stay a prefix of the struct; a caller
 * of that size gets every member; a later caller's bigger struct has its trailing bytes
 * left alone; a struct_size below the 1.0 layout is refused before anything is written.
 */
typedef struct summary_1_0 {
    size_t struct_size, n;
    double mean[2], std[2], cov[3], se_mean[2], se_std[2];
    double cep_mean, cep_target, se_cep_mean, se_cep_target;
    double target[2];
} summary_1_0;

#define SAME_OFFSET(m) assert_int_equal(offsetof(summary_1_0, m), offsetof(chute_stats_summary, m))

static void test_summary_layout(void **state)
{
    (void)state;
    SAME_OFFSET(struct_size);
    SAME_OFFSET(n);
    SAME_OFFSET(mean);
    SAME_OFFSET(std);
    SAME_OFFSET(cov);
    SAME_OFFSET(se_mean);
    SAME_OFFSET(se_std);
    SAME_OFFSET(cep_mean);
    SAME_OFFSET(cep_target);
    SAME_OFFSET(se_cep_mean);
    SAME_OFFSET(se_cep_target);
    SAME_OFFSET(target);
    assert_true(sizeof(chute_stats_summary) >= sizeof(summary_1_0));
    chute_stats_summary init = CHUTE_STATS_SUMMARY_INIT;
    assert_int_equal(init.struct_size, sizeof(chute_stats_summary));

    const double t[2] = {1.0, -2.0};
    chute_stats_summary ref = CHUTE_STATS_SUMMARY_INIT;
    assert_ok(chute_stats_summarize(4, HX, HY, t, &ref));
    assert_int_equal(ref.struct_size, sizeof(chute_stats_summary));   /* kept as the caller set it */

    /* An old binary: its own struct, its own size. Every 1.0 member is filled, to the bit. */
    summary_1_0 old;
    memset(&old, 0, sizeof old);
    old.struct_size = sizeof old;
    assert_ok(chute_stats_summarize(4, HX, HY, t, (chute_stats_summary *)&old));
    assert_int_equal(old.struct_size, sizeof old);
    assert_memory_equal(&old, &ref, sizeof old);

    /* A future caller whose summary has more members: the bytes after this library's
     * members are not written. */
    struct {
        chute_stats_summary s;
        unsigned char extra[64];
    } future;
    memset(&future, 0xA5, sizeof future);
    future.s.struct_size = sizeof future;
    assert_ok(chute_stats_summarize(4, HX, HY, t, &future.s));
    assert_int_equal(future.s.struct_size, sizeof future);
    assert_memory_equal((const char *)&future.s + sizeof(size_t), (const char *)&ref + sizeof(size_t),
                        sizeof ref - sizeof(size_t));
    for (size_t k = 0; k < sizeof future.extra; k++) assert_int_equal(future.extra[k], 0xA5);

    /* Too small (a caller that set the wrong size): refused, nothing written. */
    summary_1_0 small;
    memset(&small, 0x5A, sizeof small);
    small.struct_size = sizeof small - 1;
    summary_1_0 before = small;
    assert_status(chute_stats_summarize(4, HX, HY, t, (chute_stats_summary *)&small), CHUTE_E_INVALID_ARG);
    assert_memory_equal(&small, &before, sizeof small);
}

static void test_cep_hand(void **state)
{
    (void)state;
    double cep, se;
    /* About (1, 1): (1, 2) r = 1, (4, 5) r = 5, (1, -2) r = 3, (-1, 1) r = 2, (1, 1) r = 0.
     * Odd n = 5: sorted 0, 1, 2, 3, 5 -> median 2. Ranks 2.5 -+ 2.19: floor 0.31 = 0 -> 1,
     * ceil 4.69 = 5 -> se = (5 - 0) / 3.92. Exact arithmetic apart from the division. */
    const double x[5] = {1, 4, 1, -1, 1}, y[5] = {2, 5, -2, 1, 1};
    assert_ok(chute_stats_cep(5, x, y, 1.0, 1.0, &cep, &se));
    assert_near(cep, 2.0, 1e-15);
    assert_near(se, 5.0 / (2.0 * 1.959964), 1e-15);
    /* Even n = 4 (first four): sorted 1, 2, 3, 5 -> median (2 + 3) / 2; se may be NULL. */
    assert_ok(chute_stats_cep(4, x, y, 1.0, 1.0, &cep, NULL));
    assert_near(cep, 2.5, 1e-15);
    /* n = 1: the radius itself, and a zero-width interval. */
    assert_ok(chute_stats_cep(1, x + 1, y + 1, 1.0, 1.0, &cep, &se));
    assert_near(cep, 5.0, 1e-15);
    assert_near(se, 0.0, 0.0);
}

/* ------------------------------------------------------------------------------------ */
/* Ellipse                                                                               */

/* Checks that (cos a, sin a) is an eigenvector of cov with eigenvalue l: |C v - l v|. */
static void assert_eigvec(const double c[3], double angle, double l, double tol)
{
    const double vx = cos(angle), vy = sin(angle);
    assert_near(c[0] * vx + c[1] * vy, l * vx, tol);
    assert_near(c[1] * vx + c[2] * vy, l * vy, tol);
}

static void test_ellipse_closed_form(void **state)
{
    (void)state;
    double a, b, ang;
    /* cov xx = 4, xy = 1.5, yy = 1: angle 0.5 atan2(3, 3) = pi/8, eigenvalues
     * 2.5 +- sqrt(1.5^2 + 1.5^2) = 2.5 +- sqrt(4.5). p = 1 - e^-1/2 makes the chi-square
     * factor -2 ln(1 - p) = 1, so the semi-axes are sqrt(lambda). Closed-form arithmetic on
     * O(1) numbers: 1e-12 leaves a factor ~1e3 over rounding (p itself rounds). */
    const double c1[3] = {4.0, 1.5, 1.0};
    const double l1 = 2.5 + sqrt(4.5), l2 = 2.5 - sqrt(4.5);
    const double p1 = 1.0 - exp(-0.5);
    assert_ok(chute_stats_ellipse(c1, p1, &a, &b, &ang));
    assert_near(ang, 0.5 * atan2(2.0 * 1.5, 4.0 - 1.0), 1e-12);
    assert_near(ang, PI / 8.0, 1e-12);
    assert_near(a, sqrt(l1), 1e-12);
    assert_near(b, sqrt(l2), 1e-12);
    assert_eigvec(c1, ang, l1, 1e-12);        /* the angle really is the major axis */
    assert_eigvec(c1, ang + PI / 2, l2, 1e-12);

    /* Negative correlation mirrors the angle. */
    const double c2[3] = {4.0, -1.5, 1.0};
    assert_ok(chute_stats_ellipse(c2, p1, &a, &b, &ang));
    assert_near(ang, -PI / 8.0, 1e-12);
    assert_near(a, sqrt(l1), 1e-12);
    assert_near(b, sqrt(l2), 1e-12);

    /* Axis-aligned: major along x gives 0, along y gives +pi/2 (never -pi/2, also for a
     * covariance -0.0 which would make atan2 return -pi). Exact cases. */
    const double cx[3] = {4.0, 0.0, 1.0}, cy[3] = {1.0, 0.0, 4.0}, cym[3] = {1.0, -0.0, 4.0};
    assert_ok(chute_stats_ellipse(cx, p1, &a, &b, &ang));
    assert_near(ang, 0.0, 0.0);
    assert_near(a, 2.0, 1e-14);
    assert_near(b, 1.0, 1e-14);
    assert_ok(chute_stats_ellipse(cy, p1, &a, &b, &ang));
    assert_near(ang, PI / 2, 1e-14);
    assert_near(a, 2.0, 1e-14);
    assert_near(b, 1.0, 1e-14);
    assert_ok(chute_stats_ellipse(cym, p1, NULL, NULL, &ang));
    assert_true(ang > 0.0);
    assert_near(ang, PI / 2, 1e-14);

    /* Circular covariance: angle 0, equal axes. Zero covariance: a point. */
    const double cc[3] = {2.0, 0.0, 2.0}, c0[3] = {0.0, 0.0, 0.0};
    assert_ok(chute_stats_ellipse(cc, p1, &a, &b, &ang));
    assert_near(ang, 0.0, 0.0);
    assert_near(a, sqrt(2.0), 1e-14);
    assert_near(b, sqrt(2.0), 1e-14);
    assert_ok(chute_stats_ellipse(c0, 0.5, &a, &b, &ang));
    assert_near(ang, 0.0, 0.0);
    assert_near(a, 0.0, 0.0);
    assert_near(b, 0.0, 0.0);

    /* Singular but positive semi-definite (perfectly correlated): minor axis 0, 45 deg. */
    const double cs[3] = {1.0, 1.0, 1.0};
    assert_ok(chute_stats_ellipse(cs, p1, &a, &b, &ang));
    assert_near(ang, PI / 4, 1e-14);
    assert_near(a, sqrt(2.0), 1e-14);
    assert_near(b, 0.0, 1e-14);
}

/* Axis-aligned set (+-sa, 0), (0, +-sb), (+-sa/2, +-sb/2) rotated by theta about the
 * origin and shifted to (100, -50). Before rotation it has mean 0 and a diagonal
 * covariance (computed below by hand), so after rotation the major axis is at theta. */
static void test_ellipse_rotated_set(void **state)
{
    (void)state;
    const double sa = 3.0, sb = 1.0;
    const double ux[8] = {sa, -sa, 0, 0, sa / 2, -sa / 2, sa / 2, -sa / 2};
    const double uy[8] = {0, 0, sb, -sb, sb / 2, sb / 2, -sb / 2, -sb / 2};
    /* Unrotated: sum x^2 = 2 sa^2 + 4 sa^2/4 = 3 sa^2, sum y^2 = 3 sb^2, sum xy = 0
     * (the four corner terms cancel); over n - 1 = 7. */
    const double lmaj = 3.0 * sa * sa / 7.0, lmin = 3.0 * sb * sb / 7.0;
    /* theta and the expected major-axis angle, reduced into (-pi/2, pi/2]. */
    const double th[5] = {0.0, 0.7, -1.2, 2.0, -2.5};
    const double want[5] = {0.0, 0.7, -1.2, 2.0 - PI, -2.5 + PI};
    for (int k = 0; k < 5; k++) {
        double x[8], y[8], m[2], c[3], a, b, ang;
        const double ct = cos(th[k]), st = sin(th[k]);
        for (int i = 0; i < 8; i++) {
            x[i] = 100.0 + ct * ux[i] - st * uy[i];
            y[i] = -50.0 + st * ux[i] + ct * uy[i];
        }
        assert_ok(chute_stats_mean_cov(8, x, y, m, c));
        assert_near(m[0], 100.0, 1e-12);
        assert_near(m[1], -50.0, 1e-12);
        /* p = 0.5: chi-square factor 2 ln 2. Rounding of coordinates ~100 is ~1e-14, giving
         * covariance errors ~1e-13 and angle errors ~1e-13 / (lmaj - lmin) ~ 1e-13:
         * tolerance 1e-10. */
        assert_ok(chute_stats_ellipse(c, 0.5, &a, &b, &ang));
        assert_near(ang, want[k], 1e-10);
        assert_near(a, sqrt(lmaj * 2.0 * log(2.0)), 1e-10);
        assert_near(b, sqrt(lmin * 2.0 * log(2.0)), 1e-10);
        assert_true(ang > -PI / 2 && ang <= PI / 2);
    }
}

static void test_ellipse_chi2_scaling(void **state)
{
    (void)state;
    const double c[3] = {4.0, 1.5, 1.0};
    const double l1 = 2.5 + sqrt(4.5), l2 = 2.5 - sqrt(4.5);
    double a, b, ang;
    /* p = 0.5: chi2_2(0.5) = 2 ln 2 exactly; only rounding: 1e-13. */
    assert_ok(chute_stats_ellipse(c, 0.5, &a, &b, &ang));
    assert_near(a, sqrt(2.0 * log(2.0)) * sqrt(l1), 1e-13);
    assert_near(b, sqrt(2.0 * log(2.0)) * sqrt(l2), 1e-13);
    assert_near(a / sqrt(l1), 1.1774100225154747, 1e-13);
    /* p = 0.95: chi2_2(0.95) = 5.991465 given to 7 digits (|error| <= 5e-7), so the
     * factor sqrt(chi2) is known to 5e-7 / (2 * 5.99) ~ 4e-8 relative: tolerance 1e-7
     * relative to the axis. */
    assert_ok(chute_stats_ellipse(c, 0.95, &a, &b, &ang));
    assert_near(a, sqrt(5.991465 * l1), 1e-7 * a);
    assert_near(b, sqrt(5.991465 * l2), 1e-7 * b);
    assert_near(ang, PI / 8.0, 1e-12); /* p does not change the orientation */
}

/* ------------------------------------------------------------------------------------ */
/* Large circular-normal sample                                                          */

#define NBIG 200000
#define SIGMA 3.0
#define MX 10.0
#define MY -5.0
/* CEP of a circular normal: sigma sqrt(2 ln 2) = 1.17741 sigma. */
#define CEP_FACTOR 1.1774100225154747

/*
 * Median distance from a point at distance nu from the centre of N(0, sigma^2 I) (a Rice
 * distribution). CDF F(r) = int_0^r rho/sigma^2 exp(-(rho^2 + nu^2)/2 sigma^2) I0(rho nu/sigma^2)
 * with I0(z) e^{-...} written as (1/pi) int_0^pi exp(-(rho^2 + nu^2 - 2 rho nu cos t)/2 sigma^2) dt
 * (no overflow). The t integral uses the trapezoid rule, spectrally accurate for this
 * smooth periodic integrand; the rho integral Simpson's rule with 2000 panels (h^4
 * error ~1e-12 here); the median by bisection to 1e-12. Checked below against the
 * closed form at nu = 0.
 */
static double rice_cdf(double r, double nu, double sigma)
{
    const int nr = 2000, nt = 64;
    const double h = r / nr, s2 = sigma * sigma;
    double sum = 0.0;
    for (int i = 0; i <= nr; i++) {
        const double rho = i * h;
        double it = 0.0;
        for (int j = 0; j <= nt; j++) {
            const double t = PI * j / nt;
            const double e = exp(-(rho * rho + nu * nu - 2.0 * rho * nu * cos(t)) / (2.0 * s2));
            it += (j == 0 || j == nt) ? 0.5 * e : e;
        }
        it /= nt; /* (1/pi) * (pi/nt) * sum */
        const double f = rho / s2 * it;
        sum += f * ((i == 0 || i == nr) ? 1.0 : (i % 2 ? 4.0 : 2.0));
    }
    return sum * h / 3.0;
}

static double rice_median(double nu, double sigma)
{
    double lo = 0.0, hi = nu + 10.0 * sigma;
    while (hi - lo > 1e-12) {
        const double mid = 0.5 * (lo + hi);
        if (rice_cdf(mid, nu, sigma) < 0.5) lo = mid;
        else hi = mid;
    }
    return 0.5 * (lo + hi);
}

static double *big_x, *big_y;

static int setup_big(void **state)
{
    (void)state;
    big_x = malloc(NBIG * sizeof *big_x);
    big_y = malloc(NBIG * sizeof *big_y);
    if (!big_x || !big_y) return -1;
    normal_sample(20240611u, NBIG, MX, MY, SIGMA, big_x, big_y);
    return 0;
}

static int teardown_big(void **state)
{
    (void)state;
    free(big_x);
    free(big_y);
    return 0;
}

static void test_cep_normal(void **state)
{
    (void)state;
    chute_stats_summary s = CHUTE_STATS_SUMMARY_INIT;
    /* Target offset from the centre by (4.5, -1.5): nu = sqrt(22.5) = 1.58 sigma. */
    const double t[2] = {MX + 4.5, MY - 1.5};
    assert_ok(chute_stats_summarize(NBIG, big_x, big_y, t, &s));

    /* Sample mean and std within 4 standard errors of the truth (sigma/sqrt(n) = 0.0067,
     * sigma/sqrt(2(n-1)) = 0.0047). */
    assert_near(s.mean[0], MX, 4.0 * s.se_mean[0]);
    assert_near(s.mean[1], MY, 4.0 * s.se_mean[1]);
    assert_near(s.std[0], SIGMA, 4.0 * s.se_std[0]);
    assert_near(s.std[1], SIGMA, 4.0 * s.se_std[1]);

    /* CEP about the mean: 1.17741 sigma within 3 reported standard errors. */
    const double cep_true = CEP_FACTOR * SIGMA;
    assert_near(s.cep_mean, cep_true, 3.0 * s.se_cep_mean);
    /* The order-statistic se must match the asymptotic se of a sample median,
     * 1 / (2 f(CEP) sqrt(n)) with the Rayleigh density f(CEP) = CEP / (2 sigma^2), i.e.
     * sigma / (1.17741 sqrt(n)) = 0.00570. The interval spans ~877 order statistics, so
     * its width has relative sampling noise ~1/sqrt(877) = 3.4 %: tolerance 15 %. */
    const double se_asym = SIGMA / (CEP_FACTOR * sqrt((double)NBIG));
    assert_near(s.se_cep_mean, se_asym, 0.15 * se_asym);

    /* Quadrature self-check: the Rice median at nu = 0 is the closed-form CEP. */
    assert_near(rice_median(0.0, SIGMA), cep_true, 1e-8);
    /* CEP about the offset target against the Rice median, within 3 reported se. */
    const double nu = hypot(4.5, 1.5);
    const double cep_t = rice_median(nu, SIGMA);
    assert_true(cep_t > cep_true); /* sanity: farther from an off-centre point */
    assert_near(s.cep_target, cep_t, 3.0 * s.se_cep_target);

    /* chute_stats_cep agrees with the summary (same data, same algorithm). */
    double cep, se;
    assert_ok(chute_stats_cep(NBIG, big_x, big_y, t[0], t[1], &cep, &se));
    assert_near(cep, s.cep_target, 0.0);
    assert_near(se, s.se_cep_target, 0.0);
    print_message("CEP about mean %.5f (true %.5f, se %.5f); about target %.5f (Rice %.5f, se %.5f)\n",
                  s.cep_mean, cep_true, s.se_cep_mean, s.cep_target, cep_t, s.se_cep_target);
}

static void test_fraction_circle_normal(void **state)
{
    (void)state;
    /* P(R <= r) = 1 - exp(-r^2 / 2 sigma^2) for a circle about the true centre; it must
     * lie in the 95 % Wilson interval (the seed is fixed, so the test is deterministic). */
    const double rs[3] = {1.0, 1.5, 2.0};
    for (int k = 0; k < 3; k++) {
        const double r = rs[k] * SIGMA;
        double f, lo, hi;
        assert_ok(chute_stats_fraction_in_circle(NBIG, big_x, big_y, MX, MY, r, &f, &lo, &hi));
        const double want = 1.0 - exp(-r * r / (2.0 * SIGMA * SIGMA));
        print_message("r = %.1f sigma: fraction %.5f in [%.5f, %.5f], expected %.5f\n", rs[k], f, lo, hi, want);
        assert_true(lo <= want && want <= hi);
        assert_true(lo < f && f < hi);
        /* Width ~ 2 * 1.96 sqrt(p (1 - p) / n): within 1 % of that. */
        const double wald = 2.0 * 1.959964 * sqrt(f * (1.0 - f) / NBIG);
        assert_near(hi - lo, wald, 0.01 * wald);
    }
}

static void test_wilson_hand(void **state)
{
    (void)state;
    /* 8 of 10 points inside the unit circle about the origin. Reference Wilson bounds
     * (z = 1.959964) evaluated independently: [0.490162469, 0.943317849]; 0/10 gives
     * [0, z^2 / (n + z^2)] = [0, 0.277532803], 10/10 [0.722467197, 1]. Tolerance 1e-9
     * (reference given to 9 digits). */
    const double x[10] = {0, 0.5, -0.5, 0.3, 0.7, -0.2, 0, 1.0, 2.0, -3.0};
    const double y[10] = {0, 0.5, 0.1, -0.6, 0, -0.9, -1.0, 0, 0, 1.0}; /* (0,-1), (1,0): on the circle */
    double f, lo, hi;
    assert_ok(chute_stats_fraction_in_circle(10, x, y, 0.0, 0.0, 1.0, &f, &lo, &hi));
    assert_near(f, 0.8, 1e-15);
    assert_near(lo, 0.490162469, 1e-9);
    assert_near(hi, 0.943317849, 1e-9);
    assert_ok(chute_stats_fraction_in_circle(10, x, y, 100.0, 0.0, 1.0, &f, &lo, &hi));
    assert_near(f, 0.0, 0.0);
    assert_near(lo, 0.0, 0.0);
    assert_near(hi, 0.277532803, 1e-9);
    assert_ok(chute_stats_fraction_in_circle(10, x, y, 0.0, 0.0, 10.0, &f, &lo, &hi));
    assert_near(f, 1.0, 0.0);
    assert_near(lo, 0.722467197, 1e-9);
    assert_near(hi, 1.0, 0.0);
    /* Outputs may be NULL. */
    assert_ok(chute_stats_fraction_in_circle(10, x, y, 0.0, 0.0, 1.0, NULL, NULL, &hi));
    assert_near(hi, 0.943317849, 1e-9);
}

/* ------------------------------------------------------------------------------------ */
/* Polygons                                                                              */

static int in_poly(double px, double py, size_t nv, const double *vx, const double *vy)
{
    double f;
    assert_ok(chute_stats_fraction_in_polygon(1, &px, &py, nv, vx, vy, &f, NULL, NULL));
    assert_true(f == 0.0 || f == 1.0);
    return f == 1.0;
}

/* Reverses a polygon's orientation. */
static void reverse(size_t nv, const double *vx, const double *vy, double *rx, double *ry)
{
    for (size_t i = 0; i < nv; i++) {
        rx[i] = vx[nv - 1 - i];
        ry[i] = vy[nv - 1 - i];
    }
}

/*
 * Vertices at +-1e308: the differences of two coordinates (2e308) overflow, and the crossing
 * became inf * 0 = NaN, so that no point counted (the probe's finding: fraction 0 for points
 * clearly inside). The U shape of test_polygon_concave stretched by K = 1e308 / 1.5 about
 * its middle (x, y in [-1e308, 1e308]) with its points stretched alike must count exactly as
 * the unit one does: the same 6 inside, the same 8 outside (the points on vertex rays too,
 * since a point and a vertex of equal y stay equal when both are computed alike).
 */
static void test_polygon_far_reaching_vertices(void **state)
{
    (void)state;
    const double K = 1e308 / 1.5;
    const double ux[8] = {0, 3, 3, 2, 2, 1, 1, 0}, uy[8] = {0, 0, 3, 3, 1, 1, 3, 3};
    const double ix[6] = {0.5, 2.5, 1.5, 0.5, 2.5, 0.5}, iy[6] = {2.0, 2.0, 0.5, 1.0, 1.0, 0.0001};
    const double ox[8] = {1.5, 1.5, 4.0, -1.0, 1.5, 1.5, -1.0, 0.5};
    const double oy[8] = {2.0, 1.5, 1.0, 1.0, 3.5, -0.5, 3.0, -1e-9};
    double vx[8], vy[8], px[14], py[14];
    for (int i = 0; i < 8; i++) vx[i] = (ux[i] - 1.5) * K, vy[i] = (uy[i] - 1.5) * K;
    for (int i = 0; i < 6; i++) px[i] = (ix[i] - 1.5) * K, py[i] = (iy[i] - 1.5) * K;
    for (int i = 0; i < 8; i++) px[6 + i] = (ox[i] - 1.5) * K, py[6 + i] = (oy[i] - 1.5) * K;
    assert_true(vx[1] > 9.99e307 && vx[0] < -9.99e307 && isinf(vx[1] - vx[0])); /* the overflow the probe hit */
    double f, lo, hi;
    assert_ok(chute_stats_fraction_in_polygon(6, px, py, 8, vx, vy, &f, &lo, &hi));
    assert_true(f == 1.0); /* every point clearly inside counts */
    assert_ok(chute_stats_fraction_in_polygon(14, px, py, 8, vx, vy, &f, NULL, NULL));
    assert_near(f, 6.0 / 14.0, 1e-15);
    size_t k = 0;
    assert_ok(chute_stats_count_in_polygon(14, px, py, 8, vx, vy, 0.0, 0.0, &k));
    assert_int_equal(k, 6);
    /* A shift of a quarter unit (K / 4) right, of the 6 inside points (the others would leave the
     * double range): on the unit U, x 0.5 -> 0.75, 1.5 -> 1.75, 2.5 -> 2.75, all still inside;
     * the count must be the unit U's for the same shift. */
    size_t k_unit = 0, k_far = 0;
    assert_ok(chute_stats_count_in_polygon(6, ix, iy, 8, ux, uy, 0.25, 0.0, &k_unit));
    assert_ok(chute_stats_count_in_polygon(6, px, py, 8, vx, vy, 0.25 * K, 0.0, &k_far));
    assert_int_equal(k_far, k_unit);
    assert_true(k_unit > 0);
    /* A shift past the double range has no place: refused, not counted as outside. */
    assert_status(chute_stats_count_in_polygon(14, px, py, 8, vx, vy, 1.7e308, 0.0, &k), CHUTE_E_INVALID_ARG);

    /* Area: 3 x 3 units minus the 1 x 2 notch = 7 K^2 = 3.1e616, beyond the double range:
     * refused instead of inf (or the NaN the differences gave). */
    double a = 0.0, c[2];
    assert_status(chute_stats_polygon_area(8, vx, vy, &a, NULL), CHUTE_E_INVALID_ARG);
    /* The same U 1e150 wide, 1e160 away (coordinates beyond 2^500: the scaled path): area
     * 7 L^2 and centroid O + (1.5, 19/14) L, the unit U's (area 7: the 3 x 1 base about y = 1/2
     * and two 1 x 2 arms about y = 2, (1.5 + 8) / 7 = 19/14). The vertices hold O + u L to an ulp of 1e160 (1.5e144),
     * 5e-6 of L: the tolerances. */
    const double L = 1e150 / 3.0, O = 1e160;
    double wx[8], wy[8];
    for (int i = 0; i < 8; i++) wx[i] = O + ux[i] * L, wy[i] = -O + uy[i] * L;
    assert_ok(chute_stats_polygon_area(8, wx, wy, &a, c));
    assert_near(a / (L * L), 7.0, 1e-4);
    assert_near((c[0] - O) / L, 1.5, 1e-4);
    assert_near((c[1] + O) / L, 19.0 / 14.0, 1e-4);
}

static void test_polygon_concave(void **state)
{
    (void)state;
    /* U shape, counter-clockwise: base 0 <= y <= 1 over 0..3, arms 0..1 and 2..3 up to
     * y = 3; the notch 1 < x < 2, 1 < y <= 3 is outside. */
    const double ux[8] = {0, 3, 3, 2, 2, 1, 1, 0}, uy[8] = {0, 0, 3, 3, 1, 1, 3, 3};
    /* Points chosen to exercise rays through vertices (y = 1 and y = 3 pass through
     * vertices and along horizontal edges) as well as ordinary crossings. */
    const double ix[6] = {0.5, 2.5, 1.5, 0.5, 2.5, 0.5}, iy[6] = {2.0, 2.0, 0.5, 1.0, 1.0, 0.0001};
    const double ox[8] = {1.5, 1.5, 4.0, -1.0, 1.5, 1.5, -1.0, 0.5};
    const double oy[8] = {2.0, 1.5, 1.0, 1.0, 3.5, -0.5, 3.0, -1e-9};
    double rx[8], ry[8];
    reverse(8, ux, uy, rx, ry);
    for (int pass = 0; pass < 2; pass++) {
        const double *vx = pass ? rx : ux, *vy = pass ? ry : uy;
        for (int i = 0; i < 6; i++) assert_true(in_poly(ix[i], iy[i], 8, vx, vy));
        for (int i = 0; i < 8; i++) assert_false(in_poly(ox[i], oy[i], 8, vx, vy));
        /* All 14 at once: fraction 6/14 exactly. */
        double px[14], py[14], f;
        for (int i = 0; i < 6; i++) { px[i] = ix[i]; py[i] = iy[i]; }
        for (int i = 0; i < 8; i++) { px[6 + i] = ox[i]; py[6 + i] = oy[i]; }
        assert_ok(chute_stats_fraction_in_polygon(14, px, py, 8, vx, vy, &f, NULL, NULL));
        assert_near(f, 6.0 / 14.0, 1e-15);
    }

    /* Five-pointed star (10 vertices, outer radius 2, inner 0.8), concave, both
     * orientations. Inside: the centre and a point in each of two tips; outside: between
     * two tips (radius 1.2 at an inner-vertex angle) and beyond a tip. */
    double sx[10], sy[10];
    for (int i = 0; i < 10; i++) {
        const double r = (i % 2) ? 0.8 : 2.0, a = PI / 2 + i * PI / 5;
        sx[i] = r * cos(a);
        sy[i] = r * sin(a);
    }
    const double six[3] = {0.0, 0.0, 1.6 * cos(PI / 2 + 2 * PI / 5)};
    const double siy[3] = {0.0, 1.7, 1.6 * sin(PI / 2 + 2 * PI / 5)};
    const double sox[3] = {1.2 * cos(PI / 2 + PI / 5), 0.0, 2.1 * cos(PI / 2 + 4 * PI / 5)};
    const double soy[3] = {1.2 * sin(PI / 2 + PI / 5), 2.1, 2.1 * sin(PI / 2 + 4 * PI / 5)};
    double srx[10], sry[10];
    reverse(10, sx, sy, srx, sry);
    for (int pass = 0; pass < 2; pass++) {
        const double *vx = pass ? srx : sx, *vy = pass ? sry : sy;
        for (int i = 0; i < 3; i++) assert_true(in_poly(six[i], siy[i], 10, vx, vy));
        for (int i = 0; i < 3; i++) assert_false(in_poly(sox[i], soy[i], 10, vx, vy));
    }

    /* A closing vertex repeated (first == last) changes nothing. */
    const double cx[9] = {0, 3, 3, 2, 2, 1, 1, 0, 0}, cy[9] = {0, 0, 3, 3, 1, 1, 3, 3, 0};
    for (int i = 0; i < 6; i++) assert_true(in_poly(ix[i], iy[i], 9, cx, cy));
    for (int i = 0; i < 8; i++) assert_false(in_poly(ox[i], oy[i], 9, cx, cy));

    /* Wilson interval of the polygon fraction equals the circle one for the same k, n. */
    double f, lo, hi;
    const double px[10] = {0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 9, 9};
    const double py[10] = {0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 9, 9};
    assert_ok(chute_stats_fraction_in_polygon(10, px, py, 8, ux, uy, &f, &lo, &hi));
    assert_near(f, 0.8, 1e-15);
    assert_near(lo, 0.490162469, 1e-9);
    assert_near(hi, 0.943317849, 1e-9);
}

/* ------------------------------------------------------------------------------------ */
/* Convergence history                                                                   */

static void test_convergence(void **state)
{
    (void)state;
    enum { N = 1000, M = 7 };
    double x[N], y[N];
    normal_sample(7u, N, 100.0, -200.0, 3.0, x, y);
    const size_t counts[M] = {2, 3, 10, 11, 500, 999, 1000};
    double mx[M], my[M], sx[M], sy[M];
    assert_ok(chute_stats_convergence(N, x, y, M, counts, mx, my, sx, sy));
    for (int k = 0; k < M; k++) {
        double m[2], c[3];
        assert_ok(chute_stats_mean_cov(counts[k], x, y, m, c));
        /* Welford (one pass) vs corrected two-pass: both accurate to ~n eps |x| on
         * coordinates ~200, i.e. <= 1e3 * 1.1e-16 * 200 = 2e-11 worst case: 1e-10 absolute
         * for the means, 1e-10 relative for the std. */
        assert_near(mx[k], m[0], 1e-10);
        assert_near(my[k], m[1], 1e-10);
        assert_near(sx[k], sqrt(c[0]), 1e-10 * sqrt(c[0]));
        assert_near(sy[k], sqrt(c[2]), 1e-10 * sqrt(c[2]));
    }
    /* counts = 2 by hand: mean of two points, std = |x1 - x0| / sqrt 2. */
    assert_near(mx[0], 0.5 * (x[0] + x[1]), 1e-12);
    assert_near(sx[0], fabs(x[1] - x[0]) / sqrt(2.0), 1e-12);
    /* Any output may be NULL; m = 0 is an empty request. */
    double sy2[M];
    assert_ok(chute_stats_convergence(N, x, y, M, counts, NULL, NULL, NULL, sy2));
    for (int k = 0; k < M; k++) assert_near(sy2[k], sy[k], 0.0);
    assert_ok(chute_stats_convergence(N, x, y, 0, NULL, NULL, NULL, NULL, NULL));
}

/* ------------------------------------------------------------------------------------ */
/* Invalid arguments                                                                     */

static void test_bad_input(void **state)
{
    (void)state;
    const double x[4] = {1, 2, 3, 4}, y[4] = {4, 1, 3, 2};
    const double xn[4] = {1, 2, NAN, 4}, yi[4] = {4, INFINITY, 3, 2};
    double m[2], c[3], v, s, a, b, ang, f, lo, hi;
    chute_stats_summary sum = CHUTE_STATS_SUMMARY_INIT;
    const int E = CHUTE_E_INVALID_ARG;

    /* mean_cov: NULL arrays, n < 2, non-finite coordinates */
    assert_status(chute_stats_mean_cov(4, NULL, y, m, c), E);
    assert_status(chute_stats_mean_cov(4, x, NULL, m, c), E);
    assert_status(chute_stats_mean_cov(1, x, y, m, c), E);
    assert_status(chute_stats_mean_cov(0, x, y, m, c), E);
    assert_status(chute_stats_mean_cov(4, xn, y, m, c), E);
    assert_status(chute_stats_mean_cov(4, x, yi, m, c), E);

    /* summarize */
    const double tbad[2] = {0.0, NAN};
    assert_status(chute_stats_summarize(4, x, y, NULL, NULL), E);
    assert_status(chute_stats_summarize(1, x, y, NULL, &sum), E);
    assert_status(chute_stats_summarize(4, NULL, y, NULL, &sum), E);
    assert_status(chute_stats_summarize(4, xn, y, NULL, &sum), E);
    assert_status(chute_stats_summarize(4, x, y, tbad, &sum), E);
    sum.struct_size = 0;   /* a caller that did not set it */
    assert_status(chute_stats_summarize(4, x, y, NULL, &sum), E);

    /* cep */
    assert_status(chute_stats_cep(0, x, y, 0, 0, &v, &s), E);
    assert_status(chute_stats_cep(4, NULL, y, 0, 0, &v, &s), E);
    assert_status(chute_stats_cep(4, x, y, 0, 0, NULL, &s), E);
    assert_status(chute_stats_cep(4, x, yi, 0, 0, &v, &s), E);
    assert_status(chute_stats_cep(4, x, y, INFINITY, 0, &v, &s), E);
    assert_status(chute_stats_cep(4, x, y, 0, NAN, &v, &s), E);

    /* ellipse: p outside (0, 1), non-PSD or non-finite covariance, NULL */
    const double cok[3] = {4, 1.5, 1};
    assert_status(chute_stats_ellipse(cok, 0.0, &a, &b, &ang), E);
    assert_status(chute_stats_ellipse(cok, 1.0, &a, &b, &ang), E);
    assert_status(chute_stats_ellipse(cok, -0.5, &a, &b, &ang), E);
    assert_status(chute_stats_ellipse(cok, 1.5, &a, &b, &ang), E);
    assert_status(chute_stats_ellipse(cok, NAN, &a, &b, &ang), E);
    assert_status(chute_stats_ellipse(NULL, 0.5, &a, &b, &ang), E);
    const double cneg[3] = {-1, 0, 1}, cbig[3] = {1, 2, 1}, cnd[3] = {-1, 0, -1}, coff[3] = {0, 1e-3, 0};
    const double cnan[3] = {1, NAN, 1}, cinf[3] = {INFINITY, 0, 1};
    assert_status(chute_stats_ellipse(cneg, 0.5, &a, &b, &ang), E);
    assert_status(chute_stats_ellipse(cbig, 0.5, &a, &b, &ang), E); /* eigenvalues 3, -1 */
    assert_status(chute_stats_ellipse(cnd, 0.5, &a, &b, &ang), E);
    assert_status(chute_stats_ellipse(coff, 0.5, &a, &b, &ang), E);
    assert_status(chute_stats_ellipse(cnan, 0.5, &a, &b, &ang), E);
    assert_status(chute_stats_ellipse(cinf, 0.5, &a, &b, &ang), E);
    /* a correlation just above 1 by more than rounding is rejected */
    const double cr[3] = {1, 1.0 + 1e-9, 1};
    assert_status(chute_stats_ellipse(cr, 0.5, &a, &b, &ang), E);

    /* convergence: counts < 2, > n, not increasing, NULL counts, n < 2 */
    double o[3];
    const size_t c_low[2] = {1, 3}, c_high[2] = {2, 5}, c_eq[2] = {3, 3}, c_dec[2] = {4, 3}, c_ok[2] = {2, 4};
    assert_status(chute_stats_convergence(4, x, y, 2, c_low, o, o, o, o), E);
    assert_status(chute_stats_convergence(4, x, y, 2, c_high, o, o, o, o), E);
    assert_status(chute_stats_convergence(4, x, y, 2, c_eq, o, o, o, o), E);
    assert_status(chute_stats_convergence(4, x, y, 2, c_dec, o, o, o, o), E);
    assert_status(chute_stats_convergence(4, x, y, 2, NULL, o, o, o, o), E);
    assert_status(chute_stats_convergence(1, x, y, 1, c_ok, o, o, o, o), E);
    assert_status(chute_stats_convergence(4, xn, y, 2, c_ok, o, o, o, o), E);
    assert_status(chute_stats_convergence(4, x, NULL, 2, c_ok, o, o, o, o), E);

    /* fraction in circle: radius <= 0 or non-finite, bad centre, n = 0, bad points */
    assert_status(chute_stats_fraction_in_circle(4, x, y, 0, 0, 0.0, &f, &lo, &hi), E);
    assert_status(chute_stats_fraction_in_circle(4, x, y, 0, 0, -1.0, &f, &lo, &hi), E);
    assert_status(chute_stats_fraction_in_circle(4, x, y, 0, 0, INFINITY, &f, &lo, &hi), E);
    assert_status(chute_stats_fraction_in_circle(4, x, y, 0, 0, NAN, &f, &lo, &hi), E);
    assert_status(chute_stats_fraction_in_circle(4, x, y, NAN, 0, 1.0, &f, &lo, &hi), E);
    assert_status(chute_stats_fraction_in_circle(0, x, y, 0, 0, 1.0, &f, &lo, &hi), E);
    assert_status(chute_stats_fraction_in_circle(4, xn, y, 0, 0, 1.0, &f, &lo, &hi), E);
    assert_status(chute_stats_fraction_in_circle(4, NULL, y, 0, 0, 1.0, &f, &lo, &hi), E);

    /* fraction in polygon: nv < 3, NULL or non-finite vertices, bad points */
    const double vx[3] = {0, 1, 0}, vy[3] = {0, 0, 1}, vbad[3] = {0, INFINITY, 0};
    assert_status(chute_stats_fraction_in_polygon(4, x, y, 2, vx, vy, &f, &lo, &hi), E);
    assert_status(chute_stats_fraction_in_polygon(4, x, y, 0, vx, vy, &f, &lo, &hi), E);
    assert_status(chute_stats_fraction_in_polygon(4, x, y, 3, NULL, vy, &f, &lo, &hi), E);
    assert_status(chute_stats_fraction_in_polygon(4, x, y, 3, vx, NULL, &f, &lo, &hi), E);
    assert_status(chute_stats_fraction_in_polygon(4, x, y, 3, vbad, vy, &f, &lo, &hi), E);
    assert_status(chute_stats_fraction_in_polygon(4, x, y, 3, vx, vbad, &f, &lo, &hi), E);
    assert_status(chute_stats_fraction_in_polygon(0, x, y, 3, vx, vy, &f, &lo, &hi), E);
    assert_status(chute_stats_fraction_in_polygon(4, xn, y, 3, vx, vy, &f, &lo, &hi), E);
    assert_status(chute_stats_fraction_in_polygon(4, x, NULL, 3, vx, vy, &f, &lo, &hi), E);

    /* Failures leave outputs untouched. */
    v = 123.0;
    assert_status(chute_stats_cep(4, x, yi, 0, 0, &v, NULL), E);
    assert_near(v, 123.0, 0.0);
    m[0] = m[1] = 7.0;
    assert_status(chute_stats_mean_cov(4, xn, y, m, NULL), E);
    assert_near(m[0], 7.0, 0.0);
    o[0] = 5.0;
    assert_status(chute_stats_convergence(4, x, y, 2, c_dec, o, NULL, NULL, NULL), E);
    assert_near(o[0], 5.0, 0.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mean_cov_hand),
        cmocka_unit_test(test_summarize_hand),
        cmocka_unit_test(test_summary_layout),
        cmocka_unit_test(test_cep_hand),
        cmocka_unit_test(test_ellipse_closed_form),
        cmocka_unit_test(test_ellipse_rotated_set),
        cmocka_unit_test(test_ellipse_chi2_scaling),
        cmocka_unit_test(test_cep_normal),
        cmocka_unit_test(test_fraction_circle_normal),
        cmocka_unit_test(test_wilson_hand),
        cmocka_unit_test(test_polygon_concave),
        cmocka_unit_test(test_polygon_far_reaching_vertices),
        cmocka_unit_test(test_convergence),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, setup_big, teardown_big);
}
