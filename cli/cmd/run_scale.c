/* Sharded, checkpointed and MPI runs of `chute mc`: see run_scale.h. */
#include "terrain_cfg.h"
#include "run_scale.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "checkpoint.h"
#include "fingerprint.h"
#include "interrupt.h"
#include "limits.h"
#include "mpi_env.h"
#include "shard.h"
#include "stability.h"

const mc_mpi_ops *mc_mpi = NULL;

void mc_fill_header(shard_header *h, const cli_config *cfg, const cli_opts *o, const char *fp, size_t first,
                    size_t count)
{
    memset(h, 0, sizeof *h);
    /* The --set options, so that chute merge applies them again and a resume is compared with them. */
    h->nsets = o->nsets;
    h->sets = o->sets; /* borrowed, as the config's path */
    snprintf(h->fingerprint, sizeof h->fingerprint, "%s", fp);
    snprintf(h->library, sizeof h->library, "%s", chute_version());
    h->config = cfg->path; /* borrowed: never freed here */
    h->samples = cfg->samples;
    h->seed = cfg->seed;
    h->first = first;
    h->count = count;
    h->columns = 19; /* shard.c's SHARD_NCOL: every result column */
    h->extra_columns = mc_extra_columns(cfg);
}

/* The shard's one file, through the output directory's atomic set. */
static int write_shard(const char *dir, const shard_header *h, const mc_results *r, const char *name)
{
    const char *set[] = {name, NULL};
    out_dir d;
    memset(&d, 0, sizeof d);
    if (out_dir_open(&d, dir, set) != 0) return -1;
    out_file of;
    FILE *f = out_begin(&d, &of, name);
    int rc = -1;
    if (f) {
        if (shard_write_header(f, h) != 0 || shard_write_records(f, r, h->first, 0, r->n) != 0) d.write_failed = 1;
        rc = out_end(&d, &of);
    }
    if (out_commit(&d) != 0) rc = -1;
    out_dir_close(&d);
    return rc;
}

int mc_run_scaled(const cli_opts *o, cli_config *cfg, cli_model *m, const char *dir)
{
    if (mpi_env_size() > 1 && !mc_mpi) {
        /* main() says it before any command runs; kept for a caller of cmd_mc that did not. */
        fprintf(stderr, "chute mc: started by an MPI launcher, but this chute was built without MPI\n");
        return EXIT_USAGE;
    }
    if (mc_mpi) mc_mpi->enter();
    int rank = mc_mpi ? mc_mpi->rank : 0;
    char fp[FINGERPRINT_HEX];
    if (fingerprint_compute(cfg, m->mc, fp) != 0) return EXIT_RUN_FAILED;
    if (rank != 0) {
        /* A worker: blocks of samples from rank 0 until it says stop; rank 0 writes everything. */
        int rc = mc_mpi->work(m->mc, fp);
        return mc_mpi->share_exit(rc == CHUTE_OK || rc == CHUTE_E_CANCELLED ? EXIT_OK : EXIT_RUN_FAILED);
    }
    int exit_code = EXIT_USAGE;
    size_t first = 0, count = cfg->samples;
    if (o->has_shard) shard_range(cfg->samples, o->shard_k, o->shard_n, &first, &count);
    size_t base = o->has_shard ? first : 0; /* r holds the shard's samples only */
    cli_config sized = *cfg;                /* the memory check is of the arrays this run takes */
    sized.samples = count;
    mc_results r;
    memset(&r, 0, sizeof r);
    unsigned char *done = NULL;
    checkpoint ck = {NULL, NULL, 0, 0, 0};
    out_dir d;
    memset(&d, 0, sizeof d);
    if (limit_check_memory(&sized, (double)RESULTS_BYTES_PER_SAMPLE + 1, o->memory_limit) != 0) goto done;
    exit_code = EXIT_RUN_FAILED;
    if (interrupt_before_run("mc")) goto done;
    if (results_alloc(&r, count) != 0 || !(done = calloc(count ? count : 1, 1))) {
        if (done == NULL && r.x) fprintf(stderr, "chute: out of memory for %zu samples\n", count);
        interrupt_before_run("mc");
        goto done;
    }
    r.extra_columns = mc_extra_columns(cfg);
    r.terrain_columns = terrain_cfg_active(cfg);
    shard_header h;
    mc_fill_header(&h, cfg, o, fp, first, count);
    size_t loaded = 0;
    if (o->checkpoint) {
        int usage = 0;
        if (checkpoint_open(&ck, o->checkpoint, o->resume, &h, &r, base, done, &loaded, &usage) != 0) {
            exit_code = usage ? EXIT_USAGE : EXIT_RUN_FAILED;
            goto done;
        }
        if (o->resume && loaded)
            fprintf(stderr, "chute mc: resuming from %s: %zu of %zu samples already done\n", o->checkpoint, loaded,
                    count);
        r.resumed = loaded;
    }
    /* The whole run's outputs: the directory is opened before the run, as a plain run does. */
    if (!o->has_shard && (interrupt_before_run("mc") || mc_open_outputs(&d, dir) != 0)) goto done;

    mcexec_plan plan = {base, 0, count, done, 0, o->checkpoint ? checkpoint_sink : NULL, &ck};
    int run_rc = mc_mpi ? mc_mpi->run_plan(m->mc, &r, &plan, o->quiet, fp)
                        : mcexec_run_plan(m->mc, &r, &plan, o->quiet, "mc ");
    if (run_rc != CHUTE_OK && run_rc != CHUTE_E_CANCELLED) goto done;
    int threads = 0;
    chute_mc_get_effective_threads(m->mc, &threads);
    if (o->has_shard) {
        if (r.cancelled) {
            fprintf(stderr, "chute mc: shard %zu/%zu interrupted (%s) after %zu of %zu samples: no shard file written%s\n",
                    o->shard_k, o->shard_n, interrupt_name(), r.finished, count,
                    o->checkpoint ? " (the finished ones are in the checkpoint: --resume)" : "");
            goto done;
        }
        char name[96];
        snprintf(name, sizeof name, "shard-%zu-of-%zu.samples", o->shard_k, o->shard_n);
        if (write_shard(dir, &h, &r, name) != 0) goto done;
        printf("chute mc: shard %zu/%zu, samples %zu .. %zu (seed %llu, %d thread%s) in %.2f s: %zu ok, %zu failed\n"
               "  file          %s/%s (chute merge makes the outputs from all %zu shards)\n",
               o->shard_k, o->shard_n, first, first + count - 1, (unsigned long long)cfg->seed, threads,
               threads == 1 ? "" : "s", r.wall_s, r.ok, r.failed, dir, name, o->shard_n);
        exit_code = run_rc == CHUTE_OK ? EXIT_OK : EXIT_RUN_FAILED;
        goto done;
    }
    if (r.cancelled && r.finished == 0) {
        fprintf(stderr, "chute mc: interrupted (%s) before any sample finished: nothing written\n", interrupt_name());
        goto done;
    }
    run_info info = {"mc", threads, run_rc, o->sets, o->nsets, NULL, NULL, m->sim, stability_json_last};
    exit_code = mc_write_all(&d, &r, cfg, m->mc, &info);
done:
    checkpoint_close(&ck);
    out_dir_close(&d);
    results_free(&r);
    free(done);
    return mc_mpi ? mc_mpi->share_exit(exit_code) : exit_code;
}
