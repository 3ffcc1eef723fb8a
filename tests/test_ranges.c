/*
 * Physical ranges of the component setters (issue 8, finding 5): a denormal or an absurd
 * value (1e-310 kg, a 1e200 m^2 area that turns the drag into inf) is refused with a message
 * that names the parameter, gives the range with its unit and the value; both ends of each
 * range are accepted (docs/api.md, "Physical ranges"; lib/base/internal.h holds the numbers).
 * A refused value leaves the previous one in place.
 */
#define CHUTE_EXPERIMENTAL
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "test_util.h"

/* One scalar setter: set(h, v) and get(h) on a handle made by make(), message by msg(h). */
typedef struct range_case {
    const char *what;     /* the parameter's name in the message */
    double lo, hi;        /* the documented range, both ends accepted */
    int zero_ok;          /* 0 is accepted besides [lo, hi] */
    const char *range;    /* how the message prints the range and unit */
    void *(*make)(void);
    void (*destroy)(void *);
    const char *(*msg)(const void *);
    int (*set)(void *, double);
    double (*get)(const void *);
} range_case;

/* ---- handles */
static void *mk_canopy(void) { chute_canopy *h; return chute_canopy_create(&h, NULL, 0) ? NULL : h; }
static void *mk_payload(void) { chute_payload *h; return chute_payload_create(&h, NULL, 0) ? NULL : h; }
static void *mk_network(void) { chute_network *h; return chute_network_create(&h, NULL, 0) ? NULL : h; }
static void *mk_wind(void) { chute_wind *h; return chute_wind_create(&h, NULL, 0) ? NULL : h; }
static void *mk_atm(void) { chute_atmosphere *h; return chute_atmosphere_create(&h, NULL, 0) ? NULL : h; }
static void rm_canopy(void *h) { chute_canopy_destroy(h); }
static void rm_payload(void *h) { chute_payload_destroy(h); }
static void rm_network(void *h) { chute_network_destroy(h); }
static void rm_wind(void *h) { chute_wind_destroy(h); }
static void rm_atm(void *h) { chute_atmosphere_destroy(h); }
static const char *ms_canopy(const void *h) { return chute_canopy_last_error(h); }
static const char *ms_payload(const void *h) { return chute_payload_last_error(h); }
static const char *ms_network(const void *h) { return chute_network_last_error(h); }
static const char *ms_wind(const void *h) { return chute_wind_last_error(h); }
static const char *ms_atm(const void *h) { return chute_atmosphere_last_error(h); }

/* ---- canopy */
static int s_c_mass(void *h, double v) { return chute_canopy_set_mass(h, v); }
static double g_c_mass(const void *h) { double v; chute_canopy_get_mass(h, &v); return v; }
static int s_c_diam(void *h, double v) { return chute_canopy_set_diameter(h, v); }
static double g_c_diam(const void *h) { double v; chute_canopy_get_diameter(h, &v); return v; }
static int s_c_cp(void *h, double v) { return chute_canopy_set_cp_offset(h, v); }
static double g_c_cp(const void *h) { double v; chute_canopy_get_cp_offset(h, &v); return v; }
static int s_c_inertia(void *h, double v)
{
    const double J[9] = {v, 0, 0, 0, 55, 0, 0, 0, 87};
    return chute_canopy_set_inertia(h, J);
}
static double g_c_inertia(const void *h) { double J[9]; chute_canopy_get_inertia(h, J); return J[0]; }
static int s_c_attach(void *h, double v) { return chute_canopy_set_riser_attach(h, (const double[3]){0, 0, v}); }
static double g_c_attach(const void *h) { double p[3]; chute_canopy_get_riser_attach(h, p); return p[2]; }
static int s_c_lateral(void *h, double v) { return chute_canopy_set_added_mass_factors(h, v, 0.0); }
static double g_c_lateral(const void *h) { double a, b; chute_canopy_get_added_mass_factors(h, &a, &b); return a; }
static int s_c_cn_scale(void *h, double v) { return chute_canopy_set_coefficient_scales(h, 1.0, v); }
static double g_c_cn_scale(const void *h) { double a, b; chute_canopy_get_coefficient_scales(h, &a, &b); return b; }
static int s_c_ct_scale(void *h, double v) { return chute_canopy_set_coefficient_scales(h, v, 1.0); }
static double g_c_ct_scale(const void *h) { double a, b; chute_canopy_get_coefficient_scales(h, &a, &b); return a; }
static int s_c_ct_table(void *h, double v)
{
    const double a[2] = {0, 90}, ct[2] = {v, 0}, cn[2] = {0, 0.8};
    return chute_canopy_set_coefficients(h, 2, a, ct, cn);
}
static double g_c_ct_table(const void *h)
{
    double a[32], ct[32], cn[32];
    size_t n;
    chute_canopy_get_coefficients(h, 32, a, ct, cn, &n);
    return ct[0];
}

