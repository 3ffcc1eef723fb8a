/*
 * The library reads and writes numbers as its file formats spell them whatever the locale
 * of the application that embeds it (lib/shared/numlocale.h, docs/reliability.md "Locale"): with
 * the process in a decimal-comma locale (setlocale(LC_ALL, "de_DE.UTF-8"), as a GUI does),
 * a canopy coefficient CSV, a CSV profile, a Wyoming and an IGRA 2 sounding read
 * the same values, to the bit, as in the C locale, also from a second thread in that locale
 * of its own (uselocale); the caller's locale is as it was afterwards; messages write
 * numbers with a '.'. Skipped, saying so, when no decimal-comma locale is installed
 * (Debian: locales-all, tools/deps.sh installs it).
 */
#define _POSIX_C_SOURCE 200809L
#include <locale.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "test_util.h"

static const char *comma_locale;

static char canopy_csv[64], profile_csv[64];

static const char canopy_text[] = "alpha_deg,c_t,c_n\n"
                                  "0, 0.8, 0\n"
                                  "12.5,0.75,0.125\n"
                                  "# a comment 1.5\n"
                                  "90,0.1,1.5e0\n"
                                  "180,-0.3,0.0\n";
static const char profile_text[] = "height_m_msl,direction_from_deg,speed_m_s,temperature_C,pressure_hPa\n"
                                   "0,270,5.5,15.25,1013.25\n"
                                   "100.5,280.5,6.25,14.5,1001.0\n"
                                   "1500,300,12.125,5.75,850.5\n";

static void write_temp(char *path, size_t size, const char *text)
{
    snprintf(path, size, "/tmp/chute-locale-XXXXXX");
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    size_t n = strlen(text);
    assert_true(write(fd, text, n) == (ssize_t)n);
    close(fd);
}

/* What the readers give: the canopy table, the profile's wind and thermo, the sounding's. */
typedef struct readings {
    double alpha[8], ct[8], cn[8];
    size_t ncanopy;
    double z[8], east[8], north[8], tz[8], temp[8], pres[8], vap[8], rho[8];
    size_t nwind, nthermo;
    double sz[32], seast[32], snorth[32], sground;
    size_t nsounding;
    double iz[64], itemp[64], ipres[64], ivap[64], irho[64];
    size_t nigra;
    char message[256];
} readings;

static void read_all(readings *r)
{
    memset(r, 0, sizeof *r);
    chute_canopy *c = NULL;
    assert_ok(chute_canopy_create(&c, NULL, 0));
    int rc = chute_canopy_load_coefficients_csv(c, canopy_csv);
    if (rc != CHUTE_OK) print_error("%s\n", chute_canopy_last_error(c));
    assert_ok(rc);
    assert_ok(chute_canopy_get_coefficients(c, 8, r->alpha, r->ct, r->cn, &r->ncanopy));
    chute_canopy_destroy(c);

    chute_profile *p = NULL;
    assert_ok(chute_profile_create(&p, NULL, 0));
    rc = chute_profile_read_csv(p, profile_csv);
    if (rc != CHUTE_OK) print_error("%s\n", chute_profile_last_error(p));
    assert_ok(rc);
    assert_ok(chute_profile_get_wind(p, 8, r->z, r->east, r->north, &r->nwind));
    assert_ok(chute_profile_get_thermo(p, 8, r->tz, r->temp, r->pres, r->vap, r->rho, &r->nthermo));
    chute_profile_destroy(p);

    assert_ok(chute_profile_create(&p, NULL, 0));
    assert_ok(chute_profile_read_wyoming(p, CHUTE_SOURCE_DIR "/tests/data/wyoming-sample.txt"));
    assert_ok(chute_profile_get_wind(p, 32, r->sz, r->seast, r->snorth, &r->nsounding));
    assert_ok(chute_profile_get_ground_altitude(p, &r->sground, NULL));
    chute_profile_destroy(p);

    assert_ok(chute_profile_create(&p, NULL, 0));
    assert_ok(chute_profile_read_igra2(p, CHUTE_SOURCE_DIR "/tests/data/igra2-sample.txt", 0, 0, 0, 0));
    assert_ok(chute_profile_get_thermo(p, 64, r->iz, r->itemp, r->ipres, r->ivap, r->irho, &r->nigra));
    chute_profile_destroy(p);

    /* A message with numbers (%g and %.15g of chute_i_check_range). */
    chute_payload *pl = NULL;
    assert_ok(chute_payload_create(&pl, NULL, 0));
    assert_status(chute_payload_set_mass(pl, -1.5), CHUTE_E_INVALID_ARG);
    snprintf(r->message, sizeof r->message, "%s", chute_payload_last_error(pl));
    chute_payload_destroy(pl);
}

static int same(const double *a, const double *b, size_t n) { return memcmp(a, b, n * sizeof *a) == 0; }

