/*
 * Continuous turbulence (lib/model/turbulence.c) against its definition: the spectra (Welch
 * estimates of many realisations against the exact expectation of the estimator, computed
 * from the target covariance), the variances and the correlation lengths, each within its
 * statistical error; the von Karman mixture against the closed-form spectra; the altitude
 * laws against hand-computed values; the same landings on any thread count; the gust zones
 * of a seed unchanged by turbulence; bad input.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "test_util.h"
#include "chute/experimental.h"
#include "model.h"

#define PI 3.14159265358979323846
#define FT 0.3048
#define KT (1852.0 / 3600.0)
#define A_VK 1.339

/* ---- closed forms ---- */

/* Spectra over Omega L (one-sided, per unit of sigma^2 2L/pi for the longitudinal form). */
static double vk_long(double x) { return pow(1.0 + A_VK * A_VK * x * x, -5.0 / 6.0); }
static double vk_lat(double x)
{
    double t = A_VK * A_VK * x * x;
    return 0.5 * (1.0 + 8.0 / 3.0 * t) * pow(1.0 + t, -11.0 / 6.0);
}

/* K_nu(x) = int_0^inf exp(-x cosh t) cosh(nu t) dt (trapezoid: exponentially accurate). */
static double bessel_k(double nu, double x)
{
    const double h = 0.005;
    double s = 0.5 * exp(-x);
    for (int k = 1;; k++) {
        double t = k * h, v = exp(-x * cosh(t)) * cosh(nu * t);
        s += v;
        if (x * cosh(t) > 60.0) break;
    }
    return s * h;
}

/* Correlation coefficient at lag r of scale L: model 1 Dryden, 2 von Karman; lateral or not. */
static double rho_exact(int model, int lateral, double r, double L)
{
    if (r == 0.0) return 1.0;
    if (model == CHUTE_TURBULENCE_DRYDEN) return lateral ? (1.0 - r / (2.0 * L)) * exp(-r / L) : exp(-r / L);
    double x = r / (A_VK * L), c = pow(2.0, 2.0 / 3.0) / tgamma(1.0 / 3.0);
    double f = c * pow(x, 1.0 / 3.0) * bessel_k(1.0 / 3.0, x);
    return lateral ? f - 0.5 * c * pow(x, 4.0 / 3.0) * bessel_k(2.0 / 3.0, x) : f;
}

/* The same for the library's mixture of terms (sums of exponentials, exact). */
static double rho_mixture(int model, int lateral, double r, double L)
{
    size_t n;
    const double *t = chute_i_turbulence_terms(model, &n);
    double s = 0.0;
    for (size_t i = 0; i < n; i++) s += t[2 * i + 1] * rho_exact(CHUTE_TURBULENCE_DRYDEN, lateral, r, t[2 * i] * L);
    return s;
}

/* The mixture's spectra reproduce the von Karman forms: the variance fractions sum to 1 and
 * the spectra are within 0.6 % (longitudinal) and 1.1 % (lateral) for 0 <= Omega L <= 1000,
 * the fit's stated accuracy (lib/model/turbulence.c). */
static void test_von_karman_mixture(void **state)
{
    (void)state;
    size_t n;
    const double *t = chute_i_turbulence_terms(CHUTE_TURBULENCE_VON_KARMAN, &n);
    double sum = 0.0, el = 0.0, et = 0.0;
    for (size_t i = 0; i < n; i++) sum += t[2 * i + 1];
    assert_near(sum, 1.0, 1e-12);
    for (int k = 0; k <= 600; k++) {
        double x = k == 0 ? 0.0 : pow(10.0, -3.0 + 6.0 * k / 600.0);
        double ml = 0.0, mt = 0.0;
        for (size_t i = 0; i < n; i++) {
            double l = t[2 * i], y = l * x;
            ml += t[2 * i + 1] * l / (1.0 + y * y);
            mt += t[2 * i + 1] * 0.5 * l * (1.0 + 3.0 * y * y) / ((1.0 + y * y) * (1.0 + y * y));
        }
        el = fmax(el, fabs(ml / vk_long(x) - 1.0));
        et = fmax(et, fabs(mt / vk_lat(x) - 1.0));
    }
    printf("von Karman mixture: %zu terms, max relative error %.4f (longitudinal), %.4f (lateral)\n", n, el, et);
    assert_true(el < 0.006);
    assert_true(et < 0.011);
    /* The closed-form covariance used below is the spectrum's: its integral scale is L (long.). */
    double integral = 0.0, h = 0.01;
    for (int k = 1; k < 4000; k++) integral += rho_exact(CHUTE_TURBULENCE_VON_KARMAN, 0, k * h, 1.0) * h;
    integral += 0.5 * h; /* rho(0) = 1, trapezoid */
    assert_near(integral, 1.0, 0.01); /* truncated at 40 L: the tail beyond is below 1e-7 */
}

