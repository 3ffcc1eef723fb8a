/* The canopy handle: mass properties, geometry, added-mass factors and C_T/C_N tables. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "model.h"
#include "vec3.h"

/* Pure drag C_D = 0.83 along -v_air: C_T = C_D cos(alpha), C_N = C_D sin(alpha) (canopy T2). */
static int set_pure_drag(chute_canopy *c, double cd)
{
    double a[19], ct[19], cn[19];
    for (int i = 0; i < 19; i++) {
        a[i] = 10.0 * i;
        double r = a[i] * 3.14159265358979323846 / 180.0;
        ct[i] = cd * cos(r);
        cn[i] = cd * sin(r);
    }
    const double *cols[2] = {ct, cn};
    return chute_i_table_set(&c->coef, 19, 2, a, cols);
}

int chute_canopy_create(chute_canopy **out, char *errbuf, size_t errbuf_size)
{
    if (!out) return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG, "chute_canopy_create: out must not be NULL");
    *out = NULL;
    chute_canopy *c = calloc(1, sizeof *c);
    if (!c) return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory creating a canopy");
    c->mass = 15.0;
    c->J[0] = 55.0; c->J[4] = 55.0; c->J[8] = 87.0;
    m3_inverse(c->Jinv, c->J);
    c->D0 = 8.43;
    c->S0 = 3.14159265358979323846 * c->D0 * c->D0 / 4.0;
    c->l_p = 1.0;
    v3_set(c->attach, 0.0, 0.0, -18.9);
    c->am_lateral = 1.0;
    c->am_axial = 0.0;
    c->ct_scale = c->cn_scale = 1.0;
    if (set_pure_drag(c, 0.83) != CHUTE_OK) {
        free(c);
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory creating a canopy");
    }
    *out = c;
    return CHUTE_OK;
}

int chute_canopy_clone(const chute_canopy *src, chute_canopy **out, char *errbuf, size_t errbuf_size)
{
    if (out) *out = NULL;
    if (!out || !src)
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG, "chute_canopy_clone: %s must not be NULL",
                                   !src ? "src" : "out");
    *out = NULL;
    chute_canopy *c = malloc(sizeof *c);
    if (!c) return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory copying a canopy");
    *c = *src;
    if (chute_i_table_copy(&c->coef, &src->coef) != CHUTE_OK) {
        free(c);
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory copying a canopy");
    }
    *out = c;
    return CHUTE_OK;
}

void chute_canopy_destroy(chute_canopy *c)
{
    if (!c) return;
    chute_i_table_free(&c->coef);
    free(c);
}

const char *chute_canopy_last_error(const chute_canopy *c) { return c ? c->err.msg : "canopy is NULL"; }

#define CANOPY_CHECK(c) do { if (!(c)) return CHUTE_E_INVALID_ARG; chute_i_clear(&(c)->err); } while (0)

int chute_canopy_set_mass(chute_canopy *c, double mass_kg)
{
    CANOPY_CHECK(c);
    CH_TRY(chute_i_check_range(&c->err, "canopy mass_kg", mass_kg, CH_MASS_MIN_KG, CH_MASS_MAX_KG, "kg"));
    c->mass = mass_kg;
    return CHUTE_OK;
}
int chute_canopy_get_mass(const chute_canopy *c, double *mass_kg)
{
    if (!c || !mass_kg) return CHUTE_E_INVALID_ARG;
    *mass_kg = c->mass;
    return CHUTE_OK;
}

int chute_canopy_set_inertia(chute_canopy *c, const double J[9])
{
    CANOPY_CHECK(c);
    CH_TRY(chute_i_check_body_inertia(&c->err, "canopy inertia_kg_m2", J));
    memcpy(c->J, J, sizeof c->J);
    m3_inverse(c->Jinv, c->J);
    return CHUTE_OK;
}
int chute_canopy_get_inertia(const chute_canopy *c, double J[9])
{
    if (!c || !J) return CHUTE_E_INVALID_ARG;
    memcpy(J, c->J, sizeof c->J);
    return CHUTE_OK;
}

int chute_canopy_set_diameter(chute_canopy *c, double d)
{
    CANOPY_CHECK(c);
    CH_TRY(chute_i_check_range(&c->err, "canopy diameter_m", d, CH_DIAMETER_MIN_M, CH_DIAMETER_MAX_M, "m"));
    c->D0 = d;
    c->S0 = 3.14159265358979323846 * d * d / 4.0;
    return CHUTE_OK;
}
int chute_canopy_get_diameter(const chute_canopy *c, double *diameter_m)
{
    if (!c || !diameter_m) return CHUTE_E_INVALID_ARG;
    *diameter_m = c->D0;
    return CHUTE_OK;
}

int chute_canopy_set_cp_offset(chute_canopy *c, double l_p)
{
    CANOPY_CHECK(c);
    CH_TRY(chute_i_check_magnitude(&c->err, "canopy cp_offset_m", l_p, CH_LENGTH_MAX_M, "m"));
    c->l_p = l_p;
    return CHUTE_OK;
}
int chute_canopy_get_cp_offset(const chute_canopy *c, double *l_p_m)
{
    if (!c || !l_p_m) return CHUTE_E_INVALID_ARG;
    *l_p_m = c->l_p;
    return CHUTE_OK;
}

