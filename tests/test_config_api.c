/*
 * libchute_config (lib/config/chute/config.h): a config loaded through the library runs the
 * Monte Carlo study `chute mc` runs, to the bit (on examples with a profile, deployment stages
 * and an ensemble too); its errors come back in buffers, naming
 * file:line:column and the key, and nothing is printed; overrides are checked as the file's
 * keys are and a refused one leaves the config as it was; no leaks over many cycles; in a
 * decimal-comma locale (an application's setlocale) the same numbers and runs, to the bit.
 * Built only with the component (CHUTE_WITH_CONFIG); linked against the shared libraries.
 */
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "chute/config.h"
#include "test_util.h"

#define QUICK CHUTE_SOURCE_DIR "/examples/quick.yaml"

/* Runs mc's samples with the landing x, y bound; *n gets the sample count. */
static void run_landings(chute_mc *mc, double **x, double **y, size_t *n)
{
    assert_ok(chute_mc_get_samples(mc, n));
    *x = calloc(*n, sizeof **x);
    *y = calloc(*n, sizeof **y);
    assert_non_null(*x);
    assert_non_null(*y);
    assert_ok(chute_mc_bind_column(mc, CHUTE_MC_LAND_X, *x, *n, 1));
    assert_ok(chute_mc_bind_column(mc, CHUTE_MC_LAND_Y, *y, *n, 1));
    assert_ok(chute_mc_run(mc));
}

static int same_bits(double a, double b) { return memcmp(&a, &b, sizeof a) == 0; }

/*
 * The old tool's landings of `chute mc examples/quick.yaml --samples 60` (tests/cli/
 * test_golden.sh, rows 0 and 59, as text): the library's run of the same file and override
 * must give them, parsed back from their round-trip decimal text, to the bit.
 */
static void test_quick_matches_pinned_rows(void **state)
{
    (void)state;
    chute_config *cfg = NULL;
    char err[512] = "";
    assert_ok(chute_config_load(QUICK, &cfg, err, sizeof err));
    assert_string_equal(err, "");
    assert_ok(chute_config_set(cfg, "samples", "60"));
    chute_mc *mc = NULL;
    assert_ok(chute_config_get_mc(cfg, &mc));
    double *x, *y;
    size_t n;
    run_landings(mc, &x, &y, &n);
    assert_int_equal(n, 60);
    assert_true(same_bits(x[0], strtod("-3.3060848150758719", NULL)));
    assert_true(same_bits(y[0], strtod("-6.757548119600834", NULL)));
    assert_true(same_bits(x[59], strtod("-5.472536322611222", NULL)));
    assert_true(same_bits(y[59], strtod("-2.4816963085497554", NULL)));
    free(x);
    free(y);
    chute_config_destroy(cfg);
}

#ifdef CHUTE_CLI_PATH
/* One CSV field as a double: "" is NaN (the tool writes a NaN as nothing). */
static double field(const char *s, const char **next)
{
    const char *comma = strchr(s, ',');
    double v = s == comma || *s == '\n' ? NAN : strtod(s, NULL);
    *next = comma ? comma + 1 : s + strlen(s);
    return v;
}

static int same_landing(double a, double b) { return (isnan(a) && isnan(b)) || same_bits(a, b); }

/*
 * Every landing of `chute mc CONFIG --samples N` (its landings.csv: round-trip decimals, so
 * the text gives the bits back) = the landings of the API's run of CONFIG with samples = N.
 */
static void compare_with_cli(const char *config, size_t samples)
{
    char dir[] = "/tmp/chute-config-test.XXXXXX";
    assert_non_null(mkdtemp(dir));
    char cmd[2048], path[1100];
    snprintf(cmd, sizeof cmd, "'%s' mc '%s' --samples %zu --out '%s/out' --quiet >/dev/null", CHUTE_CLI_PATH, config,
             samples, dir);
    assert_int_equal(system(cmd), 0);
    snprintf(path, sizeof path, "%s/out/landings.csv", dir);

    chute_config *cfg = NULL;
    char err[1024] = "";
    if (chute_config_load(config, &cfg, err, sizeof err) != CHUTE_OK) fail_msg("%s: %s", config, err);
    char text[32];
    snprintf(text, sizeof text, "%zu", samples);
    assert_ok(chute_config_set(cfg, "samples", text));
    chute_mc *mc = NULL;
    if (chute_config_get_mc(cfg, &mc) != CHUTE_OK) fail_msg("%s: %s", config, chute_config_last_error(cfg));
    double *x, *y;
    size_t n;
    run_landings(mc, &x, &y, &n);
    assert_int_equal(n, samples);

    FILE *f = fopen(path, "r");
    assert_non_null(f);
    char line[4096];
    assert_non_null(fgets(line, sizeof line, f)); /* header */
    size_t rows = 0, landed = 0;
    while (fgets(line, sizeof line, f)) {
        const char *p = line;
        size_t i = (size_t)field(p, &p);
        assert_true(i < n);
        double cx = field(p, &p), cy = field(p, &p);
        if (!same_landing(cx, x[i]) || !same_landing(cy, y[i]))
            fail_msg("%s, sample %zu: chute mc %.17g %.17g, API %.17g %.17g", config, i, cx, cy, x[i], y[i]);
        rows++;
        landed += !isnan(cx);
    }
    fclose(f);
    assert_int_equal(rows, n);
    assert_true(landed > n / 2); /* a comparison of landings, not of failures */
    free(x);
    free(y);
    chute_config_destroy(cfg);
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
}
#endif

