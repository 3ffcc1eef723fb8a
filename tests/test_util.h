/* Helpers shared by the cmocka tests. */
#ifndef CHUTE_TEST_UTIL_H
#define CHUTE_TEST_UTIL_H
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include "chute/chute.h"

/* Fails the test with a message when |actual - expected| > tol. */
#define assert_near(actual, expected, tol) \
    chute_test_assert_near((actual), (expected), (tol), #actual, __FILE__, __LINE__)
void chute_test_assert_near(double actual, double expected, double tol, const char *expr, const char *file, int line);
/* Asserts that haystack contains needle (for error-message checks). */
#define assert_contains(haystack, needle) chute_test_assert_contains((haystack), (needle), __FILE__, __LINE__)
void chute_test_assert_contains(const char *haystack, const char *needle, const char *file, int line);
#define assert_ok(expr) chute_test_assert_status((expr), CHUTE_OK, #expr, __FILE__, __LINE__)
#define assert_status(expr, st) chute_test_assert_status((expr), (st), #expr, __FILE__, __LINE__)
void chute_test_assert_status(int got, int want, const char *expr, const char *file, int line);

/*
 * Makes the process locale (setlocale(LC_ALL, ...)) one whose decimal point is a comma
 * (de_DE, fr_FR, ...: Debian's locales-all has them) and returns its name, or NULL (the
 * locale set back to "C") when none is installed: the caller then skips, saying why.
 */
const char *chute_test_comma_locale(void);

/* Deterministic SplitMix64 stream for the tests' random inputs (fixed seeds, so a test is
 * the same run every time). */
typedef struct rng {
    uint64_t s;
} rng;

static inline uint64_t rng_next(rng *r)
{
    uint64_t z = (r->s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

#endif
