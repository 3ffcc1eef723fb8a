/* The bridle-riser network handle: line properties, fixed anchor, confluence options. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "model.h"
#include "vec3.h"

int chute_network_create(chute_network **out, char *errbuf, size_t errbuf_size)
{
    if (!out)
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG, "chute_network_create: out must not be NULL");
    *out = NULL;
    chute_network *n = calloc(1, sizeof *n);
    if (!n) return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory creating a network");
    n->riser.L0 = 2.0;
    n->riser.k = 1e6;
    *out = n;
    return CHUTE_OK;
}

static void free_lines(chute_network *n)
{
    for (size_t i = 0; i < n->nbridles; i++) chute_i_table_free(&n->bridles[i].law);
    chute_i_table_free(&n->riser.law);
    free(n->bridles);
}

int chute_network_clone(const chute_network *src, chute_network **out, char *errbuf, size_t errbuf_size)
{
    if (out) *out = NULL;
    if (!src || !out)
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_INVALID_ARG, "chute_network_clone: %s must not be NULL",
                                   !src ? "src" : "out");
    *out = NULL;
    chute_network *n = malloc(sizeof *n);
    if (!n) return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory copying a network");
    *n = *src;
    n->bridles = src->nbridles ? calloc(src->nbridles, sizeof *n->bridles) : NULL;
    n->cap = src->nbridles;
    int ok = !src->nbridles || n->bridles;
    size_t done = 0;
    for (; ok && done < src->nbridles; done++) {
        n->bridles[done] = src->bridles[done];
        if (chute_i_table_copy(&n->bridles[done].law, &src->bridles[done].law) != CHUTE_OK) ok = 0;
    }
    if (ok && chute_i_table_copy(&n->riser.law, &src->riser.law) != CHUTE_OK) ok = 0;
    if (!ok) {
        n->nbridles = done;
        n->riser.law.n = 0;
        n->riser.law.x = n->riser.law.y = NULL;
        free_lines(n);
        free(n);
        return chute_i_create_fail(errbuf, errbuf_size, CHUTE_E_NOMEM, "out of memory copying a network");
    }
    *out = n;
    return CHUTE_OK;
}

void chute_network_destroy(chute_network *n)
{
    if (!n) return;
    free_lines(n);
    free(n);
}

const char *chute_network_last_error(const chute_network *n) { return n ? n->err.msg : "network is NULL"; }

#define NET_CHECK(n) do { if (!(n)) return CHUTE_E_INVALID_ARG; chute_i_clear(&(n)->err); } while (0)

static int check_line(chute_i_error *err, const char *who, double L0, double k, double c)
{
    char name[64];
    snprintf(name, sizeof name, "%s length_m", who);
    CH_TRY(chute_i_check_range(err, name, L0, CH_LENGTH_MIN_M, CH_LENGTH_MAX_M, "m"));
    snprintf(name, sizeof name, "%s stiffness_N_m", who);
    CH_TRY(chute_i_check_range(err, name, k, CH_STIFFNESS_MIN_N_M, CH_STIFFNESS_MAX_N_M, "N/m"));
    snprintf(name, sizeof name, "%s damping_N_s_m", who);
    CH_TRY(chute_i_check_range(err, name, c, 0.0, CH_DAMPING_MAX_N_S_M, "N s/m"));
    return CHUTE_OK;
}

int chute_network_add_bridle(chute_network *n, size_t attach_index, double L0, double k, double c, size_t *index)
{
    NET_CHECK(n);
    char who[48];
    snprintf(who, sizeof who, "bridle %zu", n->nbridles);
    CH_TRY(check_line(&n->err, who, L0, k, c));
    for (size_t i = 0; i < n->nbridles; i++)
        if (n->bridles[i].attach == attach_index)
            return chute_i_fail(&n->err, CHUTE_E_INVALID_ARG,
                           "bridle %zu: payload attach point %zu is already used by bridle %zu", n->nbridles,
                           attach_index, i);
    if (n->nbridles == n->cap) {
        size_t ncap = n->cap ? 2 * n->cap : 4;
        chute_i_line *nb = realloc(n->bridles, ncap * sizeof *nb);
        if (!nb) return chute_i_fail(&n->err, CHUTE_E_NOMEM, "out of memory adding a bridle");
        n->bridles = nb;
        n->cap = ncap;
    }
    chute_i_line *l = &n->bridles[n->nbridles];
    memset(l, 0, sizeof *l);
    l->attach = attach_index;
    l->L0 = L0;
    l->k = k;
    l->c = c;
    if (index) *index = n->nbridles;
    n->nbridles++;
    return CHUTE_OK;
}

int chute_network_get_bridle_count(const chute_network *n, size_t *count)
{
    if (!n || !count) return CHUTE_E_INVALID_ARG;
    *count = n->nbridles;
    return CHUTE_OK;
}

int chute_network_get_bridle(const chute_network *n, size_t i, size_t *attach, double *L0, double *k, double *c)
{
    if (!n || i >= n->nbridles) return CHUTE_E_INVALID_ARG;
    if (attach) *attach = n->bridles[i].attach;
    if (L0) *L0 = n->bridles[i].L0;
    if (k) *k = n->bridles[i].k;
    if (c) *c = n->bridles[i].c;
    return CHUTE_OK;
}

int chute_network_set_riser(chute_network *n, double L0, double k, double c)
{
    NET_CHECK(n);
    CH_TRY(check_line(&n->err, "riser", L0, k, c));
    n->riser.L0 = L0;
    n->riser.k = k;
    n->riser.c = c;
    return CHUTE_OK;
}

int chute_network_get_riser(const chute_network *n, double *L0, double *k, double *c)
{
    if (!n) return CHUTE_E_INVALID_ARG;
    if (L0) *L0 = n->riser.L0;
    if (k) *k = n->riser.k;
    if (c) *c = n->riser.c;
    return CHUTE_OK;
}

int chute_network_set_line_law(chute_network *n, size_t line, size_t rows, const double *ext, const double *ten)
{
    NET_CHECK(n);
    if (line > n->nbridles)
        return chute_i_fail(&n->err, CHUTE_E_INVALID_ARG, "line index %zu out of range (0..%zu; %zu is the riser)", line,
                       n->nbridles, n->nbridles);
    CH_TRY(chute_i_check_table_x(&n->err, "line law extension_m", rows, ext, 2));
    CH_TRY(chute_i_check_array_range(&n->err, "line law extension_m", rows, ext, 0.0, CH_LENGTH_MAX_M, "m"));
    CH_TRY(chute_i_check_array_range(&n->err, "line law tension_N", rows, ten, 0.0, CH_TENSION_MAX_N, "N"));
    if (ext[0] != 0.0 || ten[0] != 0.0)
        return chute_i_fail(&n->err, CHUTE_E_INVALID_ARG,
                       "line law must start at extension_m = 0, tension_N = 0, got (%g, %g)", ext[0], ten[0]);
    for (size_t i = 1; i < rows; i++)
        if (ten[i] < ten[i - 1])
            return chute_i_fail(&n->err, CHUTE_E_INVALID_ARG,
                           "line law tension_N must not decrease, but tension_N[%zu] = %g follows %g", i, ten[i],
                           ten[i - 1]);
    if (!(ten[rows - 1] > ten[rows - 2]))
        return chute_i_fail(&n->err, CHUTE_E_INVALID_ARG,
                       "line law tension_N must rise on the last segment (it is extrapolated), but tension_N[%zu] = %g "
                       "equals tension_N[%zu] = %g", rows - 1, ten[rows - 1], rows - 2, ten[rows - 2]);
    /* Each segment is a local stiffness, in the stiffness range: a step of 1e12 N over 1e-300 m
     * would be an infinite stiffness to the solver. */
    for (size_t i = 1; i < rows; i++) {
        double slope = (ten[i] - ten[i - 1]) / (ext[i] - ext[i - 1]);
        if (!(slope <= CH_STIFFNESS_MAX_N_M))
            return chute_i_fail(&n->err, CHUTE_E_INVALID_ARG,
                                "line law segment %zu .. %zu has a stiffness of %g N/m, above the most a line may have, "
                                "%g N/m", i - 1, i, slope, CH_STIFFNESS_MAX_N_M);
    }
    chute_i_line *l = line == n->nbridles ? &n->riser : &n->bridles[line];
    const double *cols[1] = {ten};
    if (chute_i_table_set(&l->law, rows, 1, ext, cols) != CHUTE_OK)
        return chute_i_fail(&n->err, CHUTE_E_NOMEM, "out of memory for a line law");
    return CHUTE_OK;
}

