/*
 * The DEM component libchute_gdal (lib/gdal, chute_gdal_terrain_add) against the shared
 * libraries, as a program using it links. The test writes its own GeoTIFFs with GDAL's C API
 * (Float64, EPSG:4326, pixel-is-area, 1 arc-second pixels at 46.5 N 7.5 E, ground ~1500 m):
 * a plane z = A + B x + C y of the terrain's own local frame (x, y linear in longitude and
 * latitude there, so the bilinear surface is the plane to rounding) read back at random
 * points; the plane cut into two files at a column, as Copernicus GLO-30 tiles are cut (no
 * shared edge), read across the seam cell; landings on it, released over one file and landing
 * on the other, against the same plane given as a function, in both models, and on the plane
 * (closed form); a cliff; a void refused then filled; rasters refused with their reason.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <gdal.h>
#include <ogr_srs_api.h>
#include <chute/gdal.h>
#include "chute/experimental.h"
#include "mc_fixture.h"

#define PI 3.14159265358979323846
#define LAT0 46.5
#define LON0 7.5
#define STEP (1.0 / 3600.0)
/* the plane: rising 10 % east (along the drift) and 2 % north, 1500 m at the origin */
#define PA 1500.0
#define PB 0.1
#define PC 0.02
#define WIND_E 5.0
#define DT 0.01

static char tmpdir[256];
static double me, mn; /* the terrain's radii at LAT0, m per radian east and north */

static void radii(void)
{
    double f = 1.0 / 298.257223563, e2 = f * (2.0 - f), s = sin(LAT0 * PI / 180.0), w = sqrt(1.0 - e2 * s * s);
    mn = 6378137.0 * (1.0 - e2) / (w * w * w);
    me = 6378137.0 / w * cos(LAT0 * PI / 180.0);
}

static double plane_at(double lat, double lon)
{
    double x = (lon - LON0) * PI / 180.0 * me, y = (lat - LAT0) * PI / 180.0 * mn;
    return PA + PB * x + PC * y;
}

typedef double (*field_fn)(double lat, double lon, int r, int c);

static double field_plane(double lat, double lon, int r, int c)
{
    (void)r, (void)c;
    return plane_at(lat, lon);
}

/* Pixel centre (r, c) of the lattice shared by all the test rasters: row 0 at latitude
 * 46.505, column 0 at longitude 7.495 (the plane's files span 7.495..7.525 E). */
static double lat_of(int r) { return 46.505 - r * STEP; }
static double lon_of(int c) { return 7.495 + c * STEP; }

/* Writes columns [c0, c0 + nc) and rows [0, nr) of the lattice as a GeoTIFF. epsg: its CRS;
 * nodata: the no-data value written at (vr, vc) (vr < 0: none). */
static const char *write_tif(const char *name, int nr, int c0, int nc, field_fn fn, int epsg, int vr, int vc)
{
    static char path[512];
    snprintf(path, sizeof path, "%s/%s", tmpdir, name);
    GDALDriverH drv = GDALGetDriverByName("GTiff");
    assert_non_null(drv);
    GDALDatasetH ds = GDALCreate(drv, path, nc, nr, 1, GDT_Float64, NULL);
    assert_non_null(ds);
    double gt[6] = {lon_of(c0) - 0.5 * STEP, STEP, 0.0, lat_of(0) + 0.5 * STEP, 0.0, -STEP};
    OGRSpatialReferenceH srs = OSRNewSpatialReference(NULL);
    if (epsg == 3855) /* WGS 84 + EGM2008 height, as Copernicus GLO-30 tiles may declare it */
        assert_int_equal(OSRSetFromUserInput(srs, "EPSG:4326+3855"), OGRERR_NONE);
    else
        assert_int_equal(OSRImportFromEPSG(srs, epsg), OGRERR_NONE);
    if (epsg != 4326 && epsg != 3855) {
        /* a projected raster: UTM 32N metres around the same place */
        gt[0] = 415000.0, gt[1] = 30.0, gt[3] = 5151000.0, gt[5] = -30.0;
    }
    assert_int_equal(GDALSetGeoTransform(ds, gt), CE_None);
    assert_int_equal(GDALSetSpatialRef(ds, srs), CE_None);
    OSRDestroySpatialReference(srs);
    GDALRasterBandH band = GDALGetRasterBand(ds, 1);
    assert_int_equal(GDALSetRasterNoDataValue(band, -9999.0), CE_None);
    double *z = malloc((size_t)nr * (size_t)nc * sizeof *z);
    assert_non_null(z);
    for (int r = 0; r < nr; r++)
        for (int c = 0; c < nc; c++)
            z[r * nc + c] = r == vr && c0 + c == vc ? -9999.0 : fn(lat_of(r), lon_of(c0 + c), r, c0 + c);
    assert_int_equal(GDALRasterIO(band, GF_Write, 0, 0, nc, nr, z, nc, nr, GDT_Float64, 0, 0), CE_None);
    free(z);
    GDALClose(ds);
    return path;
}

