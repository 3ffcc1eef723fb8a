/*
 * The simulation's handle and the interfaces between its modules (internal):
 *   sim.c           construction, components, settings, counters, record-column names
 *   sim_dispatch.c  the public stepping calls (chute_sim_step, chute_sim_update, the runs and
 *                   their retry), the model chosen once (chute_sim_set_model: s->ops), the
 *                   6-DOF model's table, run loop and step choice (step control, stages, plain)
 *   sim_state.c     body states, level release, state vector, diagnostics, energy, and the
 *                   snapshots a step returns to
 *   sim_rhs.c       equations of motion (paper Eqs. 1-21)
 *   sim_step.c      classical RK4, gust-zone splitting of a step, the first stage k1
 *   sim_events.c    event location: landing, gust-zone crossings, stage triggers
 *   sim_run.c       what watches a run: recording, progress, interrupt, the landing's ground
 *   stages.c        the stage sequence (drogue, deployment, line stretch, disreef): its settings,
 *                   its triggers and firing (one set for both models, through a state view),
 *                   the staged stepping of the 6-DOF model, the line-stretch geometry
 *   inflation.c     the canopy's drag-area schedule (fill time or distance, shape exponent,
 *                   reefing) and the drogue's
 *   stable_step.c   the stable RK4 step from the stiffest line mode (step auto) and the step
 *                   control's sub-step length
 *   peaks.c         the peaks' sampling; peaks_opening.c: an opening integrated again
 *   pointmass*.c    the 3-DOF model: its table, run, evaluation and peaks
 *
 * Who calls whom (direct calls; each file calls only files below it, so the graph has no
 * loop). A call through s->ops (the model's table) or through a function passed as an
 * argument (the advance of an event search or of an opening) is the caller's choice made
 * above, not an arrow:
 *   sim_dispatch --> pointmass (its table), peaks_opening, stages, stable_step, sim_events,
 *                    sim_step, sim_run, sim_state, peaks
 *   pointmass    --> pointmass_ode, pointmass_peaks, stages, sim_events, sim_run, sim_state,
 *                    sim (a clone), peaks, inflation
 *   pointmass_peaks --> pointmass_ode, peaks;   pointmass_ode --> inflation
 *   peaks_opening --> sim (a clone), sim_step, sim_state, peaks, inflation
 *   sim_run      --> stages (the stage column), inflation
 *   stages       --> sim_events, sim_step, sim_state, stable_step, peaks, inflation
 *   sim_step     --> sim_events, sim_rhs, peaks
 *   sim_events   --> sim_state
 *   sim_rhs      --> sim_state, inflation
 *   sim_state    --> peaks
 *   stable_step, peaks, inflation, sim: none of these (sim.c names the 6-DOF table as a new
 *                    simulation's model: an address, no call)
 *
 * State layout (docs/api.md): payload block at 0, canopy block at 13 (if any), then the
 * confluence point (position, velocity) when it has a mass. A body block is
 *   r (3, inertial, m) | v (3, inertial, m/s) | q (4, body->inertial) | omega (3, body, rad/s).
 */
#ifndef CHUTE_SIM_INTERNAL_H
#define CHUTE_SIM_INTERNAL_H
#include <math.h>
#include <stdatomic.h>
#include <stdint.h>
#include "confluence.h"
#include "model.h"
#include "terrain.h"
#include "geodesy.h"
#include "vec3.h"

#define CH_MAX_STATE 32
#define CH_BODY 13
/* Columns of chute_record_column and counters of chute_counter in this version. */
#define CH_REC_COLUMNS 22
#define CH_COUNTERS 4
/* Stages of one descent (chute_sim_add_stage): a drogue, a deployment, a line stretch and up
 * to CH_MAX_REEF disreefs fit; fixed arrays keep the stage state a plain value that the step
 * snapshots copy. */
#define CH_MAX_REEF 8
#define CH_MAX_STAGES (3 + CH_MAX_REEF)
/* Step control (stable_step.c): a table of stable steps at tensions growing by this ratio. */
#define CH_CTL_TABLE 32
#define CH_CTL_RATIO 1.25

/*
 * The peaks of a run (peaks.c): riser tension, the payload's g-load, the dynamic pressure at
 * the payload and the canopy's angle of attack (chute_peak's order). Step ends sample them;
 * an opening under step auto is integrated again beside the run with error-controlled
 * steps, its peaks located there, and step ends up to `until` are then not sampled.
 */
