/*
 * The GRIB2 component (lib/grib, chute/grib.h): small pressure-level files written here with
 * ecCodes from its bundled sample regular_ll_pl_grib2, read back by the real reader. The
 * profile at a point between grid nodes must equal the bilinear interpolation computed by
 * hand from the values written; two files give the profile linear in time; the same
 * profile, to the bit, and messages with a '.' in a decimal-comma locale.
 */
#define _POSIX_C_SOURCE 200809L /* mkstemp */
#include <eccodes.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "chute/grib.h"
#include "chute/experimental.h"
#include "chute/geodesy.h"
#include "test_util.h"

#define NI 3
#define NJ 3
#define NLEV 3
static const long levels[NLEV] = {1000, 850, 700};
/* Grid: latitudes 45, 44.5, 44 (north to south, as GFS), longitudes 1, 1.5, 2. */
#define LAT1 45.0
#define LON1 1.0
#define DD 0.5

static double hot_850 = 0.0; /* added to the 850 hPa temperature (test_plausible) */

/* The value written for a field at node (i, j) of level k; shift makes a second forecast. */
static double value(const char *field, int i, int j, int k, double shift)
{
    if (strcmp(field, "u") == 0) return 2.0 + 0.5 * i - 0.25 * j + 3.0 * k + shift;
    if (strcmp(field, "v") == 0) return -1.0 + 0.75 * j + 0.125 * i * j - 1.0 * k - shift;
    if (strcmp(field, "w") == 0) return -0.4 + 0.2 * k + 0.01 * i; /* omega, Pa/s */
    if (strcmp(field, "gh") == 0) return (k == 0 ? 110.0 : k == 1 ? 1460.0 : 3010.0) + 2.0 * i + 4.0 * j + 20.0 * shift;
    return 288.0 - 6.5 * k - 0.25 * i + 0.5 * j + shift + (k == 1 ? hot_850 : 0.0); /* t */
}

/* The grid the writer writes (test_geo_field changes it, then puts it back) and its values. */
typedef double (*value_fn)(const char *field, int i, int j, int k, double shift);
typedef struct write_grid {
    int ni, nj;
    double lat1, lon1, dd;
    value_fn value;
} write_grid;
static write_grid wg = {NI, NJ, LAT1, LON1, DD, value};
#define WG_MAX 64

/* Writes the fields (those named in `fields`) on every level into path, valid at date hhmm (0: the sample's). */
static void write_grib_at(const char *path, const char *const *fields, int nfields, double shift, long date,
                          long hhmm)
{
    remove(path);
    for (int f = 0; f < nfields; f++)
        for (int k = 0; k < NLEV; k++) {
            codes_handle *h = codes_grib_handle_new_from_samples(NULL, "regular_ll_pl_grib2");
            assert_non_null(h);
            size_t len = strlen(fields[f]);
            assert_int_equal(codes_set_string(h, "shortName", fields[f], &len), 0);
            assert_int_equal(codes_set_long(h, "level", levels[k]), 0);
            assert_int_equal(codes_set_long(h, "Ni", wg.ni), 0);
            assert_int_equal(codes_set_long(h, "Nj", wg.nj), 0);
            assert_int_equal(codes_set_double(h, "latitudeOfFirstGridPointInDegrees", wg.lat1), 0);
            assert_int_equal(codes_set_double(h, "latitudeOfLastGridPointInDegrees", wg.lat1 - (wg.nj - 1) * wg.dd),
                             0);
            assert_int_equal(codes_set_double(h, "longitudeOfFirstGridPointInDegrees", wg.lon1), 0);
            assert_int_equal(codes_set_double(h, "longitudeOfLastGridPointInDegrees", wg.lon1 + (wg.ni - 1) * wg.dd),
                             0);
            assert_int_equal(codes_set_double(h, "iDirectionIncrementInDegrees", wg.dd), 0);
            assert_int_equal(codes_set_double(h, "jDirectionIncrementInDegrees", wg.dd), 0);
            assert_int_equal(codes_set_long(h, "bitsPerValue", 24), 0);
            if (date) {
                assert_int_equal(codes_set_long(h, "dataDate", date), 0);
                assert_int_equal(codes_set_long(h, "dataTime", hhmm), 0);
            }
            double v[WG_MAX];
            assert_true(wg.ni * wg.nj <= WG_MAX);
            for (int j = 0; j < wg.nj; j++)
                for (int i = 0; i < wg.ni; i++) v[j * wg.ni + i] = wg.value(fields[f], i, j, k, shift);
            assert_int_equal(codes_set_double_array(h, "values", v, (size_t)(wg.ni * wg.nj)), 0);
            assert_int_equal(codes_write_message(h, path, "a"), 0);
            codes_handle_delete(h);
        }
}

static void write_grib(const char *path, const char *const *fields, int nfields, double shift)
{
    write_grib_at(path, fields, nfields, shift, 0, 0);
}

static const char *const all_fields[4] = {"u", "v", "gh", "t"};

/* Bilinear by hand at (lat, lon) from the nodes written. */
static double by_hand(const char *field, int k, double lat, double lon, double shift)
{
    double x = (lon - LON1) / DD, y = (LAT1 - lat) / DD;
    int i = (int)floor(x), j = (int)floor(y);
    double fx = x - i, fy = y - j;
    return (1 - fx) * (1 - fy) * value(field, i, j, k, shift) + fx * (1 - fy) * value(field, i + 1, j, k, shift) +
           (1 - fx) * fy * value(field, i, j + 1, k, shift) + fx * fy * value(field, i + 1, j + 1, k, shift);
}

static double geometric(double h) { return 6356766.0 * h / (6356766.0 - h); }