static chute_terrain *new_terrain(int void_rule)
{
    chute_terrain *t;
    assert_ok(chute_terrain_create(&t, NULL, 0));
    assert_ok(chute_terrain_set_origin(t, LAT0, LON0, 0.0, 0.0, 0.0));
    assert_ok(chute_terrain_set_void_rule(t, void_rule));
    return t;
}

static void add_ok(chute_terrain *t, const char *path)
{
    char err[512];
    int rc = chute_gdal_terrain_add(t, path, err, sizeof err);
    if (rc != CHUTE_OK) print_error("%s\n", err);
    assert_ok(rc);
}

static double x_of(double lon) { return (lon - LON0) * PI / 180.0 * me; }
static double y_of(double lat) { return (lat - LAT0) * PI / 180.0 * mn; }

enum { NR = 37, NC = 109, SEAM = 24 }; /* 46.495..46.505 N, 7.495..7.525 E; files cut before column 24 (x ~ 120 m) */

/* The plane in two files cut at column SEAM (the seam cell between columns 31 and 32 is in
 * neither file): heights and slopes at 2000 random points, seam cells included, equal the
 * plane (bilinear interpolation of a function linear in x and y is exact: 1e-9 m is the
 * rounding of sums of ~1500 m terms); the terrain's extent ends at the outer pixel centres. */
static void test_plane_two_files(void **state)
{
    (void)state;
    char pa[512], pb[512];
    snprintf(pa, sizeof pa, "%s", write_tif("west.tif", NR, 0, SEAM, field_plane, 4326, -1, -1));
    snprintf(pb, sizeof pb, "%s", write_tif("east.tif", NR, SEAM, NC - SEAM, field_plane, 4326, -1, -1));
    chute_terrain *t = new_terrain(CHUTE_TERRAIN_VOID_REFUSE);
    add_ok(t, pa);
    add_ok(t, pb);
    size_t n;
    assert_ok(chute_terrain_tile_count(t, &n));
    assert_int_equal(n, 2);
    rng g = {21};
    int in_seam = 0;
    for (int k = 0; k < 2000; k++) {
        double lat = lat_of(NR - 1) + ((double)(rng_next(&g) >> 11) * 0x1.0p-53) * (NR - 1) * STEP;
        double lon = lon_of(0) + ((double)(rng_next(&g) >> 11) * 0x1.0p-53) * (NC - 1) * STEP;
        if (k < 20) lon = lon_of(SEAM - 1) + (k + 0.5) / 20.0 * STEP; /* in the seam cell */
        double x = x_of(lon), y = y_of(lat), h, gr[2];
        assert_ok(chute_terrain_height(t, x, y, &h, gr));
        in_seam += lon > lon_of(SEAM - 1) && lon < lon_of(SEAM);
        assert_near(h, PA + PB * x + PC * y, 1e-9);
        assert_near(gr[0], PB, 1e-9);
        assert_near(gr[1], PC, 1e-9);
    }
    assert_true(in_seam >= 20);
    double zmax;
    assert_ok(chute_terrain_get_max_height(t, &zmax));
    assert_near(zmax, plane_at(lat_of(0), lon_of(NC - 1)), 1e-9);
    /* past the last pixel centre: outside, naming a file */
    double h;
    assert_status(chute_terrain_height(t, x_of(lon_of(NC - 1) + 0.1 * STEP), 0.0, &h, NULL), CHUTE_E_INVALID_ARG);
    assert_contains(chute_terrain_last_error(t), "outside");
    assert_contains(chute_terrain_last_error(t), "west.tif");
    /* the same file twice: overlapping */
    char err[512];
    assert_status(chute_gdal_terrain_add(t, pa, err, sizeof err), CHUTE_E_INVALID_ARG);
    assert_contains(err, "overlaps");
    chute_terrain_destroy(t);
}

