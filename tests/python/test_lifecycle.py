"""Every handle's lifecycle: create, use, clone, close (idempotent), context manager, finaliser,
borrowed views keeping their owner alive, and no use after close."""
import gc

import numpy as np
import pytest

import chute
from conftest import case_p_parts


def _all_objects():
    canopy, payload, net = case_p_parts(chute)
    atm, wind, prof = chute.Atmosphere(), chute.Wind(), chute.Profile()
    wind.set_gust("3d", 8, 50, 1100)
    sim = chute.Sim(canopy, payload, net, atm, wind)
    sim.set_level_release((0, 0, 1000), (0, 0, -19.2))
    mc = chute.MonteCarlo(sim, wind)
    return [canopy, payload, net, atm, wind, prof, sim, mc]


def test_close_is_idempotent_and_use_after_close_raises():
    gc.collect()
    before = chute.live_handles()
    objs = _all_objects()
    for o in objs:
        assert not o.closed
        o.close()
        o.close()  # a second close destroys nothing (no double free)
        assert o.closed
    with pytest.raises(ValueError, match="closed"):
        objs[0].mass
    with pytest.raises(ValueError, match="closed"):
        objs[6].run_to_landing()
    assert chute.live_handles() == before


def test_context_managers_destroy_on_exit():
    gc.collect()
    before = chute.live_handles()
    with chute.Canopy() as c, chute.Payload() as p, chute.Wind() as w, chute.Profile() as pr:
        assert c.mass == 15.0 and p.mass == 1000.0
        assert w.mean_kind == chute.MeanWindKind.CONSTANT and pr.wind.shape == (0, 3)
        assert chute.live_handles()["canopy"] == before.get("canopy", 0) + 1
    assert c.closed and p.closed and w.closed and pr.closed
    assert chute.live_handles() == before


def test_finaliser_destroys_dropped_objects():
    gc.collect()
    before = chute.live_handles()
    objs = _all_objects()
    assert sum(chute.live_handles().values()) == sum(before.values()) + len(objs)
    del objs
    gc.collect()
    assert chute.live_handles() == before


def test_clones_are_independent():
    with chute.Canopy() as c:
        d = c.clone()
        d.mass = 20.0
        assert c.mass == 15.0 and d.mass == 20.0
        d.close()


def test_borrowed_views_keep_their_owner_alive_and_are_read_only(parts):
    canopy, payload, net = parts
    sim = chute.Sim(canopy, payload, net)
    view = sim.canopy
    assert repr(view).startswith("<chute.Canopy borrowed")
    del sim
    gc.collect()
    assert view.mass == 15.0  # the sim is alive through its view
    with pytest.raises(ValueError, match="read-only"):
        view.mass = 3.0
    # the sim copied its components: changing the original changes nothing in it
    canopy.mass = 30.0
    assert view.mass == 15.0


def test_replaced_wind_invalidates_its_view(parts):
    w = chute.Wind()
    w.set_gust("2d", 4, 50, 1100)
    sim = chute.Sim(*parts, wind=w)
    old = sim.wind
    assert old.gust[0] == chute.GustMode.GUST_2D
    sim.wind = None
    assert sim.wind is None
    with pytest.raises(ValueError, match="owner"):
        old.gust


def test_properties_round_trip(parts):
    canopy, payload, net = parts
    canopy.inertia = np.diag([50.0, 51.0, 80.0])
    assert np.array_equal(canopy.inertia, np.diag([50.0, 51.0, 80.0]))
    canopy.coefficients = [[0, 0.8, 0], [90, 0.1, 0.2], [180, -0.5, 0]]
    assert canopy.coefficients.shape == (3, 3) and canopy.coefficients[1, 2] == 0.2
    assert canopy.coefficients_at(45) == pytest.approx((0.45, 0.1))
    payload.drag = (1.1, 2.5)
    assert payload.drag == (1.1, 2.5)
    assert payload.attach_points.shape == (4, 3)
    assert len(net.bridles) == 4 and net.bridles[0][1] == 2.06155
    net.riser = (2.5, 2e6, 10.0)
    assert net.riser == (2.5, 2e6, 10.0)
    atm = chute.Atmosphere()
    atm.set_constant(1.2, 290.0, 100000.0)
    assert atm.model == chute.AtmosphereModel.CONSTANT and atm.constant == (1.2, 290.0, 100000.0)
    rho, p, t, a = atm.at([0.0, 100.0])
    assert np.all(rho == 1.2)
    atm.set_us1976()
    rho0 = atm.at(0.0)[0]
    assert rho0 == pytest.approx(1.225, abs=1e-3)  # sea-level density of the 1976 standard
    w = chute.Wind()
    w.set_mean_table([0, 1000], [1, 3], [0, 0])
    assert w.mean_kind == chute.MeanWindKind.TABLE
    assert w.at((0, 0, 500))[0] == pytest.approx(2.0)  # linear between the rows
    prof = chute.Profile()
    prof.set_unit("height", "m")
    prof.set_unit("height_reference", "msl")
    prof.set_unit("speed", "kt")
    prof.set_unit("direction", "from")
    prof.set_wind_polar([0, 1000], [270, 270], [10, 10])
    # a wind from 270 deg at 10 kt blows east at 5.144444 m/s (weather.h)
    assert prof.wind[0, 1] == pytest.approx(10 * 1852 / 3600) and abs(prof.wind[0, 2]) < 1e-12


def test_sim_settings_and_trajectory(parts):
    sim = chute.Sim(*parts)
    sim.gravity = 9.81
    assert sim.gravity == 9.81
    sim.solver = (1e-6, 40)
    assert sim.solver == (1e-6, 40)
    sim.set_level_release((0, 0, 200), (0, 0, -19.2))
    landing = sim.run_to_landing(0.01, 600, record_interval=0.5)
    tr = sim.trajectory
    assert tr.dtype.names[0] == "time_s" and len(tr) >= landing.time / 0.5
    assert tr["payload_z_m"][0] == 200.0 and abs(tr["payload_z_m"][-1]) < 1e-9
    assert tr["time_s"][-1] == landing.time
    assert sim.counters["steps"] > 0
    k, g, s = sim.energy
    assert k > 0


def test_stages_and_inflation(parts):
    sim = chute.Sim(*parts)
    sim.add_stage("line_stretch", "time_s", 1.0)
    sim.add_stage(chute.StageKind.DISREEF, "after_previous_s", 2.0)
    sim.set_reefing([0.3], [1.5])
    sim.inflation = ("time", 0.8, 2.0)
    assert sim.inflation == (chute.FillKind.TIME, 0.8, 2.0)
    st = sim.stages
    assert [s.kind.libname for s in st] == ["line_stretch", "disreef"]
    assert st[1].trigger == chute.TriggerKind.AFTER_PREVIOUS_S and st[1].value == 2.0
    with pytest.raises(chute.InvalidArgError) as e:
        sim.add_stage("line_stretch", "time_s", 3.0)  # a second line stretch
    assert e.value.message
    sim.clear_stages()
    assert sim.stages == []


def test_case_s_without_canopy():
    from chute import experimental as X
    with X.case_s(0.0) as sim:
        assert sim.canopy is None
        with pytest.raises(chute.StateError):
            sim.canopy_state
        e0 = sum(sim.energy)
        for _ in range(100):
            sim.step(1e-3)
        # no air, no damping: RK4 at 1 ms keeps the mechanical energy to ~1e-6 relative
        assert sum(sim.energy) == pytest.approx(e0, rel=1e-4)
