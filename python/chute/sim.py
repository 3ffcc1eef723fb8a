"""The simulation (sim.h): Sim, its landing and its recorded trajectory."""
from __future__ import annotations

import ctypes as C
from typing import TYPE_CHECKING, Any, Callable, Dict, List, NamedTuple, Optional, Tuple, Union

import numpy as np
if TYPE_CHECKING:  # annotations only (postponed): numpy < 1.21 has no numpy.typing
    from numpy.typing import ArrayLike, NDArray

from ._handle import INT_MAX, INT_MIN, U64_MAX, Handle, as_array, as_int, dprop, iprop, typed, using
from ._lib import RECORD_FN, SIM_PROGRESS_FN, decode, dptr, errbuf, lib
from ._run import run_interruptible
from .components import Atmosphere, Canopy, Network, Payload, Wind
from .enums import Counter, FillKind, Integrator, RecordColumn, StageKind, TriggerKind
from .errors import check, error_for

if TYPE_CHECKING:
    from .terrain import Terrain

class Landing(NamedTuple):
    """Where and when a run reached the ground: time s, payload position and velocity (east,
    north, up), m and m/s."""
    time: float
    position: NDArray[np.float64]
    velocity: NDArray[np.float64]


class BodyState(NamedTuple):
    """The state of one body: position m, attitude quaternion (w, x, y, z), velocity m/s and
    angular velocity rad/s (body axes)."""
    position: NDArray[np.float64]
    quaternion: NDArray[np.float64]
    velocity: NDArray[np.float64]
    omega: NDArray[np.float64]


class Stage(NamedTuple):
    """One stage of a deployment sequence: what happens, what fires it, and at which value."""
    kind: StageKind
    trigger: TriggerKind
    value: float


class Interrupted(KeyboardInterrupt):
    """Ctrl-C stopped a run cleanly; ``result`` holds what it finished (MonteCarlo: Results)."""

    def __init__(self, message: str, result: Any = None) -> None:
        super().__init__(message)
        self.result = result


def record_dtype() -> np.dtype[Any]:
    """Structured dtype of a trajectory row: one float64 field per library record column."""
    return np.dtype([(c.libname, np.float64) for c in RecordColumn])


class _Generation:
    """Owner token of a borrowed wind view: dead once the simulation's wind is replaced."""

    def __init__(self, sim):
        self.sim = sim
        self.current = True

    def _alive(self):
        return self.current and self.sim._alive()

    @property
    def _st(self):  # a view of the wind is a use of the simulation
        return self.sim._st


