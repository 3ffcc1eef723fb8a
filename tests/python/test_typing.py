"""Type hints on the public API: every public function, method and property named by
chute.__all__ (and the public functions and classes of the modules it lists, and of
chute.config and chute.experimental) has an annotation for each parameter and its return,
so that help(chute) and an editor show the types; the package carries py.typed for mypy.
(mypy --strict over the package itself is not part of the tests yet: it still reports the
calls into the untyped private helpers.)"""
import dataclasses
import enum
import inspect
import pathlib
import types

import chute
from chute import config, experimental


def _missing_in(fn, what, skip_first):
    try:
        sig = inspect.signature(fn)  # follows __wrapped__ of the package's guarded methods
    except (TypeError, ValueError):
        return [f"{what}: no signature"]
    out = []
    params = list(sig.parameters.values())
    for p in params[1:] if skip_first else params:
        if p.annotation is inspect.Parameter.empty:
            out.append(f"{what}: parameter {p.name!r}")
    if sig.return_annotation is inspect.Signature.empty:
        out.append(f"{what}: return")
    return out


def _check_class(cls, seen):
    out = []
    if dataclasses.is_dataclass(cls) or (issubclass(cls, tuple) and hasattr(cls, "_fields")):
        fields = [f.name for f in dataclasses.fields(cls)] if dataclasses.is_dataclass(cls) else cls._fields
        ann = getattr(cls, "__annotations__", {})
        out += [f"{cls.__name__}.{f}: field" for f in fields if f not in ann]
    for klass in cls.__mro__:
        if not (getattr(klass, "__module__", "") or "").startswith("chute") or klass in seen:
            continue
        seen.add(klass)
        for name, v in vars(klass).items():
            if name.startswith("_") and name != "__init__":
                continue
            what = f"{klass.__name__}.{name}"
            if isinstance(v, property):
                if v.fget is not None:
                    out += [m for m in _missing_in(v.fget, what + " (getter)", True)]
                if v.fset is not None:
                    out += [m for m in _missing_in(v.fset, what + " (setter)", True) if not m.endswith("return")]
            elif isinstance(v, (classmethod, staticmethod)):
                out += _missing_in(v.__func__, what, isinstance(v, classmethod))
            elif isinstance(v, types.FunctionType):
                if name == "__init__" and dataclasses.is_dataclass(klass):
                    continue  # generated from the annotated fields
                out += _missing_in(v, what, True)
    return out


def _public_api():
    """(what, object) of everything public: chute.__all__, the modules it lists, config, experimental."""
    items = [(f"chute.{n}", getattr(chute, n)) for n in chute.__all__]
    for mod in [v for _, v in items if isinstance(v, types.ModuleType)] + [config, experimental]:
        names = getattr(mod, "__all__", None) or [n for n in vars(mod) if not n.startswith("_")]
        for n in names:
            v = getattr(mod, n)
            if getattr(v, "__module__", None) == mod.__name__:
                items.append((f"{mod.__name__}.{n}", v))
    return items


def test_every_public_callable_is_annotated():
    missing, seen, checked = [], set(), 0
    for what, obj in _public_api():
        if isinstance(obj, type):
            if issubclass(obj, enum.Enum) and not obj.__dict__.get("__init__"):
                missing += _check_class(obj, seen)  # LibEnum's libname/parse, _Fixed.parse
            else:
                missing += _check_class(obj, seen)
            checked += 1
        elif isinstance(obj, types.FunctionType):
            missing += _missing_in(obj, what, False)
            checked += 1
    assert checked > 60, checked  # the walk reached the API (about 90 names)
    assert not missing, f"{len(missing)} without annotations:\n" + "\n".join(sorted(set(missing)))


def test_numpy_arrays_are_typed_as_ndarray_float64():
    """Where the API returns a float array the annotation says NDArray[np.float64]."""
    hints = {
        chute.Wind.at: "NDArray[np.float64]",
        chute.Canopy.coefficients.fget: "NDArray[np.float64]",
        chute.stats.polygon_centroid: "NDArray[np.float64]",
    }
    for fn, want in hints.items():
        ret = inspect.signature(fn).return_annotation
        assert want in str(ret), (fn, ret)


def test_help_shows_types():
    """help() renders the signatures with their annotations."""
    import pydoc
    text = pydoc.render_doc(chute.MonteCarlo, renderer=pydoc.plaintext)
    assert "run(self, samples: 'Optional[int]' = None" in text, text[:2000]
    assert "-> 'Results'" in text
    assert "set_input(self, input: 'Union[McInput, str, int]'" in text
    canopy = pydoc.render_doc(chute.Canopy, renderer=pydoc.plaintext)  # properties: the type leads the doc
    assert "float: constructed diameter D0, m" in canopy
    assert "NDArray[np.float64]: The table as a (n, 3) array" in canopy
    assert "int: How many samples ran" in pydoc.render_doc(chute.Results, renderer=pydoc.plaintext)
    sim = pydoc.render_doc(chute.Sim.run_to_landing, renderer=pydoc.plaintext)
    assert "dt: 'float' = 0.01" in sim and "-> 'Landing'" in sim


def test_py_typed_ships():
    assert (pathlib.Path(chute.__file__).parent / "py.typed").is_file()
