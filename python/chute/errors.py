"""Library statuses as exceptions: one ChuteError subclass per status the loaded library has.

The classes are made at import time from chute_status_count()/chute_status_name(), so a
status a later library adds gets its class too. Each carries the status (an int), its
constant name ("CHUTE_E_INVALID_ARG") and the library's message (the errbuf of a
constructor or chute_X_last_error of the handle), which names the parameter and its value.
Where a built-in exception means the same, the class also derives from it, so
``except ValueError`` catches an invalid argument and ``except OSError`` an unreadable file.
"""
from __future__ import annotations

from typing import Callable, Dict, Optional, Type

from ._lib import lib, decode


class ChuteError(Exception):
    """A libchute call failed. ``status`` is the status code, ``message`` the library's text."""

    status: Optional[int] = None
    status_name: Optional[str] = None

    def __init__(self, message: str, status: Optional[int] = None) -> None:
        if status is not None:
            self.status = status
        self.message = message
        super().__init__(message)

    def __str__(self) -> str:
        return f"{self.status_name}: {self.message}" if self.status_name else self.message


class ConfigUnavailable(ImportError):
    """libchute_config (the YAML config loader) could not be loaded: chute.load_config needs it."""


# Built-ins that mean the same as a status (by the status's constant name).
_EXTRA_BASES = {
    "CHUTE_E_INVALID_ARG": (ValueError,),
    "CHUTE_E_NOMEM": (MemoryError,),
    "CHUTE_E_IO": (OSError,),
    "CHUTE_E_UNSUPPORTED": (NotImplementedError,),
}


# Names that would otherwise be unclear or shadow a built-in (BufferError).
_RENAMES = {"CHUTE_E_NOMEM": "OutOfMemoryError", "CHUTE_E_IO": "ChuteIOError",
            "CHUTE_E_BUFFER": "BufferTooSmallError", "CHUTE_E_THREAD": "ThreadStartError"}


def _class_name(status_name: str) -> str:
    """CHUTE_E_INVALID_ARG -> InvalidArgError, CHUTE_E_TIME_LIMIT -> TimeLimitError."""
    if status_name in _RENAMES:
        return _RENAMES[status_name]
    core = status_name[len("CHUTE_E_"):] if status_name.startswith("CHUTE_E_") else status_name
    return "".join(w.capitalize() for w in core.split("_")) + "Error"


#: status code -> exception class
BY_STATUS: Dict[int, Type[ChuteError]] = {}
for _s in range(1, lib.chute_status_count()):
    _name = decode(lib.chute_status_name(_s))
    _cls = type(_class_name(_name), (ChuteError,) + _EXTRA_BASES.get(_name, ()),
                {"status": _s, "status_name": _name,
                 "__doc__": decode(lib.chute_status_message(_s)), "__module__": "chute"})
    BY_STATUS[_s] = _cls
    globals()[_cls.__name__] = _cls



class Busy(globals().get("StateError", ChuteError)):
    """The handle is in use by a run on another thread (a second MonteCarlo.run or
    Sim.run_to_landing of it, a call changing it, Config.set): nothing was done. A
    CHUTE_E_STATE, as the library's own refusal of a second run of one handle is."""


__all__ = ["ChuteError", "ConfigUnavailable", "Busy"] + [c.__name__ for c in BY_STATUS.values()]


def error_for(status: int, message: str) -> ChuteError:
    """The exception for a failed status (ChuteError itself for a status unknown to this library)."""
    cls = BY_STATUS.get(status)
    if cls is None:
        e = ChuteError(message or f"status {status}", status)
        e.status_name = decode(lib.chute_status_name(status))
        return e
    return cls(message or decode(lib.chute_status_message(status)))


def check(status: int, message_fn: Optional[Callable[[], str]] = None) -> None:
    """Raises the exception of a non-zero status; message_fn() gives the library's message."""
    if status != 0:
        raise error_for(status, message_fn() if message_fn else "")
