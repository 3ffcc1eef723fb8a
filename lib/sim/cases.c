/*
 * Reference cases S and P of docs/reference-cases.md as code (experimental.h). Every number
 * here is the one stated there; the coefficient tables are the library's own copies of
 * data/canopy-T{1,2,3}.csv (also installed as data files).
 */
#include <stdlib.h>
#include <string.h>
#include "sim_internal.h" /* the simulation's message, for chute_case_p_set_initial_state */
#include "chute/experimental.h" /* the prototypes, and with them the exported visibility */

static const double table_alpha[13] = {0, 5, 10, 15, 20, 25, 30, 40, 50, 60, 70, 80, 90};
static const double table_ct[13] = {0.8300, 0.8268, 0.8174, 0.8017, 0.7799, 0.7522, 0.7188,
                                    0.6358, 0.5335, 0.4150, 0.2839, 0.1441, 0.0000};
static const double table_cn[3][13] = {
    /* T1: most stable (porous) */
    {0.0000, 0.1158, 0.2296, 0.3398, 0.4446, 0.5423, 0.6315, 0.7797, 0.8820, 0.9353, 0.9406, 0.9029, 0.8300},
    /* T2: pure drag, C_N = 0.83 sin(alpha) */
    {0.0000, 0.0723, 0.1441, 0.2148, 0.2839, 0.3508, 0.4150, 0.5335, 0.6358, 0.7188, 0.7799, 0.8174, 0.8300},
    /* T3: unstable at 0, stable trim at 20 deg */
    {0.0000, -0.0500, -0.0800, -0.0600, 0.0000, 0.0800, 0.1700, 0.3600, 0.5300, 0.6600, 0.7500, 0.8100, 0.8300},
};
#define NROWS 13

#define VARIANT_OK(v) ((v) >= 1 && (v) <= 3)

int chute_case_p_coefficients(int variant, size_t capacity, double *alpha_deg, double *c_t, double *c_n, size_t *n)
{
    if (!VARIANT_OK(variant) || !n) return CHUTE_E_INVALID_ARG;
    *n = NROWS;
    if (!alpha_deg && !c_t && !c_n) return CHUTE_OK;
    if (capacity < NROWS) return CHUTE_E_BUFFER;
    if (alpha_deg) memcpy(alpha_deg, table_alpha, sizeof table_alpha);
    if (c_t) memcpy(c_t, table_ct, sizeof table_ct);
    if (c_n) memcpy(c_n, table_cn[variant - 1], sizeof table_cn[0]);
    return CHUTE_OK;
}

/* A component setter failed: the handle's message to the caller's buffer. */
static int part_failed(int rc, const char *what, const char *msg, char *errbuf, size_t errbuf_size)
{
    return chute_i_create_fail(errbuf, errbuf_size, rc, "%s: %s", what, msg);
}

int chute_case_p_canopy_create(int variant, chute_canopy **out, char *errbuf, size_t errbuf_size)
{
    if (out) *out = NULL;
    if (!out)
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG, "chute_case_p_canopy_create: out must not be NULL");
    if (!VARIANT_OK(variant))
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG,
                                   "case P canopy variant must be 1, 2 or 3 (T1, T2, T3), got %d", variant);
    chute_canopy *c;
    CH_TRY(chute_canopy_create(&c, errbuf, errbuf_size)); /* its defaults are case P's geometry and mass */
    static const double J[9] = {55, 0, 0, 0, 55, 0, 0, 0, 87};
    static const double attach[3] = {0.0, 0.0, -18.9};
    int rc = chute_canopy_set_mass(c, 15.0);
    if (!rc) rc = chute_canopy_set_inertia(c, J);
    if (!rc) rc = chute_canopy_set_diameter(c, 8.43);
    if (!rc) rc = chute_canopy_set_cp_offset(c, 1.0);
    if (!rc) rc = chute_canopy_set_riser_attach(c, attach);
    if (!rc) rc = chute_canopy_set_coefficients(c, NROWS, table_alpha, table_ct, table_cn[variant - 1]);
    if (rc) {
        part_failed(rc, "case P canopy", chute_canopy_last_error(c), errbuf, errbuf_size);
        chute_canopy_destroy(c);
        return rc;
    }
    *out = c;
    return CHUTE_OK;
}

