/*
 * libchute_gdal - DEM rasters for libchute's terrain through GDAL (optional component, built
 * when GDAL is found; pkg-config chute-gdal, CMake find_package(chute COMPONENTS gdal),
 * target chute::chute_gdal). Installed as <chute/gdal.h>.
 *
 * Reads band 1 of any raster GDAL opens (GeoTIFF DEMs such as Copernicus GLO-30 or USGS
 * 3DEP, but also .hgt, .dt2, .asc ...) into a terrain as one geographic raster
 * (chute_terrain_add_raster): a sample is at its pixel's centre, heights bilinear between
 * them, the terrain's void rule for no-data samples. The raster must be north-up (no rotation
 * terms) in a geographic coordinate system (latitude/longitude in degrees: EPSG:4326, or
 * NAD83 EPSG:4269 as 3DEP's, whose datum is taken as WGS84, about 1 m apart); a projected one
 * (UTM) is refused with the command that reprojects it. Heights are in metres (a band whose
 * unit is feet is converted), after the band's scale and offset.
 */
#ifndef CHUTE_GDAL_H
#define CHUTE_GDAL_H
#include <chute/chute.h>
#ifdef __cplusplus
extern "C" {
#endif

/**
 * Adds the raster at path to terrain t (its origin set: chute_terrain_set_origin). CHUTE_OK,
 * or CHUTE_E_IO (GDAL cannot open or read it), CHUTE_E_UNSUPPORTED (rotated, projected, no
 * georeferencing, a height unit that is not metres or feet, too large), CHUTE_E_PARSE
 * (voids refused, as chute_terrain_add_raster), CHUTE_E_INVALID_ARG, CHUTE_E_STATE, with the
 * reason, naming the file, in errbuf. Not thread-safe against other GDAL use of the process
 * during the call (GDAL's error handler is replaced for it).
 */
CHUTE_API int chute_gdal_terrain_add(chute_terrain *t, const char *path, char *errbuf, size_t errbuf_size);
/** The GDAL release the component runs on ("3.6.2"). */
CHUTE_API const char *chute_gdal_version(void);

#ifdef __cplusplus
}
#endif
#endif
