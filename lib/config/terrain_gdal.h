/*
 * GeoTIFF DEMs for the tool: the optional chute_gdal component when the build has it
 * (CHUTE_CLI_HAVE_GDAL), else a clear CHUTE_E_UNSUPPORTED. terrain_gdal.c.
 */
#ifndef CLI_TERRAIN_GDAL_H
#define CLI_TERRAIN_GDAL_H
#include <stddef.h>
#include <chute/chute.h>

/* Whether this build reads GeoTIFF (GDAL) rasters, and the sentence saying how to get it. */
int cli_gdal_available(void);
const char *cli_gdal_missing(void);
/* Adds the raster at path to t (chute_gdal_terrain_add). CHUTE_OK or a status, the reason
 * (naming the file) in err. */
int cli_gdal_terrain_add(chute_terrain *t, const char *path, char *err, size_t size);
#endif
