"""The system's components: Canopy, Payload, Network, Atmosphere, Wind, Profile.

Each wraps one handle (canopy.h, payload.h, network.h, atmosphere.h, wind.h, weather.h):
constructors give the library's defaults (reference case P where the header says so),
properties read and write the getters/setters, tables come and go as numpy arrays, and a
failed call raises the ChuteError subclass of its status with the library's message.
"""
from __future__ import annotations

import ctypes as C
import os

from typing import TYPE_CHECKING, Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
if TYPE_CHECKING:  # annotations only (postponed): numpy < 1.21 has no numpy.typing
    from numpy.typing import ArrayLike, NDArray

from ._handle import INT_MAX, INT_MIN, SIZE_MAX, U64_MAX, Handle, as_array, as_int, dprop, table, tprop, vprop, using
from ._lib import WIND_FIELD_FN, decode, dptr, errbuf, lib
from .errors import check
from .enums import AtmosphereModel, GustMode, MeanWindKind, TurbulenceModel


class _Created(Handle):
    def __init__(self) -> None:
        """A new handle with the library's defaults (chute_<kind>_create)."""
        out, err = C.c_void_p(), errbuf()
        check(getattr(lib, f"chute_{self._kind}_create")(C.byref(out), err, len(err)), lambda: decode(err.value))
        Handle.__init__(self, out.value)


class Canopy(_Created):
    """The canopy (canopy.h). Canopy() is case P's geometry with C_D = 0.83 pure drag."""
    _kind = "canopy"
    mass = dprop("mass", "canopy and lines, kg (> 0)")
    inertia = vprop("inertia", 9, (3, 3), "inertia about the mass centre, body axes, kg m^2")
    diameter = dprop("diameter", "constructed diameter D0, m")
    cp_offset = dprop("cp_offset", "centre of pressure l_p along +z_b, m")
    riser_attach = vprop("riser_attach", 3, doc="riser attach point, body axes, m")
    added_mass_factors = tprop("added_mass_factors", 2, "(lateral, axial) factors of Eq. 3")
    coefficient_scales = tprop("coefficient_scales", 2, "(C_T scale, C_N scale)")

    @property
    def coefficients(self) -> NDArray[np.float64]:
        """The table as a (n, 3) array: alpha_deg, c_t, c_n."""
        rc, cols = table(lib.chute_canopy_get_coefficients, self._h, 3)
        self._check(rc)
        return np.column_stack(cols)

    @coefficients.setter
    def coefficients(self, rows: ArrayLike) -> None:
        a = np.asarray(rows, dtype=float)
        if a.ndim != 2 or a.shape[1] != 3:
            raise ValueError("coefficients: expected an (n, 3) array of alpha_deg, c_t, c_n")
        cols = [np.ascontiguousarray(a[:, k]) for k in range(3)]
        self._call("set_coefficients", a.shape[0], *[dptr(c) for c in cols])

    def load_coefficients_csv(self, path: Union[str, os.PathLike[str]]) -> None:
        """Reads alpha_deg,c_t,c_n from a CSV file (errors name file and line)."""
        self._call("load_coefficients_csv", str(path).encode())

    def coefficients_at(self, alpha_deg: float) -> Tuple[float, float]:
        """(c_t, c_n) interpolated and scaled at an angle of attack, degrees."""
        ct, cn = C.c_double(), C.c_double()
        self._get("coefficients_at", float(alpha_deg), C.byref(ct), C.byref(cn))
        return ct.value, cn.value


