/*
 * Continuous turbulence (docs/model.md, "Continuous turbulence"): a frozen random field of
 * altitude, three components, with the Dryden or von Karman spectra of MIL-F-8785C and the
 * altitude laws of its intensities and scales.
 *
 * Spectra (Omega rad/m, one-sided: the integral over 0..inf is sigma^2), MIL-F-8785C forms:
 *   Dryden longitudinal   Phi = sigma^2 (2L/pi) / (1 + (L Omega)^2)
 *   Dryden lateral        Phi = sigma^2 (L/pi) (1 + 3 (L Omega)^2) / (1 + (L Omega)^2)^2
 *   von Karman long.      Phi = sigma^2 (2L/pi) / (1 + (a L Omega)^2)^(5/6),             a = 1.339
 *   von Karman lateral    Phi = sigma^2 (L/pi) (1 + 8/3 (a L Omega)^2) / (1 + (a L Omega)^2)^(11/6)
 * Along a vertical path the up component is the longitudinal one (velocity along the
 * separation) and east, north are lateral.
 *
 * Generation. A component of intensity sigma(z) and scale L(z) is sigma(z) y(xi(z)) with
 * the stretched coordinate xi(z) = integral dz / L(z) (Simpson between nodes) and y a
 * stationary unit-variance process of unit scale in xi:
 *   - Dryden longitudinal: y is an Ornstein-Uhlenbeck process; from node to node (step d in
 *     xi) y' = e y + sqrt(1 - e^2) n, e = exp(-d): exact on any grid.
 *   - Dryden lateral: y = sqrt(3) s1 + (1 - sqrt(3)) s2 with ds1 = -s1 dxi + dW,
 *     ds2 = (s1 - s2) dxi: the filter (1 + sqrt(3) s) / (1 + s)^2 of white noise, whose
 *     spectrum is the lateral form and whose stationary output variance is 1. Its exact
 *     transition: s' = e^(A d) s + noise of covariance Q(d), e^(A d) = e^(-d) [[1, 0], [d, 1]],
 *     Q = [[I0, I1], [I1, I2]], I0 = (1 - e^(-2d))/2, I1 = (1 - e^(-2d)(1 + 2d))/4,
 *     I2 = (1 - e^(-2d)(1 + 2d + 2d^2))/4 (the last two as series for small d).
 *   - von Karman: the longitudinal form is a positive mixture of Lorentzians,
 *     (1 + t)^(-5/6) = (sin(5 pi/6)/pi) int_0^inf u^(-5/6) / (1 + u + t) du, so it is a sum of
 *     independent Ornstein-Uhlenbeck processes of scales l_i and variance fractions f_i; the
 *     lateral form is the same sum of Dryden lateral processes (both follow from their
 *     longitudinal forms by the isotropy relation Phi_lat = (Phi_long - Omega Phi_long')/2,
 *     which is linear). The 13 terms below were fitted once (non-negative least squares of
 *     the relative error of both forms on 0 <= L Omega <= 1000, sum f_i = 1 so the variance
 *     is exact): the mixture's spectrum is within 0.6 % of the longitudinal and 1.1 % of the
 *     lateral form there (tests/test_turbulence.c checks it).
 * Each node's value is therefore exactly a sample of the target process at that altitude
 * (for constant scales; with the altitude laws the local scale is the law's); between nodes
 * the field is linear (continuous for the integrators; its variance there is lower, as the
 * perturbation's in perturb.c) and it holds beyond the ends.
 *
 * Draws: node k, component c (0 east, 1 north, 2 up), term i take a pair of standard normals
 * (Box-Muller, both the cosine and the sine) from the uniforms at counters 2p, 2p + 1 of
 * (seed, stream), p = 2^44 + (3 k + c) 16 + i: far above the gust zones' (2 j, 2 j + 1) and
 * the perturbation's (2^41 + ...), so turning turbulence on never changes the zones or the
 * perturbation that a seed draws.
 */
