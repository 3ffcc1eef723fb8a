"""Variance-based sensitivity (sensitivity.h, docs/model.md "Sensitivity", Eqs. S1-S6).

sobol(f_a, f_b, f_ab) and src(x, y) are the library's estimators over arrays (any model);
sobol_study(mc, ...) (also MonteCarlo.sobol) runs the pick-freeze matrices on a Monte Carlo
run's per-group seeds exactly as `chute sensitivity` does (cli/cmd/run_sensitivity.c): matrix A
is the run with seed S, B the run with S_B = S + 0x9E3779B97F4A7C15 (mod 2^64), and AB_g the
run with seed S and group g's seed S_B; rows where a sample of any matrix failed are left out
of every estimate. So on the same config the indices equal those of sensitivity.json.
"""
from __future__ import annotations

import ctypes as C
import math
from dataclasses import dataclass

from typing import TYPE_CHECKING, Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
if TYPE_CHECKING:  # annotations only (postponed): numpy < 1.21 has no numpy.typing
    from numpy.typing import ArrayLike, NDArray

from ._handle import SIZE_MAX, U64_MAX, as_int
from ._lib import decode, dptr, lib
from .enums import Distribution, GustMode, McInput, SampleStatus, TurbulenceModel
from .errors import ChuteError, error_for

if TYPE_CHECKING:
    from .mc import MonteCarlo, Results

#: S_B - S_A of `chute sensitivity` (the 64-bit golden ratio: far from any seed a user picks).
SEED_B_OFFSET = 0x9E3779B97F4A7C15
#: The group name of the random wind (gust zones, perturbation, ensemble member).
GUSTS = "gusts"


@dataclass(frozen=True)
class Sobol:
    """First-order (S, Saltelli 2010) and total (ST, Jansen 1999) Sobol indices with their
    delta-method standard errors: floats for one group, arrays (one per group) for several."""
    S: Union[float, NDArray[np.float64]]
    S_se: Union[float, NDArray[np.float64]]
    ST: Union[float, NDArray[np.float64]]
    ST_se: Union[float, NDArray[np.float64]]


@dataclass(frozen=True)
class Src:
    """Standardised regression coefficients (one per column of x) and R^2 of the linear fit."""
    src: NDArray[np.float64]
    r2: float


def _vec(a: ArrayLike) -> NDArray[np.float64]:
    return np.ascontiguousarray(a, dtype=float).reshape(-1)


def _chk(status: int, what: str) -> None:
    if status != 0:
        raise error_for(status, f"chute_sensitivity_{what}: {decode(lib.chute_status_message(status))}")


def sobol(f_a: ArrayLike, f_b: ArrayLike, f_ab: ArrayLike) -> Sobol:
    """Sobol indices from pick-freeze rows: f_a = f(A), f_b = f(B) (n values each) and f_ab
    = f(AB) with one group taken from B: shape (n,) for one group (floats out) or (k, n) for
    k groups (arrays out). chute.InvalidArgError for n < 2, a non-finite value or a constant
    output (zero variance)."""
    fa, fb = _vec(f_a), _vec(f_b)
    fab = np.ascontiguousarray(f_ab, dtype=float)
    one = fab.ndim == 1
    fab = fab.reshape(1, -1) if one else fab
    if fab.ndim != 2 or fa.size != fb.size or fab.shape[1] != fa.size:
        raise ValueError(f"f_a, f_b and the rows of f_ab differ in length ({fa.size}, {fb.size}, {fab.shape})")
    out = np.empty((4, fab.shape[0]))
    v = [C.c_double() for _ in range(4)]
    for g in range(fab.shape[0]):
        row = np.ascontiguousarray(fab[g])
        _chk(lib.chute_sensitivity_sobol(fa.size, dptr(fa), dptr(fb), dptr(row), *[C.byref(x) for x in v]), "sobol")
        out[:, g] = [x.value for x in v]
    if one:
        return Sobol(float(out[0, 0]), float(out[1, 0]), float(out[2, 0]), float(out[3, 0]))
    return Sobol(out[0], out[1], out[2], out[3])


