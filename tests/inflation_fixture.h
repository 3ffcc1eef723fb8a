/*
 * The closed-form inflation system shared by test_inflation.c (6-DOF) and test_pointmass.c
 * (3-DOF): stiff lines (1e8 N/m), a 1 kg pure-drag canopy without added mass or
 * centre-of-pressure offset, a 1000 kg payload without drag, no gravity, constant air, line
 * stretch at release with a fill time TF (docs/validation.md, "Inflation").
 */
#ifndef INFLATION_FIXTURE_H
#define INFLATION_FIXTURE_H
#include "test_util.h"

static const double D0 = 8.43, CD = 0.83, RHO = 1.2, V0 = 50.0, TF = 2.0, MP = 1000.0, MC = 1.0;

static chute_sim *closed_form_system(void)
{
    chute_canopy *c;
    chute_payload *p;
    chute_network *n;
    chute_atmosphere *a;
    assert_ok(chute_canopy_create(&c, NULL, 0)); /* pure drag, C_D = 0.83 (T2's curve) */
    assert_ok(chute_canopy_set_mass(c, MC));
    assert_ok(chute_canopy_set_inertia(c, (const double[9]){1, 0, 0, 0, 1, 0, 0, 0, 1}));
    assert_ok(chute_canopy_set_diameter(c, D0));
    assert_ok(chute_canopy_set_cp_offset(c, 0.0));
    assert_ok(chute_canopy_set_riser_attach(c, (const double[3]){0, 0, -1.0}));
    assert_ok(chute_canopy_set_added_mass_factors(c, 0.0, 0.0));
    assert_ok(chute_case_p_payload_create(&p, NULL, 0));
    assert_ok(chute_payload_set_mass(p, MP));
    assert_ok(chute_payload_set_drag(p, 0.0, 0.0));
    assert_ok(chute_network_create(&n, NULL, 0));
    for (size_t i = 0; i < 4; i++) assert_ok(chute_network_add_bridle(n, i, 2.06155, 1e8, 0.0, NULL));
    assert_ok(chute_network_set_riser(n, 2.0, 1e8, 0.0));
    assert_ok(chute_atmosphere_create(&a, NULL, 0));
    assert_ok(chute_atmosphere_set_constant(a, RHO, 288.15, 101325.0));
    chute_sim *s;
    assert_ok(chute_sim_create(c, p, n, a, NULL, &s, NULL, 0));
    chute_canopy_destroy(c);
    chute_payload_destroy(p);
    chute_network_destroy(n);
    chute_atmosphere_destroy(a);
    assert_ok(chute_sim_set_gravity(s, 0.0));
    assert_ok(chute_sim_set_level_release(s, (const double[3]){0, 0, 1000}, (const double[3]){V0, 0, 0}));
    assert_ok(chute_sim_add_stage(s, CHUTE_STAGE_LINE_STRETCH, CHUTE_TRIGGER_TIME, 0.0));
    assert_ok(chute_sim_set_inflation(s, CHUTE_FILL_TIME, TF, 1.0));
    return s;
}

#endif
