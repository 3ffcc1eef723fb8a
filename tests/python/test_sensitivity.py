"""chute.sensitivity and the per-group seeds: the estimators against their formulas computed
here with numpy, the seeds against runs with the other seed, and MonteCarlo.sobol against
`chute sensitivity` on the same config (sensitivity.json, written with %.17g, to the bit)."""
import json
import subprocess

import numpy as np
import pytest

import chute
from chute import experimental as X
from chute import sensitivity as sens


def _model(a, b):
    """f = 2 a + b^2 on uniform [-1, 1) inputs: Var = 4/3 + 4/45, S_a = (4/3)/Var."""
    return 2 * a + b * b


def test_sobol_estimators_are_the_formulas():
    rng = np.random.default_rng(11)
    n = 400
    A, B = rng.uniform(-1, 1, (n, 2)), rng.uniform(-1, 1, (n, 2))
    fa, fb = _model(A[:, 0], A[:, 1]), _model(B[:, 0], B[:, 1])
    fab = np.array([_model(B[:, 0], A[:, 1]), _model(A[:, 0], B[:, 1])])  # group a, group b from B
    s = sens.sobol(fa, fb, fab)
    m = np.concatenate([fa, fb]).mean()
    V = np.concatenate([fa, fb]).var()  # over the 2n values, divided by 2n (the library's V)
    for g in range(2):
        first = np.mean((fb - m) * (fab[g] - fa)) / V     # Saltelli 2010 (header, Eq. S1)
        total = np.mean((fa - fab[g]) ** 2) / (2 * V)     # Jansen 1999 (Eq. S2)
        assert s.S[g] == pytest.approx(first, rel=1e-9) and s.ST[g] == pytest.approx(total, rel=1e-9)
        one = sens.sobol(fa, fb, fab[g])  # one group: floats, the same numbers
        assert isinstance(one.S, float) and (one.S, one.ST, one.S_se, one.ST_se) == (s.S[g], s.ST[g], s.S_se[g],
                                                                                       s.ST_se[g])
    # and near the exact indices, within 4 of their standard errors (additive: S = ST)
    var = 4 / 3 + 4 / 45
    for g, exact in enumerate((4 / 3 / var, 4 / 45 / var)):
        assert abs(s.S[g] - exact) < 4 * s.S_se[g] and abs(s.ST[g] - exact) < 4 * s.ST_se[g]
    with pytest.raises(chute.InvalidArgError, match="chute_sensitivity_sobol"):
        sens.sobol(np.ones(5), np.ones(5), np.ones(5))  # V = 0
    with pytest.raises(ValueError, match="differ"):
        sens.sobol(fa, fb[:-1], fab)


def test_src_is_the_standardised_least_squares_fit():
    rng = np.random.default_rng(5)
    x = rng.normal(size=(300, 3)) * [1.0, 3.0, 0.5]
    y = 2 * x[:, 0] - x[:, 1] + rng.normal(scale=0.7, size=300)
    r = sens.src(x, y)
    Z = np.column_stack([np.ones(300), x])
    b, *_ = np.linalg.lstsq(Z, y, rcond=None)
    expect = b[1:] * x.std(axis=0, ddof=1) / y.std(ddof=1)
    resid = y - Z @ b
    assert r.src == pytest.approx(expect, rel=1e-9)
    assert r.r2 == pytest.approx(1 - resid @ resid / ((y - y.mean()) @ (y - y.mean())), rel=1e-9)


def _mc(samples=8):
    wind = chute.Wind()
    wind.set_gust("3d", 4.0, 50.0, 200.0, 0.0)
    wind.mean_constant = (5.0, 1.0, 0.0)
    sim = X.case_p(1)
    sim.set_level_release((0, 0, 150.0), (0, 0, -19.2))
    mc = chute.MonteCarlo(sim, wind)
    mc.seed, mc.samples, mc.threads = 7, samples, 2
    mc.set_input("payload_mass_kg", "normal", 1000.0, 30.0)
    mc.set_input("wind_scale", "uniform", 0.8, 1.2)
    return mc