/* ---- spectral test ---- */

#define NSEG 256          /* Welch segment (nodes) */
#define NODES 4097        /* 0 .. 4096 m, 1 m apart */
#define NREAL 64          /* independent realisations (streams) */
#define NBAND 8

typedef struct {
    double p[NSEG / 2 + 1]; /* per-frequency Welch estimate of one realisation */
} welch;

static void welch_of(const double *x, size_t n, const double *win, double u, welch *out)
{
    static double ct[NSEG / 2][NSEG], st[NSEG / 2][NSEG];
    static int ready;
    if (!ready) {
        for (int f = 1; f < NSEG / 2; f++)
            for (int j = 0; j < NSEG; j++) ct[f][j] = cos(2.0 * PI * f * j / NSEG), st[f][j] = sin(2.0 * PI * f * j / NSEG);
        ready = 1;
    }
    memset(out, 0, sizeof *out);
    int segs = 0;
    double xw[NSEG];
    for (size_t s0 = 0; s0 + NSEG <= n; s0 += NSEG / 2, segs++) {
        for (int j = 0; j < NSEG; j++) xw[j] = win[j] * x[s0 + j];
        for (int f = 1; f < NSEG / 2; f++) {
            double re = 0.0, im = 0.0;
            for (int j = 0; j < NSEG; j++) re += xw[j] * ct[f][j], im += xw[j] * st[f][j];
            out->p[f] += (re * re + im * im) / u;
        }
    }
    for (int f = 1; f < NSEG / 2; f++) out->p[f] /= segs;
}

/* E[Welch] at frequency bin f from the correlation rho(lag) (variance sigma2). */
static double welch_expected(const double *cw, const double *rho, double sigma2, int f, double u)
{
    double s = cw[0] * rho[0];
    for (int tau = 1; tau < NSEG; tau++) s += 2.0 * cw[tau] * rho[tau] * cos(2.0 * PI * f * tau / NSEG);
    return sigma2 * s / u;
}

