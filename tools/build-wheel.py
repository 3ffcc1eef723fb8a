#!/usr/bin/env python3
"""Builds a wheel of the Python package chute that carries the libraries it loads.

    tools/build-wheel.py [--cmake cmake] [--out DIR] BUILD_DIR

`cmake --install BUILD_DIR` into a temporary prefix gives the shared libraries as an install
has them (SONAME files, RUNPATH $ORIGIN, no path into the build tree): libchute.so.1, and
libchute_config.so.1 and libchute_grib.so.1 when the build has them. They go into the wheel
as chute/_libs/, next to the package's sources from python/ of this tree and a
chute/_paths.py that points the package at them (LIBDIR = '_libs', relative to the package,
as cmake --install writes it relative to the prefix). So `pip install chute-*.whl` alone,
into any environment that has numpy, imports and runs; libchute_grib still needs the
system's ecCodes (Debian libeccodes0), as it does when installed by cmake.

The wheel is written directly (a zip with the .dist-info of the wheel format, PEP 427, and
core metadata 2.1 from python/pyproject.toml): no build backend, no network, about a second.
Its tag is py3-none-<platform>: any Python 3 (ctypes, no extension module) on the platform
whose libraries it carries. Prints the wheel's path.
"""
import argparse
import base64
import glob
import hashlib
import os
import re
import shutil
import subprocess
import sys
import sysconfig
import tempfile
import zipfile

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(HERE)
PYDIR = os.path.join(SOURCE, "python")
# The libraries the package loads (by SONAME, major version 1), in the order they are needed.
LIBRARIES = ("libchute.so.1", "libchute_config.so.1", "libchute_grib.so.1")


def project_metadata():
    """name, version, summary, requires-python, dependencies, extras of python/pyproject.toml."""
    text = open(os.path.join(PYDIR, "pyproject.toml"), encoding="utf-8").read()
    try:
        import tomllib  # Python 3.11
        return tomllib.loads(text)["project"]
    except ImportError:
        pass
    try:
        import tomli
        return tomli.loads(text)["project"]
    except ImportError:
        sys.exit("build-wheel.py needs Python 3.11 (tomllib) or python3-tomli to read python/pyproject.toml")


def core_metadata(p):
    lines = ["Metadata-Version: 2.1", f"Name: {p['name']}", f"Version: {p['version']}",
             f"Summary: {p['description']}", f"Requires-Python: {p['requires-python']}",
             "License: " + p.get("license", {}).get("text", "")]
    lines += [f"Classifier: {c}" for c in p.get("classifiers", [])]
    lines += [f"Requires-Dist: {d}" for d in p.get("dependencies", [])]
    for extra, deps in p.get("optional-dependencies", {}).items():
        lines.append(f"Provides-Extra: {extra}")
        lines += [f"Requires-Dist: {d}; extra == \"{extra}\"" for d in deps]
    lines.append("Description-Content-Type: text/markdown")
    readme = open(os.path.join(PYDIR, p.get("readme", "README.md")), encoding="utf-8").read()
    return "\n".join(lines) + "\n\n" + readme


def platform_tag():
    return re.sub(r"[^A-Za-z0-9]", "_", sysconfig.get_platform())


def record_line(arcname, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return f"{arcname},sha256={digest},{len(data)}"


def install_libraries(cmake, build, prefix):
    r = subprocess.run([cmake, "--install", build, "--prefix", prefix], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"cmake --install {build} failed:\n{r.stdout}{r.stderr}")
    found = {}
    for lib in LIBRARIES:
        hits = sorted(glob.glob(os.path.join(prefix, "**", lib), recursive=True))
        if hits:
            found[lib] = os.path.realpath(hits[0])  # the versioned file the SONAME link names
    if LIBRARIES[0] not in found:
        sys.exit(f"cmake --install {build} installed no {LIBRARIES[0]}")
    return found


def build_wheel(cmake, build, out):
    meta = project_metadata()
    name, version = meta["name"], meta["version"]
    tag = f"py3-none-{platform_tag()}"
    distinfo = f"{name}-{version}.dist-info"
    os.makedirs(out, exist_ok=True)
    wheel = os.path.join(out, f"{name}-{version}-{tag}.whl")
    tmp = tempfile.mkdtemp(prefix="chute-wheel-")
    try:
        libs = install_libraries(cmake, build, os.path.join(tmp, "prefix"))
        files = []  # (arcname, bytes, executable)
        pkg = os.path.join(PYDIR, "chute")
        for f in sorted(os.listdir(pkg)):
            if f.endswith(".py") and f != "_paths.py" or f == "py.typed":
                files.append((f"chute/{f}", open(os.path.join(pkg, f), "rb").read(), False))
        files.append(("chute/_paths.py", b"# Written by tools/build-wheel.py: the libraries this wheel carries,\n"
                      b"# relative to this file's directory.\nLIBDIR = '_libs'\n", False))
        for lib, path in libs.items():
            files.append((f"chute/_libs/{lib}", open(path, "rb").read(), True))
        files.append((f"{distinfo}/METADATA", core_metadata(meta).encode("utf-8"), False))
        files.append((f"{distinfo}/WHEEL", ("Wheel-Version: 1.0\nGenerator: chute tools/build-wheel.py\n"
                                            f"Root-Is-Purelib: false\nTag: {tag}\n").encode(), False))
        files.append((f"{distinfo}/top_level.txt", b"chute\n", False))
        files.append((f"{distinfo}/LICENSE", open(os.path.join(SOURCE, "LICENSE"), "rb").read(), False))
        record = [record_line(a, d) for a, d, _ in files] + [f"{distinfo}/RECORD,,"]
        files.append((f"{distinfo}/RECORD", ("\n".join(record) + "\n").encode(), False))
        partial = wheel + ".part"
        with zipfile.ZipFile(partial, "w", zipfile.ZIP_DEFLATED) as z:
            for arcname, data, exe in files:
                info = zipfile.ZipInfo(arcname, date_time=(2020, 1, 1, 0, 0, 0))  # reproducible
                info.compress_type = zipfile.ZIP_DEFLATED
                info.external_attr = (0o100755 if exe else 0o100644) << 16
                z.writestr(info, data)
        os.replace(partial, wheel)
        return wheel, sorted(libs)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("build", help="the CMake build directory (built)")
    ap.add_argument("--cmake", default="cmake")
    ap.add_argument("--out", help="where to write the wheel (default BUILD/python/dist)")
    a = ap.parse_args()
    wheel, libs = build_wheel(a.cmake, a.build, a.out or os.path.join(a.build, "python", "dist"))
    print(wheel)
    print("carries " + ", ".join(libs), file=sys.stderr)


if __name__ == "__main__":
    main()
