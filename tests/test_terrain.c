/*
 * Landing on a terrain (lib/model/terrain.c, chute_sim_set_terrain; docs/model.md "Terrain"):
 * a plane sloping along the drift against the straight line of the steady descent, in both
 * models; a flat terrain against the constant ground; a cliff edge; a seam of two .hgt tiles
 * against an independent bilinear interpolation of the merged samples; voids refused and
 * filled; bad input. The .hgt tiles are written by the test (synthetic fields).
 */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mc_fixture.h"
#include "sim_internal.h"

#define PI 3.14159265358979323846
#define WIND_E 5.0

static void land(chute_sim *s, double *t, double p[3], double v[3])
{
    int rc = chute_sim_run_to_landing(s, DT_TEST, 2000.0);
    if (rc != CHUTE_OK) print_error("%s\n", chute_sim_last_error(s));
    assert_ok(rc);
    assert_ok(chute_sim_get_landing(s, t, p, v));
}

/* A plane z = a + b x + c y as a grid over [x0, x0 + 2000] x [-200, 200] (bilinear: exact). */
static chute_terrain *plane_grid(double a, double b, double c, double x0)
{
    enum { NX = 201, NY = 5 };
    static double z[NX * NY];
    for (int j = 0; j < NY; j++)
        for (int i = 0; i < NX; i++) z[j * NX + i] = a + b * (x0 + 10.0 * i) + c * (-200.0 + 100.0 * j);
    chute_terrain *t;
    assert_ok(chute_terrain_create(&t, NULL, 0));
    assert_ok(chute_terrain_set_grid(t, NX, NY, x0, -200.0, 10.0, 100.0, z));
    return t;
}

typedef struct plane {
    double a, b;
} plane;

static int plane_fn(void *user, double x, double y, double *z, double grad[2])
{
    (void)y;
    const plane *p = user;
    *z = p->a + p->b * x;
    grad[0] = p->b;
    grad[1] = 0.0;
    return 0;
}

/*
 * 3-DOF, plane sloping up along the drift, z = a + b x with b = 0.1. In constant air and a
 * steady wind the descent settles (lag time constant ~2.5 s, test_pointmass.c) to the
 * straight line x = x_c + v_x tau, z = v_z tau through the flat landing (x_c, 0) at the
 * landing velocity v of the flat run. The plane is 30 m below the flat ground at x_c: the
 * line meets it at tau = (a + b x_c) / (v_z - b v_x). Both runs at tolerances 1e-6 of the
 * default (the converged solution, 1e-5 m in test_pointmass.c's drift test): the landing is
 * that point within 1e-5 m, on the plane to the locator's 1e-9 m, with slope atan(b).
 */
static void test_plane_3dof(void **state)
{
    (void)state;
    double tc, pc[3], vc[3], t, p[3], v[3];
    chute_sim *s = chute_test_steady_case_p(CHUTE_MODEL_3DOF, 1000.0, WIND_E, 0.0);
    assert_ok(chute_i_pm_set_tolerance(s, CH_PM_RTOL * 1e-6, CH_PM_ATOL * 1e-6));
    chute_sim *flat;
    assert_ok(chute_sim_clone(s, &flat, NULL, 0));
    land(flat, &tc, pc, vc);
    const double b = 0.1, a = -30.0 - b * pc[0];
    double tau = (a + b * pc[0]) / (vc[2] - b * vc[0]);
    double xe = pc[0] + vc[0] * tau, ze = vc[2] * tau;
    for (int kind = 0; kind < 2; kind++) {
        chute_terrain *tr;
        plane pf = {a, b};
        if (kind == 0) tr = plane_grid(a, b, 0.0, -100.0);
        else {
            assert_ok(chute_terrain_create(&tr, NULL, 0));
            assert_ok(chute_terrain_set_function(tr, plane_fn, &pf));
        }
        chute_sim *c;
        assert_ok(chute_sim_clone(s, &c, NULL, 0));
        assert_ok(chute_sim_set_terrain(c, tr));
        chute_terrain_destroy(tr); /* the simulation keeps its reference */
        land(c, &t, p, v);
        double hz, grad[2], slope;
        assert_ok(chute_sim_get_landing_ground(c, &hz, grad, &slope));
        print_message("3-DOF plane (%s): landing x = %.9f m, z = %.9f m; line meets plane at x = %.9f, z = %.9f\n",
                      kind ? "function" : "grid", p[0], p[2], xe, ze);
        assert_near(p[0], xe, 1e-5);
        assert_near(p[2], ze, 1e-5);
        assert_near(t, tc + tau, 1e-6);
        assert_near(p[2], a + b * p[0], 1e-9);
        assert_near(hz, a + b * p[0], 1e-9);
        assert_near(grad[0], b, 1e-12);
        assert_near(grad[1], 0.0, 1e-12);
        assert_near(slope, atan(b) * 180.0 / PI, 1e-9);
        chute_sim_destroy(c);
    }
    chute_sim_destroy(flat);
    chute_sim_destroy(s);
}

