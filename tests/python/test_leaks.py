"""No leaks over many create/destroy cycles.

Three checks: the package's count of live handles returns to where it was (every owned
handle destroyed exactly once); glibc's count of bytes in use by malloc (mallinfo2, exact to
the byte, unlike RSS) grows by less than 8 bytes a cycle over 2000 cycles, while leaking one
canopy alone would add about 1.3 kB a cycle (and a whole cycle about 32 kB, measured below);
and the resident set stays within 1 MB, i.e. under 2 % of what leaking the cycles would cost
(RSS moves by whole pages and allocator arenas, so its bound is only coarse).
"""
import ctypes
import gc
import os


import chute
from chute import _handle
from conftest import case_p_parts


def _rss():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


class _MallInfo2(ctypes.Structure):
    _fields_ = [(n, ctypes.c_size_t) for n in
                "arena ordblks smblks hblks hblkhd usmblks fsmblks uordblks fordblks keepcost".split()]


def _malloc_in_use():
    """Bytes in use by malloc (small blocks + mmapped ones), or None without glibc's mallinfo2."""
    try:
        f = ctypes.CDLL(None).mallinfo2
    except AttributeError:
        return None
    f.restype = _MallInfo2
    m = f()
    return m.uordblks + m.hblkhd


def _cycle(leak=False):
    canopy, payload, net = case_p_parts(chute)
    wind, atm = chute.Wind(), chute.Atmosphere()
    prof = chute.Profile(units={"height": "m", "height_reference": "msl", "speed": "m/s"})
    wind.set_gust("3d", 8, 50, 1100)
    prof.set_wind_components([0, 100, 200], [1, 2, 3], [0, 0, 0])
    wind.set_mean_profile(prof)
    sim = chute.Sim(canopy, payload, net, atm, wind)
    sim.set_level_release((0, 0, 100), (0, 0, -19.2))
    mc = chute.MonteCarlo(sim, wind)
    objs = [canopy, payload, net, wind, atm, prof, sim, mc]
    _ = sim.canopy.coefficients, wind.gust, mc.inputs  # borrowed views and numpy tables
    if leak:
        for o in objs:  # forget the C side: what a missing destroy would do
            o._finalizer.detach()
            _handle._live[o._kind] -= 1
    else:
        for o in objs[::2]:
            o.close()  # half closed explicitly, half by the finaliser
    del objs, canopy, payload, net, wind, atm, prof, sim, mc


def test_create_destroy_cycles_keep_memory_flat():
    gc.collect()
    before = chute.live_handles()
    for _ in range(300):  # warm-up: allocator arenas, ctypes caches
        _cycle()
    gc.collect()
    r0, m0 = _rss(), _malloc_in_use()
    for _ in range(2000):
        _cycle()
    gc.collect()
    r1, m1 = _rss(), _malloc_in_use()
    assert chute.live_handles() == before
    if os.environ.get("CHUTE_SANITIZED"):
        return  # ASan's allocator: no meaningful malloc statistics or RSS (it checks frees itself)
    if m0 is not None:
        assert m1 - m0 < 2000 * 8, (m1 - m0)
    for _ in range(200):
        _cycle(leak=True)
    gc.collect()
    per_leaked_cycle = (_rss() - r1) / 200
    assert per_leaked_cycle > 10000  # the calibration sees the leak (about 32 kB a cycle)
    assert r1 - r0 < 1 << 20, (r1 - r0, per_leaked_cycle)


def test_python_side_memory_is_flat():
    """tracemalloc sees only Python's allocations: no wrapper, callback or array is retained."""
    import tracemalloc
    for _ in range(100):
        _cycle()
    gc.collect()
    tracemalloc.start()
    s0 = tracemalloc.take_snapshot()
    for _ in range(500):
        _cycle()
    gc.collect()
    s1 = tracemalloc.take_snapshot()
    tracemalloc.stop()
    growth = sum(st.size_diff for st in s1.compare_to(s0, "filename"))
    assert growth < 64 * 1024, growth  # no per-cycle Python objects retained (500 cycles)
