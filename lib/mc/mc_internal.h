/*
 * The Monte Carlo handle, shared by mc.c (settings, result columns, the threaded run) and
 * mc_sample.c (one sample: its random inputs, its wind, its initial state, its outcome) and
 * mc_step.c (the step control's settings).
 * Not installed.
 */
#ifndef CHUTE_MC_INTERNAL_H
#define CHUTE_MC_INTERNAL_H
#include <stdatomic.h>
#include "internal.h"
#include "table.h"

/* Sizes of this library's enumerations (the public headers give them at run time only:
 * chute_mc_input_count() etc. return these). */
#define MC_NINPUTS (CHUTE_INPUT_WIND_VERTICAL + 1)
#define MC_NCOLUMNS (CHUTE_MC_LAND_LON + 1)
#define MC_NSTATUS (CHUTE_SAMPLE_OFF_TERRAIN + 1)

/* Sample i uses the generator streams 2 i and 2 i + 1, which must not wrap around 2^64. */
#define MC_MAX_INDEX ((size_t)1 << 63)

typedef struct mc_input {
    int dist;
    double a, b;
} mc_input;

/* A body's state as the chute_sim_get/set_*_state functions exchange it. */
typedef struct mc_body {
    double pos[3], quat[4], vel[3], omega[3];
} mc_body;

/* A caller array bound to a result column: sample k of a run goes to buf[k * stride]. */
typedef struct mc_binding {
    double *buf;    /* NULL: not bound */
    size_t cap, stride;
} mc_binding;

struct chute_mc {
    chute_i_error err;
    chute_sim *base;          /* own copy, with the run's wind (or calm) installed */
    int has_wind;
    int has_canopy;
    size_t samples;
    uint64_t seed;
    int threads;              /* 0 = online processors */
    double dt, t_max;
    int auto_step, retries;   /* step control (1.1): the auto step per sample, halvings on divergence */
    chute_mc_progress_fn progress;
    void *progress_user;
    double progress_interval;
    chute_mc_wind_hook_fn hook;
    void *hook_user;
    mc_input inputs[MC_NINPUTS];
    double base_value[MC_NINPUTS];
    /* Initial state of the base, restored for every sample. */
    mc_body base_canopy, base_payload;
    double base_confluence[3];
    double base_confluence_vel[3];  /* a confluence point with mass: its velocity */
    double base_time;
    mc_binding col[MC_NCOLUMNS];
    int32_t *status_buf;
    size_t status_cap, status_stride;
    atomic_int cancel;
    atomic_int running;       /* a chute_mc_run / _run_range is in progress: a second one is refused */
    size_t last_count[MC_NSTATUS];  /* samples of the last run per status */
    /* Wind ensemble (mc_ensemble.c): member tables (x = altitude; east, north) and the
     * cumulative weights; nmembers = 0 without one. */
    size_t nmembers;
    chute_i_table *members;
    double *member_cum;
    /* Per-group seeds (1.2, mc_seeds.c; pick-freeze sensitivity): input k is drawn from
     * input_seed[k] when input_seed_set[k], the wind (gusts and ensemble member) from
     * wind_seed when wind_seed_set; otherwise from seed. calloc: none set. */
    uint64_t input_seed[MC_NINPUTS];
    unsigned char input_seed_set[MC_NINPUTS];
    uint64_t wind_seed;
    int wind_seed_set;
};

/* The seed input k of a sample is drawn from, and the seed of its wind (mc_seeds.c). */
static inline uint64_t chute_i_mc_input_seed(const chute_mc *mc, int k)
{
    return mc->input_seed_set[k] ? mc->input_seed[k] : mc->seed;
}
static inline uint64_t chute_i_mc_wind_seed(const chute_mc *mc) { return mc->wind_seed_set ? mc->wind_seed : mc->seed; }

/* One sample's outputs: the result columns, in chute_mc_column order, and its status. */
typedef struct mc_result {
    double col[MC_NCOLUMNS];
    int32_t status;
} mc_result;

/* What one caller of chute_i_mc_run_one keeps between samples (one per worker). */
typedef struct mc_scratch {
    chute_wind *wind;   /* the sample's wind when it is built outside the simulation */
} mc_scratch;

extern const char *const chute_i_mc_input_names[MC_NINPUTS];

/* Values of every input of sample i (base values where not varied). */
/* Processors online, at most the mc.threads bound (the default thread count). */
int chute_i_mc_online_processors(void);
void chute_i_mc_draw_inputs(const chute_mc *mc, size_t i, double v[MC_NINPUTS]);

/*
 * Prepares sample i on sim (a clone of mc->base, fresh or used by earlier samples) and
 * runs it. Returns CHUTE_OK when the sample has an outcome, in r->status (ok or one of the
 * failure classes; *why says why it failed), CHUTE_E_CANCELLED when its run was stopped
 * (r->status NOT_RUN), or another status when the sample could not be attempted at all
 * (out of memory, a step count above the simulation's limit...; *why says why).
 */
int chute_i_mc_run_one(const chute_mc *mc, size_t i, chute_sim *sim, mc_scratch *scratch, mc_result *r,
                       chute_i_error *why);
/*
 * Turns sim into sample i, ready to run. CHUTE_OK; or the failure with *why set and
 * *sample_status the class it gives the sample (INVALID_INPUT, CALLBACK_FAILED, or NOT_RUN
 * for a failure that is not the sample's own, such as running out of memory).
 */
int chute_i_mc_prepare(const chute_mc *mc, size_t i, chute_sim *sim, mc_scratch *scratch, int32_t *sample_status,
                       chute_i_error *why);
void chute_i_mc_scratch_free(mc_scratch *scratch);
/*
 * The one-run-at-a-time flag of chute_mc_run, for a caller that runs several ranges as one
 * run (chute_mc_run_until): claim it first (CHUTE_E_STATE, nothing touched, when a run is in
 * progress), run each range by chute_i_mc_run_range_held (chute_mc_run_range without the
 * flag: clears the message, runs, ends a cancel request), release it last.
 */
int chute_i_mc_claim(chute_mc *mc);
void chute_i_mc_release(chute_mc *mc);
int chute_i_mc_run_range_held(chute_mc *mc, size_t first, size_t count);
/* mc_ensemble.c: the member of sample i (nmembers > 0), and the handle's ensemble freed. */
size_t chute_i_mc_member(const chute_mc *mc, size_t i);
void chute_i_mc_ensemble_free(chute_mc *mc);
#endif
