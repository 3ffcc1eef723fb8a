"""chute.Terrain (library 1.3): the Python view of landing on a height field."""
import math
import os

import numpy as np
import pytest

import chute


def _sim(parts, z0=300.0):
    wind = chute.Wind()
    wind.mean_constant = (5.0, 0.0, 0.0)
    sim = chute.Sim(*parts, wind=wind)
    sim.set_level_release((0, 0, z0), (0, 0, -19.2))
    return sim


def test_plane_grid_and_function_agree(parts):
    # z = 20 + 0.1 x: bilinear on a grid is the plane itself, so grid and function land alike
    # (the 6-DOF locator's 1e-9 m), on the plane, with slope atan 0.1.
    x = np.arange(-100.0, 1001.0, 10.0)
    y = np.array([-100.0, 100.0])
    z = 20.0 + 0.1 * x[None, :] + 0.0 * y[:, None]
    grid = chute.Terrain()
    grid.set_grid(z, x[0], y[0], 10.0, 200.0)
    assert grid.max_height == pytest.approx(120.0)
    h, g = grid.height(50.0, 0.0)
    assert h == pytest.approx(25.0) and g == pytest.approx((0.1, 0.0))
    fn = chute.Terrain()
    fn.set_function(lambda xx, yy: (20.0 + 0.1 * xx, (0.1, 0.0)))
    landings = []
    for t in (grid, fn):
        sim = _sim(parts)
        sim.set_terrain(t)
        land = sim.run_to_landing(0.01, 200.0)
        zl, grad, slope = sim.landing_ground
        assert land.position[2] == pytest.approx(20.0 + 0.1 * land.position[0], abs=1e-9)
        assert zl == pytest.approx(land.position[2], abs=1e-9)
        assert slope == pytest.approx(math.degrees(math.atan(0.1)), abs=1e-9)
        landings.append(land.position)
    assert landings[0] == pytest.approx(landings[1], abs=1e-6)
    # in use: frozen
    with pytest.raises(chute.StateError):
        grid.set_grid(z, 0, 0, 1, 1)
    # back to the constant ground
    sim = _sim(parts)
    sim.set_terrain(grid)
    sim.set_terrain(None)
    sim.run_to_landing(0.01, 200.0)
    assert sim.landing_ground == (0.0, (0.0, 0.0), 0.0)


def test_hgt_errors(tmp_path):
    t = chute.Terrain()
    with pytest.raises(chute.StateError, match="origin"):
        t.add_hgt(tmp_path / "N46E007.hgt")
    t.set_origin(46.5, 7.5)
    bad = tmp_path / "N46E007.hgt"
    bad.write_bytes(b"\0\0")
    with pytest.raises(chute.ParseError, match="has 2 bytes"):
        t.add_hgt(bad)
    n = 1201
    zz = np.full((n, n), 1500, dtype=">i2")
    zz[10, 20] = -32768
    bad.write_bytes(zz.tobytes())
    with pytest.raises(chute.ParseError, match="N46E007.hgt.*1 void samples.*row 10, column 20"):
        t.add_hgt(bad)
    t.set_void_rule("fill")
    t.add_hgt(bad)
    assert t.tile_count == 1
    assert t.height(0.0, 0.0)[0] == pytest.approx(1500.0)


def _radii(lat):
    f = 1.0 / 298.257223563
    e2 = f * (2 - f)
    s = math.sin(math.radians(lat))
    w = math.sqrt(1 - e2 * s * s)
    return 6378137.0 * (1 - e2) / w ** 3, 6378137.0 / w * math.cos(math.radians(lat))


def test_raster_plane_and_void():
    # A geographic raster (1" pixels) of a plane linear in latitude and longitude: bilinear
    # heights are the plane to rounding (1e-9 m) and its gradient on the origin's frame; a
    # void (NaN) is refused naming the raster, and filled (on a plane: the plane) on request.
    mn, me = _radii(46.5)
    step = 1.0 / 3600
    lat = 46.505 - step * np.arange(37)[:, None]
    lon = 7.495 + step * np.arange(109)[None, :]
    z = 1500 + 0.1 * np.radians(lon - 7.5) * me + 0.02 * np.radians(lat - 46.5) * mn
    t = chute.Terrain()
    t.set_origin(46.5, 7.5)
    t.add_raster(z, 46.505, 7.495, step, step, name="plane")
    assert t.tile_count == 1
    for x, y in ((0.0, 0.0), (123.4, -56.7), (-300.0, 100.0)):
        h, g = t.height(x, y)
        assert h == pytest.approx(1500 + 0.1 * x + 0.02 * y, abs=1e-9)
        assert g == pytest.approx((0.1, 0.02), abs=1e-9)
    zv = z.copy()
    zv[10, 40] = np.nan
    t2 = chute.Terrain()
    t2.set_origin(46.5, 7.5)
    with pytest.raises(chute.ParseError, match="voided.tif has 1 void samples"):
        t2.add_raster(zv, 46.505, 7.495, step, step, name="voided.tif")
    t2.set_void_rule("fill")
    t2.add_raster(zv, 46.505, 7.495, step, step, name="voided.tif")
    x, y = np.radians(lon[0, 40] - 7.5) * me, np.radians(lat[10, 0] - 46.5) * mn
    assert t2.height(x, y)[0] == pytest.approx(1500 + 0.1 * x + 0.02 * y, abs=1e-9)


def test_geotiff(tmp_path):
    # A GeoTIFF written by tools/make_geotiff.py (64-bit samples), read through libchute_gdal:
    # the plane of the file (sea-level radii: the origin is set at height 0 here) at three points.
    import subprocess
    import sys
    src = os.path.join(os.path.dirname(__file__), "..", "..", "tools", "make_geotiff.py")
    p = tmp_path / "dz.tif"
    subprocess.run([sys.executable, src, "--out", str(p), "--centre", "46.5", "7.5", "--base", "1500",
                    "--slope-east", "0.05", "--float64"], check=True, stdout=subprocess.DEVNULL)
    t = chute.Terrain()
    t.set_origin(46.5, 7.5)
    try:
        t.add_geotiff(p)
    except chute.GdalUnavailable as e:
        pytest.skip(f"no GDAL component: {e}")
    for x in (-500.0, 0.0, 777.0):
        assert t.height(x, 10.0)[0] == pytest.approx(1500 + 0.05 * x, abs=1e-9)
    with pytest.raises(chute.ChuteIOError, match="none.tif"):
        t.add_geotiff(tmp_path / "none.tif")