def src(x: ArrayLike, y: ArrayLike) -> Src:
    """Screening: standardised regression coefficients of y (n) on the columns of x (n, k)
    and R^2 (chute_sensitivity_src; a constant column gets 0)."""
    X = np.ascontiguousarray(x, dtype=float)
    if X.ndim == 1:
        X = X.reshape(-1, 1)
    Y = _vec(y)
    if X.ndim != 2 or X.shape[0] != Y.size:
        raise ValueError(f"x must be (n, k) with n = len(y) = {Y.size}, got shape {X.shape}")
    k = X.shape[1]
    coef, r2 = np.empty(k), C.c_double()
    _chk(lib.chute_sensitivity_src(Y.size, k, dptr(X), k, dptr(Y), dptr(coef), C.byref(r2)), "src")
    return Src(coef, r2.value)


@dataclass(frozen=True)
class OutputIndices:
    """One output of a study: mean and variance over the 2 x rows values of A and B, and the
    indices per group (None when the output is constant, as `chute sensitivity` writes null)."""
    name: str
    mean: float
    variance: float
    indices: Optional[Sobol]  # Sobol of arrays over SobolStudy.groups, or None


@dataclass(frozen=True)
class SobolStudy:
    """The result of sobol_study: groups in the order of `chute sensitivity` (gusts first,
    then the inputs in McInput order); a zero-spread group gets 0 exactly and costs no run."""
    groups: Tuple[str, ...]
    zero_spread: Tuple[bool, ...]
    outputs: Dict[str, OutputIndices]
    samples: int
    rows_used: int
    descents: int
    seed_a: int
    seed_b: int
    target: Tuple[float, ...]

    def __getitem__(self, output: str) -> OutputIndices:
        return self.outputs[output]


def _wind_is_random(mc: MonteCarlo) -> bool:
    """As cli/cmd/run_sensitivity.c: gusts with psi > 0, a perturbation sd > 0 or > 1 ensemble member."""
    w = getattr(mc, "_wind", None)
    if w is not None:
        mode, psi = w.gust[:2]
        if mode != GustMode.NONE and psi > 0:
            return True
        if w.perturbation[0] > 0:
            return True
        if w.turbulence[0] != TurbulenceModel.NONE:
            return True
    return mc.ensemble_size > 1


def _zero_spread(mc: MonteCarlo, inp: Union[McInput, str]) -> bool:
    d, a, b = mc.get_input(inp)
    if d == Distribution.NONE:
        return True
    return not (b > 0) if d == Distribution.NORMAL else not (b > a)


def _plan(mc: MonteCarlo, groups: Optional[Sequence[str]]) -> Tuple[List[str], Tuple[bool, ...]]:
    """(group names, zero_spread flags) in the order of `chute sensitivity`."""
    if groups is None:
        names = ([GUSTS] if _wind_is_random(mc) else []) + [i.libname for i in McInput
                                                            if mc.get_input(i)[0] != Distribution.NONE]
    else:
        names = [GUSTS if g == GUSTS else McInput.parse(g).libname for g in groups]
    return names, tuple(False if g == GUSTS else _zero_spread(mc, g) for g in names)


def _output_fns(outputs: Any, target: Sequence[float]) -> List[Tuple[str, Callable[[Results], Any]]]:
    """[(name, fn(Results) -> array)] of the outputs argument."""
    def miss(r: Results) -> NDArray[np.float64]:
        return np.hypot(r["x_m"] - target[0], r["y_m"] - target[1])

    items = outputs.items() if isinstance(outputs, dict) else [(o, o) for o in outputs]
    out = []
    for name, o in items:
        if callable(o):
            out.append((name, o))
        elif o == "miss":
            out.append((name, miss))
        else:
            out.append((name, lambda r, col=o: r[col]))
    return out


