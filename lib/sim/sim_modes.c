/*
 * Linearised modes of the 6-DOF equations of motion about the simulation's current state
 * (chute_sim_linear_modes): the Jacobian J = d(dy/dt)/dy by central differences of the
 * equations of motion on a copy of the simulation (so that the caller's state, solver cache
 * and diagnostics stay as they were), then the eigenvalues of J: balancing, Householder
 * reduction to upper Hessenberg form and the Francis double-shift QR iteration (eigenvalues
 * only), in plain C (the library needs only libc and libm).
 *
 * With a canopy (a free system), the payload's position is taken out: the other bodies' positions are taken relative to it
 * (their rows less its rows) and its three rows and columns dropped, so that the modes are
 * those of the system at a frozen altitude (the slow drift through a density gradient or a
 * wind shear is the descent's course, not a mode of it). The directions that carry no
 * dynamics give zero eigenvalues and are left in: the quaternions' norms (|q|^2 is a first
 * integral of dq/dt = q (x) (0, omega) / 2, so its gradient is a left null vector of J) and
 * a body's spin about an axis that neither the lines nor the air resist (a neutral pair).
 *
 * Calls: sim.c (the copy), sim_rhs.c (the equations). Called by the public API only: no
 * stepping file calls it.
 */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include "sim_internal.h"

#define SIM_CHECK(s) do { if (!(s)) return CHUTE_E_INVALID_ARG; chute_i_clear(&(s)->err); } while (0)

/* Relative perturbation of the central differences: the truncation error (h^2 times the
 * third derivative) and the round-off (eps / h times the rate) balance near eps^(1/3); the
 * confluence point's Newton solve (force tolerance 1e-9 N against line stiffnesses of 1e3 to
 * 1e5 N/m) adds below 1e-13 m to a perturbation of at least 1e-6 m. */
#define MODES_REL_STEP 1e-6
/* QR sweeps allowed per eigenvalue before the iteration is declared stuck. */
#define MODES_MAX_SWEEPS 60

/* J (n x n, row-major, J[i * n + j] = d dy_i / d y_j) at (t, y) of simulation s (a copy). */
static int jacobian(chute_sim *s, size_t n, double *J)
{
    double y[CH_MAX_STATE], yp[CH_MAX_STATE], fp[CH_MAX_STATE], fm[CH_MAX_STATE];
    memcpy(y, s->y, n * sizeof *y);
    const double t = s->t;
    for (size_t j = 0; j < n; j++) {
        double h = MODES_REL_STEP * (fabs(y[j]) > 1.0 ? fabs(y[j]) : 1.0);
        memcpy(yp, y, n * sizeof *y);
        yp[j] = y[j] + h;
        double hp = yp[j] - y[j]; /* the perturbation as represented */
        CH_TRY(chute_i_sim_rhs(s, t, yp, fp));
        yp[j] = y[j] - h;
        double hm = y[j] - yp[j];
        CH_TRY(chute_i_sim_rhs(s, t, yp, fm));
        for (size_t i = 0; i < n; i++) {
            double d = (fp[i] - fm[i]) / (hp + hm);
            if (!isfinite(d))
                return chute_i_fail(&s->err, CHUTE_E_DIVERGED,
                                    "the equations of motion are not differentiable at the current state (d dy[%zu] "
                                    "/ d y[%zu] is not finite)", i, j);
            J[i * n + j] = d;
        }
    }
    return CHUTE_OK;
}

int chute_i_sim_fd_jacobian(chute_sim *s, double *J) { return jacobian(s, s->ny, J); }

/* Balancing by powers of 2 (a similarity, exact in floating point): rows and columns of
 * comparable norms, so that the QR iteration's round-off is relative to the balanced norm. */