/*
 * The API's runs = the tool's, on the examples that exercise the config's parts: quick.yaml
 * (gusts, geographic release), sounding.yaml (a measured profile, atmosphere of the day,
 * uncertain wind), airdrop.yaml (deployment stages), and a two-member ensemble whose CSV
 * members are found next to the config (relative paths).
 */
static void test_matches_cli(void **state)
{
    (void)state;
#ifndef CHUTE_CLI_PATH
    skip();
#else
    compare_with_cli(QUICK, 40);
    compare_with_cli(CHUTE_SOURCE_DIR "/examples/sounding.yaml", 12);
    compare_with_cli(CHUTE_SOURCE_DIR "/examples/airdrop.yaml", 12);
    char dir[] = "/tmp/chute-config-ens.XXXXXX", path[256];
    assert_non_null(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/east.csv", dir);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs("height_m_msl,u_m_s,v_m_s\n0,5,0\n500,5,0\n", f);
    assert_int_equal(fclose(f), 0);
    snprintf(path, sizeof path, "%s/north.csv", dir);
    assert_non_null(f = fopen(path, "w"));
    fputs("height_m_msl,u_m_s,v_m_s\n0,0,5\n500,0,5\n", f);
    assert_int_equal(fclose(f), 0);
    snprintf(path, sizeof path, "%s/ensemble.yaml", dir);
    assert_non_null(f = fopen(path, "w"));
    fputs("ensemble:\n  - {csv: east.csv}\n  - {csv: north.csv, weight: 2}\n"
          "wind: {gust: {mode: 3d, psi_m_s: 4, zone_thickness_m: 50, z_top_m: 200}}\n"
          "release: {altitude_m: 150}\nseed: 3\n", f);
    assert_int_equal(fclose(f), 0);
    compare_with_cli(path, 16);
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
    assert_int_equal(system(cmd), 0);
#endif
}

/* Runs load(path) with fd 2 sent to a file; returns what was written there (malloc'd). */
static char *stderr_of_load(const char *path, int *rc, chute_config **cfg, char *err, size_t size)
{
    char name[] = "/tmp/chute-config-stderr.XXXXXX";
    int fd = mkstemp(name);
    assert_true(fd >= 0);
    fflush(stderr);
    int saved = dup(2);
    assert_true(saved >= 0);
    assert_true(dup2(fd, 2) >= 0);
    *rc = chute_config_load(path, cfg, err, size);
    fflush(stderr);
    assert_true(dup2(saved, 2) >= 0);
    close(saved);
    char *text = calloc(4096, 1);
    assert_non_null(text);
    assert_true(lseek(fd, 0, SEEK_SET) == 0);
    ssize_t got = read(fd, text, 4095);
    assert_true(got >= 0);
    close(fd);
    unlink(name);
    return text;
}

static void write_file(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    assert_int_equal(fclose(f), 0);
}

/* A bad value: "file:line:col: key: ..." in errbuf, NULL handle, nothing on stderr. */
static void test_bad_file(void **state)
{
    (void)state;
    char path[] = "/tmp/chute-config-bad.XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
    write_file(path, "samples: 10\nwind:\n  gust: {mode: 2d, psi_m_s: -1}\n");
    chute_config *cfg = (chute_config *)1;
    char err[512] = "x";
    int rc;
    char *printed = stderr_of_load(path, &rc, &cfg, err, sizeof err);
    assert_int_equal(rc, CHUTE_E_PARSE);
    assert_null(cfg);
    assert_string_equal(printed, "");
    char want[600];
    snprintf(want, sizeof want, "%s:3:29: wind.gust.psi_m_s: must be >= 0, got -1", path);
    assert_string_equal(err, want);
    free(printed);

    /* A syntax error: libyaml's place and problem. */
    write_file(path, "samples: [1, 2\n");
    printed = stderr_of_load(path, &rc, &cfg, err, sizeof err);
    assert_int_equal(rc, CHUTE_E_PARSE);
    assert_string_equal(printed, "");
    snprintf(want, sizeof want, "%s:2:1: YAML syntax error", path);
    assert_contains(err, want);
    free(printed);

    /* A short errbuf gets the start of the message, terminated. */
    write_file(path, "wind:\n  gust: {psi_m_s: -1}\n");
    char small[8];
    assert_int_equal(chute_config_load(path, &cfg, small, sizeof small), CHUTE_E_PARSE);
    assert_int_equal(strlen(small), sizeof small - 1);
    assert_memory_equal(small, path, sizeof small - 1);
    unlink(path);
}

static void test_missing_file(void **state)
{
    (void)state;
    chute_config *cfg = NULL;
    char err[512] = "";
    int rc;
    char *printed = stderr_of_load("/nonexistent/case.yaml", &rc, &cfg, err, sizeof err);
    assert_int_equal(rc, CHUTE_E_IO);
    assert_null(cfg);
    assert_string_equal(printed, "");
    assert_string_equal(err, "chute: cannot open config '/nonexistent/case.yaml': No such file or directory");
    free(printed);
    assert_int_equal(chute_config_load(QUICK, NULL, err, sizeof err), CHUTE_E_INVALID_ARG);
    /* NULL path: the built-in default (case P). */
    assert_ok(chute_config_load(NULL, &cfg, err, sizeof err));
    const char *dir = NULL;
    assert_ok(chute_config_get_output_dir(cfg, &dir));
    assert_string_equal(dir, "chute-out");
    chute_config_destroy(cfg);
}

/* Landings of a 6-sample run of cfg, into x, y. */
static void six_landings(chute_config *cfg, double x[6], double y[6])
{
    chute_mc *mc = NULL;
    assert_ok(chute_config_get_mc(cfg, &mc));
    assert_ok(chute_mc_set_samples(mc, 6));
    double *px, *py;
    size_t n;
    run_landings(mc, &px, &py, &n);
    memcpy(x, px, 6 * sizeof *x);
    memcpy(y, py, 6 * sizeof *y);
    free(px);
    free(py);
}

static void test_set(void **state)
{
    (void)state;
    chute_config *cfg = NULL, *ref = NULL;
    char err[512] = "";
    assert_ok(chute_config_load(QUICK, &cfg, err, sizeof err));
    assert_ok(chute_config_load(QUICK, &ref, err, sizeof err));
    /* Good: the run changes as the value says (psi 4 halves the gusts of psi 8: a smaller spread). */
    assert_ok(chute_config_set(cfg, "wind.gust.psi_m_s", "4"));
    assert_string_equal(chute_config_last_error(cfg), "");
    double x4[6], y4[6], x8[6], y8[6];
    six_landings(cfg, x4, y4);
    six_landings(ref, x8, y8);
    double s4 = 0, s8 = 0;
    for (int i = 0; i < 6; i++) s4 += x4[i] * x4[i] + y4[i] * y4[i], s8 += x8[i] * x8[i] + y8[i] * y8[i];
    assert_true(s4 < s8);
    /* A list value as YAML flow text; a mapping; one field of it. */
    assert_ok(chute_config_set(cfg, "outputs.radii_m", "[5, 10]"));
    assert_ok(chute_config_set(cfg, "uncertain.ct_scale", "{distribution: uniform, low: 1, high: 1}"));
    assert_ok(chute_config_set(cfg, "uncertain.ct_scale.high", "1"));
    assert_int_equal(chute_config_set(cfg, "uncertain.ct_scale.low", "2"), CHUTE_E_INVALID_ARG);
    assert_string_equal(chute_config_last_error(cfg),
                        "--set uncertain.ct_scale.low=2: uncertain.ct_scale: needs low <= high, got low 2, high 1");

    /* Bad: the file's message shape, naming the override; the config stays as it was. */
    assert_int_equal(chute_config_set(cfg, "wind.gust.psi_m_s", "-1"), CHUTE_E_INVALID_ARG);
    assert_string_equal(chute_config_last_error(cfg), "--set wind.gust.psi_m_s=-1: wind.gust.psi_m_s: must be >= 0, got -1");
    double xa[6], ya[6];
    six_landings(cfg, xa, ya);
    for (int i = 0; i < 6; i++) assert_true(same_bits(xa[i], x4[i]) && same_bits(ya[i], y4[i]));
    /* The getters write nothing: the refused set's message stays until the next set. */
    assert_string_equal(chute_config_last_error(cfg), "--set wind.gust.psi_m_s=-1: wind.gust.psi_m_s: must be >= 0, got -1");

    assert_int_equal(chute_config_set(cfg, "wind.gust.psi", "4"), CHUTE_E_INVALID_ARG);
    assert_contains(chute_config_last_error(cfg), "--set wind.gust.psi=4: wind.gust.psi: unknown key");
    assert_int_equal(chute_config_set(cfg, "wind.gust.mode", "4d"), CHUTE_E_INVALID_ARG);
    assert_contains(chute_config_last_error(cfg), "wind.gust.mode: expected 2d, 3d or none, got '4d'");
    assert_int_equal(chute_config_set(cfg, "samples", "\"40\""), CHUTE_E_INVALID_ARG);
    assert_int_equal(chute_config_set(cfg, "release.position_m", "[0, 0]"), CHUTE_E_INVALID_ARG);
    assert_contains(chute_config_last_error(cfg), "release.position_m");
    /* A rule between keys: the ground above the release. */
    assert_int_equal(chute_config_set(cfg, "release.ground_altitude_m", "500"), CHUTE_E_INVALID_ARG);
    assert_contains(chute_config_last_error(cfg), "must be above release.ground_altitude_m");
    assert_int_equal(chute_config_set(cfg, NULL, "1"), CHUTE_E_INVALID_ARG);
    assert_int_equal(chute_config_set(cfg, "samples", NULL), CHUTE_E_INVALID_ARG);
    six_landings(cfg, xa, ya);
    for (int i = 0; i < 6; i++) assert_true(same_bits(xa[i], x4[i]) && same_bits(ya[i], y4[i]));

    /* The handles are the config's: sim and wind are there too. */
    chute_sim *sim = NULL;
    chute_wind *wind = NULL;
    assert_ok(chute_config_get_sim(cfg, &sim));
    assert_ok(chute_config_get_wind(cfg, &wind));
    assert_non_null(sim);
    assert_non_null(wind);
    chute_config_destroy(cfg);
    chute_config_destroy(ref);
    chute_config_destroy(NULL);
}

/* The file's decimals (quick.yaml: 0.02, 52.0), an override's, and the YAML text that setting
 * one field of an uncertain input writes itself (its other field, %.17g) in the C locale and
 * in a decimal-comma one: the same inputs and landings, to the bit. */
static void locale_run(double *a, double *b, double x[6], double y[6])
{
    chute_config *cfg = NULL;
    char err[512] = "";
    int rc = chute_config_load(QUICK, &cfg, err, sizeof err);
    if (rc != CHUTE_OK) fail_msg("%s", err);
    assert_ok(chute_config_set(cfg, "wind.gust.psi_m_s", "4.5"));
    assert_ok(chute_config_set(cfg, "uncertain.ct_scale", "{distribution: normal, mean: 1.05, sd: 0.02}"));
    rc = chute_config_set(cfg, "uncertain.ct_scale.sd", "0.025");
    if (rc != CHUTE_OK) fail_msg("%s", chute_config_last_error(cfg));
    /* A message with a number of the schema's bounds and one of the library's. */
    assert_int_equal(chute_config_set(cfg, "wind.gust.psi_m_s", "-0.5"), CHUTE_E_INVALID_ARG);
    assert_contains(chute_config_last_error(cfg), "got -0.5");
    chute_mc *mc = NULL;
    assert_ok(chute_config_get_mc(cfg, &mc));
    int input = -1, dist = -1;
    assert_ok(chute_mc_input_find("ct_scale", &input));
    assert_ok(chute_mc_get_input(mc, input, &dist, a, b));
    assert_int_equal(dist, CHUTE_DIST_NORMAL);
    six_landings(cfg, x, y);
    chute_config_destroy(cfg);
}

static void test_comma_locale(void **state)
{
    (void)state;
    double a0, b0, x0[6], y0[6], a1, b1, x1[6], y1[6];
    setlocale(LC_ALL, "C");
    locale_run(&a0, &b0, x0, y0);
    assert_true(a0 == 1.05 && b0 == 0.025);
    if (!chute_test_comma_locale()) {
        fprintf(stderr, "test_config_api: no decimal-comma locale is installed (tried de_DE.UTF-8, fr_FR.UTF-8, ...; "
                        "Debian: apt-get install locales-all): the locale test is skipped\n");
        skip();
    }
    assert_true(strtod("1.5", NULL) == 1.0); /* the locale is one that breaks plain strtod */
    locale_run(&a1, &b1, x1, y1);
    assert_true(same_bits(a1, a0) && same_bits(b1, b0));
    for (int i = 0; i < 6; i++) assert_true(same_bits(x1[i], x0[i]) && same_bits(y1[i], y0[i]));
    setlocale(LC_ALL, "C");
}

/*
 * The handles are built by load and set, never by a getter: a getter only reads. A set that is
 * half of a pair (a heading whose speed comes next) succeeds; the getters then fail, with the
 * reason already in chute_config_last_error before any getter ran, and twice the same; the
 * other half builds the handles, which every later getter returns unchanged.
 */
static void test_getters_write_nothing(void **state)
{
    (void)state;
    chute_config *cfg = NULL;
    char err[512] = "";
    assert_ok(chute_config_load(QUICK, &cfg, err, sizeof err));
    chute_sim *sim = NULL, *sim2 = NULL;
    chute_mc *mc = NULL, *mc2 = NULL;
    chute_wind *wind = NULL;
    assert_ok(chute_config_get_sim(cfg, &sim));
    assert_ok(chute_config_get_sim(cfg, &sim2));
    assert_ptr_equal(sim, sim2);

    assert_ok(chute_config_set(cfg, "release.heading_deg", "90"));
    char why[1024];
    snprintf(why, sizeof why, "%s", chute_config_last_error(cfg));
    assert_contains(why, "release.heading_deg");
    sim = (chute_sim *)1;
    assert_int_equal(chute_config_get_sim(cfg, &sim), CHUTE_E_INVALID_ARG);
    assert_null(sim);
    assert_int_equal(chute_config_get_mc(cfg, &mc), CHUTE_E_INVALID_ARG);
    assert_int_equal(chute_config_get_wind(cfg, &wind), CHUTE_E_INVALID_ARG);
    assert_null(mc);
    assert_null(wind);
    assert_string_equal(chute_config_last_error(cfg), why);

    assert_ok(chute_config_set(cfg, "release.ground_speed_m_s", "40"));
    assert_string_equal(chute_config_last_error(cfg), "");
    assert_ok(chute_config_get_mc(cfg, &mc));
    assert_ok(chute_config_get_sim(cfg, &sim));
    assert_ok(chute_config_get_mc(cfg, &mc2));
    assert_ok(chute_config_get_sim(cfg, &sim2));
    assert_ptr_equal(mc, mc2);
    assert_ptr_equal(sim, sim2);
    /* The release the pair gave: 40 m/s toward the east. */
    double v[3];
    assert_ok(chute_sim_get_payload_state(sim, NULL, NULL, v, NULL));
    assert_true(fabs(v[0] - 40.0) < 1e-9 && fabs(v[1]) < 1e-9);

    /* A value each key accepts, that the library refuses when the handles are built: the set
     * succeeds, and the message is there at once. */
    assert_ok(chute_config_set(cfg, "max_steps", "10"));
    assert_contains(chute_config_last_error(cfg), "exceeds max_steps");
    assert_int_equal(chute_config_get_mc(cfg, &mc), CHUTE_E_INVALID_ARG);
    chute_config_destroy(cfg);
}

/* Many cycles (the ASan build finds any leak; flat memory otherwise). */
static void test_cycles(void **state)
{
    (void)state;
    for (int i = 0; i < 100; i++) {
        chute_config *cfg = NULL;
        char err[256];
        assert_ok(chute_config_load(QUICK, &cfg, err, sizeof err));
        if (i % 2) assert_ok(chute_config_set(cfg, "wind.gust.psi_m_s", "6"));
        if (i % 3 == 0) assert_int_equal(chute_config_set(cfg, "wind.gust.psi_m_s", "-6"), CHUTE_E_INVALID_ARG);
        chute_mc *mc = NULL;
        assert_ok(chute_config_get_mc(cfg, &mc));
        chute_config_destroy(cfg);
        assert_int_equal(chute_config_load("/nonexistent.yaml", &cfg, err, sizeof err), CHUTE_E_IO);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_quick_matches_pinned_rows),
        cmocka_unit_test(test_matches_cli),
        cmocka_unit_test(test_bad_file),
        cmocka_unit_test(test_missing_file),
        cmocka_unit_test(test_set),
        cmocka_unit_test(test_getters_write_nothing),
        cmocka_unit_test(test_cycles),
        cmocka_unit_test(test_comma_locale),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
