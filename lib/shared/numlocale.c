/* Numbers in the "C" locale whatever the caller's: see numlocale.h. */
#ifndef _POSIX_C_SOURCE
#define _POSIX_C_SOURCE 200809L /* newlocale, uselocale, freelocale (POSIX.1-2008) */
#endif
#include "numlocale.h"
#include <errno.h>
#include <locale.h>
#include <stdio.h>
#include <stdlib.h>

/*
 * The calling thread's locale while a conversion runs. newlocale of "C" with no base costs
 * nothing on glibc and musl (both return their static C locale object, which freelocale
 * leaves alone), so it is made per call instead of kept in a static: no shared state, no
 * initialisation order. If it cannot be made (out of memory, on a C library that allocates
 * it), the conversion runs in the caller's locale, which is what it did before.
 */
typedef struct c_scope {
    locale_t c, saved;
    int active;
} c_scope;

static void c_enter(c_scope *s)
{
    int e = errno;
    s->active = 0;
    s->c = newlocale(LC_ALL_MASK, "C", (locale_t)0);
    if (s->c != (locale_t)0) {
        s->saved = uselocale(s->c);
        if (s->saved != (locale_t)0) s->active = 1;
        else freelocale(s->c);
    }
    errno = e;
}

static void c_leave(c_scope *s)
{
    if (!s->active) return;
    int e = errno; /* strtod's ERANGE survives the restore */
    uselocale(s->saved);
    freelocale(s->c);
    errno = e;
}

double chute_i_strtod(const char *s, char **end)
{
    c_scope c;
    c_enter(&c);
    double v = strtod(s, end);
    c_leave(&c);
    return v;
}

int chute_i_vsnprintf(char *buf, size_t size, const char *fmt, va_list ap)
{
    c_scope c;
    c_enter(&c);
    int n = vsnprintf(buf, size, fmt, ap);
    c_leave(&c);
    return n;
}

int chute_i_snprintf(char *buf, size_t size, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = chute_i_vsnprintf(buf, size, fmt, ap);
    va_end(ap);
    return n;
}
