"""`pip install ./python` works offline (no build dependency beyond the installed setuptools)."""
import os
import shutil
import subprocess
import sys

import pytest


def test_pip_install_offline(root, tmp_path):
    # probed in a child: importing setuptools here would fight pytest's distutils
    if subprocess.run([sys.executable, "-c", "import setuptools, pip"], capture_output=True).returncode != 0:
        pytest.skip("pip or setuptools missing; Debian: python3-pip python3-setuptools")
    src = tmp_path / "src"
    shutil.copytree(root / "python", src, ignore=shutil.ignore_patterns("__pycache__", "build", "*.egg-info"))
    target = tmp_path / "site"
    pip_env = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}  # pip never loads libchute
    r = subprocess.run([sys.executable, "-m", "pip", "install", "--no-index", "--no-build-isolation", "--no-deps",
                        "--target", str(target), str(src)], capture_output=True, text=True, timeout=120,
                       env=pip_env)
    assert r.returncode == 0, r.stdout + r.stderr
    env = dict(os.environ, PYTHONPATH=str(target))
    r = subprocess.run([sys.executable, "-c", "import chute; print(chute.__file__, chute.McColumn.X_M.libname)"],
                       env=env, capture_output=True, text=True, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert str(target) in r.stdout and "x_m" in r.stdout