/*
 * 6-DOF: the fixed step (0.01 s) makes the terrain run the flat run step for step until the
 * step that crosses the plane (the same advance from the same state), so the landing lies
 * between two rows of the flat run (recorded every step, ground far below) where
 * g = z - h(x) changes sign, on the chord between them within the chord's error
 * |a| dt^2 / 8 (~1e-5 m at the few m/s^2 of the swinging payload: bound 1e-3 m), and on the
 * plane to the locator's 1e-9 m.
 */
static void test_plane_6dof(void **state)
{
    (void)state;
    chute_sim *s = chute_test_steady_case_p(CHUTE_MODEL_6DOF, 1000.0, WIND_E, 0.0);
    const size_t cap = 20000, ncol = (size_t)chute_record_column_count();
    double *rows = malloc(cap * ncol * sizeof *rows);
    assert_non_null(rows);
    chute_sim *flat;
    assert_ok(chute_sim_clone(s, &flat, NULL, 0));
    assert_ok(chute_sim_set_ground_altitude(flat, -100.0));
    assert_ok(chute_sim_record_into(flat, DT_TEST, rows, cap, ncol));
    double t, p[3], v[3];
    land(flat, &t, p, v);
    size_t n;
    assert_ok(chute_sim_get_recorded_rows(flat, &n));
    assert_true(n <= cap);
    /* the plane 20 m above the flat run's position at z = 0 */
    const double b = -0.2;
    size_t r0 = 0;
    while (r0 < n && rows[r0 * ncol + CHUTE_REC_PAYLOAD_Z] > 0.0) r0++;
    double x0 = rows[r0 * ncol + CHUTE_REC_PAYLOAD_X], a = 20.0 - b * x0;
    chute_terrain *tr = plane_grid(a, b, 0.0, -100.0);
    chute_sim *c;
    assert_ok(chute_sim_clone(s, &c, NULL, 0));
    assert_ok(chute_sim_set_terrain(c, tr));
    chute_terrain_destroy(tr);
    land(c, &t, p, v);
    size_t r = 0;
    while (r + 1 < n && rows[(r + 1) * ncol + CHUTE_REC_PAYLOAD_Z] - (a + b * rows[(r + 1) * ncol + CHUTE_REC_PAYLOAD_X]) > 0.0)
        r++;
    const double *A = rows + r * ncol, *B = rows + (r + 1) * ncol;
    double gA = A[CHUTE_REC_PAYLOAD_Z] - (a + b * A[CHUTE_REC_PAYLOAD_X]);
    double gB = B[CHUTE_REC_PAYLOAD_Z] - (a + b * B[CHUTE_REC_PAYLOAD_X]);
    double f = gA / (gA - gB);
    double xl = A[CHUTE_REC_PAYLOAD_X] + f * (B[CHUTE_REC_PAYLOAD_X] - A[CHUTE_REC_PAYLOAD_X]);
    double zl = A[CHUTE_REC_PAYLOAD_Z] + f * (B[CHUTE_REC_PAYLOAD_Z] - A[CHUTE_REC_PAYLOAD_Z]);
    print_message("6-DOF plane: landing x = %.9f, z = %.9f at t = %.6f s; chord of the flat run x = %.9f, z = %.9f\n",
                  p[0], p[2], t, xl, zl);
    assert_true(t >= A[CHUTE_REC_TIME] && t <= B[CHUTE_REC_TIME]);
    assert_near(p[0], xl, 1e-3);
    assert_near(p[2], zl, 1e-3);
    assert_near(p[2], a + b * p[0], 1e-9);
    double hz, slope;
    assert_ok(chute_sim_get_landing_ground(c, &hz, NULL, &slope));
    assert_near(slope, atan(-b) * 180.0 / PI, 1e-9);
    free(rows);
    chute_sim_destroy(c);
    chute_sim_destroy(flat);
    chute_sim_destroy(s);
}

