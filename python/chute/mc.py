"""The Monte Carlo driver (mc.h): MonteCarlo and its Results.

Results are filled zero-copy: before a run every library result column and the status
column are bound (chute_mc_bind_column / chute_mc_bind_status) to the fields of one numpy
structured array, so the workers write straight into the array the caller gets. The
bindings are removed when the run returns, so the library never holds a pointer into
memory Python may free.
"""
from __future__ import annotations

import ctypes as C
import sys
import time

from typing import TYPE_CHECKING, Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
if TYPE_CHECKING:  # annotations only (postponed): numpy < 1.21 has no numpy.typing
    from numpy.typing import ArrayLike, NDArray

from ._handle import SIZE_MAX, U64_MAX, Handle, as_int, dprop, iprop, typed, types_in_docs, using
from ._lib import MC_PROGRESS_FN, decode, dptr, errbuf, lib
from ._run import run_interruptible
from .enums import Distribution, McColumn, McInput, SampleStatus, Status
from .errors import check, error_for
from .sim import Interrupted, Sim

if TYPE_CHECKING:
    import pandas
    import xarray
    from .components import Profile, Wind
    from .sensitivity import SobolStudy, SrcStudy
    from .plan import Until, ZoneProbability
    from .stats import Summary


def _optional(module: str, what: str, debian: str) -> Any:
    """Imports an optional module, or ImportError saying what needs it and how to get it."""
    import importlib
    try:
        return importlib.import_module(module)
    except ImportError as e:
        raise ImportError(f"{what} needs {module}, which is not installed (Debian: apt-get install {debian}; "
                          f"pip: pip install {module}): {e}") from None


# Unit suffixes of the library's column and input names ("x_m", "impact_speed_m_s", ...),
# longest first, as they are written (UDUNITS spellings).
_UNITS = (("_m_s", "m/s"), ("_m2", "m^2"), ("_kg", "kg"), ("_deg", "degree"), ("_Pa", "Pa"), ("_N", "N"),
          ("_s", "s"), ("_m", "m"), ("_K", "K"))


def _unit_of(name: str) -> Optional[str]:
    for suffix, unit in _UNITS:
        if name.endswith(suffix):
            return unit
    return None


def result_dtype() -> np.dtype[Any]:
    """One float64 field per library result column (library names), then int32 "status";
    aligned, so that each field is a strided column of float64 (int32) elements."""
    fields = [(c.libname, np.float64) for c in McColumn] + [("status", np.int32)]
    dt = np.dtype(fields, align=True)
    assert dt.itemsize % 8 == 0
    return dt