int chute_network_get_line_law(const chute_network *n, size_t line, size_t capacity, double *ext, double *ten,
                               size_t *rows)
{
    if (!n || !rows || line > n->nbridles) return CHUTE_E_INVALID_ARG;
    const chute_i_line *l = line == n->nbridles ? &n->riser : &n->bridles[line];
    double *cols[1] = {ten};
    return chute_i_table_get(&l->law, capacity, ext, cols, rows);
}

int chute_network_set_fixed_anchor(chute_network *n, const double p[3])
{
    NET_CHECK(n);
    CH_TRY(chute_i_check_vec3(&n->err, "network fixed_anchor_m", p));
    CH_TRY(chute_i_check_magnitude(&n->err, "network fixed_anchor_m[0] (x)", p[0], CH_HORIZONTAL_MAX_M, "m"));
    CH_TRY(chute_i_check_magnitude(&n->err, "network fixed_anchor_m[1] (y)", p[1], CH_HORIZONTAL_MAX_M, "m"));
    CH_TRY(chute_i_check_range(&n->err, "network fixed_anchor_m[2] (altitude)", p[2], CH_ALTITUDE_MIN_M,
                               CH_ALTITUDE_MAX_M, "m"));
    v3_copy(n->anchor, p);
    n->has_anchor = 1;
    return CHUTE_OK;
}

int chute_network_get_fixed_anchor(const chute_network *n, double p[3])
{
    if (!n || !p) return CHUTE_E_INVALID_ARG;
    if (!n->has_anchor) return CHUTE_E_STATE;
    v3_copy(p, n->anchor);
    return CHUTE_OK;
}

int chute_network_set_confluence_mass(chute_network *n, double m)
{
    NET_CHECK(n);
    CH_TRY(chute_i_check_range_or_zero(&n->err, "network confluence_mass_kg", m, CH_MASS_MIN_KG, CH_MASS_MAX_KG, "kg"));
    n->confluence_mass = m;
    return CHUTE_OK;
}
int chute_network_get_confluence_mass(const chute_network *n, double *mass_kg)
{
    if (!n || !mass_kg) return CHUTE_E_INVALID_ARG;
    *mass_kg = n->confluence_mass;
    return CHUTE_OK;
}
