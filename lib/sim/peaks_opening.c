/*
 * An opening under step auto integrated again (chute_i_peaks_opening; peaks.c samples the
 * peaks of the run itself). The run's step is chosen for the landing and for stability, and
 * during an opening a 0.01 s step near the line mode's stability limit damps the pulse of the
 * riser tension (a slow fill reads up to 7 % low). So the opening is integrated a second
 * time, beside the run, in a copy of the simulation from the start of the step in which the
 * stage fired: RK4 with step doubling, each step accepted when the two-half-steps solution's
 * quantities agree with the one-step solution's to CH_OPENING_RTOL (Richardson: the
 * difference / 15 is the half-steps' local error), the step also cut into stable sub-steps
 * at the line load (stable_step.c). Its accepted step ends are sampled, each peak is located
 * at the vertex of the parabola through the largest sample and its neighbours, and its
 * estimated error is the sum of the local errors up to it plus the vertex's distance from
 * the sample. The copy runs until no fill is in progress and CH_OPENING_SETTLE_S has passed
 * since the last stage fired and since the peaks of riser tension, g-load and angle of
 * attack (at most CH_OPENING_MAX_S); the run's own step ends up to then are not sampled.
 * Nothing of the copy goes back into the run: its trajectory, landing and recorded rows are
 * the same to the bit with or without it.
 *
 * Calls: sim.c (the copy), sim_state.c (its snapshots), sim_step.c (its first stage),
 * peaks.c (the vertex), inflation.c (a fill in progress); the copy's steps are the caller's
 * advance (an argument). Called by sim_dispatch.c (the 6-DOF run).
 */
#include <string.h>
#include "sim_internal.h"

/* The step-doubling tolerance, relative to each quantity's peak so far: at 2e-5 the riser's
 * peak of a 2.5 s fill was 0.14 % low, at 2e-6 0.02 % (bench/opening_peaks). */
#define CH_OPENING_RTOL 2e-6
#define CH_OPENING_SETTLE_S 1.0
/* The longest window: a canopy that keeps swinging wider (a new peak of alpha every second)
 * is not integrated twice to the ground. */
#define CH_OPENING_MAX_S 30.0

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
        double vv = chute_i_peaks_vertex(o->nb_t[0][k], o->nb_v[0][k], o->t_best[k], o->best[k], o->nb_t[1][k], o->nb_v[1][k], t);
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

void chute_i_peaks_opening(chute_sim *s, double dt, int (*adv)(chute_sim *, double))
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
        int rc = adv(c, h);
        if (rc == CHUTE_OK) {
            chute_i_sim_peak_values(c, vb);
            chute_i_sim_restore_from(c, &c->start, 1);
            rc = adv(c, 0.5 * h);
            if (rc == CHUTE_OK) rc = adv(c, 0.5 * h);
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