@types_in_docs
class Results:
    """Per-sample results of a run: ``data`` is the structured array (one row per sample).

    results["x_m"] is a column (a view), results.ok the mask of samples that landed,
    results.status the SampleStatus codes. ``cancelled`` is true when the run stopped early
    (progress callback or Ctrl-C); the samples not run have status NOT_RUN and NaNs."""

    def __init__(self, data: NDArray[Any], first: int = 0, cancelled: bool = False, interrupted: bool = False) -> None:
        self.data = data
        self.first = first
        self.cancelled = cancelled
        self.interrupted = interrupted
        self.until = None  # a run(until=...): its outcome (dict)

    def __len__(self) -> int:
        return len(self.data)

    def __getitem__(self, name: str) -> NDArray[Any]:
        return self.data[name]

    @property
    def columns(self) -> List[str]:
        """The result column names, in order (every McColumn by library name, then status)."""
        return list(self.data.dtype.names)

    @property
    def status(self) -> NDArray[np.int32]:
        """The SampleStatus code of each sample (int32 array)."""
        return self.data["status"]

    @property
    def ok(self) -> NDArray[np.bool_]:
        """Boolean mask of the samples that landed."""
        return self.data["status"] == SampleStatus.OK

    @property
    def finished(self) -> int:
        """How many samples ran (status other than NOT_RUN)."""
        return int(np.count_nonzero(self.data["status"] != SampleStatus.NOT_RUN))

    @property
    def x(self) -> NDArray[np.float64]:
        """Landing x (east, m) of the samples that landed."""
        return self.data["x_m"][self.ok]

    @property
    def y(self) -> NDArray[np.float64]:
        """Landing y (north, m) of the samples that landed."""
        return self.data["y_m"][self.ok]

    def counts(self) -> Dict[str, int]:
        """Samples per status, by the library's status names."""
        return {s.libname: int(np.count_nonzero(self.data["status"] == s)) for s in SampleStatus}

    def as_dict(self) -> Dict[str, NDArray[Any]]:
        """Dict of column arrays (views of data)."""
        return {n: self.data[n] for n in self.data.dtype.names}

    def _drawn_inputs(self, mc: MonteCarlo) -> Dict[str, NDArray[np.float64]]:
        """{input name: values of the samples} of the inputs mc varies (MonteCarlo.sample_inputs)."""
        varied = list(mc.inputs)
        drawn = {name: np.empty(len(self.data)) for name in varied}
        for k in range(len(self.data)):
            v = mc.sample_inputs(self.first + k)
            for name in varied:
                drawn[name][k] = v[name]
        return drawn

    def to_pandas(self, mc: Optional[MonteCarlo] = None) -> pandas.DataFrame:
        """The results as a pandas DataFrame, one row per sample, indexed by sample number.

        Parameters
        ----------
        mc : MonteCarlo, optional
            The run these results came from: its varied uncertain inputs are added as
            columns ``input.<name>`` with the value each sample drew (MonteCarlo.sample_inputs).

        Returns
        -------
        pandas.DataFrame
            Every result column as it is (NaN where a sample did not land), ``status`` as a
            categorical of the library's status names ("ok", "diverged", ...).

        Raises
        ------
        ImportError
            pandas is not installed.
        """
        pd = _optional("pandas", "Results.to_pandas", "python3-pandas")
        index = pd.RangeIndex(self.first, self.first + len(self.data), name="sample")
        cols = {}
        names = [s.libname for s in sorted(SampleStatus, key=int)]
        for n in self.data.dtype.names:
            if n == "status":
                codes = np.asarray(self.data["status"], dtype=np.int64)
                cols[n] = pd.Categorical.from_codes(codes, categories=names)
            else:
                cols[n] = np.array(self.data[n])
        if mc is not None:
            for name, values in self._drawn_inputs(mc).items():
                cols["input." + name] = values
        return pd.DataFrame(cols, index=index)

    def to_xarray(self, mc: Optional[MonteCarlo] = None) -> xarray.Dataset:
        """The results as an xarray Dataset along the dimension ``sample``.

        Parameters
        ----------
        mc : MonteCarlo, optional
            The run these results came from: each varied uncertain input becomes a variable
            ``input.<name>`` with the value each sample drew, its distribution in the
            variable's attributes (``distribution``, ``a``, ``b``).

        Returns
        -------
        xarray.Dataset
            Coordinate ``sample`` (the sample numbers, ``first`` on); one float64 variable
            per result column (NaN where a sample did not land) with its unit in
            ``attrs["units"]`` where the name ends in one; ``status`` as the library's status
            names ("ok", "diverged", ...) and ``status_code`` as the SampleStatus codes with
            the CF attributes ``flag_values`` / ``flag_meanings``; Dataset attributes
            ``first``, ``cancelled`` (0/1) and ``library_version``. Written as it is by
            ``to_netcdf``.

        Raises
        ------
        ImportError
            xarray is not installed.
        """
        xr = _optional("xarray", "Results.to_xarray", "python3-xarray")
        from ._lib import lib as _f, decode as _d
        sample = np.arange(self.first, self.first + len(self.data), dtype=np.int64)
        statuses = sorted(SampleStatus, key=int)
        codes = np.asarray(self.data["status"], dtype=np.int32)
        names = np.array([s.libname for s in statuses])
        data_vars = {}
        for n in self.data.dtype.names:
            if n == "status":
                continue
            unit = _unit_of(n)
            data_vars[n] = ("sample", np.array(self.data[n]), {"units": unit} if unit else {})
        data_vars["status"] = ("sample", names[codes], {"long_name": "what became of the sample"})
        data_vars["status_code"] = ("sample", codes, {
            "long_name": "SampleStatus code", "flag_values": np.array([int(s) for s in statuses], dtype=np.int32),
            "flag_meanings": " ".join(s.libname for s in statuses)})
        if mc is not None:
            for name, values in self._drawn_inputs(mc).items():
                dist, a, b = mc.get_input(name)
                attrs = {"distribution": dist.name.lower(), "a": a, "b": b}
                unit = _unit_of(name)
                if unit:
                    attrs["units"] = unit
                data_vars["input." + name] = ("sample", values, attrs)
        return xr.Dataset(data_vars, coords={"sample": sample},
                          attrs={"first": int(self.first), "cancelled": int(bool(self.cancelled)),
                                 "library_version": _d(_f.chute_version())})

    def summary(self, target: Optional[ArrayLike] = None) -> Summary:
        """chute.stats.summarize of the landed samples."""
        from .stats import summarize
        return summarize(self.x, self.y, target)

    def __repr__(self):
        return f"<chute.Results {len(self)} samples, {int(self.ok.sum())} ok, cancelled={self.cancelled}>"


