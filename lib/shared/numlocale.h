/*
 * Numbers in text as the file formats spell them, whatever the locale (docs/reliability.md,
 * "Locale"): an application that embeds libchute may call setlocale(LC_ALL, "") in a locale
 * with a decimal comma (de_DE, fr_FR), where plain strtod stops at the '.' of "1.5" and would
 * read "1,5" of a CSV row as one number, and printf writes "1,5". These run the C library's
 * own strtod and vsnprintf with the calling thread switched to the "C" locale for the call
 * (POSIX newlocale/uselocale: that thread only, restored before returning; no state shared
 * between threads or calls), so the results are those of the C locale to the bit.
 *
 * Compiled into libchute and, as its own copy, into the config component (chute_config_core:
 * libchute_config and the chute tool), which cannot reach libchute's internal symbols.
 */
#ifndef CHUTE_NUMLOCALE_H
#define CHUTE_NUMLOCALE_H
#include <stdarg.h>
#include <stddef.h>

/* strtod in the "C" locale; errno as strtod leaves it (ERANGE). */
double chute_i_strtod(const char *s, char **end);
/* vsnprintf / snprintf in the "C" locale: '.' as the decimal point of %g, %f, %e. */
int chute_i_vsnprintf(char *buf, size_t size, const char *fmt, va_list ap);
int chute_i_snprintf(char *buf, size_t size, const char *fmt, ...)
#if defined(__GNUC__) || defined(__clang__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

#endif
