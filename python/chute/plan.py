"""Planning (plan.h): P(in a drop zone) with its Wilson interval, the computed air release
point (CARP) and the release window, and the convergence criterion of MonteCarlo.run(until=).

Every number comes from the library functions the ``chute`` tool uses, so a computation here
gives the tool's bits for the same landings.
"""
from __future__ import annotations

import ctypes as C
import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Callable, Dict, Optional, Sequence, Tuple

import numpy as np

from ._lib import DP, cdll, decode, dptr, errbuf, lib
from .errors import check, error_for

__all__ = ["ZoneProbability", "CarpSolution", "fraction_in_zone", "carp", "Until"]

ZONE_ANY = C.c_size_t(-1).value  # CHUTE_ZONE_ANY


class _CZone(C.Structure):
    _fields_ = [("n", C.c_size_t), ("x", DP), ("y", DP)]


class _CZoneP(C.Structure):
    _fields_ = [("inside", C.c_size_t), ("n", C.c_size_t), ("p", C.c_double), ("lo", C.c_double),
                ("hi", C.c_double)]


class _CWindow(C.Structure):
    _fields_ = [("struct_size", C.c_size_t), ("npoints", C.c_size_t), ("best", C.c_size_t),
                ("have_window", C.c_int), ("lo", C.c_size_t), ("hi", C.c_size_t), ("clipped", C.c_int)]


def _declare(name, *argtypes):
    f = getattr(cdll, name)
    f.restype, f.argtypes = C.c_int, list(argtypes)
    return f


_zp = C.POINTER(_CZoneP)
_probability = _declare("chute_zone_probability", C.POINTER(_CZone), C.c_size_t, C.c_size_t, C.c_size_t, DP, DP,
                        C.c_double, C.c_double, C.c_double, _zp)
_grid_points = _declare("chute_carp_grid_points", C.c_double, C.c_double, C.POINTER(C.c_size_t))
_window = _declare("chute_carp_window_compute", C.POINTER(_CZone), C.c_size_t, DP, DP, DP, C.c_double, C.c_double,
                   C.c_double, C.c_double, C.c_size_t, DP, _zp, C.POINTER(_CWindow))
_track = _declare("chute_carp_track", C.c_double, DP)
_next = _declare("chute_carp_next_release", DP, DP, DP, DP)
_RUN_FN = C.CFUNCTYPE(C.c_int, C.c_void_p, C.c_size_t, DP, DP)
_solve = _declare("chute_carp_solve", _RUN_FN, C.c_void_p, DP, DP, C.c_int, C.c_double, C.c_size_t,
                  C.POINTER(C.c_size_t), C.POINTER(C.c_int), DP)


def _chk(status, what):
    """The handle-free planning functions have no message: the status's own description."""
    if status != 0:
        raise error_for(status, f"{what}: {decode(lib.chute_status_message(status))}")


@dataclass(frozen=True)
class ZoneProbability:
    """P(in zone): ``inside`` of ``n`` landed, ``p = inside / n`` and its Wilson score
    interval ``[lo, hi]`` at ``confidence`` (docs/model.md, Eq. 40). NaN for n = 0."""
    inside: int
    n: int
    p: float
    lo: float
    hi: float
    confidence: float


def _zones(zones):
    """A list of (n, 2) vertex arrays (m) -> the C array and the numpy arrays it points into."""
    try:  # one polygon (an (n, 2) array or nested list), or several of the same size
        a = np.asarray(zones, dtype=float)
        if a.ndim == 2:
            zones = [a]
    except ValueError:  # a ragged list: several polygons
        pass
    keep, arr = [], (_CZone * len(zones))()
    for i, v in enumerate(zones):
        v = np.asarray(v, dtype=float)
        if v.ndim != 2 or v.shape[1] != 2 or v.shape[0] < 3:
            raise ValueError(f"zone {i}: expected an (n, 2) array of n >= 3 vertices in m, got shape {v.shape}")
        x, y = np.ascontiguousarray(v[:, 0]), np.ascontiguousarray(v[:, 1])
        keep += [x, y]
        arr[i] = _CZone(v.shape[0], dptr(x), dptr(y))
    return arr, keep


def _zp_of(q, confidence):
    return ZoneProbability(int(q.inside), int(q.n), q.p, q.lo, q.hi, confidence)


