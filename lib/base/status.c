/* Status names, error-message helpers and argument checks shared by every module. */
#define _POSIX_C_SOURCE 200809L /* open, fstat, fdopen, fcntl, O_CLOEXEC: chute_i_open_regular */
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include "internal.h"
#include "numlocale.h"

const char *chute_status_name(int status)
{
    switch (status) {
    case CHUTE_OK: return "CHUTE_OK";
    case CHUTE_E_INVALID_ARG: return "CHUTE_E_INVALID_ARG";
    case CHUTE_E_NOMEM: return "CHUTE_E_NOMEM";
    case CHUTE_E_IO: return "CHUTE_E_IO";
    case CHUTE_E_PARSE: return "CHUTE_E_PARSE";
    case CHUTE_E_STATE: return "CHUTE_E_STATE";
    case CHUTE_E_DIVERGED: return "CHUTE_E_DIVERGED";
    case CHUTE_E_SOLVER: return "CHUTE_E_SOLVER";
    case CHUTE_E_TIME_LIMIT: return "CHUTE_E_TIME_LIMIT";
    case CHUTE_E_CANCELLED: return "CHUTE_E_CANCELLED";
    case CHUTE_E_BUFFER: return "CHUTE_E_BUFFER";
    case CHUTE_E_THREAD: return "CHUTE_E_THREAD";
    case CHUTE_E_CALLBACK: return "CHUTE_E_CALLBACK";
    case CHUTE_E_UNSUPPORTED: return "CHUTE_E_UNSUPPORTED";
    default: return "CHUTE_E_UNKNOWN";
    }
}

const char *chute_status_message(int status)
{
    switch (status) {
    case CHUTE_OK: return "success";
    case CHUTE_E_INVALID_ARG: return "invalid argument";
    case CHUTE_E_NOMEM: return "out of memory";
    case CHUTE_E_IO: return "input/output error";
    case CHUTE_E_PARSE: return "malformed input";
    case CHUTE_E_STATE: return "call not valid in the current state";
    case CHUTE_E_DIVERGED: return "simulation diverged";
    case CHUTE_E_SOLVER: return "confluence-point solver did not converge";
    case CHUTE_E_TIME_LIMIT: return "time limit reached before landing";
    case CHUTE_E_CANCELLED: return "cancelled";
    case CHUTE_E_BUFFER: return "buffer too small";
    case CHUTE_E_THREAD: return "could not start a thread";
    case CHUTE_E_CALLBACK: return "a user callback reported a failure";
    case CHUTE_E_UNSUPPORTED: return "not supported by this build (optional component missing)";
    default: return "unknown status";
    }
}

/* One more than the largest status code: grows with new codes. */
int chute_status_count(void) { return CHUTE_E_UNSUPPORTED + 1; }

const char *chute_version(void) { return CHUTE_VERSION_STRING; }
uint32_t chute_version_number(void) { return CHUTE_VERSION_NUMBER; }

int chute_i_vfail(chute_i_error *err, int status, const char *fmt, va_list ap)
{
    /* Numbers in messages with a '.' whatever the caller's locale, as the files spell them. */
    if (err) chute_i_vsnprintf(err->msg, sizeof err->msg, fmt, ap);
    return status;
}

int chute_i_fail(chute_i_error *err, int status, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    chute_i_vfail(err, status, fmt, ap);
    va_end(ap);
    return status;
}

void chute_i_copy_message(char *buf, size_t size, const char *msg)
{
    if (!buf || size == 0) return;
    snprintf(buf, size, "%s", msg ? msg : "");
}

int chute_i_find_name(const char *const *names, int n, const char *name, int *out)
{
    if (!name || !out) return CHUTE_E_INVALID_ARG;
    for (int k = 0; k < n; k++)
        if (strcmp(names[k], name) == 0) {
            *out = k;
            return CHUTE_OK;
        }
    return CHUTE_E_INVALID_ARG;
}

int chute_i_create_fail(char *errbuf, size_t size, int status, const char *fmt, ...)
{
    if (errbuf && size > 0) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(errbuf, size, fmt, ap);
        va_end(ap);
    }
    return status;
}