static void temp_path(char *path, size_t size, const char *tag)
{
    snprintf(path, size, "/tmp/chute-grib-%s-XXXXXX", tag);
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    close(fd);
}

static void test_bilinear_round_trip(void **state)
{
    (void)state;
    char path[64];
    temp_path(path, sizeof path, "a");
    write_grib(path, all_fields, 4, 0.0);
    chute_profile *p = NULL;
    assert_ok(chute_profile_create(&p, NULL, 0));
    const double lat = 44.8, lon = 1.3; /* between nodes: fx = 0.6, fy = 0.4 */
    char err[512];
    int rc = chute_grib_read_profile(p, path, NULL, 0.0, lat, lon, err, sizeof err);
    if (rc != CHUTE_OK) fail_msg("%s", err);
    double z[8], e[8], n[8], tz[8], t[8], pr[8];
    size_t m;
    assert_ok(chute_profile_get_wind(p, 8, z, e, n, &m));
    assert_int_equal(m, NLEV);
    assert_ok(chute_profile_get_thermo(p, 8, tz, t, pr, NULL, NULL, &m));
    assert_int_equal(m, NLEV);
    /* 24-bit packing: values come back within range * 2^-24 of what was written. */
    for (int k = 0; k < NLEV; k++) {
        assert_near(e[k], by_hand("u", k, lat, lon, 0), 1e-5);
        assert_near(n[k], by_hand("v", k, lat, lon, 0), 1e-5);
        assert_near(z[k], geometric(by_hand("gh", k, lat, lon, 0)), 1e-3);
        assert_near(t[k], by_hand("t", k, lat, lon, 0), 1e-5);
        assert_true(pr[k] == (double)levels[k] * 100.0);
    }
    /* On a node: that node's values. */
    assert_ok(chute_grib_read_profile(p, path, NULL, 0.0, 44.5, 2.0, err, sizeof err));
    assert_ok(chute_profile_get_wind(p, 8, z, e, n, &m));
    assert_near(e[1], value("u", 2, 1, 1, 0), 1e-5);
    assert_ok(chute_profile_get_thermo(p, 8, tz, t, pr, NULL, NULL, &m));
    assert_near(t[1], value("t", 2, 1, 1, 0), 1e-5);
    /* A wind and an atmosphere from it. */
    chute_wind *w = NULL;
    chute_atmosphere *a = NULL;
    assert_ok(chute_wind_create(&w, NULL, 0));
    assert_ok(chute_atmosphere_create(&a, NULL, 0));
    assert_ok(chute_wind_set_mean_profile(w, p));
    assert_ok(chute_atmosphere_set_profile(a, p));
    double rho;
    assert_ok(chute_atmosphere_at(a, z[1], &rho, NULL, NULL, NULL));
    assert_near(rho, 85000.0 / (8.31432 / 0.0289644 * t[1]), 1e-9);
    chute_wind_destroy(w);
    chute_atmosphere_destroy(a);
    chute_profile_destroy(p);
    unlink(path);
}

static void test_linear_in_time(void **state)
{
    (void)state;
    char p0[64], p1[64];
    temp_path(p0, sizeof p0, "t0");
    temp_path(p1, sizeof p1, "t1");
    write_grib(p0, all_fields, 4, 0.0);
    write_grib(p1, all_fields, 4, 4.0);
    chute_profile *p = NULL;
    assert_ok(chute_profile_create(&p, NULL, 0));
    char err[512];
    const double lat = 44.2, lon = 1.9, f = 0.25;
    int rc = chute_grib_read_profile(p, p0, p1, f, lat, lon, err, sizeof err);
    if (rc != CHUTE_OK) fail_msg("%s", err);
    double z[8], e[8], n[8];
    size_t m;
    assert_ok(chute_profile_get_wind(p, 8, z, e, n, &m));
    for (int k = 0; k < NLEV; k++) {
        assert_near(e[k], 0.75 * by_hand("u", k, lat, lon, 0) + 0.25 * by_hand("u", k, lat, lon, 4.0), 1e-5);
        assert_near(n[k], 0.75 * by_hand("v", k, lat, lon, 0) + 0.25 * by_hand("v", k, lat, lon, 4.0), 1e-5);
    }
    assert_status(chute_grib_read_profile(p, p0, p1, 1.5, lat, lon, err, sizeof err), CHUTE_E_INVALID_ARG);
    assert_contains(err, "time fraction");
    chute_profile_destroy(p);
    unlink(p0);
    unlink(p1);
}

static void test_errors(void **state)
{
    (void)state;
    char path[64];
    temp_path(path, sizeof path, "bad");
    const char *const no_u[3] = {"v", "gh", "t"};
    write_grib(path, no_u, 3, 0.0);
    chute_profile *p = NULL;
    assert_ok(chute_profile_create(&p, NULL, 0));
    char err[512];
    assert_status(chute_grib_read_profile(p, path, NULL, 0.0, 44.5, 1.5, err, sizeof err), CHUTE_E_PARSE);
    assert_contains(err, "no UGRD (shortName u)");
    assert_contains(err, path);
    write_grib(path, all_fields, 4, 0.0);
    assert_status(chute_grib_read_profile(p, path, NULL, 0.0, 50.0, 1.5, err, sizeof err), CHUTE_E_PARSE);
    assert_contains(err, "latitude 50 is outside the grid");
    assert_status(chute_grib_read_profile(p, path, NULL, 0.0, 44.5, 5.0, err, sizeof err), CHUTE_E_PARSE);
    assert_contains(err, "longitude 5 is outside the grid");
    assert_status(chute_grib_read_profile(p, path, NULL, 0.0, NAN, 1.5, err, sizeof err), CHUTE_E_INVALID_ARG);
    FILE *f = fopen(path, "w");
    fputs("not a GRIB file\n", f);
    fclose(f);
    assert_status(chute_grib_read_profile(p, path, NULL, 0.0, 44.5, 1.5, err, sizeof err), CHUTE_E_PARSE);
    assert_contains(err, path);
    assert_status(chute_grib_read_profile(p, "/nonexistent.grib2", NULL, 0.0, 44.5, 1.5, err, sizeof err), CHUTE_E_IO);
    /* Nothing was set by the failures. */
    size_t m = 9;
    assert_ok(chute_profile_get_wind(p, 0, NULL, NULL, NULL, &m));
    assert_int_equal(m, 0);
    assert_non_null(strstr(chute_grib_decoder_version(), "ecCodes"));
    chute_profile_destroy(p);
    unlink(path);
}

