/* The output directory and its files: see outfile.h. */
#include "outfile.h"
#include "html_report.h"
#include <ctype.h>
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#define OUT_NAME_MAX 200      /* a temporary's name: "." NAME "." pid "." hex ".tmp" stays below NAME_MAX */
#define OUT_SLOTS 64

static char *dup_string(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d) memcpy(d, s, n);
    return d;
}

/* ---------------------------------------------------------------- temporaries a signal may have to remove */

/*
 * The temporaries that exist right now, for out_signal_cleanup. A slot is filled (dfd, name)
 * before `used` is set, and `used` is cleared only after the file is renamed or removed, so
 * the handler sees complete entries and at worst unlinks a name that is already gone.
 */
static struct {
    volatile sig_atomic_t used;
    int dfd;
    char name[OUT_NAME_MAX + 64];
} slots[OUT_SLOTS];

static int slot_take(int dfd, const char *name)
{
    for (int i = 0; i < OUT_SLOTS; i++) {
        if (slots[i].used) continue;
        slots[i].dfd = dfd;
        snprintf(slots[i].name, sizeof slots[i].name, "%s", name);
        atomic_signal_fence(memory_order_seq_cst); /* the entry is complete before it is visible */
        slots[i].used = 1;
        return i;
    }
    return -1; /* more than OUT_SLOTS at once: never the case (OUT_MAX_FILES per run) */
}

static void slot_drop(int i)
{
    if (i >= 0 && i < OUT_SLOTS) slots[i].used = 0;
}

/* The directory whose lock this process holds (its lock file goes too: see take_lock), -1 if none. */
static volatile sig_atomic_t locked_dfd = -1;

void out_signal_cleanup(void)
{
    for (int i = 0; i < OUT_SLOTS; i++)
        if (slots[i].used) unlinkat(slots[i].dfd, slots[i].name, 0); /* async-signal-safe */
    if (locked_dfd >= 0) unlinkat(locked_dfd, OUT_LOCK_NAME, 0);
}

/* ---------------------------------------------------------------- the directory */

/*
 * mkdir -p: creates each missing component; an existing non-directory is an error. *created
 * gets the first component this call made (NULL if none), so that it can be removed again.
 */
static int make_dirs(const char *path, char **created)
{
    *created = NULL;
    size_t n = strlen(path);
    char *p = dup_string(path);
    if (!p) {
        errno = ENOMEM;
        return -1;
    }
    for (size_t i = 1; i <= n; i++) {
        if (p[i] != '/' && p[i] != '\0') continue;
        char save = p[i];
        p[i] = '\0';
        struct stat st;
        if (stat(p, &st) != 0) {
            if (errno != ENOENT) {
                free(p);
                return -1;
            }
            if (mkdir(p, 0777) == 0) {
                if (!*created) *created = dup_string(p);
            } else if (errno != EEXIST) { /* EEXIST: made by someone else meanwhile */
                free(p);
                return -1;
            }
        } else if (!S_ISDIR(st.st_mode)) {
            free(p);
            errno = ENOTDIR;
            return -1;
        }
        p[i] = save;
    }
    free(p);
    return 0;
}

/* Removes path and its parents up to the component this run created, while they are empty. */
static void remove_created(const char *path, const char *created)
{
    char *p = dup_string(path);
    if (!p) return;
    size_t stop = strlen(created);
    for (;;) {
        size_t n = strlen(p);
        while (n > 1 && p[n - 1] == '/') p[--n] = '\0';
        if (n < stop || rmdir(p) != 0) break;
        char *slash = strrchr(p, '/');
        if (!slash) break;
        *slash = '\0';
    }
    free(p);
}

/*
 * The run's lock: an fcntl write lock on DIR/.chute.lock, taken without waiting. The file is
 * never written (a planted hard link to another file is harmless) and is removed when the run
 * ends; so a run that gets the lock checks that the name still is the file it locked (a run
 * that just ended may have removed it), and tries again otherwise.
 */