static void check_spectra(int model)
{
    const double sig[3] = {1.5, 1.5, 1.0}, len[3] = {60.0, 60.0, 30.0}, dz = 1.0;
    chute_wind *w = NULL;
    assert_ok(chute_wind_create(&w, NULL, 0));
    assert_ok(chute_wind_set_turbulence(w, model, 0.0, (NODES - 1) * dz, dz));
    assert_ok(chute_wind_set_turbulence_scales(w, sig[0], sig[2], len[0], len[2]));
    double win[NSEG], cw[NSEG], u = 0.0;
    for (int j = 0; j < NSEG; j++) win[j] = 0.5 - 0.5 * cos(2.0 * PI * j / NSEG), u += win[j] * win[j];
    for (int tau = 0; tau < NSEG; tau++) {
        cw[tau] = 0.0;
        for (int j = 0; j + tau < NSEG; j++) cw[tau] += win[j] * win[j + tau];
    }
    /* Bands: log-spaced groups of bins 1 .. 127. */
    int edge[NBAND + 1];
    for (int b = 0; b <= NBAND; b++) edge[b] = (int)lround(pow(128.0, (double)b / NBAND));
    for (int b = 1; b <= NBAND; b++)
        if (edge[b] <= edge[b - 1]) edge[b] = edge[b - 1] + 1;
    static double x[3][NODES];
    static double band[3][NREAL][NBAND], var[3][NREAL], clen[3][NREAL];
    const int maxlag = 150; /* lags summed for the correlation length: 5 L_h, 5 L_v... */
    for (int r = 0; r < NREAL; r++) {
        assert_ok(chute_wind_draw(w, 7, 1000 + (uint64_t)r));
        for (int k = 0; k < NODES; k++) {
            double pos[3] = {0.0, 0.0, k * dz}, v[3];
            assert_ok(chute_wind_at(w, pos, 0.0, v));
            for (int c = 0; c < 3; c++) x[c][k] = v[c];
        }
        for (int c = 0; c < 3; c++) {
            welch wl;
            welch_of(x[c], NODES, win, u, &wl);
            for (int b = 0; b < NBAND; b++) {
                double s = 0.0;
                for (int f = edge[b]; f < edge[b + 1]; f++) s += wl.p[f];
                band[c][r][b] = s / (edge[b + 1] - edge[b]);
            }
            double s2 = 0.0;
            for (int k = 0; k < NODES; k++) s2 += x[c][k] * x[c][k];
            var[c][r] = s2 / NODES;
            /* correlation length: sum of the autocovariance over lags 0 .. maxlag (trapezoid), / sigma^2 */
            double cl = 0.0;
            for (int tau = 0; tau <= maxlag; tau++) {
                double a = 0.0;
                for (int k = 0; k + tau < NODES; k++) a += x[c][k] * x[c][k + tau];
                a /= (NODES - tau);
                cl += (tau == 0 || tau == maxlag ? 0.5 : 1.0) * a * dz;
            }
            clen[c][r] = cl / (sig[c] * sig[c]);
        }
    }
    double worst_sd = 0.0, worst_model = 0.0;
    for (int c = 0; c < 3; c++) {
        const int lateral = c < 2;
        static double rho_t[NSEG], rho_m[NSEG];
        for (int tau = 0; tau < NSEG; tau++) {
            rho_t[tau] = rho_exact(model, lateral, tau * dz, len[c]);
            rho_m[tau] = model == CHUTE_TURBULENCE_DRYDEN ? rho_t[tau] : rho_mixture(model, lateral, tau * dz, len[c]);
        }
        for (int b = 0; b < NBAND; b++) {
            double m = 0.0, q = 0.0, et = 0.0, em = 0.0;
            for (int r = 0; r < NREAL; r++) m += band[c][r][b];
            m /= NREAL;
            for (int r = 0; r < NREAL; r++) q += (band[c][r][b] - m) * (band[c][r][b] - m);
            double se = sqrt(q / (NREAL - 1) / NREAL);
            for (int f = edge[b]; f < edge[b + 1]; f++) {
                et += welch_expected(cw, rho_t, sig[c] * sig[c], f, u);
                em += welch_expected(cw, rho_m, sig[c] * sig[c], f, u);
            }
            et /= edge[b + 1] - edge[b];
            em /= edge[b + 1] - edge[b];
            /* The estimate of the generated process is unbiased for em: within 4 standard
             * errors (8 bands x 3 components x 2 models: a false alarm below 1 in 500). The
             * von Karman target differs from em by the mixture's error (<= 1.1 %, and the
             * unfitted tail above Omega L = 1000 aliased into the band: < 2 % together). */
            double z = (m - em) / se;
            worst_sd = fmax(worst_sd, fabs(z));
            worst_model = fmax(worst_model, fabs(em / et - 1.0));
            if (fabs(z) > 4.0)
                fail_msg("model %d component %d band %d (bins %d..%d): Welch %.5g, expected %.5g, se %.3g (%.1f sd)",
                         model, c, b, edge[b], edge[b + 1] - 1, m, em, se, z);
            assert_true(fabs(em / et - 1.0) < 0.02);
        }
        /* variance: E = sigma^2 at every node */
        double m = 0.0, q = 0.0;
        for (int r = 0; r < NREAL; r++) m += var[c][r];
        m /= NREAL;
        for (int r = 0; r < NREAL; r++) q += (var[c][r] - m) * (var[c][r] - m);
        double se = sqrt(q / (NREAL - 1) / NREAL);
        if (fabs(m - sig[c] * sig[c]) > 4.0 * se)
            fail_msg("model %d component %d: variance %.5g, expected %.5g, se %.3g", model, c, m, sig[c] * sig[c], se);
        /* correlation length: E = sum of rho over the same lags (the autocovariance estimate
         * with known zero mean is unbiased); the integral scale is L (long.) and L/2 (lateral) */
        double e = 0.0;
        for (int tau = 0; tau <= maxlag; tau++)
            e += (tau == 0 || tau == maxlag ? 0.5 : 1.0) * rho_mixture(model, lateral, tau * dz, len[c]) * dz;
        m = 0.0, q = 0.0;
        for (int r = 0; r < NREAL; r++) m += clen[c][r];
        m /= NREAL;
        for (int r = 0; r < NREAL; r++) q += (clen[c][r] - m) * (clen[c][r] - m);
        se = sqrt(q / (NREAL - 1) / NREAL);
        printf("model %d component %d: correlation length %.2f m +- %.2f (expected %.2f m; integral scale %.1f m)\n",
               model, c, m, se, e, lateral ? len[c] / 2.0 : len[c]);
        if (fabs(m - e) > 4.0 * se) fail_msg("model %d component %d: correlation length %.4g, expected %.4g", model, c, m, e);
    }
    printf("model %d: largest deviation of a band %.2f standard errors; generated vs closed-form target %.4f\n", model,
           worst_sd, worst_model);
    chute_wind_destroy(w);
}

