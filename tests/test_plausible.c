/*
 * Plausible weather (lib/mc/plausible.c, docs/reliability.md "Plausible weather"): soundings,
 * CSV profiles and the profile setters refuse what the Earth's atmosphere cannot have, with
 * file:line (or the level) and the value; CHUTE_PLAUSIBILITY_OFF takes it. Each case starts
 * from the real sample files of tests/data (which load in both modes) and changes one value.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "test_util.h"

static const char *wyoming_path = CHUTE_SOURCE_DIR "/tests/data/wyoming-sample.txt";
static const char *igra_path = CHUTE_SOURCE_DIR "/tests/data/igra2-sample.txt";

static chute_profile *new_profile(int mode)
{
    chute_profile *p = NULL;
    assert_ok(chute_profile_create(&p, NULL, 0));
    assert_ok(chute_profile_set_plausibility(p, mode));
    return p;
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *s = malloc((size_t)n + 1);
    assert_non_null(s);
    assert_int_equal(fread(s, 1, (size_t)n, f), (size_t)n);
    s[n] = '\0';
    fclose(f);
    return s;
}

/* The file at src with the first `from` replaced by `to` (same length or not), into a temporary. */
static void variant(const char *src, const char *from, const char *to, char *out, size_t size)
{
    char *s = slurp(src);
    char *at = strstr(s, from);
    assert_non_null(at);
    snprintf(out, size, "/tmp/chute-plausible-XXXXXX");
    int fd = mkstemp(out);
    assert_true(fd >= 0);
    FILE *f = fdopen(fd, "w");
    fwrite(s, 1, (size_t)(at - s), f);
    fputs(to, f);
    fputs(at + strlen(from), f);
    fclose(f);
    free(s);
}

static void write_text(char *out, size_t size, const char *text)
{
    snprintf(out, size, "/tmp/chute-plausible-XXXXXX");
    int fd = mkstemp(out);
    assert_true(fd >= 0);
    FILE *f = fdopen(fd, "w");
    fputs(text, f);
    fclose(f);
}

/* Reads path in both modes: refused in earth mode with every `want` in the message, read when off. */
static void refused_then_taken(const char *path, int igra, const char *const *want, int nwant)
{
    chute_profile *p = new_profile(CHUTE_PLAUSIBILITY_EARTH);
    int rc = igra ? chute_profile_read_igra2(p, path, 0, 0, 0, 0) : chute_profile_read_wyoming(p, path);
    assert_status(rc, CHUTE_E_PARSE);
    for (int i = 0; i < nwant; i++) assert_contains(chute_profile_last_error(p), want[i]);
    size_t n = 9;
    assert_ok(chute_profile_get_thermo(p, 0, NULL, NULL, NULL, NULL, NULL, &n));
    assert_int_equal(n, 0); /* nothing installed */
    chute_profile_destroy(p);
    p = new_profile(CHUTE_PLAUSIBILITY_OFF);
    rc = igra ? chute_profile_read_igra2(p, path, 0, 0, 0, 0) : chute_profile_read_wyoming(p, path);
    assert_ok(rc);
    chute_profile_destroy(p);
}

static void test_samples_load(void **state)
{
    (void)state;
    for (int mode = 0; mode < 2; mode++) {
        chute_profile *p = new_profile(mode);
        assert_ok(chute_profile_read_wyoming(p, wyoming_path));
        assert_ok(chute_profile_read_wyoming(p, CHUTE_SOURCE_DIR "/examples/sounding-wyoming.txt"));
        assert_ok(chute_profile_read_igra2(p, igra_path, 0, 0, 0, 0));
        chute_profile_destroy(p);
    }
}

/* The sounding of the issue: TEMP 517.6 C. Line 13 of the sample is the 850 hPa level. */
static void test_wyoming_hot(void **state)
{
    (void)state;
    char path[64];
    variant(wyoming_path, "  850.0   1551   16.2", "  850.0   1551  517.6", path, sizeof path);
    const char *want[] = {path, ":13:", "temperature 790.75 K (517.6 C)", "150 .. 350 K below 50 km"};
    refused_then_taken(path, 0, want, 4);
    unlink(path);
}

/* Pressure rising with height: 850 hPa written 1020 hPa (density 1.2 x what it was). */
static void test_wyoming_pressure_rises(void **state)
{
    (void)state;
    char path[64];
    variant(wyoming_path, "  850.0   1551", " 1020.0   1551", path, sizeof path);
    const char *want[] = {":13:", "pressure 102000 Pa", "not below the 90000 Pa of line 12", "fall with height"};
    refused_then_taken(path, 0, want, 4);
    unlink(path);
}

