"""Statistics of landing points (stats.h) with numpy arrays in and dataclasses out."""
from __future__ import annotations

import ctypes as C
from dataclasses import dataclass

from typing import TYPE_CHECKING, Any, Dict, Optional, Sequence, Tuple

import numpy as np
if TYPE_CHECKING:  # annotations only (postponed): numpy < 1.21 has no numpy.typing
    from numpy.typing import ArrayLike, NDArray

from ._lib import DP, cdll, decode, dptr, lib
from .errors import error_for


class _CSummary(C.Structure):
    # chute_stats_summary of stats.h (extensible: the library fills what struct_size covers).
    _fields_ = [("struct_size", C.c_size_t), ("n", C.c_size_t), ("mean", C.c_double * 2),
                ("std", C.c_double * 2), ("cov", C.c_double * 3), ("se_mean", C.c_double * 2),
                ("se_std", C.c_double * 2), ("cep_mean", C.c_double), ("cep_target", C.c_double),
                ("se_cep_mean", C.c_double), ("se_cep_target", C.c_double), ("target", C.c_double * 2)]


_summarize = cdll.chute_stats_summarize
_summarize.restype = C.c_int
_summarize.argtypes = [C.c_size_t, DP, DP, DP, C.POINTER(_CSummary)]


@dataclass(frozen=True)
class Summary:
    """chute_stats_summarize of a point set: means, spread, CEPs and their standard errors."""
    n: int
    mean: NDArray[np.float64]       # (x, y)
    std: NDArray[np.float64]        # sample standard deviations
    cov: NDArray[np.float64]        # 2x2 sample covariance
    se_mean: NDArray[np.float64]
    se_std: NDArray[np.float64]
    cep_mean: float        # median radial distance about the mean
    cep_target: float      # ... about the target
    se_cep_mean: float
    se_cep_target: float
    target: NDArray[np.float64]


@dataclass(frozen=True)
class Ellipse:
    """Confidence ellipse of probability p: semi-axes (m) and major-axis angle from +x (rad)."""
    p: float
    semi_major: float
    semi_minor: float
    angle: float


def _xy(x: ArrayLike, y: ArrayLike) -> Tuple[NDArray[np.float64], NDArray[np.float64]]:
    x = np.ascontiguousarray(x, dtype=float).reshape(-1)
    y = np.ascontiguousarray(y, dtype=float).reshape(-1)
    if x.size != y.size:
        raise ValueError(f"x and y differ in length ({x.size} and {y.size})")
    return x, y


def _chk(status: int, what: str) -> None:
    """stats.h has no message buffer: the error is the status's own description."""
    if status != 0:
        raise error_for(status, f"chute_stats_{what}: {decode(lib.chute_status_message(status))}")


def summarize(x: ArrayLike, y: ArrayLike, target: Optional[Sequence[float]] = None) -> Summary:
    """Summary of the points (x, y): means, spread, the CEPs about the mean and about the target
    (x, y) when one is given, with their standard errors (chute_stats_summarize)."""
    x, y = _xy(x, y)
    s = _CSummary()
    s.struct_size = C.sizeof(_CSummary)
    t = (C.c_double * 2)(*target) if target is not None else None
    _chk(_summarize(x.size, dptr(x), dptr(y), t, C.byref(s)), "summarize")
    c = s.cov
    return Summary(int(s.n), np.array(s.mean[:]), np.array(s.std[:]), np.array([[c[0], c[1]], [c[1], c[2]]]),
                   np.array(s.se_mean[:]), np.array(s.se_std[:]), s.cep_mean, s.cep_target, s.se_cep_mean,
                   s.se_cep_target, np.array(s.target[:]))


def mean_cov(x: ArrayLike, y: ArrayLike) -> Tuple[NDArray[np.float64], NDArray[np.float64]]:
    """(mean (2,), covariance (2, 2))."""
    x, y = _xy(x, y)
    m, c = (C.c_double * 2)(), (C.c_double * 3)()
    _chk(lib.chute_stats_mean_cov(x.size, dptr(x), dptr(y), m, c), "mean_cov")
    return np.array(m[:]), np.array([[c[0], c[1]], [c[1], c[2]]])


def cep(x: ArrayLike, y: ArrayLike, center: Sequence[float] = (0.0, 0.0)) -> Tuple[float, float]:
    """(median radius about center, its standard error)."""
    x, y = _xy(x, y)
    r, se = C.c_double(), C.c_double()
    _chk(lib.chute_stats_cep(x.size, dptr(x), dptr(y), float(center[0]), float(center[1]), C.byref(r),
                              C.byref(se)), "cep")
    return r.value, se.value


def ellipse(cov: ArrayLike, p: float = 0.95) -> Ellipse:
    """The confidence ellipse of probability p of a bivariate normal of covariance cov (2x2, or
    its three entries xx, xy, yy), chute_stats_ellipse."""
    cv = np.asarray(cov, dtype=float)
    c3 = (C.c_double * 3)(cv[0, 0], cv[0, 1], cv[1, 1]) if cv.shape == (2, 2) else (C.c_double * 3)(*cv)
    a, b, th = C.c_double(), C.c_double(), C.c_double()
    _chk(lib.chute_stats_ellipse(c3, float(p), C.byref(a), C.byref(b), C.byref(th)), "ellipse")
    return Ellipse(float(p), a.value, b.value, th.value)


