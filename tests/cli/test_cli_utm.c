/*
 * UTM and MGRS of the tool (cli/out/utm.c) against published points:
 * - Snyder, Map Projections: A Working Manual (USGS PP 1395, 1987), p. 269, the transverse
 *   Mercator example on the Clarke 1866 ellipsoid: phi = 40.5 N, lambda = 73.5 W, lambda0 =
 *   75 W, k0 = 0.9996 gives x = 127 106.5 m, y = 4 484 124.4 m (printed to 0.1 m).
 * - The CN Tower, 43 38' 33.24" N, 79 23' 13.7" W: UTM 17T 630084 E 4833438 N (the example
 *   of the Wikipedia article "Universal Transverse Mercator coordinate system"; metres, and
 *   the position to 0.01" = 0.3 m, hence 1 m).
 * - The Washington Monument, the U.S. National Grid's usual example (FGDC-STD-011-2001
 *   material), cited as 18S UJ 23487 06483 at 38.88949 N, 77.03523 W: the zone, band and
 *   100 km square letters exactly; the digits within 5 m only, since the cited coordinates
 *   are to 1e-5 deg (about 1 m), on NAD83, and the digits quoted differ by a few metres
 *   between sources.
 * - Exact: on the central meridian at the equator E = 500 000, N = 0; east and west of it
 *   symmetric; the southern hemisphere's false northing; Norway's zone 32V and Svalbard's 33X.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "test_util.h"
#include "../../cli/out/utm.h"

static void test_snyder(void **state)
{
    (void)state;
    double x, y;
    utm_transverse_mercator(6378206.4, 1 / 294.9786982, 0.9996, -75, 40.5, -73.5, &x, &y);
    assert_near(x, 127106.5, 0.1);
    assert_near(y, 4484124.4, 0.1);
}

static void test_cn_tower(void **state)
{
    (void)state;
    utm_coord u;
    assert_int_equal(utm_from_latlon(43 + 38 / 60.0 + 33.24 / 3600, -(79 + 23 / 60.0 + 13.7 / 3600), &u), 0);
    assert_int_equal(u.zone, 17);
    assert_int_equal(u.band, 'T');
    assert_true(u.north);
    assert_near(u.easting_m, 630084, 1.0);
    assert_near(u.northing_m, 4833438, 1.0);
}

static void test_mgrs_washington(void **state)
{
    (void)state;
    utm_coord u;
    char buf[64];
    assert_int_equal(utm_from_latlon(38.88949, -77.03523, &u), 0);
    assert_int_equal(utm_mgrs(&u, buf, sizeof buf), 0);
    assert_int_equal(strncmp(buf, "18S UJ ", 7), 0);
    long e = strtol(buf + 7, NULL, 10), n = strtol(buf + 13, NULL, 10);
    assert_true(labs(e - 23487) <= 5);
    assert_true(labs(n - 6483) <= 5);
}

static void test_exact(void **state)
{
    (void)state;
    utm_coord u, w;
    assert_int_equal(utm_from_latlon(0, 3, &u), 0);
    assert_int_equal(u.zone, 31);
    assert_near(u.easting_m, 500000, 1e-6);
    assert_near(u.northing_m, 0, 1e-6);
    /* 1 deg east and west of zone 31's meridian at 45 N: mirror images. */
    assert_int_equal(utm_from_latlon(45, 4, &u), 0);
    assert_int_equal(utm_from_latlon(45, 2, &w), 0);
    assert_near(u.easting_m - 500000, 500000 - w.easting_m, 1e-6);
    assert_near(u.northing_m, w.northing_m, 1e-6);
    /* South: the false northing 10 000 km, and the mirror of the north. */
    assert_int_equal(utm_from_latlon(-45, 4, &w), 0);
    assert_false(w.north);
    assert_near(10000000 - w.northing_m, u.northing_m, 1e-6);
    assert_int_equal(w.band, 'G');
    /* On the central meridian y is the meridian arc: against an independent integration. */
    double x, y;
    utm_transverse_mercator(6378137.0, 1 / 298.257223563, 1.0, 0, 45, 0, &x, &y);
    /* Meridian distance by Simpson's rule on M(phi) = a (1 - e^2) / (1 - e^2 sin^2 phi)^1.5. */
    const double a = 6378137.0, f = 1 / 298.257223563, e2 = f * (2 - f), pi = 3.14159265358979323846;
    double sum = 0;
    const int n = 2000;
    for (int i = 0; i <= n; i++) {
        double phi = (pi / 4) * i / n, m = a * (1 - e2) / pow(1 - e2 * sin(phi) * sin(phi), 1.5);
        sum += (i == 0 || i == n ? 1 : i % 2 ? 4 : 2) * m;
    }
    assert_near(y, sum * (pi / 4) / n / 3, 1e-3);
    assert_near(x, 0, 1e-9);
    /* Zone exceptions: Bergen (60.4 N, 5.3 E) is 32V, Longyearbyen (78.2 N, 15.6 E) 33X. */
    assert_int_equal(utm_from_latlon(60.4, 5.3, &u), 0);
    assert_int_equal(u.zone, 32);
    assert_int_equal(u.band, 'V');
    assert_int_equal(utm_from_latlon(78.2, 15.6, &u), 0);
    assert_int_equal(u.zone, 33);
    assert_int_equal(u.band, 'X');
    assert_int_equal(utm_from_latlon(85, 0, &u), -1);
    assert_int_equal(utm_from_latlon(-81, 0, &u), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_snyder),
        cmocka_unit_test(test_cn_tower),
        cmocka_unit_test(test_mgrs_washington),
        cmocka_unit_test(test_exact),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
