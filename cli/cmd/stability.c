/*
 * The linear-stability check (stability.h). The nominal descent is settled with the auto
 * step (whose RK4 damping holds a fast mode down, so that the state is the steady descent's)
 * for 30 s after release, or until 20 s after full inflation with stages, or to the ground.
 */
#include "stability.h"
#include <complex.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#define SETTLE_S 30.0       /* after release: the release transient is over */
#define AFTER_OPEN_S 20.0   /* after full inflation: the opening's */

static cli_stability last;
static int have_last;

const cli_stability *stability_last(void) { return have_last ? &last : NULL; }

void stability_json_last(json_w *w) { stability_json(w, stability_last()); }

static void failed(cli_stability *st, const char *what, const char *msg)
{
    st->failed = 1;
    snprintf(st->why, sizeof st->why, "%s: %s", what, msg);
}

/* Runs c until the descent has settled (or landed). */
static int settle(chute_sim *c, const cli_config *cfg, cli_stability *st)
{
    double t0 = 0.0, t = 0.0;
    chute_sim_get_time(c, &t0);
    size_t nstages = 0;
    chute_sim_get_stage_count(c, &nstages);
    double target = t0 + SETTLE_S;
    for (int k = 0; k < 64; k++) {
        if (target > t0 + cfg->time_limit_s) target = t0 + cfg->time_limit_s;
        int rc = chute_sim_run_to_landing_retry(c, CHUTE_STEP_AUTO, target, 3, NULL);
        chute_sim_get_time(c, &t);
        if (rc == CHUTE_OK) return 0; /* landed: the state at the ground */
        if (rc != CHUTE_E_TIME_LIMIT) {
            failed(st, "the nominal descent did not settle", chute_sim_last_error(c));
            return -1;
        }
        if (t >= t0 + cfg->time_limit_s) return 0;
        if (!nstages) return 0;
        double tf = NAN;
        chute_sim_get_full_inflation_time(c, &tf, NULL);
        if (isfinite(tf) && t >= tf + AFTER_OPEN_S) return 0;
        target = isfinite(tf) ? tf + AFTER_OPEN_S : t + SETTLE_S;
    }
    return 0;
}

void stability_check(const cli_config *cfg, const cli_model *m, cli_stability *st)
{
    memset(st, 0, sizeof *st);
    int model = CHUTE_MODEL_6DOF;
    chute_sim_get_model(m->sim, &model);
    if (model != CHUTE_MODEL_6DOF) return; /* a point mass has no attitude */
    st->done = 1;
    int integrator = CHUTE_INTEGRATOR_RK4;
    chute_sim_get_integrator(m->sim, &integrator);
    st->lstable = integrator == CHUTE_INTEGRATOR_ROSENBROCK;
    st->retries = cfg->deploy.retries;
    st->step_s = cfg->step_s;
    if (cfg->deploy.step_auto && chute_sim_get_auto_step(m->sim, &st->step_s) != CHUTE_OK) st->step_s = cfg->step_s;
    chute_sim *c = NULL;
    char err[256] = "";
    if (chute_sim_clone(m->sim, &c, err, sizeof err) != CHUTE_OK) {
        failed(st, "no copy of the nominal simulation", err);
        goto out;
    }
    if (settle(c, cfg, st) != 0) goto out;
    double pos[3] = {NAN, NAN, NAN}, vel[3] = {NAN, NAN, NAN}, ground = 0.0;
    chute_sim_get_time(c, &st->t_s);
    chute_sim_get_payload_state(c, pos, NULL, vel, NULL);
    chute_sim_get_ground_altitude(c, &ground);
    st->altitude_m = pos[2];
    st->remaining_s = (pos[2] - ground) / fmax(-vel[2], 0.1);
    double g = NAN;
    if (chute_sim_linear_modes(c, 32, st->re, st->im, &st->n, &g) != CHUTE_OK) {
        failed(st, "the equations could not be linearised", chute_sim_last_error(c));
        goto out;
    }
    st->growth_per_s = g;
    st->omega_rad_s = fabs(st->im[0]);
out:
    chute_sim_destroy(c);
    last = *st;
    have_last = 1;
}

