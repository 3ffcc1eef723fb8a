"""chute.load_config over libchute_config: the same config, the same answer as `chute mc`.

Skipped, with the reason, when libchute_config cannot be loaded (it is an optional component
built with libyaml; CHUTE_CONFIG_LIBRARY names it)."""
import csv
import subprocess

import pytest

import chute
from chute import config as cfgmod
from conftest import chute_cli

needs_config = pytest.mark.skipif(not cfgmod.available(),
                                  reason="libchute_config not found (set CHUTE_CONFIG_LIBRARY; "
                                         "the YAML loader component is optional)")


def test_unavailable_is_a_clear_import_error(monkeypatch, tmp_path):
    monkeypatch.setattr(cfgmod, "_cfg", None)
    monkeypatch.setenv("CHUTE_CONFIG_LIBRARY", str(tmp_path / "libchute_config.so.1"))
    with pytest.raises(chute.ConfigUnavailable, match="libchute_config") as e:
        chute.load_config(None)
    assert isinstance(e.value, ImportError) and "CHUTE_CONFIG_LIBRARY" in str(e.value)


def test_yaml_flow_values():
    assert cfgmod.yaml_flow(4) == "4" and cfgmod.yaml_flow(0.1) == "0.1"
    assert cfgmod.yaml_flow([1, 2.5, 0]) == "[1, 2.5, 0]" and cfgmod.yaml_flow("3d") == "3d"
    assert cfgmod.yaml_flow({"mode": "3d", "psi_m_s": 8}) == "{mode: 3d, psi_m_s: 8}"
    assert cfgmod.yaml_flow(True) == "true"


@needs_config
def test_quick_yaml_equals_chute_mc_to_the_bit(root, tmp_path):
    cli = chute_cli()
    if cli is None:
        pytest.skip("CHUTE_CLI (the chute program of the build) not set")
    subprocess.run([cli, "mc", str(root / "examples" / "quick.yaml"), "--out", str(tmp_path / "out"), "--quiet"],
                   check=True, capture_output=True)
    with open(tmp_path / "out" / "landings.csv") as f:
        rows = list(csv.DictReader(f))
    cfg = chute.load_config(root / "examples" / "quick.yaml")
    res = cfg.mc.run(progress=False)
    assert len(res) == len(rows) == 40
    for r in rows:
        i = int(r["index"])
        for col in ("x_m", "y_m", "t_land_s", "impact_speed_m_s", "max_alpha_deg"):
            assert res[col][i] == float(r[col])  # %.17g round-trips: equality is bit equality


@needs_config
def test_overrides_and_errors(root):
    cfg = chute.load_config(root / "examples" / "quick.yaml", set={"samples": 5, "seed": 3})
    mc = cfg.mc
    assert mc.samples == 5 and mc.seed == 3
    cfg.set("samples", 6)
    with pytest.raises(ValueError, match="owner"):
        mc.samples  # lent before the set: rebuilt since
    assert cfg.mc.samples == 6
    with pytest.raises(chute.ChuteError) as e:
        cfg.set("wind.gust.psi_m_s", -1)  # docs/cli.md: gust.psi_m_s under wind
    assert "psi_m_s" in e.value.message
    cfg.close()
    with pytest.raises(ValueError, match="closed"):
        cfg.mc


@needs_config
def test_file_errors_name_the_place(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("samples: 10\nwind:\n  gust: {mode: 3d, psi_m_s: -1}\n")
    with pytest.raises(chute.ChuteError) as e:
        chute.load_config(bad)
    assert "bad.yaml:3" in e.value.message
