"""Results.to_xarray: the run's arrays as they are, named statuses, the drawn inputs."""
import sys

import numpy as np
import pytest

import chute
from chute import experimental as X

xr = pytest.importorskip("xarray", reason="python3-xarray not installed (tools/deps.sh installs it)")


@pytest.fixture(scope="module")
def run():
    """Case P released at 150 m (the short drop of the C tests, ~8 s of flight) under 3-D
    gusts, with two uncertain inputs: six samples."""
    wind = X.case_p_wind("3d", 8.0)
    sim = X.case_p(1, wind)
    sim.set_level_release((0, 0, 150), (0, 0, -19.2))
    w = chute.Wind()
    w.set_gust("3d", 8.0, 50.0, 200.0)
    mc = chute.MonteCarlo(sim, w)
    mc.samples, mc.seed, mc.step = 6, 3, 0.01
    mc.set_input("payload_mass_kg", "normal", 1000, 30)
    mc.set_input("wind_scale", "uniform", 0.5, 1.5)
    return mc, mc.run(progress=False)


def test_columns_bit_for_bit(run):
    mc, res = run
    ds = res.to_xarray()
    assert list(ds.sizes) == ["sample"] and ds.sizes["sample"] == 6
    assert ds["sample"].values.tolist() == list(range(6))
    for c in chute.McColumn:
        got, want = ds[c.libname].values, res[c.libname]
        assert got.dtype == np.float64
        assert got.tobytes() == np.ascontiguousarray(want).tobytes(), c.libname  # NaNs included
    assert ds["x_m"].attrs["units"] == "m" and ds["impact_speed_m_s"].attrs["units"] == "m/s"
    assert ds["max_alpha_deg"].attrs["units"] == "degree" and "units" not in ds["max_g_load"].attrs
    assert ds.attrs["cancelled"] == 0 and ds.attrs["first"] == 0
    assert ds.attrs["library_version"] == chute.library_version


def test_statuses_named(run):
    mc, res = run
    ds = res.to_xarray()
    codes = ds["status_code"].values
    assert codes.tolist() == res.status.tolist()
    assert ds["status"].values.tolist() == [chute.SampleStatus(int(c)).libname for c in codes]
    meanings = ds["status_code"].attrs["flag_meanings"].split()
    values = ds["status_code"].attrs["flag_values"].tolist()
    assert dict(zip(values, meanings)) == {int(s): s.libname for s in chute.SampleStatus}
    assert int((ds["status"] == "ok").sum()) == int(res.ok.sum())


def test_drawn_inputs(run):
    mc, res = run
    ds = res.to_xarray(mc)
    assert sorted(v for v in ds.data_vars if v.startswith("input.")) == ["input.payload_mass_kg",
                                                                          "input.wind_scale"]
    for i in range(6):
        drawn = mc.sample_inputs(i)
        assert ds["input.payload_mass_kg"].values[i] == drawn["payload_mass_kg"]
        assert ds["input.wind_scale"].values[i] == drawn["wind_scale"]
    m = ds["input.payload_mass_kg"]
    assert m.attrs == {"distribution": "normal", "a": 1000.0, "b": 30.0, "units": "kg"}
    assert ds["input.wind_scale"].attrs["distribution"] == "uniform"
    u = ds["input.wind_scale"].values
    assert np.all((u >= 0.5) & (u < 1.5))


def test_range_and_pandas_agree(run):
    mc, _ = run
    part = mc.run(samples=3, first=2, progress=False)
    ds = part.to_xarray(mc)
    assert ds["sample"].values.tolist() == [2, 3, 4]
    assert ds.attrs["first"] == 2
    pytest.importorskip("pandas")
    df = part.to_pandas(mc)
    for name in df.columns:
        if name == "status":
            assert ds["status"].values.tolist() == df["status"].astype(str).tolist()
        else:
            assert np.array_equal(ds[name].values, df[name].values, equal_nan=True), name
    assert ds["sample"].values.tolist() == df.index.tolist()


def test_cancelled_and_netcdf_attrs(run, tmp_path):
    mc, _ = run
    res = mc.run(progress=lambda done, total: True, progress_interval=0.0)  # cancelled at the first report
    ds = res.to_xarray()
    assert ds.attrs["cancelled"] == 1 and res.finished < len(res)
    notrun = ds["status"] == "not_run"
    assert int(notrun.sum()) == len(res) - res.finished
    assert bool(np.isnan(ds["x_m"].where(notrun, drop=True)).all())
    for v in ds.variables.values():  # every attribute a netCDF writer takes: no bool, no None
        for a in v.attrs.values():
            assert isinstance(a, (str, int, float, np.ndarray)) and not isinstance(a, bool)


def test_without_xarray_says_so(run, monkeypatch):
    mc, res = run
    monkeypatch.setitem(sys.modules, "xarray", None)  # import xarray then raises ImportError
    with pytest.raises(ImportError, match=r"Results.to_xarray needs xarray.*python3-xarray"):
        res.to_xarray()
