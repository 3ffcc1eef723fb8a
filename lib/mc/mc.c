/*
 * libchute - the Monte Carlo driver (paper Section 2, Eqs. 26-27): the handle's creation,
 * the result columns and the threaded run; its setters, getters and bindings are mc_io.c
 * (SUNDIALS' cvode_io.c is the model). One sample (its random inputs, wind, initial
 * state and outcome, and how sample i is a pure function of (seed, i)) is mc_sample.c.
 *
 * Results: the caller binds its own arrays to result columns (chute_mc_bind_column,
 * chute_mc_bind_status); a worker writes sample first + k of a run straight to
 * buffer[k * stride], so a big run needs no copy and an unbound column costs nothing.
 * Distinct samples are distinct elements, so the workers never write the same memory.
 *
 * Threads: chute_mc_run starts `threads` POSIX threads that take sample indices from an
 * atomic counter (dynamic scheduling). Each owns one clone of the base simulation, reused
 * for all its samples, so memory does not depend on the sample count. The calling thread
 * runs no sample: it waits on a condition variable (with a timeout when a progress
 * callback is set), reports progress and turns a non-zero callback return into a cancel.
 * A run of one thread (threads = 1, or a range of one sample) starts no thread: the calling
 * thread runs the samples itself, in index order, with the same clone and the same cancel
 * poll, and reports progress between samples and from that poll. So every callback of such
 * a run (a wind field, a terrain function, the progress) runs on the calling thread, which
 * an FFI host whose callbacks must come back on its own thread needs; the results are the
 * same bits, since sample i is a pure function of (seed, i) whichever thread runs it.
 *
 * Cancel: chute_mc_cancel is one atomic store, so it is async-signal-safe. Workers test the
 * flag before each sample and, through the progress callback of their simulation
 * (chute_sim_set_progress, every MC_CANCEL_POLL_STEPS steps; a 3-DOF descent every 30 s of
 * flight, its model table's min_poll_s), within one; when the calling
 * thread itself cancels (its progress callback asked to) it also interrupts every worker's
 * simulation (chute_sim_interrupt), which stops them within a step. An abandoned sample is
 * NOT_RUN, like those never started. The run clears the flag when it returns.
 */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "mc_internal.h"
#include "sim_internal.h" /* the base's release state */
#include "numlocale.h"
#include "now.h" /* now_s */

/* Shortest time between two progress reports, also for a requested interval of 0, so that
 * the calling thread never spins. */
#define MC_MIN_REPORT_INTERVAL 0.001
/* A cancel stops a sample in flight within this many steps (well under 1 ms of work for
 * case P; the poll is one relaxed atomic load). */
#define MC_CANCEL_POLL_STEPS 64

/* ------------------------------------------------------------------------------------ */
/* Names                                                                                  */

static const char *const status_names[MC_NSTATUS] = {
    "ok", "diverged", "solver_failed", "time_limit", "not_run", "invalid_input", "callback_failed", "off_terrain",
};

static const char *const column_names[MC_NCOLUMNS] = {
    "x_m", "y_m", "t_land_s", "impact_speed_m_s", "max_alpha_deg",
    "step_s", "t_drogue_s", "t_deploy_s", "t_line_stretch_s", "t_full_open_s", "max_riser_tension_N",
    "max_g_load", "t_max_g_load_s", "max_dynamic_pressure_Pa", "max_riser_tension_error_N",
    "land_z_m", "land_slope_deg", "land_lat_deg", "land_lon_deg",
};

int chute_sample_status_count(void) { return MC_NSTATUS; }

const char *chute_sample_status_name(int sample_status)
{
    return sample_status >= 0 && sample_status < MC_NSTATUS ? status_names[sample_status] : NULL;
}

int chute_sample_status_find(const char *name, int *sample_status)
{
    return chute_i_find_name(status_names, MC_NSTATUS, name, sample_status);
}

int chute_mc_input_count(void) { return MC_NINPUTS; }

const char *chute_mc_input_name(int input)
{
    return input >= 0 && input < MC_NINPUTS ? chute_i_mc_input_names[input] : NULL;
}

