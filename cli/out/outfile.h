/*
 * The output directory of a run and the files the run writes into it (docs/reliability.md,
 * "CLI: output files"):
 *
 * - Locked: DIR/.chute.lock holds an fcntl write lock for the whole run, taken without
 *   waiting; a second run into the same directory is refused, naming the first one's pid.
 * - One set: each file is written to a fresh temporary DIR/.NAME.<unique>.tmp, flushed and
 *   fsync'ed; only once every file of the run is written does out_commit rename them all over
 *   DIR/NAME (and remove the files of the command's set that this run did not produce), so a
 *   failure part-way (a full disk, a write error) leaves the previous run's set as it was.
 * - No link followed: everything inside DIR is opened relative to a descriptor of DIR with
 *   O_CREAT|O_EXCL|O_NOFOLLOW, so a symbolic link planted under a temporary's name is never
 *   written through; a link at a final name is replaced by the rename, not followed.
 * - Nothing left behind: temporaries not committed are removed (also on a second Ctrl-C or
 *   SIGTERM, from the signal handler: out_signal_cleanup), and a directory the run created
 *   is removed again when the run commits nothing.
 */
#ifndef CLI_OUTFILE_H
#define CLI_OUTFILE_H
#include <stdio.h>

#define OUT_MAX_FILES 32
#define OUT_LOCK_NAME ".chute.lock"

typedef struct out_pending {
    char *tmp, *name;   /* a written, synced temporary and the name it will get */
} out_pending;

typedef struct out_dir {
    char *path;
    int dfd, lock_fd;                       /* -1 when not open */
    char *created;                          /* the first directory component this run created, or NULL */
    const char *const *set;                 /* the command's file names, NULL-terminated */
    size_t npending;
    out_pending pending[OUT_MAX_FILES];
    int write_failed;                       /* a file of the run could not be written: commit nothing */
    size_t nfiles;
    char *files[OUT_MAX_FILES];             /* names committed, for the summary */
} out_dir;

typedef struct out_file {
    FILE *f;
    char *tmp, *name;
    int slot;           /* in the signal handler's list of temporaries, -1 without one */
} out_file;

/*
 * Creates the directory (and parents) if missing, opens it, takes the lock and checks that
 * files can be created in it. set lists the names the command writes (its file set). 0, or
 * -1 after printing why (another run holds the lock, the directory cannot be made...).
 */
int out_dir_open(out_dir *d, const char *path, const char *const *set);
/* Removes uncommitted temporaries, releases the lock; removes the directory if this run made it and committed nothing. */
void out_dir_close(out_dir *d);

/* Creates a fresh temporary for DIR/name. Returns the stream, or NULL after printing why. */
FILE *out_begin(out_dir *d, out_file *of, const char *name);
/* Flushes, syncs and closes it: it is then part of the run's set. 0, or -1 (printed; the temporary is removed). */
int out_end(out_dir *d, out_file *of);
/* One whole file of the set: out_begin, write(f, arg), out_end. 0 or -1 (printed). */
int out_write_file(out_dir *d, const char *name, void (*write)(FILE *, const void *), const void *arg);
/* Drops a file being written (used on errors). */
void out_cancel(out_dir *d, out_file *of);
/*
 * Renames every file of the run into place, then removes the names of the set this run did
 * not write. Does nothing but clean up if any file of the run failed. 0, or -1 (printed).
 */
int out_commit(out_dir *d);

/* Async-signal-safe: unlinks every temporary still registered (a second signal's last act). */
void out_signal_cleanup(void);

#endif
