/* Piecewise-linear tables (internal): coefficient tables, line laws, profiles. */
#ifndef CHUTE_TABLE_H
#define CHUTE_TABLE_H
#include <stddef.h>

/* n rows of x (strictly increasing) and m columns of y stored column-major: y[c*n + i]. */
typedef struct chute_i_table {
    size_t n, m;
    double *x;
    double *y;
} chute_i_table;

int chute_i_table_set(chute_i_table *t, size_t n, size_t m, const double *x, const double *const *cols);
int chute_i_table_copy(chute_i_table *dst, const chute_i_table *src);
void chute_i_table_free(chute_i_table *t);
/*
 * The public getters' copy-out rule for a table: *n = rows; x and the m columns (any may be
 * NULL) receive the rows when capacity >= rows; CHUTE_E_BUFFER (nothing written) when an
 * array is given and capacity < rows. cols has t->m entries.
 */
int chute_i_table_get(const chute_i_table *t, size_t capacity, double *x, double *const *cols, size_t *n);
/* Index i of the interval [x_i, x_{i+1}] holding v (clamped to [0, n-2]); n >= 2. */
size_t chute_i_table_find(const chute_i_table *t, double v);
/* Column c at v: linear inside, held constant beyond the ends. n == 1 gives the single row. */
double chute_i_table_eval_hold(const chute_i_table *t, size_t c, double v);
/* Columns 0 and 1 at v with one search (coefficient tables: C_T and C_N at alpha). */
void chute_i_table_eval_hold2(const chute_i_table *t, double v, double *c0, double *c1);
/* The same, starting from *hint (the interval of the last call; updated): the same value. */
void chute_i_table_eval_hold2_hint(const chute_i_table *t, double v, size_t *hint, double *c0, double *c1);
/* Column c at v and its slope: linear inside, extrapolated with the end slope beyond the last row,
 * held below the first. Used by the line laws. */
double chute_i_table_eval_extrap(const chute_i_table *t, size_t c, double v, double *slope);
#endif