int chute_mc_input_find(const char *name, int *input) { return chute_i_find_name(chute_i_mc_input_names, MC_NINPUTS, name, input); }

int chute_mc_column_count(void) { return MC_NCOLUMNS; }

const char *chute_mc_column_name(int column)
{
    return column >= 0 && column < MC_NCOLUMNS ? column_names[column] : NULL;
}

int chute_mc_column_find(const char *name, int *column) { return chute_i_find_name(column_names, MC_NCOLUMNS, name, column); }


/* ------------------------------------------------------------------------------------ */
/* Creation, settings                                                                     */

int chute_i_mc_online_processors(void)
{
    double max_threads = 0.0;
    chute_param_get_info(CHUTE_PARAM_MC_THREADS, NULL, NULL, &max_threads, NULL);
    long n = sysconf(_SC_NPROCESSORS_ONLN);
    if (n < 1) return 1;
    if ((double)n > max_threads) return (int)max_threads;
    return (int)n;
}

/* Reads the base's initial state and the base values of the inputs. */
static int read_base(chute_mc *mc)
{
    chute_sim *s = mc->base;
    const chute_wind *w = NULL;
    const chute_canopy *canopy = NULL;
    const chute_payload *payload = NULL;
    CH_TRY(chute_sim_get_wind(s, &w));
    CH_TRY(chute_sim_get_canopy(s, &canopy));
    CH_TRY(chute_sim_get_payload(s, &payload));
    mc->has_wind = w != NULL;
    mc->has_canopy = canopy != NULL;

    mc_body *p = &mc->base_payload, *c = &mc->base_canopy;
    CH_TRY(chute_sim_get_payload_state(s, p->pos, p->quat, p->vel, p->omega));
    if (mc->has_canopy) CH_TRY(chute_sim_get_canopy_state(s, c->pos, c->quat, c->vel, c->omega));
    /* For a massless confluence point the velocity is the payload's (not state). */
    CH_TRY(chute_sim_get_confluence_state(s, mc->base_confluence, mc->base_confluence_vel));
    CH_TRY(chute_sim_get_time(s, &mc->base_time));

    /* Base values of the inputs (reported by chute_mc_sample_inputs where not varied). */
    for (int k = 0; k < MC_NINPUTS; k++) mc->base_value[k] = 0.0;
    CH_TRY(chute_payload_get_mass(payload, &mc->base_value[CHUTE_INPUT_PAYLOAD_MASS]));
    mc->base_value[CHUTE_INPUT_CT_SCALE] = mc->base_value[CHUTE_INPUT_CN_SCALE] = 1.0;
    mc->base_value[CHUTE_INPUT_DRAG_AREA_SCALE] = 1.0; /* on top of the base's coefficient scales */
    if (canopy)
        CH_TRY(chute_canopy_get_coefficient_scales(canopy, &mc->base_value[CHUTE_INPUT_CT_SCALE],
                                                   &mc->base_value[CHUTE_INPUT_CN_SCALE]));
    mc->base_value[CHUTE_INPUT_WIND_SCALE] = 1.0;
    if (w) CH_TRY(chute_wind_get_mean_scale(w, &mc->base_value[CHUTE_INPUT_WIND_SCALE]));
    mc->base_value[CHUTE_INPUT_WIND_SPEED_FACTOR] = 1.0;
    if (w) CH_TRY(chute_wind_get_mean_direction_offset(w, &mc->base_value[CHUTE_INPUT_WIND_DIRECTION_OFFSET_DEG]));
    if (w) CH_TRY(chute_wind_get_mean_speed_factor(w, &mc->base_value[CHUTE_INPUT_WIND_SPEED_FACTOR]));
    mc->base_value[CHUTE_INPUT_TURBULENCE_FACTOR] = 1.0;
    if (w) CH_TRY(chute_wind_get_turbulence_factor(w, &mc->base_value[CHUTE_INPUT_TURBULENCE_FACTOR]));
    return CHUTE_OK;
}

