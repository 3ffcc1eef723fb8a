"""Enumerations as IntEnums.

The growing ones (statuses, sample statuses, Monte Carlo inputs and columns, record columns,
counters, stage and trigger kinds, settings) are built at import time from the loaded
library's runtime count and names (chute_X_count / chute_X_name), never copied: a newer
library's extra members appear by themselves. Member names are the library's names in upper
case with non-identifier characters as "_" ("x_m" -> X_M, "mc.threads" -> MC_THREADS); the
library's own spelling is ``member.libname``. ``Enum.parse(x)`` accepts a member, an int or
the library's name.

The small fixed enums of the headers that have no runtime names (gust mode, distribution,
atmosphere model, mean-wind kind, fill kind) are stable C values and are defined here.
"""
from __future__ import annotations

import enum
import re
from typing import Any, Callable, Tuple, Type, TypeVar, Union

from ._lib import lib, decode


_E = TypeVar("_E", bound=enum.IntEnum)


class LibEnum(enum.IntEnum):
    """An IntEnum whose members come from the library; .libname is the library's name."""

    @property
    def libname(self) -> str:
        """The library's own name of the member ("x_m", "mc.threads", "CHUTE_E_INVALID_ARG")."""
        return type(self)._libnames_[self.value]

    @classmethod
    def parse(cls: Type[_E], x: Union[_E, str, int]) -> _E:
        """The member x names: a member, its int value, its library name or its Python name."""
        if isinstance(x, cls):
            return x
        if isinstance(x, str):
            for v, n in cls._libnames_.items():
                if n == x:
                    return cls(v)
            try:
                return cls[x.upper()]
            except KeyError:
                raise ValueError(f"{cls.__name__}: unknown name {x!r}; known: "
                                 f"{', '.join(cls._libnames_.values())}") from None
        return cls(_whole(x, cls.__name__))


def _whole(x: Any, what: str) -> int:
    """An enumeration value given as a number: an integer (2.7 is refused, not truncated to 2)."""
    from ._handle import INT_MAX, INT_MIN, as_int
    return as_int(x, what, INT_MIN, INT_MAX)


def _ident(name: str) -> str:
    s = re.sub(r"[^0-9A-Za-z]+", "_", name).strip("_").upper()
    return s if s and not s[0].isdigit() else "_" + s


_DOCS = {
    "Status": "Status codes of the library's calls (CHUTE_OK, CHUTE_E_...); each has a ChuteError subclass.",
    "SampleStatus": "What became of a Monte Carlo sample: ok, diverged, solver_failed, time_limit, not_run, ...",
    "McInput": "The uncertain inputs of a Monte Carlo run (MonteCarlo.set_input), by library name.",
    "McColumn": "The per-sample result columns of a Monte Carlo run (Results fields), by library name.",
    "RecordColumn": "The columns of a recorded trajectory (Sim.trajectory fields), by library name.",
    "Counter": "The work counters of a simulation (steps, evaluations, Newton iterations, ...).",
    "StageKind": "Kinds of stage of a deployment sequence (drogue, deploy, line stretch, disreef, ...).",
    "TriggerKind": "What fires a stage: time, time after the previous, altitude, height, dynamic pressure, speed.",
    "Param": "The library's numerical settings with their defaults and bounds (param_info).",
}


def _build(clsname: str, count_fn: Callable[[], int], name_fn: Callable[[int], bytes], strip: str = "") -> Any:
    names = {}
    for i in range(count_fn()):
        n = decode(name_fn(i))
        names[i] = n
    members = [(_ident(n[len(strip):] if strip and n.startswith(strip) else n), i) for i, n in names.items()]
    e = LibEnum(clsname, members, module="chute")
    e._libnames_ = names
    e.__doc__ = _DOCS.get(clsname, e.__doc__)
    return e


Status = _build("Status", lib.chute_status_count, lib.chute_status_name, strip="CHUTE_")
SampleStatus = _build("SampleStatus", lib.chute_sample_status_count, lib.chute_sample_status_name)
McInput = _build("McInput", lib.chute_mc_input_count, lib.chute_mc_input_name)
McColumn = _build("McColumn", lib.chute_mc_column_count, lib.chute_mc_column_name)
RecordColumn = _build("RecordColumn", lib.chute_record_column_count, lib.chute_record_column_name)
Counter = _build("Counter", lib.chute_counter_count, lib.chute_counter_name)
StageKind = _build("StageKind", lib.chute_stage_kind_count, lib.chute_stage_kind_name)
TriggerKind = _build("TriggerKind", lib.chute_trigger_kind_count, lib.chute_trigger_kind_name)
Param = _build("Param", lib.chute_param_count, lib.chute_param_name)


class _Fixed(enum.IntEnum):
    @classmethod
    def parse(cls: Type[_E], x: Union[_E, str, int]) -> _E:
        """The member x names: a member, its int value or its name (case-insensitive)."""
        if isinstance(x, str):
            key = x.upper()
            key = cls._aliases_.get(key, key) if hasattr(cls, "_aliases_") else key
            try:
                return cls[key]
            except KeyError:
                raise ValueError(f"{cls.__name__}: unknown name {x!r}; known: "
                                 f"{', '.join(m.name.lower() for m in cls)}") from None
        return cls(_whole(x, cls.__name__))


class GustMode(_Fixed):
    """chute_gust_mode (wind.h). Strings "none", "2d", "3d" are accepted where a mode is."""
    NONE = 0
    GUST_2D = 2
    GUST_3D = 3


GustMode._aliases_ = {"2D": "GUST_2D", "3D": "GUST_3D"}


class TurbulenceModel(_Fixed):
    """chute_turbulence_model (wind.h, 1.3). Strings "none", "dryden", "von_karman" are accepted."""
    NONE = 0
    DRYDEN = 1
    VON_KARMAN = 2


class Integrator(_Fixed):
    """chute_integrator (sim.h, 1.3): the 6-DOF integrator. Strings "rk4", "rosenbrock" are accepted."""
    RK4 = 0
    ROSENBROCK = 1


class Distribution(_Fixed):
    """chute_distribution (mc.h): NORMAL(a = mean, b = sd), UNIFORM on [a, b)."""
    NONE = 0
    NORMAL = 1
    UNIFORM = 2


class AtmosphereModel(_Fixed):
    """chute_atmosphere_model (atmosphere.h)."""
    US1976 = 0
    CONSTANT = 1
    TABLE = 2
    PROFILE = 3


class MeanWindKind(_Fixed):
    """chute_mean_wind_kind (wind.h)."""
    CONSTANT = 0
    TABLE = 1
    FIELD = 2


class FillKind(_Fixed):
    """chute_fill_kind (sim_stages.h)."""
    INSTANT = 0
    TIME = 1
    DISTANCE = 2


def param_info(param: Union[str, int]) -> Tuple[float, float, float, int]:
    """(default, min, max, flags) of a library setting (chute_param_get_info)."""
    import ctypes as C
    p = Param.parse(param)
    d, lo, hi, fl = C.c_double(), C.c_double(), C.c_double(), C.c_int()
    rc = lib.chute_param_get_info(int(p), C.byref(d), C.byref(lo), C.byref(hi), C.byref(fl))
    if rc != 0:
        raise ValueError(f"param_info: bad setting {param!r}")
    return d.value, lo.value, hi.value, fl.value