class Sim(Handle):
    """A simulation built from copies of its components (changing them later changes nothing).

    Sim(canopy, payload, network, atmosphere=None, wind=None): atmosphere None is U.S. 1976,
    wind None calm air, canopy None a network with a fixed anchor (case S). The initial
    state is at rest at the origin: call set_level_release before running.
    """
    _kind = "sim"

    def __init__(self, canopy: Optional[Canopy], payload: Payload, network: Network,
                 atmosphere: Optional[Atmosphere] = None, wind: Optional[Wind] = None) -> None:
        own_atm = atmosphere is None
        if own_atm:
            atmosphere = Atmosphere()
        out, err = C.c_void_p(), errbuf()
        with using(canopy, payload, network, atmosphere, wind) as ptrs:
            rc = lib.chute_sim_create(*ptrs, C.byref(out), err, len(err))
        if own_atm:
            atmosphere.close()
        check(rc, lambda: decode(err.value))
        Handle.__init__(self, out.value)
        self._keep = list(wind._keep) if wind is not None else []
        self._wind_gen = _Generation(self)
        self.trajectory = None

    @classmethod
    def _construct(cls, fn, *args):
        obj = super()._construct(fn, *args)
        obj._wind_gen = _Generation(obj)
        obj.trajectory = None
        return obj

    # --- borrowed read-only views of the simulation's copies
    def _view(self, name, cls, owner=None):
        p = C.c_void_p()
        self._get(f"get_{name}", C.byref(p))
        if not p.value:
            return None
        return cls.__new__(cls)._borrow(p.value, owner or self)

    canopy = property(typed(lambda self: self._view("canopy", Canopy), "Optional[Canopy]"),
                      doc="read-only view of the sim's canopy (None for case S)")
    payload = property(typed(lambda self: self._view("payload", Payload), "Payload"),
                       doc="read-only view of the sim's payload")
    network = property(typed(lambda self: self._view("network", Network), "Network"),
                       doc="read-only view of the sim's network")
    atmosphere = property(typed(lambda self: self._view("atmosphere", Atmosphere), "Atmosphere"),
                          doc="read-only view of the sim's atmosphere")

    @property
    def wind(self) -> Optional[Wind]:
        """Read-only view of the sim's wind (None for calm); invalid after the wind is replaced."""
        return self._view("wind", Wind, self._wind_gen)

    @wind.setter
    def wind(self, wind: Optional[Wind]) -> None:
        self._exclusive("wind")  # the views of the old wind die with it
        with using(wind) as (w,):
            self._call("set_wind", w)
        self._wind_gen.current = False
        self._wind_gen = _Generation(self)
        self._keep = self._keep + (list(wind._keep) if wind is not None else [])

    def draw_wind(self, seed: int, stream: int = 0) -> None:
        """Draws the gust zones of the simulation's wind from (seed, stream), as Wind.draw."""
        self._call("draw_wind", as_int(seed, "seed", 0, U64_MAX), as_int(stream, "stream", 0, U64_MAX))

    def set_payload_mass(self, mass_kg: float) -> None:
        """Sets the payload mass of the simulation's own copy, kg."""
        self._call("set_payload_mass", float(mass_kg))

    def set_canopy_coefficient_scales(self, c_t_scale: float, c_n_scale: float) -> None:
        """Scales the C_T and C_N of the simulation's canopy copy."""
        self._call("set_canopy_coefficient_scales", float(c_t_scale), float(c_n_scale))

    # --- settings
    gravity = dprop("gravity", "m/s^2 (sim.gravity_m_s2)")
    ground_altitude = dprop("ground_altitude", "m")
    max_stretch = dprop("max_stretch", "divergence stretch (sim.max_stretch)")
    time = dprop("time", "simulated time, s")
    zone_splitting = iprop("zone_splitting", bool, "split steps at gust-zone boundaries")

    @property
    def solver(self) -> Tuple[float, int]:
        """(force tolerance N, max iterations) of the confluence Newton solver."""
        t, n = C.c_double(), C.c_int()
        self._get("get_solver", C.byref(t), C.byref(n))
        return t.value, n.value

    @solver.setter
    def solver(self, value: Tuple[float, int]) -> None:
        tol, it = value
        self._call("set_solver", float(tol), as_int(it, "Sim.solver iterations", INT_MIN, INT_MAX))

    @property
    def integrator(self) -> Integrator:
        """Integrator: the 6-DOF integrator, Integrator.RK4 (default) or Integrator.ROSENBROCK (or "rk4", "rosenbrock")."""
        v = C.c_int()
        self._get("get_integrator", C.byref(v))
        return Integrator(v.value)

    @integrator.setter
    def integrator(self, value: Union[Integrator, int, str]) -> None:
        self._call("set_integrator", int(Integrator.parse(value)))

    @property
    def rosenbrock_tolerance(self) -> Tuple[float, Tuple[float, float, float, float]]:
        """tuple: (rtol, (atol position m, velocity m/s, quaternion, rate rad/s)) of the Rosenbrock integrator."""
        r, a = C.c_double(), (C.c_double * 4)()
        self._get("get_rosenbrock_tolerance", C.byref(r), a)
        return r.value, tuple(a)

    @rosenbrock_tolerance.setter
    def rosenbrock_tolerance(self, value: Tuple[float, Sequence[float]]) -> None:
        rtol, atol = value
        self._call("set_rosenbrock_tolerance", float(rtol), (C.c_double * 4)(*as_array(atol, "atol", 4)))

    @property
    def rosenbrock_step_limits(self) -> Tuple[float, float]:
        """tuple: (smallest, largest) internal step of the Rosenbrock integrator, s."""
        a, b = C.c_double(), C.c_double()
        self._get("get_rosenbrock_step_limits", C.byref(a), C.byref(b))
        return a.value, b.value

    @rosenbrock_step_limits.setter
    def rosenbrock_step_limits(self, value: Tuple[float, float]) -> None:
        lo, hi = value
        self._call("set_rosenbrock_step_limits", float(lo), float(hi))

    @property
    def rosenbrock_stats(self) -> Tuple[int, int]:
        """tuple: (rejected steps, Jacobians built) of the Rosenbrock integrator since creation or reset_counters()."""
        a, b = C.c_uint64(), C.c_uint64()
        self._get("get_rosenbrock_stats", C.byref(a), C.byref(b))
        return a.value, b.value

    @property
    def max_steps(self) -> int:
        """The most steps one run may take (sim.max_steps)."""
        v = C.c_uint64()
        self._get("get_max_steps", C.byref(v))
        return v.value

    @max_steps.setter
    def max_steps(self, v: int) -> None:
        self._call("set_max_steps", as_int(v, "Sim.max_steps", 0, U64_MAX))

    # --- state
    def set_level_release(self, payload_position_m: ArrayLike, velocity_m_s: ArrayLike) -> None:
        """The level release: the payload at payload_position_m, the confluence point above it where the tightest bridle is just unstretched, the canopy above that; both bodies at velocity_m_s."""
        self._call("set_level_release", (C.c_double * 3)(*as_array(payload_position_m, "position", 3)),
                   (C.c_double * 3)(*as_array(velocity_m_s, "velocity", 3)))

    def _state(self, which):
        a = [(C.c_double * n)() for n in (3, 4, 3, 3)]
        self._get(f"get_{which}_state", *a)
        return BodyState(*[np.array(x[:]) for x in a])

    def _set_state(self, which, position, quaternion, velocity=(0, 0, 0), omega=(0, 0, 0)):
        arrs = [(C.c_double * n)(*as_array(v, name, n)) for v, name, n in
                ((position, "position", 3), (quaternion, "quaternion", 4), (velocity, "velocity", 3),
                 (omega, "omega", 3))]
        self._call(f"set_{which}_state", *arrs)

    canopy_state = property(typed(lambda self: self._state("canopy"), "BodyState"),
                            typed(lambda self, s: self._set_state("canopy", *s), "None", s="Sequence[ArrayLike]"),
                            doc="BodyState of the canopy")
    payload_state = property(typed(lambda self: self._state("payload"), "BodyState"),
                             typed(lambda self, s: self._set_state("payload", *s), "None", s="Sequence[ArrayLike]"),
                             doc="BodyState of the payload")

    @property
    def confluence_state(self) -> Tuple[NDArray[np.float64], NDArray[np.float64]]:
        """The confluence point (position m, velocity m/s) at the current state."""
        p, v = (C.c_double * 3)(), (C.c_double * 3)()
        self._get("get_confluence_state", p, v)
        return np.array(p[:]), np.array(v[:])

    def set_confluence_state(self, position_m: ArrayLike, velocity_m_s: Optional[ArrayLike] = None) -> None:
        """Places the confluence point (a massive node, or a warm start for the massless Newton solve)."""
        v = (C.c_double * 3)(*as_array(velocity_m_s, "velocity", 3)) if velocity_m_s is not None else None
        self._call("set_confluence_state", (C.c_double * 3)(*as_array(position_m, "position", 3)), v)

    def tilt_canopy(self, axis: ArrayLike, angle_rad: float) -> None:
        """Turns the canopy by angle_rad about axis through its riser attach point."""
        self._call("tilt_canopy", (C.c_double * 3)(*as_array(axis, "axis", 3)), float(angle_rad))

    @property
    def state_vector(self) -> NDArray[np.float64]:
        """The whole state vector (numpy array); assignable, with the state length checked."""
        n = C.c_size_t()
        self._get("get_state_vector", None, 0, C.byref(n))
        s = np.empty(n.value)
        self._get("get_state_vector", dptr(s), n.value, C.byref(n))
        return s

    @state_vector.setter
    def state_vector(self, s: ArrayLike) -> None:
        a = as_array(s, "state")
        self._call("set_state_vector", dptr(a), a.size)

    # --- diagnostics
    def update(self) -> None:
        """Re-evaluates the equations of motion at the current state, so that the diagnostics (tensions, alpha, confluence) describe it."""
        self._call("update")

    @property
    def line_tensions(self) -> Tuple[NDArray[np.float64], NDArray[np.bool_]]:
        """(tensions N, slack flags) of every line: bridles, then the riser."""
        n = C.c_size_t()
        self._get("get_line_count", C.byref(n))
        t, s = np.empty(n.value), np.empty(n.value, dtype=np.intc)
        self._get("get_line_tensions", n.value, dptr(t), s.ctypes.data_as(C.POINTER(C.c_int)))
        return t, s.astype(bool)

    def _d(self, name):
        v = C.c_double()
        self._get(name, C.byref(v))
        return v.value

    canopy_alpha = property(typed(lambda self: self._d("get_canopy_alpha"), "float"),
                            doc="degrees, last evaluation")
    max_alpha = property(typed(lambda self: self._d("get_max_alpha"), "float"),
                         doc="largest alpha at step ends, degrees")
    stable_step = property(typed(lambda self: self._d("estimate_stable_step"), "float"),
                           doc="RK4 stable step estimate, s")
    auto_step = property(typed(lambda self: self._d("get_auto_step"), "float"), doc="the step `auto` means, s")

    # --- the opening shock (1.3; chute_sim_get_peak)
    def peak(self, which: Union[str, int]) -> Tuple[float, float, float]:
        """(value, time s, estimated error) of a peak of the last run: "riser_tension_N", "g_load"
        (the payload's specific force over g), "dynamic_pressure_Pa" (at the payload) or
        "alpha_deg", or its index (chute_peak)."""
        if isinstance(which, str):
            names = [decode(lib.chute_peak_name(i)) for i in range(lib.chute_peak_count())]
            if which not in names:
                raise ValueError(f"peak {which!r} is not one of {', '.join(names)}")
            which = names.index(which)
        v, t, e = C.c_double(), C.c_double(), C.c_double()
        self._get("get_peak", int(which), C.byref(v), C.byref(t), C.byref(e))
        return v.value, t.value, e.value

    @property
    def peaks(self) -> Dict[str, Tuple[float, float, float]]:
        """{name: (value, time s, estimated error)} of every peak of the last run."""
        return {decode(lib.chute_peak_name(i)): self.peak(i) for i in range(lib.chute_peak_count())}

    @property
    def energy(self) -> Tuple[float, float, float]:
        """(kinetic, gravitational, strain), J."""
        k, g, s = C.c_double(), C.c_double(), C.c_double()
        self._get("get_energy", C.byref(k), C.byref(g), C.byref(s))
        return k.value, g.value, s.value

    @property
    def counters(self) -> Dict[str, int]:
        """Work counters by library name ({"steps": ..., ...})."""
        out = {}
        v = C.c_uint64()
        for c in Counter:
            self._get("get_counter", int(c), C.byref(v))
            out[c.libname] = v.value
        return out

    def reset_counters(self) -> None:
        """Sets the work counters (steps, evaluations, Newton iterations) back to 0."""
        self._call("reset_counters")

    # --- stages (1.1)
    def add_stage(self, kind: Union[StageKind, str, int], trigger: Union[TriggerKind, str, int], value: float) -> None:
        """Appends a stage: kind "drogue"/"deploy"/"line_stretch"/"disreef", trigger e.g. "height_m"."""
        self._call("add_stage", int(StageKind.parse(kind)), int(TriggerKind.parse(trigger)), float(value))

    def clear_stages(self) -> None:
        """Removes the stage sequence: the canopy is fully open from the release."""
        self._call("clear_stages")

    @property
    def stages(self) -> List[Stage]:
        """The stage sequence as a list of (StageKind, TriggerKind, value)."""
        n = C.c_size_t()
        self._get("get_stage_count", C.byref(n))
        out = []
        for i in range(n.value):
            k, t, v = C.c_int(), C.c_int(), C.c_double()
            self._get("get_stage", i, C.byref(k), C.byref(t), C.byref(v))
            out.append(Stage(StageKind(k.value), TriggerKind(t.value), v.value))
        return out

    @property
    def inflation(self) -> Tuple[FillKind, float, float]:
        """(FillKind, value, exponent)."""
        k, v, e = C.c_int(), C.c_double(), C.c_double()
        self._get("get_inflation", C.byref(k), C.byref(v), C.byref(e))
        return FillKind(k.value), v.value, e.value

    @inflation.setter
    def inflation(self, value: Tuple[Union[FillKind, str, int], float, float]) -> None:
        kind, v, e = value
        self._call("set_inflation", int(FillKind.parse(kind)), float(v), float(e))

    def set_reefing(self, fractions: ArrayLike, fill_times_s: ArrayLike) -> None:
        """Reefing: the drag-area fractions of the reefed stages and the fill time of each."""
        f, t = as_array(fractions, "fraction"), as_array(fill_times_s, "fill_time_s")
        self._call("set_reefing", f.size, dptr(f), dptr(t))

    def set_drogue(self, cd_area_m2: float, fill_time_s: float = 0.0, attach_m: ArrayLike = (0, 0, 0)) -> None:
        """A drogue of drag area cd_area_m2 filling over fill_time_s, pulling at attach_m of the payload."""
        self._call("set_drogue", float(cd_area_m2), float(fill_time_s),
                   (C.c_double * 3)(*as_array(attach_m, "attach_m", 3)))

    # --- running
    def step(self, dt_s: float) -> None:
        """Advances the 6-DOF model by one step of dt_s seconds (RK4, split at gust-zone crossings and stage instants)."""
        self._call("step", float(dt_s))

    def interrupt(self) -> None:
        """Asks a run in progress to stop (safe from any thread)."""
        lib.chute_sim_interrupt(self._h)

    def run_to_landing(self, dt: float = 0.01, t_max: float = 3600.0, record_interval: Optional[float] = None,
                       retries: Optional[int] = None, progress: Optional[Callable[[float, float], Any]] = None,
                       progress_interval: float = 1.0) -> Landing:
        """Runs to the ground; returns a Landing(time, position, velocity).

        record_interval (s): also records the trajectory into self.trajectory (a numpy
        structured array with one field per record column, see record_dtype()).
        retries: use chute_sim_run_to_landing_retry (dt = 0 is the auto step).
        progress: fn(time_s, height_m) -> truthy to stop (CancelledError).
        Ctrl-C stops the run cleanly and raises chute.Interrupted. One run at a time per Sim:
        a second one from another thread raises chute.Busy."""
        if retries is not None:
            retries = as_int(retries, "retries", INT_MIN, INT_MAX)
        with self._running("Sim.run_to_landing") as h:
            return self._run_to_landing(h, dt, t_max, record_interval, retries, progress, progress_interval)

    def _run_to_landing(self, h, dt, t_max, record_interval, retries, progress, progress_interval):
        rows = []
        if record_interval is not None:
            ncol = len(RecordColumn)

            def rec(user, row, n):
                rows.append(np.ctypeslib.as_array(row, (min(n, ncol),)).copy())
                return 0
            rec_cb = RECORD_FN(rec)
            self._check(lib.chute_sim_set_recorder(h, float(record_interval), rec_cb, None))
        if progress is not None:
            def prog(user, t, height):
                try:
                    return 1 if progress(t, height) else 0
                except BaseException:
                    return 1
            prog_cb = SIM_PROGRESS_FN(prog)
            self._check(lib.chute_sim_set_progress(h, prog_cb, None, float(progress_interval)))
        try:
            if retries is None:
                call = lambda: lib.chute_sim_run_to_landing(h, float(dt), float(t_max))  # noqa: E731
            else:
                used = C.c_double()
                call = lambda: lib.chute_sim_run_to_landing_retry(h, float(dt), float(t_max), retries,  # noqa
                                                                  C.byref(used))
            rc, interrupted = run_interruptible(call, lambda: lib.chute_sim_interrupt(h))
            message = self._last_error() if rc != 0 else ""  # before the cleanup's setters clear it
        finally:
            if record_interval is not None:
                lib.chute_sim_set_recorder(h, 1.0, RECORD_FN(), None)
            if progress is not None:
                lib.chute_sim_set_progress(h, SIM_PROGRESS_FN(), None, 1.0)
        if record_interval is not None:
            arr = np.vstack(rows) if rows else np.empty((0, len(RecordColumn)))
            self.trajectory = np.ascontiguousarray(arr).view(record_dtype()).reshape(-1)
        if interrupted:
            raise Interrupted("simulation interrupted (Ctrl-C)", None)
        if rc != 0:
            raise error_for(rc, message)
        return self._landing_of(h)  # through h: a close() during the run leaves it to this call

    def _landing_of(self, h):
        t, p, v = C.c_double(), (C.c_double * 3)(), (C.c_double * 3)()
        self._check(lib.chute_sim_get_landing(h, C.byref(t), p, v))
        return Landing(t.value, np.array(p[:]), np.array(v[:]))

    @property
    def landing(self) -> Landing:
        """The landing of the last run: a Landing (time, position, velocity), or StateError before one."""
        return self._landing_of(self._h)

    def set_terrain(self, terrain: Optional[Terrain]) -> None:
        """Lands on a chute.Terrain (library 1.3; shared: it can no longer change), or on the
        constant ground_altitude again (None)."""
        self._call("set_terrain", terrain._h if terrain is not None else None)
        if terrain is not None:
            self._keep = self._keep + list(terrain._keep)  # a function terrain's callback

    def set_geo_origin(self, latitude_deg: float, longitude_deg: float, x0_m: float = 0.0, y0_m: float = 0.0,
                       height_m: float = 0.0) -> None:
        """Places the local point (x0_m, y0_m) at (latitude_deg, longitude_deg) on WGS84 (library
        1.3): the payload's latitude/longitude are then integrated along its track (local east and
        north), and Monte Carlo runs from this simulation fill land_lat_deg, land_lon_deg."""
        self._call("set_geo_origin", float(latitude_deg), float(longitude_deg), float(x0_m), float(y0_m),
                   float(height_m))

    def clear_geo_origin(self) -> None:
        """Removes the geographic origin (library 1.3)."""
        self._call("clear_geo_origin")

    @property
    def geo_origin(self) -> Optional[Tuple[float, float, float, float, float]]:
        """tuple or None: (latitude deg, longitude deg, x0 m, y0 m, height m) of the geographic origin."""
        v = [C.c_double() for _ in range(5)]
        rc = lib.chute_sim_get_geo_origin(self._h, *[C.byref(x) for x in v])
        if rc == 5:  # CHUTE_E_STATE: none is set
            return None
        self._check(rc)
        return tuple(x.value for x in v)

    @property
    def geo_position(self) -> Tuple[float, float]:
        """tuple: (latitude, longitude) deg of the payload now, on its integrated track (library 1.3)."""
        la, lo = C.c_double(), C.c_double()
        self._get("get_geo_position", C.byref(la), C.byref(lo))
        return la.value, lo.value

    @property
    def landing_geo(self) -> Tuple[float, float]:
        """tuple: (latitude, longitude) deg of the last landing on the integrated track (library 1.3)."""
        la, lo = C.c_double(), C.c_double()
        self._get("get_landing_geo", C.byref(la), C.byref(lo))
        return la.value, lo.value

    @property
    def landing_ground(self) -> Tuple[float, Tuple[float, float], float]:
        """(height m, (dh/dx, dh/dy), slope deg) of the ground at the last landing (library 1.3)."""
        z, g, s = C.c_double(), (C.c_double * 2)(), C.c_double()
        self._get("get_landing_ground", C.byref(z), g, C.byref(s))
        return z.value, (g[0], g[1]), s.value


def _borrow(self, ptr, owner, writable=False):
    Handle.__init__(self, ptr, owner=owner, writable=writable)
    return self


Handle._borrow = _borrow