#define CH_NPEAKS 4
typedef struct chute_i_peaks {
    double v[CH_NPEAKS], t[CH_NPEAKS], err[CH_NPEAKS];
    double before[CH_NPEAKS], t_before; /* the sample before each peak (its parabola) */
    double last[CH_NPEAKS], t_last;     /* the last sample */
    int nlast, pending[CH_NPEAKS];
    double until;
} chute_i_peaks;

/* One stage of the sequence: what happens (chute_stage_kind) and when (chute_trigger_kind). */
typedef struct chute_i_stage {
    int kind, trigger;
    double value;
} chute_i_stage;

/* Phase of a staged descent: the canopy packed on the payload, or a body of its own. */
enum { CH_PHASE_PACKED = 0, CH_PHASE_OPEN = 1 };

/*
 * Where a staged descent is: what a step may change, so it is part of the step snapshots.
 * A fill is f(t) = f_from + (f_to - f_from) ((t - t0) / tf)^n on [t0, t0 + tf], f_to after
 * (inflation.c); the drogue's the same with its own start and fill time (linear).
 */
typedef struct chute_i_stage_state {
    int started;             /* the sequence began (release time and phase set) */
    int phase;               /* CH_PHASE_* */
    size_t next;             /* index of the next stage to fire */
    double t_release;        /* time the sequence began: TIME triggers count from it */
    double t_fired[CH_MAX_STAGES], z_fired[CH_MAX_STAGES];
    double f_from, f_to, fill_t0, fill_tf; /* the canopy's current fill */
    size_t fills;            /* fills started since line stretch (1 + disreefs) */
    double t_full, z_full;   /* full inflation: NaN until known (t) / reached (z) */
    int drogue_on;
    double drogue_t0;
} chute_i_stage_state;

/*
 * What a step may change, taken at its start: a failed step puts it all back (sim.h: "leaves
 * the whole state ... as it was at the step's start"), and the landing search re-integrates
 * sub-steps from it. The cache and tension arrays are the simulation's own (nlines-sized).
 */
typedef struct chute_i_snapshot {
    double y[CH_MAX_STATE], k1[CH_MAX_STATE], node[3], centroid[3], t;
    size_t zone[2];
    int zones_valid, k1_valid, centroid_valid;
    chute_i_geo_track geo; /* the geographic track: always restored */
    /* exact restore only */
    double alpha_deg, max_alpha_deg, wind_payload[3];
    double max_riser, max_riser_t, canopy_force2;
    chute_i_peaks pk;
    chute_i_stage_state st; /* copied only for a staged simulation */
    int cache_valid;
    double cache_H[9], cache_LD[7];
    double *cache_lin, *cache_ends, *tension;
} chute_i_snapshot;

/*
 * A model's table of functions (SUNDIALS cvode_impl.h is the pattern): chute_sim_set_model
 * sets s->ops once, and every call that used to ask which model this is asks the table. A
 * second integrator of a model is one more table (sim_dispatch.c: chute_i_model_ops_of).
 */
typedef struct chute_i_model_ops {
    /* Can this simulation use the model? A refusal names what it lacks (NULL: any can). */
    int (*check)(chute_sim *s);
    /* chute_sim_run_to_landing from the current state, the run's arguments checked and the
     * release kept (the landing, the rows, the stage sequence are its own). */
    int (*run)(chute_sim *s, double dt, double t_max);
    /* One step of dt: chute_sim_step, each step of a run on the step grid, the landing
     * search's re-integrations. NULL: the model sets its own steps (chute_sim_step refuses). */
    int (*advance)(chute_sim *s, double dt);
    /* The run's step under step auto (chute_sim_run_to_landing_retry); a failure says why. */
    int (*auto_step)(chute_sim *s, double *dt);
    /* Halving the step may save a run that diverged (0: the model's steps are its own). */
    int halves;
    /* Least simulated time between two polls of a Monte Carlo cancel, s: about one of the
     * model's own steps (0: the run's step sets the interval). */
    double min_poll_s;
} chute_i_model_ops;

