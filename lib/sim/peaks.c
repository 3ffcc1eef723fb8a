/*
 * The peaks of a run (chute_peak): riser tension, the payload's g-load, the dynamic pressure
 * at the payload and the canopy's angle of attack.
 *
 * Step ends sample them (chute_i_peaks_sample); a sampled peak's estimated error is the
 * distance from the sample to the vertex of the parabola through it and its two neighbours
 * (the sampling error; the value itself stays the sample, so the landings and the angle of
 * attack that step ends have always reported are unchanged).
 *
 * An opening under step auto (chute_i_peaks_opening): the run's step is chosen for the
 * landing and for stability, and during an opening a 0.01 s step near the line mode's
 * stability limit damps the pulse of the riser tension (a slow fill reads up to 7 % low).
 * So the opening is integrated a second time, beside the run, in a copy of the simulation
 * from the start of the step in which the stage fired: RK4 with step doubling, each step
 * accepted when the two-half-steps solution's quantities agree with the one-step solution's
 * to CH_OPENING_RTOL (Richardson: the difference / 15 is the half-steps' local error), the
 * step also cut into stable sub-steps at the line load (stable_step.c). Its accepted step
 * ends are sampled, each peak is located at the vertex of the parabola through the largest
 * sample and its neighbours, and its estimated error is the sum of the local errors up to it
 * plus the vertex's distance from the sample. The copy runs until no fill is in progress and
 * CH_OPENING_SETTLE_S has passed since the last stage fired and since the peaks of riser
 * tension, g-load and angle of attack (at most CH_OPENING_MAX_S); the run's own step ends up
 * to then are not sampled. Nothing of the
 * copy goes back into the run: its trajectory, landing and recorded rows are the same to the
 * bit with or without it.
 */
#include <stdio.h>
#include <string.h>
#include "sim_internal.h"
#include "vec3.h"

/* The step-doubling tolerance, relative to each quantity's peak so far: at 2e-5 the riser's
 * peak of a 2.5 s fill was 0.14 % low, at 2e-6 0.02 % (bench/opening_peaks). */
#define CH_OPENING_RTOL 2e-6
#define CH_OPENING_SETTLE_S 1.0
/* The longest window: a canopy that keeps swinging wider (a new peak of alpha every second)
 * is not integrated twice to the ground. */
#define CH_OPENING_MAX_S 30.0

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
static double vertex(double t0, double v0, double t1, double v1, double t2, double v2, double *tv)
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
                pk->err[k] = fabs(vertex(pk->t_before, pk->before[k], pk->t[k], pk->v[k], t, v[k], &tv) - pk->v[k]);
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

/* ---------------------------------------------------------------- the opening */

typedef struct opening {
    double t[3], v[3][CH_NPEAKS]; /* the last three accepted samples */
    int n;
    double best[CH_NPEAKS], t_best[CH_NPEAKS], err_best[CH_NPEAKS], errsum[CH_NPEAKS];
    double nb_t[2][CH_NPEAKS], nb_v[2][CH_NPEAKS]; /* the best sample's neighbours (before, after) */
    int need_after[CH_NPEAKS];
} opening;

static void opening_sample(opening *o, double t, const double v[CH_NPEAKS], const double lerr[CH_NPEAKS])
{
    for (int k = 0; k < CH_NPEAKS; k++) {
        o->errsum[k] += lerr[k];
        if (o->need_after[k]) {
            o->nb_t[1][k] = t;
            o->nb_v[1][k] = v[k];
            o->need_after[k] = 0;
        }
        if (o->n == 0 || v[k] > o->best[k]) {
            o->best[k] = v[k];
            o->t_best[k] = t;
            o->err_best[k] = o->errsum[k];
            o->nb_t[0][k] = o->n ? o->t[(o->n - 1) % 3] : NAN;
            o->nb_v[0][k] = o->n ? o->v[(o->n - 1) % 3][k] : NAN;
            o->nb_t[1][k] = NAN;
            o->need_after[k] = 1;
        }
    }
    o->t[o->n % 3] = t;
    memcpy(o->v[o->n % 3], v, sizeof o->v[0]);
    o->n++;
}

/* The located peak k: the vertex through the best sample and its neighbours. */
static void opening_peak(const opening *o, int k, double *v, double *t, double *err)
{
    *v = o->best[k];
    *t = o->t_best[k];
    *err = o->err_best[k];
    if (isfinite(o->nb_t[0][k]) && isfinite(o->nb_t[1][k])) {
        double vv = vertex(o->nb_t[0][k], o->nb_v[0][k], o->t_best[k], o->best[k], o->nb_t[1][k], o->nb_v[1][k], t);
        *err += fabs(vv - *v);
        *v = vv;
    }
}

/* The scales of the step-doubling test: relative to the peak so far, floored where a
 * quantity's own scale is (the weight, 1 g, the release's dynamic pressure, 10 degrees). */
static double step_error(const chute_sim *c, const opening *o, const double *vb, const double *vs, double *lerr)
{
    const double floor_v[CH_NPEAKS] = {c->payload->mass * c->g, 1.0, 100.0, 10.0};
    double e = 0.0;
    for (int k = 0; k < CH_NPEAKS; k++) {
        double scale = o->n && o->best[k] > floor_v[k] ? o->best[k] : floor_v[k];
        lerr[k] = fabs(vs[k] - vb[k]) / 15.0;
        double ek = lerr[k] / (CH_OPENING_RTOL * scale);
        if (!(ek <= e)) e = ek; /* NaN wins: the step is refused */
    }
    return e;
}

