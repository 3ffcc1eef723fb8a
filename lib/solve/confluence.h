/*
 * The massless confluence point (paper Eq. 21): find x with sum_i T_i(x) u_i(x) = 0, where
 * line i runs from x to its other end a_i, u_i = (a_i - x) / |a_i - x| and T_i >= 0 is its
 * tension (Eq. 17, tension only). Internal; exposed to the tests.
 */
#ifndef CHUTE_CONFLUENCE_H
#define CHUTE_CONFLUENCE_H
#include <stddef.h>
#include "model.h"

typedef struct chute_i_conf_line {
    const chute_i_line *line;
    double end[3];   /* inertial position of the line's other end */
    double vel[3];   /* velocity of that end (used by damping) */
} chute_i_conf_line;

/*
 * What the last solve learned, used to predict the next solution: the node's first-order
 * response to moving the line ends, dx = H^-1 sum_i K_i da_i (implicit differentiation of
 * the balance), with K_i = a_i u_i u_i^T + t_i I per taut line. Caller-owned arrays of
 * 5 (a, t, u) and 3 (end) doubles per line.
 */
typedef struct chute_i_conf_cache {
    int prepared;  /* damped and xtol below are set (they depend on the lines only) */
    int damped;
    double xtol;
    int valid;
    double H[9];   /* -dF/dx at the last solve */
    double LD[7];  /* its LDL^T factors d0 l10 l20 d1 l21 d2 (solve3_spd), LD[6] = 1 when they hold */
    double *lin;   /* 5 per line: a_i = f'_i - T_i/L_i, t_i = T_i/L_i, u_i (0 for slack lines) */
    double *ends;  /* 3 per line: the ends at the last solve */
} chute_i_conf_cache;

typedef struct chute_i_conf_stats {
    int iterations;   /* Newton iterations begun by the last solve (both passes with damping) */
    double residual;  /* |sum of forces| at the solution, N */
    int inexact;      /* 1: a pass accepted a point above the tolerance (line search exhausted) */
} chute_i_conf_stats;

/*
 * Damping ramp: the damping term grows linearly over the first CH_DAMPING_RAMP * L0 of
 * extension, so that the tension of a line snapping taut while stretching is continuous
 * (a jump from 0 to c dL/dt would leave the massless balance without a solution).
 */
#define CH_DAMPING_RAMP 1e-3

/*
 * Tension of a line of current length L with stretch rate Ldot: f(L - L0) + r c Ldot for
 * L > L0 (r the damping ramp), clipped at 0; 0 when slack. slope (may be NULL) gets df/de
 * of the elastic part.
 */
static inline double chute_i_line_tension(const chute_i_line *l, double L, double Ldot, double *slope)
{
    double e = L - l->L0;
    if (!(e > 0.0)) {
        if (slope) *slope = 0.0;
        return 0.0;
    }
    double k, er = CH_DAMPING_RAMP * l->L0;
    double T = chute_i_line_elastic(l, e, &k) + (e < er ? e / er : 1.0) * l->c * Ldot;
    if (slope) *slope = k;
    if (T < 0.0) {
        if (slope) *slope = 0.0;
        return 0.0;
    }
    return T;
}

/*
 * Solves the balance for the node position x (in: warm start, out: solution). With damping
 * on any line, the node velocity is that of the quasi-static elastic balance (implicit
 * differentiation, docs/model.md) and the balance is re-solved with the damping forces.
 * node_vel (may be NULL) receives that velocity (0 when no line is damped: it is then not
 * needed). Returns CHUTE_OK, CHUTE_E_SOLVER, or CHUTE_E_DIVERGED when x or a line end is
 * not finite. The damping term ramps in over the first 1e-3 L0 of extension (see
 * confluence.c). stats->residual is |F| at the last point evaluated, before a final
 * correction smaller than the position tolerance (it is then an upper bound). When the line
 * search finds no decrease, a point within 1e3 times the tolerance (round-off level) is
 * accepted: the status is CHUTE_OK and stats->inexact says so.
 */
int chute_i_confluence_solve(const chute_i_conf_line *lines, size_t n, double force_tol, int max_iter, double x[3],
                        double node_vel[3], chute_i_conf_stats *stats);
/*
 * Moves x by the first-order response to the ends' motion since the cached solve and
 * returns 1, or returns 0 (x untouched) when the cache is not valid.
 */
int chute_i_confluence_predict(const chute_i_conf_cache *cache, const chute_i_conf_line *lines, size_t n, double x[3]);
/* The same solve, recording into cache (may be NULL) what the next prediction needs. */
int chute_i_confluence_solve_cached(const chute_i_conf_line *lines, size_t n, double force_tol, int max_iter, double x[3],
                               double node_vel[3], chute_i_conf_stats *stats, chute_i_conf_cache *cache);

/* Net force of the lines on a node at x moving at node_vel (NULL = no damping term). */
void chute_i_confluence_force(const chute_i_conf_line *lines, size_t n, const double x[3], const double *node_vel,
                         double F[3]);
#endif
