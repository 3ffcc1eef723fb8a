"""ctest python_wheel: the wheel carries libchute and installs alone.

Builds the wheel from this build (tools/build-wheel.py: cmake --install to a temporary
prefix, the libraries into chute/_libs), creates a fresh virtual environment in the build
directory (`python3 -m venv --system-site-packages`, for numpy), installs the wheel there
with its own pip, offline (`--no-index`: numpy must come from the system), and then, in a
clean environment (no CHUTE_LIBRARY, CHUTE_CONFIG_LIBRARY, LD_LIBRARY_PATH or PYTHONPATH,
cwd an empty directory), checks that chute and libchute_config load from inside the
installed package and runs the examples of docs/python.md (docs_examples.py). Skipped (77)
with a message where python3-venv or pip is missing (tools/deps.sh installs them).

usage: wheel_check.py PYTHON CMAKE BUILD_DIR SOURCE_DIR [config]
"""
import os
import shutil
import subprocess
import sys
import time

CHILD = r'''
import os, sys
import chute
from chute import config
site = os.path.dirname(os.path.dirname(os.path.abspath(chute.__file__)))
assert site.startswith(sys.prefix), ("chute is not the venv's", chute.__file__, sys.prefix)
libs = os.path.join(os.path.dirname(os.path.abspath(chute.__file__)), "_libs")
assert chute.library_path == os.path.join(libs, "libchute.so.1"), chute.library_path
print("libchute:", chute.library_path, chute.library_version)
if sys.argv[1] == "1":
    name = config.library()._name
    assert name.startswith(libs), ("libchute_config is not the wheel's", name)
    print("libchute_config:", name)
'''


def run(cmd, what, **kw):
    t0 = time.monotonic()
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    print(f"{what}: {time.monotonic() - t0:.1f} s")
    if r.returncode != 0:
        print(f"{what} failed ({' '.join(cmd)}):\n{r.stdout}{r.stderr}")
        sys.exit(1)
    return r.stdout


def main():
    python, cmake, build, source = sys.argv[1:5]
    want_config = len(sys.argv) > 5 and sys.argv[5] == "config"
    for mod, pkg in (("venv", "python3-venv"), ("ensurepip", "python3-venv"), ("pip", "python3-pip")):
        if subprocess.run([python, "-c", f"import {mod}"], capture_output=True).returncode != 0:
            print(f"python_wheel skipped: {python} cannot import {mod} (Debian: apt-get install {pkg}, "
                  f"or tools/deps.sh)")
            return 77
    work = os.path.join(build, "python", "wheel-test")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    out = run([python, os.path.join(source, "tools", "build-wheel.py"), "--cmake", cmake, "--out",
               os.path.join(work, "dist"), build], "build the wheel")
    wheel = out.strip().splitlines()[-1]
    print("wheel:", os.path.basename(wheel))
    venv = os.path.join(work, "venv")
    run([python, "-m", "venv", "--system-site-packages", venv], "python3 -m venv --system-site-packages")
    vpy = os.path.join(venv, "bin", "python")
    pip_env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "LD_PRELOAD")}
    run([os.path.join(venv, "bin", "pip"), "install", "--no-index", "--disable-pip-version-check", wheel],
        "pip install --no-index the wheel", env=pip_env)
    home = os.path.join(work, "home")
    os.makedirs(home)
    env = {"PATH": "/usr/bin:/bin", "HOME": home, "PYTHONNOUSERSITE": "1", "PYTHONDONTWRITEBYTECODE": "1",
           "MPLBACKEND": "Agg", "LC_ALL": "C"}
    sys.stdout.write(run([vpy, "-c", CHILD, "1" if want_config else "0"], "import from the venv", env=env,
                         cwd=home))
    sys.stdout.write(run([vpy, os.path.join(source, "tests", "python", "docs_examples.py"),
                          os.path.join(source, "docs", "python.md"), os.path.join(source, "examples")],
                         "the docs/python.md examples", env=env, cwd=home))
    return 0


if __name__ == "__main__":
    sys.exit(main())
