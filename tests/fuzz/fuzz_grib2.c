/*
 * The GRIB2 component (lib/grib) on any bytes: chute_grib_read_profile at a point of the seed
 * files' grid (the first byte moves it; the second picks a second forecast time, the same
 * file, or none), then chute_grib_field_create, chute_grib_valid_time and a series of two. Both run the section walk of grib_check.c
 * first and hand to ecCodes only what passes it. A failure must name the file; an accepted
 * profile is installed as a wind's mean and an atmosphere like the other readers' (fuzz_profile.c).
 *
 * ecCodes is the system's library, not compiled with the sanitizers: what it does inside
 * itself is invisible to them, except through the interceptors (memcpy, strlen, ...) it
 * calls. Those reports, and its own leaks, are suppressed by tests/fuzz/eccodes.supp (ASan's
 * interceptor_via_lib, LSan's leak:), which names only libeccodes: a report in libchute,
 * libchute_grib or this harness still stops the run. docs/reliability.md, "GRIB2".
 */
#include <stdlib.h>
#include <string.h>
#include <chute/chute.h>
#include <chute/weather.h>
#include "chute/grib.h"
#include "fuzz_util.h"

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc, (void)argv;
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 2) return 0;
    /* The seeds' grid (tests/cli/grib_sample.c): 51.5 .. 52.5 N, 4.5 .. 5.5 E. */
    double lat = 51.5 + (data[0] & 15) / 15.0, lon = 4.5 + (data[0] >> 4) / 15.0;
    int next = data[1] % 3; /* 0 none, 1 the same file as the next time */
    const char *path = fuzz_write_file("forecast.grib2", data + 2, size - 2);
    if (!path) return 0;
    chute_profile *p;
    if (chute_profile_create(&p, NULL, 0) != CHUTE_OK) return 0;
    if (data[1] & 0x80) chute_profile_set_plausibility(p, CHUTE_PLAUSIBILITY_OFF);
    char err[512] = "";
    int rc = chute_grib_read_profile(p, path, next == 1 ? path : NULL, 0.5, lat, lon, err, sizeof err);
    if (rc != CHUTE_OK && (!err[0] || (rc != CHUTE_E_NOMEM && !strstr(err, path)))) abort();
    if (rc == CHUTE_OK) {
        chute_wind *w;
        if (chute_wind_create(&w, NULL, 0) == CHUTE_OK) {
            if (chute_wind_set_mean_profile(w, p) != CHUTE_OK && !*chute_wind_last_error(w)) abort();
            chute_wind_destroy(w);
        }
        chute_atmosphere *a;
        if (chute_atmosphere_create(&a, NULL, 0) == CHUTE_OK) {
            if (chute_atmosphere_set_profile(a, p) != CHUTE_OK && !*chute_atmosphere_last_error(a)) abort();
            double rho;
            chute_atmosphere_at(a, 500.0, &rho, NULL, NULL, NULL);
            chute_atmosphere_destroy(a);
        }
    }
    chute_profile_destroy(p);
    if (next == 2) {
        chute_grib_field *f = NULL;
        err[0] = '\0';
        rc = chute_grib_field_create(path, lat, lon, 0.0, 0.0, &f, err, sizeof err);
        if (rc != CHUTE_OK && (!err[0] || f)) abort();
        if (rc == CHUTE_OK) {
            double v[3];
            chute_grib_field_wind(f, 100.0, -50.0, 800.0, 0.0, v);
            chute_grib_field_destroy(f);
        }
        /* The forecast times of a series: the file's validity time, and the file twice (two
         * files at one time: refused, after both are read). */
        double t0 = 0.0;
        err[0] = '\0';
        rc = chute_grib_valid_time(path, &t0, err, sizeof err);
        if (rc != CHUTE_OK && !err[0]) abort();
        const char *const two[2] = {path, path};
        f = NULL;
        rc = chute_grib_field_create_series(two, 2, t0, lat, lon, 0.0, 0.0, &f, err, sizeof err);
        if (rc == CHUTE_OK || f) abort(); /* never two files at one time */
    }
    return 0;
}