/*
 * Safety rail: above z_top the gust of zone 0 holds at any height, so a release above the
 * top of the zones would meet one gust all the way down to z_top without anyone having
 * chosen that. Refused, saying what to set (docs/model.md, "Gust zones"); the same for the top of
 * a turbulence field (docs/model.md, "Continuous turbulence").
 */
static int check_gust_cover(const chute_mc *mc, char *msg, size_t size)
{
    if (!mc->has_wind) return CHUTE_OK;
    const chute_wind *w = NULL;
    chute_sim_get_wind(mc->base, &w);
    int mode = CHUTE_GUST_NONE;
    double psi, d_l, z_top, z_bottom;
    chute_wind_get_gust(w, &mode, &psi, &d_l, &z_top, &z_bottom);
    double top = mc->base_payload.pos[2], conf = mc->base_confluence[2];
    const char *body = "payload";
    if (mc->has_canopy && mc->base_canopy.pos[2] > top) top = mc->base_canopy.pos[2], body = "canopy";
    if (conf > top) top = conf, body = "confluence point";
    /* The turbulence field likewise holds its top node's value above its top. */
    int tm = CHUTE_TURBULENCE_NONE;
    double t_top = 0.0;
    chute_wind_get_turbulence(w, &tm, NULL, &t_top, NULL);
    if (tm != CHUTE_TURBULENCE_NONE && top > t_top) {
        chute_i_snprintf(msg, size,
                         "the release (%s at %.6g m) is above the top of the turbulence field (z_top_m = %.6g m), "
                         "where its top value would hold at any height: set the turbulence z_top_m to at least %.6g m "
                         "(chute_wind_set_turbulence), or release lower",
                         body, top, t_top, top);
        return CHUTE_E_INVALID_ARG;
    }
    if (mode == CHUTE_GUST_NONE) return CHUTE_OK;
    if (!(top > z_top)) return CHUTE_OK;
    double k = ceil((top - z_top) / d_l);
    chute_i_snprintf(msg, size,
                     "the release (%s at %.6g m) is above the top of the gust zones (z_top_m = %.6g m), where zone 0's "
                     "gust would hold at any height: set z_top_m to at least %.6g m (%.6g m keeps the zones where they "
                     "are, %g more of %g m), or release lower",
                     body, top, z_top, top, z_top + k * d_l, k, d_l);
    return CHUTE_E_INVALID_ARG;
}

int chute_mc_create(const chute_sim *base, const chute_wind *wind, chute_mc **out, char *errbuf, size_t errbuf_size)
{
    if (out) *out = NULL;
    if (!base || !out) {
        chute_i_copy_message(errbuf, errbuf_size, !base ? "chute_mc_create: base simulation must not be NULL"
                                                        : "chute_mc_create: out must not be NULL");
        return CHUTE_E_INVALID_ARG;
    }
    chute_mc *mc = calloc(1, sizeof *mc);
    if (!mc) {
        chute_i_copy_message(errbuf, errbuf_size, "chute_mc_create: out of memory");
        return CHUTE_E_NOMEM;
    }
    char msg[CH_ERRMSG_SIZE] = "";
    int rc = chute_sim_clone(base, &mc->base, msg, sizeof msg);
    if (rc != CHUTE_OK) {
        free(mc);
        chute_i_copy_message(errbuf, errbuf_size, msg);
        return rc;
    }
    /* A base that has been stepped or run is taken at its release (mc.h), not where it is. */
    chute_i_sim_back_to_release(mc->base);
    rc = chute_sim_set_wind(mc->base, wind);
    if (rc == CHUTE_OK) rc = read_base(mc);
    if (rc != CHUTE_OK) {
        chute_i_copy_message(errbuf, errbuf_size, chute_sim_last_error(mc->base));
        chute_mc_destroy(mc);
        return rc;
    }
    if ((rc = check_gust_cover(mc, msg, sizeof msg)) != CHUTE_OK) {
        chute_i_copy_message(errbuf, errbuf_size, msg);
        chute_mc_destroy(mc);
        return rc;
    }
    mc->samples = (size_t)chute_i_param_default(CHUTE_PARAM_MC_SAMPLES);
    mc->seed = (uint64_t)chute_i_param_default(CHUTE_PARAM_MC_SEED);
    mc->threads = (int)chute_i_param_default(CHUTE_PARAM_MC_THREADS);
    mc->dt = chute_i_param_default(CHUTE_PARAM_SIM_STEP);
    mc->t_max = chute_i_param_default(CHUTE_PARAM_SIM_TIME_LIMIT);
    mc->progress_interval = chute_i_param_default(CHUTE_PARAM_MC_PROGRESS_INTERVAL);
    atomic_init(&mc->cancel, 0);
    atomic_init(&mc->running, 0);
    *out = mc;
    return CHUTE_OK;
}