int chute_i_check_finite(chute_i_error *err, const char *name, double v)
{
    if (!isfinite(v)) return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s must be finite, got %g", name, v);
    return CHUTE_OK;
}

int chute_i_check_positive(chute_i_error *err, const char *name, double v)
{
    if (!isfinite(v) || !(v > 0.0))
        return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s must be finite and > 0, got %g", name, v);
    return CHUTE_OK;
}

int chute_i_check_nonnegative(chute_i_error *err, const char *name, double v)
{
    if (!isfinite(v) || !(v >= 0.0))
        return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s must be finite and >= 0, got %g", name, v);
    return CHUTE_OK;
}

int chute_i_check_vec3(chute_i_error *err, const char *name, const double *v)
{
    if (!v) return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s must not be NULL", name);
    for (int i = 0; i < 3; i++)
        if (!isfinite(v[i]))
            return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s[%d] must be finite, got %g", name, i, v[i]);
    return CHUTE_OK;
}

int chute_i_check_array_finite(chute_i_error *err, const char *name, size_t n, const double *v)
{
    if (!v) return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s must not be NULL", name);
    for (size_t i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s[%zu] must be finite, got %g", name, i, v[i]);
    return CHUTE_OK;
}

int chute_i_check_table_x(chute_i_error *err, const char *name, size_t n, const double *x, size_t min_n)
{
    if (n < min_n) return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s needs at least %zu rows, got %zu", name, min_n, n);
    CH_TRY(chute_i_check_array_finite(err, name, n, x));
    for (size_t i = 1; i < n; i++)
        if (!(x[i] > x[i - 1]))
            return chute_i_fail(err, CHUTE_E_INVALID_ARG,
                           "%s must be strictly increasing, but %s[%zu] = %g follows %s[%zu] = %g",
                           name, name, i, x[i], name, i - 1, x[i - 1]);
    return CHUTE_OK;
}

int chute_i_check_inertia(chute_i_error *err, const char *name, const double J[9])
{
    if (!J) return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s must not be NULL", name);
    CH_TRY(chute_i_check_array_finite(err, name, 9, J));
    double scale = fabs(J[0]) + fabs(J[4]) + fabs(J[8]);
    static const int pairs[3][2] = {{1, 3}, {2, 6}, {5, 7}};
    for (int k = 0; k < 3; k++) {
        double a = J[pairs[k][0]], b = J[pairs[k][1]];
        if (fabs(a - b) > 1e-9 * scale)
            return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s must be symmetric, but element %d is %g and element %d is %g",
                           name, pairs[k][0], a, pairs[k][1], b);
    }
    /* Cholesky: positive pivots <=> positive definite */
    double l00 = J[0];
    if (!(l00 > 0.0)) goto notpd;
    l00 = sqrt(l00);
    double l10 = J[3] / l00, l20 = J[6] / l00;
    double d1 = J[4] - l10 * l10;
    if (!(d1 > 0.0)) goto notpd;
    double l11 = sqrt(d1);
    double l21 = (J[7] - l20 * l10) / l11;
    double d2 = J[8] - l20 * l20 - l21 * l21;
    if (!(d2 > 0.0)) goto notpd;
    return CHUTE_OK;
notpd:
    return chute_i_fail(err, CHUTE_E_INVALID_ARG,
                   "%s must be positive definite, got diag(%g, %g, %g) with off-diagonals (%g, %g, %g)", name,
                   J[0], J[4], J[8], J[1], J[2], J[5]);
}

/* ------------------------------------------------------------------ physical ranges */

/* " kg" after a bound, or nothing for a pure number. */
static const char *unit_sep(const char *unit) { return unit && *unit ? " " : ""; }

int chute_i_check_range(chute_i_error *err, const char *name, double v, double lo, double hi, const char *unit)
{
    if (!(v >= lo && v <= hi)) /* NaN fails both comparisons */
        return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s must be in [%g, %g]%s%s, got %.15g", name, lo, hi,
                            unit_sep(unit), unit ? unit : "", v);
    return CHUTE_OK;
}