def test_input_seed_takes_that_input_from_the_other_seed():
    mc, other = _mc(), _mc()
    other.seed = 99
    assert mc.get_input_seed("payload_mass_kg") is None and mc.wind_seed is None
    mc.set_input_seed("payload_mass_kg", 99)
    assert mc.get_input_seed("payload_mass_kg") == 99 and mc.get_input_seed("wind_scale") is None
    base = _mc()
    for i in range(4):
        v, o, b = mc.sample_inputs(i), other.sample_inputs(i), base.sample_inputs(i)
        assert v["payload_mass_kg"] == o["payload_mass_kg"] != b["payload_mass_kg"]
        assert v["wind_scale"] == b["wind_scale"] != o["wind_scale"]
    mc.clear_input_seed("payload_mass_kg")
    assert mc.sample_inputs(2) == base.sample_inputs(2)
    # the wind group: sample i's gusts are those of seed 99, its inputs those of seed 7
    mc.wind_seed = 99
    assert mc.wind_seed == 99
    row, _ = mc.run_sample(1)
    assert row["x_m"] != base.run_sample(1)[0]["x_m"]
    mc.wind_seed = None
    assert mc.wind_seed is None and mc.run_sample(1)[0]["x_m"] == base.run_sample(1)[0]["x_m"]


def test_mc_sobol_runs_the_matrices_and_restores_the_seeds():
    mc = _mc(10)
    mc.set_input("tilt_x_deg", "normal", 0.0, 0.0)  # given, no spread: 0 exactly, no run
    mc.set_input_seed("wind_scale", 1234)  # a seed of the caller's: kept afterwards
    st = mc.sobol(outputs={"x": "x_m", "miss": "miss", "const": lambda r: np.zeros(len(r))}, target=(10.0, 0.0))
    assert st.groups == ("gusts", "payload_mass_kg", "tilt_x_deg", "wind_scale")
    assert st.zero_spread == (False, False, True, False) and st.descents == 5 * 10 and st.rows_used == 10
    assert st.seed_a == 7 and st.seed_b == (7 + 0x9E3779B97F4A7C15) % 2 ** 64
    assert st["x"].indices.S[2] == 0 and st["x"].indices.ST[2] == 0
    assert st["const"].indices is None and st["const"].variance == 0
    assert mc.seed == 7 and mc.wind_seed is None and mc.get_input_seed("wind_scale") == 1234
    # matrix A is the plain run: the output mean and variance are those of A and B's landings
    mc.clear_input_seed()
    a = mc.run(progress=False)
    mc.seed = st.seed_b
    b = mc.run(progress=False)
    both = np.concatenate([a["x_m"], b["x_m"]])
    assert st["x"].mean == pytest.approx(both.mean(), rel=1e-12)
    assert st["x"].variance == pytest.approx(both.var(ddof=1), rel=1e-12)
    miss = np.hypot(np.concatenate([a["x_m"], b["x_m"]]) - 10, np.concatenate([a["y_m"], b["y_m"]]))
    assert st["miss"].mean == pytest.approx(miss.mean(), rel=1e-12)
    nothing = _mc()
    nothing.set_input("payload_mass_kg", "none")
    with pytest.raises(ValueError, match="no group"):
        nothing.sobol(groups=["payload_mass_kg"])


SENS_YAML = """
wind:
  mean:
    - [0,   4.0, 1.0, 0]
    - [500, 6.0, 2.0, 0]
  gust: {mode: 3d, psi_m_s: 4, zone_thickness_m: 50, z_top_m: 200}
uncertain:
  wind_scale: {distribution: normal, mean: 1.0, sd: 0.2}
  payload_mass_kg: {distribution: uniform, low: 950, high: 1050}
  tilt_x_deg: {distribution: normal, mean: 0, sd: 0}
release:
  altitude_m: 150
target: {x_m: 30, y_m: 5}
samples: 24
seed: 5
"""


def _cli_json(cli, tmp_path, *args):
    cfg_file = tmp_path / "sens.yaml"
    cfg_file.write_text(SENS_YAML)
    out = tmp_path / ("out" + "".join(args))
    subprocess.run([cli, "sensitivity", str(cfg_file), "--out", str(out), "--quiet", *args], check=True,
                   capture_output=True)
    return cfg_file, json.loads((out / "sensitivity.json").read_text())


