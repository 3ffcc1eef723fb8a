/*
 * A build without the GRIB2 component: the tool's GRIB entry point (lib/config/weather_grib.c,
 * compiled here without CHUTE_CLI_HAVE_GRIB whatever this build has) refuses with
 * CHUTE_E_UNSUPPORTED and says what to install.
 */
#include "test_util.h"
#undef CHUTE_CLI_HAVE_GRIB
#include "weather_grib.c"

static void test_unsupported(void **state)
{
    (void)state;
    chute_profile *p = NULL;
    assert_ok(chute_profile_create(&p, NULL, 0));
    char err[512] = "";
    assert_int_equal(cli_grib_available(), 0);
    assert_status(cli_grib_profile(p, "gfs.grib2", NULL, 0.0, 52.0, 5.0, err, sizeof err), CHUTE_E_UNSUPPORTED);
    assert_contains(err, "gfs.grib2: this chute was built without GRIB2 support");
    assert_contains(err, "libeccodes-dev");
    chute_profile_destroy(p);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_unsupported)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
