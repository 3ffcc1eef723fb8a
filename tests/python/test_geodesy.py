"""The geographic frame through the package (library 1.3): a simulation's origin, its track,
and the Monte Carlo columns land_lat_deg, land_lon_deg (in to_pandas too)."""
import ctypes as C
import math

import numpy as np
import pytest

import chute
from chute import experimental as X
from chute._lib import lib
from chute.errors import ChuteError

A = 6378137.0
F = 1 / 298.257223563


def _radii(lat_deg):
    e2 = F * (2 - F)
    s = math.sin(math.radians(lat_deg))
    w = math.sqrt(1 - e2 * s * s)
    return A * (1 - e2) / w**3, A / w


def test_radii_and_move():
    m, n = _radii(43.5)
    cm, cn = C.c_double(), C.c_double()
    assert lib.chute_wgs84_radii(43.5, C.byref(cm), C.byref(cn)) == 0
    assert cm.value == pytest.approx(m, rel=1e-15) and cn.value == pytest.approx(n, rel=1e-15)
    la, lo = C.c_double(), C.c_double()
    # 1 km due east along the parallel: dlon = 1000 / (N cos lat), the latitude unchanged
    assert lib.chute_geo_move(43.5, 1.0, 0.0, 1000.0, 0.0, C.byref(la), C.byref(lo)) == 0
    assert la.value == 43.5
    assert math.radians(lo.value - 1.0) * n * math.cos(math.radians(43.5)) == pytest.approx(1000.0, abs=1e-9)


def test_sim_origin_track_and_mc_columns():
    sim = X.case_p(1)
    sim.set_level_release((0, 0, 300.0), (0, 0, -19.2))
    assert sim.geo_origin is None
    sim.set_geo_origin(65.0, 10.0)
    assert sim.geo_origin == (65.0, 10.0, 0.0, 0.0, 0.0)
    with pytest.raises(ChuteError):
        sim.set_geo_origin(90.0, 0.0)
    wind = chute.Wind()
    wind.mean_constant = (6.0, 4.0, 0.0)
    mc = chute.MonteCarlo(sim, wind)
    mc.seed, mc.samples, mc.threads = 3, 4, 1
    res = mc.run(progress=False)
    df = res.to_pandas()
    assert {"land_lat_deg", "land_lon_deg"} <= set(df.columns)
    assert np.all(np.isfinite(df["land_lat_deg"])) and np.all(np.isfinite(df["land_lon_deg"]))
    # latitude: dlat = dy / M(lat) whatever the path; over these few hundred metres M is M(65)
    # to 1e-7 of the drift (its change over 1e-4 rad), i.e. well below a millimetre
    m, _ = _radii(65.0)
    for lat, y in zip(df["land_lat_deg"], df["y_m"]):
        assert math.radians(lat - 65.0) * m == pytest.approx(y, abs=1e-3)
    # the same run without an origin: no latitude/longitude, the same landings
    sim.clear_geo_origin()
    flat = chute.MonteCarlo(sim, wind)
    flat.seed, flat.samples, flat.threads = 3, 4, 1
    r2 = flat.run(progress=False)
    assert np.all(np.isnan(r2["land_lat_deg"]))
    assert np.array_equal(r2["x_m"], res["x_m"]) and np.array_equal(r2["y_m"], res["y_m"])
