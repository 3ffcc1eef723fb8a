/* Piecewise-linear tables. */
#include <stdlib.h>
#include <string.h>
#include "table.h"
#include "chute/common.h"

int chute_i_table_set(chute_i_table *t, size_t n, size_t m, const double *x, const double *const *cols)
{
    double *nx = malloc(n * sizeof *nx);
    double *ny = malloc((n * m > 0 ? n * m : 1) * sizeof *ny);
    if (!nx || !ny) {
        free(nx);
        free(ny);
        return CHUTE_E_NOMEM;
    }
    memcpy(nx, x, n * sizeof *nx);
    for (size_t c = 0; c < m; c++)
        for (size_t i = 0; i < n; i++) ny[c * n + i] = cols[c] ? cols[c][i] : 0.0;
    chute_i_table_free(t);
    t->n = n;
    t->m = m;
    t->x = nx;
    t->y = ny;
    return CHUTE_OK;
}

int chute_i_table_copy(chute_i_table *dst, const chute_i_table *src)
{
    dst->n = dst->m = 0;
    dst->x = dst->y = NULL;
    if (src->n == 0) return CHUTE_OK;
    const double *cols[8];
    size_t m = src->m;
    if (m > 8) return CHUTE_E_INVALID_ARG;
    for (size_t c = 0; c < m; c++) cols[c] = src->y + c * src->n;
    return chute_i_table_set(dst, src->n, m, src->x, cols);
}

void chute_i_table_free(chute_i_table *t)
{
    free(t->x);
    free(t->y);
    t->x = t->y = NULL;
    t->n = t->m = 0;
}

size_t chute_i_table_find(const chute_i_table *t, double v)
{
    /* Binary search: tables are short, but profiles may not be. */
    size_t lo = 0, hi = t->n - 1;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (v < t->x[mid]) hi = mid;
        else lo = mid;
    }
    return lo;
}

double chute_i_table_eval_hold(const chute_i_table *t, size_t c, double v)
{
    const double *y = t->y + c * t->n;
    if (t->n == 1 || v <= t->x[0]) return y[0];
    if (v >= t->x[t->n - 1]) return y[t->n - 1];
    size_t i = chute_i_table_find(t, v);
    double s = (v - t->x[i]) / (t->x[i + 1] - t->x[i]);
    return y[i] + s * (y[i + 1] - y[i]);
}

void chute_i_table_eval_hold2(const chute_i_table *t, double v, double *c0, double *c1)
{
    const double *y0 = t->y, *y1 = t->y + t->n;
    if (t->n == 1 || v <= t->x[0]) {
        *c0 = y0[0];
        *c1 = y1[0];
        return;
    }
    if (v >= t->x[t->n - 1]) {
        *c0 = y0[t->n - 1];
        *c1 = y1[t->n - 1];
        return;
    }
    size_t i = chute_i_table_find(t, v);
    double s = (v - t->x[i]) / (t->x[i + 1] - t->x[i]);
    *c0 = y0[i] + s * (y0[i + 1] - y0[i]);
    *c1 = y1[i] + s * (y1[i + 1] - y1[i]);
}

void chute_i_table_eval_hold2_hint(const chute_i_table *t, double v, size_t *hint, double *c0, double *c1)
{
    size_t i = *hint;
    /* the interval holding an interior v is unique (x strictly increasing): the hint, when it
     * holds v, is the one the search would find, and the value is the same to the bit */
    if (t->n < 2 || i + 1 >= t->n || !(v > t->x[0] && v < t->x[t->n - 1] && t->x[i] <= v && v < t->x[i + 1])) {
        chute_i_table_eval_hold2(t, v, c0, c1);
        if (t->n >= 2 && v > t->x[0] && v < t->x[t->n - 1]) *hint = chute_i_table_find(t, v);
        return;
    }
    const double *y0 = t->y, *y1 = t->y + t->n;
    double s = (v - t->x[i]) / (t->x[i + 1] - t->x[i]);
    *c0 = y0[i] + s * (y0[i + 1] - y0[i]);
    *c1 = y1[i] + s * (y1[i + 1] - y1[i]);
}

double chute_i_table_eval_extrap(const chute_i_table *t, size_t c, double v, double *slope)
{
    const double *y = t->y + c * t->n;
    if (v <= t->x[0]) {
        if (slope) *slope = 0.0;
        return y[0];
    }
    size_t i = v >= t->x[t->n - 1] ? t->n - 2 : chute_i_table_find(t, v);
    double k = (y[i + 1] - y[i]) / (t->x[i + 1] - t->x[i]);
    if (slope) *slope = k;
    return y[i] + k * (v - t->x[i]);
}

int chute_i_table_get(const chute_i_table *t, size_t capacity, double *x, double *const *cols, size_t *n)
{
    if (!n) return CHUTE_E_INVALID_ARG;
    *n = t->n;
    int any = x != NULL;
    for (size_t c = 0; c < t->m; c++) any |= cols[c] != NULL;
    if (!any) return CHUTE_OK;
    if (capacity < t->n) return CHUTE_E_BUFFER;
    if (x && t->n) memcpy(x, t->x, t->n * sizeof *x);
    for (size_t c = 0; c < t->m; c++)
        if (cols[c] && t->n) memcpy(cols[c], t->y + c * t->n, t->n * sizeof *cols[c]);
    return CHUTE_OK;
}