void chute_mc_destroy(chute_mc *mc)
{
    if (!mc) return;
    chute_sim_destroy(mc->base);
    chute_i_mc_ensemble_free(mc);
    free(mc);
}

/* What a run refused for a run in progress says: the run owns the handle's message buffer
 * until it returns, so the refused call writes nothing and this constant stands in. */
static const char mc_busy_message[] =
    "chute_mc_run: a run of this handle is in progress (started on another thread); one run at a time per "
    "handle: wait for it to return, or use another chute_mc";

const char *chute_mc_last_error(const chute_mc *mc)
{
    if (!mc) return "chute_mc handle is NULL";
    /* acquire: the message a finished run wrote before clearing the flag is complete */
    if (atomic_load_explicit(&((chute_mc *)mc)->running, memory_order_acquire)) return mc_busy_message;
    return mc->err.msg;
}
/* Sample k of the run into every bound column. */
static void store(const chute_mc *mc, size_t k, const mc_result *r)
{
    for (int c = 0; c < MC_NCOLUMNS; c++) {
        const mc_binding *b = &mc->col[c];
        if (b->buf) b->buf[k * b->stride] = r->col[c];
    }
    if (mc->status_buf) mc->status_buf[k * mc->status_stride] = r->status;
}

/* Every bound array must hold the run's count samples. */
static int check_capacities(chute_mc *mc, size_t count)
{
    for (int c = 0; c < MC_NCOLUMNS; c++) {
        const mc_binding *b = &mc->col[c];
        if (b->buf && b->cap < count)
            return chute_i_fail(&mc->err, CHUTE_E_BUFFER,
                                "result column %s holds %zu samples (capacity), but the run has %zu", column_names[c],
                                b->cap, count);
    }
    if (mc->status_buf && mc->status_cap < count)
        return chute_i_fail(&mc->err, CHUTE_E_BUFFER,
                            "result column status holds %zu samples (capacity), but the run has %zu", mc->status_cap,
                            count);
    return CHUTE_OK;
}

/* ------------------------------------------------------------------------------------ */
/* The run                                                                                */

typedef struct mc_shared {
    chute_mc *mc;
    size_t first, n;
    atomic_size_t next;       /* next sample (0 .. n-1 of the range) to take */
    atomic_size_t finished;   /* samples run to an outcome (ok or failed) */
    atomic_size_t count[MC_NSTATUS];
    atomic_int fatal;         /* a status that stops the run (out of memory...), 0 = none */
    atomic_int fatal_worker;  /* the worker that set it, whose message the run reports */
    pthread_mutex_t lock;
    pthread_cond_t cond;
    int active;               /* workers still running, under lock */
    int inline_run;           /* 1: the calling thread runs the samples (a 1-thread run) */
    double interval;          /* inline run: seconds between progress reports */
    double next_report;       /* inline run: when the next report is due (now_s clock) */
} mc_shared;

/* Each worker keeps its own messages (no two threads write one buffer); the run picks
 * one after the join. */
typedef struct mc_worker {
    mc_shared *sh;
    int id;
    chute_sim *sim;
    mc_scratch scratch;
    size_t failed_sample;     /* its lowest-index failed sample, SIZE_MAX = none */
    chute_i_error failed_why; /* why that sample failed */
    chute_i_error fatal_why;  /* why it stopped the run */
} mc_worker;

