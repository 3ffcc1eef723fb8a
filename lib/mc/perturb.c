/*
 * Wind uncertainty beyond a scale on the mean (docs/model.md, "Wind uncertainty").
 *
 * Direction offset and speed factor: the horizontal mean wind (east, north) is turned by
 * the offset delta, clockwise seen from above, and multiplied by the factor f:
 *     east' = f (east cos delta + north sin delta),  north' = f (north cos delta - east sin delta)
 * so a wind from 270 deg (blowing east) with delta = +10 deg comes from 280 deg. The
 * vertical component is left as it is.
 *
 * Altitude-correlated perturbation: on nodes z_k = z_0 + k dz (k = 0..K, K = ceil((z_1 - z_0)/dz)),
 * each horizontal component is a stationary first-order autoregressive process in altitude,
 *     x_0 = sigma eps_0,   x_k = rho x_{k-1} + sigma sqrt(1 - rho^2) eps_k,   rho = exp(-dz / L),
 * eps_k independent standard normals. At every node Var x_k = sigma^2 and the correlation of
 * nodes m apart is rho^m = exp(-m dz / L): an exponential covariance of correlation length
 * L, the continuous Ornstein-Uhlenbeck process sampled every dz. Between nodes the
 * perturbation is linear (continuous, so the integrator meets no jump; the variance there
 * is lower: ((1-f)^2 + f^2 + 2 f (1-f) rho) sigma^2 at fraction f, (1 + rho)/2 sigma^2
 * half-way); beyond the first and last node it holds. L = 0 gives rho = 0: independent normal values every dz,
 * the paper's independent zones with a normal law, linear between zone centres.
 *
 * Draws: chute_wind_draw(seed, stream) draws the nodes with chute_i_normal(seed, stream,
 * PERT_COUNTER + 2 k + c) (c = 0 east, 1 north), whose uniforms are at counters from 2^41:
 * far above the gust zones' 2 j, 2 j + 1, so adding a perturbation never changes the zones a
 * seed draws.
 */
#include <stdlib.h>
#include <string.h>
#include "model.h"
#include "random.h"

#define PERT_COUNTER (UINT64_C(1) << 40)
#define PERT_MAX_NODES 10000000.0

void chute_i_wind_turn(const chute_wind *w, double v[3])
{
    double s = 0.0, c = 1.0;
    if (w->dir_offset_deg != 0.0) {
        double r = w->dir_offset_deg * (3.14159265358979323846 / 180.0);
        s = sin(r);
        c = cos(r);
    }
    double e = v[0], n = v[1], f = w->speed_factor;
    v[0] = f * (e * c + n * s);
    v[1] = f * (n * c - e * s);
}

void chute_i_wind_add_perturbation(const chute_wind *w, double z, double v[3])
{
    double s = (z - w->pert_z0) / w->pert_dz;
    const double last = (double)(w->pert_n - 1);
    if (!(s > 0.0)) s = 0.0; /* also NaN: hold the first node */
    if (s >= last) {
        v[0] += w->pert[2 * (w->pert_n - 1)];
        v[1] += w->pert[2 * (w->pert_n - 1) + 1];
        return;
    }
    size_t k = (size_t)s;
    double f = s - (double)k;
    v[0] += (1.0 - f) * w->pert[2 * k] + f * w->pert[2 * k + 2];
    v[1] += (1.0 - f) * w->pert[2 * k + 1] + f * w->pert[2 * k + 3];
}

void chute_i_wind_draw_perturbation(chute_wind *w, uint64_t seed, uint64_t stream)
{
    const double rho = w->pert_len > 0.0 ? exp(-w->pert_dz / w->pert_len) : 0.0;
    const double innov = w->pert_sd * sqrt(1.0 - rho * rho);
    for (size_t k = 0; k < w->pert_n; k++) {
        for (int c = 0; c < 2; c++) {
            double eps = chute_i_normal(seed, stream, PERT_COUNTER + 2 * (uint64_t)k + (uint64_t)c);
            w->pert[2 * k + c] = k == 0 ? w->pert_sd * eps : rho * w->pert[2 * (k - 1) + c] + innov * eps;
        }
    }
}

#define WIND_CHECK(w) do { if (!(w)) return CHUTE_E_INVALID_ARG; chute_i_clear(&(w)->err); } while (0)