class Payload(_Created):
    """The payload (payload.h). Payload() is case P's 1000 kg box without attach points."""
    _kind = "payload"
    mass = dprop("mass", "kg (> 0)")
    inertia = vprop("inertia", 9, (3, 3), "kg m^2, body axes")
    drag = tprop("drag", 2, "(C_D, area m^2) of the pure-drag model (clears a table)")

    @property
    def coefficients(self) -> Tuple[NDArray[np.float64], float]:
        """(table (n, 3): alpha_deg, c_t, c_n; reference area m^2); n = 0 for pure drag."""
        area = C.c_double()
        rc, cols = table(lib.chute_payload_get_coefficients, self._h, 3, C.byref(area))
        self._check(rc)
        return np.column_stack(cols) if cols[0].size else np.empty((0, 3)), area.value

    def set_coefficients(self, area_m2: float, rows: ArrayLike) -> None:
        """Tangent/normal coefficients instead of pure drag: rows (n, 3) of [alpha_deg, c_t, c_n] on the reference area area_m2 (chute_payload_set_coefficients)."""
        a = np.asarray(rows, dtype=float)
        cols = [np.ascontiguousarray(a[:, k]) for k in range(3)]
        self._call("set_coefficients", float(area_m2), a.shape[0], *[dptr(c) for c in cols])

    def add_attach_point(self, point_body_m: ArrayLike) -> int:
        """Adds an attach point (body axes, m); returns its index."""
        idx = C.c_size_t()
        self._call("add_attach_point", (C.c_double * 3)(*as_array(point_body_m, "point", 3)), C.byref(idx))
        return idx.value

    @property
    def attach_points(self) -> NDArray[np.float64]:
        """All attach points as an (n, 3) array."""
        n = C.c_size_t()
        self._get("get_attach_count", C.byref(n))
        out = np.empty((n.value, 3))
        for i in range(n.value):
            p = (C.c_double * 3)()
            self._get("get_attach_point", i, p)
            out[i] = p[:]
        return out

    def clear_attach_points(self) -> None:
        """Removes every bridle attach point of the payload."""
        self._call("clear_attach_points")


class Network(_Created):
    """The bridle-riser network (network.h). Network() has no bridles and a 2 m riser."""
    _kind = "network"
    riser = tprop("riser", 3, "(length m, stiffness N/m, damping N s/m)")
    confluence_mass = dprop("confluence_mass", "kg; 0 = massless (Newton-solved)")
    fixed_anchor = vprop("fixed_anchor", 3, doc="riser upper end fixed in space (case S), m")

    def add_bridle(self, attach_index: int, length_m: float, stiffness_N_m: float, damping_N_s_m: float = 0.0) -> int:
        """Adds a bridle from payload attach point attach_index; returns its index."""
        idx = C.c_size_t()
        self._call("add_bridle", as_int(attach_index, "attach_index", 0, SIZE_MAX), float(length_m),
                   float(stiffness_N_m), float(damping_N_s_m), C.byref(idx))
        return idx.value

    @property
    def bridles(self) -> List[Tuple[int, float, float, float]]:
        """List of (attach_index, length, stiffness, damping)."""
        n = C.c_size_t()
        self._get("get_bridle_count", C.byref(n))
        out = []
        for i in range(n.value):
            a, l0, k, c = C.c_size_t(), C.c_double(), C.c_double(), C.c_double()
            self._get("get_bridle", i, C.byref(a), C.byref(l0), C.byref(k), C.byref(c))
            out.append((a.value, l0.value, k.value, c.value))
        return out

    def set_line_law(self, line: int, extension_m: ArrayLike, tension_N: ArrayLike) -> None:
        """Tension law of a line (bridles 0..n-1, riser n) as a table (Eq. 19)."""
        e, t = as_array(extension_m, "extension_m"), as_array(tension_N, "tension_N")
        if e.size != t.size:
            raise ValueError("set_line_law: extension_m and tension_N differ in length")
        self._call("set_line_law", as_int(line, "line", 0, SIZE_MAX), e.size, dptr(e), dptr(t))

    def line_law(self, line: int) -> Tuple[NDArray[np.float64], NDArray[np.float64]]:
        """(extension_m, tension_N) arrays of a line's law (empty: linear)."""
        n = C.c_size_t()
        line = as_int(line, "line", 0, SIZE_MAX)
        self._check(lib.chute_network_get_line_law(self._h, line, 0, None, None, C.byref(n)))
        e, t = np.empty(n.value), np.empty(n.value)
        self._check(lib.chute_network_get_line_law(self._h, line, n.value, dptr(e), dptr(t), C.byref(n)))
        return e, t


