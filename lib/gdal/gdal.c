/*
 * libchute_gdal (<chute/gdal.h>): a DEM raster read by GDAL becomes one geographic raster of a
 * libchute terrain (chute_terrain_add_raster). GDAL's geotransform gives the outer corner of
 * pixel (0, 0) and the pixel sizes (for a GeoTIFF marked "pixel is point" GDAL has already
 * shifted it by half a pixel), so sample (r, c) is at the pixel centre
 * x = GT0 + (c + 0.5) GT1, y = GT3 + (r + 0.5) GT5.
 */
#define _POSIX_C_SOURCE 200809L /* stat */
#include <chute/gdal.h>
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <cpl_error.h>
#include <gdal.h>
#include <ogr_srs_api.h>

/* Rasters above this many samples are refused: 8 bytes each in memory (a 1-degree
 * Copernicus GLO-30 tile has 3600 x 3600 = 13 million). */
#define MAX_SAMPLES 200000000.0

static pthread_once_t registered = PTHREAD_ONCE_INIT;
static void register_drivers(void) { GDALAllRegister(); }

static int fail(char *errbuf, size_t size, int status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;
static int fail(char *errbuf, size_t size, int status, const char *fmt, ...)
{
    if (errbuf && size) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(errbuf, size, fmt, ap);
        va_end(ap);
    }
    return status;
}

/* GDAL's last message, or a stand-in. */
static const char *gdal_msg(void)
{
    const char *m = CPLGetLastErrorMsg();
    return m && *m ? m : "no reason given by GDAL";
}

/* Metres per unit of the band's height unit: 1 for none or metres, 0.3048 for feet, 0 if unknown. */
static double unit_scale(const char *u)
{
    if (!u || !*u) return 1.0;
    static const char *const metres[] = {"m", "metre", "metres", "meter", "meters", "M"};
    for (size_t i = 0; i < sizeof metres / sizeof *metres; i++)
        if (strcmp(u, metres[i]) == 0) return 1.0;
    if (strcmp(u, "ft") == 0 || strcmp(u, "foot") == 0 || strcmp(u, "feet") == 0) return 0.3048;
    if (strcmp(u, "US survey foot") == 0 || strcmp(u, "ftUS") == 0 || strcmp(u, "us-ft") == 0) return 1200.0 / 3937.0;
    return 0.0;
}