static void test_dryden_spectra(void **state)
{
    (void)state;
    check_spectra(CHUTE_TURBULENCE_DRYDEN);
}

static void test_von_karman_spectra(void **state)
{
    (void)state;
    check_spectra(CHUTE_TURBULENCE_VON_KARMAN);
}

/* ---- the altitude laws ---- */

static void test_standard_laws(void **state)
{
    (void)state;
    chute_wind *w = NULL;
    assert_ok(chute_wind_create(&w, NULL, 0));
    double s[3], l[3];
    assert_status(chute_wind_turbulence_intensity(w, 10.0, s, l), CHUTE_E_STATE); /* off */
    assert_ok(chute_wind_set_turbulence(w, CHUTE_TURBULENCE_DRYDEN, 100.0, 1200.0, 1.0));
    const double w20 = 15.0 * KT; /* the default: light */
    /* 100 ft above the ground (z_ground = 100 m) */
    double h = 100.0, q = 0.177 + 0.000823 * h;
    assert_ok(chute_wind_turbulence_intensity(w, 100.0 + h * FT, s, l));
    assert_near(s[2], 0.1 * w20, 1e-12);
    assert_near(s[0], 0.1 * w20 / pow(q, 0.4), 1e-12);
    assert_near(s[1], s[0], 0.0);
    assert_near(l[2], h * FT, 1e-9);
    assert_near(l[0], h / pow(q, 1.2) * FT, 1e-9);
    /* below 10 ft: the 10 ft values */
    double s10[3], l10[3];
    assert_ok(chute_wind_turbulence_intensity(w, 100.0 + 10.0 * FT, s10, l10));
    assert_ok(chute_wind_turbulence_intensity(w, 50.0, s, l));
    assert_near(s[0], s10[0], 0.0);
    assert_near(l[2], 10.0 * FT, 1e-12);
    /* 1000 ft: isotropic, L = 1000 ft */
    assert_ok(chute_wind_turbulence_intensity(w, 100.0 + 1000.0 * FT, s, l));
    assert_near(s[0], s[2], 1e-12);
    assert_near(l[0], 1000.0 * FT, 1e-9);
    /* 3000 ft, exceedance 1e-2: 6.9 + (3000 - 1750)/2000 (7.4 - 6.9) ft/s; L = 1750 ft */
    assert_ok(chute_wind_turbulence_intensity(w, 100.0 + 3000.0 * FT, s, l));
    assert_near(s[2], (6.9 + 1250.0 / 2000.0 * 0.5) * FT, 1e-12);
    assert_near(l[2], 1750.0 * FT, 1e-9);
    /* 1500 ft: half-way between 1000 ft (0.1 W20, 1000 ft) and 2000 ft (6.9 + 250/2000 0.5 ft/s, 1750 ft) */
    assert_ok(chute_wind_turbulence_intensity(w, 100.0 + 1500.0 * FT, s, l));
    assert_near(s[0], 0.5 * (0.1 * w20 + (6.9 + 0.0625) * FT), 1e-12);
    assert_near(l[0], 0.5 * (1000.0 + 1750.0) * FT, 1e-9);
    /* severe (1e-5) at 5000 ft, von Karman: 23.0 + (5000 - 3750)/3750 (23.6 - 23.0); L = 2500 ft; factor 2 */
    assert_ok(chute_wind_set_turbulence(w, CHUTE_TURBULENCE_VON_KARMAN, 100.0, 1200.0, 1.0));
    assert_ok(chute_wind_set_turbulence_standard(w, 45.0 * KT, 1e-5));
    assert_ok(chute_wind_set_turbulence_factor(w, 2.0));
    assert_ok(chute_wind_turbulence_intensity(w, 100.0 + 5000.0 * FT, s, l));
    assert_near(s[2], 2.0 * (23.0 + 1250.0 / 3750.0 * 0.6) * FT, 1e-12);
    assert_near(l[2], 2500.0 * FT, 1e-9);
    /* between table rows: linear in log10 of the exceedance (3e-3: 0.477 of the way 1e-2 -> 1e-3) */
    assert_ok(chute_wind_set_turbulence_factor(w, 1.0));
    assert_ok(chute_wind_set_turbulence_standard(w, 45.0 * KT, 10.0 * 1e-3 / sqrt(10.0)));
    assert_ok(chute_wind_turbulence_intensity(w, 100.0 + 3750.0 * FT, s, l));
    assert_near(s[2], 0.5 * (7.4 + 10.6) * FT, 1e-9);
    chute_wind_destroy(w);
}