/* ---- payload */
static int s_p_mass(void *h, double v) { return chute_payload_set_mass(h, v); }
static double g_p_mass(const void *h) { double v; chute_payload_get_mass(h, &v); return v; }
static int s_p_area(void *h, double v) { return chute_payload_set_drag(h, 1.0, v); }
static double g_p_area(const void *h) { double cd, a; chute_payload_get_drag(h, &cd, &a); return a; }
static int s_p_cd(void *h, double v) { return chute_payload_set_drag(h, v, 2.0); }
static double g_p_cd(const void *h) { double cd, a; chute_payload_get_drag(h, &cd, &a); return cd; }
static int s_p_inertia(void *h, double v)
{
    const double J[9] = {166, 0, 0, 0, 416, 0, 0, 0, v};
    return chute_payload_set_inertia(h, J);
}
static double g_p_inertia(const void *h) { double J[9]; chute_payload_get_inertia(h, J); return J[8]; }
/* Adds a point; reads back the last one (a refused point adds none). */
static int s_p_attach(void *h, double v) { return chute_payload_add_attach_point(h, (const double[3]){v, 0, 0}, NULL); }
static double g_p_attach(const void *h)
{
    double p[3] = {NAN, NAN, NAN};
    size_t n = 0;
    chute_payload_get_attach_count(h, &n);
    if (n) chute_payload_get_attach_point(h, n - 1, p);
    return p[0];
}

/* ---- network */
static int s_n_riser_len(void *h, double v) { return chute_network_set_riser(h, v, 1e6, 0.0); }
static double g_n_riser_len(const void *h) { double l, k, c; chute_network_get_riser(h, &l, &k, &c); return l; }
static int s_n_riser_k(void *h, double v) { return chute_network_set_riser(h, 2.0, v, 0.0); }
static double g_n_riser_k(const void *h) { double l, k, c; chute_network_get_riser(h, &l, &k, &c); return k; }
static int s_n_riser_c(void *h, double v) { return chute_network_set_riser(h, 2.0, 1e6, v); }
static double g_n_riser_c(const void *h) { double l, k, c; chute_network_get_riser(h, &l, &k, &c); return c; }
static int s_n_conf(void *h, double v) { return chute_network_set_confluence_mass(h, v); }
static double g_n_conf(const void *h) { double m; chute_network_get_confluence_mass(h, &m); return m; }
static int s_n_anchor_z(void *h, double v) { return chute_network_set_fixed_anchor(h, (const double[3]){0, 0, v}); }
static double g_n_anchor_z(const void *h)
{
    double p[3] = {NAN, NAN, NAN};
    chute_network_get_fixed_anchor(h, p);
    return p[2];
}

