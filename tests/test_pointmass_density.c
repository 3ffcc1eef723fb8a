/*
 * The 3-DOF model's anchored density (lib/model/atmosphere_density.h, chute_i_rho_near): the
 * degree-5 polynomial in geometric altitude about an anchor against the 1976 standard
 * atmosphere of chute_atmosphere_at, in every layer and across the anchor's whole reach.
 *
 * Bound: the first term the polynomial leaves out is (dz / H)^6 / 720 of the density, H the
 * density's scale height (>= 5.5 km in the standard's layers, at its top): 3e-12 at the
 * reach dz = 200 m (2e-13 in the troposphere, H ~ 9 km); the rest is rounding of a dozen
 * operations and exp/log against pow (a few ulp); measured 4.4e-12. Asserted: 1e-11 relative.
 */
#define _POSIX_C_SOURCE 200809L
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <math.h>
#include <string.h>

#include "test_util.h"
#include "atmosphere_density.h"

static double exact(const chute_atmosphere *a, double z)
{
    double rho;
    assert_ok(chute_atmosphere_at(a, z, &rho, NULL, NULL, NULL));
    return rho;
}

/* Anchors in each layer and at its edges, probed over +-420 m (past the reach: a new anchor
 * must take over) in steps of 0.7 m; the anchor is reset for each probe's sweep and kept
 * along it, as the integrator keeps it. */
static void test_anchored_density(void **state)
{
    (void)state;
    chute_atmosphere *a;
    assert_ok(chute_atmosphere_create(&a, NULL, 0));
    /* geometric altitudes, m: sea level, case P's range, each layer's base (eq. 18 of
     * 11, 20, 32, 47, 51, 71 km geopotential) and near the table's ends */
    static const double z0[] = {-4880.0, 0.0, 2.5, 1000.0, 1100.0, 11019.1, 11100.0, 20063.1, 32161.9,
                                47350.1, 51412.5, 71802.0, 80000.0, 85880.0};
    double worst = 0.0;
    size_t hits = 0, calls = 0;
    for (size_t i = 0; i < sizeof z0 / sizeof z0[0]; i++) {
        chute_i_rho_anchor an;
        memset(&an, 0, sizeof an);
        for (double d = -420.0; d <= 420.0; d += 0.7) {
            double z = z0[i] + d;
            if (z < -5000.0 || z > 86000.0) continue;
            int hit = z >= an.zlo && z < an.zhi;
            double rho;
            assert_ok(chute_i_rho_near(a, z, &an, &rho));
            double r = exact(a, z), e = fabs(rho - r) / r;
            if (e > worst) worst = e;
            hits += (size_t)hit;
            calls++;
            assert_true(e < 1e-11);
            /* the anchor holds where it was set */
            assert_true(z >= an.zlo && z < an.zhi + 1e-9);
        }
    }
    print_message("anchored density: %zu of %zu calls on an anchor, worst relative error %.2g\n", hits, calls, worst);
    assert_true(hits > 9 * calls / 10); /* the anchor is used: ~1 new one per 200 m */
    /* Outside the standard's range: refused, not extrapolated. */
    chute_i_rho_anchor an;
    memset(&an, 0, sizeof an);
    double rho;
    assert_int_equal(chute_i_rho_near(a, 86100.0, &an, &rho), CHUTE_E_INVALID_ARG);
    assert_int_equal(chute_i_rho_near(a, NAN, &an, &rho), CHUTE_E_INVALID_ARG);
    chute_atmosphere_destroy(a);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_anchored_density),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
