"""The one handle lifecycle every wrapper shares, and its threading rules.

An owned handle is destroyed exactly once: by close(), by the with-block's end, or by the
weakref.finalize finaliser when the object is collected (or at interpreter exit), whichever
comes first; after that its methods raise ValueError instead of passing a dangling pointer.
A borrowed handle (a view of a simulation's copy of its canopy, the objects a Config lends)
is never destroyed by Python and keeps its owner alive through a reference; ``writable``
says whether the C API lets the caller change it.

Threads (docs/python.md, "Threads"): every public method and property of a handle class runs
inside a *use* of the handle that owns the memory (the owned handle itself, or the owner of a
borrowed view): an in-use count under a lock. close() while a use is in flight on another
thread does not free anything: it marks the handle closed (new calls raise ValueError) and
the last use to end destroys it. A run (MonteCarlo.run, Sim.run_to_landing) also takes the
pointer it runs for itself: a second run of it, or a call that changes it, raises chute.Busy
until the run returns; cancel() and interrupt() stay allowed (that is what they are for).
"""
from __future__ import annotations

import ctypes as C
import functools
import math
import operator
import threading
import weakref
from typing import TYPE_CHECKING, Any, Callable, Dict, Optional, Sequence, Tuple, TypeVar

import numpy as np
if TYPE_CHECKING:  # annotations only (postponed): numpy < 1.21 has no numpy.typing
    from numpy.typing import ArrayLike, NDArray

from ._lib import lib, decode, errbuf
from .errors import Busy, InvalidArgError, check, error_for

# Live owned handles per kind: the leak test counts them.
_live = {}


def live_handles() -> Dict[str, int]:
    """Owned handles not yet destroyed, per kind ({"canopy": 2, ...}; kinds with none left out)."""
    return {k: v for k, v in _live.items() if v}


class _State:
    """An owned native pointer and who is using it; shared by the handle and its borrowed views.

    It holds no reference to the Python handle, so the handle's finaliser can be its close."""

    __slots__ = ("ptr", "kind", "destroy_fn", "lock", "users", "by_thread", "closing", "running")

    def __init__(self, ptr, kind, destroy_fn):
        self.ptr, self.kind, self.destroy_fn = ptr, kind, destroy_fn
        self.lock = threading.RLock()  # a finaliser run by the GC inside a locked section must not deadlock
        self.users = 0        # uses in flight, all threads
        self.by_thread = {}   # thread ident -> uses in flight on it (nested calls count)
        self.closing = False  # close() was called: no new use; the last use destroys
        self.running = {}     # pointer value -> "MonteCarlo.run" ...: runs in progress

    def enter(self):
        me = threading.get_ident()
        with self.lock:
            if self.closing and not self.by_thread.get(me):
                return False  # a new call; one nested in a call in flight may finish its work
            self.users += 1
            self.by_thread[me] = self.by_thread.get(me, 0) + 1
            return True

    def leave(self):
        me = threading.get_ident()
        with self.lock:
            self.users -= 1
            left = self.by_thread[me] - 1
            if left:
                self.by_thread[me] = left
            else:
                del self.by_thread[me]
            if self.users == 0 and self.closing:
                self._destroy()

    def close(self):
        """Destroys now, or when the last use in flight ends (idempotent)."""
        with self.lock:
            self.closing = True
            if self.users == 0:
                self._destroy()

    def _destroy(self):  # under the lock
        if self.ptr:
            ptr, self.ptr = self.ptr, None
            if self.destroy_fn is not None:
                self.destroy_fn(ptr)
                _live[self.kind] -= 1

    def others(self):
        """Uses in flight on other threads, and the runs in progress."""
        with self.lock:
            return self.users - self.by_thread.get(threading.get_ident(), 0), dict(self.running)


def guarded(f):
    """Runs method f inside a use of the handle (see the module's docstring)."""
    if getattr(f, "__chute_guarded__", False):
        return f

    @functools.wraps(f)
    def g(self, *args, **kw):
        st = self._st
        if not st.enter():
            raise ValueError(f"{type(self).__name__} is closed")
        try:
            return f(self, *args, **kw)
        finally:
            st.leave()
    g.__chute_guarded__ = True
    return g