static long file_size(const char *path)
{
    FILE *f = fopen(path, "rb");
    assert_non_null(f);
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fclose(f);
    return n;
}

/* Octets at offset off of the file replaced by b[0 .. n). */
static void patch(const char *path, long off, const void *b, size_t n)
{
    FILE *f = fopen(path, "r+b");
    assert_non_null(f);
    fseek(f, off, SEEK_SET);
    fwrite(b, 1, n, f);
    fclose(f);
}

/* A forecast of +1000 K at 850 hPa (density 0.27 kg/m^3 there): refused naming the level and
 * its messages; the profile's plausibility off takes it. */
static void test_plausible(void **state)
{
    (void)state;
    char path[64], err[512];
    temp_path(path, sizeof path, "hot");
    hot_850 = 1000.0;
    write_grib(path, all_fields, 4, 0.0);
    hot_850 = 0.0;
    chute_profile *p = NULL;
    assert_ok(chute_profile_create(&p, NULL, 0));
    assert_status(chute_grib_read_profile(p, path, NULL, 0.0, 44.5, 1.5, err, sizeof err), CHUTE_E_PARSE);
    assert_contains(err, path);
    assert_contains(err, "the 850 hPa level (messages 2, 5, 8, 11: UGRD, VGRD, HGT, TMP)");
    assert_contains(err, "temperature 1281.75 K");
    assert_contains(err, "outside the plausible 150 .. 350 K");
    size_t m = 9;
    assert_ok(chute_profile_get_thermo(p, 0, NULL, NULL, NULL, NULL, NULL, &m));
    assert_int_equal(m, 0);
    assert_ok(chute_profile_set_plausibility(p, CHUTE_PLAUSIBILITY_OFF));
    assert_ok(chute_grib_read_profile(p, path, NULL, 0.0, 44.5, 1.5, err, sizeof err));
    chute_profile_destroy(p);
    unlink(path);
}

/* The section walk before ecCodes: a message longer than the file, a section longer than its
 * message, a lost end marker, a grid larger than the limit, GRIB 1 are refused with the
 * message's number; the file as written reads. */
static void test_precheck(void **state)
{
    (void)state;
    char path[64], err[512];
    temp_path(path, sizeof path, "cut");
    chute_profile *p = NULL;
    assert_ok(chute_profile_create(&p, NULL, 0));
    static const struct { const char *what; long off; unsigned char b[8]; size_t n; const char *want; } c[] = {
        {"total length", 8, {0, 0, 0, 0, 0, 0x10, 0, 0}, 8, "message 1 (at byte 0) says it has 1048576 octets, more than the rest"},
        {"section 1 length", 16, {0, 0x10, 0, 0}, 4, "message 1: section 1 at octet 17 says 1048576 octets"},
        {"edition", 7, {1}, 1, "GRIB edition 1, not 2"},
        {"section number", 20, {4}, 1, "section 4 at octet 17 after section 0: not the GRIB2 order"},
    };
    for (size_t i = 0; i < sizeof c / sizeof c[0]; i++) {
        write_grib(path, all_fields, 4, 0.0);
        patch(path, c[i].off, c[i].b, c[i].n);
        assert_status(chute_grib_read_profile(p, path, NULL, 0.0, 44.5, 1.5, err, sizeof err), CHUTE_E_PARSE);
        if (!strstr(err, c[i].want)) fail_msg("%s: \"%s\" does not say \"%s\"", c[i].what, err, c[i].want);
    }
    /* The last message cut short: the file ends before its 7777. */
    write_grib(path, all_fields, 4, 0.0);
    long n = file_size(path);
    assert_int_equal(truncate(path, n - 10), 0);
    assert_status(chute_grib_read_profile(p, path, NULL, 0.0, 44.5, 1.5, err, sizeof err), CHUTE_E_PARSE);
    assert_contains(err, "message 12 (at byte");
    assert_contains(err, "more than the rest of the file");
    /* A grid of 2^31 points (section 3, octets 7-10 of the first message). */
    write_grib(path, all_fields, 4, 0.0);
    unsigned char sec1[4];
    FILE *f = fopen(path, "rb");
    fseek(f, 16, SEEK_SET);
    assert_int_equal(fread(sec1, 1, 4, f), 4);
    fclose(f);
    long s3 = 16 + ((long)sec1[0] << 24 | (long)sec1[1] << 16 | (long)sec1[2] << 8 | sec1[3]);
    patch(path, s3 + 6, (const unsigned char[4]){0x80, 0, 0, 0}, 4);
    assert_status(chute_grib_read_profile(p, path, NULL, 0.0, 44.5, 1.5, err, sizeof err), CHUTE_E_PARSE);
    assert_contains(err, "message 1: a grid of 2147483648 points (at most 50000000)");
    /* The same for the 3-D field. */
    chute_grib_field *fld = NULL;
    assert_status(chute_grib_field_create(path, 44.5, 1.5, 0, 0, &fld, err, sizeof err), CHUTE_E_PARSE);
    assert_contains(err, "a grid of 2147483648 points");
    write_grib(path, all_fields, 4, 0.0);
    assert_ok(chute_grib_read_profile(p, path, NULL, 0.0, 44.5, 1.5, err, sizeof err));
    chute_profile_destroy(p);
    unlink(path);
}