/* ---- wind */
static int s_w_mean(void *h, double v) { return chute_wind_set_mean_constant(h, (const double[3]){v, 0, 0}); }
static double g_w_mean(const void *h) { double m[3]; chute_wind_get_mean_constant(h, m); return m[0]; }
static int s_w_psi(void *h, double v) { return chute_wind_set_gust(h, CHUTE_GUST_3D, v, 50.0, 1100.0, 0.0); }
static double g_w_psi(const void *h) { double psi; chute_wind_get_gust(h, NULL, &psi, NULL, NULL, NULL); return psi; }
static int s_w_scale(void *h, double v) { return chute_wind_set_mean_scale(h, v); }
static double g_w_scale(const void *h) { double s; chute_wind_get_mean_scale(h, &s); return s; }
static int s_w_table_z(void *h, double v)
{
    const double z[2] = {v, v + 1.0}, e[2] = {1, 2}, n[2] = {0, 0};
    if (v + 1.0 > 1e6) return chute_wind_set_mean_table(h, 2, (const double[2]){v - 1.0, v}, e, n, NULL);
    return chute_wind_set_mean_table(h, 2, z, e, n, NULL);
}
static double g_w_table_z(const void *h)
{
    double z[4], e[4], n[4];
    size_t k = 0;
    if (chute_wind_get_mean_table(h, 4, z, e, n, NULL, &k) != CHUTE_OK) return NAN;
    return z[1] > 1e6 - 1.0 ? z[1] : z[0];
}

/* ---- atmosphere */
static int s_a_temp(void *h, double v) { return chute_atmosphere_set_constant(h, 1.2, v, 101325.0); }
static double g_a_temp(const void *h) { double t = NAN; chute_atmosphere_get_constant(h, NULL, &t, NULL); return t; }
static int s_a_rho(void *h, double v) { return chute_atmosphere_set_constant(h, v, 288.15, 101325.0); }
static double g_a_rho(const void *h) { double r = NAN; chute_atmosphere_get_constant(h, &r, NULL, NULL); return r; }
static int s_a_p(void *h, double v) { return chute_atmosphere_set_constant(h, 1.2, 288.15, v); }
static double g_a_p(const void *h) { double p = NAN; chute_atmosphere_get_constant(h, NULL, NULL, &p); return p; }

#define CANOPY mk_canopy, rm_canopy, ms_canopy
#define PAYLOAD mk_payload, rm_payload, ms_payload
#define NETWORK mk_network, rm_network, ms_network
#define WIND mk_wind, rm_wind, ms_wind
#define ATM mk_atm, rm_atm, ms_atm