def fraction_in_zone(x: Any, y: Any, zones: Any, zone: Optional[int] = 0, confidence: float = 0.95,
                     shift: Tuple[float, float] = (0.0, 0.0)) -> ZoneProbability:
    """P(in zone) of the points (x, y) moved by ``shift``.

    Parameters
    ----------
    x, y : array_like
        Landing points, m (x east, y north); failed samples left out.
    zones : array_like or list of array_like
        One (n, 2) array of a polygon's vertices in local metres, or a list of them.
    zone : int or None
        The zone's index in ``zones``; None for P(in any of them) (their union).
    confidence : float
        Two-sided confidence of the Wilson interval, in (0, 1).
    shift : (float, float)
        A rigid shift of the points (a release moved along the track).

    Returns
    -------
    ZoneProbability
    """
    x = np.ascontiguousarray(x, dtype=float).reshape(-1)
    y = np.ascontiguousarray(y, dtype=float).reshape(-1)
    if x.size != y.size:
        raise ValueError(f"x and y differ in length ({x.size} and {y.size})")
    arr, keep = _zones(zones)
    q = _CZoneP()
    which = ZONE_ANY if zone is None else int(zone)
    _chk(_probability(arr, len(arr), which, x.size, dptr(x), dptr(y), float(shift[0]), float(shift[1]),
                      float(confidence), C.byref(q)), "chute_zone_probability")
    del keep
    return _zp_of(q, confidence)


class Until:
    """A stop-on-convergence criterion (chute_until): ``se(STAT) < target``.

    Parameters
    ----------
    criterion : str
        "se(STAT) < VALUE [m]" (or "<="), STAT one of mean, mean_x, mean_y, std, std_x,
        std_y, cep, cep_target, p_zone, p_any, as ``chute mc --until`` takes it.
    target_point : (float, float)
        The point cep_target is about, m.
    zones : list of array_like, optional
        The drop zones of p_zone / p_any ((n, 2) vertex arrays, m).
    zone : int or None
        The zone p_zone means (None: any zone).
    """

    def __init__(self, criterion: str, target_point: Tuple[float, float] = (0.0, 0.0), zones: Any = None,
                 zone: Optional[int] = 0) -> None:
        out, err = C.c_void_p(), errbuf()
        check(lib.chute_until_create(C.byref(out), err, len(err)), lambda: decode(err.value))
        self._h = out.value
        self._do(lib.chute_until_parse(self._h, criterion.encode()))
        self._do(lib.chute_until_set_target_point(self._h, float(target_point[0]), float(target_point[1])))
        if zones is not None:
            arr, keep = _zones(zones)
            self._do(lib.chute_until_set_zones(self._h, C.cast(arr, C.c_void_p), len(arr),
                                               ZONE_ANY if zone is None else int(zone)))
            del keep  # the library copied the vertices

    def _do(self, rc):
        if rc != 0:
            raise error_for(rc, decode(lib.chute_until_last_error(self._h)))

    def __del__(self):
        h, self._h = getattr(self, "_h", None), None
        if h:
            lib.chute_until_destroy(h)

    def __str__(self) -> str:
        b = C.create_string_buffer(256)
        self._do(lib.chute_until_describe(self._h, b, len(b)))
        return decode(b.value)

    def outcome(self) -> Dict[str, Any]:
        """The last run's outcome: dict of met, samples (the final N), value, se,
        previous_samples, previous_se, blocks."""
        met, n, prev, blocks = C.c_int(), C.c_size_t(), C.c_size_t(), C.c_size_t()
        v, se, pse = C.c_double(), C.c_double(), C.c_double()
        self._do(lib.chute_until_get_outcome(self._h, C.byref(met), C.byref(n), C.byref(v), C.byref(se)))
        self._do(lib.chute_until_get_previous(self._h, C.byref(prev), C.byref(pse), C.byref(blocks)))
        return {"met": bool(met.value), "samples": n.value, "value": v.value, "se": se.value,
                "previous_samples": prev.value, "previous_se": pse.value, "blocks": blocks.value}


@dataclass
class CarpSolution:
    """The CARP and the release window (what ``chute carp`` writes to carp.json / carp.csv).

    ``carp``: the release point (x, y), m; ``carp_mean``: the one putting the mean landing on
    the aim point (equal to ``carp`` unless aim="max_p"); ``iterations``: a list of dicts
    (release, mean, se, residual_m) of the runs; ``converged``; ``results``: the last run's
    Results; with a zone: ``offsets_m`` (along track, from ``carp``), ``p`` (a list of
    ZoneProbability), ``best`` (index), ``window`` ((start, end) offsets, m, or None),
    ``clipped``."""
    carp: np.ndarray
    carp_mean: np.ndarray
    u: np.ndarray
    iterations: list
    converged: bool
    results: object
    offsets_m: np.ndarray = None
    p: list = None
    best: int = None
    window: tuple = None
    clipped: bool = False