struct chute_sim {
    chute_i_error err;
    chute_canopy *canopy; /* NULL: riser ends at the network's fixed anchor */
    chute_payload *payload;
    chute_network *net;
    chute_atmosphere *atm;
    chute_wind *wind;     /* NULL: calm */
    double g, ground;
    /* numerical settings (params.c gives defaults and bounds) */
    double force_tol, max_stretch;
    int max_iter;
    uint64_t max_steps;
    size_t ny, oc, on;    /* state length, canopy and node offsets (payload at 0) */
    int massive_node;
    double t;
    double y[CH_MAX_STATE];
    double k1[CH_MAX_STATE]; /* f(t, y): first stage of the next step, and source of the diagnostics */
    int k1_valid;
    size_t nlines;        /* bridles then the riser */
    chute_i_conf_line *cl;
    chute_i_conf_cache cache;  /* linearisation of the last confluence solve: the next one's predictor */
    double *tension;      /* per line, at the last evaluation */
    size_t coef_hint[2];          /* C_T/C_N table interval of the last call, payload and canopy (a cache only) */
    double node[3];       /* confluence point at the last evaluation (warm start) */
    double ends_centroid[3]; /* mean of the line ends at the last solve: the warm start's predictor */
    int centroid_valid;      /* ends_centroid belongs to the current trajectory */
    int node_given;          /* the caller placed the confluence point since the last state change */
    double alpha_deg, max_alpha_deg;
    double canopy_force2;    /* |canopy aerodynamic force|^2 at the last evaluation (step control) */
    double wind_payload[3];
    int split_zones;      /* split steps where a body crosses a gust-zone boundary */
    size_t zone[2];       /* gust zone each body (payload, canopy) is locked in during a step */
    int zones_valid;
    int landed;
    double land_t, land_pos[3], land_vel[3];
    double land_ground[3];    /* at the landing: ground height, dh/dx, dh/dy */
    const chute_terrain *terrain; /* NULL: the constant ground; else a shared reference */
    int terrain_rc;           /* a failure of the terrain inside an event's value (0: none) */
    int off_terrain;          /* the last run stopped below the terrain's top outside its data */
    /* The geographic origin (chute/geodesy.h): geo_set, the local point (geo_x0, geo_y0) at
     * (geo_lat0, geo_lon0) deg, the radii's height geo_h; the payload's track and its
     * landing (land_geo_ok: the track was on at the landing). */
    int geo_set;
    double geo_lat0, geo_lon0, geo_x0, geo_y0, geo_h;
    chute_i_geo_track geo;
    int land_geo_ok;
    double land_lat, land_lon;
    /* recording: a callback and a caller buffer, each on its own interval */
    chute_record_fn rec_fn;
    void *rec_user;
    double rec_interval;
    double *buf;
    size_t buf_cap, buf_stride;
    double buf_interval;
    size_t buf_rows, fn_rows; /* rows each destination got in the last run (buffer: stored or not) */
    size_t rec_rows;      /* rows of the last run: the buffer's if one is set, else the callback's */
    chute_sim_progress_fn prog_fn;
    void *prog_user;
    double prog_interval;
    atomic_int interrupt; /* chute_sim_interrupt: lock-free, so async-signal-safe */
    atomic_int running;   /* a chute_sim_run_to_landing(_retry) is in progress: a second one is refused */
    chute_i_snapshot snap; /* start of the step in progress */
    uint64_t counter[CH_COUNTERS];
    /* Largest riser tension at step ends since the state was last set, and when. */
    double max_riser, max_riser_t;
    chute_i_peaks pk;     /* the peaks (peaks.c) */
    double rho_payload;   /* air density at the payload at the last evaluation */
    /* The stage sequence (stages.c) and the drag-area schedules (inflation.c). staged: the
     * sequence is not empty; then the descent starts with the canopy packed on the payload. */
    int staged;
    size_t nstages;
    chute_i_stage stages[CH_MAX_STAGES];
    int fill_kind;           /* chute_fill_kind */
    double fill_value, fill_exponent;
    size_t nreef;
    double reef_fraction[CH_MAX_REEF], reef_fill_s[CH_MAX_REEF];
    double drogue_area, drogue_fill_s, drogue_attach[3];
    chute_i_stage_state st;
    chute_i_snapshot sub;    /* start of a sub-step in which a stage trigger is located */
    chute_i_snapshot start;  /* start of a run that may be retried at a smaller step */
    /* Step control of `step: auto` (stable_step.c): while the riser tension is above tcrit
     * (the tension at which ctl_dt stops being stable), a step is cut into equal sub-steps
     * stable at its tension; table[k] caches the stable step at tcrit * CH_CTL_RATIO^k. */
    int step_control;
    int ctl_valid;
    double ctl_dt, ctl_mass, ctl_tcrit;
    double ctl_table[CH_CTL_TABLE];
    /* The model of a run (chute_model), its table (never NULL) and the 3-DOF integrator's
     * tolerances (pointmass.c). */
    int model;
    const chute_i_model_ops *ops;
    double pm_rtol, pm_atol;
    /* The release: the state as last set, kept when a step or run first moves it, so that a
     * Monte Carlo run created from a simulation that has since flown starts its samples from
     * where it was released, not from where it is (chute_mc_create, mc.h). */
    int advanced;            /* a step or run moved the state since it was set */
    /* The last run with retries: halvings, and the first failed attempt (chute_sim_get_retry). */
    int retries, retry_status;
    double retry_t, retry_dt;
    char retry_msg[CH_ERRMSG_SIZE];
    double rel_y[CH_MAX_STATE], rel_node[3], rel_t;
    int rel_node_given;
    /* The 6-DOF integrator (chute_integrator) and the Rosenbrock-W method's settings and
     * state (sim_rosenbrock.c): tolerances, step limits, the error control's next step. */
    int integrator;
    double ros_rtol, ros_atol[4], ros_hmin, ros_hmax, ros_h, ros_errprev;
    uint64_t ros_rejected, ros_jacobians;
    /* the diagnostics (node, tensions) belong to the state ros_diag_y at ros_diag_t */
    int ros_diag_ok;
    double ros_diag_t, ros_diag_y[CH_MAX_STATE];
};