static int stop_requested(const mc_shared *sh)
{
    return atomic_load_explicit(&sh->mc->cancel, memory_order_relaxed) != 0;
}

static double now_s(void);

/* An inline run's progress report, when one is due: a non-zero return of the callback
 * becomes a cancel, as the waiting thread of a threaded run makes it. */
static void inline_report(mc_shared *sh)
{
    chute_mc *mc = sh->mc;
    if (!mc->progress || now_s() < sh->next_report) return;
    size_t done = atomic_load_explicit(&sh->finished, memory_order_relaxed);
    if (mc->progress(mc->progress_user, done, sh->n) != 0) atomic_store(&mc->cancel, 1);
    sh->next_report = now_s() + sh->interval;
}

/* Progress callback of the workers' simulations: it records nothing and only reads the
 * flag (and, in an inline run, reports progress), so the results are those of a
 * simulation without it; non-zero stops the sample. */
static int worker_poll_cancel(void *user, double time_s, double height_m)
{
    (void)time_s;
    (void)height_m;
    mc_shared *sh = user;
    if (sh->inline_run) inline_report(sh);
    return stop_requested(sh);
}

/* A worker's samples: until the range is used up, a cancel, or a fatal status. */
static void work(mc_worker *wk)
{
    mc_shared *sh = wk->sh;
    chute_mc *mc = sh->mc;
    chute_i_error why;
    for (;;) {
        if (stop_requested(sh)) break;
        size_t k = atomic_fetch_add_explicit(&sh->next, 1, memory_order_relaxed);
        if (k >= sh->n) break;
        mc_result r;
        int rc = chute_i_mc_run_one(mc, sh->first + k, wk->sim, &wk->scratch, &r, &why);
        if (rc == CHUTE_E_CANCELLED) break;
        if (rc != CHUTE_OK) {
            /* Not the sample's fault (memory...): the whole run stops with that status. */
            int none = 0;
            wk->fatal_why = why;
            if (atomic_compare_exchange_strong(&sh->fatal, &none, rc)) atomic_store(&sh->fatal_worker, wk->id);
            atomic_store(&mc->cancel, 1);
            break;
        }
        if (r.status != CHUTE_SAMPLE_OK && k < wk->failed_sample) {
            wk->failed_sample = k;
            wk->failed_why = why;
        }
        store(mc, k, &r);
        atomic_fetch_add_explicit(&sh->count[r.status], 1, memory_order_relaxed);
        atomic_fetch_add_explicit(&sh->finished, 1, memory_order_release);
        if (sh->inline_run) inline_report(sh);
    }
}

static void *worker_main(void *arg)
{
    mc_worker *wk = arg;
    mc_shared *sh = wk->sh;
    work(wk);
    pthread_mutex_lock(&sh->lock);
    if (--sh->active == 0) pthread_cond_signal(&sh->cond);
    pthread_mutex_unlock(&sh->lock);
    return NULL;
}

static struct timespec timespec_of(double s)
{
    struct timespec ts;
    ts.tv_sec = (time_t)floor(s);
    ts.tv_nsec = (long)((s - floor(s)) * 1e9);
    if (ts.tv_nsec >= 1000000000L) ts.tv_sec += 1, ts.tv_nsec -= 1000000000L;
    if (ts.tv_nsec < 0) ts.tv_nsec = 0;
    return ts;
}

void chute_mc_cancel(chute_mc *mc)
{
    if (mc) atomic_store(&mc->cancel, 1);
}

int chute_mc_get_counts(const chute_mc *mc, size_t *finished, size_t *ok, size_t *failed)
{
    if (!mc) return CHUTE_E_INVALID_ARG;
    size_t fin = 0;
    for (int s = 0; s < MC_NSTATUS; s++)
        if (s != CHUTE_SAMPLE_NOT_RUN) fin += mc->last_count[s];
    if (finished) *finished = fin;
    if (ok) *ok = mc->last_count[CHUTE_SAMPLE_OK];
    if (failed) *failed = fin - mc->last_count[CHUTE_SAMPLE_OK];
    return CHUTE_OK;
}