/* Homogeneous box of mass m with the stated principal inertia (diagonal). */
static int box_payload(double m, const double J_diag[3], chute_payload **out, char *errbuf, size_t errbuf_size)
{
    chute_payload *p;
    CH_TRY(chute_payload_create(&p, errbuf, errbuf_size));
    double J[9] = {0};
    J[0] = J_diag[0];
    J[4] = J_diag[1];
    J[8] = J_diag[2];
    int rc = chute_payload_set_mass(p, m);
    if (!rc) rc = chute_payload_set_inertia(p, J);
    if (rc) {
        part_failed(rc, "payload", chute_payload_last_error(p), errbuf, errbuf_size);
        chute_payload_destroy(p);
        return rc;
    }
    *out = p;
    return CHUTE_OK;
}

/* Four attach points (+-ax, +-ay, 0) in the order (+,+), (+,-), (-,+), (-,-). */
static int add_four_attach(chute_payload *p, double ax, double ay)
{
    static const double sx[4] = {1, 1, -1, -1}, sy[4] = {1, -1, 1, -1};
    for (int i = 0; i < 4; i++) {
        double pt[3] = {sx[i] * ax, sy[i] * ay, 0.0};
        CH_TRY(chute_payload_add_attach_point(p, pt, NULL));
    }
    return CHUTE_OK;
}

static int four_bridles(double bridle_L0, double riser_L0, double k, chute_network **out, char *errbuf,
                        size_t errbuf_size)
{
    chute_network *n;
    CH_TRY(chute_network_create(&n, errbuf, errbuf_size));
    int rc = CHUTE_OK;
    for (size_t i = 0; !rc && i < 4; i++) rc = chute_network_add_bridle(n, i, bridle_L0, k, 0.0, NULL);
    if (!rc) rc = chute_network_set_riser(n, riser_L0, k, 0.0);
    if (rc) {
        part_failed(rc, "network", chute_network_last_error(n), errbuf, errbuf_size);
        chute_network_destroy(n);
        return rc;
    }
    *out = n;
    return CHUTE_OK;
}

int chute_case_p_payload_create(chute_payload **out, char *errbuf, size_t errbuf_size)
{
    if (out) *out = NULL;
    if (!out)
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG, "chute_case_p_payload_create: out must not be NULL");
    static const double J[3] = {166.6667, 416.6667, 416.6667}; /* as stated: 2 x 1 x 1 m box */
    chute_payload *p;
    CH_TRY(box_payload(1000.0, J, &p, errbuf, errbuf_size));
    int rc = chute_payload_set_drag(p, 1.05, 2.0);
    if (!rc) rc = add_four_attach(p, 1.0, 0.5);
    if (rc) {
        part_failed(rc, "case P payload", chute_payload_last_error(p), errbuf, errbuf_size);
        chute_payload_destroy(p);
        return rc;
    }
    *out = p;
    return CHUTE_OK;
}

int chute_case_p_network_create(chute_network **out, char *errbuf, size_t errbuf_size)
{
    if (out) *out = NULL;
    if (!out)
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG, "chute_case_p_network_create: out must not be NULL");
    return four_bridles(2.06155, 2.0, 1e6, out, errbuf, errbuf_size);
}

int chute_case_p_wind_create(int mode, double psi, chute_wind **out, char *errbuf, size_t errbuf_size)
{
    if (out) *out = NULL;
    if (!out)
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG, "chute_case_p_wind_create: out must not be NULL");
    chute_wind *w;
    CH_TRY(chute_wind_create(&w, errbuf, errbuf_size));
    int rc = chute_wind_set_gust(w, mode, psi, 50.0, 1100.0, 0.0);
    if (rc) {
        part_failed(rc, "case P wind", chute_wind_last_error(w), errbuf, errbuf_size);
        chute_wind_destroy(w);
        return rc;
    }
    *out = w;
    return CHUTE_OK;
}

int chute_case_p_set_initial_state(chute_sim *sim)
{
    if (!sim) return CHUTE_E_INVALID_ARG;
    /* Case P's release puts a canopy above the confluence point: a system whose riser ends at
     * a fixed anchor (case S) has none, and a level release would quietly place only its payload. */
    const chute_canopy *canopy = NULL;
    if (chute_sim_get_canopy(sim, &canopy) == CHUTE_OK && !canopy)
        return chute_i_fail(&sim->err, CHUTE_E_STATE,
                            "chute_case_p_set_initial_state: the simulation has no canopy (its riser ends at a fixed "
                            "anchor, as in case S): case P's release needs one");
    const double p[3] = {0, 0, 1000.0}, v[3] = {0, 0, -19.2};
    return chute_sim_set_level_release(sim, p, v);
}