/* peaks.c: the sampling */
void chute_i_peaks_reset(chute_i_peaks *pk);
/* The quantities jump here (a stage fired): the next sample starts a new run of samples. */
void chute_i_peaks_break(chute_i_peaks *pk);
/* Samples the peaks at time t (values in chute_peak's order); skipped up to pk->until. */
void chute_i_peaks_sample(chute_i_peaks *pk, double t, const double v[CH_NPEAKS]);
/* The 6-DOF quantities at the last evaluation (s->k1 at s->y). */
void chute_i_sim_peak_values(const chute_sim *s, double v[CH_NPEAKS]);
/* The vertex of the parabola through (t0, v0), (t1, v1), (t2, v2), t0 < t1 < t2, v1 the
 * largest; *tv its time. */
double chute_i_peaks_vertex(double t0, double v0, double t1, double v1, double t2, double v2, double *tv);
/* peaks_opening.c: after a step of the run in which a stage fired, the opening integrated
 * again from the step's start (s->snap) with error-controlled steps of adv (the step
 * without the step control's first cut), its located peaks taken. */
void chute_i_peaks_opening(chute_sim *s, double dt, int (*adv)(chute_sim *, double));

/* sim_state.c: what setting any part of the state invalidates. */
void chute_i_sim_state_changed(chute_sim *s);
/* Keeps the release state before a step or run first moves it (no-op once moved). */
void chute_i_sim_keep_release(chute_sim *s);
/* Puts the release state back, as if it had just been set (mc.c: the base of a Monte Carlo run). */
void chute_i_sim_back_to_release(chute_sim *s);
/* Inertial position and velocity of a body-fixed point p (body axes) of body block b. */
void chute_i_body_point(const double *b, const double *R, const double p[3], double pos[3], double vel[3]);
/* Takes the snapshot of the step about to start into s->snap. */
void chute_i_sim_save(chute_sim *s);
/* The same into / from another snapshot (the sub-step of a trigger, the start of a run). */
void chute_i_sim_save_to(chute_sim *s, chute_i_snapshot *p);
void chute_i_sim_restore_from(chute_sim *s, const chute_i_snapshot *p, int exact);
/*
 * Back to s->snap. exact: everything a step changes, bit for bit (a failed step). Otherwise
 * a restart for re-integration: the solver cache is dropped instead of restored and the
 * diagnostics are left (the landing search, whose numbers depend on that, see sim_events.c).
 */
void chute_i_sim_restore(chute_sim *s, int exact);

/* sim_rhs.c: dy = f(t, y); updates the diagnostics (tensions, node, alpha, wind). */
int chute_i_sim_rhs(chute_sim *s, double t, const double *y, double *dy);
/* Locks each body in the gust zone of its current altitude. */
void chute_i_sim_sync_zones(chute_sim *s);