class Atmosphere(_Created):
    """The atmosphere (atmosphere.h). Atmosphere() is the U.S. Standard Atmosphere 1976."""
    _kind = "atmosphere"

    @property
    def model(self) -> AtmosphereModel:
        """The AtmosphereModel in use (U.S. 1976, constant, table or profile)."""
        v = C.c_int()
        self._get("get_model", C.byref(v))
        return AtmosphereModel(v.value)

    def set_us1976(self, temperature_offset_K: float = 0.0) -> None:
        """U.S. 1976, optionally of a hot or cold day (offset in K)."""
        if temperature_offset_K:
            self._call("set_us1976_offset", float(temperature_offset_K))
        else:
            self._call("set_us1976")

    @property
    def temperature_offset(self) -> float:
        """Offset of the U.S. 1976 model in K (0: the standard); StateError for another model."""
        v = C.c_double()
        self._get("get_temperature_offset", C.byref(v))
        return v.value

    def set_constant(self, density_kg_m3: float, temperature_K: float = 288.15, pressure_Pa: float = 101325.0) -> None:
        """A constant atmosphere: density kg/m^3, temperature K and pressure Pa at every altitude."""
        self._call("set_constant", float(density_kg_m3), float(temperature_K), float(pressure_Pa))

    @property
    def constant(self) -> Tuple[float, float, float]:
        """(density, temperature, pressure) of the constant model."""
        d, t, p = C.c_double(), C.c_double(), C.c_double()
        self._get("get_constant", C.byref(d), C.byref(t), C.byref(p))
        return d.value, t.value, p.value

    def set_table(self, altitude_m: ArrayLike, density_kg_m3: ArrayLike, pressure_Pa: Optional[ArrayLike] = None,
                  temperature_K: Optional[ArrayLike] = None) -> None:
        """A tabulated atmosphere: density (and optionally pressure and temperature) against altitude m, linear between rows."""
        z = as_array(altitude_m, "altitude_m")
        cols = [as_array(c, "column", z.size) if c is not None else None
                for c in (density_kg_m3, pressure_Pa, temperature_K)]
        self._call("set_table", z.size, dptr(z), *[dptr(c) for c in cols])

    @property
    def table(self) -> NDArray[np.float64]:
        """(n, 4) array: altitude, density, pressure, temperature (NaN for columns not given)."""
        rc, cols = table(lib.chute_atmosphere_get_table, self._h, 4)
        self._check(rc)
        return np.column_stack(cols)

    def set_profile(self, profile: Profile) -> None:
        """Atmosphere of the day from a Profile's thermodynamic levels."""
        with using(profile) as (p,):
            self._check(lib.chute_atmosphere_set_profile(self._w(), p))

    @property
    def altitude_range(self) -> Tuple[float, float]:
        """The altitudes (low, high) in m that the model covers."""
        lo, hi = C.c_double(), C.c_double()
        self._get("get_altitude_range", C.byref(lo), C.byref(hi))
        return lo.value, hi.value

    def at(self, altitude_m: ArrayLike) -> Tuple[Any, Any, Any, Any]:
        """(density, pressure, temperature, speed of sound) at an altitude (m); arrays broadcast."""
        z = np.asarray(altitude_m, dtype=float)
        out = np.empty(z.shape + (4,))
        vals = [C.c_double() for _ in range(4)]
        for idx in np.ndindex(z.shape):
            self._get("at", float(z[idx]), *[C.byref(v) for v in vals])
            out[idx] = [v.value for v in vals]
        return tuple(out[..., k] if z.shape else float(out[k]) for k in range(4))


