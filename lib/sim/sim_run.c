/*
 * What watches a run, for both models' runs (sim_dispatch.c runs the 6-DOF model,
 * pointmass.c the 3-DOF one): trajectory recording (a callback, a caller buffer), the
 * progress callback, the interrupt flag, and the landing's results.
 *
 * Each watcher has its own interval, rounded to whole steps (at least one). The recorder and
 * the buffer get a row at the start, every interval and at the landing; the progress
 * callback every interval and once when the run ends by landing or at the time limit (its
 * answer to that last call no longer matters). chute_sim_get_recorded_rows counts the
 * buffer's rows when a buffer is set, else the recorder's. The interrupt flag is read once
 * per step, before it: an interrupted run stops with the state at a step's end.
 *
 * Calls: stages.c (the stage column of a row), inflation.c (the area column). Called by the
 * runs (sim_dispatch.c, pointmass.c).
 */
#include <stdio.h>
#include <string.h>
#include "sim_internal.h"
#include "vec3.h"

#define SIM_CHECK(s) do { if (!(s)) return CHUTE_E_INVALID_ARG; chute_i_clear(&(s)->err); } while (0)

/* One lock-free store: async-signal-safe, and it may come from any thread. */
_Static_assert(ATOMIC_INT_LOCK_FREE == 2, "chute_sim_interrupt needs a lock-free atomic_int");

void chute_sim_interrupt(chute_sim *s)
{
    if (s) atomic_store_explicit(&s->interrupt, 1, memory_order_relaxed);
}

int chute_sim_set_progress(chute_sim *s, chute_sim_progress_fn fn, void *user, double interval)
{
    SIM_CHECK(s);
    if (fn) CH_TRY(chute_i_check_positive(&s->err, "progress interval_s", interval));
    s->prog_fn = fn;
    s->prog_user = user;
    if (fn) s->prog_interval = interval;
    return CHUTE_OK;
}

int chute_sim_set_recorder(chute_sim *s, double interval, chute_record_fn fn, void *user)
{
    SIM_CHECK(s);
    if (fn) CH_TRY(chute_i_check_positive(&s->err, "record interval_s", interval));
    s->rec_fn = fn;
    s->rec_user = user;
    if (fn) s->rec_interval = interval;
    return CHUTE_OK;
}

int chute_sim_record_into(chute_sim *s, double interval, double *buffer, size_t capacity_rows, size_t stride)
{
    SIM_CHECK(s);
    if (buffer) {
        CH_TRY(chute_i_check_positive(&s->err, "record interval_s", interval));
        if (stride < 1)
            return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG, "record stride must be at least 1 double, got %zu",
                                stride);
        if (capacity_rows > SIZE_MAX / stride)
            return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                                "record capacity of %zu rows of %zu doubles does not fit in memory", capacity_rows,
                                stride);
    }
    s->buf = buffer;
    s->buf_cap = buffer ? capacity_rows : 0;
    s->buf_stride = buffer ? stride : 0;
    if (buffer) s->buf_interval = interval;
    return CHUTE_OK;
}

int chute_sim_get_recorded_rows(const chute_sim *s, size_t *rows)
{
    if (!s || !rows) return CHUTE_E_INVALID_ARG;
    *rows = s->rec_rows;
    return CHUTE_OK;
}

/* The ground at the landing just recorded (s->land_pos). */
int chute_i_sim_landing_ground(chute_sim *s)
{
    chute_i_geo_landed(s);
    s->land_ground[0] = s->ground;
    s->land_ground[1] = s->land_ground[2] = 0.0;
    if (!s->terrain) return CHUTE_OK;
    double h, grad[2];
    double la, lo;
    chute_i_geo_at(s, s->land_pos[0], s->land_pos[1], &la, &lo);
    CH_TRY(chute_i_terrain_eval_geo(s->terrain, &s->err, s->land_pos[0], s->land_pos[1], la, lo, &h, grad, NULL));
    s->land_ground[0] = h;
    s->land_ground[1] = grad[0];
    s->land_ground[2] = grad[1];
    return CHUTE_OK;
}