int chute_canopy_set_riser_attach(chute_canopy *c, const double p[3])
{
    CANOPY_CHECK(c);
    CH_TRY(chute_i_check_vec3(&c->err, "canopy riser_attach_m", p));
    CH_TRY(chute_i_check_vec3_magnitude(&c->err, "canopy riser_attach_m", p, CH_LENGTH_MAX_M, "m"));
    if (v3_norm(p) == 0.0)
        return chute_i_fail(&c->err, CHUTE_E_INVALID_ARG,
                       "canopy riser_attach_m must not coincide with the mass centre, got (0, 0, 0)");
    v3_copy(c->attach, p);
    return CHUTE_OK;
}
int chute_canopy_get_riser_attach(const chute_canopy *c, double p[3])
{
    if (!c || !p) return CHUTE_E_INVALID_ARG;
    v3_copy(p, c->attach);
    return CHUTE_OK;
}

int chute_canopy_set_added_mass_factors(chute_canopy *c, double lateral, double axial)
{
    CANOPY_CHECK(c);
    CH_TRY(chute_i_check_range(&c->err, "canopy added_mass lateral factor", lateral, 0.0, CH_COEF_MAX, ""));
    CH_TRY(chute_i_check_range(&c->err, "canopy added_mass axial factor", axial, 0.0, CH_COEF_MAX, ""));
    c->am_lateral = lateral;
    c->am_axial = axial;
    return CHUTE_OK;
}
int chute_canopy_get_added_mass_factors(const chute_canopy *c, double *lateral, double *axial)
{
    if (!c) return CHUTE_E_INVALID_ARG;
    if (lateral) *lateral = c->am_lateral;
    if (axial) *axial = c->am_axial;
    return CHUTE_OK;
}

/* Shared by the canopy and payload tables: alpha in [0, 180], from 0, strictly increasing. */
int chute_i_check_coefficient_table(chute_i_error *err, const char *who, size_t n, const double *alpha_deg,
                               const double *c_t, const double *c_n);
int chute_i_check_coefficient_table(chute_i_error *err, const char *who, size_t n, const double *alpha_deg,
                               const double *c_t, const double *c_n)
{
    char name[96];
    snprintf(name, sizeof name, "%s alpha_deg", who);
    CH_TRY(chute_i_check_table_x(err, name, n, alpha_deg, 2));
    if (alpha_deg[0] != 0.0)
        return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s must start at 0, got %g", name, alpha_deg[0]);
    if (alpha_deg[n - 1] > 180.0)
        return chute_i_fail(err, CHUTE_E_INVALID_ARG, "%s must not exceed 180, got %g", name, alpha_deg[n - 1]);
    snprintf(name, sizeof name, "%s c_t", who);
    CH_TRY(chute_i_check_array_range(err, name, n, c_t, -CH_COEF_MAX, CH_COEF_MAX, ""));
    snprintf(name, sizeof name, "%s c_n", who);
    CH_TRY(chute_i_check_array_range(err, name, n, c_n, -CH_COEF_MAX, CH_COEF_MAX, ""));
    return CHUTE_OK;
}

int chute_canopy_set_coefficients(chute_canopy *c, size_t n, const double *alpha_deg, const double *c_t,
                                  const double *c_n)
{
    CANOPY_CHECK(c);
    CH_TRY(chute_i_check_coefficient_table(&c->err, "canopy", n, alpha_deg, c_t, c_n));
    const double *cols[2] = {c_t, c_n};
    if (chute_i_table_set(&c->coef, n, 2, alpha_deg, cols) != CHUTE_OK)
        return chute_i_fail(&c->err, CHUTE_E_NOMEM, "out of memory for the canopy coefficient table");
    return CHUTE_OK;
}

int chute_canopy_get_coefficients(const chute_canopy *c, size_t capacity, double *alpha_deg, double *c_t,
                                  double *c_n, size_t *n)
{
    if (!c || !n) return CHUTE_E_INVALID_ARG;
    double *cols[2] = {c_t, c_n};
    return chute_i_table_get(&c->coef, capacity, alpha_deg, cols, n);
}

int chute_canopy_set_coefficient_scales(chute_canopy *c, double c_t_scale, double c_n_scale)
{
    CANOPY_CHECK(c);
    /* c_t_scale > 0: a canopy without tangential force would never slow the descent; below
     * 1e-6 (a denormal, say) there is no canopy left to speak of either. */
    CH_TRY(chute_i_check_range(&c->err, "canopy c_t_scale", c_t_scale, 1e-6, CH_COEF_MAX, ""));
    CH_TRY(chute_i_check_range(&c->err, "canopy c_n_scale", c_n_scale, 0.0, CH_COEF_MAX, ""));
    c->ct_scale = c_t_scale;
    c->cn_scale = c_n_scale;
    return CHUTE_OK;
}

int chute_canopy_get_coefficient_scales(const chute_canopy *c, double *ct, double *cn)
{
    if (!c) return CHUTE_E_INVALID_ARG;
    if (ct) *ct = c->ct_scale;
    if (cn) *cn = c->cn_scale;
    return CHUTE_OK;
}

void chute_i_canopy_coefficients(const chute_canopy *c, double alpha_deg, double *ct, double *cn)
{
    *ct = c->ct_scale * chute_i_table_eval_hold(&c->coef, 0, alpha_deg);
    *cn = c->cn_scale * chute_i_table_eval_hold(&c->coef, 1, alpha_deg);
}

int chute_canopy_coefficients_at(const chute_canopy *c, double alpha_deg, double *c_t, double *c_n)
{
    /* A query on a const handle: it reports by status only, so that concurrent readers never write. */
    if (!c || !isfinite(alpha_deg) || alpha_deg < 0.0 || alpha_deg > 180.0) return CHUTE_E_INVALID_ARG;
    double ct, cn;
    chute_i_canopy_coefficients(c, alpha_deg, &ct, &cn);
    if (c_t) *c_t = ct;
    if (c_n) *c_n = cn;
    return CHUTE_OK;
}