static int plane_fn(void *user, double x, double y, double *z, double grad[2])
{
    (void)user;
    *z = PA + PB * x + PC * y;
    grad[0] = PB;
    grad[1] = PC;
    return 0;
}

static void land(chute_sim *s, double *t, double p[3])
{
    int rc = chute_sim_run_to_landing(s, DT, 2000.0);
    if (rc != CHUTE_OK) print_error("%s\n", chute_sim_last_error(s));
    assert_ok(rc);
    double v[3];
    assert_ok(chute_sim_get_landing(s, t, p, v));
}

/*
 * Landing on the two-file plane, released at 2500 m over the west file, drifting east onto
 * the east one (asserted). The 6-DOF model's fixed step makes the raster run and the
 * function run the same state for state until the crossing, located on each surface to 1e-9
 * m: landings within 1e-6 m. The 3-DOF model's adaptive step is cut by the raster's slope
 * bound (a function has none), so the two paths differ by the integrator's error (up to
 * ~1e-4 m at the default tolerances in test_terrain.c's seam test; 3e-7 m here): within 1e-4 m. Both land on the
 * plane (closed form) to 1e-6 m, where the ground's slope is atan |(B, C)|.
 */
static void test_landing_across_seam(void **state)
{
    (void)state;
    char pa[512], pb[512];
    snprintf(pa, sizeof pa, "%s", write_tif("west.tif", NR, 0, SEAM, field_plane, 4326, -1, -1));
    snprintf(pb, sizeof pb, "%s", write_tif("east.tif", NR, SEAM, NC - SEAM, field_plane, 4326, -1, -1));
    chute_terrain *tr = new_terrain(CHUTE_TERRAIN_VOID_REFUSE);
    add_ok(tr, pa);
    add_ok(tr, pb);
    chute_terrain *ref;
    assert_ok(chute_terrain_create(&ref, NULL, 0));
    assert_ok(chute_terrain_set_function(ref, plane_fn, NULL));
    double xseam = x_of(0.5 * (lon_of(SEAM - 1) + lon_of(SEAM)));
    for (int model = 0; model < 2; model++) {
        chute_sim *s = chute_test_steady_case_p(model ? CHUTE_MODEL_3DOF : CHUTE_MODEL_6DOF, 2500.0, WIND_E, 0.0);
        double t[2], p[2][3];
        for (int k = 0; k < 2; k++) {
            chute_sim *c;
            assert_ok(chute_sim_clone(s, &c, NULL, 0));
            assert_ok(chute_sim_set_terrain(c, k ? ref : tr));
            land(c, &t[k], p[k]);
            if (k == 0) {
                double hz, grad[2], slope;
                assert_ok(chute_sim_get_landing_ground(c, &hz, grad, &slope));
                assert_near(hz, PA + PB * p[0][0] + PC * p[0][1], 1e-6);
                assert_near(slope, atan(hypot(PB, PC)) * 180.0 / PI, 1e-6);
            }
            chute_sim_destroy(c);
        }
        print_message("%s: GeoTIFF landing x = %.9f y = %.9f z = %.9f m (seam at x = %.3f m); function %.9f %.9f %.9f\n",
                      model ? "3-DOF" : "6-DOF", p[0][0], p[0][1], p[0][2], xseam, p[1][0], p[1][1], p[1][2]);
        assert_true(p[0][0] > xseam + 50.0);
        assert_near(p[0][2], PA + PB * p[0][0] + PC * p[0][1], 1e-6);
        double tol = model ? 1e-4 : 1e-6;
        for (int i = 0; i < 3; i++) assert_near(p[0][i], p[1][i], tol);
        assert_near(t[0], t[1], model ? 1e-4 : 1e-6);
        chute_sim_destroy(s);
    }
    chute_terrain_destroy(ref);
    chute_terrain_destroy(tr);
}

