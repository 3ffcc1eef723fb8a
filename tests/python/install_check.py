"""ctest python_install: `cmake --install` puts a package that works on its own, and moved.

Installs the build with DESTDIR under a fresh temporary directory (prefix /opt/chute), checks
that chute/_paths.py holds no absolute path, moves the staged prefix somewhere else, then, in
a clean environment (no CHUTE_LIBRARY, no LD_LIBRARY_PATH, PYTHONPATH only the moved package
directory, cwd outside the source tree), imports chute and checks that it is the moved copy
over the moved libchute.so.1 (found relative to the package through chute/_paths.py), and
that case P's sample 0 lands where tests/test_pinned.c pins it, to the bit; the same for the
default config through the moved libchute_config when the build has it. Last, with the
libraries taken out of the prefix and put in a directory named by LD_LIBRARY_PATH, the
package falls back to the loader's search and lands on the same bits.

usage: install_check.py CMAKE BUILD_DIR SOURCE_DIR PYTHON_INSTALL_DIR [config]
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

CHILD = r'''
import os, sys
prefix, want_config, libs = sys.argv[1], sys.argv[2] == "1", sys.argv[3]
expected = [float.fromhex(v) for v in sys.argv[4:9]]
import chute
from chute import experimental as X
assert chute.__file__.startswith(prefix), ("not the installed package", chute.__file__)
assert "CHUTE_LIBRARY" not in os.environ
if libs == "shipped":  # found relative to the package, as cmake --install put it
    assert "LD_LIBRARY_PATH" not in os.environ
    assert chute.library_path.startswith(prefix), ("not the installed library", chute.library_path)
    print("libchute from the moved prefix:", chute.library_path)
else:  # none in the prefix: the loader's search (LD_LIBRARY_PATH = libs)
    assert not chute.library_path.startswith(prefix), chute.library_path
    print("libchute from the loader's search:", chute.library_path)
cols = ["x_m", "y_m", "t_land_s", "impact_speed_m_s", "max_alpha_deg"]
wind = X.case_p_wind("3d", 8.0)
mc = chute.MonteCarlo(X.case_p(1, wind), wind)
mc.seed, mc.step, mc.time_limit, mc.samples = 1, 0.01, 3600.0, 1000
res = mc.run(samples=1, progress=False)
got = [float(res[c][0]) for c in cols]
assert [v.hex() for v in got] == [v.hex() for v in expected], (got, expected)
print("case P sample 0:", got[0], got[1], "(pinned, to the bit)")
if want_config:
    from chute import config
    lib = config.library()
    if libs == "shipped":
        assert lib._name.startswith(prefix), ("not the installed libchute_config", lib._name)
    cres = chute.load_config(None).mc.run(samples=1, progress=False)  # the default config is case P
    cgot = [float(cres[c][0]) for c in cols]
    assert [v.hex() for v in cgot] == [v.hex() for v in expected], (cgot, expected)
    print("load_config(None) sample 0: the same, through", lib._name)
'''


def pinned_row0(source):
    text = open(os.path.join(source, "tests", "test_pinned.c")).read()
    block = text[text.index("default_rows[] = {"):]
    num = r"(-?0x[0-9a-fA-F.]+p[-+]?\d+)"
    m = re.search(r"\{0,\s*\{" + r",\s*".join([num] * 5) + r"\}\}", block)
    assert m, "row 0 of default_rows not found in tests/test_pinned.c"
    return list(m.groups())


def run_child(prefix, site, want_config, libs, expected, tmp):
    env = {"PATH": "/usr/bin:/bin", "PYTHONPATH": site, "HOME": tmp, "PYTHONNOUSERSITE": "1",
           "PYTHONDONTWRITEBYTECODE": "1", "LC_ALL": "C"}
    if libs != "shipped":
        env["LD_LIBRARY_PATH"] = libs
    r = subprocess.run([sys.executable, "-c", CHILD, prefix, "1" if want_config else "0", libs, *expected],
                       env=env, cwd=tmp, capture_output=True, text=True, timeout=120)
    sys.stdout.write(r.stdout + r.stderr)
    return r.returncode


def main():
    cmake, build, source, pydir = sys.argv[1:5]
    want_config = len(sys.argv) > 5 and sys.argv[5] == "config"
    if os.path.isabs(pydir):  # it would install outside the temporary prefix: not here
        print(f"python_install skipped: CHUTE_PYTHON_INSTALL_DIR={pydir} is absolute")
        return 77
    expected = pinned_row0(source)
    tmp = tempfile.mkdtemp(prefix="chute-install-")
    try:
        stage = os.path.join(tmp, "stage")
        r = subprocess.run([cmake, "--install", build, "--prefix", "/opt/chute"], capture_output=True, text=True,
                           env=dict(os.environ, DESTDIR=stage))
        if r.returncode != 0:
            print(r.stdout + r.stderr)
            return 1
        staged = os.path.join(stage, "opt", "chute")
        paths_py = os.path.join(staged, pydir, "chute", "_paths.py")
        if not os.path.isfile(paths_py):
            print(f"cmake --install put no chute/_paths.py in {os.path.dirname(paths_py)}")
            return 1
        text = open(paths_py).read()
        m = re.search(r"^LIBDIR = '([^']*)'$", text, re.M)
        if not m or os.path.isabs(m.group(1)) or "/opt/chute" in text or stage in text:
            print(f"chute/_paths.py must hold a path relative to the package, not:\n{text}")
            return 1
        print(f"chute/_paths.py: LIBDIR = {m.group(1)!r}")
        # the prefix moved: the package must still find its libraries
        prefix = os.path.join(tmp, "moved", "elsewhere")
        os.makedirs(os.path.dirname(prefix))
        shutil.move(staged, prefix)
        site = os.path.join(prefix, pydir)
        rc = run_child(prefix, site, want_config, "shipped", expected, tmp)
        if rc != 0:
            return rc
        # no library in the prefix: the loader's search (here LD_LIBRARY_PATH) finds them
        libs = os.path.join(tmp, "ldpath")
        os.makedirs(libs)
        moved_any = False
        for d, _, files in os.walk(prefix):
            for f in files:
                if re.match(r"libchute(_config|_grib)?\.so", f):
                    shutil.move(os.path.join(d, f), os.path.join(libs, f))
                    moved_any = True
        if not moved_any:
            print("no libchute*.so* found in the installed prefix")
            return 1
        return run_child(prefix, site, want_config, libs, expected, tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