int chute_mc_get_status_count(const chute_mc *mc, int sample_status, size_t *count)
{
    if (!mc || !count || sample_status < 0 || sample_status >= MC_NSTATUS) return CHUTE_E_INVALID_ARG;
    *count = mc->last_count[sample_status];
    return CHUTE_OK;
}

/* Waits for the workers, reporting progress at most every interval. */
static void wait_workers(chute_mc *mc, mc_shared *sh, mc_worker *wk, int started, int use_monotonic)
{
    double interval = mc->progress_interval > MC_MIN_REPORT_INTERVAL ? mc->progress_interval : MC_MIN_REPORT_INTERVAL;
    double next_report = now_s() + interval;
    pthread_mutex_lock(&sh->lock);
    while (sh->active > 0) {
        if (!mc->progress) {
            pthread_cond_wait(&sh->cond, &sh->lock);
            continue;
        }
        /* Wake at the next report, but at least every 20 ms, so that a monotonic-clock
         * fallback to the realtime clock cannot make us sleep through a report. */
        double t_now = now_s();
        double wait = next_report - t_now;
        if (wait > 0.02) wait = 0.02;
        if (wait > 0) {
            struct timespec ts;
            if (use_monotonic) {
                ts = timespec_of(t_now + wait);
            } else {
                struct timespec rt;
                clock_gettime(CLOCK_REALTIME, &rt);
                ts = timespec_of((double)rt.tv_sec + 1e-9 * (double)rt.tv_nsec + wait);
            }
            int e = pthread_cond_timedwait(&sh->cond, &sh->lock, &ts);
            if (e != ETIMEDOUT && e != 0) {
                /* unexpected: fall back to a short sleep */
                pthread_mutex_unlock(&sh->lock);
                nanosleep(&(struct timespec){0, 10000000L}, NULL);
                pthread_mutex_lock(&sh->lock);
            }
            continue;
        }
        pthread_mutex_unlock(&sh->lock);
        size_t done = atomic_load_explicit(&sh->finished, memory_order_acquire);
        if (mc->progress(mc->progress_user, done, sh->n) != 0) {
            /* Stop the samples in flight within a step (the workers' own poll would also
             * see the flag, a few steps later). The simulations live until the join. */
            atomic_store(&mc->cancel, 1);
            for (int k = 0; k < started; k++) chute_sim_interrupt(wk[k].sim);
        }
        next_report = now_s() + interval;
        pthread_mutex_lock(&sh->lock);
    }
    pthread_mutex_unlock(&sh->lock);
}

/* Condition variable on the monotonic clock where available: 1, 0 (realtime), -1 failed. */
static int init_cond(pthread_cond_t *cond)
{
    pthread_condattr_t ca;
    int use_monotonic = -1;
    if (pthread_condattr_init(&ca) == 0) {
        use_monotonic = pthread_condattr_setclock(&ca, CLOCK_MONOTONIC) == 0;
        if (pthread_cond_init(cond, &ca) != 0) use_monotonic = -1;
        pthread_condattr_destroy(&ca);
    }
    if (use_monotonic < 0 && pthread_cond_init(cond, NULL) == 0) use_monotonic = 0;
    return use_monotonic;
}

/* Clones of the base for the workers, each polling the cancel flag. */
static int make_workers(chute_mc *mc, mc_shared *sh, mc_worker *wk, int nthreads)
{
    int nsims = 0;
    for (; nsims < nthreads; nsims++) {
        wk[nsims].sh = sh;
        wk[nsims].id = nsims;
        wk[nsims].scratch.wind = NULL;
        wk[nsims].failed_sample = SIZE_MAX;
        char msg[CH_ERRMSG_SIZE];
        if (chute_sim_clone(mc->base, &wk[nsims].sim, msg, sizeof msg) != CHUTE_OK) break;
        /* Polling at the 6-DOF's interval would poll a model whose own steps are longer (the
         * 3-DOF one's: about a second of flight) every step: at least its table's interval. */
        double poll_s = MC_CANCEL_POLL_STEPS * mc->dt, poll_min = mc->base->ops->min_poll_s;
        if (poll_s < poll_min) poll_s = poll_min;
        if (chute_sim_set_progress(wk[nsims].sim, worker_poll_cancel, sh, poll_s) != CHUTE_OK) {
            chute_sim_destroy(wk[nsims].sim);
            break;
        }
    }
    return nsims;
}