/* A cliff: 1600 m up to column 50, 1500 m from column 51 (a 100 m step in one ~21 m cell). */
static double field_cliff(double lat, double lon, int r, int c)
{
    (void)lat, (void)lon, (void)r;
    return c <= 50 ? 1600.0 : 1500.0;
}

/* The cliff is where the file puts it, west up and east down: the samples on either side, the
 * middle of the cliff cell (1550 m) and its slope (-100 m over the cell). */
static void test_cliff(void **state)
{
    (void)state;
    chute_terrain *t = new_terrain(CHUTE_TERRAIN_VOID_REFUSE);
    add_ok(t, write_tif("cliff.tif", NR, 0, NC, field_cliff, 4326, -1, -1));
    double h, g[2], y = y_of(lat_of(10));
    assert_ok(chute_terrain_height(t, x_of(lon_of(50)), y, &h, g));
    assert_near(h, 1600.0, 1e-9);
    assert_ok(chute_terrain_height(t, x_of(lon_of(51)), y, &h, g));
    assert_near(h, 1500.0, 1e-9);
    assert_ok(chute_terrain_height(t, x_of(lon_of(50) + 0.5 * STEP), y, &h, g));
    assert_near(h, 1550.0, 1e-6);
    assert_near(g[0], -100.0 / (STEP * PI / 180.0 * me), 1e-6);
    assert_near(g[1], 0.0, 1e-9);
    assert_ok(chute_terrain_height(t, x_of(lon_of(20)), y, &h, g));
    assert_near(h, 1600.0, 1e-9);
    chute_terrain_destroy(t);
}

/* A void (the no-data value at row 10, column 40): refused by default, naming the file, the
 * count and the place; filled on request by the .hgt rule, which on a plane gives the plane
 * (the mean of the four neighbours at distance 1 of a linear function is its value). */
static void test_void(void **state)
{
    (void)state;
    const char *p = write_tif("void.tif", NR, 0, NC, field_plane, 4326, 10, 40);
    chute_terrain *t = new_terrain(CHUTE_TERRAIN_VOID_REFUSE);
    char err[512];
    assert_status(chute_gdal_terrain_add(t, p, err, sizeof err), CHUTE_E_PARSE);
    print_message("%s\n", err);
    assert_contains(err, "void.tif");
    assert_contains(err, "1 void samples");
    assert_contains(err, "row 10, column 40");
    char where[64];
    snprintf(where, sizeof where, "latitude %.6f, longitude %.6f", lat_of(10), lon_of(40));
    assert_contains(err, where);
    chute_terrain_destroy(t);
    t = new_terrain(CHUTE_TERRAIN_VOID_FILL);
    add_ok(t, p);
    double h, x = x_of(lon_of(40)), y = y_of(lat_of(10));
    assert_ok(chute_terrain_height(t, x, y, &h, NULL));
    assert_near(h, PA + PB * x + PC * y, 1e-9);
    chute_terrain_destroy(t);
}

/* A compound CRS (geographic + a vertical datum: WGS 84 + EGM2008 height) is geographic: read,
 * the heights as they are (the vertical datum is the file's). */
