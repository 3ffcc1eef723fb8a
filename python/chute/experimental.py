"""EXPERIMENTAL: the reference-case fixtures of experimental.h (version node CHUTE_EXPERIMENTAL_1.0).

No API promise, as in C: they may change or go in any release. They build the systems of
docs/reference-cases.md (case P of the paper, case S) so that scripts and tests mean the same
system as the C tests and the tool; build your own systems from the stable classes.
"""
from __future__ import annotations

import ctypes as C

from typing import TYPE_CHECKING, Optional, Union

import numpy as np
if TYPE_CHECKING:  # annotations only (postponed): numpy < 1.21 has no numpy.typing
    from numpy.typing import NDArray

from ._handle import INT_MAX, INT_MIN, as_int, using
from ._lib import lib
from .components import Canopy, Network, Payload, Wind
from .enums import GustMode
from .sim import Sim


def case_p_canopy(variant: int = 1) -> Canopy:
    """Canopy of case P: variant 1 (T1 stable), 2 (T2 pure drag), 3 (T3 trim at 20 deg)."""
    return Canopy._construct(lib.chute_case_p_canopy_create, as_int(variant, "variant", INT_MIN, INT_MAX))


def case_p_payload() -> Payload:
    """Payload of case P: the 1000 kg box with its four bridle attach points."""
    return Payload._construct(lib.chute_case_p_payload_create)


def case_p_network() -> Network:
    """Network of case P: four bridles to the confluence point and the riser."""
    return Network._construct(lib.chute_case_p_network_create)


def case_p_wind(mode: Union[GustMode, str, int] = "3d", psi_m_s: float = 8.0) -> Wind:
    """Gust wind of case P: 50 m zones from 1100 m down, no mean wind (draw it with .draw)."""
    return Wind._construct(lib.chute_case_p_wind_create, int(GustMode.parse(mode)), float(psi_m_s))


def case_p(variant: int = 1, wind: Optional[Wind] = None) -> Sim:
    """The complete case P simulation with its reference release (1000 m, -19.2 m/s)."""
    with using(wind) as (w,):
        s = Sim._construct(lib.chute_case_p_create, as_int(variant, "variant", INT_MIN, INT_MAX), w)
    if wind is not None:
        s._keep = list(wind._keep)
    return s


def case_s(confluence_mass_kg: float = 0.0) -> Sim:
    """Case S (paper Section 3.1): a box hanging from a fixed riser, no air."""
    return Sim._construct(lib.chute_case_s_create, float(confluence_mass_kg))


def set_case_p_initial_state(sim: Sim) -> None:
    """Puts a simulation in case P's reference initial state (1000 m, -19.2 m/s)."""
    sim._check(lib.chute_case_p_set_initial_state(sim._w()))


def case_p_coefficients(variant: int) -> NDArray[np.float64]:
    """The built-in table T1..T3 as an (n, 3) array: alpha_deg, c_t, c_n."""
    n = C.c_size_t()
    v = as_int(variant, "variant", INT_MIN, INT_MAX)
    if lib.chute_case_p_coefficients(v, 0, None, None, None, C.byref(n)) != 0:
        raise ValueError(f"case_p_coefficients: variant must be 1, 2 or 3, got {variant}")
    cols = [np.empty(n.value) for _ in range(3)]
    lib.chute_case_p_coefficients(v, n.value, *[c.ctypes.data_as(C.POINTER(C.c_double)) for c in cols], C.byref(n))
    return np.column_stack(cols)