/* An application in a decimal-comma locale (setlocale): the same profile to the bit, the
 * component's messages with a '.' (lib/shared/numlocale.h). Skipped without such a locale. */
static void test_comma_locale(void **state)
{
    (void)state;
    char path[64], err[512];
    temp_path(path, sizeof path, "loc");
    write_grib(path, all_fields, 4, 0.0);
    double z[2][8], e[2][8], n[2][8], tz[2][8], t[2][8], pr[2][8];
    size_t m;
    for (int pass = 0; pass < 2; pass++) {
        if (pass == 1 && !chute_test_comma_locale()) {
            unlink(path);
            fprintf(stderr, "test_grib: no decimal-comma locale is installed (tried de_DE.UTF-8, fr_FR.UTF-8, ...; "
                            "Debian: apt-get install locales-all): the locale test is skipped\n");
            skip();
        }
        memset(z[pass], 0, sizeof z[pass]), memset(e[pass], 0, sizeof e[pass]), memset(n[pass], 0, sizeof n[pass]);
        memset(tz[pass], 0, sizeof tz[pass]), memset(t[pass], 0, sizeof t[pass]), memset(pr[pass], 0, sizeof pr[pass]);
        chute_profile *p = NULL;
        assert_ok(chute_profile_create(&p, NULL, 0));
        int rc = chute_grib_read_profile(p, path, NULL, 0.0, 44.8, 1.3, err, sizeof err);
        if (rc != CHUTE_OK) fail_msg("%s", err);
        assert_ok(chute_profile_get_wind(p, 8, z[pass], e[pass], n[pass], &m));
        assert_ok(chute_profile_get_thermo(p, 8, tz[pass], t[pass], pr[pass], NULL, NULL, &m));
        assert_status(chute_grib_read_profile(p, path, NULL, 0.0, 50.25, 1.5, err, sizeof err), CHUTE_E_PARSE);
        assert_contains(err, "latitude 50.25 is outside the grid");
        chute_profile_destroy(p);
    }
    setlocale(LC_ALL, "C");
    assert_memory_equal(z[0], z[1], sizeof z[0]);
    assert_memory_equal(e[0], e[1], sizeof e[0]);
    assert_memory_equal(n[0], n[1], sizeof n[0]);
    assert_memory_equal(tz[0], tz[1], sizeof tz[0]);
    assert_memory_equal(t[0], t[1], sizeof t[0]);
    assert_memory_equal(pr[0], pr[1], sizeof pr[0]);
    unlink(path);
}

/* The 3-D field: at the origin it is the profile there, linear in height between levels;
 * 10 km east it is the profile 10 km east; outside the grid the wind callback fails. */
static void test_field(void **state)
{
    (void)state;
    char path[64];
    temp_path(path, sizeof path, "f");
    write_grib(path, all_fields, 4, 0.0);
    const double lat0 = 44.8, lon0 = 1.3;
    chute_grib_field *fd = NULL;
    char err[512];
    int rc = chute_grib_field_create(path, lat0, lon0, 0.0, 0.0, &fd, err, sizeof err);
    if (rc != CHUTE_OK) fail_msg("%s", err);
    chute_profile *p = NULL;
    assert_ok(chute_profile_create(&p, NULL, 0));
    assert_ok(chute_grib_read_profile(p, path, NULL, 0.0, lat0, lon0, err, sizeof err));
    double z[8], e[8], n[8];
    size_t m;
    assert_ok(chute_profile_get_wind(p, 8, z, e, n, &m));
    double w[3];
    const double zq = 0.3 * z[0] + 0.7 * z[1];
    assert_int_equal(chute_grib_field_wind(fd, 0.0, 0.0, zq, 0.0, w), 0);
    assert_near(w[0], 0.3 * e[0] + 0.7 * e[1], 1e-6);
    assert_near(w[1], 0.3 * n[0] + 0.7 * n[1], 1e-6);
    assert_true(w[2] == 0.0);
    assert_int_equal(chute_grib_field_wind(fd, 0.0, 0.0, -500.0, 0.0, w), 0); /* held below the lowest */
    assert_near(w[0], e[0], 1e-6);
    assert_int_equal(chute_grib_field_wind(fd, 0.0, 0.0, 9000.0, 0.0, w), 0); /* and above the highest */
    assert_near(w[0], e[2], 1e-6);
    /* 10 km east: the longitude of the WGS84 tangent plane at lat0. */
    const double a = 6378137.0, e2 = 6.69437999014e-3, deg = 3.14159265358979323846 / 180.0;
    const double sn = sin(lat0 * deg), nrad = a / sqrt(1.0 - e2 * sn * sn);
    const double lon1 = lon0 + 10000.0 / (nrad * cos(lat0 * deg)) / deg;
    assert_ok(chute_grib_read_profile(p, path, NULL, 0.0, lat0, lon1, err, sizeof err));
    assert_ok(chute_profile_get_wind(p, 8, z, e, n, &m));
    assert_int_equal(chute_grib_field_wind(fd, 10000.0, 0.0, z[1], 0.0, w), 0);
    assert_near(w[0], e[1], 1e-6);
    assert_near(w[1], n[1], 1e-6);
    /* Through a wind: the library's user-field interface. */
    chute_wind *wind = NULL;
    assert_ok(chute_wind_create(&wind, NULL, 0));
    assert_ok(chute_wind_set_mean_field(wind, chute_grib_field_wind, fd));
    double v[3];
    assert_ok(chute_wind_at(wind, (const double[3]){10000.0, 0.0, z[1]}, 0.0, v));
    assert_near(v[0], e[1], 1e-6);
    assert_status(chute_wind_at(wind, (const double[3]){1e6, 0.0, 500.0}, 0.0, v), CHUTE_E_CALLBACK);
    chute_wind_destroy(wind);
    /* Why it failed there: the body left the grid, where, and what the grid covers. */
    char why[512] = "";
    chute_grib_field_reason(fd, 1e6, 0.0, 500.0, 0.0, why, sizeof why);
    assert_contains(why, "the body left the GRIB2 grid of");
    assert_contains(why, "the grid covers latitudes");
    chute_grib_field_reason(fd, 10000.0, 0.0, 500.0, 0.0, why, sizeof why);
    assert_contains(why, "inside its grid");
    chute_grib_field_reason(fd, 1e6, 0.0, 500.0, 0.0, why, 8); /* truncated, terminated */
    assert_int_equal(strlen(why), 7);
    /* A file without v is refused. */
    const char *const no_v[3] = {"u", "gh", "t"};
    write_grib(path, no_v, 3, 0.0);
    chute_grib_field *bad = NULL;
    assert_status(chute_grib_field_create(path, lat0, lon0, 0, 0, &bad, err, sizeof err), CHUTE_E_PARSE);
    assert_null(bad);
    assert_contains(err, "no VGRD");
    chute_grib_field_destroy(fd);
    chute_profile_destroy(p);
    unlink(path);
}