class Wind(_Created):
    """Wind (wind.h): a mean (constant, table, profile or Python field) plus zoned gusts."""
    _kind = "wind"
    mean_scale = dprop("mean_scale", "factor on the mean wind")
    gust_azimuth = dprop("gust_azimuth", "2-D gust azimuth, degrees clockwise from north")
    mean_direction_offset = dprop("mean_direction_offset", "mean wind turned clockwise, degrees")
    mean_speed_factor = dprop("mean_speed_factor", "factor on the horizontal mean speed")

    @property
    def mean_kind(self) -> MeanWindKind:
        """Which kind of mean wind is set (MeanWindKind: constant, table or field)."""
        v = C.c_int()
        self._get("get_mean_kind", C.byref(v))
        return MeanWindKind(v.value)

    @property
    def mean_constant(self) -> NDArray[np.float64]:
        """Constant mean wind (east, north, up), m/s."""
        a = (C.c_double * 3)()
        self._get("get_mean_constant", a)
        return np.array(a[:])

    @mean_constant.setter
    def mean_constant(self, v: ArrayLike) -> None:
        self._call("set_mean_constant", (C.c_double * 3)(*as_array(v, "velocity", 3)))
        self._keep = []

    def set_mean_table(self, altitude_m: ArrayLike, east_m_s: ArrayLike, north_m_s: ArrayLike,
                       up_m_s: Optional[ArrayLike] = None) -> None:
        """A mean wind against altitude m: east, north (and up) components in m/s, linear between rows, held beyond them."""
        z = as_array(altitude_m, "altitude_m")
        e, n = as_array(east_m_s, "east_m_s", z.size), as_array(north_m_s, "north_m_s", z.size)
        u = as_array(up_m_s, "up_m_s", z.size) if up_m_s is not None else None
        self._call("set_mean_table", z.size, dptr(z), dptr(e), dptr(n), dptr(u))
        self._keep = []

    @property
    def mean_table(self) -> NDArray[np.float64]:
        """(n, 4) array: altitude, east, north, up."""
        rc, cols = table(lib.chute_wind_get_mean_table, self._h, 4)
        self._check(rc)
        return np.column_stack(cols)

    def set_mean_profile(self, profile: Profile) -> None:
        """The mean wind from a Profile's wind levels (and its vertical levels, if any)."""
        with using(profile) as (p,):
            self._check(lib.chute_wind_set_mean_profile(self._w(), p))
        self._keep = []

    def set_mean_field(self, fn: Callable[[float, float, float, float], Sequence[float]]) -> None:
        """A Python mean wind field fn(x, y, z, t) -> (east, north, up).

        Slow (one Python call per stage of every step). A Monte Carlo run of one thread calls
        it on the thread running the run; with more threads, from the library's worker
        threads, one at a time under the GIL. An exception stops the run (CallbackError)."""
        def c_fn(user: Any, x: float, y: float, z: float, t: float, out: Any) -> int:
            try:
                v = fn(x, y, z, t)
                out[0], out[1], out[2] = float(v[0]), float(v[1]), float(v[2])
                return 0
            except Exception:
                return 1
        cb = WIND_FIELD_FN(c_fn)
        self._call("set_mean_field", cb, None)
        self._keep = [cb]  # every copy (Sim, MonteCarlo) of this wind calls it: they keep it too

    def set_gust(self, mode: Union[GustMode, str, int], psi_m_s: float, zone_thickness_m: float, z_top_m: float,
                 z_bottom_m: float = 0.0) -> None:
        """Gust model: mode "none" / "2d" / "3d" (GustMode), magnitude, zones (Eqs. 29-30)."""
        self._call("set_gust", int(GustMode.parse(mode)), float(psi_m_s), float(zone_thickness_m),
                   float(z_top_m), float(z_bottom_m))

    @property
    def gust(self) -> Tuple[GustMode, float, float, float, float]:
        """(mode, psi, zone thickness, z_top, z_bottom)."""
        m = C.c_int()
        vs = [C.c_double() for _ in range(4)]
        self._get("get_gust", C.byref(m), *[C.byref(v) for v in vs])
        return (GustMode(m.value),) + tuple(v.value for v in vs)

    @property
    def zone_count(self) -> int:
        """Number of gust zones of the current gust settings."""
        n = C.c_size_t()
        self._get("get_zone_count", C.byref(n))
        return n.value

    def draw(self, seed: int, stream: int = 0) -> None:
        """Draws every gust zone (and the perturbation) from (seed, stream)."""
        self._call("draw", as_int(seed, "seed", 0, U64_MAX), as_int(stream, "stream", 0, U64_MAX))

    @property
    def zones(self) -> NDArray[np.float64]:
        """(nzones, 3) array of the zones' gust velocities."""
        out = np.empty((self.zone_count, 3))
        for j in range(out.shape[0]):
            a = (C.c_double * 3)()
            self._get("get_zone", j, a)
            out[j] = a[:]
        return out

    def set_zone(self, zone: int, east_m_s: float, north_m_s: float) -> None:
        """Sets the gust of one zone (east, north, m/s) by hand instead of drawing it."""
        self._call("set_zone", as_int(zone, "zone", 0, SIZE_MAX), float(east_m_s), float(north_m_s))

    def set_perturbation(self, sd_m_s: float, correlation_length_m: float, spacing_m: float, z_bottom_m: float,
                         z_top_m: float) -> None:
        """An altitude-correlated random perturbation of the wind: AR(1) nodes every spacing_m from z_bottom_m to z_top_m, standard deviation sd_m_s, correlation length correlation_length_m (docs/model.md, "Wind uncertainty")."""
        self._call("set_perturbation", float(sd_m_s), float(correlation_length_m), float(spacing_m),
                   float(z_bottom_m), float(z_top_m))

    perturbation = tprop("perturbation", 5, "(sd, correlation length, spacing, z_bottom, z_top)")

    def set_turbulence(self, model: Union[TurbulenceModel, str, int], z_ground_m: float = 0.0, z_top_m: float = 1100.0,
                       spacing_m: float = 1.0) -> None:
        """Continuous turbulence (TurbulenceModel or "dryden", "von_karman", "none"), a frozen field
        of altitude on nodes every spacing_m from z_ground_m to z_top_m; drawn by draw()."""
        self._call("set_turbulence", int(TurbulenceModel.parse(model)), float(z_ground_m), float(z_top_m),
                   float(spacing_m))

    @property
    def turbulence(self) -> Tuple[TurbulenceModel, float, float, float]:
        """(model, z_ground, z_top, spacing)."""
        m = C.c_int()
        vs = [C.c_double() for _ in range(3)]
        self._get("get_turbulence", C.byref(m), *[C.byref(v) for v in vs])
        return (TurbulenceModel(m.value),) + tuple(v.value for v in vs)

    turbulence_standard = tprop("turbulence_standard", 2,
                                "(W20 m/s, probability of exceedance) of the MIL-F-8785C laws; setting selects them")

    def set_turbulence_scales(self, sigma_horizontal_m_s: float, sigma_vertical_m_s: float, length_horizontal_m: float,
                              length_vertical_m: float) -> None:
        """Constant intensities and scales instead of the standard's laws."""
        self._call("set_turbulence_scales", float(sigma_horizontal_m_s), float(sigma_vertical_m_s),
                   float(length_horizontal_m), float(length_vertical_m))

    @property
    def turbulence_scales(self) -> Tuple[bool, float, float, float, float]:
        """(constant in use, sigma_h, sigma_v, L_h, L_v)."""
        c = C.c_int()
        vs = [C.c_double() for _ in range(4)]
        self._get("get_turbulence_scales", C.byref(c), *[C.byref(v) for v in vs])
        return (bool(c.value),) + tuple(v.value for v in vs)

    turbulence_factor = dprop("turbulence_factor", "factor on every turbulence intensity")

    def turbulence_intensity(self, z_m: float) -> Tuple[NDArray[np.float64], NDArray[np.float64]]:
        """(sigma, L) of the east, north, up components at altitude z_m (numpy arrays of 3)."""
        s, l = (C.c_double * 3)(), (C.c_double * 3)()
        self._get("turbulence_intensity", float(z_m), s, l)
        return np.array(s[:]), np.array(l[:])

    def at(self, position_m: ArrayLike, time_s: float = 0.0) -> NDArray[np.float64]:
        """Total wind (east, north, up) at an inertial position; position may be (n, 3)."""
        p = np.asarray(position_m, dtype=float)
        pts = p.reshape(-1, 3)
        out = np.empty_like(pts)
        v = (C.c_double * 3)()
        for i, q in enumerate(pts):
            self._get("at", (C.c_double * 3)(*q), float(time_s), v)
            out[i] = v[:]
        return out.reshape(p.shape)