# Members that must not take a use: the lifecycle itself, and what runs without the pointer.
_UNGUARDED = {"__init__", "__new__", "__init_subclass__", "__enter__", "__exit__", "__repr__", "__del__",
              "close", "closed", "_alive", "_borrow", "_construct", "_construct_from", "_h", "_w"}


def types_in_docs(cls: type) -> type:
    """Prefixes the docstring of each public property of cls with its type ("float: m/s^2"),
    as numpydoc writes an attribute, since help() shows a property's docstring but not its
    getter's annotations."""
    for name, v in list(vars(cls).items()):
        if name.startswith("_") or not isinstance(v, property) or v.fget is None:
            continue
        ret = getattr(v.fget, "__annotations__", {}).get("return")
        if ret is None or (v.__doc__ or "").startswith(f"{ret}: "):
            continue
        setattr(cls, name, property(v.fget, v.fset, v.fdel, f"{ret}: {v.__doc__ or ''}".rstrip()))
    return cls


def _guard_members(cls):
    types_in_docs(cls)
    for name, v in list(vars(cls).items()):
        if name in _UNGUARDED or isinstance(v, (staticmethod, classmethod)):
            continue
        if isinstance(v, property):
            setattr(cls, name, property(v.fget and guarded(v.fget), v.fset and guarded(v.fset),
                                        v.fdel and guarded(v.fdel), v.__doc__))
        elif callable(v) and not isinstance(v, type):
            setattr(cls, name, guarded(v))


class using:
    """with using(a, b) as (pa, pb): the pointers of other handles (None for None) for a call
    that passes them to C, each held in use for the call."""

    def __init__(self, *handles):
        self.handles = handles
        self.entered = []

    def __enter__(self):
        try:
            ptrs = []
            for h in self.handles:
                if h is None:
                    ptrs.append(None)
                    continue
                if not h._st.enter():
                    raise ValueError(f"{type(h).__name__} is closed")
                self.entered.append(h._st)
                ptrs.append(h._h)
            return ptrs
        except BaseException:
            self.__exit__()
            raise

    def __exit__(self, *exc):
        while self.entered:
            self.entered.pop().leave()
        return False


def as_int(value: Any, name: str, lo: int, hi: int) -> int:
    """value as a Python int in [lo, hi]: an integer, or a float with no fractional part;
    anything else (2.7, -1 for a count, nan, "3") refused naming the value as given."""
    if isinstance(value, bool):
        v = int(value)
    elif isinstance(value, (str, bytes)):
        raise InvalidArgError(f"{name}: must be an integer, got {value!r}")
    else:
        try:
            v = operator.index(value)
        except TypeError:
            try:
                f = float(value)
            except (TypeError, ValueError):
                raise InvalidArgError(f"{name}: must be an integer, got {value!r}") from None
            if not math.isfinite(f) or f != math.floor(f):
                raise InvalidArgError(f"{name}: must be an integer, got {value!r}") from None
            v = int(f)
    if v < lo or v > hi:
        raise InvalidArgError(f"{name}: must be in {lo} .. {hi}, got {value!r}")
    return v


INT_MIN, INT_MAX = -2 ** 31, 2 ** 31 - 1
U64_MAX = 2 ** 64 - 1
SIZE_MAX = 2 ** (8 * C.sizeof(C.c_size_t)) - 1


_H = TypeVar("_H", bound="Handle")