/* The field's variance at an altitude follows the law there (stretched coordinate). */
static void test_variance_with_altitude(void **state)
{
    (void)state;
    chute_wind *w = NULL;
    assert_ok(chute_wind_create(&w, NULL, 0));
    assert_ok(chute_wind_set_turbulence(w, CHUTE_TURBULENCE_DRYDEN, 0.0, 1100.0, 1.0));
    const double zs[4] = {3.0, 30.0, 200.0, 1000.0};
    enum { NR = 2000 };
    double m2[4][3] = {{0}}, m4[4][3] = {{0}};
    for (int r = 0; r < NR; r++) {
        assert_ok(chute_wind_draw(w, 11, (uint64_t)r));
        for (int i = 0; i < 4; i++) {
            double pos[3] = {0, 0, zs[i]}, v[3];
            assert_ok(chute_wind_at(w, pos, 0.0, v));
            for (int c = 0; c < 3; c++) m2[i][c] += v[c] * v[c], m4[i][c] += pow(v[c], 4);
        }
    }
    for (int i = 0; i < 4; i++) {
        double s[3];
        assert_ok(chute_wind_turbulence_intensity(w, zs[i], s, NULL));
        for (int c = 0; c < 3; c++) {
            double m = m2[i][c] / NR, se = sqrt((m4[i][c] / NR - m * m) / NR);
            if (fabs(m - s[c] * s[c]) > 4.0 * se)
                fail_msg("z %g component %d: variance %.4g, law %.4g, se %.3g", zs[i], c, m, s[c] * s[c], se);
        }
    }
    chute_wind_destroy(w);
}

/* ---- reproducibility, independence of the streams, both models ---- */