static const range_case CASES[] = {
    {"canopy mass_kg", 1e-6, 1e7, 0, "[1e-06, 1e+07] kg", CANOPY, s_c_mass, g_c_mass},
    {"canopy diameter_m", 1e-3, 1e3, 0, "[0.001, 1000] m", CANOPY, s_c_diam, g_c_diam},
    {"canopy cp_offset_m", -1e4, 1e4, 0, "[-10000, 10000] m", CANOPY, s_c_cp, g_c_cp},
    {"canopy inertia_kg_m2", 1e-12, 1e12, 0, "[1e-12, 1e+12] kg m^2", CANOPY, s_c_inertia, g_c_inertia},
    {"canopy riser_attach_m", -1e4, 1e4, 0, "[-10000, 10000] m", CANOPY, s_c_attach, g_c_attach},
    {"lateral factor", 0.0, 100.0, 0, "[0, 100]", CANOPY, s_c_lateral, g_c_lateral},
    {"canopy c_n_scale", 0.0, 100.0, 0, "[0, 100]", CANOPY, s_c_cn_scale, g_c_cn_scale},
    {"canopy c_t_scale", 1e-6, 100.0, 0, "[1e-06, 100]", CANOPY, s_c_ct_scale, g_c_ct_scale},
    {"canopy c_t[0]", -100.0, 100.0, 0, "[-100, 100]", CANOPY, s_c_ct_table, g_c_ct_table},
    {"payload mass_kg", 1e-6, 1e7, 0, "[1e-06, 1e+07] kg", PAYLOAD, s_p_mass, g_p_mass},
    {"payload area_m2", 1e-8, 1e6, 1, "0 or in [1e-08, 1e+06] m^2", PAYLOAD, s_p_area, g_p_area},
    {"payload c_d", 0.0, 100.0, 0, "[0, 100]", PAYLOAD, s_p_cd, g_p_cd},
    {"payload inertia_kg_m2", 1e-12, 1e12, 0, "[1e-12, 1e+12] kg m^2", PAYLOAD, s_p_inertia, g_p_inertia},
    {"payload attach_point_m", -1e4, 1e4, 0, "[-10000, 10000] m", PAYLOAD, s_p_attach, g_p_attach},
    {"riser length_m", 1e-5, 1e4, 0, "[1e-05, 10000] m", NETWORK, s_n_riser_len, g_n_riser_len},
    {"riser stiffness_N_m", 1e-6, 1e12, 0, "[1e-06, 1e+12] N/m", NETWORK, s_n_riser_k, g_n_riser_k},
    {"riser damping_N_s_m", 0.0, 1e9, 0, "[0, 1e+09] N s/m", NETWORK, s_n_riser_c, g_n_riser_c},
    {"network confluence_mass_kg", 1e-6, 1e7, 1, "0 or in [1e-06, 1e+07] kg", NETWORK, s_n_conf, g_n_conf},
    {"fixed_anchor_m[2]", -1e4, 1e6, 0, "[-10000, 1e+06] m", NETWORK, s_n_anchor_z, g_n_anchor_z},
    {"wind mean velocity_m_s", -300.0, 300.0, 0, "[-300, 300] m/s", WIND, s_w_mean, g_w_mean},
    {"wind gust psi_m_s", 0.0, 200.0, 0, "[0, 200] m/s", WIND, s_w_psi, g_w_psi},
    {"wind mean_scale", -100.0, 100.0, 0, "[-100, 100]", WIND, s_w_scale, g_w_scale},
    {"wind mean altitude_m", -1e4, 1e6, 0, "[-10000, 1e+06] m", WIND, s_w_table_z, g_w_table_z},
    {"temperature_K", 1.0, 1e4, 0, "[1, 10000] K", ATM, s_a_temp, g_a_temp},
    {"density_kg_m3", 0.0, 1e4, 0, "[0, 10000] kg/m^3", ATM, s_a_rho, g_a_rho},
    {"pressure_Pa", 0.0, 1e8, 0, "[0, 1e+08] Pa", ATM, s_a_p, g_a_p},
};

/* A value the setter must refuse, with how %g prints it. */
static void expect_refused(const range_case *rc, void *h, double v)
{
    double before = rc->get(h);
    int st = rc->set(h, v);
    const char *m = rc->msg(h);
    char printed[64];
    /* NaN and inf meet the finiteness checks first ("must be finite, got nan"); a negative
     * inertia the positive-definiteness check: the range is named for the other values. */
    int ranged = isfinite(v) && !(rc->set == s_c_inertia && v < 0) && !(rc->set == s_p_inertia && v < 0);
    if (ranged) snprintf(printed, sizeof printed, "got %.15g", v);
    else snprintf(printed, sizeof printed, "%g", v);
    if (st != CHUTE_E_INVALID_ARG || !strstr(m, rc->what) || (ranged && !strstr(m, rc->range)) || !strstr(m, printed)) {
        print_error("%s = %g: status %d, message \"%s\" (want the name, \"%s\" and \"%s\")\n", rc->what, v, st, m,
                    rc->range, printed);
        fail();
    }
    double after = rc->get(h);
    if (!(after == before || (isnan(after) && isnan(before)))) {
        print_error("%s = %g refused, but the value changed from %g to %g\n", rc->what, v, before, after);
        fail();
    }
}

static void expect_accepted(const range_case *rc, void *h, double v)
{
    int st = rc->set(h, v);
    if (st != CHUTE_OK) {
        print_error("%s = %.17g (an end of its range) refused: %s\n", rc->what, v, rc->msg(h));
        fail();
    }
    assert_string_equal(rc->msg(h), "");
    if (!(rc->get(h) == v)) {
        print_error("%s = %.17g accepted, but reads back %.17g\n", rc->what, v, rc->get(h));
        fail();
    }
}