/*
 * A level terrain at the ground altitude is the constant ground: in the 6-DOF model the event
 * value z - h and its rate v_z - 0 v_x - 0 v_y are the constant ground's to the bit, so the
 * landing is identical to the bit; the 3-DOF model locates it by another path (no
 * prediction of the crossing), within 1e-6 m at tight tolerances. The same holds when the
 * release is off the terrain's grid (above its highest sample) and the landing on it.
 */
static void test_level_terrain_is_the_ground(void **state)
{
    (void)state;
    for (int model = 0; model < 2; model++) {
        chute_sim *s = chute_test_steady_case_p(model ? CHUTE_MODEL_3DOF : CHUTE_MODEL_6DOF, 1000.0, WIND_E, 0.0);
        if (model) assert_ok(chute_i_pm_set_tolerance(s, CH_PM_RTOL * 1e-6, CH_PM_ATOL * 1e-6));
        assert_ok(chute_sim_set_ground_altitude(s, 120.0));
        chute_sim *c;
        assert_ok(chute_sim_clone(s, &c, NULL, 0));
        chute_terrain *tr = plane_grid(120.0, 0.0, 0.0, -100.0);
        assert_ok(chute_sim_set_terrain(c, tr));
        chute_terrain_destroy(tr);
        double t0, p0[3], v0[3], t1, p1[3], v1[3];
        land(s, &t0, p0, v0);
        land(c, &t1, p1, v1);
        print_message("%s: level terrain lands %.3g m from the constant ground\n", model ? "3-DOF" : "6-DOF",
                      hypot(p1[0] - p0[0], p1[1] - p0[1]));
        if (!model) {
            assert_memory_equal(p0, p1, sizeof p0);
            assert_memory_equal(&t0, &t1, sizeof t0);
        } else {
            assert_near(p1[0], p0[0], 1e-6);
            assert_near(p1[2], p0[2], 1e-9);
            assert_near(t1, t0, 1e-7);
        }
        /* a grid only around the landing (x in [150, 400] m): the release at x = 0 is off it,
         * accepted above its highest sample (g = z - 120 m there, the same numbers) */
        chute_terrain *part;
        static const double zp[4] = {120.0, 120.0, 120.0, 120.0};
        assert_ok(chute_terrain_create(&part, NULL, 0));
        assert_ok(chute_terrain_set_grid(part, 2, 2, 150.0, -100.0, 250.0, 200.0, zp));
        chute_sim *cp;
        assert_ok(chute_sim_clone(s, &cp, NULL, 0));
        assert_ok(chute_sim_set_terrain(cp, part));
        chute_terrain_destroy(part);
        double t2, p2[3], v2[3];
        land(cp, &t2, p2, v2);
        assert_true(p2[0] > 150.0 && p2[0] < 400.0);
        if (!model) assert_memory_equal(p0, p2, sizeof p0);
        else assert_near(p2[0], p0[0], 1e-6);
        chute_sim_destroy(cp);
        const chute_terrain *got;
        assert_ok(chute_sim_get_terrain(c, &got));
        assert_non_null(got);
        assert_ok(chute_sim_set_terrain(c, NULL)); /* back to the constant ground */
        land(c, &t1, p1, v1);
        assert_memory_equal(p0, p1, sizeof p0);
        chute_sim_destroy(c);
        chute_sim_destroy(s);
    }
}

/*
 * A cliff: a plateau at 100 m that ends at x_e, falling to 0 over one 1 m cell. The steady
 * line of the flat landing (as in test_plane_3dof) reaches z = 100 m at x_100. With the
 * edge 3 m past x_100 the body lands on the plateau at x_100 (just before the edge); with
 * the edge 3 m before it, the body passes the edge 0.84 m above it (3 m of drift is 0.84 m
 * of fall at the 3.6:1 glide of 18 m/s down in 5 m/s of wind), clears the face (it falls
 * 100 m in that cell) and lands at the foot: the flat landing, just past the edge, to 1e-5 m.
 */