/* A repeated height: with the check off, the first level at a height is used (as before). */
static void test_wyoming_repeated_height(void **state)
{
    (void)state;
    char path[64];
    variant(wyoming_path, "  850.0   1551", "  850.0   1065", path, sizeof path);
    const char *want[] = {":13:", "height", "repeats that of line 12"};
    refused_then_taken(path, 0, want, 3);
    unlink(path);
}

/* IGRA 2: a wind of 180 m/s (WSPD in 0.1 m/s): the record's line named. */
static void test_igra2_wind(void **state)
{
    (void)state;
    char *s = slurp(igra_path);
    /* The first record with a wind: its WSPD field (columns 47-51) set to 1800. */
    char *line = strchr(s, '\n') + 1;
    int lineno = 2;
    while (line && strlen(line) > 51 && strncmp(line + 46, "-9999", 5) == 0) {
        line = strchr(line, '\n') + 1;
        lineno++;
    }
    assert_true(strlen(line) > 51);
    memcpy(line + 46, " 1800", 5);
    char path[64];
    write_text(path, sizeof path, s);
    free(s);
    char where[16];
    snprintf(where, sizeof where, ":%d: ", lineno);
    const char *want[] = {where, "wind speed 180 m/s", "above the plausible 150 m/s"};
    refused_then_taken(path, 1, want, 3);
    unlink(path);
}

/* CSV: a density out of the band (3 bar at the ground), a wind too strong, a dewpoint above T. */
static void test_csv(void **state)
{
    (void)state;
    static const struct { const char *text, *want; } c[] = {
        {"altitude_m,temperature_K,pressure_Pa\n0,288,101325\n1000,281,105000\n", ":3: pressure 105000 Pa"},
        {"altitude_m,temperature_K,pressure_Pa\n0,288,300000\n", "density 3.629 kg/m^3"},
        {"altitude_m,temperature_C\n0,15\n5000,-150\n", ":3: temperature 123.15 K"},
        {"altitude_m,u_m_s,v_m_s\n0,3,4\n9000,120,100\n", ":3: wind speed 156.205 m/s"},
        {"altitude_m,temperature_C,dewpoint_C\n0,15,15.4\n", ""}, /* a rounded saturation: taken */
        {"altitude_m,temperature_C,dewpoint_C\n0,15,17\n", ":2:"}, /* refused by the reader, both modes */
    };
    for (size_t i = 0; i < sizeof c / sizeof c[0]; i++) {
        char path[64];
        write_text(path, sizeof path, c[i].text);
        chute_profile *p = new_profile(CHUTE_PLAUSIBILITY_EARTH);
        int rc = chute_profile_read_csv(p, path);
        if (!c[i].want[0]) {
            assert_ok(rc);
        } else {
            assert_status(rc, CHUTE_E_PARSE);
            assert_contains(chute_profile_last_error(p), path);
            assert_contains(chute_profile_last_error(p), c[i].want);
        }
        chute_profile_destroy(p);
        p = new_profile(CHUTE_PLAUSIBILITY_OFF);
        rc = chute_profile_read_csv(p, path);
        if (i == 5) assert_status(rc, CHUTE_E_PARSE);
        else assert_ok(rc);
        chute_profile_destroy(p);
        unlink(path);
    }
}