/* sim_step.c: the RK4 integrator of the 6-DOF model */
int chute_i_sim_ensure_k1(chute_sim *s);
/* One RK4 step of dt (no zone splitting). */
int chute_i_sim_rk4_step(chute_sim *s, double dt);
/* The peaks and maxima at an accepted step's end (after an opening's located window): both
 * 6-DOF integrators call it. */
void chute_i_sim_sample_peaks(chute_sim *s);
/* Advances by dt with zone splitting but without stage events (inside a trigger's search). */
int chute_i_sim_advance_plain(chute_sim *s, double dt);
/* Adds the likely cause to a divergence or solver message. */
int chute_i_sim_step_failed(chute_sim *s, int rc, double dt);

/* sim_dispatch.c: the 6-DOF model's step choice */
/* The models' tables: the 6-DOF one (sim_dispatch.c) and the 3-DOF one (pointmass.c). */
extern const chute_i_model_ops chute_i_model_6dof;
extern const chute_i_model_ops chute_i_model_3dof;
/* Advances by dt: cut at predicted gust-zone crossings, at stage instants (staged), and
 * into stable sub-steps at high tension (step control). The 6-DOF table's advance. */
int chute_i_sim_advance(chute_sim *s, double dt);
/* The same without the step control's first cut (its sub-steps, an opening's steps). */
int chute_i_sim_advance_staged(chute_sim *s, double dt);

/*
 * Events (sim_events.c): a scalar function g of the simulation's state whose zero crossing
 * inside a step matters. Where g crosses zero in `direction` (-1: from > 0 to <= 0, +1: from
 * < 0 to >= 0), either
 *   - the equations of motion jump (a gust-zone boundary): the event has a predictor and the
 *     stepper cuts the step where it predicts the crossing, so that no RK4 stage straddles
 *     the jump (chute_i_events_predict);
 *   - or something happens at that instant (landing; later stage triggers on altitude, time
 *     or dynamic pressure): the step is taken, and when g changed sign the instant is found
 *     by re-integrated sub-steps from the step's start (chute_i_event_locate).
 * A new trigger is one more event: a value function (and its rate, for the Newton search).
 */
/*
 * Smallest tau in (0, h] at which z0 + v tau + a tau^2 / 2 reaches zb moving in direction dir
 * (-1 down through a zone's lower boundary, +1 up through its upper one), or HUGE_VAL: the
 * zone and landing predictor of both steppers (6-DOF sim_events.c, 3-DOF pointmass.c),
 * inline because the 3-DOF step calls it for every boundary near each drag point. A body
 * already on the far side (it reached the boundary within round-off of the last cut) is not
 * crossing again; a boundary out of reach, |z0 - zb| > (|v| + |a| h / 2) h, is skipped
 * before the square root (no root of the quadratic can lie in (0, h] then).
 */
static inline double chute_i_crossing_time(double z0, double v, double a, double zb, int dir, double h)
{
    double c = z0 - zb;
    if (dir * c >= 0.0) return HUGE_VAL;
    if (fabs(c) > (fabs(v) + 0.5 * fabs(a) * h) * h * (1.0 + 1e-12)) return HUGE_VAL;
    double roots[2];
    int n = 0;
    if (fabs(a) * h < 1e-9 * fabs(v)) {
        if (v != 0.0) roots[n++] = -c / v;
    } else {
        double disc = v * v - 2.0 * a * c;
        if (disc < 0.0) return HUGE_VAL;
        double sq = sqrt(disc);
        roots[n++] = (-v - sq) / a;
        roots[n++] = (-v + sq) / a;
    }
    double best = HUGE_VAL;
    for (int i = 0; i < n; i++)
        if (roots[i] > 0.0 && roots[i] <= h && roots[i] < best && dir * (v + a * roots[i]) > 0.0) best = roots[i];
    return best;
}

typedef struct chute_i_event {
    const char *name;
    int direction;
    double tol; /* |g| at which a located crossing is accepted */
    /* g at the simulation's current state; *rate (may be NULL) gets dg/dt */
    double (*value)(const chute_sim *s, const void *ctx, double *rate);
    /* earliest tau in (0, h] of a crossing predicted from the state and k1 at the step's
     * start, or HUGE_VAL; *outcome says which way (event-specific). NULL: not predicted. */
    double (*predict)(const chute_sim *s, const void *ctx, double h, int *outcome);
    const void *ctx;
} chute_i_event;