#include <stdlib.h>
#include <string.h>
#include "model.h"
#include "random.h"

#define TURB_COUNTER (UINT64_C(1) << 44)
#define TURB_MAX_TERMS 16
#define TURB_MAX_NODES 10000000.0
#define FT 0.3048
#define KT (1852.0 / 3600.0)

typedef struct { double len, frac; } term;

static const term dryden_terms[1] = {{1.0, 1.0}};
/* von Karman: scales in units of L and variance fractions (sum 1). */
static const term karman_terms[13] = {
    {2.0084999999999997, 0.074805061599245118},   {1.1164050628060123, 0.72724619436212812},
    {0.3449226545456322, 0.071874893960545722},   {0.19172188091174158, 0.058335991902554112},
    {0.10656673064503845, 0.0045778048599936158}, {0.059234073994924342, 0.032527530453761118},
    {0.032924680158605661, 0.0026674939278996408}, {0.018300861150279329, 0.013339248541489575},
    {0.010172354514255272, 0.0021323696534055591}, {0.0056542036745691757, 0.0058634800525117553},
    {0.0031428337607295898, 0.00069109524631189576}, {0.0017469133791566717, 0.0032781041542919638},
    {0.00029999999999999997, 0.0026607312858618606}};

static const term *terms_of(int model, size_t *n);

const double *chute_i_turbulence_terms(int model, size_t *n) { return &terms_of(model, n)->len; }

static const term *terms_of(int model, size_t *n)
{
    if (model == CHUTE_TURBULENCE_VON_KARMAN) {
        *n = sizeof karman_terms / sizeof karman_terms[0];
        return karman_terms;
    }
    *n = 1;
    return dryden_terms;
}

/*
 * MIL-F-8785C Figure 7 (MIL-HDBK-1797 likewise): sigma (ft/s) of medium/high-altitude
 * turbulence against altitude (ft), one row per probability of exceedance.
 */