/* The setters (the path of libchute_grib and of a program's own arrays): the level by index. */
static void test_setters(void **state)
{
    (void)state;
    chute_profile *p = new_profile(CHUTE_PLAUSIBILITY_EARTH);
    assert_ok(chute_profile_set_unit(p, "height", "m"));
    assert_ok(chute_profile_set_unit(p, "height_reference", "msl"));
    assert_ok(chute_profile_set_unit(p, "temperature", "K"));
    assert_ok(chute_profile_set_unit(p, "pressure", "Pa"));
    assert_ok(chute_profile_set_unit(p, "speed", "m/s"));
    const double z[3] = {0, 1000, 2000}, t[3] = {288, 1281, 275}, pr[3] = {101325, 89876, 79501};
    assert_status(chute_profile_set_thermo(p, 3, z, t, pr, NULL, NULL), CHUTE_E_INVALID_ARG);
    assert_contains(chute_profile_last_error(p), "level 1 (at 1000 m): temperature 1281 K");
    const double t_ok[3] = {288, 281.5, 275}, p_up[3] = {101325, 89876, 95000};
    assert_status(chute_profile_set_thermo(p, 3, z, t_ok, p_up, NULL, NULL), CHUTE_E_INVALID_ARG);
    assert_contains(chute_profile_last_error(p), "level 2 (at 2000 m): pressure 95000 Pa is not below the 89876 Pa");
    assert_ok(chute_profile_set_thermo(p, 3, z, t_ok, pr, NULL, NULL));
    const double u[3] = {0, 160, 0}, v[3] = {0, 0, 0};
    assert_status(chute_profile_set_wind_components(p, 3, z, u, v), CHUTE_E_INVALID_ARG);
    assert_contains(chute_profile_last_error(p), "level 1 (at 1000 m): wind speed 160 m/s");
    assert_ok(chute_profile_set_plausibility(p, CHUTE_PLAUSIBILITY_OFF));
    assert_ok(chute_profile_set_wind_components(p, 3, z, u, v));
    assert_ok(chute_profile_set_thermo(p, 3, z, t, pr, NULL, NULL));
    /* The mode travels with a clone; a bad mode is refused, the old one kept. */
    chute_profile *c = NULL;
    assert_ok(chute_profile_clone(p, &c, NULL, 0));
    int mode = -1;
    assert_ok(chute_profile_get_plausibility(c, &mode));
    assert_int_equal(mode, CHUTE_PLAUSIBILITY_OFF);
    assert_status(chute_profile_set_plausibility(c, 7), CHUTE_E_INVALID_ARG);
    assert_contains(chute_profile_last_error(c), "got 7");
    assert_ok(chute_profile_get_plausibility(c, &mode));
    assert_int_equal(mode, CHUTE_PLAUSIBILITY_OFF);
    chute_profile_destroy(c);
    chute_profile_destroy(p);
}

/* The bands as stated: at sea level 0.5 and 2 times the U.S. 1976 density 1.225 kg/m^3. */
static void test_limits(void **state)
{
    (void)state;
    double tlo, thi, rlo, rhi, w;
    assert_ok(chute_weather_plausible_limits(0.0, &tlo, &thi, &rlo, &rhi, &w));
    assert_near(tlo, 150.0, 0.0);
    assert_near(thi, 350.0, 0.0);
    assert_near(rlo, 0.5 * 1.225, 1e-3); /* U.S. 1976 sea level to its 4 digits */
    assert_near(rhi, 2.0 * 1.225, 1e-3);
    assert_near(w, 150.0, 0.0);
    assert_ok(chute_weather_plausible_limits(60000.0, &tlo, &thi, NULL, NULL, NULL));
    assert_near(tlo, 90.0, 0.0);
    assert_near(thi, 400.0, 0.0);
    assert_status(chute_weather_plausible_limits(NAN, NULL, NULL, NULL, NULL, NULL), CHUTE_E_INVALID_ARG);
    /* Every level of U.S. 1976 itself, 0 .. 86 km, is plausible (a standard day). */
    extern void chute_i_us76(double z, double *rho, double *p, double *t);
    for (double z = 0.0; z <= 86000.0; z += 500.0) {
        double p, t;
        chute_i_us76(z, NULL, &p, &t);
        char why[256];
        int rc = chute_weather_check_level(CHUTE_PLAUSIBILITY_EARTH, z, t, p, 0.0, 10.0, 0.0, why, sizeof why);
        if (rc != CHUTE_OK) fail_msg("U.S. 1976 at %g m refused: %s", z, why);
    }
    char why[256];
    assert_status(chute_weather_check_level(CHUTE_PLAUSIBILITY_EARTH, 0.0, 288.15, 101325.0, 3000.0, NAN, NAN, why,
                                            sizeof why),
                  CHUTE_E_INVALID_ARG);
    assert_contains(why, "above saturation"); /* e_s(15 C) is 1705 Pa */
    assert_status(chute_weather_check_level(3, 0, NAN, NAN, NAN, NAN, NAN, why, sizeof why), CHUTE_E_INVALID_ARG);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_samples_load),         cmocka_unit_test(test_wyoming_hot),
        cmocka_unit_test(test_wyoming_pressure_rises), cmocka_unit_test(test_wyoming_repeated_height),
        cmocka_unit_test(test_igra2_wind),           cmocka_unit_test(test_csv),
        cmocka_unit_test(test_setters),              cmocka_unit_test(test_limits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