/* Earliest predicted crossing within h among n events (first in order on ties): its tau,
 * *which and *outcome; HUGE_VAL if none. */
double chute_i_events_predict(const chute_sim *s, const chute_i_event *ev, size_t n, double h, size_t *which,
                              int *outcome);
/* g went from g0 (at s->snap) to its current value: has it crossed in the event's direction? */
int chute_i_event_crossed(const chute_i_event *ev, double g0, double g1);
/* Puts the state where g crosses zero inside the step of length dt from s->snap (g0 there),
 * re-integrating with the model's advance (s->ops). */
int chute_i_event_locate(chute_sim *s, const chute_i_event *ev, double g0, double dt);
/* The same from snapshot p, re-integrating with adv (a stage trigger inside a sub-step). */
int chute_i_event_locate_from(chute_sim *s, const chute_i_event *ev, double g0, double dt,
                              const chute_i_snapshot *p, int (*adv)(chute_sim *, double));
/* The payload mass centre reaching the ground altitude. */
extern const chute_i_event chute_i_landing_event;
/* The payload mass centre reaching the terrain (s->terrain): g = z - h(x, y). */
extern const chute_i_event chute_i_terrain_landing_event;
/* g = z - h(x, y) of the payload mass centre at y[0..2] moving at y[3..5] (rate: dg/dt, may
 * be NULL); above the data, the terrain's highest sample stands in for h. A failure: status,
 * message in s->err. */
int chute_i_terrain_gap(chute_sim *s, const double *y, double *g, double *rate);
/* Body b (0 payload, 1 canopy) leaving the gust zone it is locked in: g is its distance to
 * the nearer boundary of that zone; the predictor's outcome is +1 (down into the next zone)
 * or -1 (up). */
extern const chute_i_event chute_i_zone_events[2];

/* stages.c */
/*
 * What a stage trigger reads of a model's state at one instant, and the model's part of a
 * firing: the 6-DOF model's view reads the simulation (its last evaluation's wind), the
 * 3-DOF model's its own state vector and drag points (pointmass.c). One set of trigger and
 * firing functions serves both.
 */
typedef struct chute_i_stage_view chute_i_stage_view;
struct chute_i_stage_view {
    double t;          /* time, s */
    const double *y;   /* the payload's position (0..2, m) and velocity (3..5, m/s), inertial */
    const double *acc; /* its acceleration (m/s^2): a trigger's rate; NULL when none is asked */
    double time_slack; /* a time trigger holds from its instant less this, s */
    /* An altitude or height trigger holds once the payload is at or below its altitude as
     * one number (the 3-DOF model puts the payload on it); 0: once its g is <= 0. */
    int z_exact;
    /* The payload's air velocity and, when rho is not NULL, the air density there. */
    int (*air)(const chute_i_stage_view *v, double va[3], double *rho);
    /* Brings the model's evaluation up to the current state before a trigger is read
     * (NULL: nothing to do). */
    int (*refresh)(const chute_i_stage_view *v);
    /* Firing stage i: the model's part before the stage state changes (va, V: the payload's
     * air velocity and speed) and after it (either may be NULL). */
    void (*fire_before)(const chute_i_stage_view *v, size_t i, const double va[3], double V);
    void (*fire_after)(const chute_i_stage_view *v, size_t i);
    void *ctx;
};
/* Is the trigger kind a time (time since release, since the previous stage), an altitude
 * (altitude, height) one? The others are state triggers found inside a step. */
static inline int chute_i_trigger_is_time(int trigger)
{
    return trigger == CHUTE_TRIGGER_TIME || trigger == CHUTE_TRIGGER_AFTER_PREVIOUS;
}
static inline int chute_i_trigger_is_z(int trigger)
{
    return trigger == CHUTE_TRIGGER_ALTITUDE || trigger == CHUTE_TRIGGER_HEIGHT;
}
/* The next stage to fire, or NULL when none is left. */
const chute_i_stage *chute_i_stages_next(const chute_sim *s);
/* Instant of stage i's time trigger, s. */
double chute_i_stage_trigger_time(const chute_sim *s, size_t i);
/* Altitude of stage i's altitude or height trigger, m. */
double chute_i_stage_trigger_z(const chute_sim *s, size_t i);
/* g of stage i's trigger at the view: > 0 before it holds, <= 0 once it does; *rate (may
 * be NULL) dg/dt (the density's change left out). Altitude, height, dynamic pressure, speed. */