static void test_cliff_edge(void **state)
{
    (void)state;
    chute_sim *s = chute_test_steady_case_p(CHUTE_MODEL_3DOF, 1000.0, WIND_E, 0.0);
    assert_ok(chute_i_pm_set_tolerance(s, CH_PM_RTOL * 1e-6, CH_PM_ATOL * 1e-6));
    chute_sim *flat;
    assert_ok(chute_sim_clone(s, &flat, NULL, 0));
    double tc, pc[3], vc[3], t, p[3], v[3];
    land(flat, &tc, pc, vc);
    double x100 = pc[0] + vc[0] * (100.0 / vc[2]);
    enum { NX = 1001 };
    static double z[NX * 2];
    for (int side = 0; side < 2; side++) {
        double xe = x100 + (side ? -3.0 : 3.0), x0 = floor(xe) - 500.0;
        for (int i = 0; i < NX; i++) z[i] = z[NX + i] = x0 + i <= floor(xe) ? 100.0 : 0.0;
        /* the grid's nodes fall on whole metres: the edge is the last node at 100 m */
        xe = floor(xe);
        chute_terrain *tr;
        assert_ok(chute_terrain_create(&tr, NULL, 0));
        assert_ok(chute_terrain_set_grid(tr, NX, 2, x0, -100.0, 1.0, 200.0, z));
        chute_sim *c;
        assert_ok(chute_sim_clone(s, &c, NULL, 0));
        assert_ok(chute_sim_set_terrain(c, tr));
        chute_terrain_destroy(tr);
        land(c, &t, p, v);
        print_message("cliff (edge at x = %.3f m, x_100 = %.3f m): landing x = %.6f m, z = %.6f m\n", xe, x100, p[0],
                      p[2]);
        if (side == 0) {
            assert_true(p[0] < xe);
            assert_near(p[0], x100, 1e-5);
            assert_near(p[2], 100.0, 1e-9);
        } else {
            assert_true(p[0] > xe + 1.0);
            assert_near(p[0], pc[0], 1e-5);
            assert_near(p[2], 0.0, 1e-9);
        }
        chute_sim_destroy(c);
    }
    chute_sim_destroy(flat);
    chute_sim_destroy(s);
}

/*
 * A Monte Carlo run on a terrain, two threads sharing it: each sample's land_z_m is the
 * terrain's height at its landing (the same bilinear surface: to the bit), its landing is on
 * that surface (z within 1e-9 m), and land_slope_deg is atan |grad h| there. The plane
 * rises 10 % north, so the release's y offset (sd 30 m) spreads the heights: they must differ.
 */
