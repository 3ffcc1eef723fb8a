/* The payload handle: mass properties, drag or C_T/C_N table, attach points. */
#include <stdlib.h>
#include <string.h>
#include "model.h"
#include "vec3.h"

int chute_i_check_coefficient_table(chute_i_error *err, const char *who, size_t n, const double *alpha_deg,
                               const double *c_t, const double *c_n);

int chute_payload_create(chute_payload **out, char *errbuf, size_t errbuf_size)
{
    if (!out)
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG, "chute_payload_create: out must not be NULL");
    *out = NULL;
    chute_payload *p = calloc(1, sizeof *p);
    if (!p) return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory creating a payload");
    p->mass = 1000.0;
    /* homogeneous 2 x 1 x 1 m box: m (b^2 + c^2) / 12 ... */
    p->J[0] = 1000.0 * (1.0 + 1.0) / 12.0;
    p->J[4] = 1000.0 * (4.0 + 1.0) / 12.0;
    p->J[8] = 1000.0 * (4.0 + 1.0) / 12.0;
    m3_inverse(p->Jinv, p->J);
    p->c_d = 1.05;
    p->area = 2.0;
    *out = p;
    return CHUTE_OK;
}

int chute_payload_clone(const chute_payload *src, chute_payload **out, char *errbuf, size_t errbuf_size)
{
    if (out) *out = NULL;
    if (!src || !out)
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG, "chute_payload_clone: %s must not be NULL",
                                   !src ? "src" : "out");
    *out = NULL;
    chute_payload *p = malloc(sizeof *p);
    if (!p) return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory copying a payload");
    *p = *src;
    p->attach = NULL;
    p->cap_attach = 0;
    if (src->nattach) {
        p->attach = malloc(3 * src->nattach * sizeof *p->attach);
        if (!p->attach) {
            free(p);
            return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory copying a payload");
        }
        memcpy(p->attach, src->attach, 3 * src->nattach * sizeof *p->attach);
        p->cap_attach = src->nattach;
    }
    if (chute_i_table_copy(&p->coef, &src->coef) != CHUTE_OK) {
        free(p->attach);
        free(p);
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory copying a payload");
    }
    *out = p;
    return CHUTE_OK;
}

void chute_payload_destroy(chute_payload *p)
{
    if (!p) return;
    chute_i_table_free(&p->coef);
    free(p->attach);
    free(p);
}

const char *chute_payload_last_error(const chute_payload *p) { return p ? p->err.msg : "payload is NULL"; }

#define PAYLOAD_CHECK(p) do { if (!(p)) return CHUTE_E_INVALID_ARG; chute_i_clear(&(p)->err); } while (0)

int chute_payload_set_mass(chute_payload *p, double mass_kg)
{
    PAYLOAD_CHECK(p);
    CH_TRY(chute_i_check_range(&p->err, "payload mass_kg", mass_kg, CH_MASS_MIN_KG, CH_MASS_MAX_KG, "kg"));
    p->mass = mass_kg;
    return CHUTE_OK;
}
int chute_payload_get_mass(const chute_payload *p, double *mass_kg)
{
    if (!p || !mass_kg) return CHUTE_E_INVALID_ARG;
    *mass_kg = p->mass;
    return CHUTE_OK;
}

int chute_payload_set_inertia(chute_payload *p, const double J[9])
{
    PAYLOAD_CHECK(p);
    CH_TRY(chute_i_check_body_inertia(&p->err, "payload inertia_kg_m2", J));
    memcpy(p->J, J, sizeof p->J);
    m3_inverse(p->Jinv, p->J);
    return CHUTE_OK;
}
int chute_payload_get_inertia(const chute_payload *p, double J[9])
{
    if (!p || !J) return CHUTE_E_INVALID_ARG;
    memcpy(J, p->J, sizeof p->J);
    return CHUTE_OK;
}