static void balance(size_t n, double *a)
{
    int done = 0;
    for (int pass = 0; !done && pass < 100; pass++) {
        done = 1;
        for (size_t i = 0; i < n; i++) {
            double c = 0.0, r = 0.0;
            for (size_t j = 0; j < n; j++)
                if (j != i) {
                    c += fabs(a[j * n + i]);
                    r += fabs(a[i * n + j]);
                }
            if (c == 0.0 || r == 0.0) continue;
            double g = r / 2.0, f = 1.0, sum = c + r;
            while (c < g) {
                f *= 2.0;
                c *= 4.0;
            }
            g = r * 2.0;
            while (c > g) {
                f /= 2.0;
                c /= 4.0;
            }
            if ((c + r) / f < 0.95 * sum) {
                done = 0;
                for (size_t j = 0; j < n; j++) a[i * n + j] /= f;
                for (size_t j = 0; j < n; j++) a[j * n + i] *= f;
            }
        }
    }
}

/* Householder reduction to upper Hessenberg form (a similarity): column k's entries below
 * the subdiagonal are reflected onto it. */
static void hessenberg(size_t n, double *a)
{
    double v[CH_MAX_STATE];
    for (size_t k = 0; k + 2 < n; k++) {
        size_t m = n - k - 1; /* rows k+1 .. n-1 */
        double scale = 0.0;
        for (size_t i = 0; i < m; i++) scale += fabs(a[(k + 1 + i) * n + k]);
        if (scale == 0.0) continue;
        double norm2 = 0.0;
        for (size_t i = 0; i < m; i++) {
            v[i] = a[(k + 1 + i) * n + k] / scale;
            norm2 += v[i] * v[i];
        }
        double alpha = v[0] >= 0.0 ? -sqrt(norm2) : sqrt(norm2);
        v[0] -= alpha; /* v = x - alpha e1: (I - 2 v v^T / v^T v) x = alpha e1 */
        double vv = 0.0;
        for (size_t i = 0; i < m; i++) vv += v[i] * v[i];
        if (vv == 0.0) continue;
        /* from the left: rows k+1.., columns k.. */
        for (size_t j = k; j < n; j++) {
            double sdot = 0.0;
            for (size_t i = 0; i < m; i++) sdot += v[i] * a[(k + 1 + i) * n + j];
            sdot *= 2.0 / vv;
            for (size_t i = 0; i < m; i++) a[(k + 1 + i) * n + j] -= sdot * v[i];
        }
        /* from the right: all rows, columns k+1.. */
        for (size_t i = 0; i < n; i++) {
            double sdot = 0.0;
            for (size_t j = 0; j < m; j++) sdot += a[i * n + k + 1 + j] * v[j];
            sdot *= 2.0 / vv;
            for (size_t j = 0; j < m; j++) a[i * n + k + 1 + j] -= sdot * v[j];
        }
        a[(k + 1) * n + k] = alpha * scale;
        for (size_t i = 1; i < m; i++) a[(k + 1 + i) * n + k] = 0.0;
    }
}

#define A(i, j) a[(size_t)(i) * n + (size_t)(j)]

/*
 * Eigenvalues of the upper Hessenberg matrix a (destroyed) by the Francis double-shift QR
 * iteration (Golub and Van Loan, Matrix Computations, Sec. 7.5): deflation at negligible
 * subdiagonal entries, implicit double shifts from the trailing 2 x 2 block, an exceptional
 * shift after 10 and 20 sweeps without deflation. 0, or -1 if an eigenvalue took more than
 * MODES_MAX_SWEEPS sweeps.
 */