static void landings(chute_wind *w, int model, int threads, size_t n, double *x, double *y)
{
    chute_sim *s = NULL;
    chute_mc *mc = NULL;
    assert_ok(chute_case_p_create(1, NULL, &s, NULL, 0));
    assert_ok(chute_sim_set_model(s, model));
    char err[256] = "";
    if (chute_mc_create(s, w, &mc, err, sizeof err) != CHUTE_OK) fail_msg("%s", err);
    assert_ok(chute_mc_set_samples(mc, n));
    assert_ok(chute_mc_set_seed(mc, 2024));
    assert_ok(chute_mc_set_threads(mc, threads));
    assert_ok(chute_mc_bind_column(mc, CHUTE_MC_LAND_X, x, n, 1));
    assert_ok(chute_mc_bind_column(mc, CHUTE_MC_LAND_Y, y, n, 1));
    assert_ok(chute_mc_run(mc));
    chute_mc_destroy(mc);
    chute_sim_destroy(s);
}

static void test_same_landings_any_thread_count(void **state)
{
    (void)state;
    chute_wind *w = NULL;
    assert_ok(chute_case_p_wind_create(CHUTE_GUST_3D, 8.0, &w, NULL, 0));
    assert_ok(chute_wind_set_turbulence(w, CHUTE_TURBULENCE_VON_KARMAN, 0.0, 1100.0, 1.0));
    enum { N = 12 };
    double x1[N], y1[N], x3[N], y3[N], x0[N], y0[N];
    landings(w, CHUTE_MODEL_3DOF, 1, N, x1, y1);
    landings(w, CHUTE_MODEL_3DOF, 3, N, x3, y3);
    assert_memory_equal(x1, x3, sizeof x1);
    assert_memory_equal(y1, y3, sizeof y1);
    /* the turbulence moves the landings (it is there) and its factor 0 takes it away exactly */
    chute_wind *g = NULL;
    assert_ok(chute_case_p_wind_create(CHUTE_GUST_3D, 8.0, &g, NULL, 0));
    landings(g, CHUTE_MODEL_3DOF, 2, N, x0, y0);
    int moved = 0;
    for (int i = 0; i < N; i++) moved += x0[i] != x1[i];
    assert_int_equal(moved, N);
    assert_ok(chute_wind_set_turbulence_factor(w, 0.0));
    landings(w, CHUTE_MODEL_3DOF, 2, N, x3, y3);
    for (int i = 0; i < N; i++) {
        /* factor 0 adds exact zeros; the 3-DOF then takes its general (not cached) path,
         * whose arithmetic differs from the cached one by rounding only */
        assert_near(x3[i], x0[i], 1e-6);
        assert_near(y3[i], y0[i], 1e-6);
    }
    chute_wind_destroy(g);
    chute_wind_destroy(w);
}

static void test_zones_unchanged_by_turbulence(void **state)
{
    (void)state;
    chute_wind *a = NULL, *b = NULL;
    assert_ok(chute_case_p_wind_create(CHUTE_GUST_3D, 8.0, &a, NULL, 0));
    assert_ok(chute_case_p_wind_create(CHUTE_GUST_3D, 8.0, &b, NULL, 0));
    assert_ok(chute_wind_set_turbulence(b, CHUTE_TURBULENCE_DRYDEN, 0.0, 1100.0, 1.0));
    assert_ok(chute_wind_draw(a, 99, 5));
    assert_ok(chute_wind_draw(b, 99, 5));
    size_t n = 0;
    assert_ok(chute_wind_get_zone_count(a, &n));
    for (size_t j = 0; j < n; j++) {
        double va[3], vb[3];
        assert_ok(chute_wind_get_zone(a, j, va));
        assert_ok(chute_wind_get_zone(b, j, vb));
        assert_memory_equal(va, vb, sizeof va);
    }
    /* a clone draws the same field; another stream a different one */
    chute_wind *c = NULL;
    assert_ok(chute_wind_clone(b, &c, NULL, 0));
    assert_ok(chute_wind_draw(c, 99, 5));
    double p[3] = {0, 0, 400.5}, vb[3], vc[3];
    assert_ok(chute_wind_at(b, p, 0.0, vb));
    assert_ok(chute_wind_at(c, p, 0.0, vc));
    assert_memory_equal(vb, vc, sizeof vb);
    assert_ok(chute_wind_draw(c, 99, 6));
    assert_ok(chute_wind_at(c, p, 0.0, vc));
    assert_true(vb[2] != vc[2]);
    chute_wind_destroy(a);
    chute_wind_destroy(b);
    chute_wind_destroy(c);
}

