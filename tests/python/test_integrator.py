"""The 6-DOF integrator setting (chute_sim_set_integrator, 1.3) through the package: the
Rosenbrock-W integrator lands case P where converged RK4 does, its settings round-trip and
bad values raise with the parameter named, and RK4 stays the default."""
import numpy as np
import pytest

import chute
from chute import experimental as X


def test_default_is_rk4_and_settings_round_trip():
    sim = X.case_p(1)
    assert sim.integrator == chute.Integrator.RK4
    sim.integrator = "rosenbrock"
    assert sim.integrator == chute.Integrator.ROSENBROCK
    rtol, atol = sim.rosenbrock_tolerance
    assert rtol == 1e-5 and atol == (1e-5, 1e-4, 1e-3, 0.1)
    sim.rosenbrock_tolerance = (2e-4, (1e-3, 1e-2, 1e-4, 1e-2))
    assert sim.rosenbrock_tolerance == (2e-4, (1e-3, 1e-2, 1e-4, 1e-2))
    sim.rosenbrock_step_limits = (1e-6, 0.5)
    assert sim.rosenbrock_step_limits == (1e-6, 0.5)


def test_bad_values_name_the_parameter():
    sim = X.case_p(1)
    with pytest.raises(ValueError, match="Integrator"):
        sim.integrator = 7
    with pytest.raises(chute.ChuteError, match="rtol"):
        sim.rosenbrock_tolerance = (0.0, (1e-5, 1e-4, 1e-3, 0.1))
    with pytest.raises(chute.ChuteError, match="atol velocity"):
        sim.rosenbrock_tolerance = (1e-5, (1e-5, float("nan"), 1e-3, 0.1))
    with pytest.raises(chute.ChuteError, match="min_step"):
        sim.rosenbrock_step_limits = (1.0, 0.5)


def test_calm_case_p_lands_with_converged_rk4():
    # Calm air: the descent is vertical; RK4 at 0.002 s is converged to well below 1 mm in
    # the landing time (0.01 s and 0.001 s differ by 1e-5 s), so the Rosenbrock landing must
    # come down within 2e-4 s of it (1 mm of height at the ~5 m/s descent rate).
    ref = X.case_p(1)
    t_ref = ref.run_to_landing(dt=0.002).time
    sim = X.case_p(1)
    sim.integrator = chute.Integrator.ROSENBROCK
    land = sim.run_to_landing(dt=0.05)
    assert abs(land.time - t_ref) < 2e-4
    rejected, jacobians = sim.rosenbrock_stats
    steps = sim.counters["steps"]
    assert steps / 3 <= jacobians <= steps + rejected  # held for up to 3 accepted steps, rebuilt at a rejection
    assert steps < 0.5 * t_ref / 0.01  # far fewer steps than RK4's 0.01 s
