"""The package computes what the C API computes, to the bit.

The reference landings are read from tests/test_pinned.c (the C test pins them as hex
floating-point literals; one source of truth, so this test cannot drift from it)."""
import re

import numpy as np
import pytest

import chute
from chute import experimental as X


def _pinned_rows(root, table):
    text = (root / "tests" / "test_pinned.c").read_text()
    block = text[text.index(f"{table}[] = {{"):]
    block = block[:block.index("};")]
    num = r"(-?0x[0-9a-fA-F.]+p[-+]?\d+)"
    rows = re.findall(r"\{(\d+),\s*\{" + r",\s*".join([num] * 5) + r"\}\}", block)
    assert rows, f"no pinned rows found in {table}"
    return {int(r[0]): [float.fromhex(v) for v in r[1:]] for r in rows}


COLS = ["x_m", "y_m", "t_land_s", "impact_speed_m_s", "max_alpha_deg"]


def _check(res_row, expected):
    got = [res_row[c] for c in COLS]
    # bit equality: compare the IEEE representations, not within a tolerance
    assert np.array(got).view(np.uint64).tolist() == np.array(expected).view(np.uint64).tolist()


def test_default_case_p_samples_to_the_bit(root):
    rows = _pinned_rows(root, "default_rows")
    wind = X.case_p_wind("3d", 8.0)
    sim = X.case_p(1, wind)
    mc = chute.MonteCarlo(sim, wind)
    mc.seed, mc.step, mc.time_limit, mc.samples = 1, 0.01, 3600.0, 1000
    for sample, expected in rows.items():
        res = mc.run(samples=1, first=sample, progress=False)  # chute_mc_run_range
        assert res.status[0] == chute.SampleStatus.OK
        _check(res.data[0], expected)
    # and one sample alone as a ready-to-run Sim from the stable API
    s = mc.sample_sim(17)
    landing = s.run_to_landing(mc.step, mc.time_limit)
    assert landing.position[0] == rows[17][0] and landing.position[1] == rows[17][1]
    assert landing.time == rows[17][2]


def test_quick_example_built_from_stable_classes_to_the_bit(root):
    """examples/quick.yaml as test_pinned.c builds it, whole 60-sample run, zero-copy results."""
    rows = _pinned_rows(root, "quick_rows")
    wind = chute.Wind()
    wind.set_gust("3d", 8.0, 50.0, 200.0, 0.0)
    sim = X.case_p(1)
    sim.set_level_release((0, 0, 150.0), (0, 0, -19.2))
    mc = chute.MonteCarlo(sim, wind)
    mc.seed, mc.step, mc.time_limit, mc.samples, mc.threads = 7, 0.01, 3600.0, 60, 2
    res = mc.run(progress=False)
    assert res.ok.all() and len(res) == 60
    for sample, expected in rows.items():
        _check(res.data[sample], expected)
    # neither threads nor ranges change a bit
    mc.threads = 1
    again = mc.run(samples=12, first=15, progress=False)
    for name in res.columns:
        assert again[name].tobytes() == res[name][15:27].tobytes()


def test_case_p_parts_equal_the_complete_fixture():
    """Case P from its parts + the reference initial state lands where chute_case_p_create does."""
    a = X.case_p(1)
    b = chute.Sim(X.case_p_canopy(1), X.case_p_payload(), X.case_p_network())
    X.set_case_p_initial_state(b)
    la, lb = a.run_to_landing(0.01, 3600), b.run_to_landing(0.01, 3600)
    assert la.time == lb.time and np.array_equal(la.position, lb.position)
    assert np.array_equal(X.case_p_coefficients(1), X.case_p_canopy(1).coefficients)


def test_quick_yaml_equals_chute_mc_to_the_bit(root, tmp_path):
    """The whole `chute mc examples/quick.yaml` (40 samples) against the same system built
    from classes as test_pinned.c does, row by row (landings.csv is %.17g: exact)."""
    import csv
    import subprocess
    from conftest import chute_cli
    cli = chute_cli()
    if cli is None:
        pytest.skip("CHUTE_CLI (the chute program of the build) not set")
    subprocess.run([cli, "mc", str(root / "examples" / "quick.yaml"), "--out", str(tmp_path / "o"), "--quiet"],
                   check=True, capture_output=True)
    with open(tmp_path / "o" / "landings.csv") as f:
        rows = list(csv.DictReader(f))
    wind = chute.Wind()
    wind.set_gust("3d", 8.0, 50.0, 200.0, 0.0)
    sim = X.case_p(1)
    sim.set_level_release((0, 0, 150.0), (0, 0, -19.2))
    mc = chute.MonteCarlo(sim, wind)
    mc.seed, mc.samples = 7, 40
    res = mc.run(progress=False)
    assert len(rows) == 40
    for r in rows:
        i = int(r["index"])
        assert r["status"] == chute.SampleStatus(res.status[i]).libname
        for col in COLS:
            assert res[col][i] == float(r[col]), (i, col)