/* The 6-DOF model descends through turbulence too (a short MC, threads 1 and 2 alike). */
static void test_six_dof(void **state)
{
    (void)state;
    chute_wind *w = NULL;
    assert_ok(chute_case_p_wind_create(CHUTE_GUST_NONE, 0.0, &w, NULL, 0));
    assert_ok(chute_wind_set_turbulence(w, CHUTE_TURBULENCE_DRYDEN, 0.0, 1100.0, 1.0));
    assert_ok(chute_wind_set_turbulence_standard(w, 30.0 * KT, 1e-3));
    double x1[2], y1[2], x2[2], y2[2];
    landings(w, CHUTE_MODEL_6DOF, 1, 2, x1, y1);
    landings(w, CHUTE_MODEL_6DOF, 2, 2, x2, y2);
    for (int i = 0; i < 2; i++) assert_true(isfinite(x1[i]) && isfinite(y1[i]));
    assert_memory_equal(x1, x2, sizeof x1);
    assert_memory_equal(y1, y2, sizeof y1);
    assert_true(x1[0] != x1[1]);
    chute_wind_destroy(w);
}

/* The uncertain input turbulence_factor: sample i lands where sample i of a run with that
 * factor fixed lands, to the bit (the factor is applied when the field is evaluated, so the
 * drawn field is the same); refused without turbulence. */
static void test_factor_input(void **state)
{
    (void)state;
    chute_wind *w = NULL;
    chute_sim *s = NULL;
    chute_mc *mc = NULL, *fixed = NULL;
    assert_ok(chute_case_p_wind_create(CHUTE_GUST_NONE, 0.0, &w, NULL, 0));
    assert_ok(chute_case_p_create(1, NULL, &s, NULL, 0));
    assert_ok(chute_sim_set_model(s, CHUTE_MODEL_3DOF));
    assert_ok(chute_mc_create(s, w, &mc, NULL, 0));
    assert_status(chute_mc_set_input(mc, CHUTE_INPUT_TURBULENCE_FACTOR, CHUTE_DIST_UNIFORM, 0.0, 2.0),
                  CHUTE_E_INVALID_ARG);
    assert_contains(chute_mc_last_error(mc), "no turbulence");
    chute_mc_destroy(mc);
    int k = -1;
    assert_ok(chute_mc_input_find("turbulence_factor", &k));
    assert_int_equal(k, CHUTE_INPUT_TURBULENCE_FACTOR);
    assert_ok(chute_wind_set_turbulence(w, CHUTE_TURBULENCE_DRYDEN, 0.0, 1100.0, 1.0));
    assert_ok(chute_mc_create(s, w, &mc, NULL, 0));
    assert_ok(chute_mc_set_seed(mc, 31));
    assert_ok(chute_mc_set_input(mc, CHUTE_INPUT_TURBULENCE_FACTOR, CHUTE_DIST_UNIFORM, 0.0, 2.0));
    for (size_t i = 0; i < 3; i++) {
        double v[32], row[16], row2[16];
        int32_t st = -1, st2 = -1;
        assert_ok(chute_mc_sample_inputs(mc, i, v, 32, NULL));
        assert_true(v[CHUTE_INPUT_TURBULENCE_FACTOR] >= 0.0 && v[CHUTE_INPUT_TURBULENCE_FACTOR] < 2.0);
        assert_ok(chute_mc_run_sample(mc, i, row, 16, &st, NULL, 0));
        assert_ok(chute_wind_set_turbulence_factor(w, v[CHUTE_INPUT_TURBULENCE_FACTOR]));
        assert_ok(chute_mc_create(s, w, &fixed, NULL, 0));
        assert_ok(chute_mc_set_seed(fixed, 31));
        assert_ok(chute_mc_run_sample(fixed, i, row2, 16, &st2, NULL, 0));
        assert_int_equal(st, CHUTE_SAMPLE_OK);
        assert_int_equal(st2, CHUTE_SAMPLE_OK);
        assert_memory_equal(&row[CHUTE_MC_LAND_X], &row2[CHUTE_MC_LAND_X], 2 * sizeof(double));
        chute_mc_destroy(fixed);
    }
    chute_mc_destroy(mc);
    chute_sim_destroy(s);
    chute_wind_destroy(w);
}