static int hqr(size_t n_, double *a, double *wr, double *wi)
{
    const long n = (long)n_;
    double anorm = 0.0;
    for (long i = 0; i < n; i++)
        for (long j = i > 0 ? i - 1 : 0; j < n; j++) anorm += fabs(A(i, j));
    long nn = n - 1;
    int its = 0;
    double t = 0.0; /* accumulated exceptional shifts */
    while (nn >= 0) {
        long l;
        for (l = nn; l >= 1; l--) { /* a negligible subdiagonal entry splits the matrix */
            double s = fabs(A(l - 1, l - 1)) + fabs(A(l, l));
            if (s == 0.0) s = anorm;
            if (fabs(A(l, l - 1)) <= DBL_EPSILON * s) {
                A(l, l - 1) = 0.0;
                break;
            }
        }
        double x = A(nn, nn);
        if (l == nn) { /* one eigenvalue */
            wr[nn] = x + t;
            wi[nn] = 0.0;
            nn--;
            its = 0;
            continue;
        }
        double y = A(nn - 1, nn - 1), w = A(nn, nn - 1) * A(nn - 1, nn);
        if (l == nn - 1) { /* a 2 x 2 block: two eigenvalues */
            double p = 0.5 * (y - x), q = p * p + w, z = sqrt(fabs(q));
            x += t;
            if (q >= 0.0) { /* real pair */
                z = p + (p >= 0.0 ? z : -z);
                wr[nn - 1] = wr[nn] = x + z;
                if (z != 0.0) wr[nn] = x - w / z;
                wi[nn - 1] = wi[nn] = 0.0;
            } else { /* complex pair */
                wr[nn - 1] = wr[nn] = x + p;
                wi[nn - 1] = z;
                wi[nn] = -z;
            }
            nn -= 2;
            its = 0;
            continue;
        }
        if (its >= MODES_MAX_SWEEPS) return -1;
        if (its == 10 || its == 20) { /* exceptional shift */
            t += x;
            for (long i = 0; i <= nn; i++) A(i, i) -= x;
            double s = fabs(A(nn, nn - 1)) + fabs(A(nn - 1, nn - 2));
            x = y = 0.75 * s;
            w = -0.4375 * s * s;
        }
        its++;
        /* The first column of (H - s1)(H - s2), from row m where two small subdiagonal
         * entries in a row let the sweep start. */
        long m;
        double p = 0.0, q = 0.0, r = 0.0, z;
        for (m = nn - 2; m >= l; m--) {
            z = A(m, m);
            double rr = x - z, ss = y - z;
            p = (rr * ss - w) / A(m + 1, m) + A(m, m + 1);
            q = A(m + 1, m + 1) - z - rr - ss;
            r = A(m + 2, m + 1);
            double sc = fabs(p) + fabs(q) + fabs(r);
            p /= sc;
            q /= sc;
            r /= sc;
            if (m == l) break;
            double u = fabs(A(m, m - 1)) * (fabs(q) + fabs(r));
            double v = fabs(p) * (fabs(A(m - 1, m - 1)) + fabs(z) + fabs(A(m + 1, m + 1)));
            if (u <= DBL_EPSILON * v) break;
        }
        for (long i = m + 2; i <= nn; i++) {
            A(i, i - 2) = 0.0;
            if (i != m + 2) A(i, i - 3) = 0.0;
        }
        /* Chase the bulge with 3 x 3 Householder reflections. */
        for (long k = m; k <= nn - 1; k++) {
            if (k != m) {
                p = A(k, k - 1);
                q = A(k + 1, k - 1);
                r = k != nn - 1 ? A(k + 2, k - 1) : 0.0;
                x = fabs(p) + fabs(q) + fabs(r);
                if (x != 0.0) {
                    p /= x;
                    q /= x;
                    r /= x;
                }
            }
            double s = sqrt(p * p + q * q + r * r);
            if (p < 0.0) s = -s;
            if (s == 0.0) continue;
            if (k == m) {
                if (l != m) A(k, k - 1) = -A(k, k - 1);
            } else {
                A(k, k - 1) = -s * x;
            }
            p += s;
            x = p / s;
            y = q / s;
            z = r / s;
            q /= p;
            r /= p;
            for (long j = k; j <= nn; j++) { /* rows k .. k+2 */
                p = A(k, j) + q * A(k + 1, j);
                if (k != nn - 1) {
                    p += r * A(k + 2, j);
                    A(k + 2, j) -= p * z;
                }
                A(k + 1, j) -= p * y;
                A(k, j) -= p * x;
            }
            long imax = nn < k + 3 ? nn : k + 3;
            for (long i = l; i <= imax; i++) { /* columns k .. k+2 */
                p = x * A(i, k) + y * A(i, k + 1);
                if (k != nn - 1) {
                    p += z * A(i, k + 2);
                    A(i, k + 2) -= p * r;
                }
                A(i, k + 1) -= p * q;
                A(i, k) -= p;
            }
        }
    }
    return 0;
}
#undef A

/* Eigenvalues of the n x n matrix a (destroyed), sorted by decreasing real part (a complex
 * pair: positive imaginary part first). 0, or -1 if the iteration did not converge. */