int chute_wind_set_mean_direction_offset(chute_wind *w, double offset_deg)
{
    WIND_CHECK(w);
    if (!isfinite(offset_deg) || fabs(offset_deg) > 360.0)
        return chute_i_fail(&w->err, CHUTE_E_INVALID_ARG,
                            "wind mean direction_offset_deg must be finite and within [-360, 360], got %g", offset_deg);
    w->dir_offset_deg = offset_deg;
    return CHUTE_OK;
}

int chute_wind_get_mean_direction_offset(const chute_wind *w, double *offset_deg)
{
    if (!w || !offset_deg) return CHUTE_E_INVALID_ARG;
    *offset_deg = w->dir_offset_deg;
    return CHUTE_OK;
}

int chute_wind_set_mean_speed_factor(chute_wind *w, double factor)
{
    WIND_CHECK(w);
    if (!isfinite(factor) || factor < 0.0 || factor > 100.0)
        return chute_i_fail(&w->err, CHUTE_E_INVALID_ARG, "wind mean speed_factor must be in [0, 100], got %g", factor);
    w->speed_factor = factor;
    return CHUTE_OK;
}

int chute_wind_get_mean_speed_factor(const chute_wind *w, double *factor)
{
    if (!w || !factor) return CHUTE_E_INVALID_ARG;
    *factor = w->speed_factor;
    return CHUTE_OK;
}

int chute_wind_set_perturbation(chute_wind *w, double sd_m_s, double correlation_length_m, double spacing_m,
                                double z_bottom_m, double z_top_m)
{
    WIND_CHECK(w);
    if (!isfinite(sd_m_s) || sd_m_s < 0.0 || sd_m_s > 100.0)
        return chute_i_fail(&w->err, CHUTE_E_INVALID_ARG, "wind perturbation sd_m_s must be in [0, 100], got %g", sd_m_s);
    if (sd_m_s == 0.0) {
        free(w->pert);
        w->pert = NULL;
        w->pert_n = 0;
        w->pert_sd = w->pert_len = w->pert_dz = w->pert_z0 = w->pert_z1 = 0.0;
        return CHUTE_OK;
    }
    if (!isfinite(correlation_length_m) || correlation_length_m < 0.0)
        return chute_i_fail(&w->err, CHUTE_E_INVALID_ARG,
                            "wind perturbation correlation_length_m must be finite and >= 0 (0 = independent nodes), got %g",
                            correlation_length_m);
    if (!isfinite(spacing_m) || !(spacing_m >= 0.1))
        return chute_i_fail(&w->err, CHUTE_E_INVALID_ARG, "wind perturbation spacing_m must be finite and >= 0.1 m, got %g",
                            spacing_m);
    if (!isfinite(z_bottom_m) || !isfinite(z_top_m) || !(z_bottom_m < z_top_m))
        return chute_i_fail(&w->err, CHUTE_E_INVALID_ARG,
                            "wind perturbation z_bottom_m (%g) must be finite and below z_top_m (%g)", z_bottom_m, z_top_m);
    double k = ceil((z_top_m - z_bottom_m) / spacing_m);
    if (k + 1.0 > PERT_MAX_NODES)
        return chute_i_fail(&w->err, CHUTE_E_INVALID_ARG, "wind perturbation: %g nodes of %g m is too many", k + 1.0,
                            spacing_m);
    size_t n = (size_t)k + 1;
    double *v = calloc(2 * n, sizeof *v);
    if (!v) return chute_i_fail(&w->err, CHUTE_E_NOMEM, "out of memory for %zu perturbation nodes", n);
    free(w->pert);
    w->pert = v;
    w->pert_n = n;
    w->pert_sd = sd_m_s;
    w->pert_len = correlation_length_m;
    w->pert_dz = spacing_m;
    w->pert_z0 = z_bottom_m;
    w->pert_z1 = z_top_m;
    return CHUTE_OK;
}

int chute_wind_get_perturbation(const chute_wind *w, double *sd_m_s, double *correlation_length_m, double *spacing_m,
                                double *z_bottom_m, double *z_top_m)
{
    if (!w) return CHUTE_E_INVALID_ARG;
    if (sd_m_s) *sd_m_s = w->pert_sd;
    if (correlation_length_m) *correlation_length_m = w->pert_len;
    if (spacing_m) *spacing_m = w->pert_dz;
    if (z_bottom_m) *z_bottom_m = w->pert_z0;
    if (z_top_m) *z_top_m = w->pert_z1;
    return CHUTE_OK;
}