static int take_lock(out_dir *d)
{
    for (int attempt = 0; attempt < 8; attempt++) {
        int fd = openat(d->dfd, OUT_LOCK_NAME, O_RDWR | O_CREAT | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0666);
        if (fd < 0 && errno == ELOOP && unlinkat(d->dfd, OUT_LOCK_NAME, 0) == 0) continue; /* a planted link: drop it */
        if (fd < 0) {
            fprintf(stderr, "chute: cannot write into output directory '%s': %s\n", d->path, strerror(errno));
            return -1;
        }
        struct stat st, now;
        if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
            fprintf(stderr, "chute: '%s/%s' is not a regular file: remove it\n", d->path, OUT_LOCK_NAME);
            close(fd);
            return -1;
        }
        struct flock fl;
        memset(&fl, 0, sizeof fl);
        fl.l_type = F_WRLCK;
        fl.l_whence = SEEK_SET;
        if (fcntl(fd, F_SETLK, &fl) != 0) {
            int e = errno;
            if (e == EACCES || e == EAGAIN) {
                struct flock q = fl;
                char who[48] = "";
                if (fcntl(fd, F_GETLK, &q) == 0 && q.l_type != F_UNLCK && q.l_pid > 0)
                    snprintf(who, sizeof who, " (pid %ld)", (long)q.l_pid);
                fprintf(stderr, "chute: output directory '%s' is in use by another chute run%s: wait for it to "
                                "finish or choose another --out\n", d->path, who);
            } else {
                fprintf(stderr, "chute: cannot lock output directory '%s': %s\n", d->path, strerror(e));
            }
            close(fd);
            return -1;
        }
        if (fstatat(d->dfd, OUT_LOCK_NAME, &now, AT_SYMLINK_NOFOLLOW) == 0 && now.st_dev == st.st_dev &&
            now.st_ino == st.st_ino) {
            d->lock_fd = fd;
            locked_dfd = d->dfd;
            return 0;
        }
        close(fd);
    }
    fprintf(stderr, "chute: cannot lock output directory '%s': its lock file keeps changing\n", d->path);
    return -1;
}

/*
 * A new temporary for name, created exclusively and never through a link. The suffix mixes
 * the pid, a counter and the clock only to make collisions rare: O_EXCL makes them harmless.
 */