class Handle:
    _kind = None  # "canopy", "payload", ...: the chute_<kind>_* prefix

    def __init_subclass__(cls, **kw):
        super().__init_subclass__(**kw)
        _guard_members(cls)

    def __init__(self, ptr: Optional[int], owner: Any = None, writable: bool = True,
                 destroy: Optional[Callable[[Any], None]] = None) -> None:
        """Wraps a non-NULL pointer: owned when owner is None, else borrowed from owner."""
        self._ptr = C.c_void_p(ptr)
        self._owner = owner
        self._writable = writable
        self._keep = []  # ctypes callbacks and buffers the C side holds pointers to
        self._released = False  # close() of a borrowed view (the pointer stays for calls in flight)
        if owner is None:
            _live[self._kind] = _live.get(self._kind, 0) + 1
            fn = destroy or getattr(lib, f"chute_{self._kind}_destroy")
            self._st = _State(ptr, self._kind, fn)
            self._finalizer = weakref.finalize(self, self._st.close)
        else:
            self._st = owner._st  # the owner's: closing it waits for this view's calls too
            self._finalizer = None

    @classmethod
    def _construct(cls, fn, *args):
        """Calls a constructor fn(*args, &out, errbuf, size) and wraps its handle."""
        out, err = C.c_void_p(), errbuf()
        check(fn(*args, C.byref(out), err, len(err)), lambda: decode(err.value))
        obj = cls.__new__(cls)
        Handle.__init__(obj, out.value)
        return obj

    @property
    def _h(self):
        if not self._ptr or self._released or self._st.closing:
            raise ValueError(f"{type(self).__name__} is closed")
        if self._owner is not None and not getattr(self._owner, "_alive", lambda: True)():
            raise ValueError(f"{type(self).__name__}: its owner is closed or rebuilt")
        return self._ptr

    def _alive(self):
        return bool(self._ptr) and not self._released and not self._st.closing and (
            self._owner is None or getattr(self._owner, "_alive", lambda: True)())

    @property
    def closed(self) -> bool:
        """True once the handle is closed (or, for a borrowed view, its owner is)."""
        return not self._alive()

    def _w(self):
        """The pointer, for a call that changes the handle: refused during a run of it."""
        h = self._h
        if not self._writable:
            raise ValueError(f"{type(self).__name__} is a read-only view of its owner's copy")
        run = self._st.running.get(h.value)
        if run is not None:
            raise Busy(f"{type(self).__name__}: cannot change it while {run} is in progress on it "
                       f"(another thread); wait for the run to return, or cancel it first")
        return h

    def _exclusive(self, what):
        """No use of the owner in flight on another thread (nor a run): for a call that frees
        what the owner lends (Config.set, Sim.wind = ...)."""
        others, runs = self._st.others()
        if others or runs:
            busy = ", ".join(sorted(set(runs.values()))) or f"{others} call(s) on other threads"
            raise Busy(f"{type(self).__name__}.{what}: the handle is in use ({busy}); "
                       f"it would free what that use holds: wait for it to return")

    def _running(self, what):
        """with self._running("MonteCarlo.run"): the pointer, run by this thread alone."""
        return _Run(self, what)

    def _last_error(self):
        return decode(getattr(lib, f"chute_{self._kind}_last_error")(self._ptr))

    def _check(self, status):
        if status != 0:
            raise error_for(status, self._last_error())

    @guarded
    def _call(self, name, *args):
        """chute_<kind>_<name>(handle, args...) on a handle it may change; raises on failure."""
        self._check(getattr(lib, f"chute_{self._kind}_{name}")(self._w(), *args))

    @guarded
    def _get(self, name, *args):
        """A getter (const handle)."""
        self._check(getattr(lib, f"chute_{self._kind}_{name}")(self._h, *args))

    def close(self) -> None:
        """Destroys an owned handle (idempotent); a borrowed one is just let go. Called while
        another thread's call uses the handle, it returns at once and the handle is destroyed
        when that call returns (no new call starts: they raise ValueError)."""
        if self._finalizer is not None:
            self._finalizer()
        # _ptr stays: a call in flight on another thread still reads its message through it
        # (the memory lives until that call's use ends); every new call sees closed.
        self._released = True

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    @guarded
    def clone(self: _H) -> _H:
        """A deep copy the caller owns (chute_<kind>_clone)."""
        obj = type(self)._construct(getattr(lib, f"chute_{self._kind}_clone"), self._h)
        obj._keep = list(self._keep)  # a copied wind field still calls our callback
        return obj

    def __repr__(self):
        state = "closed" if self.closed else ("borrowed" if self._owner is not None else "owned")
        return f"<chute.{type(self).__name__} {state}>"


class _Run:
    def __init__(self, handle, what):
        self.handle, self.what = handle, what

    def __enter__(self):
        h = self.handle._h
        st = self.handle._st
        with st.lock:
            if h.value in st.running:
                raise Busy(f"{self.what}: {st.running[h.value]} is already in progress on this handle "
                           f"(another thread); one run at a time per handle: wait for it to return, or "
                           f"use another handle (clone(), or a MonteCarlo per thread)")
            if not self.handle._writable:
                raise ValueError(f"{type(self.handle).__name__} is a read-only view of its owner's copy")
            st.running[h.value] = self.what
        self.ptr = h.value
        return h

    def __exit__(self, *exc):
        st = self.handle._st
        with st.lock:
            del st.running[self.ptr]
        return False


