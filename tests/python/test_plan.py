"""Planning from Python (chute.plan): the numbers equal the chute tool's to the bit for the
same config, because both call the same library functions on the same landings; and the
Wilson interval and a known count checked without the tool."""
import csv
import json
import math
import os
import subprocess

import numpy as np
import pytest

import chute
from chute.plan import Until, fraction_in_zone


def _run_cli(cli, tmp_path, *args):
    subprocess.run([os.path.abspath(cli), *args, "--quiet"], check=True, capture_output=True, cwd=tmp_path)


def test_fraction_in_zone_known_count_and_wilson():
    # a 10 x 10 grid of cell centres, the square (2, 6)^2 holds 16 of them
    g = np.arange(100)
    x, y = 0.5 + g % 10, 0.5 + g // 10
    q = fraction_in_zone(x, y, [[2, 2], [6, 2], [6, 6], [2, 6]])
    assert (q.inside, q.n, q.p) == (16, 100, 0.16)
    z, n, p = 1.959963984540054, 100.0, 0.16  # Wilson score interval, docs/model.md Eq. 40
    mid = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    assert q.lo == pytest.approx(mid - half, abs=1e-13)
    assert q.hi == pytest.approx(mid + half, abs=1e-13)
    assert fraction_in_zone(x, y, [[2, 2], [6, 2], [6, 6], [2, 6]], shift=(1.0, 0.0)).inside == 16
    with pytest.raises(ValueError):
        fraction_in_zone(x, y, [[0, 0], [1, 1]])


def test_fraction_in_zone_equals_summary_json(root, tmp_path, config_lib, cli):
    # a square zone about the mean landing (drift about 248, 77 m), so that some land in it
    path = str(root / "examples" / "airdrop-dz.yaml")
    sq = [[218.0, 47.0], [278.0, 47.0], [278.0, 107.0], [218.0, 107.0]]
    zones = [{"name": "sq", "points_m": sq}]
    _run_cli(cli, tmp_path, "mc", path, "--samples", "40", "--set", "zones=" + chute.config.yaml_flow(zones),
             "--out", "dz")
    zone = json.loads((tmp_path / "dz" / "summary.json").read_text())["zones"][0]
    cfg = chute.load_config(path, set={"samples": 40, "zones": zones})
    mc = cfg.mc
    mc.run(progress=False)
    q = mc.fraction_in_zone(zone["vertices_m"])
    assert (q.inside, q.n) == (zone["inside"], zone["n"])
    assert 0 < q.inside < q.n  # a count that says something
    assert (q.p, q.lo, q.hi) == (zone["p"], zone["lo"], zone["hi"])
    assert mc.fraction_in_zone(sq) == q  # the same polygon given here


def test_run_until_equals_chute_mc_until(root, tmp_path, config_lib, cli):
    path = str(root / "examples" / "quick.yaml")
    _run_cli(cli, tmp_path, "mc", path, "--until", "se(cep) < 0.3 m", "--samples", "5000", "--out", "u")
    want = json.loads((tmp_path / "u" / "summary.json").read_text())["until"]
    cfg = chute.load_config(path, set={"samples": 5000})
    mc = cfg.mc
    res = mc.run(until="se(cep) < 0.3 m", progress=False)
    got = res.until
    assert got["met"] == want["met"]
    assert got["samples"] == want["samples"] == len(res) == mc.samples
    assert got["blocks"] == want["blocks"]
    assert (got["value"], got["se"]) == (want["value"], want["se"])
    assert (got["previous_samples"], got["previous_se"]) == (want["previous_samples"], want["previous_se"])
    assert str(Until("se(cep)<=0.3")) == "se(cep) <= 0.3 m"
    with pytest.raises(chute.ChuteError, match="unknown statistic 'median'"):
        Until("se(median) < 1")


def test_carp_equals_chute_carp(root, tmp_path, config_lib, cli):
    path = str(root / "examples" / "airdrop-dz.yaml")
    _run_cli(cli, tmp_path, "carp", path, "--samples", "30", "--out", "c")
    cj = json.loads((tmp_path / "c" / "carp.json").read_text())
    rows = list(csv.DictReader((tmp_path / "c" / "carp.csv").open()))
    zone = cj["config"]["zones"][0]["points_m"]
    heading, speed = cj["heading_deg"], cj["ground_speed_m_s"]
    aim = (cj["aim_point"]["x_m"], cj["aim_point"]["y_m"])
    u = np.array([math.sin(heading * (3.14159265358979323846 / 180.0)),
                  math.cos(heading * (3.14159265358979323846 / 180.0))])

    def run_at(p):
        # the tool's run: the release moved to p, its velocity along the track at the ground speed
        c = chute.load_config(path, set={"samples": 30, "release.position_m": [p[0], p[1], 1000.0],
                                         "release.velocity_m_s": [speed * u[0], speed * u[1], 0.0]})
        return c.mc.run(progress=False)

    s = chute.carp(run_at, aim, heading, zone=zone, threshold=cj["threshold"], half_length_m=600.0,
                   step_m=cj["step_m"])
    assert len(s.iterations) == len(cj["runs"]) == 2
    # airdrop-dz's release is geographic: the tool takes each run's mean from the landings'
    # exact latitude/longitude mapped into the release's tangent plane (docs/model.md,
    # "Geographic frame"), Results here are the local frame; over this 200 m drift the two differ
    # by the geodesy correction, about a millimetre, so these agree to 1 cm (not to the bit).
    for k, (it, run) in enumerate(zip(s.iterations, cj["runs"])):
        if k == 0:
            assert list(it["release"]) == run["release_m"]
        else:
            assert np.allclose(it["release"], run["release_m"], rtol=0, atol=0.01)
        assert np.allclose(it["mean"], run["mean_m"], rtol=0, atol=0.01)
    assert np.allclose(s.carp, (cj["carp"]["x_m"], cj["carp"]["y_m"]), rtol=0, atol=0.01)
    assert len(rows) == len(s.p)
    for r, off, q in zip(rows, s.offsets_m, s.p):
        assert float(r["offset_m"]) == off
        assert (int(r["inside"]), int(r["n"])) == (q.inside, q.n)
        assert (float(r["p"]), float(r["lo"]), float(r["hi"])) == (q.p, q.lo, q.hi)
    w = cj["window"]
    assert s.window == (w["start_offset_m"], w["end_offset_m"])
    assert s.clipped == w["clipped_by_grid"]