static void test_compound_crs(void **state)
{
    (void)state;
    chute_terrain *t = new_terrain(CHUTE_TERRAIN_VOID_REFUSE);
    add_ok(t, write_tif("compound.tif", NR, 0, NC, field_plane, 3855, -1, -1));
    double h, x = x_of(lon_of(70) + 0.3 * STEP), y = y_of(lat_of(20) - 0.6 * STEP);
    assert_ok(chute_terrain_height(t, x, y, &h, NULL));
    assert_near(h, PA + PB * x + PC * y, 1e-9);
    chute_terrain_destroy(t);
}

/* Rasters it cannot use, each refused naming the file and the reason. */
static void test_refusals(void **state)
{
    (void)state;
    chute_terrain *t = new_terrain(CHUTE_TERRAIN_VOID_REFUSE);
    char err[512], path[512];
    /* projected (UTM 32N) */
    const char *p = write_tif("utm.tif", NR, 0, NC, field_plane, 32632, -1, -1);
    assert_status(chute_gdal_terrain_add(t, p, err, sizeof err), CHUTE_E_UNSUPPORTED);
    print_message("%s\n", err);
    assert_contains(err, "utm.tif");
    assert_contains(err, "projected");
    assert_contains(err, "gdalwarp -t_srs EPSG:4326");
    /* not a raster */
    snprintf(path, sizeof path, "%s/notes.tif", tmpdir);
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs("not a raster\n", f);
    fclose(f);
    assert_status(chute_gdal_terrain_add(t, path, err, sizeof err), CHUTE_E_IO);
    assert_contains(err, "notes.tif: GDAL cannot open it");
    /* missing */
    snprintf(path, sizeof path, "%s/none.tif", tmpdir);
    assert_status(chute_gdal_terrain_add(t, path, err, sizeof err), CHUTE_E_IO);
    assert_contains(err, "none.tif");
    /* a directory */
    assert_status(chute_gdal_terrain_add(t, tmpdir, err, sizeof err), CHUTE_E_IO);
    assert_contains(err, "not a regular file");
    /* without georeferencing */
    snprintf(path, sizeof path, "%s/plain.tif", tmpdir);
    GDALDatasetH ds = GDALCreate(GDALGetDriverByName("GTiff"), path, 4, 4, 1, GDT_Float32, NULL);
    assert_non_null(ds);
    GDALClose(ds);
    assert_status(chute_gdal_terrain_add(t, path, err, sizeof err), CHUTE_E_UNSUPPORTED);
    assert_contains(err, "georeferencing");
    /* no origin */
    chute_terrain *t2;
    assert_ok(chute_terrain_create(&t2, NULL, 0));
    assert_status(chute_gdal_terrain_add(t2, write_tif("w.tif", NR, 0, 4, field_plane, 4326, -1, -1), err, sizeof err),
                  CHUTE_E_STATE);
    assert_contains(err, "origin");
    assert_status(chute_gdal_terrain_add(NULL, path, err, sizeof err), CHUTE_E_INVALID_ARG);
    assert_non_null(chute_gdal_version());
    chute_terrain_destroy(t2);
    chute_terrain_destroy(t);
}

static int setup(void **state)
{
    (void)state;
    GDALAllRegister();
    radii();
    snprintf(tmpdir, sizeof tmpdir, "/tmp/chute_gdal_XXXXXX");
    return mkdtemp(tmpdir) ? 0 : -1;
}

static int teardown(void **state)
{
    (void)state;
    const char *names[] = {"west.tif", "east.tif", "cliff.tif", "void.tif", "utm.tif", "notes.tif", "plain.tif", "w.tif",
                           "compound.tif"};
    char path[512];
    for (size_t i = 0; i < sizeof names / sizeof *names; i++) {
        snprintf(path, sizeof path, "%s/%s", tmpdir, names[i]);
        unlink(path);
        snprintf(path, sizeof path, "%s/%s.aux.xml", tmpdir, names[i]);
        unlink(path);
    }
    rmdir(tmpdir);
    return 0;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_plane_two_files), cmocka_unit_test(test_landing_across_seam),
        cmocka_unit_test(test_cliff),           cmocka_unit_test(test_void),
        cmocka_unit_test(test_compound_crs),    cmocka_unit_test(test_refusals),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