int chute_i_stage_trigger_g(const chute_sim *s, size_t i, const chute_i_stage_view *v, double *g, double *rate);
/* Does stage i's trigger hold at the view? */
int chute_i_stage_holds(const chute_sim *s, size_t i, const chute_i_stage_view *v, int *holds);
/* Starts the stage state at the release time t: the canopy packed, nothing fired. */
void chute_i_stages_start(chute_sim *s, double t);
/* Fires, at the view's instant, every stage in turn whose trigger holds (*fired: any did). */
int chute_i_stages_fire_ready(chute_sim *s, const chute_i_stage_view *v, int *fired);
/* The end of the last fill reached at (t, z): the full inflation's altitude recorded. */
void chute_i_stages_fill_end(chute_sim *s, double t, double z);
/* Begins the stage sequence if it has not begun since the state was set: the release time,
 * the canopy packed on the payload, and any stage whose trigger already holds (6-DOF). */
int chute_i_stages_begin(chute_sim *s);
/* Advances a staged 6-DOF simulation by dt: steps are cut at the instants of time triggers
 * and at the ends of fills, state triggers are located inside the sub-step that crosses
 * them, and each stage fires at its instant. When a stage that fired loads the riser past
 * the step control's tension, the rest of dt is left to the step control: *handoff is set
 * and *rest gets it (sim_dispatch.c cuts it); else *handoff is 0 and dt was taken. */
int chute_i_stages_advance(chute_sim *s, double dt, int *handoff, double *rest);
/* Settings that are only checked against each other when a run starts (names the key). */
int chute_i_stages_check(chute_sim *s, double t_max);
/* Stages fired so far, as the recorder's CHUTE_REC_STAGE column (0 without stages). */
double chute_i_stages_fired(const chute_sim *s);

/* inflation.c */
/* Canopy area fraction S/S0 at time t (1 without stages; 0 while packed). */
double chute_i_area_fraction(const chute_sim *s, double t);
/* Drogue drag area (C_D S, m^2) at time t (0 when it is not deployed). */
double chute_i_drogue_area(const chute_sim *s, double t);
/* Starts the canopy's next fill at time t with the payload air speed v (line stretch, disreef). */
void chute_i_fill_start(chute_sim *s, double t, double v_air);
/* Earliest instant after t where a drag-area schedule has a kink: the end of a fill, of the
 * drogue's fill. HUGE_VAL if none. */
double chute_i_fill_next_kink(const chute_sim *s, double t);

/* sim_run.c: what watches a run, shared by both models' runs. A row of the current state to
 * the buffer and/or the recorder (each when set and asked); the progress callback; the
 * interrupt. */
int chute_i_sim_record(chute_sim *s, int to_buf, int to_fn);
int chute_i_sim_progress(chute_sim *s);
int chute_i_sim_interrupted(chute_sim *s);
/* The start of a run's watching: no landing, no rows yet; CHUTE_E_CANCELLED if interrupted. */
int chute_i_sim_run_start(chute_sim *s);
/* Stores the ground (height, slope) below the landing just recorded in s->land_pos. */
int chute_i_sim_landing_ground(chute_sim *s);

/* geodesy.c: the track begins (from the payload's position, when an origin is set and it has
 * not begun since the state was set) and advances after an accepted step to the payload's
 * position pos at time t. One call of each per model: the run's start, each step's end; the
 * landing's partial step is taken by chute_i_sim_landing_ground. */
void chute_i_geo_begin(chute_sim *s);
void chute_i_geo_step(chute_sim *s, const double *pos, double t);
/* At the landing (s->land_pos, s->land_t just set): the last partial step, and the landing's
 * latitude and longitude kept. */
void chute_i_geo_landed(chute_sim *s);
/* Latitude/longitude (deg) of the local point (x, y) on the current track: its last point
 * moved along the chord to (x, y). NaN, NaN without a track. */
void chute_i_geo_at(const chute_sim *s, double x, double y, double *lat_deg, double *lon_deg);
/* The wind on a body at pos: the mean field's geographic variant at pos's latitude/longitude
 * on the track when the simulation has an origin and the wind has one, else the field at x,
 * y (chute_i_wind_eval_ll; zone (size_t)-1: the zone of pos's altitude). */
