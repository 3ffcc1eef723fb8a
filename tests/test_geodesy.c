/*
 * The local frame on WGS84 (lib/model/geodesy.c, lib/sim/sim_geo.c, chute/geodesy.h; docs/model.md "Geographic
 * frame"): the chord quadrature against closed forms (the meridian arc by Helmert's series,
 * a parallel, a rhumb line by the isometric latitude), the simulation's track in both models
 * against the same closed forms, flat-world results unchanged to the bit, the Monte Carlo
 * columns, the track near a pole, bad input.
 */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "mc_fixture.h"
#include "sim_internal.h"

#define A CHUTE_WGS84_A
#define F CHUTE_WGS84_F

/* Meridian arc from the equator to lat (rad) on the ellipsoid, Helmert's series in the third
 * flattening n to n^4: its truncation, of order n^5 a, is below 1e-7 m. */
static double meridian_arc(double lat)
{
    double n = F / (2.0 - F), n2 = n * n, n3 = n2 * n, n4 = n3 * n;
    return A / (1.0 + n) *
           ((1.0 + n2 / 4.0 + n4 / 64.0) * lat - 1.5 * (n - n3 / 8.0) * sin(2.0 * lat) +
            15.0 / 16.0 * (n2 - n4 / 4.0) * sin(4.0 * lat) - 35.0 / 48.0 * n3 * sin(6.0 * lat) +
            315.0 / 512.0 * n4 * sin(8.0 * lat));
}

/* Isometric latitude: d(psi)/d(lat) = M / (N cos lat), so a rhumb line of azimuth alpha has
 * dlon = tan(alpha) dpsi. */
static double isometric(double lat)
{
    double e = sqrt(F * (2.0 - F)), s = sin(lat);
    return atanh(s) - e * atanh(e * s);
}

/* The latitude whose arc from lat0 is d (Newton on the series, dm/dlat = M). */
static double lat_after_arc(double lat0_deg, double d)
{
    double target = meridian_arc(lat0_deg * DEG) + d, lat = lat0_deg * DEG;
    for (int i = 0; i < 20; i++) {
        double m;
        chute_wgs84_radii(lat / DEG, &m, NULL);
        lat -= (meridian_arc(lat) - target) / m;
    }
    return lat / DEG;
}

static void test_radii(void **state)
{
    (void)state;
    double e2 = F * (2.0 - F), m, n;
    assert_ok(chute_wgs84_radii(0.0, &m, &n));
    assert_near(m, A * (1.0 - e2), 1e-6);
    assert_near(n, A, 1e-6);
    assert_ok(chute_wgs84_radii(90.0, &m, &n));
    assert_near(m, A / sqrt(1.0 - e2), 1e-6); /* at the pole M = N = a^2 / b */
    assert_near(n, A / sqrt(1.0 - e2), 1e-6);
    assert_status(chute_wgs84_radii(90.5, &m, &n), CHUTE_E_INVALID_ARG);
    assert_status(chute_wgs84_radii(NAN, &m, &n), CHUTE_E_INVALID_ARG);
}

/* chute_geo_move against the closed forms: due north (the meridian arc), due east (the
 * parallel), and 200 km at 45 deg azimuth (a rhumb line) from 0, 43.5, 65 and 85 deg. The
 * tolerance, 1 mm, is the quadrature's claim (1e-9 of the chord) with room for the series. */