static void test_physical_ranges(void **state)
{
    (void)state;
    for (size_t i = 0; i < sizeof CASES / sizeof CASES[0]; i++) {
        const range_case *rc = &CASES[i];
        void *h = rc->make();
        assert_non_null(h);
        expect_accepted(rc, h, rc->lo);
        expect_accepted(rc, h, rc->hi);
        if (rc->zero_ok) expect_accepted(rc, h, 0.0);
        /* Just outside each end (a relative step of 1e-9, or 1e-300 beside a bound of 0). */
        double below = rc->lo > 0 ? rc->lo * (1 - 1e-9) : rc->lo < 0 ? rc->lo * (1 + 1e-9) : -1e-300;
        double above = rc->hi * (1 + 1e-9);
        expect_refused(rc, h, below);
        expect_refused(rc, h, above);
        /* The values of the report: a denormal (unless 0 is in range), absurd magnitudes, NaN, inf. */
        if (rc->lo > 0 && !rc->zero_ok) expect_refused(rc, h, 1e-310);
        if (rc->zero_ok) expect_refused(rc, h, 1e-310);
        expect_refused(rc, h, 1e200);
        expect_refused(rc, h, -1e200);
        expect_refused(rc, h, NAN);
        expect_refused(rc, h, INFINITY);
        rc->destroy(h);
    }
}

/* The finding as reported: a 1e200 m^2 area made the payload drag inf. Now refused, and the
 * drag it had still gives a finite descent. */
static void test_absurd_area_is_refused(void **state)
{
    (void)state;
    chute_payload *p;
    assert_ok(chute_payload_create(&p, NULL, 0));
    assert_status(chute_payload_set_drag(p, 1.05, 1e200), CHUTE_E_INVALID_ARG);
    assert_contains(chute_payload_last_error(p), "area_m2");
    assert_contains(chute_payload_last_error(p), "1e+200");
    assert_contains(chute_payload_last_error(p), "m^2");
    assert_status(chute_payload_set_coefficients(p, 1e200, 2, (const double[2]){0, 90}, (const double[2]){1, 0},
                                                 (const double[2]){0, 1}),
                  CHUTE_E_INVALID_ARG);
    assert_contains(chute_payload_last_error(p), "area_m2");
    double cd, area;
    assert_ok(chute_payload_get_drag(p, &cd, &area));
    assert_true(cd == 1.05 && area == 2.0);
    chute_payload_destroy(p);
}

/* Line-law tables: tensions within [0, 1e12] N and no segment stiffer than a line may be. */
static void test_line_law_ranges(void **state)
{
    (void)state;
    chute_network *n;
    assert_ok(chute_network_create(&n, NULL, 0));
    const double e[3] = {0, 0.1, 0.2};
    assert_ok(chute_network_set_line_law(n, 0, 3, e, (const double[3]){0, 1e5, 3e5}));
    assert_status(chute_network_set_line_law(n, 0, 3, e, (const double[3]){0, 1e5, 1e200}), CHUTE_E_INVALID_ARG);
    assert_contains(chute_network_last_error(n), "tension_N[2]");
    assert_contains(chute_network_last_error(n), "1e+200");
    assert_status(chute_network_set_line_law(n, 0, 3, (const double[3]){0, 1e-300, 0.2}, (const double[3]){0, 1, 2}),
                  CHUTE_E_INVALID_ARG);
    assert_contains(chute_network_last_error(n), "segment 0 .. 1");
    assert_contains(chute_network_last_error(n), "N/m");
    assert_status(chute_network_set_line_law(n, 0, 3, (const double[3]){0, 0.1, 1e200}, (const double[3]){0, 1, 2}),
                  CHUTE_E_INVALID_ARG);
    assert_contains(chute_network_last_error(n), "extension_m[2]");
    /* The accepted law is still the one in place. */
    double ten[4];
    size_t rows = 0;
    assert_ok(chute_network_get_line_law(n, 0, 4, NULL, ten, &rows));
    assert_int_equal(rows, 3);
    assert_true(ten[2] == 3e5);
    chute_network_destroy(n);
}