static int add(chute_terrain *t, const char *path, GDALDatasetH ds, char *errbuf, size_t size)
{
    int nx = GDALGetRasterXSize(ds), ny = GDALGetRasterYSize(ds);
    if (GDALGetRasterCount(ds) < 1)
        return fail(errbuf, size, CHUTE_E_PARSE, "%s: the raster has no band (a DEM has its heights in band 1)", path);
    if (nx < 2 || ny < 2)
        return fail(errbuf, size, CHUTE_E_PARSE, "%s: %d x %d pixels: a DEM needs at least 2 x 2", path, nx, ny);
    if ((double)nx * (double)ny > MAX_SAMPLES)
        return fail(errbuf, size, CHUTE_E_UNSUPPORTED,
                    "%s: %d x %d pixels is more than %.0f samples: cut the area around the drop zone first "
                    "(gdal_translate -projwin west north east south in.tif out.tif)",
                    path, nx, ny, MAX_SAMPLES);
    double gt[6];
    if (GDALGetGeoTransform(ds, gt) != CE_None)
        return fail(errbuf, size, CHUTE_E_UNSUPPORTED, "%s: the raster has no georeferencing (no geotransform)", path);
    if (gt[2] != 0.0 || gt[4] != 0.0)
        return fail(errbuf, size, CHUTE_E_UNSUPPORTED,
                    "%s: the raster is rotated (geotransform terms %g, %g): make it north-up first "
                    "(gdalwarp -t_srs EPSG:4326 in.tif out.tif)",
                    path, gt[2], gt[4]);
    OGRSpatialReferenceH srs = GDALGetSpatialRef(ds);
    if (!srs)
        return fail(errbuf, size, CHUTE_E_UNSUPPORTED,
                    "%s: the raster has no coordinate reference system: a DEM in latitude/longitude (EPSG:4326) "
                    "is needed",
                    path);
    const char *crs = OSRGetName(srs);
    if (!OSRIsGeographic(srs))
        return fail(errbuf, size, CHUTE_E_UNSUPPORTED,
                    "%s: its coordinate reference system is %s%s: only geographic (latitude/longitude) rasters are "
                    "read; reproject it first (gdalwarp -t_srs EPSG:4326 -r bilinear in.tif out.tif)",
                    path, crs ? crs : "unnamed", OSRIsProjected(srs) ? " (projected)" : "");
    double rad = OSRGetAngularUnits(srs, NULL);
    if (!(fabs(rad - 3.14159265358979323846 / 180.0) < 1e-12))
        return fail(errbuf, size, CHUTE_E_UNSUPPORTED,
                    "%s: its angular unit is %.12g rad, not the degree: reproject it (gdalwarp -t_srs EPSG:4326)",
                    path, rad);
    GDALRasterBandH band = GDALGetRasterBand(ds, 1);
    double to_m = unit_scale(GDALGetRasterUnitType(band));
    if (!(to_m > 0.0))
        return fail(errbuf, size, CHUTE_E_UNSUPPORTED,
                    "%s: the heights' unit is '%s': metres or feet are read", path, GDALGetRasterUnitType(band));
    int has_nodata = 0, has_scale = 0, has_offset = 0;
    double nodata = GDALGetRasterNoDataValue(band, &has_nodata);
    double scale = GDALGetRasterScale(band, &has_scale), offset = GDALGetRasterOffset(band, &has_offset);
    if (!has_scale) scale = 1.0;
    if (!has_offset) offset = 0.0;
    size_t n = (size_t)nx * (size_t)ny;
    double *z = malloc(n * sizeof *z);
    if (!z) return fail(errbuf, size, CHUTE_E_NOMEM, "%s: out of memory for %d x %d samples", path, nx, ny);
    if (GDALRasterIO(band, GF_Read, 0, 0, nx, ny, z, nx, ny, GDT_Float64, 0, 0) != CE_None) {
        free(z);
        return fail(errbuf, size, CHUTE_E_IO, "%s: GDAL cannot read band 1: %s", path, gdal_msg());
    }
    /* North-up (GT5 < 0) as read; a south-up raster's rows are turned over. */
    int flip = gt[5] > 0.0;
    for (size_t r = 0; flip && r < (size_t)ny / 2; r++)
        for (size_t c = 0; c < (size_t)nx; c++) {
            double s = z[r * nx + c];
            z[r * nx + c] = z[(ny - 1 - r) * nx + c];
            z[(ny - 1 - r) * nx + c] = s;
        }
    for (size_t k = 0; k < n; k++) {
        if (isnan(z[k]) || (has_nodata && z[k] == nodata)) z[k] = NAN;
        else z[k] = (z[k] * scale + offset) * to_m;
    }
    double dlon = gt[1], dlat = fabs(gt[5]);
    double lon_w = gt[0] + 0.5 * dlon;
    double lat_n = flip ? gt[3] + (ny - 0.5) * gt[5] : gt[3] + 0.5 * gt[5];
    int rc = chute_terrain_add_raster(t, path, (size_t)ny, (size_t)nx, lat_n, lon_w, dlat, dlon, z);
    free(z);
    if (rc != CHUTE_OK) return fail(errbuf, size, rc, "%s", chute_terrain_last_error(t));
    return CHUTE_OK;
}

int chute_gdal_terrain_add(chute_terrain *t, const char *path, char *errbuf, size_t errbuf_size)
{
    if (errbuf && errbuf_size) errbuf[0] = '\0';
    if (!t || !path)
        return fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG, "chute_gdal_terrain_add: %s must not be NULL",
                    t ? "path" : "terrain");
    /* a FIFO would block and a device never end (a path GDAL resolves itself, /vsi..., passes) */
    struct stat st;
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode))
        return fail(errbuf, errbuf_size, CHUTE_E_IO, "%s: not a regular file (a DEM raster is one)", path);
    pthread_once(&registered, register_drivers);
    /* GDAL's messages come back in errbuf, never on stderr (a library prints nothing). */
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
    GDALDatasetH ds = GDALOpenEx(path, GDAL_OF_RASTER | GDAL_OF_READONLY, NULL, NULL, NULL);
    int rc;
    if (!ds)
        rc = fail(errbuf, errbuf_size, CHUTE_E_IO, "%s: GDAL cannot open it as a raster: %s", path, gdal_msg());
    else {
        rc = add(t, path, ds, errbuf, errbuf_size);
        GDALClose(ds);
    }
    CPLPopErrorHandler();
    return rc;
}

const char *chute_gdal_version(void) { return GDALVersionInfo("RELEASE_NAME"); }
