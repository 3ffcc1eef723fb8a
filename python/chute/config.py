"""The chute tool's YAML configuration, through libchute_config (lib/config/chute/config.h).

One implementation of the config format serves the `chute` program and this package, so
``chute.load_config("case.yaml").mc.run()`` lands where ``chute mc case.yaml`` does, to the
bit. libchute_config is an optional component (it needs libyaml); it is loaded on first use,
from, in this order: the path in CHUTE_CONFIG_LIBRARY; the directory of the loaded libchute
(and its config/ subdirectory, the build tree's layout); ctypes.util.find_library; the
loader's search for libchute_config.so.1. Without it, load_config raises
chute.ConfigUnavailable (an ImportError) saying so.
"""
from __future__ import annotations

import ctypes as C
import ctypes.util
import os
from typing import TYPE_CHECKING, Any, Dict, List, Optional, Union

from ._handle import Handle
from ._lib import MAJOR, VPP, CP, decode, errbuf, path as _chute_path, size_t, vp
from .errors import ConfigUnavailable, check

if TYPE_CHECKING:
    from .components import Wind
    from .mc import MonteCarlo, Results
    from .sim import Sim

_cfg = None


def _candidates() -> List[str]:
    env = os.environ.get("CHUTE_CONFIG_LIBRARY")
    if env:
        return [env]
    out = []
    soname = f"libchute_config.so.{MAJOR}"
    if os.sep in _chute_path:
        d = os.path.dirname(os.path.abspath(_chute_path))
        out += [os.path.join(d, soname), os.path.join(d, "config", soname)]
    found = ctypes.util.find_library("chute_config")
    if found:
        out.append(found)
    out.append(soname)
    return out


def _preload_siblings(cand: str) -> None:
    """Loads the libchute_grib.so.1 beside a libchute_config given by path, if there is one.

    libchute_config needs libchute_grib (and libchute, loaded already), but an installed
    libchute_config has no run path to find them in a prefix the loader does not search (a
    cmake --install to ~/.local or /opt, before any ldconfig): loaded first, by path, its
    SONAME then satisfies libchute_config's dependency."""
    if os.sep not in cand:
        return
    grib = os.path.join(os.path.dirname(os.path.abspath(cand)), f"libchute_grib.so.{MAJOR}")
    if os.path.exists(grib):
        try:
            _siblings.append(C.CDLL(grib))
        except OSError:
            pass  # then libchute_config's own load says what is missing


_siblings: List[C.CDLL] = []  # kept loaded


def library() -> C.CDLL:
    """The loaded libchute_config (ctypes.CDLL); ConfigUnavailable when there is none."""
    global _cfg
    if _cfg is not None:
        return _cfg
    errors = []
    for cand in _candidates():
        if os.sep in cand and not os.path.exists(cand) and cand != os.environ.get("CHUTE_CONFIG_LIBRARY"):
            continue
        try:
            _preload_siblings(cand)
            lib = C.CDLL(cand)
            break
        except OSError as e:
            errors.append(f"{cand}: {e}")
    else:
        raise ConfigUnavailable("chute.load_config needs libchute_config (the optional YAML config component, "
                                "built with libyaml): not found (" + "; ".join(errors) +
                                "). tools/run-default.sh builds only the chute tool: build the component too "
                                "(cmake --build build --target chute_config, with libyaml-dev installed) and set "
                                "CHUTE_CONFIG_LIBRARY=build/lib/config/libchute_config.so.1, or cmake --install it "
                                "beside libchute (docs/python.md, 'Config files')")
    proto = {
        "chute_config_load": (C.c_int, [CP, VPP, CP, size_t]),
        "chute_config_destroy": (None, [vp]),
        "chute_config_last_error": (CP, [vp]),
        "chute_config_set": (C.c_int, [vp, CP, CP]),
        "chute_config_get_sim": (C.c_int, [vp, VPP]),
        "chute_config_get_wind": (C.c_int, [vp, VPP]),
        "chute_config_get_mc": (C.c_int, [vp, VPP]),
        "chute_config_get_output_dir": (C.c_int, [vp, C.POINTER(C.c_char_p)]),
    }
    for name, (res, args) in proto.items():
        try:
            f = getattr(lib, name)
        except AttributeError:
            raise ConfigUnavailable(f"{cand} lacks {name}: not the libchute_config this package expects") from None
        f.restype, f.argtypes = res, args
    _cfg = lib
    return lib