/*
 * Four dimensions: two files valid one hour apart (12:00 and 13:00 UTC, winds shifted by 4
 * m/s), the release at 12:15. At a position and simulation time t the wind must be
 * (1 - r) w0 + r w1 with r = (15 min + t) / 60 min, each w bilinear by hand from the nodes
 * written and linear in height between levels (the test puts z on a level so that the
 * vertical weight is exact).
 */
static void test_field_in_time(void **state)
{
    (void)state;
    char p0[64], p1[64];
    temp_path(p0, sizeof p0, "s0");
    temp_path(p1, sizeof p1, "s1");
    write_grib_at(p0, all_fields, 4, 0.0, 20260601, 1200);
    write_grib_at(p1, all_fields, 4, 4.0, 20260601, 1300);
    char err[512];
    double t0 = 0.0, t1 = 0.0;
    assert_ok(chute_grib_valid_time(p0, &t0, err, sizeof err));
    assert_ok(chute_grib_valid_time(p1, &t1, err, sizeof err));
    assert_true(t0 == 1780315200.0); /* 2026-06-01 12:00 UTC: date -u -d '2026-06-01 12:00' +%s */
    assert_true(t1 - t0 == 3600.0);
    const double lat0 = 44.8, lon0 = 1.3, release = t0 + 900.0;
    const char *const paths[2] = {p1, p0}; /* out of order on purpose: the field sorts them */
    chute_grib_field *fd = NULL;
    int rc = chute_grib_field_create_series(paths, 2, release, lat0, lon0, 0.0, 0.0, &fd, err, sizeof err);
    if (rc != CHUTE_OK) fail_msg("%s", err);
    double times[2], rel = 0.0;
    size_t nt = 0;
    assert_ok(chute_grib_field_get_times(fd, 2, times, &nt, &rel));
    assert_int_equal(nt, 2);
    assert_true(times[0] == t0 && times[1] == t1 && rel == release);
    assert_status(chute_grib_field_get_times(fd, 1, times, &nt, NULL), CHUTE_E_BUFFER);

    /* Two points and two times; z on level 1's geometric height at the point, which differs between the files. */
    const double a = 6378137.0, e2 = 6.69437999014e-3, deg = 3.14159265358979323846 / 180.0;
    const double sn = sin(lat0 * deg), w = 1.0 - e2 * sn * sn;
    const double m_n = a * (1.0 - e2) / (w * sqrt(w)), m_e = a / sqrt(w) * cos(lat0 * deg);
    const double pts[2][2] = {{0.0, 0.0}, {15000.0, -20000.0}}, ts[2] = {0.0, 1800.0};
    for (int ip = 0; ip < 2; ip++)
        for (int it = 0; it < 2; it++) {
            const double lat = lat0 + pts[ip][1] / m_n / deg, lon = lon0 + pts[ip][0] / m_e / deg;
            const double r = (900.0 + ts[it]) / 3600.0;
            /* The height of the 850 hPa surface at the point in each file; the body halfway up to 700 hPa in file 0. */
            const double z0_1 = geometric(by_hand("gh", 1, lat, lon, 0.0)), z0_2 = geometric(by_hand("gh", 2, lat, lon, 0.0));
            const double z1_1 = geometric(by_hand("gh", 1, lat, lon, 4.0)), z1_2 = geometric(by_hand("gh", 2, lat, lon, 4.0));
            const double z = 0.5 * (z0_1 + z0_2);
            const double q0 = (z - z0_1) / (z0_2 - z0_1), q1 = (z - z1_1) / (z1_2 - z1_1);
            const double u0 = (1 - q0) * by_hand("u", 1, lat, lon, 0.0) + q0 * by_hand("u", 2, lat, lon, 0.0);
            const double u1 = (1 - q1) * by_hand("u", 1, lat, lon, 4.0) + q1 * by_hand("u", 2, lat, lon, 4.0);
            const double v0 = (1 - q0) * by_hand("v", 1, lat, lon, 0.0) + q0 * by_hand("v", 2, lat, lon, 0.0);
            const double v1 = (1 - q1) * by_hand("v", 1, lat, lon, 4.0) + q1 * by_hand("v", 2, lat, lon, 4.0);
            double wind[3];
            assert_int_equal(chute_grib_field_wind(fd, pts[ip][0], pts[ip][1], z, ts[it], wind), 0);
            /* 1e-5 m/s: the values are packed with 24 bits over a range of about 20 m/s (1.2e-6 m/s a step). */
            assert_near(wind[0], (1 - r) * u0 + r * u1, 1e-5);
            assert_near(wind[1], (1 - r) * v0 + r * v1, 1e-5);
            assert_true(wind[2] == 0.0);
        }
    /* Past the last forecast (45 min + 15 min + 1 s) and before the first: unknown, the simulation stops. */
    double wind[3];
    assert_int_equal(chute_grib_field_wind(fd, 0.0, 0.0, 500.0, 2701.0, wind), 1);
    assert_int_equal(chute_grib_field_wind(fd, 0.0, 0.0, 500.0, -901.0, wind), 1);
    assert_int_equal(chute_grib_field_wind(fd, 0.0, 0.0, 500.0, 2700.0, wind), 0); /* 13:00 itself */
    chute_grib_field_destroy(fd);

    /* A release outside the series, two files at one time, and a file of two times are refused. */
    assert_status(chute_grib_field_create_series(paths, 2, t1 + 60.0, lat0, lon0, 0, 0, &fd, err, sizeof err),
                  CHUTE_E_INVALID_ARG);
    assert_null(fd);
    assert_contains(err, "2026-06-01 13:01 UTC is outside the forecasts' validity times 2026-06-01 12:00 UTC .. 2026-06-01 13:00 UTC");
    const char *const same[2] = {p0, p0};
    assert_status(chute_grib_field_create_series(same, 2, release, lat0, lon0, 0, 0, &fd, err, sizeof err),
                  CHUTE_E_PARSE);
    assert_contains(err, "valid at 2026-06-01 12:00 UTC");
    write_grib_at(p1, all_fields, 2, 0.0, 20260601, 1300);
    FILE *cat = fopen(p1, "ab"), *src = fopen(p0, "rb");
    assert_non_null(cat);
    assert_non_null(src);
    char buf[4096];
    size_t got;
    while ((got = fread(buf, 1, sizeof buf, src)) > 0) assert_int_equal(fwrite(buf, 1, got, cat), got);
    fclose(src);
    fclose(cat);
    assert_status(chute_grib_field_create_series(paths, 2, release, lat0, lon0, 0, 0, &fd, err, sizeof err),
                  CHUTE_E_PARSE);
    assert_contains(err, "one file is one forecast time");
    /* One file is a steady wind: its times are not read (ecCodes' calendar is slow on damaged steps). */
    assert_ok(chute_grib_field_create_series(paths + 1, 1, 0.0, lat0, lon0, 0, 0, &fd, err, sizeof err));
    chute_grib_field_destroy(fd);
    fd = NULL;
    assert_status(chute_grib_field_create_series(paths, 0, 0.0, lat0, lon0, 0, 0, &fd, err, sizeof err),
                  CHUTE_E_INVALID_ARG);
    unlink(p0);
    unlink(p1);
}