def _mean_var(a: Sequence[float], b: Sequence[float]) -> Tuple[float, float]:
    """Mean and variance of the 2n values, summed in the order of the CLI (bit-identical)."""
    m = 0.0
    for x, y in zip(a, b):
        m += x + y
    cnt = 2.0 * len(a)
    m /= cnt
    v = 0.0
    for x, y in zip(a, b):
        v += (x - m) * (x - m) + (y - m) * (y - m)
    return m, v / (cnt - 1)


def sobol_study(mc: MonteCarlo, outputs: Union[Sequence[str], Dict[str, Union[str, Callable[[Results], ArrayLike]]]] = ("x_m", "y_m", "miss"),
                groups: Optional[Sequence[str]] = None, target: Tuple[float, float] = (0.0, 0.0),
                samples: Optional[int] = None, seed: Optional[int] = None, progress: Any = False) -> SobolStudy:
    """Sobol indices of each output for each group by (k + 2) N descents.

    outputs: names of result columns, "miss" (radial distance from target), or a dict
    {name: column name or fn(Results) -> array}. groups: None for what `chute sensitivity`
    takes (gusts when the wind is random, then every input with a distribution), else a list
    of McInput names and/or "gusts". samples: N rows (default mc.samples); seed: S (default
    mc.seed). The run's seed and group seeds are restored afterwards; a Ctrl-C raises
    chute.Interrupted from the matrix being run, nothing else is returned."""
    seed_a = mc.seed if seed is None else as_int(seed, "seed", 0, U64_MAX)
    seed_b = (seed_a + SEED_B_OFFSET) % (1 << 64)
    names, zero = _plan(mc, groups)
    if all(zero):
        raise ValueError("sobol: nothing is uncertain: no random wind and no input with a spread"
                         if not names else f"sobol: no group of {names} has a spread")
    n = mc.samples if samples is None else as_int(samples, "samples", 0, SIZE_MAX)
    fns = _output_fns(outputs, target)
    saved = (mc.seed, mc.wind_seed, {i: mc.get_input_seed(i) for i in McInput})

    def run(g: Optional[str]) -> Results:
        mc.seed = seed_a if g != "B" else seed_b
        if g == GUSTS:
            mc.wind_seed = seed_b
        elif g not in (None, "B"):
            mc.set_input_seed(g, seed_b)
        try:
            return mc.run(samples=None if samples is None else n, progress=progress)
        finally:
            mc.wind_seed = None
            mc.clear_input_seed()

    try:
        mc.wind_seed = None  # every group from S (the caller's group seeds come back after)
        mc.clear_input_seed()
        mats = [run(None), run("B")] + [None if z else run(g) for g, z in zip(names, zero)]
    finally:
        mc.seed, mc.wind_seed = saved[0], saved[1]
        for i, s in saved[2].items():
            if s is not None:
                mc.set_input_seed(i, s)
    ok = np.ones(n, dtype=bool)
    for r in mats:
        if r is not None:
            ok &= r.status == SampleStatus.OK
    rows = int(ok.sum())
    res = {}
    for name, fn in fns:
        vals = [None if r is None else np.asarray(fn(r), dtype=float)[ok] for r in mats]
        fa, fb = vals[0], vals[1]
        if rows < 2:
            res[name] = OutputIndices(name, math.nan, math.nan, None)
            continue
        mean, var = _mean_var(fa.tolist(), fb.tolist())
        idx = np.zeros((4, len(names)))
        try:
            for g, v in enumerate(vals[2:]):
                if v is not None:
                    s = sobol(fa, fb, v)
                    idx[:, g] = (s.S, s.S_se, s.ST, s.ST_se)
            ind = Sobol(idx[0], idx[1], idx[2], idx[3])
        except ChuteError:  # a constant output (V = 0): no indices, the CLI's null
            ind = None
        res[name] = OutputIndices(name, mean, var, ind)
    nrun = sum(1 for z in zero if not z)
    return SobolStudy(tuple(names), zero, res, n, rows, (nrun + 2) * n, seed_a, seed_b, tuple(target))