static int opening_done(const chute_sim *c, const opening *o, double t_end_max)
{
    if (c->t >= t_end_max || c->y[2] <= c->ground) return 1;
    if (chute_i_fill_next_kink(c, c->t) != HUGE_VAL) return 0;
    const chute_i_stage_state *st = &c->st;
    double last = st->next > 0 ? st->t_fired[st->next - 1] : c->t;
    if (c->t < last + CH_OPENING_SETTLE_S) return 0;
    if (c->t < o->t_best[CHUTE_PEAK_RISER_TENSION] + CH_OPENING_SETTLE_S) return 0;
    if (c->t < o->t_best[CHUTE_PEAK_G_LOAD] + CH_OPENING_SETTLE_S) return 0;
    if (c->t < o->t_best[CHUTE_PEAK_ALPHA] + CH_OPENING_SETTLE_S) return 0;
    return 1;
}

/* The opening could not be integrated again (no memory, a step that would not converge, an
 * interrupt): the step ends' peaks stand, and their error is not known (the run's step damps
 * an opening's pulse): NaN. */
static void unlocated(chute_sim *s)
{
    const int k[3] = {CHUTE_PEAK_RISER_TENSION, CHUTE_PEAK_G_LOAD, CHUTE_PEAK_ALPHA};
    for (int i = 0; i < 3; i++) {
        s->pk.err[k[i]] = NAN;
        s->pk.pending[k[i]] = 0;
    }
}

void chute_i_peaks_opening(chute_sim *s, double dt)
{
    chute_sim *c;
    if (chute_sim_clone(s, &c, NULL, 0) != CHUTE_OK) { /* no memory: the sampled peaks stand, of unknown error */
        unlocated(s);
        return;
    }
    chute_i_sim_restore_from(c, &s->snap, 1);
    c->pk.until = HUGE_VAL; /* the copy's own step ends are not sampled: the accepted ones are, here */
    c->max_steps = UINT64_MAX;
    opening o;
    memset(&o, 0, sizeof o);
    const double t_end_max = c->t + CH_OPENING_MAX_S;
    double v0[CH_NPEAKS], zero[CH_NPEAKS] = {0};
    int ok = chute_i_sim_ensure_k1(c) == CHUTE_OK;
    if (ok) {
        chute_i_sim_peak_values(c, v0);
        opening_sample(&o, c->t, v0, zero);
    }
    double h = dt / 8.0;
    uint64_t steps = 0;
    while (ok && !opening_done(c, &o, t_end_max)) {
        if (h > dt) h = dt;
        /* an interrupt (chute_sim_interrupt, a Monte Carlo cancel) stops the copy too */
        if (!(h > 1e-9 * dt) || ++steps > 10000000 || atomic_load_explicit(&s->interrupt, memory_order_relaxed)) {
            ok = 0;
            break;
        }
        chute_i_sim_save_to(c, &c->start);
        double vb[CH_NPEAKS], vs[CH_NPEAKS], lerr[CH_NPEAKS];
        int rc = chute_i_sim_advance_staged(c, h);
        if (rc == CHUTE_OK) {
            chute_i_sim_peak_values(c, vb);
            chute_i_sim_restore_from(c, &c->start, 1);
            rc = chute_i_sim_advance_staged(c, 0.5 * h);
            if (rc == CHUTE_OK) rc = chute_i_sim_advance_staged(c, 0.5 * h);
        }
        if (rc != CHUTE_OK) {
            chute_i_sim_restore_from(c, &c->start, 1);
            h *= 0.25;
            continue;
        }
        chute_i_sim_peak_values(c, vs);
        double e = step_error(c, &o, vb, vs, lerr);
        double f = e > 0.0 ? 0.9 * pow(e, -0.2) : 2.0;
        if (!(e <= 1.0)) {
            chute_i_sim_restore_from(c, &c->start, 1);
            h *= f > 0.2 ? f : 0.2;
            continue;
        }
        opening_sample(&o, c->t, vs, lerr);
        h *= f < 2.0 ? f : 2.0;
    }
    if (ok) {
        /* The peaks before the step in which the stage fired, and the opening's. */
        chute_i_peaks pk = s->snap.pk;
        for (int k = 0; k < CH_NPEAKS; k++) {
            double v, t, err;
            opening_peak(&o, k, &v, &t, &err);
            if (v > pk.v[k]) {
                pk.v[k] = v;
                pk.t[k] = t;
                pk.err[k] = err;
            }
            pk.pending[k] = 0;
        }
        pk.nlast = 0;
        pk.until = c->t;
        s->pk = pk;
        s->max_riser = pk.v[CHUTE_PEAK_RISER_TENSION];
        s->max_riser_t = pk.t[CHUTE_PEAK_RISER_TENSION];
        s->max_alpha_deg = pk.v[CHUTE_PEAK_ALPHA];
    } else {
        unlocated(s);
    }
    chute_sim_destroy(c);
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