class Profile(_Created):
    """A measured or forecast weather profile (weather.h) in declared units, stored in SI.

    Profile(units={"height": "m", "height_reference": "msl", "speed": "kt", ...}) declares
    the units of the values given afterwards (the library never guesses them)."""
    _kind = "profile"

    def __init__(self, units: Optional[Dict[str, str]] = None) -> None:
        super().__init__()
        for q, u in (units or {}).items():
            self.set_unit(q, u)

    def set_unit(self, quantity: str, unit: str) -> None:
        """Declares the unit of a quantity of the values given ("height": "ft", "speed": "kt", "direction": "from", ...)."""
        self._call("set_unit", quantity.encode(), unit.encode())

    def unit(self, quantity: str) -> str:
        """The unit declared for a quantity ("" when none is)."""
        buf = C.create_string_buffer(64)
        self._get("get_unit", quantity.encode(), buf, len(buf))
        return buf.value.decode()

    @property
    def ground_altitude(self) -> float:
        """The ground altitude MSL (m) that agl heights are measured from."""
        v, f = C.c_double(), C.c_int()
        self._get("get_ground_altitude", C.byref(v), C.byref(f))
        return v.value

    @ground_altitude.setter
    def ground_altitude(self, v: float) -> None:
        self._call("set_ground_altitude", float(v))

    def set_wind_polar(self, height: ArrayLike, direction_deg: ArrayLike, speed: ArrayLike) -> None:
        """Wind levels from direction and speed, in the declared units; replaces the wind levels."""
        h = as_array(height, "height")
        self._call("set_wind_polar", h.size, dptr(h), dptr(as_array(direction_deg, "direction_deg", h.size)),
                   dptr(as_array(speed, "speed", h.size)))

    def set_wind_components(self, height: ArrayLike, east: ArrayLike, north: ArrayLike) -> None:
        """Wind levels from east (u) and north (v) components, in the declared units; replaces the wind levels."""
        h = as_array(height, "height")
        self._call("set_wind_components", h.size, dptr(h), dptr(as_array(east, "east", h.size)),
                   dptr(as_array(north, "north", h.size)))

    def set_thermo(self, height: ArrayLike, temperature: ArrayLike, pressure: Optional[ArrayLike] = None,
                   dewpoint: Optional[ArrayLike] = None, relative_humidity_pct: Optional[ArrayLike] = None) -> None:
        """Thermodynamic levels in the declared units: temperature, optionally pressure and one of dewpoint or relative humidity; replaces them."""
        h = as_array(height, "height")
        cols = [as_array(c, "column", h.size) if c is not None else None
                for c in (temperature, pressure, dewpoint, relative_humidity_pct)]
        self._call("set_thermo", h.size, dptr(h), *[dptr(c) for c in cols])

    @property
    def wind(self) -> NDArray[np.float64]:
        """(n, 3) array in SI: altitude MSL, east, north."""
        rc, cols = table(lib.chute_profile_get_wind, self._h, 3)
        self._check(rc)
        return np.column_stack(cols)

    @property
    def thermo(self) -> NDArray[np.float64]:
        """(n, 5) array in SI: altitude, temperature, pressure, vapour pressure, density."""
        rc, cols = table(lib.chute_profile_get_thermo, self._h, 5)
        self._check(rc)
        return np.column_stack(cols)

    @classmethod
    def read_csv(cls, path: Union[str, os.PathLike[str]]) -> Profile:
        """A profile read from a CSV file (weather.h, chute_profile_read_csv; errors name file and line)."""
        p = cls()
        p._call("read_csv", str(path).encode())
        return p

    @classmethod
    def read_wyoming(cls, path: Union[str, os.PathLike[str]]) -> Profile:
        """A profile read from a University of Wyoming sounding text (chute_profile_read_wyoming)."""
        p = cls()
        p._call("read_wyoming", str(path).encode())
        return p

    @classmethod
    def read_igra2(cls, path: Union[str, os.PathLike[str]], year: int = 0, month: int = 0, day: int = 0,
                   hour: int = 0) -> Profile:
        """A profile read from an IGRA2 file: the sounding of that date and hour (0: the first), chute_profile_read_igra2."""
        p = cls()
        p._call("read_igra2", str(path).encode(), *[as_int(v, k, INT_MIN, INT_MAX) for k, v in
                                                   (("year", year), ("month", month), ("day", day), ("hour", hour))])
        return p