class _TextBar:
    """A one-line progress bar on stderr."""

    def __init__(self, stream):
        self.stream = stream
        self.t0 = time.monotonic()

    def __call__(self, done, total):
        frac = done / total if total else 1.0
        n = int(30 * frac)
        el = time.monotonic() - self.t0
        self.stream.write(f"\r[{'#' * n}{'.' * (30 - n)}] {done}/{total} {el:5.1f} s")
        if done >= total:
            self.stream.write("\n")
        self.stream.flush()


class MonteCarlo(Handle):
    """A Monte Carlo run on copies of a base Sim and a wind sampler (mean wind + gusts).

    MonteCarlo(sim, wind=None); settings are properties (samples, seed, threads, step,
    time_limit, auto_step, retries); inputs vary by set_input; run() returns Results."""
    _kind = "mc"

    def __init__(self, sim: Sim, wind: Optional[Wind] = None) -> None:
        out, err = C.c_void_p(), errbuf()
        with using(sim, wind) as (s, w):
            check(lib.chute_mc_create(s, w, C.byref(out), err, len(err)), lambda: decode(err.value))
        Handle.__init__(self, out.value)
        self._keep = list(sim._keep) + (list(wind._keep) if wind is not None else [])
        self._wind = wind  # for sobol(): is the wind random (a "gusts" group)?
        self.results = None

    samples = property(typed(lambda self: self._z("get_samples"), "int"),
                       typed(lambda self, v: self._call("set_samples", as_int(v, "MonteCarlo.samples", 0, SIZE_MAX)),
                             "None", v="int"),
                       doc="sample count (an integer; 2.7 or -1 is refused)")
    threads = iprop("threads", doc="worker threads (0 = online processors)")
    step = dprop("step", "integration step, s")
    time_limit = dprop("time_limit", "s")
    auto_step = iprop("auto_step", bool, "each sample at the estimated stable step (step auto), retried at half steps when it fails")
    retries = iprop("retries", int, "how many halvings of the step a failed sample may retry")

    def _z(self, name):
        v = C.c_size_t()
        self._get(name, C.byref(v))
        return v.value

    @property
    def seed(self) -> int:
        """The run seed: sample i is a pure function of (seed, i)."""
        v = C.c_uint64()
        self._get("get_seed", C.byref(v))
        return v.value

    @seed.setter
    def seed(self, v: int) -> None:
        self._call("set_seed", as_int(v, "MonteCarlo.seed", 0, U64_MAX))

    # --- per-group seeds (1.2; mc.h): the pick-freeze matrices of chute.sensitivity
    def set_input_seed(self, input: Union[McInput, str, int], seed: int) -> None:
        """Draws input (McInput or library name) of every sample from its own seed: sample i
        then has the value of that input that sample i of a run with that seed has."""
        self._call("set_input_seed", int(McInput.parse(input)), as_int(seed, "seed", 0, U64_MAX))

    def clear_input_seed(self, input: Union[McInput, str, int, None] = None) -> None:
        """The input (None: every input) follows the run's seed again."""
        self._call("clear_input_seed", -1 if input is None else int(McInput.parse(input)))

    def get_input_seed(self, input: Union[McInput, str, int]) -> Optional[int]:
        """The input's own seed, or None when it follows the run's seed."""
        own, seed = C.c_int(), C.c_uint64()
        self._get("get_input_seed", int(McInput.parse(input)), C.byref(own), C.byref(seed))
        return seed.value if own.value else None

    @property
    def wind_seed(self) -> Optional[int]:
        """The wind group's own seed (gust zones, perturbation, ensemble member), or None when
        it follows the run's seed. Assign None to clear it."""
        own, seed = C.c_int(), C.c_uint64()
        self._get("get_wind_seed", C.byref(own), C.byref(seed))
        return seed.value if own.value else None

    @wind_seed.setter
    def wind_seed(self, v: Optional[int]) -> None:
        if v is None:
            self._call("clear_wind_seed")
        else:
            self._call("set_wind_seed", as_int(v, "MonteCarlo.wind_seed", 0, U64_MAX))

    def sobol(self, outputs: Union[Sequence[str], Dict[str, Union[str, Callable[[Results], ArrayLike]]]] = ("x_m", "y_m", "miss"),
              groups: Optional[Sequence[str]] = None, target: Tuple[float, float] = (0.0, 0.0),
              samples: Optional[int] = None, seed: Optional[int] = None, progress: Any = False) -> SobolStudy:
        """Sobol indices of outputs by pick-freeze runs, as `chute sensitivity` computes them:
        chute.sensitivity.sobol_study (its docstring says what the arguments are)."""
        from .sensitivity import sobol_study
        return sobol_study(self, outputs=outputs, groups=groups, target=target, samples=samples, seed=seed,
                           progress=progress)

    def src(self, outputs: Union[Sequence[str], Dict[str, Union[str, Callable[[Results], ArrayLike]]]] = ("x_m", "y_m", "miss"),
            groups: Optional[Sequence[str]] = None, target: Tuple[float, float] = (0.0, 0.0),
            samples: Optional[int] = None, seed: Optional[int] = None, progress: Any = False) -> SrcStudy:
        """Regression screening as `chute sensitivity --method src`: chute.sensitivity.src_study."""
        from .sensitivity import src_study
        return src_study(self, outputs=outputs, groups=groups, target=target, samples=samples, seed=seed,
                         progress=progress)

    @property
    def effective_threads(self) -> int:
        """The threads a run would use now (0 resolved to the processors online)."""
        v = C.c_int()
        self._get("get_effective_threads", C.byref(v))
        return v.value

    def set_input(self, input: Union[McInput, str, int], distribution: Union[Distribution, str, int], a: float = 0.0,
                  b: float = 0.0) -> None:
        """How an uncertain input varies: input a McInput or library name ("payload_mass_kg"),
        distribution "normal" (a mean, b sd), "uniform" [a, b) or "none"."""
        self._call("set_input", int(McInput.parse(input)), int(Distribution.parse(distribution)), float(a), float(b))

    def get_input(self, input: Union[McInput, str, int]) -> Tuple[Distribution, float, float]:
        """(Distribution, a, b) of an input."""
        d, a, b = C.c_int(), C.c_double(), C.c_double()
        self._get("get_input", int(McInput.parse(input)), C.byref(d), C.byref(a), C.byref(b))
        return Distribution(d.value), a.value, b.value

    @property
    def inputs(self) -> Dict[str, Tuple[Distribution, float, float]]:
        """The varied inputs: {library name: (Distribution, a, b)}."""
        out = {}
        for i in McInput:
            d = self.get_input(i)
            if d[0] != Distribution.NONE:
                out[i.libname] = d
        return out

    def sample_inputs(self, sample: int) -> Dict[str, float]:
        """The input values sample i uses, {library name: value}."""
        n = len(McInput)
        v = np.empty(n)
        cnt = C.c_size_t()
        self._get("sample_inputs", as_int(sample, "sample", 0, SIZE_MAX), dptr(v), n, C.byref(cnt))
        return {i.libname: float(v[int(i)]) for i in McInput}

    def set_wind_ensemble(self, profiles: Sequence[Profile], weights: Optional[ArrayLike] = None) -> None:
        """Each sample's mean wind from one of the Profiles (weights: None = equal)."""
        with using(*profiles) as ptrs:
            arr = (C.c_void_p * max(len(profiles), 1))(*[p.value for p in ptrs])
            w = np.ascontiguousarray(weights, dtype=float) if weights is not None else None
            self._call("set_wind_ensemble", len(profiles), arr, dptr(w))

    @property
    def ensemble_size(self) -> int:
        """Members of the wind ensemble (0: none)."""
        return self._z("get_ensemble_size")

    def sample_member(self, sample: int) -> int:
        """The ensemble member sample i uses (a function of (seed, i))."""
        v = C.c_size_t()
        self._get("sample_member", as_int(sample, "sample", 0, SIZE_MAX), C.byref(v))
        return v.value

    def cancel(self) -> None:
        """Asks a run in progress to stop (any thread)."""
        lib.chute_mc_cancel(self._h)

    def sample_sim(self, sample: int) -> Sim:
        """Sample i as a ready-to-run Sim (lands where the run said, to the bit)."""
        out, err = C.c_void_p(), errbuf()
        check(lib.chute_mc_sample_sim(self._h, as_int(sample, "sample", 0, SIZE_MAX), C.byref(out), err, len(err)),
              lambda: decode(err.value))
        s = Sim._construct_from(out.value)
        s._keep = list(self._keep)
        return s

    def run_sample(self, sample: int) -> Tuple[Dict[str, float], SampleStatus]:
        """Runs sample i alone: (row as a dict by column name, SampleStatus)."""
        n = len(McColumn)
        row = np.empty(n)
        st = C.c_int32()
        err = errbuf()
        rc = lib.chute_mc_run_sample(self._h, as_int(sample, "sample", 0, SIZE_MAX), dptr(row), n, C.byref(st), err,
                                     len(err))
        if rc != 0 and st.value == SampleStatus.OK:
            raise error_for(rc, decode(err.value))
        return {c.libname: float(row[int(c)]) for c in McColumn}, SampleStatus(st.value)

    def run(self, samples: Optional[int] = None, first: int = 0,
            progress: Union[bool, Callable[[int, int], Any], None] = None, progress_interval: float = 0.2,
            until: Union[str, "Until", None] = None) -> Results:
        """Runs samples first .. first+samples-1 (default: all of the samples setting).

        until: a convergence-controlled run (chute_mc_run_until, as ``chute mc --until``):
        a criterion "se(STAT) < VALUE [m]" or a chute.plan.Until (with zones, target point);
        the samples setting is then the cap, blocks run until the criterion is met, and the
        Results are those of the final N (which becomes the samples setting), to the bit a
        fixed run's; Results.until holds the outcome (met, samples, value, se, ...).

        progress: fn(done, total) -> truthy to cancel; True for a text bar on stderr (also
        the default when stderr is a terminal); False for none. Returns Results; a Ctrl-C
        cancels the run cleanly and raises chute.Interrupted with .result = the Results so
        far (the finished samples are in it, the rest NOT_RUN). One run at a time per
        MonteCarlo: a second one from another thread raises chute.Busy (so does changing it
        during the run); cancel() is allowed."""
        first = as_int(first, "first", 0, SIZE_MAX)
        if samples is not None:
            samples = as_int(samples, "samples", 0, SIZE_MAX)
        if until is not None:
            from .plan import Until
            if isinstance(until, str):
                until = Until(until)
            if samples is not None or first != 0:
                raise ValueError("MonteCarlo.run(until=...): the cap is the samples setting (no samples=, first=)")
        with self._running("MonteCarlo.run") as h:
            return self._run(h, samples, first, progress, progress_interval, until)

    def _run(self, h, samples, first, progress, progress_interval, until=None):
        whole = samples is None and first == 0
        n = self.samples if samples is None else samples
        data = np.zeros(n, dtype=result_dtype())  # zeros: the padding bytes are defined too
        stride = data.dtype.itemsize
        base = data.ctypes.data
        if progress is None:
            progress = sys.stderr is not None and sys.stderr.isatty()
        if progress is True:
            progress = _TextBar(sys.stderr)
        cb_error = []
        prog_cb = None
        if progress:
            def prog(user, done, total):
                try:
                    return 1 if progress(done, total) else 0
                except BaseException as e:  # an exception in the callback cancels the run
                    cb_error.append(e)
                    return 1
            prog_cb = MC_PROGRESS_FN(prog)
        try:  # from the first binding on: whatever fails, the library lets go of data below
            for c in McColumn:
                off = data.dtype.fields[c.libname][1]
                self._check(lib.chute_mc_bind_column(h, int(c), base + off, n, stride // 8))
            self._check(lib.chute_mc_bind_status(h, base + data.dtype.fields["status"][1], n, stride // 4))
            if prog_cb is not None:
                self._check(lib.chute_mc_set_progress(h, prog_cb, None, float(progress_interval)))
            call = (lambda: lib.chute_mc_run(h)) if whole else (lambda: lib.chute_mc_run_range(h, first, n))
            if until is not None:
                call = lambda: lib.chute_mc_run_until(h, until._h)  # noqa: E731
            rc, interrupted = run_interruptible(call, lambda: lib.chute_mc_cancel(h))
            message = self._last_error() if rc != 0 else ""  # before the unbinding clears it
        finally:
            for c in McColumn:
                lib.chute_mc_bind_column(h, int(c), None, 0, 1)
            lib.chute_mc_bind_status(h, None, 0, 1)
            if prog_cb is not None:
                lib.chute_mc_set_progress(h, MC_PROGRESS_FN(), None, float(progress_interval))
        cancelled = rc == Status.E_CANCELLED or interrupted
        outcome = None
        if until is not None:
            outcome = until.outcome()
            data = data[:outcome["samples"]]
        res = Results(data, first, cancelled=cancelled, interrupted=interrupted)
        res.until = outcome
        self.results = res
        if interrupted:
            raise Interrupted(f"Monte Carlo interrupted (Ctrl-C) after {res.finished} of {n} samples", res)
        if cb_error:
            raise cb_error[0]
        if rc != 0 and not cancelled:
            raise error_for(rc, message)
        return res

    def fraction_in_zone(self, zones: Any, zone: Optional[int] = 0, confidence: float = 0.95) -> "ZoneProbability":
        """P(in zone) of the last run's landed samples with its Wilson interval.

        Parameters
        ----------
        zones : array_like or list of array_like
            A drop zone's (n, 2) vertices in local metres, or a list of zones.
        zone : int or None
            The zone's index; None for P(in any zone).
        confidence : float
            Of the interval, in (0, 1); the tool's summary.json uses 0.95.

        Returns
        -------
        chute.plan.ZoneProbability
            inside, n, p, lo, hi: summary.json's "zones" entry for the same landings.
        """
        from .plan import fraction_in_zone
        if self.results is None:
            raise RuntimeError("MonteCarlo.fraction_in_zone: no run yet (call run() first)")
        return fraction_in_zone(self.results.x, self.results.y, zones, zone, confidence)

    @property
    def counts(self) -> Tuple[int, int, int]:
        """(finished, ok, failed) of the last run."""
        f, o, x = C.c_size_t(), C.c_size_t(), C.c_size_t()
        self._get("get_counts", C.byref(f), C.byref(o), C.byref(x))
        return f.value, o.value, x.value


def _construct_from(cls, ptr):
    obj = cls.__new__(cls)
    Handle.__init__(obj, ptr)
    if cls is Sim:
        from .sim import _Generation
        obj._wind_gen = _Generation(obj)
        obj.trajectory = None
    return obj


Sim._construct_from = classmethod(_construct_from)