static void test_mc_columns(void **state)
{
    (void)state;
    enum { N = 24 };
    chute_sim *s = chute_test_steady_case_p(CHUTE_MODEL_3DOF, 1000.0, WIND_E, 0.0);
    chute_terrain *tr = plane_grid(-50.0, 0.02, 0.1, -300.0);
    assert_ok(chute_sim_set_terrain(s, tr));
    chute_mc *mc;
    assert_ok(chute_mc_create(s, NULL, &mc, NULL, 0));
    assert_ok(chute_mc_set_samples(mc, N));
    assert_ok(chute_mc_set_threads(mc, 2));
    assert_ok(chute_mc_set_input(mc, CHUTE_INPUT_RELEASE_Y, CHUTE_DIST_NORMAL, 0.0, 30.0));
    double x[N], y[N], z[N], sl[N];
    assert_ok(chute_mc_bind_column(mc, CHUTE_MC_LAND_X, x, N, 1));
    assert_ok(chute_mc_bind_column(mc, CHUTE_MC_LAND_Y, y, N, 1));
    assert_ok(chute_mc_bind_column(mc, CHUTE_MC_LAND_Z, z, N, 1));
    assert_ok(chute_mc_bind_column(mc, CHUTE_MC_LAND_SLOPE, sl, N, 1));
    assert_ok(chute_mc_run(mc));
    double zmin = HUGE_VAL, zmax = -HUGE_VAL;
    for (int i = 0; i < N; i++) {
        double h, g[2];
        assert_ok(chute_terrain_height(tr, x[i], y[i], &h, g));
        assert_memory_equal(&z[i], &h, sizeof h);
        assert_near(z[i], -50.0 + 0.02 * x[i] + 0.1 * y[i], 1e-9);
        assert_near(sl[i], atan(hypot(0.02, 0.1)) * 180.0 / PI, 1e-9);
        if (z[i] < zmin) zmin = z[i];
        if (z[i] > zmax) zmax = z[i];
    }
    print_message("Monte Carlo on a plane: land_z_m from %.3f to %.3f m\n", zmin, zmax);
    assert_true(zmax - zmin > 1.0);
    /* without a terrain: the ground altitude and level */
    assert_ok(chute_sim_set_terrain(s, NULL));
    chute_mc *flat;
    assert_ok(chute_mc_create(s, NULL, &flat, NULL, 0));
    assert_ok(chute_mc_set_samples(flat, N));
    assert_ok(chute_mc_bind_column(flat, CHUTE_MC_LAND_Z, z, N, 1));
    assert_ok(chute_mc_bind_column(flat, CHUTE_MC_LAND_SLOPE, sl, N, 1));
    assert_ok(chute_mc_run(flat));
    for (int i = 0; i < N; i++) {
        assert_near(z[i], 0.0, 0.0);
        assert_near(sl[i], 0.0, 0.0);
    }
    chute_mc_destroy(flat);
    chute_mc_destroy(mc);
    chute_terrain_destroy(tr);
    chute_sim_destroy(s);
}

/* ---------------------------------------------------------------- .hgt tiles */

static char tmpdir[256];

static int setup_dir(void **state)
{
    (void)state;
    snprintf(tmpdir, sizeof tmpdir, "/tmp/chute_terrain_XXXXXX");
    return mkdtemp(tmpdir) ? 0 : -1;
}

static int teardown_dir(void **state)
{
    (void)state;
    char cmd[300];
    snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
    return system(cmd) == 0 ? 0 : -1;
}

/* A synthetic field of latitude and longitude (m): a site near 1500 m with relief. */
static double field(double lat, double lon)
{
    return 1500.0 + 4000.0 * (lon - 8.0) + 25.0 * sin(400.0 * lat) * cos(300.0 * lon);
}

static int16_t sample_of(double lat, double lon) { return (int16_t)floor(field(lat, lon) + 0.5); }

/* Writes tile (lat, lon) of n x n samples of field() as big-endian int16; voids (row, col
 * pairs, count nv) get -32768. Returns the path (static buffer). */
static const char *write_tile(int lat, int lon, int n, const int (*voids)[2], int nv)
{
    static char path[320];
    snprintf(path, sizeof path, "%s/%c%02d%c%03d.hgt", tmpdir, lat < 0 ? 'S' : 'N', abs(lat), lon < 0 ? 'W' : 'E',
             abs(lon));
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    unsigned char *buf = malloc((size_t)n * 2);
    assert_non_null(buf);
    for (int r = 0; r < n; r++) {
        for (int c = 0; c < n; c++) {
            int16_t v = sample_of(lat + 1.0 - (double)r / (n - 1), lon + (double)c / (n - 1));
            for (int k = 0; k < nv; k++)
                if (voids[k][0] == r && voids[k][1] == c) v = -32768;
            uint16_t u = (uint16_t)v;
            buf[2 * c] = (unsigned char)(u >> 8);
            buf[2 * c + 1] = (unsigned char)(u & 0xFF);
        }
        assert_int_equal(fwrite(buf, 2, (size_t)n, f), (size_t)n);
    }
    free(buf);
    assert_int_equal(fclose(f), 0);
    return path;
}

/* The merged reference: the same samples as one lat/lon array over both tiles (lat 46..47,
 * lon 7..9, 1/1200 degree), interpolated bilinearly by this test's own code, placed by the
 * flat-earth rule at the origin below. */
typedef struct merged {
    double lat0, lon0, mn, me; /* origin and its radii, m per radian */
} merged;

