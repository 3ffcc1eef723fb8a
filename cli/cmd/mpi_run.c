/* `chute mc` over MPI ranks: see mpi_run.h. */
#include "mpi_run.h"
#include <mpi.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include "args.h"
#include "fingerprint.h"
#include "interrupt.h"
#include "progress.h"
#include "run_scale.h"

enum { TAG_HELLO = 1, TAG_DATA = 2, TAG_WORK = 3 };
#define NCOL 19 /* the result columns, in chute_mc_column order */

/* The columns of a block, as sent: first, count, then count rows of 11 doubles, then count int32 statuses. */
typedef struct block_msg { uint64_t first, count; } block_msg;

static mc_mpi_ops ops;

/*
 * Waiting without spinning: Open MPI's blocking calls poll at full speed, which on a node
 * whose cores run the samples (or an oversubscribed one) takes a core from the rank's own
 * workers. Waits here test, then sleep 0.5 ms.
 */
static void nap(void) { nanosleep(&(struct timespec){0, 500000L}, NULL); }
static void wait_request(MPI_Request *rq)
{
    int done = 0;
    for (;;) {
        MPI_Test(rq, &done, MPI_STATUS_IGNORE);
        if (done) return;
        nap();
    }
}
static void probe_any(MPI_Status *st)
{
    int flag = 0;
    for (;;) {
        MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, st);
        if (flag) return;
        nap();
    }
}

static double *col_of(mc_results *r, int c)
{
    double *const cols[NCOL] = {r->x, r->y, r->t, r->speed, r->alpha, r->step, r->t_drogue, r->t_deploy,
                                r->t_ls, r->t_full, r->riser, r->g_load, r->t_g_load, r->q_max, r->riser_err,
                                r->land_z, r->land_slope, r->lat, r->lon};
    return cols[c];
}

/* ------------------------------------------------------------------ rank 0 */

typedef struct queue {
    const mcexec_plan *p;
    size_t next, end, block;
    int stop;                  /* no more blocks (done, or interrupted) */
} queue;

static int queue_next(queue *q, size_t *from, size_t *n)
{
    if (q->stop || interrupt_requested()) return 0;
    const unsigned char *skip = q->p->skip;
    while (q->next < q->end && skip && skip[q->next]) q->next++;
    if (q->next >= q->end) return 0;
    size_t k = 0;
    while (q->next + k < q->end && k < q->block && !(skip && skip[q->next + k])) k++;
    *from = q->next, *n = k;
    q->next += k;
    return 1;
}

typedef struct master {
    chute_mc *mc;
    mc_results *r;
    const mcexec_plan *p;
    queue q;
    const char *fp;
    int *stopped;              /* per rank: told to stop */
    int active;                /* workers not yet told to stop */
    unsigned char *buf;
    size_t bufsize;
    progress prog;
    size_t done, total, own_before;
    int failed;                /* a sink failed, a fingerprint differed */
    size_t *ran, blocks;       /* samples run by each rank, blocks handed out */
    double serve_s;            /* rank 0's time receiving and storing the others' blocks */
} master;

static void assign(master *m, int dest)
{
    block_msg b = {0, 0};
    size_t from, n;
    if (queue_next(&m->q, &from, &n)) b.first = m->p->base + from, b.count = n; /* sample indices on the wire */
    if (b.count) m->blocks++;
    if (b.count == 0) {
        m->stopped[dest] = 1;
        m->active--;
    }
    MPI_Send(&b, 2, MPI_UINT64_T, dest, TAG_WORK, MPI_COMM_WORLD);
}

/* One message from a worker: its fingerprint, or a finished block (then the next block). */
static void serve_one(master *m, MPI_Status *st);
static void serve(master *m, MPI_Status *st)
{
    double t0 = now_s();
    serve_one(m, st);
    m->serve_s += now_s() - t0;
}

