/* GeoTIFF (any GDAL raster) DEMs through the optional chute_gdal component, or a clear
 * refusal (terrain_gdal.h). */
#include "terrain_gdal.h"
#include <stdio.h>
#ifdef CHUTE_CLI_HAVE_GDAL
#include <chute_gdal.h>
#endif

int cli_gdal_available(void)
{
#ifdef CHUTE_CLI_HAVE_GDAL
    return 1;
#else
    return 0;
#endif
}

const char *cli_gdal_missing(void)
{
    return "this chute was built without the GDAL component libchute_gdal, which reads GeoTIFF DEMs "
           "(Debian: apt-get install -y libgdal-dev, then configure with -DCHUTE_WITH_GDAL=ON and build again); "
           "SRTM/NASADEM tiles need no component (terrain.hgt)";
}

int cli_gdal_terrain_add(chute_terrain *t, const char *path, char *err, size_t size)
{
#ifdef CHUTE_CLI_HAVE_GDAL
    return chute_gdal_terrain_add(t, path, err, size);
#else
    (void)t;
    snprintf(err, size, "%s: %s", path, cli_gdal_missing());
    return CHUTE_E_UNSUPPORTED;
#endif
}