static void radii(double lat0, double *mn, double *me)
{
    double f = 1.0 / 298.257223563, e2 = f * (2.0 - f), s = sin(lat0 * PI / 180.0), w = sqrt(1.0 - e2 * s * s);
    *mn = 6378137.0 * (1.0 - e2) / (w * w * w);
    *me = 6378137.0 / w * cos(lat0 * PI / 180.0);
}

static int merged_fn(void *user, double x, double y, double *z, double grad[2])
{
    const merged *m = user;
    double lat = m->lat0 + y / m->mn * 180.0 / PI, lon = m->lon0 + x / m->me * 180.0 / PI;
    double u = (lon - 7.0) * 1200.0, v = (47.0 - lat) * 1200.0; /* column, row of the merged array */
    if (!(u >= 0 && u <= 2400 && v >= 0 && v <= 1200)) return 1;
    int i = (int)floor(u), j = (int)floor(v);
    if (i > 2399) i = 2399;
    if (j > 1199) j = 1199;
    double fa = u - i, fb = v - j;
#define S(r, c) ((double)sample_of(47.0 - (r) / 1200.0, 7.0 + (c) / 1200.0))
    double z00 = S(j, i), z10 = S(j, i + 1), z01 = S(j + 1, i), z11 = S(j + 1, i + 1);
#undef S
    *z = (1 - fb) * ((1 - fa) * z00 + fa * z10) + fb * ((1 - fa) * z01 + fa * z11);
    double du = (1 - fb) * (z10 - z00) + fb * (z11 - z01), dv = (1 - fa) * (z01 - z00) + fa * (z11 - z10);
    grad[0] = du * 1200.0 * 180.0 / PI / m->me;
    grad[1] = -dv * 1200.0 * 180.0 / PI / m->mn;
    return 0;
}

/*
 * A seam: tiles N46E007 and N46E008 share the column at 8 deg E. A release 150 m west of it
 * at 2600 m, drifting east in 5 m/s, lands ~90 m east of it (the release above the first
 * tile, the landing on the second). The landing equals the landing on the merged samples
 * interpolated independently (merged_fn) within 1e-6 m (both locate g = 0 to 1e-9 m; their
 * arithmetic differs in the last bits), in both models (the 3-DOF at tolerances 1e-6 of the
 * default: at the default its steps, cut by the terrain's slope bound, differ by ~1e-4 m).
 */
