/*
 * libchute - terrain: the ground as a height field z = h(x, y) over the simulation's local
 * frame (x east, y north, m; z altitude above mean sea level, m). A simulation without a
 * terrain (the default) lands on its constant ground altitude (chute_sim_set_ground_altitude)
 * exactly as before; with one it lands where the payload mass centre meets h (docs/model.md,
 * "Terrain").
 *
 * One terrain holds one source: SRTM/NASADEM .hgt tiles (1 degree, big-endian int16,
 * 1201 x 1201 or 3601 x 3601 samples, named after their south-west corner: N52E005.hgt),
 * placed in the local frame by a geographic origin, with geographic rasters of any spacing
 * (chute_terrain_add_raster: GeoTIFF DEMs through libchute_gdal); or a regular x/y grid; or a user
 * function. Heights are bilinear in the grid's cell, the slope is that interpolant's
 * gradient. A terrain is immutable once a simulation uses it (chute_sim_set_terrain shares
 * it, counting references): setters then fail with CHUTE_E_STATE.
 */
#ifndef CHUTE_TERRAIN_H
#define CHUTE_TERRAIN_H
#include "common.h"
#ifdef __cplusplus
extern "C" {
#endif

typedef struct chute_terrain chute_terrain;

/** What a .hgt tile's voids (samples of -32768) become. */
typedef enum chute_terrain_void {
    CHUTE_TERRAIN_VOID_REFUSE = 0, /**< default: loading a tile with a void fails, naming the tile and the void */
    CHUTE_TERRAIN_VOID_FILL = 1    /**< each void takes the inverse-distance mean of the nearest valid sample
                                        along its row and column in each of the four directions (rounded to 1 m) */
} chute_terrain_void;

/**
 * A user height field: writes h(x, y) (m) to *z and its gradient (dh/dx, dh/dy) to grad[2];
 * returns 0, or non-zero when it cannot (the simulation then stops with CHUTE_E_CALLBACK).
 */
typedef int (*chute_terrain_fn)(void *user, double x_m, double y_m, double *z_m, double grad[2]);

CHUTE_API int chute_terrain_create(chute_terrain **out, char *errbuf, size_t errbuf_size);
/** Drops the caller's reference: the data lives on while a simulation uses it. NULL is a no-op. */
CHUTE_API void chute_terrain_destroy(chute_terrain *t);
CHUTE_API const char *chute_terrain_last_error(const chute_terrain *t);

/**
 * Geographic placement of .hgt tiles: the simulation point (x0_m, y0_m) is at latitude
 * lat0_deg, longitude lon0_deg; height_m (the ground's) is added to the radii. The local
 * frame is the tangent plane of the CLI's geographic output: y = y0 + (lat - lat0) M,
 * x = x0 + (lon - lon0) N cos(lat0) (radians; M, N: WGS84 meridian and prime-vertical
 * radii at lat0, plus height_m). Required before the first tile.
 */
CHUTE_API int chute_terrain_set_origin(chute_terrain *t, double lat0_deg, double lon0_deg, double x0_m, double y0_m,
                                       double height_m);
/** Void rule for the tiles added after it (chute_terrain_void). */
CHUTE_API int chute_terrain_set_void_rule(chute_terrain *t, int rule);
/**
 * Adds one .hgt tile read from path (its file name gives the corner: [NS]dd[EW]ddd.hgt,
 * any case). Tiles may mix 1201 and 3601 samples; adjacent tiles share their edge rows.
 */
CHUTE_API int chute_terrain_add_hgt(chute_terrain *t, const char *path);
/**
 * Adds a geographic raster already in memory (a DEM read by the GDAL component, libchute_gdal,
 * or by the caller): z_m[r * ncol + c] is the height (m) at latitude lat_north_deg - r dlat_deg,
 * longitude lon_west_deg + c dlon_deg (north-up, rows north to south; WGS84 latitude and
 * longitude on the frame of chute_terrain_set_origin); NaN marks a void, treated by the void
 * rule as a .hgt tile's (refused, or filled by the same rule without rounding). nrow, ncol >= 2,
 * spacings in (0, 1] deg; the raster may not cross the antimeridian or overlap another raster.
 * Rasters on one lattice (equal spacings, origins whole steps apart) form one surface: a cell
 * between two of them takes its corners from both. name (a file name, may be NULL) is used in
 * messages. Copied; .hgt tiles and rasters may be mixed (a point inside a .hgt tile uses the tile).
 */
CHUTE_API int chute_terrain_add_raster(chute_terrain *t, const char *name, size_t nrow, size_t ncol,
                                       double lat_north_deg, double lon_west_deg, double dlat_deg, double dlon_deg,
                                       const double *z_m);
/** Number of tiles and rasters added. */
CHUTE_API int chute_terrain_tile_count(const chute_terrain *t, size_t *n);

/**
 * A regular grid instead: z[j * nx + i] is the height at (x0 + i dx, y0 + j dy); nx, ny >= 2,
 * dx, dy > 0. Copied.
 */
CHUTE_API int chute_terrain_set_grid(chute_terrain *t, size_t nx, size_t ny, double x0_m, double y0_m, double dx_m,
                                     double dy_m, const double *z_m);
/** A user function instead (it must hold wherever the payload flies). */
CHUTE_API int chute_terrain_set_function(chute_terrain *t, chute_terrain_fn fn, void *user);

/**
 * Height h(x, y) (m) and gradient (dh/dx, dh/dy) (either output may be NULL). A point outside
 * the tiles or the grid fails with CHUTE_E_INVALID_ARG naming it (a simulation accepts it
 * while the payload is above the terrain's highest sample).
 */
CHUTE_API int chute_terrain_height(chute_terrain *t, double x_m, double y_m, double *z_m, double grad[2]);
/** Highest height of the tiles or grid (m); HUGE_VAL for a function, -HUGE_VAL when empty. */
CHUTE_API int chute_terrain_get_max_height(const chute_terrain *t, double *z_m);

#ifdef __cplusplus
}
#endif
#endif