/*
 * Vertical velocity: a w field (omega, Pa/s) becomes the profile's vertical wind,
 * w = -omega / (rho g) with rho = p / (R_d T) of the level; a file without w has none.
 */
static void test_vertical_velocity(void **state)
{
    (void)state;
    char path[64];
    temp_path(path, sizeof path, "w");
    static const char *const with_w[5] = {"u", "v", "gh", "t", "w"};
    write_grib(path, with_w, 5, 0.0);
    chute_profile *p = NULL;
    assert_ok(chute_profile_create(&p, NULL, 0));
    char err[512];
    const double lat = 44.6, lon = 1.2;
    int rc = chute_grib_read_profile(p, path, NULL, 0.0, lat, lon, err, sizeof err);
    if (rc != CHUTE_OK) fail_msg("%s", err);
    double z[8], up[8], zw[8], e[8], n[8];
    size_t m, mw;
    assert_ok(chute_profile_get_wind(p, 8, zw, e, n, &m));
    assert_ok(chute_profile_get_vertical_wind(p, 8, z, up, &mw));
    assert_int_equal(mw, NLEV);
    assert_int_equal(m, NLEV);
    for (int k = 0; k < NLEV; k++) {
        const double omega = by_hand("w", k, lat, lon, 0.0), t = by_hand("t", k, lat, lon, 0.0);
        const double rho = (double)levels[k] * 100.0 / (287.053 * t);
        assert_true(z[k] == zw[k]);
        /* 1e-6 m/s: 24-bit packing of omega over 0.4 Pa/s is 2.4e-8 Pa/s, 2e-9 m/s */
        assert_near(up[k], -omega / (rho * 9.80665), 1e-6);
    }
    write_grib(path, all_fields, 4, 0.0);
    assert_ok(chute_grib_read_profile(p, path, NULL, 0.0, lat, lon, err, sizeof err));
    assert_ok(chute_profile_get_vertical_wind(p, 8, z, up, &mw));
    assert_int_equal(mw, 0);
    chute_profile_destroy(p);
    unlink(path);
}

