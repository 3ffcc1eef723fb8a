/* Checkpoints of a run: see checkpoint.h. */
#include "checkpoint.h"
#include <errno.h>
#include <fcntl.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static int sync_file(FILE *f)
{
    if (fflush(f) != 0) return -1;
    return fsync(fileno(f));
}

int checkpoint_open(checkpoint *c, const char *path, int resume, const shard_header *h, mc_results *r,
                    size_t base, unsigned char *done, size_t *loaded, int *usage)
{
    c->f = NULL;
    c->path = path;
    c->base = base;
    c->lineno = 0;
    c->pending = 0;
    *loaded = 0;
    *usage = 0;
    int fd = open(path, O_RDWR | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0 && errno != ENOENT) {
        fprintf(stderr, "chute mc: cannot open the checkpoint %s: %s\n", path, strerror(errno));
        return -1;
    }
    if (fd >= 0 && !resume) {
        close(fd);
        fprintf(stderr, "chute mc: the checkpoint %s exists: add --resume to continue that run, or remove the file\n",
                path);
        *usage = 1;
        return -1;
    }
    if (fd < 0) {
        /* A new file (also for --resume without one: the run starts from nothing), made whole:
         * the header is written to a temporary and linked to the name, so that a crash leaves
         * either no checkpoint or one with a complete header (link, unlike rename, never
         * replaces a file that appeared meanwhile). */
        char tmp[4096];
        snprintf(tmp, sizeof tmp, "%s.%ld.tmp", path, (long)getpid());
        fd = open(tmp, O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
        if (fd < 0 || !(c->f = fdopen(fd, "r+"))) {
            fprintf(stderr, "chute mc: cannot create the checkpoint %s: %s\n", tmp, strerror(errno));
            if (fd >= 0) close(fd);
            return -1;
        }
        int bad = shard_write_header(c->f, h) != 0 || sync_file(c->f) != 0 || link(tmp, path) != 0;
        int e = errno;
        unlink(tmp);
        if (bad) {
            fprintf(stderr, "chute mc: cannot create the checkpoint %s: %s\n", path, strerror(e));
            return -1;
        }
        if (resume) fprintf(stderr, "chute mc: no checkpoint %s yet: starting the run from its first sample\n", path);
        return 0;
    }
    if (!(c->f = fdopen(fd, "r+"))) {
        close(fd);
        return -1;
    }
    shard_header got;
    if (shard_read_header(c->f, path, &got) != 0) {
        *usage = 1;
        return -1;
    }
    int same = shard_same_run(path, &got, "this run", h);
    if (same == 0 && (got.first != h->first || got.count != h->count)) {
        fprintf(stderr, "chute mc: the checkpoint %s is of samples %zu .. %zu, this run of %zu .. %zu\n", path,
                got.first, got.first + got.count - 1, h->first, h->first + h->count - 1);
        same = -1;
    }
    if (same != 0) {
        shard_header_free(&got);
        fprintf(stderr, "chute mc: the checkpoint %s is of another run: remove it or give its config and options\n",
                path);
        *usage = 1;
        return -1;
    }
    /* The file's header (of h's range, checked above): its line count numbers the records. */
    c->lineno = got.lines;
    if (!r) {
        /* Streamed: the caller reads the records in order (checkpoint_read_next). */
        shard_header_free(&got);
        c->pending = 1;
        return 0;
    }
    shard_read rd;
    int read_rc = shard_read_records(c->f, path, &got, r, base, done, &rd);
    shard_header_free(&got);
    if (read_rc != 0) return -1;
    *loaded = rd.records;
    if (rd.torn) {
        /* Cut the torn record off, so that the appends continue after a whole one. */
        fprintf(stderr, "chute mc: %s: the last record was cut short (the run was stopped while writing it): "
                        "dropped, its sample runs again\n", path);
        if (fflush(c->f) != 0 || ftruncate(fileno(c->f), (off_t)rd.good_end) != 0) {
            fprintf(stderr, "chute mc: cannot truncate the checkpoint %s: %s\n", path, strerror(errno));
            return -1;
        }
    }
    if (fseek(c->f, 0, SEEK_END) != 0) return -1;
    return 0;
}

int checkpoint_read_next(checkpoint *c, mc_results *blk, size_t next, size_t n, size_t *got)
{
    *got = 0;
    if (!c->pending) return 0;
    shard_tail tail;
    if (shard_read_next(c->f, c->path, blk, next, n, &c->lineno, &tail) != 0) return -1;
    *got = tail.got;
    if (!tail.end) return 0;
    c->pending = 0;
    if (tail.torn) {
        fprintf(stderr, "chute mc: %s: the last record was cut short (the run was stopped while writing it): "
                        "dropped, its sample runs again\n", c->path);
        if (fflush(c->f) != 0 || ftruncate(fileno(c->f), (off_t)tail.good_end) != 0) {
            fprintf(stderr, "chute mc: cannot truncate the checkpoint %s: %s\n", c->path, strerror(errno));
            return -1;
        }
    }
    return fseek(c->f, 0, SEEK_END) == 0 ? 0 : -1;
}

int checkpoint_append(checkpoint *c, const mc_results *blk, size_t base, size_t n)
{
    if (shard_write_records(c->f, blk, base, 0, n) != 0 || sync_file(c->f) != 0) {
        fprintf(stderr, "chute mc: cannot append to the checkpoint %s: %s\n", c->path, strerror(errno));
        return -1;
    }
    return 0;
}

int checkpoint_sink(void *user, const mc_results *r, size_t from, size_t count)
{
    checkpoint *c = user;
    if (shard_write_records(c->f, r, c->base, from, count) != 0 || sync_file(c->f) != 0) {
        fprintf(stderr, "chute mc: cannot append to the checkpoint %s: %s\n", c->path, strerror(errno));
        return -1;
    }
    return 0;
}

void checkpoint_close(checkpoint *c)
{
    if (c->f) fclose(c->f);
    c->f = NULL;
}