static int create_tmp(int dfd, const char *name, char **tmp_out)
{
    static unsigned counter;
    char buf[OUT_NAME_MAX + 64];
    for (int attempt = 0; attempt < 100; attempt++) {
        struct timespec ts;
        clock_gettime(CLOCK_REALTIME, &ts);
        unsigned long r = ((unsigned long)ts.tv_nsec ^ (unsigned long)++counter * 2654435761u) & 0xffffffffu;
        snprintf(buf, sizeof buf, ".%s.%ld.%08lx.tmp", name, (long)getpid(), r);
        int fd = openat(dfd, buf, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
        if (fd >= 0) {
            *tmp_out = dup_string(buf);
            if (*tmp_out) return fd;
            unlinkat(dfd, buf, 0);
            close(fd);
            errno = ENOMEM;
            return -1;
        }
        if (errno != EEXIST) return -1;
    }
    return -1; /* errno is EEXIST */
}

/* Whether s is "<digits>.<8 hex digits>.tmp" (create_tmp's suffix after ".NAME."). */
static int tmp_suffix(const char *s)
{
    size_t i = 0;
    while (s[i] >= '0' && s[i] <= '9') i++;
    if (i == 0 || s[i++] != '.') return 0;
    for (int k = 0; k < 8; k++, i++)
        if (!isxdigit((unsigned char)s[i])) return 0;
    return strcmp(s + i, ".tmp") == 0;
}

/* Whether n is a temporary of create_tmp for name: "." name "." suffix. */
static int is_tmp_of(const char *n, const char *name)
{
    size_t len = strlen(name);
    return n[0] == '.' && strncmp(n + 1, name, len) == 0 && n[1 + len] == '.' && tmp_suffix(n + 2 + len);
}

/*
 * Temporaries a killed run left (SIGKILL, a power cut: a streamed run writes landings.csv as
 * it goes): with the directory's lock held no other run writes here, so a name of
 * create_tmp's form for a file of this command's set (or the probe) is a leftover. Anything
 * else is left alone. Best effort: a failure to list or remove is not an error.
 */
static void remove_stale_tmps(out_dir *d)
{
    int fd = dup(d->dfd);
    DIR *dir = fd >= 0 ? fdopendir(fd) : NULL;
    if (!dir) {
        if (fd >= 0) close(fd);
        return;
    }
    struct dirent *e;
    while ((e = readdir(dir)) != NULL) {
        const char *n = e->d_name;
        if (n[0] != '.') continue;
        int stale = is_tmp_of(n, "chute-probe");
        for (size_t k = 0; !stale && d->set && d->set[k]; k++) stale = is_tmp_of(n, d->set[k]);
        if (stale) unlinkat(d->dfd, n, 0);
    }
    closedir(dir);
}

int out_dir_open(out_dir *d, const char *path, const char *const *set)
{
    memset(d, 0, sizeof *d);
    d->dfd = d->lock_fd = -1;
    d->set = set;
    d->path = dup_string(path);
    if (!d->path) {
        fprintf(stderr, "chute: out of memory\n");
        return -1;
    }
    if (make_dirs(path, &d->created) != 0) {
        fprintf(stderr, "chute: cannot create output directory '%s': %s\n", path, strerror(errno));
        goto fail;
    }
    d->dfd = open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (d->dfd < 0) {
        fprintf(stderr, "chute: cannot open output directory '%s': %s\n", path, strerror(errno));
        goto fail;
    }
    if (take_lock(d) != 0) goto fail;
    remove_stale_tmps(d);
    /* Probe now: finding out after an hour of Monte Carlo that nothing can be saved is worse. */
    char *probe = NULL;
    int fd = create_tmp(d->dfd, "chute-probe", &probe);
    if (fd < 0) {
        fprintf(stderr, "chute: cannot write into output directory '%s': %s\n", path, strerror(errno));
        goto fail;
    }
    unlinkat(d->dfd, probe, 0);
    close(fd);
    free(probe);
    return 0;
fail:
    out_dir_close(d);
    return -1;
}

static void drop_pending(out_dir *d)
{
    for (size_t i = 0; i < d->npending; i++) {
        unlinkat(d->dfd, d->pending[i].tmp, 0);
        free(d->pending[i].tmp);
        free(d->pending[i].name);
    }
    d->npending = 0;
    for (int i = 0; i < OUT_SLOTS; i++)
        if (slots[i].used && slots[i].dfd == d->dfd) slots[i].used = 0;
}

void out_dir_close(out_dir *d)
{
    if (!d->path) {
        memset(d, 0, sizeof *d);
        return;
    }
    if (d->dfd >= 0) {
        drop_pending(d);
        if (d->lock_fd >= 0) {
            /* Removed while still held: see take_lock. */
            locked_dfd = -1;
            unlinkat(d->dfd, OUT_LOCK_NAME, 0);
            close(d->lock_fd);
        }
        fsync(d->dfd); /* make the renames themselves durable */
        close(d->dfd);
    }
    /* A directory this run made and left empty goes again: a failed run leaves nothing. */
    if (d->created && d->nfiles == 0) remove_created(d->path, d->created);
    for (size_t i = 0; i < d->nfiles; i++) free(d->files[i]);
    free(d->created);
    free(d->path);
    memset(d, 0, sizeof *d);
    d->dfd = d->lock_fd = -1;
}

/* ---------------------------------------------------------------- files */

static void free_file(out_file *of)
{
    slot_drop(of->slot);
    free(of->tmp);
    free(of->name);
    memset(of, 0, sizeof *of);
    of->slot = -1;
}

FILE *out_begin(out_dir *d, out_file *of, const char *name)
{
    memset(of, 0, sizeof *of);
    of->slot = -1;
    if (d->dfd < 0 || strlen(name) > OUT_NAME_MAX || strchr(name, '/')) {
        fprintf(stderr, "chute: (internal) cannot write '%s' into '%s'\n", name, d->path ? d->path : "");
        d->write_failed = 1;
        return NULL;
    }
    of->name = dup_string(name);
    int fd = of->name ? create_tmp(d->dfd, name, &of->tmp) : -1;
    if (fd < 0) {
        fprintf(stderr, "chute: cannot write '%s/%s': %s\n", d->path, name, of->name ? strerror(errno) : "out of memory");
        d->write_failed = 1;
        free_file(of);
        return NULL;
    }
    of->slot = slot_take(d->dfd, of->tmp);
    of->f = fdopen(fd, "w");
    if (!of->f) {
        fprintf(stderr, "chute: cannot write '%s/%s': %s\n", d->path, name, strerror(errno));
        close(fd);
        unlinkat(d->dfd, of->tmp, 0);
        d->write_failed = 1;
        free_file(of);
        return NULL;
    }
    return of->f;
}

void out_cancel(out_dir *d, out_file *of)
{
    if (of->f) fclose(of->f);
    if (of->tmp && d->dfd >= 0) unlinkat(d->dfd, of->tmp, 0);
    free_file(of);
}

int out_end(out_dir *d, out_file *of)
{
    if (!of->f) return -1;
    int err = 0;
    errno = 0;
    if (fflush(of->f) != 0 || ferror(of->f)) err = errno ? errno : EIO;
    if (!err && fsync(fileno(of->f)) != 0) err = errno;
    if (fclose(of->f) != 0 && !err) err = errno ? errno : EIO;
    of->f = NULL;
    if (!err && d->npending == OUT_MAX_FILES) err = EMFILE;
    if (err) {
        fprintf(stderr, "chute: cannot write '%s/%s': %s\n", d->path, of->name, strerror(err));
        unlinkat(d->dfd, of->tmp, 0);
        d->write_failed = 1;
        free_file(of);
        return -1;
    }
    /* Stays registered for the signal handler until renamed (drop_pending, out_commit). */
    d->pending[d->npending++] = (out_pending){of->tmp, of->name};
    of->tmp = of->name = NULL;
    of->slot = -1;
    return 0;
}

static int in_files(const out_dir *d, const char *name)
{
    for (size_t i = 0; i < d->nfiles; i++)
        if (strcmp(d->files[i], name) == 0) return 1;
    return 0;
}

static int set_names(const out_dir *d, const char *name)
{
    for (const char *const *s = d->set; s && *s; s++)
        if (strcmp(*s, name) == 0) return 1;
    return 0;
}

static int pending_named(const out_dir *d, const char *name)
{
    for (size_t i = 0; i < d->npending; i++)
        if (strcmp(d->pending[i].name, name) == 0) return 1;
    return 0;
}

int out_commit(out_dir *d)
{
    if (d->dfd < 0) return -1;
    if (d->write_failed) {
        fprintf(stderr, "chute: nothing replaced in '%s': its files are those of the previous run, if any\n", d->path);
        drop_pending(d);
        return -1;
    }
    /* The report page, made from the set's files just written, goes into the same set: a
     * command asks for it by naming it in its set (html_report.h). */
    if (set_names(d, HTML_REPORT_NAME) && !pending_named(d, HTML_REPORT_NAME) && html_report_pending(d) != 0) {
        fprintf(stderr, "chute: nothing replaced in '%s': its files are those of the previous run, if any\n", d->path);
        drop_pending(d);
        return -1;
    }
    int rc = 0;
    for (size_t i = 0; i < d->npending; i++) {
        out_pending *p = &d->pending[i];
        /* renameat replaces whatever DIR/NAME is (a symbolic link too) and follows nothing. */
        int ok = d->nfiles < OUT_MAX_FILES ? renameat(d->dfd, p->tmp, d->dfd, p->name) == 0 : (errno = EMFILE, 0);
        if (!ok) {
            fprintf(stderr, "chute: cannot write '%s/%s': %s\n", d->path, p->name, strerror(errno));
            unlinkat(d->dfd, p->tmp, 0);
            free(p->name);
            rc = -1;
        } else {
            d->files[d->nfiles++] = p->name;
        }
        for (int s = 0; s < OUT_SLOTS; s++)
            if (slots[s].used && slots[s].dfd == d->dfd && strcmp(slots[s].name, p->tmp) == 0) slots[s].used = 0;
        free(p->tmp);
    }
    d->npending = 0;
    /* The command's files that this run did not write belong to an older run: not part of this set. */
    for (const char *const *s = d->set; s && *s; s++)
        if (!in_files(d, *s) && unlinkat(d->dfd, *s, 0) != 0 && errno != ENOENT)
            fprintf(stderr, "chute: cannot remove the previous run's '%s/%s': %s\n", d->path, *s, strerror(errno));
    fsync(d->dfd);
    return rc;
}

int out_write_file(out_dir *d, const char *name, void (*write)(FILE *, const void *), const void *arg)
{
    out_file of;
    FILE *f = out_begin(d, &of, name);
    if (!f) return -1;
    write(f, arg);
    return out_end(d, &of);
}