/*
 * A simulation with a geographic origin samples the 3-D field at the body's own latitude and
 * longitude (chute_wind_set_mean_field_geo, chute_grib_field_wind_geo). A field at 65 deg
 * whose wind grows with longitude, a drift of tens of km north-east. Every (lat, lon) the
 * field is given must be the point reached along the evaluated points' own path: integrated
 * here independently (our radii, dlat = dn / M, dlon = de / (N cos lat), midpoint rule in
 * pieces of at most 20 m) along the polyline of the points in call order, from the origin.
 * The polyline goes back and forth along each step (the stages, the canopy) where the track
 * uses the step's chord; the two differ by the enclosed area times tan(lat) / R, well under
 * 1 cm for steps of a few hundred metres: tolerance 1 cm. The flat conversion of x, y
 * misses the same points by tens of metres (checked > 5 m), and the landing moves.
 */
#define GEO_LOG_MAX 600000
typedef struct geo_log {
    chute_grib_field *f;
    size_t n, flat_calls;
    double *lat, *lon, *x, *y;
} geo_log;

static double geo_value(const char *field, int i, int j, int k, double shift)
{
    (void)shift;
    if (strcmp(field, "u") == 0) return 40.0 + 6.0 * i + 1.0 * k - 0.5 * j; /* east, m/s: grows eastward */
    if (strcmp(field, "v") == 0) return 30.0 + 4.0 * i - 0.5 * j;           /* north */
    if (strcmp(field, "gh") == 0) return k == 0 ? 110.0 : k == 1 ? 1460.0 : 3010.0;
    return 270.0 - 6.5 * k; /* t */
}

static int log_flat(void *user, double x, double y, double z, double t, double w[3])
{
    geo_log *g = user;
    g->flat_calls++;
    return chute_grib_field_wind(g->f, x, y, z, t, w);
}

static int log_geo(void *user, double lat, double lon, double x, double y, double z, double t, double w[3])
{
    geo_log *g = user;
    if (g->n < GEO_LOG_MAX) {
        g->lat[g->n] = lat, g->lon[g->n] = lon, g->x[g->n] = x, g->y[g->n] = y;
        g->n++;
    }
    return chute_grib_field_wind_geo(g->f, lat, lon, x, y, z, t, w);
}

static void radii(double lat, double *m, double *n)
{
    const double a = 6378137.0, f = 1.0 / 298.257223563, e2 = f * (2.0 - f), s = sin(lat);
    *m = a * (1.0 - e2) / pow(1.0 - e2 * s * s, 1.5);
    *n = a / sqrt(1.0 - e2 * s * s);
}

/* (lat, lon) radians moved by (de, dn) m along a straight segment: midpoint rule in pieces. */
static void walk(double *lat, double *lon, double de, double dn)
{
    int k = (int)ceil(hypot(de, dn) / 20.0);
    if (k < 1) k = 1;
    for (int i = 0; i < k; i++) {
        double m, n;
        radii(*lat, &m, &n);
        double lm = *lat + 0.5 * dn / k / m;
        radii(lm, &m, &n);
        *lat += dn / k / m;
        *lon += de / k / (n * cos(lm));
    }
}

static chute_sim *geo_sim(int model, chute_wind *w, double z0)
{
    chute_atmosphere *a;
    assert_ok(chute_atmosphere_create(&a, NULL, 0));
    assert_ok(chute_atmosphere_set_constant(a, 1.0, 270.0, 80000.0));
    chute_canopy *cp;
    chute_payload *pl;
    chute_network *nw;
    assert_ok(chute_case_p_canopy_create(1, &cp, NULL, 0));
    assert_ok(chute_case_p_payload_create(&pl, NULL, 0));
    assert_ok(chute_case_p_network_create(&nw, NULL, 0));
    chute_sim *s;
    assert_ok(chute_sim_create(cp, pl, nw, a, w, &s, NULL, 0));
    assert_ok(chute_case_p_set_initial_state(s));
    assert_ok(chute_sim_set_model(s, model));
    double pp[3], pc[3], vp[3], vc[3], qp[4], qc[4], wp[3], wc[3];
    assert_ok(chute_sim_get_payload_state(s, pp, qp, vp, wp));
    assert_ok(chute_sim_get_canopy_state(s, pc, qc, vc, wc));
    double d = z0 - pp[2];
    pp[2] += d;
    pc[2] += d;
    /* moving with the air at the release, about (43, 30) m/s: no shock of a start at rest */
    vp[0] += 43.0, vc[0] += 43.0, vp[1] += 30.0, vc[1] += 30.0;
    assert_ok(chute_sim_set_payload_state(s, pp, qp, vp, wp));
    assert_ok(chute_sim_set_canopy_state(s, pc, qc, vc, wc));
    chute_atmosphere_destroy(a);
    chute_canopy_destroy(cp);
    chute_payload_destroy(pl);
    chute_network_destroy(nw);
    return s;
}

