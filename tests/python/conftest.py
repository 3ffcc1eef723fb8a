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


@pytest.fixture
def config_lib():
    """libchute_config for chute.load_config: skipped without one, but a failure when
    CHUTE_CONFIG_LIBRARY names one (ctest sets it when the build has libchute_config) that
    cannot be loaded, so that the config tests cannot go quietly unrun there."""
    from chute import config as cfgmod
    try:
        return cfgmod.library()
    except cfgmod.ConfigUnavailable as e:
        if os.environ.get("CHUTE_CONFIG_LIBRARY"):
            pytest.fail(f"CHUTE_CONFIG_LIBRARY is set but libchute_config does not load: {e}")
        pytest.skip("libchute_config not found (set CHUTE_CONFIG_LIBRARY; the YAML loader component is optional)")


@pytest.fixture
def cli():
    """The chute program of the build; skipped when CHUTE_CLI is unset, a failure when it
    names no file."""
    p = os.environ.get("CHUTE_CLI")
    if not p:
        pytest.skip("CHUTE_CLI (the chute program of the build) not set")
    if not os.path.exists(p):
        pytest.fail(f"CHUTE_CLI={p} does not exist")
    return p