static void test_bad_input(void **state)
{
    (void)state;
    chute_wind *w = NULL;
    assert_ok(chute_wind_create(&w, NULL, 0));
    assert_status(chute_wind_set_turbulence(w, 3, 0, 100, 1), CHUTE_E_INVALID_ARG);
    assert_contains(chute_wind_last_error(w), "model");
    assert_contains(chute_wind_last_error(w), "3");
    assert_status(chute_wind_set_turbulence(w, 1, 100, 50, 1), CHUTE_E_INVALID_ARG);
    assert_contains(chute_wind_last_error(w), "z_ground_m");
    assert_status(chute_wind_set_turbulence(w, 1, 0, 100, NAN), CHUTE_E_INVALID_ARG);
    assert_contains(chute_wind_last_error(w), "spacing_m");
    assert_status(chute_wind_set_turbulence(w, 1, 0, 1e6, 0.01), CHUTE_E_INVALID_ARG);
    assert_contains(chute_wind_last_error(w), "too many");
    assert_status(chute_wind_set_turbulence_standard(w, -1, 1e-2), CHUTE_E_INVALID_ARG);
    assert_contains(chute_wind_last_error(w), "w20_m_s");
    assert_status(chute_wind_set_turbulence_standard(w, 5, 0.5), CHUTE_E_INVALID_ARG);
    assert_contains(chute_wind_last_error(w), "exceedance");
    assert_status(chute_wind_set_turbulence_scales(w, 1, 1, 0.0, 10), CHUTE_E_INVALID_ARG);
    assert_contains(chute_wind_last_error(w), "length_horizontal_m");
    assert_status(chute_wind_set_turbulence_factor(w, INFINITY), CHUTE_E_INVALID_ARG);
    assert_contains(chute_wind_last_error(w), "factor");
    int model = -1;
    assert_ok(chute_wind_get_turbulence(w, &model, NULL, NULL, NULL));
    assert_int_equal(model, CHUTE_TURBULENCE_NONE); /* nothing was changed */
    /* a Monte Carlo run released above the field's top is refused, saying what to set */
    chute_sim *s = NULL;
    chute_mc *mc = NULL;
    char err[512] = "";
    assert_ok(chute_case_p_create(1, NULL, &s, NULL, 0));
    assert_ok(chute_wind_set_turbulence(w, CHUTE_TURBULENCE_DRYDEN, 0.0, 900.0, 1.0));
    assert_status(chute_mc_create(s, w, &mc, err, sizeof err), CHUTE_E_INVALID_ARG);
    assert_null(mc);
    assert_contains(err, "above the top of the turbulence field");
    assert_contains(err, "900");
    assert_ok(chute_wind_set_turbulence(w, CHUTE_TURBULENCE_NONE, 0.0, 900.0, 1.0));
    chute_sim_destroy(s);
    chute_wind_destroy(w);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_von_karman_mixture),
        cmocka_unit_test(test_dryden_spectra),
        cmocka_unit_test(test_von_karman_spectra),
        cmocka_unit_test(test_standard_laws),
        cmocka_unit_test(test_variance_with_altitude),
        cmocka_unit_test(test_same_landings_any_thread_count),
        cmocka_unit_test(test_zones_unchanged_by_turbulence),
        cmocka_unit_test(test_six_dof),
        cmocka_unit_test(test_factor_input),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