static void test_geo_field(void **state)
{
    (void)state;
    char path[64];
    temp_path(path, sizeof path, "geo");
    const write_grid saved = wg;
    wg.ni = 8, wg.nj = 5, wg.lat1 = 65.5, wg.lon1 = 0.0, wg.dd = 0.25, wg.value = geo_value;
    write_grib(path, all_fields, 4, 0.0);
    wg = saved;
    const double lat0 = 64.9, lon0 = 0.1, deg = 3.14159265358979323846 / 180.0;
    geo_log g = {0};
    char err[512];
    int rc = chute_grib_field_create(path, lat0, lon0, 0.0, 0.0, &g.f, err, sizeof err);
    if (rc != CHUTE_OK) fail_msg("%s", err);
    g.lat = malloc(GEO_LOG_MAX * sizeof *g.lat);
    g.lon = malloc(GEO_LOG_MAX * sizeof *g.lon);
    g.x = malloc(GEO_LOG_MAX * sizeof *g.x);
    g.y = malloc(GEO_LOG_MAX * sizeof *g.y);
    assert_true(g.lat && g.lon && g.x && g.y);
    chute_wind *w;
    assert_ok(chute_wind_create(&w, NULL, 0));
    assert_status(chute_wind_set_mean_field_geo(w, log_geo), CHUTE_E_STATE); /* not a field yet */
    assert_ok(chute_wind_set_mean_field(w, log_flat, &g));
    chute_wind_field_geo_fn got = log_geo;
    assert_ok(chute_wind_get_mean_field_geo(w, &got));
    assert_null(got);
    assert_ok(chute_wind_set_mean_field_geo(w, log_geo));
    assert_ok(chute_wind_get_mean_field_geo(w, &got));
    assert_true(got == log_geo);
    const int models[2] = {CHUTE_MODEL_3DOF, CHUTE_MODEL_6DOF};
    const double z0[2] = {8000.0, 5000.0}; /* the 6-DOF's shorter: its small steps */
    for (int mi = 0; mi < 2; mi++) {
        chute_sim *s = geo_sim(models[mi], w, z0[mi]);
        /* Without an origin: the field at x, y as before, never the geographic variant. */
        g.n = g.flat_calls = 0;
        rc = chute_sim_run_to_landing(s, 0.01, 5000.0);
        if (rc != CHUTE_OK) fail_msg("%s", chute_sim_last_error(s));
        double flat_land[3], geo_land[3];
        assert_ok(chute_sim_get_landing(s, NULL, flat_land, NULL));
        assert_int_equal(g.n, 0);
        assert_true(g.flat_calls > 0);
        /* With one: the geographic variant only. */
        s = (chute_sim_destroy(s), geo_sim(models[mi], w, z0[mi]));
        assert_ok(chute_sim_set_geo_origin(s, lat0, lon0, 0.0, 0.0, 0.0));
        g.n = g.flat_calls = 0;
        rc = chute_sim_run_to_landing(s, 0.01, 5000.0);
        if (rc != CHUTE_OK) fail_msg("%s", chute_sim_last_error(s));
        assert_ok(chute_sim_get_landing(s, NULL, geo_land, NULL));
        assert_int_equal(g.flat_calls, 0);
        assert_true(g.n > 10 && g.n < GEO_LOG_MAX);
        double la = lat0 * deg, lo = lon0 * deg, px = 0.0, py = 0.0, worst = 0.0, flat_off = 0.0;
        double m0, n0;
        radii(lat0 * deg, &m0, &n0);
        for (size_t i = 0; i < g.n; i++) {
            walk(&la, &lo, g.x[i] - px, g.y[i] - py);
            px = g.x[i], py = g.y[i];
            double m, n;
            radii(la, &m, &n);
            double e = hypot((g.lat[i] * deg - la) * m, (g.lon[i] * deg - lo) * n * cos(la));
            if (e > worst) worst = e;
            /* the flat conversion of the same x, y (the field's tangent plane) */
            double fl = lat0 * deg + g.y[i] / m0, fo = lon0 * deg + g.x[i] / (n0 * cos(lat0 * deg));
            flat_off = hypot((fl - la) * m, (fo - lo) * n * cos(la));
        }
        print_message("    %s: %zu field calls, worst %.3g m from the independent track; at the end the flat "
                      "conversion is %.3g m off; landing (%.1f, %.1f) m, %.3g m from the flat sampling's\n",
                      mi ? "6-DOF" : "3-DOF", g.n, worst, flat_off, geo_land[0], geo_land[1],
                      hypot(geo_land[0] - flat_land[0], geo_land[1] - flat_land[1]));
        assert_true(worst < 0.01);
        /* The flat conversion's error at the end, to first order: its longitude is taken at
         * cos(lat0) instead of along the track, x tan(lat0) (dlat / 2) with dlat = y / M. */
        const double expect = geo_land[0] * tan(lat0 * deg) * 0.5 * geo_land[1] / m0;
        assert_true(flat_off > 0.8 * expect && flat_off < 1.2 * expect && expect > 5.0);
        /* The landing moves by about the wind's gradient (6 m/s per 0.25 deg of longitude, 5e-4
         * /s) times the mean offset of the sampled point times the descent's time: metres. */
        assert_true(hypot(geo_land[0] - flat_land[0], geo_land[1] - flat_land[1]) > 0.3);
        /* The landing's latitude/longitude: the same track, to 1 cm. */
        double llat, llon;
        assert_ok(chute_sim_get_landing_geo(s, &llat, &llon));
        walk(&la, &lo, geo_land[0] - px, geo_land[1] - py);
        double m, n;
        radii(la, &m, &n);
        assert_true(hypot((llat * deg - la) * m, (llon * deg - lo) * n * cos(la)) < 0.01);
        chute_sim_destroy(s);
    }
    /* Replacing the mean clears the variant. */
    assert_ok(chute_wind_set_mean_field(w, log_flat, &g));
    assert_ok(chute_wind_get_mean_field_geo(w, &got));
    assert_null(got);
    chute_wind_destroy(w);
    chute_grib_field_destroy(g.f);
    free(g.lat), free(g.lon), free(g.x), free(g.y);
    unlink(path);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bilinear_round_trip),
        cmocka_unit_test(test_linear_in_time),
        cmocka_unit_test(test_vertical_velocity),
        cmocka_unit_test(test_field_in_time),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_field),
        cmocka_unit_test(test_comma_locale),
        cmocka_unit_test(test_plausible),
        cmocka_unit_test(test_precheck),
        cmocka_unit_test(test_geo_field),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