static int eigenvalues(size_t n, double *a, double *wr, double *wi)
{
    balance(n, a);
    hessenberg(n, a);
    if (hqr(n, a, wr, wi) != 0) return -1;
    for (size_t i = 1; i < n; i++) { /* insertion sort: n <= CH_MAX_STATE */
        double r = wr[i], m = wi[i];
        size_t j = i;
        while (j > 0 && (wr[j - 1] < r || (wr[j - 1] == r && wi[j - 1] < m))) {
            wr[j] = wr[j - 1];
            wi[j] = wi[j - 1];
            j--;
        }
        wr[j] = r;
        wi[j] = m;
    }
    return 0;
}

int chute_sim_linear_modes(chute_sim *s, size_t capacity, double *re, double *im, size_t *n, double *max_growth_per_s)
{
    SIM_CHECK(s);
    if ((re || im) && !(re && im))
        return chute_i_fail(&s->err, CHUTE_E_INVALID_ARG,
                            "chute_sim_linear_modes: re and im go together (both NULL, or both capacity entries)");
    const size_t ny = s->ny, drop = s->canopy ? 3 : 0, nm = ny - drop; /* anchored: positions are absolute */
    if (n) *n = nm;
    if (re && capacity < nm)
        return chute_i_fail(&s->err, CHUTE_E_BUFFER, "chute_sim_linear_modes: capacity %zu, there are %zu modes",
                            capacity, nm);
    for (size_t i = 0; i < ny; i++)
        if (!isfinite(s->y[i]))
            return chute_i_fail(&s->err, CHUTE_E_STATE, "chute_sim_linear_modes: the state is not finite (entry %zu)", i);
    chute_sim *c = NULL;
    char msg[256];
    if (chute_sim_clone(s, &c, msg, sizeof msg) != CHUTE_OK)
        return chute_i_fail(&s->err, CHUTE_E_NOMEM, "chute_sim_linear_modes: %s", msg);
    double *J = malloc(ny * ny * sizeof *J);
    if (!J) {
        chute_sim_destroy(c);
        return chute_i_fail(&s->err, CHUTE_E_NOMEM, "chute_sim_linear_modes: out of memory");
    }
    /* The copy evaluates the equations at the state as it is (no zone locked from a step). */
    c->zones_valid = 0;
    int rc = jacobian(c, ny, J);
    if (rc != CHUTE_OK) {
        chute_i_fail(&s->err, rc, "chute_sim_linear_modes: %s", chute_sim_last_error(c));
        free(J);
        chute_sim_destroy(c);
        return rc;
    }
    chute_sim_destroy(c);
    /* The positions relative to the payload's: the canopy's (and a massive confluence
     * point's) position rows less the payload's; then the payload's position is dropped
     * (rows and columns 0..2), the linearisation taken at a frozen altitude. */
    const size_t m = nm;
    double *K = malloc(m * m * sizeof *K);
    if (!K) {
        free(J);
        return chute_i_fail(&s->err, CHUTE_E_NOMEM, "chute_sim_linear_modes: out of memory");
    }
    for (size_t i = drop; i < ny; i++) {
        size_t base = SIZE_MAX; /* the payload's position row this row is taken relative to */
        if (drop && i >= s->oc && i < s->oc + 3) base = i - s->oc;
        if (drop && s->massive_node && i >= s->on && i < s->on + 3) base = i - s->on;
        for (size_t j = drop; j < ny; j++)
            K[(i - drop) * m + (j - drop)] = J[i * ny + j] - (base != SIZE_MAX ? J[base * ny + j] : 0.0);
    }
    free(J);
    J = K;
    double wr[CH_MAX_STATE], wi[CH_MAX_STATE];
    rc = eigenvalues(m, J, wr, wi);
    free(J);
    if (rc != 0)
        return chute_i_fail(&s->err, CHUTE_E_SOLVER,
                            "chute_sim_linear_modes: the QR iteration did not converge on the Jacobian (%zu states)", nm);
    if (re) {
        memcpy(re, wr, nm * sizeof *re);
        memcpy(im, wi, nm * sizeof *im);
    }
    if (max_growth_per_s) *max_growth_per_s = wr[0];
    return CHUTE_OK;
}