static void test_move_closed_forms(void **state)
{
    (void)state;
    const double lats[] = {0.0, 43.5, 65.0, 85.0, -65.0};
    for (size_t i = 0; i < sizeof lats / sizeof lats[0]; i++) {
        double la0 = lats[i], la, lo;
        assert_ok(chute_geo_move(la0, 10.0, 0.0, 0.0, 100000.0, &la, &lo));
        assert_near(meridian_arc(la * DEG) - meridian_arc(la0 * DEG), 100000.0, 1e-3);
        assert_true(lo == 10.0);
        double n;
        chute_wgs84_radii(la0, NULL, &n);
        assert_ok(chute_geo_move(la0, 10.0, 0.0, 50000.0, 0.0, &la, &lo));
        assert_true(la == la0);
        assert_near((lo - 10.0) * DEG * n * cos(la0 * DEG), 50000.0, 1e-3);
        /* the rhumb line: north-east, 200 km */
        const double d = 200000.0, c = d / sqrt(2.0);
        assert_ok(chute_geo_move(la0, 10.0, 0.0, c, c, &la, &lo));
        assert_near(meridian_arc(la * DEG) - meridian_arc(la0 * DEG), c, 1e-3);
        double dlon = isometric(la * DEG) - isometric(la0 * DEG); /* tan 45 deg = 1 */
        chute_wgs84_radii(la, NULL, &n);
        assert_near((lo - 10.0) * DEG * n * cos(la * DEG), dlon * n * cos(la * DEG), 1e-3);
    }
    /* longitude wraps; bad input */
    double la, lo;
    assert_ok(chute_geo_move(0.0, 179.9, 0.0, 50000.0, 0.0, &la, &lo));
    assert_true(lo < -179.0);
    assert_status(chute_geo_move(91.0, 0.0, 0.0, 1.0, 1.0, &la, &lo), CHUTE_E_INVALID_ARG);
    assert_status(chute_geo_move(0.0, NAN, 0.0, 1.0, 1.0, &la, &lo), CHUTE_E_INVALID_ARG);
    assert_status(chute_geo_move(0.0, 0.0, 0.0, INFINITY, 1.0, &la, &lo), CHUTE_E_INVALID_ARG);
    assert_status(chute_geo_move(0.0, 0.0, 0.0, 1.0, 1.0, NULL, &lo), CHUTE_E_INVALID_ARG);
    /* across the pole: refused */
    assert_status(chute_geo_move(89.999, 0.0, 0.0, 0.0, 1000.0, &la, &lo), CHUTE_E_INVALID_ARG);
}

static void land(chute_sim *s, double p[3])
{
    int rc = chute_sim_run_to_landing(s, DT_TEST, 5000.0);
    if (rc != CHUTE_OK) print_error("%s\n", chute_sim_last_error(s));
    assert_ok(rc);
    assert_ok(chute_sim_get_landing(s, NULL, p, NULL));
}

/*
 * The track of a run in both models. The latitude obeys dlat = dn / M(lat) whatever the
 * path, so the landing's latitude is the one whose meridian arc from the release's is the
 * landing's y (any wind); with an east wind alone the 3-DOF body stays on its parallel (y
 * stays 0 exactly) and its longitude is x / (N cos lat0). Tolerance 1 mm (the quadrature
 * errs by less than 1e-9 of the drift, the series by 1e-7 m).
 */
static void test_sim_track_closed_forms(void **state)
{
    (void)state;
    const int models[] = {CHUTE_MODEL_3DOF, CHUTE_MODEL_6DOF};
    for (int k = 0; k < 2; k++) {
        chute_sim *s = k == 0 ? chute_test_steady_case_p(models[k], 3000.0, 30.0, 30.0) : chute_test_steady_case_p(models[k], 600.0, 6.0, 6.0);
        double p0[3], q[4], v[3], w[3];
        assert_ok(chute_sim_get_payload_state(s, p0, q, v, w));
        assert_ok(chute_sim_set_geo_origin(s, 65.0, 10.0, p0[0], p0[1], 0.0));
        double la, lo;
        assert_ok(chute_sim_get_geo_position(s, &la, &lo)); /* before the run: the origin */
        assert_near(la, 65.0, 1e-12);
        double p[3];
        land(s, p);
        assert_ok(chute_sim_get_landing_geo(s, &la, &lo));
        if (!(p[1] - p0[1] > 100.0)) print_error("model %d: y %g\n", models[k], p[1] - p0[1]);
        assert_true(p[1] - p0[1] > 100.0);
        assert_near(la, lat_after_arc(65.0, p[1] - p0[1]), 1e-3 / 111000.0);
        double la2, lo2;
        assert_ok(chute_sim_get_geo_position(s, &la2, &lo2)); /* on the ground: the landing */
        assert_true(la2 == la && lo2 == lo);
        chute_sim_destroy(s);
    }
    /* along the parallel */
    chute_sim *s = chute_test_steady_case_p(CHUTE_MODEL_3DOF, 3000.0, 40.0, 0.0);
    double p0[3], q[4], v[3], w[3];
    assert_ok(chute_sim_get_payload_state(s, p0, q, v, w));
    assert_ok(chute_sim_set_geo_origin(s, 43.5, -120.0, p0[0], p0[1], 0.0));
    double p[3], la, lo, n;
    land(s, p);
    assert_true(p[1] == p0[1]);
    assert_true(p[0] - p0[0] > 5000.0);
    assert_ok(chute_sim_get_landing_geo(s, &la, &lo));
    assert_true(la == 43.5);
    chute_wgs84_radii(43.5, NULL, &n);
    assert_near((lo + 120.0) * DEG * n * cos(43.5 * DEG), p[0] - p0[0], 1e-3);
    chute_sim_destroy(s);
}

