"""On which thread a Python wind field is called (docs/api.md, "Threads"): a 1-thread Monte
Carlo run calls it on the thread that runs chute_mc_run, with more threads on the library's
workers only; the landings are the same bits either way."""
import threading

import numpy as np

import chute
from chute import experimental as X


def _run_on_a_thread(threads):
    """Runs a 3-sample Monte Carlo of case P from 150 m with a Python mean wind, on a thread of
    its own (where the package calls the library directly, not through its Ctrl-C worker):
    (the results, that thread's ident, the idents the field was called on)."""
    seen = []

    def field(x, y, z, t):
        seen.append(threading.get_ident())
        return (3.0, 0.0, 0.0) if z < 100.0 else (0.0, 2.0, 0.0)

    wind = chute.Wind()
    wind.set_gust("3d", 6.0, 50.0, 200.0)
    wind.set_mean_field(field)
    sim = X.case_p(1, wind)
    sim.set_level_release((0, 0, 150), (0, 0, -19.2))
    mc = chute.MonteCarlo(sim, wind)
    mc.samples, mc.seed, mc.step, mc.threads = 3, 11, 0.01, threads
    box = {}

    def target():
        box["ident"] = threading.get_ident()
        box["res"] = mc.run(progress=False)
    t = threading.Thread(target=target)
    t.start()
    t.join()
    return box["res"], box["ident"], set(seen), len(seen)


def test_one_thread_calls_back_on_the_calling_thread():
    res1, caller, idents, calls = _run_on_a_thread(1)
    assert calls > 3000  # ~800 steps x 4 stages per sample
    assert idents == {caller}
    res2, caller2, idents2, _ = _run_on_a_thread(2)
    assert caller2 not in idents2 and len(idents2) >= 1  # the library's workers
    assert res1.data.tobytes() == res2.data.tobytes()
    assert np.all(res1.ok)
