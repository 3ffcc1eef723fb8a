/*
 * A build without the GDAL component: the tool's GeoTIFF entry point (lib/config/terrain_gdal.c,
 * compiled here without CHUTE_CLI_HAVE_GDAL whatever this build has) says it is absent,
 * refuses with CHUTE_E_UNSUPPORTED naming the file, and says what to install and how to
 * build it (the config reader puts the same sentence at terrain.geotiff's file:line:col).
 */
#include "test_util.h"
#undef CHUTE_CLI_HAVE_GDAL
#include "terrain_gdal.c"

static void test_unsupported(void **state)
{
    (void)state;
    chute_terrain *t = NULL;
    assert_ok(chute_terrain_create(&t, NULL, 0));
    char err[512] = "";
    assert_int_equal(cli_gdal_available(), 0);
    assert_status(cli_gdal_terrain_add(t, "dem.tif", err, sizeof err), CHUTE_E_UNSUPPORTED);
    assert_contains(err, "dem.tif: this chute was built without the GDAL component");
    assert_contains(err, "libgdal-dev");
    assert_contains(err, "-DCHUTE_WITH_GDAL=ON");
    assert_contains(err, "terrain.hgt");
    size_t n = 9;
    assert_ok(chute_terrain_tile_count(t, &n));
    assert_int_equal(n, 0);
    chute_terrain_destroy(t);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_unsupported)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