static const double poe_alt[12] = {500, 1750, 3750, 7500, 15000, 25000, 35000, 45000, 55000, 65000, 75000, 80000};
static const double poe_log10[7] = {-0.69897000433601886, -1, -2, -3, -4, -5, -6}; /* 2e-1 .. 1e-6 */
static const double poe_sigma[7][12] = {
    {3.2, 2.2, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {4.2, 3.6, 3.3, 1.6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0},
    {8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0},
    {11.8, 13.0, 16.0, 15.1, 11.6, 9.7, 8.1, 8.2, 7.9, 4.9, 3.2, 2.1},
    {15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1},
    {18.7, 21.5, 28.4, 30.2, 30.7, 31.0, 25.2, 23.1, 17.5, 10.7, 8.4, 7.2}};

/* Medium/high-altitude sigma (ft/s) at h ft: linear in altitude, linear in log10(poe) between rows. */
static double poe_sigma_at(double h_ft, double poe)
{
    double lp = log10(poe);
    size_t r = 0;
    while (r + 2 < 7 && lp < poe_log10[r + 1]) r++;
    double fr = (lp - poe_log10[r]) / (poe_log10[r + 1] - poe_log10[r]);
    if (fr < 0.0) fr = 0.0;
    if (fr > 1.0) fr = 1.0;
    size_t j = 0;
    double fa;
    if (h_ft <= poe_alt[0]) j = 0, fa = 0.0;
    else if (h_ft >= poe_alt[11]) j = 10, fa = 1.0;
    else {
        while (h_ft > poe_alt[j + 1]) j++;
        fa = (h_ft - poe_alt[j]) / (poe_alt[j + 1] - poe_alt[j]);
    }
    double a = (1.0 - fa) * poe_sigma[r][j] + fa * poe_sigma[r][j + 1];
    double b = (1.0 - fa) * poe_sigma[r + 1][j] + fa * poe_sigma[r + 1][j + 1];
    return (1.0 - fr) * a + fr * b;
}

/* The laws at altitude z: sigma (m/s) and L (m) of a horizontal ([0]) and the vertical ([1]) component. */
static void laws(const chute_wind *w, double z, double sig[2], double len[2])
{
    if (w->turb_constant) {
        sig[0] = w->turb_sigma[0], sig[1] = w->turb_sigma[1];
        len[0] = w->turb_len[0], len[1] = w->turb_len[1];
        return;
    }
    double h = (z - w->turb_z0) / FT;
    if (!(h > 10.0)) h = 10.0; /* the low-altitude laws hold from 10 ft; also NaN */
    const double w20 = w->turb_w20 / FT; /* ft/s */
    double lo_s[2], lo_l[2], hi_s[2], hi_l[2];
    double hl = h < 1000.0 ? h : 1000.0;
    double q = 0.177 + 0.000823 * hl;
    lo_s[1] = 0.1 * w20;
    lo_s[0] = lo_s[1] / pow(q, 0.4);
    lo_l[1] = hl;
    lo_l[0] = hl / pow(q, 1.2);
    if (h <= 1000.0) {
        sig[0] = lo_s[0] * FT, sig[1] = lo_s[1] * FT, len[0] = lo_l[0] * FT, len[1] = lo_l[1] * FT;
        return;
    }
    double hh = h > 2000.0 ? h : 2000.0;
    hi_s[0] = hi_s[1] = poe_sigma_at(hh, w->turb_poe);
    hi_l[0] = hi_l[1] = w->turb_model == CHUTE_TURBULENCE_VON_KARMAN ? 2500.0 : 1750.0;
    double f = h >= 2000.0 ? 1.0 : (h - 1000.0) / 1000.0;
    for (int g = 0; g < 2; g++) {
        sig[g] = ((1.0 - f) * lo_s[g] + f * hi_s[g]) * FT;
        len[g] = ((1.0 - f) * lo_l[g] + f * hi_l[g]) * FT;
    }
}

void chute_i_wind_turbulence_defaults(chute_wind *w)
{
    w->turb_model = CHUTE_TURBULENCE_NONE;
    w->turb_constant = 0;
    w->turb_w20 = 15.0 * KT;
    w->turb_poe = 1e-2;
    w->turb_sigma[0] = w->turb_sigma[1] = 1.0;
    w->turb_len[0] = w->turb_len[1] = 300.0;
    w->turb_factor = 1.0;
    w->turb_z0 = 0.0;
    w->turb_z1 = 1100.0;
    w->turb_dz = 1.0;
    w->turb_n = 0;
    w->turb = NULL;
}

void chute_i_wind_add_turbulence(const chute_wind *w, double z, double v[3])
{
    double s = (z - w->turb_z0) / w->turb_dz;
    const double last = (double)(w->turb_n - 1), f0 = w->turb_factor;
    const double *a;
    if (!(s > 0.0)) s = 0.0; /* also NaN: hold the first node */
    if (s >= last) {
        a = w->turb + 3 * (w->turb_n - 1);
        v[0] += f0 * a[0], v[1] += f0 * a[1], v[2] += f0 * a[2];
        return;
    }
    size_t k = (size_t)s;
    double f = s - (double)k;
    a = w->turb + 3 * k;
    v[0] += f0 * ((1.0 - f) * a[0] + f * a[3]);
    v[1] += f0 * ((1.0 - f) * a[1] + f * a[4]);
    v[2] += f0 * ((1.0 - f) * a[2] + f * a[5]);
}

/* Two independent standard normals from the uniforms at counters 2p, 2p + 1 of the stream
 * whose key is `key` (chute_i_uniform's numbers, the key computed once per draw). */
static void normal_pair(uint64_t key, uint64_t p, double n[2])
{
    /* 1 - u is in (0, 1]: the logarithm is finite */
    double u1 = 1.0 - (double)(chute_i_random_bits_keyed(key, 2 * p) >> 11) * 0x1.0p-53;
    double u2 = (double)(chute_i_random_bits_keyed(key, 2 * p + 1) >> 11) * 0x1.0p-53;
    double r = sqrt(-2.0 * log(u1)), a = 6.283185307179586 * u2;
    n[0] = r * cos(a);
    n[1] = r * sin(a);
}

/* e^(-x) sum_{k > m} x^k / k!, accurate for small x too. */
static double poisson_tail(double x, int m)
{
    if (x < 1.0) {
        double t = 1.0;
        for (int k = 1; k <= m + 1; k++) t *= x / k;
        double sum = 0.0;
        for (int k = m + 2; k < m + 40 && t > 1e-18 * sum; k++) {
            sum += t;
            t *= x / k;
        }
        return exp(-x) * sum;
    }
    double t = 1.0, head = 1.0;
    for (int k = 1; k <= m; k++) head += (t *= x / k);
    return 1.0 - exp(-x) * head;
}

/* Exact one-step transition of a unit process over d (in its own scale). */
typedef struct { double e, d, l11, l21, l22, s; } step;

static void step_of(double d, int lateral, step *st)
{
    st->e = exp(-d);
    st->d = d;
    if (!lateral) {
        st->s = sqrt(-expm1(-2.0 * d));
        return;
    }
    double x = 2.0 * d;
    double i0 = -expm1(-x) / 2.0, i1 = poisson_tail(x, 1) / 4.0, i2 = poisson_tail(x, 2) / 4.0;
    st->l11 = sqrt(i0);
    st->l21 = st->l11 > 0.0 ? i1 / st->l11 : 0.0;
    double r = i2 - st->l21 * st->l21;
    st->l22 = r > 0.0 ? sqrt(r) : 0.0;
}

/* Simpson's integral of 1/L over [za, zb] for group g. */
static double stretch(const chute_wind *w, int g, double za, double zb)
{
    double s[2], l0[2], lm[2], l1[2];
    laws(w, za, s, l0);
    laws(w, 0.5 * (za + zb), s, lm);
    laws(w, zb, s, l1);
    return (zb - za) / 6.0 * (1.0 / l0[g] + 4.0 / lm[g] + 1.0 / l1[g]);
}

void chute_i_wind_draw_turbulence(chute_wind *w, uint64_t seed, uint64_t stream)
{
    size_t nt;
    const term *tm = terms_of(w->turb_model, &nt);
    const double r3 = 1.7320508075688772;
    double st[3][TURB_MAX_TERMS][2];
    double sq[TURB_MAX_TERMS];
    /* The transitions of the last step of each group: the horizontal components share them,
     * and with constant scales every step has the same (computed once). */
    step cache[2][TURB_MAX_TERMS];
    double cached_dxi[2] = {-1.0, -1.0};
    const uint64_t key = chute_i_random_key(seed, stream);
    for (size_t i = 0; i < nt; i++) sq[i] = sqrt(tm[i].frac);
    for (size_t k = 0; k < w->turb_n; k++) {
        double z = w->turb_z0 + (double)k * w->turb_dz, sig[2], len[2];
        laws(w, z, sig, len);
        double dxi[2] = {0.0, 0.0};
        if (k > 0)
            for (int g = 0; g < 2; g++)
                dxi[g] = w->turb_constant ? w->turb_dz / len[g] : stretch(w, g, z - w->turb_dz, z);
        for (int g = 0; k > 0 && g < 2; g++) {
            if (dxi[g] == cached_dxi[g]) continue;
            for (size_t i = 0; i < nt; i++) step_of(dxi[g] / tm[i].len, g == 0, &cache[g][i]);
            cached_dxi[g] = dxi[g];
        }
        for (int c = 0; c < 3; c++) {
            const int lateral = c < 2, g = c < 2 ? 0 : 1;
            double sum = 0.0;
            for (size_t i = 0; i < nt; i++) {
                double n[2], *s = st[c][i];
                normal_pair(key, TURB_COUNTER + (3 * (uint64_t)k + (uint64_t)c) * TURB_MAX_TERMS + i, n);
                if (k == 0) {
                    /* the stationary law: Var s1 = 1/2, Cov = 1/4, Var s2 = 1/4 (lateral) */
                    if (lateral) {
                        s[0] = 0.70710678118654752 * n[0];
                        s[1] = 0.35355339059327376 * (n[0] + n[1]);
                    } else {
                        s[0] = n[0];
                    }
                } else {
                    const step *tr = &cache[g][i];
                    if (lateral) {
                        double s1 = tr->e * s[0] + tr->l11 * n[0];
                        double s2 = tr->e * (tr->d * s[0] + s[1]) + tr->l21 * n[0] + tr->l22 * n[1];
                        s[0] = s1, s[1] = s2;
                    } else {
                        s[0] = tr->e * s[0] + tr->s * n[0];
                    }
                }
                sum += sq[i] * (lateral ? r3 * s[0] + (1.0 - r3) * s[1] : s[0]);
            }
            w->turb[3 * k + c] = sig[g] * sum;
        }
    }
}

#define WIND_CHECK(w) do { if (!(w)) return CHUTE_E_INVALID_ARG; chute_i_clear(&(w)->err); } while (0)

int chute_wind_set_turbulence(chute_wind *w, int model, double z_ground_m, double z_top_m, double spacing_m)
{
    WIND_CHECK(w);
    if (model != CHUTE_TURBULENCE_NONE && model != CHUTE_TURBULENCE_DRYDEN && model != CHUTE_TURBULENCE_VON_KARMAN)
        return chute_i_fail(&w->err, CHUTE_E_INVALID_ARG,
                            "wind turbulence model must be 0 (none), 1 (dryden) or 2 (von_karman), got %d", model);
    if (model == CHUTE_TURBULENCE_NONE) {
        free(w->turb);
        w->turb = NULL;
        w->turb_n = 0;
        w->turb_model = CHUTE_TURBULENCE_NONE;
        return CHUTE_OK;
    }
    CH_TRY(chute_i_check_range(&w->err, "wind turbulence z_ground_m", z_ground_m, CH_ALTITUDE_MIN_M, CH_ALTITUDE_MAX_M, "m"));
    CH_TRY(chute_i_check_range(&w->err, "wind turbulence z_top_m", z_top_m, CH_ALTITUDE_MIN_M, CH_ALTITUDE_MAX_M, "m"));
    CH_TRY(chute_i_check_range(&w->err, "wind turbulence spacing_m", spacing_m, 0.01, 1000.0, "m"));
    if (!(z_ground_m < z_top_m))
        return chute_i_fail(&w->err, CHUTE_E_INVALID_ARG, "wind turbulence z_ground_m (%g) must be below z_top_m (%g)",
                            z_ground_m, z_top_m);
    double k = ceil((z_top_m - z_ground_m) / spacing_m);
    if (k + 1.0 > TURB_MAX_NODES)
        return chute_i_fail(&w->err, CHUTE_E_INVALID_ARG, "wind turbulence: %g nodes of %g m is too many", k + 1.0,
                            spacing_m);
    size_t n = (size_t)k + 1;
    double *v = calloc(3 * n, sizeof *v);
    if (!v) return chute_i_fail(&w->err, CHUTE_E_NOMEM, "out of memory for %zu turbulence nodes", n);
    free(w->turb);
    w->turb = v;
    w->turb_n = n;
    w->turb_model = model;
    w->turb_z0 = z_ground_m;
    w->turb_z1 = z_top_m;
    w->turb_dz = spacing_m;
    return CHUTE_OK;
}

int chute_wind_get_turbulence(const chute_wind *w, int *model, double *z_ground_m, double *z_top_m, double *spacing_m)
{
    if (!w) return CHUTE_E_INVALID_ARG;
    if (model) *model = w->turb_model;
    if (z_ground_m) *z_ground_m = w->turb_z0;
    if (z_top_m) *z_top_m = w->turb_z1;
    if (spacing_m) *spacing_m = w->turb_dz;
    return CHUTE_OK;
}

int chute_wind_set_turbulence_standard(chute_wind *w, double w20_m_s, double exceedance)
{
    WIND_CHECK(w);
    CH_TRY(chute_i_check_range(&w->err, "wind turbulence w20_m_s", w20_m_s, 0.0, 100.0, "m/s"));
    CH_TRY(chute_i_check_range(&w->err, "wind turbulence exceedance", exceedance, 1e-6, 0.2, ""));
    w->turb_w20 = w20_m_s;
    w->turb_poe = exceedance;
    w->turb_constant = 0;
    return CHUTE_OK;
}

int chute_wind_get_turbulence_standard(const chute_wind *w, double *w20_m_s, double *exceedance)
{
    if (!w) return CHUTE_E_INVALID_ARG;
    if (w20_m_s) *w20_m_s = w->turb_w20;
    if (exceedance) *exceedance = w->turb_poe;
    return CHUTE_OK;
}

int chute_wind_set_turbulence_scales(chute_wind *w, double sigma_h, double sigma_v, double length_h, double length_v)
{
    WIND_CHECK(w);
    CH_TRY(chute_i_check_range(&w->err, "wind turbulence sigma_horizontal_m_s", sigma_h, 0.0, 100.0, "m/s"));
    CH_TRY(chute_i_check_range(&w->err, "wind turbulence sigma_vertical_m_s", sigma_v, 0.0, 100.0, "m/s"));
    CH_TRY(chute_i_check_range(&w->err, "wind turbulence length_horizontal_m", length_h, 0.1, 1e5, "m"));
    CH_TRY(chute_i_check_range(&w->err, "wind turbulence length_vertical_m", length_v, 0.1, 1e5, "m"));
    w->turb_sigma[0] = sigma_h, w->turb_sigma[1] = sigma_v;
    w->turb_len[0] = length_h, w->turb_len[1] = length_v;
    w->turb_constant = 1;
    return CHUTE_OK;
}

int chute_wind_get_turbulence_scales(const chute_wind *w, int *constant, double *sigma_h, double *sigma_v,
                                     double *length_h, double *length_v)
{
    if (!w) return CHUTE_E_INVALID_ARG;
    if (constant) *constant = w->turb_constant;
    if (sigma_h) *sigma_h = w->turb_sigma[0];
    if (sigma_v) *sigma_v = w->turb_sigma[1];
    if (length_h) *length_h = w->turb_len[0];
    if (length_v) *length_v = w->turb_len[1];
    return CHUTE_OK;
}

int chute_wind_set_turbulence_factor(chute_wind *w, double factor)
{
    WIND_CHECK(w);
    CH_TRY(chute_i_check_range(&w->err, "wind turbulence factor", factor, 0.0, 100.0, ""));
    w->turb_factor = factor;
    return CHUTE_OK;
}

int chute_wind_get_turbulence_factor(const chute_wind *w, double *factor)
{
    if (!w || !factor) return CHUTE_E_INVALID_ARG;
    *factor = w->turb_factor;
    return CHUTE_OK;
}

int chute_wind_turbulence_intensity(const chute_wind *w, double z_m, double sigma_m_s[3], double length_m[3])
{
    if (!w || !isfinite(z_m) || (!sigma_m_s && !length_m)) return CHUTE_E_INVALID_ARG;
    if (w->turb_model == CHUTE_TURBULENCE_NONE) return CHUTE_E_STATE;
    double s[2], l[2];
    laws(w, z_m, s, l);
    if (sigma_m_s)
        sigma_m_s[0] = sigma_m_s[1] = w->turb_factor * s[0], sigma_m_s[2] = w->turb_factor * s[1];
    if (length_m) length_m[0] = length_m[1] = l[0], length_m[2] = l[1];
    return CHUTE_OK;
}
