/*
 * Checkpoints: `chute mc --checkpoint FILE` appends each finished block of
 * samples to FILE (a sample file, shard.h: header with the run's fingerprint, one checked
 * record a sample), flushed and fsync'ed before the next block starts; `--resume` reads it
 * back, drops a torn last record (a SIGKILL or a power cut in the middle of an append: the
 * file is cut back to the last whole record, whose samples run again) and runs only the
 * samples it lacks. The outputs are those of an uninterrupted run (docs/cli.md, "Resuming").
 *
 * The file is opened without following a symbolic link at its name and is not part of the
 * output directory's atomic set: it is kept after the run (remove it, or --resume again,
 * which then only writes the outputs).
 */
#ifndef CLI_CHECKPOINT_H
#define CLI_CHECKPOINT_H
#include <stdio.h>
#include "shard.h"

typedef struct checkpoint {
    FILE *f;
    const char *path;
    size_t base;        /* sample of the run arrays' element 0 */
    size_t lineno;      /* lines read (streamed resume: the records are numbered from the header's) */
    int pending;        /* streamed resume: records left to read (checkpoint_read_next) */
} checkpoint;

/*
 * Opens path for the run described by h (its range: the whole run, or a shard). r holds
 * samples base ... Without resume the file must not exist. With resume an existing file must
 * be of h's run; its records go into r (done[i] set), *loaded gets their number. 0, or -1 after printing why (a usage error:
 * *usage set) or a run error.
 */
int checkpoint_open(checkpoint *c, const char *path, int resume, const shard_header *h, mc_results *r,
                    size_t base, unsigned char *done, size_t *loaded, int *usage);
/*
 * A streamed run (chute mc --stream --checkpoint): checkpoint_open with r NULL (done and
 * base unused) checks the header only; checkpoint_read_next then reads the records in index
 * order, up to n at a time (samples next ..) into blk, *got of them, 0 at the end (a torn
 * last record dropped and cut off, as checkpoint_open does); a record out of order is an
 * error (a checkpoint of a run without --stream). checkpoint_append appends samples base ..
 * base + n - 1 of a block (blk's entries 0 .., all finished), flushed and synced. 0 or -1 (printed).
 */
int checkpoint_read_next(checkpoint *c, mc_results *blk, size_t next, size_t n, size_t *got);
int checkpoint_append(checkpoint *c, const mc_results *blk, size_t base, size_t n);
/* mcexec_sink: appends the block's finished samples, flushes and syncs. */
int checkpoint_sink(void *user, const mc_results *r, size_t from, size_t count);
void checkpoint_close(checkpoint *c);

#endif