def convergence(x: ArrayLike, y: ArrayLike, counts: Optional[ArrayLike] = None) -> Dict[str, NDArray[Any]]:
    """Running mean and std after counts[k] points (default: ~50 log-spaced counts)."""
    x, y = _xy(x, y)
    if counts is None:
        counts = np.unique(np.geomspace(2, x.size, min(50, max(x.size - 1, 1))).astype(np.uint64))
    cnt = np.ascontiguousarray(counts, dtype=np.uintp)
    outs = [np.empty(cnt.size) for _ in range(4)]
    _chk(lib.chute_stats_convergence(x.size, dptr(x), dptr(y), cnt.size, cnt.ctypes.data_as(C.POINTER(C.c_size_t)),
                                      *[dptr(o) for o in outs]), "convergence")
    return {"count": cnt.astype(np.int64), "mean_x": outs[0], "mean_y": outs[1], "std_x": outs[2], "std_y": outs[3]}


def fraction_in_circle(x: ArrayLike, y: ArrayLike, center: Sequence[float], radius: float) -> Tuple[float, float, float]:
    """(fraction inside, 95 % Wilson lo, hi)."""
    x, y = _xy(x, y)
    f, lo, hi = C.c_double(), C.c_double(), C.c_double()
    _chk(lib.chute_stats_fraction_in_circle(x.size, dptr(x), dptr(y), float(center[0]), float(center[1]),
                                             float(radius), C.byref(f), C.byref(lo), C.byref(hi)),
          "fraction_in_circle")
    return f.value, lo.value, hi.value


def fraction_in_polygon(x: ArrayLike, y: ArrayLike, vertices: ArrayLike) -> Tuple[float, float, float]:
    """(fraction of the points inside the polygon (nv, 2), 95 % Wilson lo, hi); even-odd rule."""
    x, y = _xy(x, y)
    v = np.asarray(vertices, dtype=float)
    vx, vy = np.ascontiguousarray(v[:, 0]), np.ascontiguousarray(v[:, 1])
    f, lo, hi = C.c_double(), C.c_double(), C.c_double()
    _chk(lib.chute_stats_fraction_in_polygon(x.size, dptr(x), dptr(y), vx.size, dptr(vx), dptr(vy), C.byref(f),
                                              C.byref(lo), C.byref(hi)), "fraction_in_polygon")
    return f.value, lo.value, hi.value


# --- 1.2: proportion intervals and polygons (stats.h)
def proportion_interval(k: int, n: int, confidence: float = 0.95) -> Tuple[float, float]:
    """Wilson score interval (lo, hi) of the proportion k / n at a two-sided confidence
    (docs/model.md, Eq. 40)."""
    from ._handle import SIZE_MAX, as_int
    lo, hi = C.c_double(), C.c_double()
    k, n = as_int(k, "proportion_interval: k", 0, SIZE_MAX), as_int(n, "proportion_interval: n", 0, SIZE_MAX)
    _chk(lib.chute_stats_proportion_interval(k, n, float(confidence), C.byref(lo), C.byref(hi)),
         "proportion_interval")
    return lo.value, hi.value


def _polygon(vertices: ArrayLike) -> Tuple[NDArray[np.float64], NDArray[np.float64]]:
    v = np.asarray(vertices, dtype=float)
    if v.ndim != 2 or v.shape[1] != 2:
        raise ValueError(f"vertices must be an (nv, 2) array of (x, y), got shape {v.shape}")
    return np.ascontiguousarray(v[:, 0]), np.ascontiguousarray(v[:, 1])


def count_in_polygon(x: ArrayLike, y: ArrayLike, vertices: ArrayLike, shift: Sequence[float] = (0.0, 0.0)) -> int:
    """Number of points (x + dx, y + dy) inside the polygon (even-odd rule, as
    fraction_in_polygon); shift moves the point set without copying it."""
    x, y = _xy(x, y)
    vx, vy = _polygon(vertices)
    cnt = C.c_size_t()
    _chk(lib.chute_stats_count_in_polygon(x.size, dptr(x), dptr(y), vx.size, dptr(vx), dptr(vy), float(shift[0]),
                                           float(shift[1]), C.byref(cnt)), "count_in_polygon")
    return cnt.value


def polygon_area(vertices: ArrayLike) -> float:
    """Signed area (positive counter-clockwise, x east, y north)."""
    vx, vy = _polygon(vertices)
    a = C.c_double()
    _chk(lib.chute_stats_polygon_area(vx.size, dptr(vx), dptr(vy), C.byref(a), None), "polygon_area")
    return a.value


def polygon_centroid(vertices: ArrayLike) -> NDArray[np.float64]:
    """Centroid (2,) of a polygon of nonzero area (chute.InvalidArgError for zero area)."""
    vx, vy = _polygon(vertices)
    c = (C.c_double * 2)()
    _chk(lib.chute_stats_polygon_area(vx.size, dptr(vx), dptr(vy), None, c), "polygon_area")
    return np.array(c[:])