def test_sobol_equals_chute_sensitivity_to_the_bit(tmp_path, config_lib, cli):
    cfg_file, j = _cli_json(cli, tmp_path)
    assert j["target_m"] == [30, 5]
    mc = chute.load_config(cfg_file).mc
    st = mc.sobol(outputs={"x_m": "x_m", "y_m": "y_m", "miss_m": "miss"}, target=(30.0, 5.0))
    assert (st.samples, st.rows_used, st.descents, st.seed_a, st.seed_b) == (
        j["samples"], j["rows_used"], j["descents"], j["seed_a"], j["seed_b"])
    assert set(j["outputs"]) == set(st.outputs)
    for name, o in j["outputs"].items():
        assert (st[name].mean, st[name].variance) == (o["mean"], o["variance"])  # %.17g: bit equality
        assert [e["input"] for e in o["indices"]] == list(st.groups)
        assert [e["zero_spread"] for e in o["indices"]] == list(st.zero_spread)
        ind = st[name].indices
        for g, e in enumerate(o["indices"]):
            assert (ind.S[g], ind.S_se[g], ind.ST[g], ind.ST_se[g]) == (
                e["first"], e["first_se"], e["total"], e["total_se"]), (name, e["input"])


def test_ctrl_c_during_sobol_restores_the_seeds():
    """SIGINT while matrix A runs: chute.Interrupted, no study, and mc as it was."""
    import os
    import signal
    import threading
    mc = _mc(200000)  # each matrix ~1 h on two cores: only the cancel ends it in time
    mc.set_input_seed("payload_mass_kg", 77)
    started = threading.Event()

    def progress(done, total):
        if done > 0:
            started.set()

    def killer():
        if started.wait(20):
            os.kill(os.getpid(), signal.SIGINT)

    t = threading.Thread(target=killer, daemon=True)
    t.start()
    with pytest.raises(chute.Interrupted) as e:
        mc.sobol(progress=progress)
    t.join()
    assert 0 < e.value.result.finished < 200000
    assert mc.seed == 7 and mc.wind_seed is None
    assert mc.get_input_seed("payload_mass_kg") == 77 and mc.get_input_seed("wind_scale") is None
    mc.samples = 3
    assert mc.run(progress=False).ok.all()


def test_src_equals_chute_sensitivity_method_src_to_the_bit(tmp_path, config_lib, cli):
    cfg_file, j = _cli_json(cli, tmp_path, "--method", "src")
    st = chute.load_config(cfg_file).mc.src(outputs={"x_m": "x_m", "y_m": "y_m", "miss_m": "miss"},
                                            target=(30.0, 5.0))
    assert (st.samples, st.rows_used, st.seed) == (j["samples"], j["rows_used"], j["seed_a"])
    for name, o in j["outputs"].items():
        so = st[name]
        assert (so.mean, so.variance, so.r2) == (o["mean"], o["variance"], o["r2"])
        assert [e["input"] for e in o["indices"]] == list(st.groups)
        for g, e in enumerate(o["indices"]):
            if e["src"] is None:  # the gusts: not regressed on
                assert st.groups[g] == "gusts" and np.isnan(so.src[g])
            else:
                assert so.src[g] == e["src"], (name, e["input"])
    # and SRC is the standardised fit of the landings on the drawn inputs, computed here
    mc = chute.load_config(cfg_file).mc
    res = mc.run(progress=False)
    X = np.array([[mc.sample_inputs(i)[k] for k in ("payload_mass_kg", "wind_scale")] for i in range(len(res))])
    Z = np.column_stack([np.ones(len(res)), X])
    b, *_ = np.linalg.lstsq(Z, res["x_m"], rcond=None)
    expect = b[1:] * X.std(axis=0, ddof=1) / res["x_m"].std(ddof=1)
    assert [st["x_m"].src[1], st["x_m"].src[3]] == pytest.approx(expect, rel=1e-9)