def carp(run_at: Callable[[Tuple[float, float]], Any], aim: Tuple[float, float], heading_deg: float, zone: Any = None,
         release: Tuple[float, float] = (0.0, 0.0), threshold: float = 0.8, half_length_m: float = 500.0,
         step_m: float = 5.0, tolerance_m: float = 1.0, max_iterations: int = 10, rigid: bool = True,
         aim_max_p: bool = False, confidence: float = 0.95) -> CarpSolution:
    """The computed air release point along a track and the release window (docs/model.md,
    Eqs. 41-42), by the fixed point of ``chute carp``.

    Parameters
    ----------
    run_at : callable
        ``run_at(release_xy) -> Results``: a Monte Carlo run released at that point (and
        moving along the track), e.g. a Config with ``release.position_m`` set.
    aim : (float, float)
        The point the mean landing is put on, m.
    heading_deg : float
        The track, degrees clockwise from north.
    zone : array_like, optional
        The drop zone's (n, 2) vertices, m: with it, P(in zone) along the track and the window.
    release : (float, float)
        Where the first run releases.
    threshold : float
        The P(in zone) the window needs.
    half_length_m, step_m : float
        The along-track grid of offsets, -half .. half by step.
    tolerance_m : float
        Converged when the mean lands this close to the aim point.
    max_iterations : int
        Most runs.
    rigid : bool
        The wind depends only on altitude (the cloud moves rigidly with the release): stop
        after the check run.
    aim_max_p : bool
        Report the highest-P point along the track instead (``carp.aim: max_p``).
    confidence : float
        Of the Wilson intervals.

    Returns
    -------
    CarpSolution
    """
    u = (C.c_double * 2)()
    _chk(_track(float(heading_deg), u), "chute_carp_track")
    aim_c = (C.c_double * 2)(float(aim[0]), float(aim[1]))
    p0 = (C.c_double * 2)(float(release[0]), float(release[1]))
    iters, last, failure = [], [None], []

    def one_run(user, k, rel, mean):  # the library's fixed point calls this for each run
        try:
            res = run_at((rel[0], rel[1]))
            s = res.summary()
            last[0] = res
            iters.append({"release": np.array([rel[0], rel[1]]), "mean": s.mean.copy(), "se": s.se_mean.copy(),
                          "residual_m": math.hypot(aim_c[0] - s.mean[0], aim_c[1] - s.mean[1])})
            mean[0], mean[1] = s.mean[0], s.mean[1]
            return 0
        except BaseException as e:  # stops the solve; raised below
            failure.append(e)
            return 1

    cm, nruns, conv = (C.c_double * 2)(), C.c_size_t(), C.c_int()
    rc = _solve(_RUN_FN(one_run), None, p0, aim_c, int(bool(rigid)), float(tolerance_m), int(max_iterations),
                C.byref(nruns), C.byref(conv), cm)
    if failure:
        raise failure[0]
    _chk(rc, "chute_carp_solve")
    converged, last = bool(conv.value), last[0]
    fin = iters[-1]
    sol = CarpSolution(np.array(cm[:]), np.array(cm[:]), np.array(u[:]), iters, converged, last)
    if zone is not None:
        shift = (cm[0] - fin["release"][0], cm[1] - fin["release"][1])
        x, y = last.x + shift[0], last.y + shift[1]
        np_ = C.c_size_t()
        _chk(_grid_points(float(half_length_m), float(step_m), C.byref(np_)), "chute_carp_grid_points")
        offs = np.zeros(np_.value)
        ps = (_CZoneP * np_.value)()
        w = _CWindow()
        w.struct_size = C.sizeof(_CWindow)
        arr, keep = _zones([zone])
        x, y = np.ascontiguousarray(x), np.ascontiguousarray(y)
        _chk(_window(arr, x.size, dptr(x), dptr(y), u, float(half_length_m), float(step_m), float(threshold),
                     float(confidence), np_.value, dptr(offs), ps, C.byref(w)), "chute_carp_window_compute")
        best_offset = offs[w.best] if aim_max_p else 0.0
        if aim_max_p:
            sol.carp = np.array([cm[0] + best_offset * u[0], cm[1] + best_offset * u[1]])
        sol.offsets_m = offs - best_offset
        sol.p = [_zp_of(ps[j], confidence) for j in range(w.npoints)]
        sol.best = int(w.best)
        sol.window = (sol.offsets_m[w.lo], sol.offsets_m[w.hi]) if w.have_window else None
        sol.clipped = bool(w.clipped)
    return sol