static void serve_one(master *m, MPI_Status *st)
{
    int len = 0;
    MPI_Get_count(st, MPI_BYTE, &len);
    if ((size_t)len > m->bufsize) {
        unsigned char *nb = realloc(m->buf, (size_t)len);
        if (!nb) {
            fprintf(stderr, "chute mc: out of memory receiving a block from rank %d\n", st->MPI_SOURCE);
            MPI_Abort(MPI_COMM_WORLD, EXIT_RUN_FAILED);
        }
        m->buf = nb, m->bufsize = (size_t)len;
    }
    MPI_Recv(m->buf, len, MPI_BYTE, st->MPI_SOURCE, st->MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (st->MPI_TAG == TAG_HELLO) {
        if (len == 0) {
            m->failed = 1; /* the rank stopped before its run and said why */
            m->q.stop = 1;
        } else if (m->fp[0] && (len != FINGERPRINT_HEX || memcmp(m->buf, m->fp, FINGERPRINT_HEX) != 0)) {
            fprintf(stderr, "chute mc: rank %d has another run than rank 0 (fingerprint %.32s, rank 0's %s): "
                            "the same config, data files and chute on every node?\n",
                    st->MPI_SOURCE, (const char *)m->buf, m->fp);
            m->failed = 1;
            m->q.stop = 1;
        }
        assign(m, st->MPI_SOURCE);
        return;
    }
    block_msg b;
    memcpy(&b, m->buf, sizeof b);
    size_t from = (size_t)b.first - m->p->base, n = (size_t)b.count;
    if (b.first < m->p->base || from > m->r->n || n > m->r->n - from) {
        fprintf(stderr, "chute mc: rank %d sent samples outside the run\n", st->MPI_SOURCE);
        MPI_Abort(MPI_COMM_WORLD, EXIT_RUN_FAILED);
    }
    const unsigned char *p = m->buf + sizeof b;
    for (size_t k = 0; k < n; k++)
        for (int c = 0; c < NCOL; c++) memcpy(&col_of(m->r, c)[from + k], p + (k * NCOL + (size_t)c) * sizeof(double), sizeof(double));
    memcpy(&m->r->status[from], p + n * NCOL * sizeof(double), n * sizeof(int32_t));
    if (!m->failed && m->p->sink && m->p->sink(m->p->sink_user, m->r, from, n) != 0) m->failed = 1, m->q.stop = 1;
    m->done += n;
    if (m->ran) m->ran[st->MPI_SOURCE] += n;
    assign(m, st->MPI_SOURCE);
}

static void serve_pending(master *m)
{
    for (;;) {
        int flag = 0;
        MPI_Status st;
        MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
        if (!flag) return;
        serve(m, &st);
    }
}

/* Rank 0's progress callback: serve the workers, draw the bar. */
static int master_poll(void *user, size_t done, size_t total)
{
    (void)total;
    master *m = user;
    serve_pending(m);
    progress_update(&m->prog, m->done + m->own_before + done, m->total);
    return 0;
}

static master *the_master; /* for release() after an early error */

static int run_plan(chute_mc *mc, mc_results *r, const mcexec_plan *p, int quiet, const char *fp)
{
    master m;
    memset(&m, 0, sizeof m);
    m.mc = mc, m.r = r, m.p = p, m.fp = fp;
    int threads = 1;
    chute_mc_get_effective_threads(mc, &threads);
    /* About 50 blocks a rank: late ranks still find work, and a block's message is small beside its run. */
    size_t block = p->count / (50 * (size_t)ops.size) + 1;
    if (block < 4 * (size_t)threads) block = 4 * (size_t)threads;
    if (block > 16384) block = 16384;
    m.q = (queue){p, p->from, p->from + p->count, p->block ? p->block : block, 0};
    m.stopped = calloc((size_t)ops.size, sizeof *m.stopped);
    m.ran = calloc((size_t)ops.size, sizeof *m.ran);
    if (!m.stopped || !m.ran) MPI_Abort(MPI_COMM_WORLD, EXIT_RUN_FAILED);
    m.active = ops.size - 1;
    for (size_t i = p->from; i < p->from + p->count; i++) m.total += !(p->skip && p->skip[i]);
    progress_init(&m.prog, quiet, "mc ");
    the_master = &m;
    chute_mc_set_progress(mc, master_poll, &m, 0.005);
    interrupt_install();
    interrupt_watch(mc);
    double t0 = now_s();
    int rc = CHUTE_OK;
    size_t from, n;
    /* Rank 0's own blocks, from the same queue, serving the others in between. */
    while (rc == CHUTE_OK && queue_next(&m.q, &from, &n)) {
        if (results_bind_range(r, mc, from, n) != 0) {
            rc = CHUTE_E_INVALID_ARG;
            break;
        }
        rc = chute_mc_run_range(mc, p->base + from, n);
        if (rc != CHUTE_OK && rc != CHUTE_E_CANCELLED) {
            fprintf(stderr, "chute: the Monte Carlo run failed: %s\n", chute_mc_last_error(mc));
            break;
        }
        if (p->sink && p->sink(p->sink_user, r, from, n) != 0) m.failed = 1, m.q.stop = 1;
        m.own_before += n;
        m.ran[0] += n, m.blocks++;
        serve_pending(&m);
    }
    if (rc != CHUTE_OK) m.q.stop = 1;
    /* The queue is empty: collect the blocks in flight, telling each worker to stop. */
    while (m.active > 0) {
        MPI_Status st;
        probe_any(&st);
        serve(&m, &st);
    }
    r->wall_s = now_s() - t0;
    interrupt_watch(NULL);
    progress_finish(&m.prog);
    chute_mc_set_progress(mc, NULL, NULL, 0.2);
    if (rc == CHUTE_OK && interrupt_requested()) rc = CHUTE_E_CANCELLED;
    r->cancelled = rc == CHUTE_E_CANCELLED;
    results_count_status(r);
    /* Who ran what (the queue is dynamic: the split depends on the ranks' speeds). */
    printf("chute mc: %d MPI ranks x %d thread%s, %zu blocks; samples run by rank", ops.size, threads,
           threads == 1 ? "" : "s", m.blocks);
    size_t others = m.done;
    for (int k = 0; k < ops.size; k++) printf(" %d: %zu%s", k, m.ran[k], k + 1 < ops.size ? "," : "");
    printf("; gathering them took rank 0 %.2f us a sample\n", others ? 1e6 * m.serve_s / (double)others : 0.0);
    free(m.ran);
    free(m.stopped);
    free(m.buf);
    the_master = NULL;
    ops.run_plan = NULL; /* the workers are released: once a run */
    return m.failed ? -1 : rc;
}

/* ------------------------------------------------------------------ the other ranks */

static int work(chute_mc *mc, const char *fp)
{
    MPI_Send(fp, FINGERPRINT_HEX, MPI_BYTE, 0, TAG_HELLO, MPI_COMM_WORLD);
    unsigned char *buf = NULL;
    size_t cap = 0;
    double *rows = NULL;
    int32_t *status = NULL;
    int rc = CHUTE_OK;
    interrupt_install();
    interrupt_watch(mc);
    for (;;) {
        block_msg b;
        MPI_Request rq;
        MPI_Irecv(&b, 2, MPI_UINT64_T, 0, TAG_WORK, MPI_COMM_WORLD, &rq);
        wait_request(&rq);
        if (b.count == 0) break;
        size_t n = (size_t)b.count, size = sizeof b + n * (NCOL * sizeof(double) + sizeof(int32_t));
        if (size > cap) {
            free(buf);
            buf = malloc(size);
            cap = size;
            if (!buf) {
                fprintf(stderr, "chute mc: out of memory for a block of %zu samples\n", n);
                MPI_Abort(MPI_COMM_WORLD, EXIT_RUN_FAILED);
            }
        }
        memcpy(buf, &b, sizeof b);
        rows = (double *)(void *)(buf + sizeof b); /* sizeof b = 16: doubles stay aligned */
        status = (int32_t *)(void *)(buf + sizeof b + n * NCOL * sizeof(double));
        /* Row-major in the message: column c of sample k at rows[k * NCOL + c] (bound with stride NCOL). */
        for (int c = 0; c < NCOL && rc == CHUTE_OK; c++)
            rc = chute_mc_bind_column(mc, c, rows + c, n, NCOL);
        if (rc == CHUTE_OK) rc = chute_mc_bind_status(mc, status, n, 1);
        if (rc == CHUTE_OK) rc = chute_mc_run_range(mc, (size_t)b.first, n);
        if (rc != CHUTE_OK && rc != CHUTE_E_CANCELLED) {
            fprintf(stderr, "chute mc: rank %d: the Monte Carlo run failed: %s\n", ops.rank, chute_mc_last_error(mc));
            MPI_Abort(MPI_COMM_WORLD, EXIT_RUN_FAILED);
        }
        MPI_Send(buf, (int)size, MPI_BYTE, 0, TAG_DATA, MPI_COMM_WORLD);
    }
    interrupt_watch(NULL);
    free(buf);
    return rc;
}

/* Rank 0: any worker still waiting (rank 0 stopped before its run) is told to stop. */
static void release(void)
{
    if (ops.rank != 0 || !ops.run_plan) return;
    mc_results none;
    memset(&none, 0, sizeof none);
    mcexec_plan p;
    memset(&p, 0, sizeof p);
    master m;
    memset(&m, 0, sizeof m);
    m.p = &p, m.r = &none, m.fp = "";
    m.q.stop = 1;
    m.stopped = calloc((size_t)ops.size, sizeof *m.stopped);
    m.active = ops.size - 1;
    while (m.active > 0) {
        MPI_Status st;
        probe_any(&st);
        serve(&m, &st);
    }
    free(m.stopped);
    free(m.buf);
    ops.run_plan = NULL;
}

static int entered; /* this rank reached mc_run_scaled (else it stopped earlier: a config error) */
static void enter(void) { entered = 1; }

static int share_exit(int code)
{
    release();
    int c = code;
    MPI_Request rq;
    MPI_Ibcast(&c, 1, MPI_INT, 0, MPI_COMM_WORLD, &rq);
    wait_request(&rq);
    return ops.rank == 0 ? code : c;
}

int mpi_main(int argc, char **argv, int (*command)(int, char **))
{
    int provided = 0;
    if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
        fprintf(stderr, "chute: MPI_Init_thread failed\n");
        return EXIT_RUN_FAILED;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &ops.rank);
    MPI_Comm_size(MPI_COMM_WORLD, &ops.size);
    ops.run_plan = run_plan;
    ops.work = work;
    ops.share_exit = share_exit;
    ops.enter = enter;
    mc_mpi = &ops;
    int code;
    if (provided < MPI_THREAD_FUNNELED) {
        if (ops.rank == 0) fprintf(stderr, "chute: this MPI library gives no MPI_THREAD_FUNNELED support\n");
        code = EXIT_RUN_FAILED;
    } else {
        code = command(argc, argv);
        if (!entered) {
            /* Stopped before the run (the same bad config on every rank, or a file missing on one
             * node): still one message to rank 0 and the one exit broadcast, so that no rank waits. */
            if (ops.rank != 0) {
                block_msg b;
                MPI_Send("", 0, MPI_BYTE, 0, TAG_HELLO, MPI_COMM_WORLD);
                MPI_Recv(&b, 2, MPI_UINT64_T, 0, TAG_WORK, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            }
            code = share_exit(code);
        }
    }
    mc_mpi = NULL;
    MPI_Finalize();
    return code;
}