int chute_sim_get_landing_ground(const chute_sim *s, double *height_m, double gradient[2], double *slope_deg)
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (!s->landed) return CHUTE_E_STATE;
    if (height_m) *height_m = s->land_ground[0];
    if (gradient) gradient[0] = s->land_ground[1], gradient[1] = s->land_ground[2];
    if (slope_deg)
        *slope_deg = atan(hypot(s->land_ground[1], s->land_ground[2])) * (180.0 / 3.14159265358979323846);
    return CHUTE_OK;
}

int chute_sim_get_landing(const chute_sim *s, double *t, double pos[3], double vel[3])
{
    if (!s) return CHUTE_E_INVALID_ARG;
    if (!s->landed) return CHUTE_E_STATE;
    if (t) *t = s->land_t;
    if (pos) v3_copy(pos, s->land_pos);
    if (vel) v3_copy(vel, s->land_vel);
    return CHUTE_OK;
}

/* ---------------------------------------------------------------- recording */

static void fill_row(const chute_sim *s, double *row)
{
    memset(row, 0, CH_REC_COLUMNS * sizeof *row);
    row[CHUTE_REC_TIME] = s->t;
    memcpy(row + CHUTE_REC_PAYLOAD_X, s->y, 3 * sizeof *row);
    memcpy(row + CHUTE_REC_PAYLOAD_VX, s->y + 3, 3 * sizeof *row);
    if (s->canopy) {
        memcpy(row + CHUTE_REC_CANOPY_X, s->y + s->oc, 3 * sizeof *row);
        memcpy(row + CHUTE_REC_CANOPY_VX, s->y + s->oc + 3, 3 * sizeof *row);
    }
    row[CHUTE_REC_CANOPY_ALPHA_DEG] = s->alpha_deg;
    memcpy(row + CHUTE_REC_CONFLUENCE_X, s->node, 3 * sizeof *row);
    row[CHUTE_REC_RISER_TENSION] = s->tension[s->nlines - 1];
    row[CHUTE_REC_WIND_X] = s->wind_payload[0];
    row[CHUTE_REC_WIND_Y] = s->wind_payload[1];
    row[CHUTE_REC_STAGE] = chute_i_stages_fired(s);
    row[CHUTE_REC_AREA_FRACTION] = chute_i_area_fraction(s, s->t);
}

/* A row of the current state to the buffer and/or the callback (each when set and due). */
int chute_i_sim_record(chute_sim *s, int to_buf, int to_fn)
{
    to_buf = to_buf && s->buf;
    to_fn = to_fn && s->rec_fn;
    if (!to_buf && !to_fn) return CHUTE_OK;
    double row[CH_REC_COLUMNS];
    fill_row(s, row);
    if (to_buf) {
        if (s->buf_rows < s->buf_cap) {
            size_t ncol = s->buf_stride < CH_REC_COLUMNS ? s->buf_stride : CH_REC_COLUMNS;
            memcpy(s->buf + s->buf_rows * s->buf_stride, row, ncol * sizeof *row);
        }
        s->buf_rows++;
    }
    if (to_fn) s->fn_rows++;
    s->rec_rows = s->buf ? s->buf_rows : s->fn_rows;
    if (to_fn && s->rec_fn(s->rec_user, row, CH_REC_COLUMNS) != 0)
        return chute_i_fail(&s->err, CHUTE_E_CANCELLED, "the trajectory recorder asked to stop at t = %.6g s", s->t);
    return CHUTE_OK;
}

int chute_i_sim_interrupted(chute_sim *s)
{
    if (!atomic_load_explicit(&s->interrupt, memory_order_relaxed)) return 0;
    chute_i_fail(&s->err, CHUTE_E_CANCELLED, "interrupted (chute_sim_interrupt) at t = %.6g s", s->t);
    return 1;
}

int chute_i_sim_progress(chute_sim *s)
{
    if (s->prog_fn && s->prog_fn(s->prog_user, s->t, s->y[2] - s->ground) != 0)
        return chute_i_fail(&s->err, CHUTE_E_CANCELLED, "the progress callback asked to stop at t = %.6g s", s->t);
    return CHUTE_OK;
}

int chute_i_sim_run_start(chute_sim *s)
{
    s->landed = 0;
    s->buf_rows = s->fn_rows = s->rec_rows = 0;
    return chute_i_sim_interrupted(s) ? CHUTE_E_CANCELLED : CHUTE_OK;
}
