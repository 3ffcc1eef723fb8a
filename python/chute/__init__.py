"""chute: Python interface to libchute (parachute descent and landing dispersion).

Pure Python over the installed shared library (ctypes): set CHUTE_LIBRARY to the path of
libchute.so.1 to choose one, otherwise the dynamic loader finds it. docs/python.md is the
user guide.
"""
from __future__ import annotations

from ._lib import path as library_path, version_tuple
from ._lib import lib as _f, decode as _decode
from .errors import *  # noqa: F401,F403  (ChuteError and one subclass per status)
from .errors import Busy, ChuteError, ConfigUnavailable, BY_STATUS as _BY_STATUS
from .errors import __all__ as _errors_all
from .enums import (AtmosphereModel, Counter, Distribution, FillKind, GustMode, Integrator, McColumn, McInput, MeanWindKind,
                    Param, RecordColumn, SampleStatus, StageKind, Status, TriggerKind, TurbulenceModel, param_info)
from .components import Atmosphere, Canopy, Network, Payload, Profile, Wind
from .sim import BodyState, Interrupted, Landing, Sim, record_dtype
from .mc import MonteCarlo, Results, result_dtype
from .terrain import GdalUnavailable, Terrain
from . import stats, sensitivity, plan
from .plan import carp
from ._handle import live_handles
from .config import Config, load_config

__version__ = "1.3.0"

#: The public API: what ``from chute import *`` gives and ``help(chute)`` lists.
__all__ = [
    # the simulation and its parts
    "Canopy", "Payload", "Network", "Atmosphere", "Wind", "Profile", "Terrain",
    "Sim", "BodyState", "Landing", "Interrupted", "record_dtype",
    # Monte Carlo, statistics, sensitivity
    "MonteCarlo", "Results", "result_dtype", "stats", "sensitivity",
    # planning: drop zones, CARP and the release window, convergence-controlled runs
    "plan", "carp",
    # configs read by the tool's own reader (libchute_config)
    "Config", "load_config",
    # enumerations and settings
    "AtmosphereModel", "Counter", "Distribution", "FillKind", "GustMode", "Integrator", "McColumn", "McInput", "MeanWindKind",
    "Param", "RecordColumn", "SampleStatus", "StageKind", "Status", "TriggerKind", "TurbulenceModel", "param_info",
    # errors (one subclass of ChuteError per status, and these)
    "ChuteError", "ConfigUnavailable", "GdalUnavailable", "Busy",
    # the library
    "library_path", "library_version", "version_tuple", "live_handles", "random_uniform",
] + [name for name in _errors_all if name not in ("ChuteError", "ConfigUnavailable", "Busy")]
#: Version of the loaded library, "MAJOR.MINOR.PATCH".
library_version = _decode(_f.chute_version())


def random_uniform(seed: int, stream: int, counter: int) -> float:
    """The library's portable counter-based uniform in [0, 1) of (seed, stream, counter)."""
    from ._handle import U64_MAX, as_int
    return _f.chute_random_uniform(*[as_int(v, k, 0, U64_MAX) for k, v in
                                     (("seed", seed), ("stream", stream), ("counter", counter))])