int chute_payload_set_drag(chute_payload *p, double c_d, double area_m2)
{
    PAYLOAD_CHECK(p);
    CH_TRY(chute_i_check_range(&p->err, "payload c_d", c_d, 0.0, CH_COEF_MAX, ""));
    /* 0 is no drag at all (case S, in vacuum); a denormal area would be a typo, not a body. */
    CH_TRY(chute_i_check_range_or_zero(&p->err, "payload area_m2", area_m2, CH_AREA_MIN_M2, CH_AREA_MAX_M2, "m^2"));
    p->c_d = c_d;
    p->area = area_m2;
    chute_i_table_free(&p->coef);
    return CHUTE_OK;
}
int chute_payload_get_drag(const chute_payload *p, double *c_d, double *area_m2)
{
    if (!p) return CHUTE_E_INVALID_ARG;
    if (c_d) *c_d = p->c_d;
    if (area_m2) *area_m2 = p->area;
    return CHUTE_OK;
}

int chute_payload_set_coefficients(chute_payload *p, double area_m2, size_t n, const double *alpha_deg,
                                   const double *c_t, const double *c_n)
{
    PAYLOAD_CHECK(p);
    CH_TRY(chute_i_check_range_or_zero(&p->err, "payload area_m2", area_m2, CH_AREA_MIN_M2, CH_AREA_MAX_M2, "m^2"));
    CH_TRY(chute_i_check_coefficient_table(&p->err, "payload", n, alpha_deg, c_t, c_n));
    const double *cols[2] = {c_t, c_n};
    if (chute_i_table_set(&p->coef, n, 2, alpha_deg, cols) != CHUTE_OK)
        return chute_i_fail(&p->err, CHUTE_E_NOMEM, "out of memory for the payload coefficient table");
    p->area = area_m2;
    return CHUTE_OK;
}

int chute_payload_get_coefficients(const chute_payload *p, size_t capacity, double *alpha_deg, double *c_t,
                                   double *c_n, size_t *n, double *area_m2)
{
    if (!p || !n) return CHUTE_E_INVALID_ARG;
    if (area_m2) *area_m2 = p->area;
    double *cols[2] = {c_t, c_n};
    return chute_i_table_get(&p->coef, capacity, alpha_deg, cols, n);
}

int chute_payload_add_attach_point(chute_payload *p, const double pt[3], size_t *index)
{
    PAYLOAD_CHECK(p);
    CH_TRY(chute_i_check_vec3(&p->err, "payload attach_point_m", pt));
    CH_TRY(chute_i_check_vec3_magnitude(&p->err, "payload attach_point_m", pt, CH_LENGTH_MAX_M, "m"));
    for (size_t i = 0; i < p->nattach; i++) {
        double d[3];
        v3_sub(d, p->attach + 3 * i, pt);
        if (v3_norm(d) < 1e-9)
            return chute_i_fail(&p->err, CHUTE_E_INVALID_ARG,
                           "payload attach_point_m (%g, %g, %g) coincides with attach point %zu", pt[0], pt[1],
                           pt[2], i);
    }
    if (p->nattach == p->cap_attach) {
        size_t ncap = p->cap_attach ? 2 * p->cap_attach : 4;
        double *na = realloc(p->attach, 3 * ncap * sizeof *na);
        if (!na) return chute_i_fail(&p->err, CHUTE_E_NOMEM, "out of memory adding a payload attach point");
        p->attach = na;
        p->cap_attach = ncap;
    }
    v3_copy(p->attach + 3 * p->nattach, pt);
    if (index) *index = p->nattach;
    p->nattach++;
    return CHUTE_OK;
}

int chute_payload_get_attach_count(const chute_payload *p, size_t *count)
{
    if (!p || !count) return CHUTE_E_INVALID_ARG;
    *count = p->nattach;
    return CHUTE_OK;
}

int chute_payload_get_attach_point(const chute_payload *p, size_t index, double pt[3])
{
    if (!p || !pt || index >= p->nattach) return CHUTE_E_INVALID_ARG;
    v3_copy(pt, p->attach + 3 * index);
    return CHUTE_OK;
}

int chute_payload_clear_attach_points(chute_payload *p)
{
    PAYLOAD_CHECK(p);
    p->nattach = 0;
    return CHUTE_OK;
}