@dataclass(frozen=True)
class OutputSrc:
    """One output of src_study: mean and variance (divided by N - 1) over the landed
    samples, src per group (NaN for gusts, which are not regressed on; 0 for a zero-spread
    input) and r2, or src and r2 None when the fit fails (a constant output)."""
    name: str
    mean: float
    variance: float
    src: Optional[NDArray[np.float64]]
    r2: Optional[float]


@dataclass(frozen=True)
class SrcStudy:
    """The result of src_study (`chute sensitivity --method src`): N descents of one run."""
    groups: Tuple[str, ...]
    zero_spread: Tuple[bool, ...]
    outputs: Dict[str, OutputSrc]
    samples: int
    rows_used: int
    seed: int
    target: Tuple[float, ...]

    def __getitem__(self, output: str) -> OutputSrc:
        return self.outputs[output]


def src_study(mc: MonteCarlo, outputs: Union[Sequence[str], Dict[str, Union[str, Callable[[Results], ArrayLike]]]] = ("x_m", "y_m", "miss"),
              groups: Optional[Sequence[str]] = None, target: Tuple[float, float] = (0.0, 0.0),
                samples: Optional[int] = None, seed: Optional[int] = None, progress: Any = False) -> SrcStudy:
    """Screening as `chute sensitivity --method src`: one run (seed S), each output regressed
    on the drawn values of the inputs with a spread (chute_mc_sample_inputs), standardised.
    The gusts have no single value per sample: their share is inside 1 - r2. Arguments as
    sobol_study; the run's seed and group seeds are restored afterwards."""
    names, zero = _plan(mc, groups)
    seed_a = mc.seed if seed is None else as_int(seed, "seed", 0, U64_MAX)
    n = mc.samples if samples is None else as_int(samples, "samples", 0, SIZE_MAX)
    saved = (mc.seed, mc.wind_seed, {i: mc.get_input_seed(i) for i in McInput})
    try:
        mc.seed, mc.wind_seed = seed_a, None
        mc.clear_input_seed()
        r = mc.run(samples=None if samples is None else n, progress=progress)
    finally:
        mc.seed, mc.wind_seed = saved[0], saved[1]
        for i, sd in saved[2].items():
            if sd is not None:
                mc.set_input_seed(i, sd)
    ok = np.flatnonzero(r.status == SampleStatus.OK)
    cols = [g for g, (name, z) in enumerate(zip(names, zero)) if name != GUSTS and not z]
    X = np.empty((ok.size, len(cols)))
    for row, i in enumerate(ok):
        v = mc.sample_inputs(int(i))
        X[row] = [v[names[c]] for c in cols]
    res = {}
    for name, fn in _output_fns(outputs, target):
        y = np.asarray(fn(r), dtype=float)[ok]
        if ok.size < 2:
            res[name] = OutputSrc(name, math.nan, math.nan, None, None)
            continue
        m = 0.0
        for v in y.tolist():
            m += v
        m /= ok.size
        var = 0.0
        for v in y.tolist():
            var += (v - m) * (v - m)
        var /= ok.size - 1
        coef, r2 = None, None
        if cols:
            try:
                fit = src(X, y)
                coef = np.array([math.nan if g == GUSTS else 0.0 for g in names])
                coef[cols] = fit.src
                r2 = fit.r2
            except ChuteError:  # constant output or collinear inputs: none, as the CLI's null
                pass
        res[name] = OutputSrc(name, m, var, coef, r2)
    return SrcStudy(tuple(names), zero, res, n, int(ok.size), seed_a, tuple(target))
