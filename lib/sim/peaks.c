/*
 * The peaks of a run (chute_peak): riser tension, the payload's g-load, the dynamic pressure
 * at the payload and the canopy's angle of attack.
 *
 * Step ends sample them (chute_i_peaks_sample); a sampled peak's estimated error is the
 * distance from the sample to the vertex of the parabola through it and its two neighbours
 * (the sampling error; the value itself stays the sample, so the landings and the angle of
 * attack that step ends have always reported are unchanged).
 *
 * An opening under step auto is integrated again beside the run (peaks_opening.c), its
 * peaks located there; step ends up to the end of that window are not sampled (pk->until).
 *
 * Calls: nothing of the stepping. Called by sim_step.c, stages.c, sim_state.c, sim_dispatch.c,
 * peaks_opening.c and the 3-DOF model (pointmass_peaks.c).
 */
#include <stdio.h>
#include <string.h>
#include "sim_internal.h"
#include "vec3.h"

static const char *const peak_names[CH_NPEAKS] = {"riser_tension_N", "g_load", "dynamic_pressure_Pa", "alpha_deg"};

int chute_peak_count(void) { return CH_NPEAKS; }

const char *chute_peak_name(int peak) { return peak >= 0 && peak < CH_NPEAKS ? peak_names[peak] : NULL; }

void chute_i_peaks_break(chute_i_peaks *pk)
{
    pk->nlast = 0;
    for (int k = 0; k < CH_NPEAKS; k++) pk->pending[k] = 0;
}

void chute_i_peaks_reset(chute_i_peaks *pk)
{
    memset(pk, 0, sizeof *pk);
    pk->until = -HUGE_VAL;
}

/* The vertex of the parabola through (t0, v0), (t1, v1), (t2, v2), t0 < t1 < t2, v1 the
 * largest; *tv its time. */
double chute_i_peaks_vertex(double t0, double v0, double t1, double v1, double t2, double v2, double *tv)
{
    double a = t0 - t1, b = t2 - t1, da = v0 - v1, db = v2 - v1;
    double den = a * b * (b - a); /* curvature: c2 = (db a - da b) / den */
    double c2 = (db * a - da * b) / den, c1 = (da * b * b - db * a * a) / den;
    *tv = t1;
    if (!(c2 < 0.0) || !isfinite(c1)) return v1;
    double x = -c1 / (2.0 * c2);
    if (x < a) x = a;
    if (x > b) x = b;
    *tv = t1 + x;
    return v1 + x * (c1 + x * c2);
}

void chute_i_peaks_sample(chute_i_peaks *pk, double t, const double v[CH_NPEAKS])
{
    if (!(t > pk->until)) return;
    int ordered = pk->nlast > 0 && t > pk->t_last;
    for (int k = 0; k < CH_NPEAKS; k++) {
        if (pk->pending[k]) {
            /* The sample after a new peak: the sampling error from the parabola */
            pk->pending[k] = 0;
            if (ordered && pk->t_before < pk->t[k] && pk->t[k] == pk->t_last) {
                double tv;
                pk->err[k] = fabs(chute_i_peaks_vertex(pk->t_before, pk->before[k], pk->t[k], pk->v[k], t, v[k], &tv) - pk->v[k]);
            }
        }
        if (v[k] > pk->v[k]) {
            pk->v[k] = v[k];
            pk->t[k] = t;
            pk->err[k] = 0.0; /* a peak at the start (or the end) of the samples is a sample */
            pk->pending[k] = ordered;
            pk->before[k] = pk->last[k];
        }
    }
    if (ordered || pk->nlast == 0) pk->t_before = pk->nlast ? pk->t_last : t;
    memcpy(pk->last, v, sizeof pk->last);
    pk->t_last = t;
    pk->nlast = 1;
}

void chute_i_sim_peak_values(const chute_sim *s, double v[CH_NPEAKS])
{
    const double *a = s->k1 + 3, *u = s->y + 3, *w = s->wind_payload;
    double f[3] = {a[0], a[1], a[2] + s->g}, r[3] = {u[0] - w[0], u[1] - w[1], u[2] - w[2]};
    v[CHUTE_PEAK_RISER_TENSION] = s->tension[s->nlines - 1];
    v[CHUTE_PEAK_G_LOAD] = v3_norm(f) / s->g;
    v[CHUTE_PEAK_DYNAMIC_PRESSURE] = 0.5 * s->rho_payload * v3_dot(r, r);
    v[CHUTE_PEAK_ALPHA] = s->alpha_deg;
}

int chute_sim_get_peak(const chute_sim *s, int peak, double *value, double *t, double *est_error)
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (peak < 0 || peak >= CH_NPEAKS) {
        chute_i_fail((chute_i_error *)&s->err, CHUTE_E_INVALID_ARG, "peak %d is not a chute_peak (0 .. %d)", peak,
                     CH_NPEAKS - 1);
        return CHUTE_E_INVALID_ARG;
    }
    if (value) *value = s->pk.v[peak];
    if (t) *t = s->pk.t[peak];
    if (est_error) *est_error = s->pk.err[peak];
    return CHUTE_OK;
}