static void free_workers(mc_worker *wk, int nsims)
{
    for (int k = 0; k < nsims; k++) {
        chute_sim_destroy(wk[k].sim);
        chute_i_mc_scratch_free(&wk[k].scratch);
    }
    free(wk);
}

/* After the workers (or the inline run) stopped: the message, the counts, the final report
 * and the run's status; frees the workers. */
static int finish_run(chute_mc *mc, mc_shared *sh, mc_worker *wk, int nsims, int started, int create_err)
{
    const size_t n = sh->n;
    /* The message: what stopped the run, else why the lowest-index failed sample failed
     * (the same sample whatever the thread count, for a run that was not cancelled). */
    int fatal = atomic_load(&sh->fatal), fw = atomic_load(&sh->fatal_worker);
    size_t lowest = SIZE_MAX;
    for (int k = 0; k < started; k++)
        if (wk[k].failed_sample < lowest) lowest = wk[k].failed_sample, mc->err = wk[k].failed_why;
    if (fatal && fw >= 0) mc->err = wk[fw].fatal_why;
    free_workers(wk, nsims);

    int cancelled = atomic_load(&mc->cancel);
    size_t finished = atomic_load(&sh->finished);
    for (int s = 0; s < MC_NSTATUS; s++) mc->last_count[s] = atomic_load(&sh->count[s]);
    mc->last_count[CHUTE_SAMPLE_NOT_RUN] = n - finished;
    if (started == 0)
        return chute_i_fail(&mc->err, CHUTE_E_THREAD, "could not start a worker thread (pthread_create: %s)",
                            strerror(create_err));

    /* The final report: always, also after a cancel (its return value no longer matters). */
    if (mc->progress) mc->progress(mc->progress_user, finished, n);
    if (fatal) return fatal;
    if (finished < n && cancelled)
        return chute_i_fail(&mc->err, CHUTE_E_CANCELLED, "run cancelled after %zu of %zu samples", finished, n);
    return CHUTE_OK;
}