int chute_i_check_range_or_zero(chute_i_error *err, const char *name, double v, double lo, double hi,
                                const char *unit)
{
    if (!(v == 0.0 || (v >= lo && v <= hi)))
        return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s must be 0 or in [%g, %g]%s%s, got %.15g", name, lo, hi,
                            unit_sep(unit), unit ? unit : "", v);
    return CHUTE_OK;
}

int chute_i_check_magnitude(chute_i_error *err, const char *name, double v, double max, const char *unit)
{
    if (!(fabs(v) <= max))
        return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s must be in [%g, %g]%s%s, got %.15g", name, -max, max,
                            unit_sep(unit), unit ? unit : "", v);
    return CHUTE_OK;
}

int chute_i_check_array_range(chute_i_error *err, const char *name, size_t n, const double *v, double lo, double hi,
                              const char *unit)
{
    if (!v) return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s must not be NULL", name);
    for (size_t i = 0; i < n; i++)
        if (!(v[i] >= lo && v[i] <= hi))
            return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s[%zu] must be in [%g, %g]%s%s, got %.15g", name, i, lo, hi,
                                unit_sep(unit), unit ? unit : "", v[i]);
    return CHUTE_OK;
}

int chute_i_check_vec3_magnitude(chute_i_error *err, const char *name, const double *v, double max, const char *unit)
{
    if (!v) return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s must not be NULL", name);
    for (int i = 0; i < 3; i++)
        if (!(fabs(v[i]) <= max))
            return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s[%d] must be in [%g, %g]%s%s, got %.15g", name, i, -max, max,
                                unit_sep(unit), unit ? unit : "", v[i]);
    return CHUTE_OK;
}

int chute_i_check_body_inertia(chute_i_error *err, const char *name, const double J[9])
{
    CH_TRY(chute_i_check_inertia(err, name, J));
    /* Positive definite already bounds the off-diagonals by the diagonal (|J_ij| < sqrt(J_ii J_jj)). */
    static const int diag[3] = {0, 4, 8};
    for (int k = 0; k < 3; k++)
        if (!(J[diag[k]] >= CH_INERTIA_MIN_KG_M2 && J[diag[k]] <= CH_INERTIA_MAX_KG_M2))
            return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s diagonal element %d must be in [%g, %g] kg m^2, got %.15g",
                                name, diag[k], CH_INERTIA_MIN_KG_M2, CH_INERTIA_MAX_KG_M2, J[diag[k]]);
    return CHUTE_OK;
}

/* ------------------------------------------------------------------ files */

/* A path for a message: its last 200 bytes after "...", so that the reason after it is never
 * cut off by the 512-byte message (a path may be 4096 bytes). */
static const char *path_tail(const char *path, char buf[210])
{
    size_t n = strlen(path);
    if (n <= 200) return path;
    snprintf(buf, 210, "...%s", path + n - 200);
    return buf;
}

int chute_i_open_regular(chute_i_error *err, const char *path, const char *what, FILE **out)
{
    *out = NULL;
    char tail[210];
    const char *shown = path_tail(path, tail);
    /* O_NONBLOCK: opening a FIFO without a writer would otherwise block here, before fstat
     * could tell what it is. It is cleared again for the regular file. */
    int fd = open(path, O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) return chute_i_fail(err, CHUTE_E_IO, "cannot open %s %s: %s", what, shown, strerror(errno));
    struct stat st;
    if (fstat(fd, &st) != 0) {
        int e = errno;
        close(fd);
        return chute_i_fail(err, CHUTE_E_IO, "cannot read %s %s: %s", what, shown, strerror(e));
    }
    if (!S_ISREG(st.st_mode)) {
        close(fd);
        return chute_i_fail(err, CHUTE_E_IO, "cannot read %s %s: %s", what, shown,
                            S_ISDIR(st.st_mode) ? "it is a directory, not a file"
                                                : "not a regular file (a FIFO, device or socket may block or never end)");
    }
    int flags = fcntl(fd, F_GETFL);
    if (flags >= 0) fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
    FILE *f = fdopen(fd, "r");
    if (!f) {
        int e = errno;
        close(fd);
        return chute_i_fail(err, e == ENOMEM ? CHUTE_E_NOMEM : CHUTE_E_IO, "cannot read %s %s: %s", what, shown,
                            strerror(e));
    }
    *out = f;
    return CHUTE_OK;
}