def available() -> bool:
    """True when libchute_config can be loaded."""
    try:
        library()
        return True
    except ConfigUnavailable:
        return False


def yaml_flow(value: Any) -> str:
    """A Python value as YAML flow text for chute_config_set ("4", "[1, 2, 0]", "3d")."""
    if isinstance(value, str):
        return value
    if isinstance(value, bool):
        return "true" if value else "false"
    if value is None:
        return "null"
    if isinstance(value, (int, float)):
        return repr(value)  # float repr round-trips
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {yaml_flow(v)}" for k, v in value.items()) + "}"
    try:
        return "[" + ", ".join(yaml_flow(v) for v in value) + "]"
    except TypeError:
        return str(value)


class _Generation:
    def __init__(self, cfg):
        self.cfg = cfg
        self.current = True

    def _alive(self):
        return self.current and self.cfg._alive()

    @property
    def _st(self):  # a lent handle's calls are uses of the config
        return self.cfg._st


class Config(Handle):
    """A loaded config file: .sim, .wind and .mc are the handles `chute mc FILE` runs.

    They are lent by the config (writable: threads, progress, ...), kept alive by it, and
    invalidated by set() (which rebuilds them) and close()."""
    _kind = "config"

    def __init__(self, path: Union[str, os.PathLike[str], None] = None, set: Optional[Dict[str, Any]] = None) -> None:
        lib = library()
        out, err = C.c_void_p(), errbuf()
        check(lib.chute_config_load(os.fsencode(path) if path is not None else None, C.byref(out), err, len(err)),
              lambda: decode(err.value))
        self._lib = lib
        Handle.__init__(self, out.value, destroy=lib.chute_config_destroy)
        self._gen = _Generation(self)
        self.path = path
        for k, v in (set or {}).items():
            self.set(k, v)

    def _last_error(self):
        return decode(self._lib.chute_config_last_error(self._ptr))

    def set(self, key: str, value: Any) -> None:
        """Overrides one key as `--set key=value` does (value: YAML flow text or a Python value).
        Refused (chute.Busy) while another thread uses the config or what it lends (a run of
        cfg.mc): set() rebuilds them."""
        self._exclusive("set")
        self._gen.current = False
        self._gen = _Generation(self)
        self._check(self._lib.chute_config_set(self._w(), key.encode(), yaml_flow(value).encode()))

    def _lend(self, name, cls):
        p = C.c_void_p()
        self._check(getattr(self._lib, f"chute_config_get_{name}")(self._w(), C.byref(p)))
        obj = cls.__new__(cls)
        Handle.__init__(obj, p.value, owner=self._gen, writable=True)
        return obj

    @property
    def sim(self) -> Sim:
        """The config's simulation, lent by the config (valid until cfg.set or cfg.close)."""
        from .sim import Sim, _Generation as SimGen
        s = self._lend("sim", Sim)
        s._wind_gen, s.trajectory = SimGen(s), None
        return s

    @property
    def wind(self) -> Wind:
        """The config's wind sampler (mean wind and gusts), lent by the config."""
        from .components import Wind
        return self._lend("wind", Wind)

    @property
    def mc(self) -> MonteCarlo:
        """The config's Monte Carlo run, lent by the config: cfg.mc.run() is chute mc's run."""
        from .mc import MonteCarlo
        m = self._lend("mc", MonteCarlo)
        m.results = None
        m._wind = self.wind
        return m

    @property
    def output_dir(self) -> str:
        """The resolved outputs.dir of the config."""
        d = C.c_char_p()
        self._check(self._lib.chute_config_get_output_dir(self._h, C.byref(d)))
        return decode(d.value)

    def run(self, **kw: Any) -> Results:
        """Runs the config's Monte Carlo (what `chute mc FILE` runs): self.mc.run(**kw), Results."""
        return self.mc.run(**kw)

    def clone(self) -> Config:  # type: ignore[override]
        """An independent copy of the config (its file and sets so far), for another thread."""
        raise NotImplementedError("a Config cannot be cloned: load the file again")


def load_config(path: Union[str, os.PathLike[str], None] = None, set: Optional[Dict[str, Any]] = None) -> Config:
    """Loads a chute config file (None: the built-in default, case P) with optional overrides
    {key: value} as `--set` gives them; returns a Config. ConfigUnavailable without libchute_config."""
    return Config(path, set)
