#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "test_util.h"

void chute_test_assert_near(double actual, double expected, double tol, const char *expr, const char *file, int line)
{
    if (!(fabs(actual - expected) <= tol)) {
        print_error("%s = %.12g, expected %.12g +- %.3g (off by %.3g)\n", expr, actual, expected, tol,
                    actual - expected);
        _fail(file, line);
    }
}

void chute_test_assert_contains(const char *haystack, const char *needle, const char *file, int line)
{
    if (!haystack || !strstr(haystack, needle)) {
        print_error("message \"%s\" does not contain \"%s\"\n", haystack ? haystack : "(null)", needle);
        _fail(file, line);
    }
}

void chute_test_assert_status(int got, int want, const char *expr, const char *file, int line)
{
    if (got != want) {
        print_error("%s returned %s, expected %s\n", expr, chute_status_name(got), chute_status_name(want));
        _fail(file, line);
    }
}

const char *chute_test_comma_locale(void)
{
    static const char *const names[] = {"de_DE.UTF-8", "de_DE.utf8", "de_DE", "fr_FR.UTF-8", "fr_FR.utf8", "fr_FR",
                                        "nl_NL.UTF-8", "it_IT.UTF-8", "es_ES.UTF-8", "ru_RU.UTF-8", "de_DE@euro"};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        if (!setlocale(LC_ALL, names[i])) continue;
        const struct lconv *lc = localeconv();
        if (lc && lc->decimal_point && strcmp(lc->decimal_point, ",") == 0) return names[i];
    }
    setlocale(LC_ALL, "C");
    return NULL;
}