/* A geographic origin changes nothing of the flight: landings to the bit, both models. */
static void test_flat_unchanged(void **state)
{
    (void)state;
    for (int model = CHUTE_MODEL_6DOF; model <= CHUTE_MODEL_3DOF; model++) {
        chute_sim *a = chute_test_steady_case_p(model, 500.0, 12.0, -7.0), *b = chute_test_steady_case_p(model, 500.0, 12.0, -7.0);
        assert_ok(chute_sim_set_geo_origin(b, 52.0, 5.0, 0.0, 0.0, 25.0));
        double pa[3], pb[3], ta, tb;
        land(a, pa);
        land(b, pb);
        chute_sim_get_landing(a, &ta, NULL, NULL);
        chute_sim_get_landing(b, &tb, NULL, NULL);
        assert_memory_equal(pa, pb, sizeof pa);
        assert_true(ta == tb);
        double la, lo;
        assert_status(chute_sim_get_landing_geo(a, &la, &lo), CHUTE_E_STATE);
        assert_ok(chute_sim_get_landing_geo(b, &la, &lo));
        /* the origin's height is in the radii: x, y are metres at the ground's height */
        double m;
        chute_wgs84_radii(52.0, &m, NULL);
        assert_near(la, lat_after_arc(52.0, pb[1] * m / (m + 25.0)), 1e-3 / 111000.0);
        chute_sim_destroy(a);
        chute_sim_destroy(b);
    }
}

/* The recorder's rows read the track at their own state; the last is the landing. */
typedef struct rec_geo {
    chute_sim *s;
    size_t n;
    double lat, lon, y;
    int bad;
} rec_geo;

static int on_row(void *user, const double *row, size_t ncol)
{
    (void)ncol;
    rec_geo *r = user;
    double la = NAN, lo = NAN;
    if (chute_sim_get_geo_position(r->s, &la, &lo) != CHUTE_OK) r->bad++;
    if (r->n && row[CHUTE_REC_PAYLOAD_Y] > r->y && !(la > r->lat)) r->bad++; /* moving north */
    r->lat = la;
    r->lon = lo;
    r->y = row[CHUTE_REC_PAYLOAD_Y];
    r->n++;
    return 0;
}

static void test_recorder_and_mc(void **state)
{
    (void)state;
    for (int model = CHUTE_MODEL_6DOF; model <= CHUTE_MODEL_3DOF; model++) {
        chute_sim *s = chute_test_steady_case_p(model, 500.0, 5.0, 20.0);
        assert_ok(chute_sim_set_geo_origin(s, -33.0, 151.0, 0.0, 0.0, 0.0));
        rec_geo r = {s, 0, 0, 0, 0, 0};
        assert_ok(chute_sim_set_recorder(s, 1.0, on_row, &r));
        double p[3], la, lo;
        land(s, p);
        assert_true(r.n > 10);
        assert_int_equal(r.bad, 0);
        assert_ok(chute_sim_get_landing_geo(s, &la, &lo));
        assert_true(la == r.lat && lo == r.lon);
        assert_ok(chute_sim_set_recorder(s, 1.0, NULL, NULL));
        /* the Monte Carlo columns: sample 0 of a run without inputs is this descent */
        chute_wind *w;
        assert_ok(chute_wind_create(&w, NULL, 0));
        assert_ok(chute_wind_set_mean_constant(w, (const double[3]){5.0, 20.0, 0.0}));
        chute_mc *mc;
        assert_ok(chute_mc_create(s, w, &mc, NULL, 0));
        assert_ok(chute_mc_set_step(mc, DT_TEST));
        assert_int_equal(chute_mc_column_count(), 19);
        int c;
        assert_ok(chute_mc_column_find("land_lat_deg", &c));
        assert_int_equal(c, CHUTE_MC_LAND_LAT);
        assert_ok(chute_mc_column_find("land_lon_deg", &c));
        assert_int_equal(c, CHUTE_MC_LAND_LON);
        double row[19];
        int32_t st;
        assert_ok(chute_mc_run_sample(mc, 0, row, 19, &st, NULL, 0));
        assert_int_equal(st, CHUTE_SAMPLE_OK);
        /* the sample's own track (a sample's wind is the sampler's, not the base's object) */
        assert_near(row[CHUTE_MC_LAND_LAT], lat_after_arc(-33.0, row[CHUTE_MC_LAND_Y]), 1e-3 / 111000.0);
        assert_near(row[CHUTE_MC_LAND_LON], lo, 0.01);
        chute_mc_destroy(mc);
        /* without an origin: NaN */
        assert_ok(chute_sim_clear_geo_origin(s));
        assert_ok(chute_mc_create(s, w, &mc, NULL, 0));
        assert_ok(chute_mc_set_step(mc, DT_TEST));
        assert_ok(chute_mc_run_sample(mc, 0, row, 19, &st, NULL, 0));
        assert_true(isfinite(row[CHUTE_MC_LAND_X]));
        assert_true(isnan(row[CHUTE_MC_LAND_LAT]) && isnan(row[CHUTE_MC_LAND_LON]));
        chute_mc_destroy(mc);
        chute_wind_destroy(w);
        chute_sim_destroy(s);
    }
}