static void same_readings(const readings *a, const readings *b)
{
    assert_int_equal(a->ncanopy, b->ncanopy);
    assert_int_equal(a->nwind, b->nwind);
    assert_int_equal(a->nthermo, b->nthermo);
    assert_int_equal(a->nsounding, b->nsounding);
    assert_true(same(a->alpha, b->alpha, 8) && same(a->ct, b->ct, 8) && same(a->cn, b->cn, 8));
    assert_true(same(a->z, b->z, 8) && same(a->east, b->east, 8) && same(a->north, b->north, 8));
    assert_true(same(a->tz, b->tz, 8) && same(a->temp, b->temp, 8) && same(a->pres, b->pres, 8));
    assert_true(same(a->vap, b->vap, 8) && same(a->rho, b->rho, 8));
    assert_true(same(a->sz, b->sz, 32) && same(a->seast, b->seast, 32) && same(a->snorth, b->snorth, 32));
    assert_true(same(&a->sground, &b->sground, 1));
    assert_int_equal(a->nigra, b->nigra);
    assert_true(same(a->iz, b->iz, 64) && same(a->itemp, b->itemp, 64) && same(a->ipres, b->ipres, 64));
    assert_true(same(a->ivap, b->ivap, 64) && same(a->irho, b->irho, 64));
    assert_string_equal(a->message, b->message);
}

/* The values the files spell (decimal literals: the compiler rounds them as strtod does). */
static void expected_values(const readings *r)
{
    assert_int_equal(r->ncanopy, 4);
    const double alpha[] = {0, 12.5, 90, 180}, ct[] = {0.8, 0.75, 0.1, -0.3}, cn[] = {0, 0.125, 1.5, 0.0};
    assert_true(same(r->alpha, alpha, 4) && same(r->ct, ct, 4) && same(r->cn, cn, 4));
    assert_int_equal(r->nwind, 3);
    assert_int_equal(r->nthermo, 3);
    const double z[] = {0, 100.5, 1500};
    assert_true(same(r->z, z, 3) && same(r->tz, z, 3));
    /* From 270 deg (west) at 5.5 m/s: toward east; the others by the same conversion. */
    assert_near(r->east[0], 5.5, 1e-12);
    assert_near(r->north[0], 0.0, 1e-12);
    assert_near(hypot(r->east[1], r->north[1]), 6.25, 1e-12);
    assert_near(hypot(r->east[2], r->north[2]), 12.125, 1e-12);
    assert_near(r->temp[0], 288.4, 1e-9);
    assert_near(r->temp[2], 278.9, 1e-9);
    assert_near(r->pres[0], 101325.0, 1e-7);
    assert_near(r->pres[2], 85050.0, 1e-7);
    /* The sounding: 11 levels, of which 2 lack wind; its station elevation 4.0 m. */
    assert_true(r->nsounding >= 8);
    assert_near(r->sground, 4.0, 0.0);
    assert_true(r->nigra >= 2);
    assert_contains(r->message, "got -1.5");
}

static void *read_in_thread(void *arg)
{
    readings *r = arg;
    /* This thread alone in the comma locale (uselocale), the process's as well. */
    locale_t loc = newlocale(LC_ALL_MASK, comma_locale, (locale_t)0);
    assert_true(loc != (locale_t)0);
    locale_t old = uselocale(loc);
    read_all(r);
    /* The library gave the thread its locale back. */
    r->message[sizeof r->message - 1] = strcmp(localeconv()->decimal_point, ",") == 0 ? 'y' : 'n';
    uselocale(old);
    freelocale(loc);
    return NULL;
}

static void test_comma_locale(void **state)
{
    (void)state;
    write_temp(canopy_csv, sizeof canopy_csv, canopy_text);
    write_temp(profile_csv, sizeof profile_csv, profile_text);
    static readings in_c, in_comma, in_thread;
    setlocale(LC_ALL, "C");
    read_all(&in_c);
    expected_values(&in_c);

    comma_locale = chute_test_comma_locale();
    if (!comma_locale) {
        unlink(canopy_csv);
        unlink(profile_csv);
        fprintf(stderr, "test_locale: no decimal-comma locale is installed (tried de_DE.UTF-8, fr_FR.UTF-8, ...; "
                        "Debian: apt-get install locales-all): skipped\n");
        skip();
    }
    /* The locale does what the test is about: plain strtod stops at the '.'. */
    assert_true(strtod("1.5", NULL) == 1.0);
    read_all(&in_comma);
    same_readings(&in_c, &in_comma);
    expected_values(&in_comma);
    /* The caller's locale is as it was. */
    assert_string_equal(localeconv()->decimal_point, ",");
    assert_true(strtod("1,5", NULL) == 1.5);

    pthread_t t;
    assert_int_equal(pthread_create(&t, NULL, read_in_thread, &in_thread), 0);
    assert_int_equal(pthread_join(t, NULL), 0);
    assert_int_equal(in_thread.message[sizeof in_thread.message - 1], 'y');
    in_thread.message[sizeof in_thread.message - 1] = '\0';
    same_readings(&in_c, &in_thread);

    setlocale(LC_ALL, "C");
    unlink(canopy_csv);
    unlink(profile_csv);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_comma_locale),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