static int run_range(chute_mc *mc, size_t first, size_t count)
{
    memset(mc->last_count, 0, sizeof mc->last_count);
    CH_TRY(chute_i_check_param(&mc->err, CHUTE_PARAM_MC_SAMPLES, "sample count", (double)count));
    if (first > MC_MAX_INDEX - count)
        return chute_i_fail(&mc->err, CHUTE_E_INVALID_ARG,
                            "samples %zu .. %zu + %zu - 1: sample indices must be below 2^63", first, first, count);
    CH_TRY(check_capacities(mc, count));
    const size_t n = count;
    chute_i_clear(&mc->err);
    /* A cancel request made before the run (a signal during the caller's setup) is kept:
     * the run then stops at once. The request is cleared when the run returns. */

    /* Every sample starts NOT_RUN with NaN results; workers overwrite the ones they run. */
    for (int c = 0; c < MC_NCOLUMNS; c++) {
        const mc_binding *bc = &mc->col[c];
        if (bc->buf)
            for (size_t k = 0; k < n; k++) bc->buf[k * bc->stride] = NAN;
    }
    if (mc->status_buf)
        for (size_t k = 0; k < n; k++) mc->status_buf[k * mc->status_stride] = CHUTE_SAMPLE_NOT_RUN;

    int nthreads = mc->threads > 0 ? mc->threads : chute_i_mc_online_processors();
    if ((size_t)nthreads > n) nthreads = (int)n;

    mc_shared sh;
    memset(&sh, 0, sizeof sh);
    sh.mc = mc;
    sh.first = first;
    sh.n = n;
    atomic_init(&sh.next, 0);
    atomic_init(&sh.finished, 0);
    for (int s = 0; s < MC_NSTATUS; s++) atomic_init(&sh.count[s], 0);
    atomic_init(&sh.fatal, 0);
    atomic_init(&sh.fatal_worker, -1);

    mc_worker *wk = calloc((size_t)nthreads, sizeof *wk);
    pthread_t *tid = calloc((size_t)nthreads, sizeof *tid);
    if (!wk || !tid) {
        free(wk);
        free(tid);
        return chute_i_fail(&mc->err, CHUTE_E_NOMEM, "out of memory allocating %d workers", nthreads);
    }
    int nsims = make_workers(mc, &sh, wk, nthreads);
    if (nthreads == 1 && nsims == 1) {
        /* One thread: the calling thread runs the samples (the file's comment says why). */
        sh.inline_run = 1;
        sh.interval = mc->progress_interval > MC_MIN_REPORT_INTERVAL ? mc->progress_interval
                                                                     : MC_MIN_REPORT_INTERVAL;
        sh.next_report = now_s() + sh.interval;
        work(&wk[0]);
        free(tid);
        return finish_run(mc, &sh, wk, nsims, 1, 0);
    }
    int use_monotonic = nsims > 0 ? init_cond(&sh.cond) : -1;
    if (nsims == 0 || use_monotonic < 0 || pthread_mutex_init(&sh.lock, NULL) != 0) {
        if (use_monotonic >= 0) pthread_cond_destroy(&sh.cond);
        free_workers(wk, nsims);
        free(tid);
        if (nsims == 0)
            return chute_i_fail(&mc->err, CHUTE_E_NOMEM, "out of memory copying the base simulation for a worker");
        return chute_i_fail(&mc->err, CHUTE_E_THREAD, "could not initialise the run's mutex or condition variable");
    }

    /* Start the workers; run with those that started if some could not. */
    int started = 0, create_err = 0;
    pthread_mutex_lock(&sh.lock);
    for (int k = 0; k < nsims; k++) {
        sh.active++;
        int e = pthread_create(&tid[started], NULL, worker_main, &wk[k]);
        if (e != 0) {
            sh.active--;
            create_err = e;
            break;
        }
        started++;
    }
    pthread_mutex_unlock(&sh.lock);

    if (started > 0) {
        wait_workers(mc, &sh, wk, started, use_monotonic);
        for (int k = 0; k < started; k++) pthread_join(tid[k], NULL);
    }
    free(tid);
    pthread_cond_destroy(&sh.cond);
    pthread_mutex_destroy(&sh.lock);
    return finish_run(mc, &sh, wk, nsims, started, create_err);
}

/* One run at a time per handle: the flag is taken before anything of the handle is touched
 * (the message included), so a refused call changes nothing the run in progress uses. */
int chute_i_mc_claim(chute_mc *mc)
{
    int idle = 0;
    if (!atomic_compare_exchange_strong_explicit(&mc->running, &idle, 1, memory_order_acquire,
                                                 memory_order_relaxed))
        return CHUTE_E_STATE;
    return CHUTE_OK;
}

void chute_i_mc_release(chute_mc *mc) { atomic_store_explicit(&mc->running, 0, memory_order_release); }

int chute_i_mc_run_range_held(chute_mc *mc, size_t first, size_t count)
{
    chute_i_clear(&mc->err);
    int rc = run_range(mc, first, count);
    /* Not sticky: a request made before or during this run ends with it, whatever the outcome. */
    atomic_store(&mc->cancel, 0);
    return rc;
}

static int run_exclusive(chute_mc *mc, int whole, size_t first, size_t count)
{
    if (!mc) return CHUTE_E_INVALID_ARG;
    if (chute_i_mc_claim(mc) != CHUTE_OK) return CHUTE_E_STATE;
    int rc = chute_i_mc_run_range_held(mc, whole ? 0 : first, whole ? mc->samples : count);
    chute_i_mc_release(mc);
    return rc;
}

int chute_mc_run_range(chute_mc *mc, size_t first, size_t count) { return run_exclusive(mc, 0, first, count); }

int chute_mc_run(chute_mc *mc) { return run_exclusive(mc, 1, 0, 0); }