/* 30 m from the axis a north wind carries the body across the pole: the track stops, the run
 * lands in the local frame, the getters say there is no latitude/longitude. */
static void test_pole(void **state)
{
    (void)state;
    chute_sim *s = chute_test_steady_case_p(CHUTE_MODEL_3DOF, 500.0, 0.0, 10.0);
    double b = A * (1.0 - F), lat = 90.0 - 30.0 / b / DEG; /* about 30 m from the pole */
    assert_ok(chute_sim_set_geo_origin(s, lat, 0.0, 0.0, 0.0, 0.0));
    double p[3], la, lo, t, lt;
    int stopped;
    land(s, p);
    assert_status(chute_sim_get_landing_geo(s, &la, &lo), CHUTE_E_STATE);
    assert_status(chute_sim_get_geo_position(s, &la, &lo), CHUTE_E_STATE);
    assert_ok(chute_sim_get_geo_stop(s, &stopped, &t, &lt));
    assert_int_equal(stopped, 1);
    assert_true(t > 0.0 && t < 10.0);
    assert_true(lt > lat);
    chute_sim_destroy(s);
}

static void test_bad_input(void **state)
{
    (void)state;
    chute_sim *s = chute_test_steady_case_p(CHUTE_MODEL_3DOF, 500.0, 0.0, 0.0);
    assert_status(chute_sim_set_geo_origin(s, 90.0, 0.0, 0.0, 0.0, 0.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "latitude_deg = 90");
    assert_status(chute_sim_set_geo_origin(s, NAN, 0.0, 0.0, 0.0, 0.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "latitude_deg = nan");
    assert_status(chute_sim_set_geo_origin(s, 10.0, 180.5, 0.0, 0.0, 0.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "longitude_deg = 180.5");
    assert_status(chute_sim_set_geo_origin(s, 10.0, 0.0, INFINITY, 0.0, 0.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "x_m");
    assert_status(chute_sim_set_geo_origin(s, 10.0, 0.0, 0.0, 0.0, 2e5), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "height_m = 200000");
    assert_status(chute_sim_set_geo_origin(s, 90.0 - 1e-9, 0.0, 0.0, 0.0, 0.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_sim_last_error(s), "axis");
    double la;
    assert_status(chute_sim_get_geo_origin(s, &la, NULL, NULL, NULL, NULL), CHUTE_E_STATE);
    assert_status(chute_sim_get_geo_position(s, &la, NULL), CHUTE_E_STATE);
    assert_status(chute_sim_get_geo_stop(s, NULL, NULL, NULL), CHUTE_E_STATE);
    assert_status(chute_sim_set_geo_origin(NULL, 0.0, 0.0, 0.0, 0.0, 0.0), CHUTE_E_INVALID_ARG);
    assert_ok(chute_sim_set_geo_origin(s, -89.5, -180.0, 1.0, 2.0, -400.0));
    double lo, x0, y0, h;
    assert_ok(chute_sim_get_geo_origin(s, &la, &lo, &x0, &y0, &h));
    assert_true(la == -89.5 && lo == -180.0 && x0 == 1.0 && y0 == 2.0 && h == -400.0);
    assert_status(chute_sim_get_landing_geo(s, &la, &lo), CHUTE_E_STATE); /* not landed */
    chute_sim_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_radii),
        cmocka_unit_test(test_move_closed_forms),
        cmocka_unit_test(test_sim_track_closed_forms),
        cmocka_unit_test(test_flat_unchanged),
        cmocka_unit_test(test_recorder_and_mc),
        cmocka_unit_test(test_pole),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
