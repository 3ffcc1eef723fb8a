"""ctest python_install: `cmake --install` puts a package that works on its own.

Installs the build to a fresh temporary prefix, then, in a clean environment (no
CHUTE_LIBRARY, no LD_LIBRARY_PATH, PYTHONPATH only the installed package directory, cwd
outside the source tree), imports chute and checks that it is the installed copy over the
installed libchute.so.1 (found through chute/_paths.py, which cmake --install writes), and
that case P's sample 0 lands where tests/test_pinned.c pins it, to the bit; the same for the
default config through the installed libchute_config when the build has it.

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
prefix, want_config, expected = sys.argv[1], sys.argv[2] == "1", [float.fromhex(v) for v in sys.argv[3:8]]
import chute
from chute import experimental as X
assert chute.__file__.startswith(prefix), ("not the installed package", chute.__file__)
assert chute.library_path.startswith(prefix), ("not the installed library", chute.library_path)
assert "CHUTE_LIBRARY" not in os.environ and "LD_LIBRARY_PATH" not in os.environ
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


def main():
    cmake, build, source, pydir = sys.argv[1:5]
    want_config = len(sys.argv) > 5 and sys.argv[5] == "config"
    if os.path.isabs(pydir):  # it would install outside the temporary prefix: not here
        print(f"python_install skipped: CHUTE_PYTHON_INSTALL_DIR={pydir} is absolute")
        return 77
    tmp = tempfile.mkdtemp(prefix="chute-install-")
    try:
        prefix = os.path.join(tmp, "prefix")
        r = subprocess.run([cmake, "--install", build, "--prefix", prefix], capture_output=True, text=True)
        if r.returncode != 0:
            print(r.stdout + r.stderr)
            return 1
        site = os.path.join(prefix, pydir)
        if not os.path.isfile(os.path.join(site, "chute", "__init__.py")):
            print(f"cmake --install put no chute/__init__.py in {site}")
            return 1
        env = {"PATH": "/usr/bin:/bin", "PYTHONPATH": site, "HOME": tmp, "PYTHONNOUSERSITE": "1",
               "PYTHONDONTWRITEBYTECODE": "1", "LC_ALL": "C"}
        r = subprocess.run([sys.executable, "-c", CHILD, prefix, "1" if want_config else "0", *pinned_row0(source)],
                           env=env, cwd=tmp, capture_output=True, text=True, timeout=120)
        sys.stdout.write(r.stdout + r.stderr)
        return r.returncode
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
