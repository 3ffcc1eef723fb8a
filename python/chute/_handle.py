"""The one handle lifecycle every wrapper shares.

An owned handle is destroyed exactly once: by close(), by the with-block's end, or by the
weakref.finalize finaliser when the object is collected (or at interpreter exit), whichever
comes first; after that its methods raise ValueError instead of passing a dangling pointer.
A borrowed handle (a view of a simulation's copy of its canopy, the objects a Config lends)
is never destroyed by Python and keeps its owner alive through a reference; ``writable``
says whether the C API lets the caller change it.
"""
import ctypes as C
import weakref

from ._lib import lib, decode, errbuf
from .errors import check, error_for

# Live owned handles per kind: the leak test counts them.
_live = {}


def live_handles():
    """Owned handles not yet destroyed, per kind ({"canopy": 2, ...}; kinds with none left out)."""
    return {k: v for k, v in _live.items() if v}


def _destroy(kind, destroy_fn, ptr):
    destroy_fn(ptr)
    _live[kind] -= 1


class Handle:
    _kind = None  # "canopy", "payload", ...: the chute_<kind>_* prefix

    def __init__(self, ptr, owner=None, writable=True):
        """Wraps a non-NULL pointer: owned when owner is None, else borrowed from owner."""
        self._ptr = C.c_void_p(ptr)
        self._owner = owner
        self._writable = writable
        self._keep = []  # ctypes callbacks and buffers the C side holds pointers to
        if owner is None:
            _live[self._kind] = _live.get(self._kind, 0) + 1
            self._finalizer = weakref.finalize(self, _destroy, self._kind,
                                               getattr(lib, f"chute_{self._kind}_destroy"), ptr)
        else:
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
        if not self._ptr:
            raise ValueError(f"{type(self).__name__} is closed")
        if self._owner is not None and not getattr(self._owner, "_alive", lambda: True)():
            raise ValueError(f"{type(self).__name__}: its owner is closed or rebuilt")
        return self._ptr

    def _alive(self):
        return bool(self._ptr) and (self._owner is None or getattr(self._owner, "_alive", lambda: True)())

    @property
    def closed(self):
        return not self._alive()

    def _w(self):
        """The pointer, for a call that changes the handle."""
        h = self._h
        if not self._writable:
            raise ValueError(f"{type(self).__name__} is a read-only view of its owner's copy")
        return h

    def _last_error(self):
        return decode(getattr(lib, f"chute_{self._kind}_last_error")(self._ptr))

    def _check(self, status):
        if status != 0:
            raise error_for(status, self._last_error())

    def _call(self, name, *args):
        """chute_<kind>_<name>(handle, args...) on a handle it may change; raises on failure."""
        self._check(getattr(lib, f"chute_{self._kind}_{name}")(self._w(), *args))

    def _get(self, name, *args):
        """A getter (const handle)."""
        self._check(getattr(lib, f"chute_{self._kind}_{name}")(self._h, *args))

    def close(self):
        """Destroys an owned handle now (idempotent); a borrowed one is just let go."""
        if self._finalizer is not None:
            self._finalizer()
        self._ptr = C.c_void_p()
        self._keep = []

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False

    def clone(self):
        """A deep copy the caller owns (chute_<kind>_clone)."""
        obj = type(self)._construct(getattr(lib, f"chute_{self._kind}_clone"), self._h)
        obj._keep = list(self._keep)  # a copied wind field still calls our callback
        return obj

    def __repr__(self):
        state = "closed" if self.closed else ("borrowed" if self._owner is not None else "owned")
        return f"<chute.{type(self).__name__} {state}>"


# Property factories: getters/setters of the C API as properties.
def dprop(name, doc=""):
    """A double property over chute_<kind>_get_<name>/set_<name>."""
    def fget(self):
        v = C.c_double()
        self._get(f"get_{name}", C.byref(v))
        return v.value

    def fset(self, value):
        self._call(f"set_{name}", float(value))
    return property(fget, fset, doc=doc)


def vprop(name, n, shape=None, doc=""):
    """A property of n doubles (a numpy array, reshaped to shape) over get_/set_<name>(h, double[n])."""
    import numpy as np

    def fget(self):
        a = (C.c_double * n)()
        self._get(f"get_{name}", a)
        r = np.array(a[:], dtype=float)
        return r.reshape(shape) if shape else r

    def fset(self, value):
        v = np.ascontiguousarray(value, dtype=float).reshape(-1)
        if v.size != n:
            raise ValueError(f"{name}: expected {n} values, got {v.size}")
        self._call(f"set_{name}", (C.c_double * n)(*v))
    return property(fget, fset, doc=doc)


def tprop(name, n, doc=""):
    """A property of a tuple of n doubles over get_<name>(h, double*...)/set_<name>(h, double...)."""
    def fget(self):
        vs = [C.c_double() for _ in range(n)]
        self._get(f"get_{name}", *[C.byref(v) for v in vs])
        return tuple(v.value for v in vs)

    def fset(self, value):
        value = tuple(value)
        if len(value) != n:
            raise ValueError(f"{name}: expected {n} values, got {len(value)}")
        self._call(f"set_{name}", *[float(v) for v in value])
    return property(fget, fset, doc=doc)


def iprop(name, conv=int, doc=""):
    def fget(self):
        v = C.c_int()
        self._get(f"get_{name}", C.byref(v))
        return conv(v.value)

    def fset(self, value):
        self._call(f"set_{name}", int(value))
    return property(fget, fset, doc=doc)


def table(getter, h, ncols, *extra_after):
    """Reads an item table with the library's array rules: count first, then the rows.

    getter(h, capacity, col0*, ..., col{ncols-1}*, size_t *n, *extra_after)."""
    import numpy as np
    n = C.c_size_t()
    rc = getter(h, 0, *([None] * ncols), C.byref(n), *extra_after)
    if rc != 0:
        return rc, None
    cols = [np.empty(n.value, dtype=float) for _ in range(ncols)]
    rc = getter(h, n.value, *[c.ctypes.data_as(C.POINTER(C.c_double)) for c in cols], C.byref(n), *extra_after)
    return rc, cols


def as_array(x, name, n=None):
    """A contiguous float64 copy of x (1-D), checked against length n."""
    import numpy as np
    a = np.ascontiguousarray(x, dtype=float).reshape(-1)
    if n is not None and a.size != n:
        raise ValueError(f"{name}: expected {n} values, got {a.size}")
    return a
