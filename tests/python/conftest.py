"""Shared fixtures of the chute package tests (run by ctest as python_pytest, or by hand:
CHUTE_LIBRARY=build/lib/libchute.so.1 PYTHONPATH=python /usr/bin/python3 -m pytest tests/python)."""
import os
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture
def root():
    return ROOT


def case_p_parts(chute):
    """Case P's system from the stable classes, as docs/api.md builds it."""
    canopy, payload, net = chute.Canopy(), chute.Payload(), chute.Network()
    for i, (x, y) in enumerate(((1, 0.5), (1, -0.5), (-1, 0.5), (-1, -0.5))):
        payload.add_attach_point((x, y, 0))
        net.add_bridle(i, 2.06155, 1e6)
    return canopy, payload, net


@pytest.fixture
def parts():
    import chute
    return case_p_parts(chute)


def chute_cli():
    """The chute program of the build (CHUTE_CLI), or None."""
    p = os.environ.get("CHUTE_CLI")
    return p if p and os.path.exists(p) else None