int chute_i_sim_wind_eval(const chute_sim *s, const chute_wind *w, const double pos[3], double t, size_t zone,
                          double out[3]);

/* pointmass.c: chute_sim_run_to_landing of the 3-DOF model (the checks of the run done). */
int chute_i_pm_run(chute_sim *s, double dt, double t_max);
/* The 3-DOF integrator's tolerances: relative, absolute (m, m/s); defaults below. */
#define CH_PM_RTOL 1e-4
#define CH_PM_ATOL 1e-3
int chute_i_pm_set_tolerance(chute_sim *s, double rtol, double atol);

/* sim_rosenbrock.c: the default settings; advances by dt in error-controlled ROS34PW2 steps
 * (no zone splitting: chute_i_sim_advance_plain's place of chute_i_sim_rk4_step). */
void chute_i_ros_defaults(chute_sim *s);
int chute_i_ros_advance(chute_sim *s, double dt);
/* The same base step of either integrator. */
static inline int chute_i_sim_base_step(chute_sim *s, double dt)
{
    return s->integrator == CHUTE_INTEGRATOR_ROSENBROCK ? chute_i_ros_advance(s, dt) : chute_i_sim_rk4_step(s, dt);
}
/* sim_jacobian.c: J = d(dy/dt)/dy (ny x ny, row-major) at the simulation's state, from the
 * diagnostics of an evaluation there (node, tensions): kinematics, gyroscopic terms and the
 * condensed line stiffness analytic, the aerodynamic forces by differences of the force
 * laws alone (docs/model.md, "Rosenbrock-W integrator"). */
int chute_i_sim_jacobian(chute_sim *s, double t, double *J);
/* sim_modes.c: the same by central differences of the whole equations of motion (on s). */
int chute_i_sim_fd_jacobian(chute_sim *s, double *J);

/* stable_step.c: 2 sqrt(2) / omega_max of the stiffest line mode (all lines taut). */
int chute_i_stable_step(const chute_sim *s, double *dt);
/* The same with the riser at tension T_r (geometric stiffness of the lines included). */
int chute_i_stable_step_at(const chute_sim *s, double T_r, double *dt);
/* Prepares the step control of a run at step dt (tcrit; cached while dt and the payload mass
 * stay the same). */
int chute_i_step_control_prepare(chute_sim *s, double dt);
/* Is a step from the current state to be cut (the load on the riser, its tension or the
 * canopy's aerodynamic force that pulls it, above tcrit)? */
int chute_i_step_control_due(const chute_sim *s);
/* The sub-steps a step of dt is cut into at the current load (chute_i_step_control_due):
 * *m of *h each, the last one the rest of dt (sim_dispatch.c takes them). */
int chute_i_step_control_plan(chute_sim *s, double dt, long *m, double *h);
/*
 * Tangent/normal aerodynamic force (Eqs. 8-12, conventions of docs/reference-cases.md) on a
 * body with axis e_A = -z_b: F = -C_T q S e_A - C_N q S n. Returns alpha in degrees. The
 * force law of sim_rhs.c, shared with the analytic Jacobian (sim_jacobian.c) so the two are
 * one arithmetic; inline, as it was in the hot path.
 */
static inline double chute_i_axial_normal_force(const chute_i_table *coef, size_t *hint, double ct_scale, double cn_scale, double S, double rho,
                                                 const double *R, const double vair[3], double F[3])
{
    double V = v3_norm(vair);
    v3_set(F, 0, 0, 0);
    if (!(V > 0.0)) return 0.0;
    double eA[3] = {-R[2], -R[5], -R[8]};
    double va = v3_dot(vair, eA);
    double c = va / V;
    c = c > 1.0 ? 1.0 : (c < -1.0 ? -1.0 : c);
    double alpha = acos(c) * (180.0 / 3.14159265358979323846);
    double lat[3] = {vair[0] - va * eA[0], vair[1] - va * eA[1], vair[2] - va * eA[2]};
    double ln = v3_norm(lat);
    double qS = 0.5 * rho * V * V * S;
    double ct, cn;
    chute_i_table_eval_hold2_hint(coef, alpha, hint, &ct, &cn);
    ct *= ct_scale;
    cn *= cn_scale;
    v3_scale(F, eA, -ct * qS);
    if (ln > 1e-12 * V) v3_axpy(F, -cn * qS / ln, lat);
    return alpha;
}

#endif