/* Table columns name the row: an atmosphere table with one absurd altitude. */
static void test_table_rows_named(void **state)
{
    (void)state;
    chute_atmosphere *a;
    assert_ok(chute_atmosphere_create(&a, NULL, 0));
    const double z[3] = {0, 1000, 2e6}, rho[3] = {1.2, 1.1, 0.1};
    assert_status(chute_atmosphere_set_table(a, 3, z, rho, NULL, NULL), CHUTE_E_INVALID_ARG);
    assert_contains(chute_atmosphere_last_error(a), "altitude_m[2]");
    assert_contains(chute_atmosphere_last_error(a), "got 2000000");
    const double z2[3] = {0, 1000, 2000}, rho2[3] = {1.2, 1e-310, 1e5};
    assert_status(chute_atmosphere_set_table(a, 3, z2, rho2, NULL, NULL), CHUTE_E_INVALID_ARG);
    assert_contains(chute_atmosphere_last_error(a), "density_kg_m3[2]");
    int model;
    assert_ok(chute_atmosphere_get_model(a, &model));
    assert_int_equal(model, CHUTE_ATMOSPHERE_US1976);
    chute_atmosphere_destroy(a);

    chute_wind *w;
    assert_ok(chute_wind_create(&w, NULL, 0));
    assert_status(chute_wind_set_mean_table(w, 2, (const double[2]){0, 100}, (const double[2]){5, 400},
                                            (const double[2]){0, 0}, NULL),
                  CHUTE_E_INVALID_ARG);
    assert_contains(chute_wind_last_error(w), "east_m_s[1]");
    assert_contains(chute_wind_last_error(w), "m/s");
    assert_status(chute_wind_set_gust(w, CHUTE_GUST_3D, 5.0, 50.0, 1100.0, 0.0), CHUTE_OK);
    assert_status(chute_wind_set_zone(w, 0, 301.0, 0.0), CHUTE_E_INVALID_ARG);
    assert_contains(chute_wind_last_error(w), "east_m_s");
    /* Gust zones between the altitude bounds: both ends accepted, beyond either refused. */
    assert_ok(chute_wind_set_gust(w, CHUTE_GUST_3D, 5.0, 1e3, 1e6, -1e4));
    assert_status(chute_wind_set_gust(w, CHUTE_GUST_3D, 5.0, 1e3, 1e6 + 1e-3, -1e4), CHUTE_E_INVALID_ARG);
    assert_contains(chute_wind_last_error(w), "z_top_m must be in [-10000, 1e+06] m, got 1000000.001");
    assert_status(chute_wind_set_gust(w, CHUTE_GUST_3D, 5.0, 1e3, 1e6, -1e4 - 1e-3), CHUTE_E_INVALID_ARG);
    assert_contains(chute_wind_last_error(w), "z_bottom_m must be in [-10000, 1e+06] m, got -10000.001");
    double top, bottom;
    assert_ok(chute_wind_get_gust(w, NULL, NULL, NULL, &top, &bottom));
    assert_true(top == 1e6 && bottom == -1e4);
    chute_wind_destroy(w);
}

/* The reference cases and every example stay inside the ranges (they are built by the same
 * setters): creating them succeeds. */
static void test_reference_cases_inside(void **state)
{
    (void)state;
    char err[256] = "";
    for (int v = 1; v <= 3; v++) {
        chute_sim *s = NULL;
        assert_ok(chute_case_p_create(v, NULL, &s, err, sizeof err));
        chute_sim_destroy(s);
    }
    chute_sim *s = NULL;
    assert_ok(chute_case_s_create(0.0, &s, err, sizeof err));
    chute_sim_destroy(s);
    assert_ok(chute_case_s_create(0.25, &s, err, sizeof err));
    chute_sim_destroy(s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_physical_ranges),
        cmocka_unit_test(test_absurd_area_is_refused),
        cmocka_unit_test(test_line_law_ranges),
        cmocka_unit_test(test_table_rows_named),
        cmocka_unit_test(test_reference_cases_inside),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