int chute_case_p_create(int variant, const chute_wind *wind, chute_sim **out, char *errbuf, size_t errbuf_size)
{
    if (out) *out = NULL;
    if (!out)
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG, "chute_case_p_create: out must not be NULL");
    if (!VARIANT_OK(variant))
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG,
                                   "case P canopy variant must be 1, 2 or 3 (T1, T2, T3), got %d", variant);
    chute_canopy *c = NULL;
    chute_payload *p = NULL;
    chute_network *n = NULL;
    chute_atmosphere *a = NULL;
    int rc = chute_case_p_canopy_create(variant, &c, errbuf, errbuf_size);
    if (!rc) rc = chute_case_p_payload_create(&p, errbuf, errbuf_size);
    if (!rc) rc = chute_case_p_network_create(&n, errbuf, errbuf_size);
    if (!rc) rc = chute_atmosphere_create(&a, errbuf, errbuf_size);
    if (!rc) rc = chute_sim_create(c, p, n, a, wind, out, errbuf, errbuf_size);
    if (!rc) {
        rc = chute_case_p_set_initial_state(*out);
        if (rc) {
            part_failed(rc, "case P initial state", chute_sim_last_error(*out), errbuf, errbuf_size);
            chute_sim_destroy(*out);
            *out = NULL;
        }
    }
    chute_canopy_destroy(c);
    chute_payload_destroy(p);
    chute_network_destroy(n);
    chute_atmosphere_destroy(a);
    return rc;
}

int chute_case_s_create(double confluence_mass_kg, chute_sim **out, char *errbuf, size_t errbuf_size)
{
    if (out) *out = NULL;
    if (!out)
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG, "chute_case_s_create: out must not be NULL");
    if (!(confluence_mass_kg >= 0.0) || !isfinite(confluence_mass_kg))
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG,
                                   "case S confluence_mass_kg must be finite and >= 0, got %g", confluence_mass_kg);
    static const double J[3] = {436.0746, 2054.8747, 2324.2826}; /* 4.864 x 2.0574 x 1.0 m box */
    static const double anchor[3] = {0.0, 0.0, 5.962580425};
    chute_payload *p = NULL;
    chute_network *n = NULL;
    chute_atmosphere *a = NULL;
    int rc = box_payload(1000.0, J, &p, errbuf, errbuf_size);
    if (!rc) rc = four_bridles(4.75071, 2.0, 1e6, &n, errbuf, errbuf_size);
    if (!rc) rc = chute_atmosphere_create(&a, errbuf, errbuf_size);
    int part = rc;
    if (!rc && ((part = chute_payload_set_drag(p, 0.0, 0.0)) || (part = add_four_attach(p, 2.432, 1.0287))))
        rc = part_failed(part, "case S payload", chute_payload_last_error(p), errbuf, errbuf_size);
    if (!rc && ((part = chute_network_set_fixed_anchor(n, anchor)) ||
                (part = chute_network_set_confluence_mass(n, confluence_mass_kg))))
        rc = part_failed(part, "case S network", chute_network_last_error(n), errbuf, errbuf_size);
    if (!rc && (part = chute_atmosphere_set_constant(a, 0.0, 288.15, 0.0))) /* no air */
        rc = part_failed(part, "case S atmosphere", chute_atmosphere_last_error(a), errbuf, errbuf_size);
    if (!rc) rc = chute_sim_create(NULL, p, n, a, NULL, out, errbuf, errbuf_size);
    if (!rc) {
        const double r[3] = {0, 0, 0}, q[4] = {1, 0, 0, 0}, v[3] = {5, 0, 0}, w[3] = {0, 0, 0};
        const double node[3] = {0.0, 0.0, 3.952773775}; /* static stretch under the weight */
        rc = chute_sim_set_payload_state(*out, r, q, v, w);
        if (!rc) rc = chute_sim_set_confluence_state(*out, node, v);
        if (rc) {
            part_failed(rc, "case S initial state", chute_sim_last_error(*out), errbuf, errbuf_size);
            chute_sim_destroy(*out);
            *out = NULL;
        }
    }
    chute_payload_destroy(p);
    chute_network_destroy(n);
    chute_atmosphere_destroy(a);
    return rc;
}