def typed(fn: Callable[..., Any], returns: str, **params: str) -> Callable[..., Any]:
    """fn (a lambda of a property) with the annotations returns and params, as a def would have."""
    fn.__annotations__.update(params, **{"return": returns})
    return fn


# Property factories: getters/setters of the C API as properties.
def dprop(name: str, doc: str = "") -> property:
    """A double property over chute_<kind>_get_<name>/set_<name>."""
    def fget(self: Handle) -> float:
        v = C.c_double()
        self._get(f"get_{name}", C.byref(v))
        return v.value

    def fset(self: Handle, value: float) -> None:
        self._call(f"set_{name}", float(value))
    return property(fget, fset, doc=doc)


def vprop(name: str, n: int, shape: Optional[Tuple[int, ...]] = None, doc: str = "") -> property:
    """A property of n doubles (a numpy array, reshaped to shape) over get_/set_<name>(h, double[n])."""
    def fget(self: Handle) -> NDArray[np.float64]:
        a = (C.c_double * n)()
        self._get(f"get_{name}", a)
        r = np.array(a[:], dtype=float)
        return r.reshape(shape) if shape else r

    def fset(self: Handle, value: ArrayLike) -> None:
        v = np.ascontiguousarray(value, dtype=float).reshape(-1)
        if v.size != n:
            raise ValueError(f"{name}: expected {n} values, got {v.size}")
        self._call(f"set_{name}", (C.c_double * n)(*v))
    return property(fget, fset, doc=doc)


def tprop(name: str, n: int, doc: str = "") -> property:
    """A property of a tuple of n doubles over get_<name>(h, double*...)/set_<name>(h, double...)."""
    def fget(self: Handle) -> Tuple[float, ...]:
        vs = [C.c_double() for _ in range(n)]
        self._get(f"get_{name}", *[C.byref(v) for v in vs])
        return tuple(v.value for v in vs)

    def fset(self: Handle, value: Sequence[float]) -> None:
        value = tuple(value)
        if len(value) != n:
            raise ValueError(f"{name}: expected {n} values, got {len(value)}")
        self._call(f"set_{name}", *[float(v) for v in value])
    return property(fget, fset, doc=doc)


def iprop(name: str, conv: Callable[[int], Any] = int, doc: str = "") -> property:
    """An int property (C int) over get_/set_<name>; a bool one (conv=bool) takes 0/1 too."""
    def fget(self: Handle) -> Any:
        v = C.c_int()
        self._get(f"get_{name}", C.byref(v))
        return conv(v.value)

    def fset(self: Handle, value: int) -> None:
        self._call(f"set_{name}", as_int(value, f"{type(self).__name__}.{name}", INT_MIN, INT_MAX))
    fget.__annotations__["return"] = "bool" if conv is bool else "int"
    fset.__annotations__["value"] = "bool" if conv is bool else "int"
    return property(fget, fset, doc=doc)


def table(getter: Callable[..., int], h: Any, ncols: int, *extra_after: Any) -> Tuple[int, Any]:
    """Reads an item table with the library's array rules: count first, then the rows.

    getter(h, capacity, col0*, ..., col{ncols-1}*, size_t *n, *extra_after)."""
    n = C.c_size_t()
    rc = getter(h, 0, *([None] * ncols), C.byref(n), *extra_after)
    if rc != 0:
        return rc, None
    cols = [np.empty(n.value, dtype=float) for _ in range(ncols)]
    rc = getter(h, n.value, *[c.ctypes.data_as(C.POINTER(C.c_double)) for c in cols], C.byref(n), *extra_after)
    return rc, cols


def as_array(x: ArrayLike, name: str, n: Optional[int] = None) -> NDArray[np.float64]:
    """A contiguous float64 copy of x (1-D), checked against length n."""
    a = np.ascontiguousarray(x, dtype=float).reshape(-1)
    if n is not None and a.size != n:
        raise ValueError(f"{name}: expected {n} values, got {a.size}")
    return a