static void test_tile_seam(void **state)
{
    (void)state;
    const double lat0 = 46.5, lon0 = 7.998;
    char p7[320], p8[320];
    snprintf(p7, sizeof p7, "%s", write_tile(46, 7, 1201, NULL, 0));
    snprintf(p8, sizeof p8, "%s", write_tile(46, 8, 1201, NULL, 0));
    chute_terrain *tr;
    assert_ok(chute_terrain_create(&tr, NULL, 0));
    assert_ok(chute_terrain_set_origin(tr, lat0, lon0, 0.0, 0.0, 0.0));
    assert_ok(chute_terrain_add_hgt(tr, p7));
    assert_ok(chute_terrain_add_hgt(tr, p8));
    size_t nt;
    assert_ok(chute_terrain_tile_count(tr, &nt));
    assert_int_equal(nt, 2);
    merged m = {lat0, lon0, 0, 0};
    radii(lat0, &m.mn, &m.me);
    /* heights on the seam and either side of it: the tiles and the reference agree */
    double xs = (8.0 - lon0) * PI / 180.0 * m.me;
    for (int k = -2; k <= 2; k++) {
        double x = xs + 0.4 * k, h, g[2], hr, gr[2];
        assert_ok(chute_terrain_height(tr, x, 123.0, &h, g));
        assert_int_equal(merged_fn(&m, x, 123.0, &hr, gr), 0);
        assert_near(h, hr, 1e-9);
        if (k) assert_near(g[0], gr[0], 1e-9);
    }
    chute_terrain *ref;
    assert_ok(chute_terrain_create(&ref, NULL, 0));
    assert_ok(chute_terrain_set_function(ref, merged_fn, &m));
    for (int model = 0; model < 2; model++) {
        chute_sim *s = chute_test_steady_case_p(model ? CHUTE_MODEL_3DOF : CHUTE_MODEL_6DOF, 2600.0, WIND_E, 0.0);
        /* the 3-DOF steps depend on the terrain's slope bound (the function has none): at the
         * converged tolerances the paths agree */
        if (model) assert_ok(chute_i_pm_set_tolerance(s, CH_PM_RTOL * 1e-6, CH_PM_ATOL * 1e-6));
        double t[2], p[2][3], v[3];
        for (int k = 0; k < 2; k++) {
            chute_sim *c;
            assert_ok(chute_sim_clone(s, &c, NULL, 0));
            assert_ok(chute_sim_set_terrain(c, k ? ref : tr));
            land(c, &t[k], p[k], v);
            chute_sim_destroy(c);
        }
        print_message("%s seam: tiles land at x = %.9f m (seam at %.3f m), z = %.6f m; merged %.9f m, z = %.6f m\n",
                      model ? "3-DOF" : "6-DOF", p[0][0], xs, p[0][2], p[1][0], p[1][2]);
        assert_true(p[0][0] > xs + 50.0);
        assert_true(p[0][2] > 1400.0);
        assert_near(p[0][0], p[1][0], 1e-6);
        assert_near(p[0][1], p[1][1], 1e-6);
        assert_near(p[0][2], p[1][2], 1e-6);
        chute_sim_destroy(s);
    }
    /* in use: the terrain can no longer change */
    chute_sim *s = chute_test_steady_case_p(CHUTE_MODEL_3DOF, 2600.0, WIND_E, 0.0);
    assert_ok(chute_sim_set_terrain(s, tr));
    assert_status(chute_terrain_add_hgt(tr, p7), CHUTE_E_STATE);
    assert_contains(chute_terrain_last_error(tr), "in use");
    /* below the tiles' top outside them: the run stops, naming the place */
    assert_ok(chute_sim_set_level_release(s, (const double[3]){-90000.0, 0.0, 1600.0}, (const double[3]){0, 0, -5}));
    assert_status(chute_sim_run_to_landing(s, DT_TEST, 2000.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "outside the 2 tiles");
    assert_contains(chute_sim_last_error(s), "N46E006.hgt");
    chute_sim_destroy(s);
    chute_terrain_destroy(ref);
    chute_terrain_destroy(tr);
}

/* Voids: refused by default (the tile's name, the count, the first void's row, column and
 * place); filled on request by the inverse-distance mean of the nearest valid samples along
 * the row and the column: a lone void takes the mean of its four neighbours, the centre of a
 * 3 x 3 void block the mean of the four samples two away. */
static void test_void(void **state)
{
    (void)state;
    int v[10][2] = {{600, 700}};
    int nv = 1;
    for (int r = 299; r <= 301; r++)
        for (int c = 399; c <= 401; c++) v[nv][0] = r, v[nv][1] = c, nv++;
    const char *path = write_tile(46, 7, 1201, (const int(*)[2])v, nv);
    chute_terrain *tr;
    assert_ok(chute_terrain_create(&tr, NULL, 0));
    assert_status(chute_terrain_add_hgt(tr, path), CHUTE_E_STATE); /* no origin yet */
    assert_contains(chute_terrain_last_error(tr), "origin");
    assert_ok(chute_terrain_set_origin(tr, 46.5, 7.5, 0.0, 0.0, 0.0));
    assert_status(chute_terrain_add_hgt(tr, path), CHUTE_E_PARSE);
    const char *msg = chute_terrain_last_error(tr);
    print_message("%s\n", msg);
    assert_contains(msg, "N46E007.hgt");
    assert_contains(msg, "10 void samples");
    assert_contains(msg, "row 299, column 399");
    assert_contains(msg, "latitude 46.750833, longitude 7.332500");
    assert_ok(chute_terrain_set_void_rule(tr, CHUTE_TERRAIN_VOID_FILL));
    assert_ok(chute_terrain_add_hgt(tr, path));
    merged m = {46.5, 7.5, 0, 0};
    radii(46.5, &m.mn, &m.me);
    struct {
        int r, c, d;
    } at[2] = {{600, 700, 1}, {300, 400, 2}};
    for (int k = 0; k < 2; k++) {
        int r = at[k].r, c = at[k].c, d = at[k].d;
        double lat = 47.0 - r / 1200.0, lon = 7.0 + c / 1200.0;
        double x = (lon - 7.5) * PI / 180.0 * m.me, y = (lat - 46.5) * PI / 180.0 * m.mn, h;
        double mean = 0.25 * (sample_of(lat + d / 1200.0, lon) + sample_of(lat - d / 1200.0, lon) +
                              sample_of(lat, lon + d / 1200.0) + sample_of(lat, lon - d / 1200.0));
        assert_ok(chute_terrain_height(tr, x, y, &h, NULL));
        print_message("filled void at row %d, column %d: %.6f m, rule %.2f m\n", r, c, h, floor(mean + 0.5));
        assert_near(h, floor(mean + 0.5), 1e-6);
    }
    chute_terrain_destroy(tr);
}

/* Bad input: names, sizes, arguments; each error names the parameter and its value. */
static void test_bad_input(void **state)
{
    (void)state;
    chute_terrain *tr;
    assert_ok(chute_terrain_create(&tr, NULL, 0));
    assert_status(chute_terrain_set_origin(tr, 95.0, 0.0, 0, 0, 0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_terrain_last_error(tr), "latitude_deg = 95");
    assert_ok(chute_terrain_set_origin(tr, 46.5, 7.5, 0, 0, 0));
    char path[320];
    snprintf(path, sizeof path, "%s/dem.hgt", tmpdir);
    assert_status(chute_terrain_add_hgt(tr, path), CHUTE_E_INVALID_ARG);
    assert_contains(chute_terrain_last_error(tr), "not a tile name");
    snprintf(path, sizeof path, "%s/N46E007.hgt", tmpdir);
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    fputs("short", f);
    fclose(f);
    assert_status(chute_terrain_add_hgt(tr, path), CHUTE_E_PARSE);
    assert_contains(chute_terrain_last_error(tr), "has 5 bytes");
    snprintf(path, sizeof path, "%s/N10E010.hgt", tmpdir);
    assert_status(chute_terrain_add_hgt(tr, path), CHUTE_E_IO);
    assert_contains(chute_terrain_last_error(tr), "cannot open the terrain tile");
    /* not a regular file: refused at once (a FIFO would block a plain fopen for ever) */
    snprintf(path, sizeof path, "%s/N11E011.hgt", tmpdir);
    assert_int_equal(mkfifo(path, 0600), 0);
    assert_status(chute_terrain_add_hgt(tr, path), CHUTE_E_IO);
    assert_contains(chute_terrain_last_error(tr), "not a regular file");
    assert_status(chute_terrain_set_void_rule(tr, 7), CHUTE_E_INVALID_ARG);
    double z[4] = {0, 1, 2, NAN};
    assert_status(chute_terrain_set_grid(tr, 2, 2, 0, 0, 1, 1, z), CHUTE_E_INVALID_ARG);
    assert_status(chute_terrain_set_grid(tr, 2, 2, 0, 0, 0.0, 1, z), CHUTE_E_INVALID_ARG);
    assert_contains(chute_terrain_last_error(tr), "dx_m");
    /* an empty terrain: nothing to land on */
    chute_sim *s = chute_test_steady_case_p(CHUTE_MODEL_3DOF, 1000.0, 0.0, 0.0);
    assert_status(chute_sim_set_terrain(s, tr), CHUTE_E_INVALID_ARG);
    z[3] = 3.0;
    assert_ok(chute_terrain_set_grid(tr, 2, 2, 0, 0, 1, 1, z));
    double h, g[2];
    assert_ok(chute_terrain_height(tr, 0.5, 0.5, &h, g));
    assert_near(h, 1.5, 1e-15);
    assert_near(g[0], 1.0, 1e-15);
    assert_near(g[1], 2.0, 1e-15);
    assert_status(chute_terrain_height(tr, 1.5, 0.5, &h, g), CHUTE_E_INVALID_ARG);
    assert_contains(chute_terrain_last_error(tr), "outside the grid");
    chute_sim_destroy(s);
    chute_terrain_destroy(tr);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_plane_3dof),
        cmocka_unit_test(test_plane_6dof),
        cmocka_unit_test(test_level_terrain_is_the_ground),
        cmocka_unit_test(test_cliff_edge),
        cmocka_unit_test(test_mc_columns),
        cmocka_unit_test(test_tile_seam),
        cmocka_unit_test(test_void),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, setup_dir, teardown_dir);
}
