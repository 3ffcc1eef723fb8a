"""Terrain (chute/terrain.h, library 1.3): the ground as a height field h(x, y).

A Sim lands on it (``sim.terrain = t``) where the payload mass centre meets h, in both models;
without one it lands on ``sim.ground_altitude`` as before. The simulation shares the terrain
(the C side counts references), so it can no longer change once set: its setters then raise
StateError. docs/model.md, "Terrain"; docs/api.md.
"""
from __future__ import annotations

import ctypes as C
import ctypes.util
import os

from typing import TYPE_CHECKING, Any, Callable, Optional, Tuple, Union

import numpy as np
if TYPE_CHECKING:  # annotations only (postponed): numpy < 1.21 has no numpy.typing
    from numpy.typing import ArrayLike

from ._handle import Handle
from ._lib import DP, MAJOR, decode, dptr, errbuf, lib
from ._lib import path as _chute_path

TERRAIN_FN = C.CFUNCTYPE(C.c_int, C.c_void_p, C.c_double, C.c_double, DP, DP)
_VOID = {"refuse": 0, "fill": 1}


class Terrain(Handle):
    """A ground surface z = h(x, y) under the drop zone: SRTM/NASADEM .hgt tiles, a regular
    grid, or a function (docs/model.md, "Terrain"); Sim.set_terrain lands on it."""

    _kind = "terrain"

    def __init__(self) -> None:
        """An empty terrain: then set_origin + add_hgt, or set_grid, or set_function."""
        out, err = C.c_void_p(), errbuf()
        rc = lib.chute_terrain_create(C.byref(out), err, len(err))
        if rc != 0:
            from .errors import error_for
            raise error_for(rc, decode(err.value))
        Handle.__init__(self, out.value)

    def set_origin(self, latitude_deg: float, longitude_deg: float, x0_m: float = 0.0, y0_m: float = 0.0,
                   height_m: float = 0.0) -> None:
        """Where the simulation point (x0, y0) is (WGS84), for .hgt tiles; height_m is added to the radii."""
        self._call("set_origin", float(latitude_deg), float(longitude_deg), float(x0_m), float(y0_m),
                   float(height_m))

    def set_void_rule(self, rule: Union[str, int]) -> None:
        """"refuse" (the default) or "fill", for the tiles added after it."""
        self._call("set_void_rule", _VOID[rule] if isinstance(rule, str) else int(rule))

    def add_hgt(self, path: Union[str, os.PathLike[str]]) -> None:
        """Adds one SRTM/NASADEM .hgt tile (named after its south-west corner: N46E007.hgt)."""
        self._call("add_hgt", str(path).encode())

    def add_raster(self, z: ArrayLike, lat_north_deg: float, lon_west_deg: float, dlat_deg: float, dlon_deg: float,
                   name: Optional[str] = None) -> None:
        """Adds a geographic raster: z[r, c] (m, NaN: a void) at latitude lat_north - r dlat,
        longitude lon_west + c dlon (north-up); voids under the void rule, as .hgt tiles'."""
        a = np.ascontiguousarray(z, dtype=float)
        if a.ndim != 2:
            raise ValueError(f"add_raster: z must be 2-D (rows, columns), got shape {a.shape}")
        self._call("add_raster", None if name is None else str(name).encode(), a.shape[0], a.shape[1],
                   float(lat_north_deg), float(lon_west_deg), float(dlat_deg), float(dlon_deg), dptr(a))

    def add_geotiff(self, path: Union[str, "os.PathLike[str]"]) -> None:
        """Adds a GeoTIFF DEM (any raster GDAL reads: geographic, north-up) through the optional
        component libchute_gdal; GdalUnavailable (an ImportError) when it is not there."""
        fn = _gdal().chute_gdal_terrain_add
        err = errbuf()
        rc = fn(self._h, str(path).encode(), err, len(err))
        if rc != 0:
            from .errors import error_for
            raise error_for(rc, decode(err.value))

    @property
    def tile_count(self) -> int:
        """Number of .hgt tiles and rasters loaded."""
        n = C.c_size_t()
        self._get("tile_count", C.byref(n))
        return n.value

    def set_grid(self, z: ArrayLike, x0_m: float, y0_m: float, dx_m: float, dy_m: float) -> None:
        """A regular grid: z[j, i] is the height at (x0 + i dx, y0 + j dy) (shape (ny, nx))."""
        a = np.ascontiguousarray(z, dtype=float)
        if a.ndim != 2:
            raise ValueError(f"set_grid: z must be 2-D (ny, nx), got shape {a.shape}")
        self._call("set_grid", a.shape[1], a.shape[0], float(x0_m), float(y0_m), float(dx_m), float(dy_m), dptr(a))

    def set_function(self, fn: Callable[[float, float], Tuple[float, Tuple[float, float]]]) -> None:
        """A Python height field fn(x, y) -> (h, (dh/dx, dh/dy)); an exception stops the run."""
        def c_fn(user: object, x: float, y: float, z: Any, grad: Any) -> int:
            try:
                h, g = fn(x, y)
                z[0], grad[0], grad[1] = float(h), float(g[0]), float(g[1])
                return 0
            except Exception:  # noqa: BLE001 (the C side reports CHUTE_E_CALLBACK)
                return 1
        cb = TERRAIN_FN(c_fn)
        self._call("set_function", cb, None)
        self._keep = [cb]  # a Sim using this terrain keeps it too

    def height(self, x_m: float, y_m: float) -> Tuple[float, Tuple[float, float]]:
        """(h, (dh/dx, dh/dy)) at (x, y)."""
        z, g = C.c_double(), (C.c_double * 2)()
        self._call("height", float(x_m), float(y_m), C.byref(z), g)
        return z.value, (g[0], g[1])

    @property
    def max_height(self) -> float:
        """The terrain's highest height, m (the landing search starts below it)."""
        z = C.c_double()
        self._get("get_max_height", C.byref(z))
        return z.value


class GdalUnavailable(ImportError):
    """Terrain.add_geotiff needs libchute_gdal (the optional GDAL component), which was not found."""


_gdal_lib = []


def _gdal():
    """libchute_gdal.so.1: CHUTE_GDAL_LIBRARY, else beside the libchute loaded, else the loader's search."""
    if _gdal_lib:
        return _gdal_lib[0]
    soname = f"libchute_gdal.so.{MAJOR}"
    env = os.environ.get("CHUTE_GDAL_LIBRARY")
    cands = [env] if env else []
    if not env and os.sep in _chute_path:
        cands.append(os.path.join(os.path.dirname(os.path.abspath(_chute_path)), soname))
    if not env:
        found = ctypes.util.find_library("chute_gdal")
        cands += [found] if found else []
        cands.append(soname)
    errors = []
    for c in cands:
        try:
            g = C.CDLL(c)
        except OSError as e:
            errors.append(f"{c}: {e}")
            continue
        g.chute_gdal_terrain_add.restype = C.c_int
        g.chute_gdal_terrain_add.argtypes = [C.c_void_p, C.c_char_p, C.c_char_p, C.c_size_t]
        _gdal_lib.append(g)
        return g
    raise GdalUnavailable("Terrain.add_geotiff needs libchute_gdal, the optional GDAL component (Debian: "
                          "apt-get install -y libgdal-dev, configure with -DCHUTE_WITH_GDAL=ON and build; then "
                          "set CHUTE_GDAL_LIBRARY to build/lib/libchute_gdal.so.1 or cmake --install it): "
                          + "; ".join(errors))