/* RK4's amplification of lambda = re + i im over a step h: R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24. */
static double rk4_rate(double re, double im, double h)
{
    double complex z = (re + I * im) * h;
    double complex R = 1.0 + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0)));
    return log(cabs(R)) / h;
}

/* Does a growth rate r at the run's step call for the warning? */
static int unstable(const cli_stability *st, double r)
{
    return r > CHUTE_MODES_GROWTH_WARNING_PER_S && r * st->remaining_s >= 1.0;
}

/* The fast oscillation (|im| >= STABILITY_MIN_OMEGA) growing fastest at step h (its index;
 * *rate -inf if there is none). */
static size_t worst_at(const cli_stability *st, double h, double *rate)
{
    double best = -HUGE_VAL;
    size_t k = 0;
    for (size_t i = 0; i < st->n; i++) {
        if (!(fabs(st->im[i]) >= STABILITY_MIN_OMEGA)) continue;
        double r = st->lstable ? st->re[i] : rk4_rate(st->re[i], st->im[i], h);
        if (r > best) best = r, k = i;
    }
    *rate = best;
    return k;
}

double stability_growth_at(const cli_stability *st, double h, double *omega)
{
    double r = NAN;
    size_t k = worst_at(st, h, &r);
    if (omega) *omega = st->n ? fabs(st->im[k]) : NAN;
    return r;
}

int stability_report(const char *cmd, const cli_stability *st, double h)
{
    if (!st->done) return 0;
    if (st->failed) {
        fprintf(stderr, "chute %s: note: no linear-stability check: %s\n", cmd, st->why);
        return 0;
    }
    if (!(h > 0.0)) h = st->step_s;
    double r = NAN;
    size_t k = worst_at(st, h, &r);
    if (!unstable(st, r)) return 0;
    double w = fabs(st->im[k]);
    fprintf(stderr,
            "chute %s: warning: the canopy's attitude is linearly unstable in this configuration: the settled "
            "descent (t = %.1f s, %.0f m) has a mode at %.1f rad/s (%.2f Hz) growing at %.3g /s in the equations "
            "and at %.3g /s as %s integrates it at step %g s (e-folding in %.1f s: a factor %.3g in the %.0f s of "
            "descent left): once a disturbance (a gust) sets it off, the canopy's attitude and what follows from it "
            "depend on the step's numerical damping (a larger step damps the mode, a smaller one does not); see "
            "docs/validation.md, \"A light pure-drag canopy\"\n",
            cmd, st->t_s, st->altitude_m, w, w / (2.0 * 3.14159265358979323846), st->re[k], r,
            st->lstable ? "the Rosenbrock method (error-controlled)" : "RK4", h, 1.0 / r,
            exp(r * st->remaining_s), st->remaining_s);
    return 1;
}

void stability_json(json_w *w, const cli_stability *st)
{
    if (!st || !st->done) return;
    json_object(w, "stability");
    json_bool(w, "checked", !st->failed);
    if (st->failed) {
        json_string(w, "reason", st->why);
        json_end(w);
        return;
    }
    json_number(w, "t_s", st->t_s);
    json_number(w, "altitude_m", st->altitude_m);
    json_number(w, "remaining_s", st->remaining_s);
    json_number(w, "threshold_per_s", CHUTE_MODES_GROWTH_WARNING_PER_S);
    json_number(w, "min_omega_rad_s", STABILITY_MIN_OMEGA);
    json_number(w, "max_growth_per_s", st->growth_per_s);
    json_number(w, "omega_rad_s", st->omega_rad_s);
    /* As the run integrates the modes: at its step and at each halving a retry may take. */
    json_array(w, "steps");
    double h = st->step_s;
    for (int k = 0; k <= st->retries && k < 8; k++, h *= 0.5) {
        double om = NAN, r = stability_growth_at(st, h, &om);
        json_object(w, NULL);
        json_number(w, "step_s", h);
        json_number(w, "growth_per_s", r);
        json_number(w, "omega_rad_s", om);
        json_bool(w, "unstable", unstable(st, r));
        json_end(w);
    }
    json_end(w);
    double om = NAN, r = stability_growth_at(st, st->step_s, &om);
    json_bool(w, "unstable", unstable(st, r));
    json_end(w);
}
