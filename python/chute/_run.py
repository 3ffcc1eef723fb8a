"""Long C calls made interruptible by Ctrl-C.

ctypes releases the GIL during a foreign call, but Python runs its SIGINT handler only on
the main thread between bytecodes, so a Ctrl-C during a minutes-long chute_mc_run would wait
for its end. Instead the call runs on a worker thread while the main thread waits on it in
short slices; a KeyboardInterrupt raised there calls the library's cancel function
(chute_mc_cancel / chute_sim_interrupt: one atomic store, safe from any thread), and the
worker's call then returns CHUTE_E_CANCELLED with the finished work kept. No C code ever
runs in a signal handler and the process's SIGINT disposition is left alone.
"""
from __future__ import annotations

import threading


def run_interruptible(call, cancel):
    """Runs call() -> status; returns (status, interrupted). Off the main thread: a plain call."""
    if threading.current_thread() is not threading.main_thread():
        return call(), False
    box = {}
    done = threading.Event()

    def target():
        try:
            box["rc"] = call()
        except BaseException as e:  # never lose an error of the worker
            box["exc"] = e
        finally:
            done.set()

    # Waiting on an Event, not on Thread.join: a KeyboardInterrupt inside join() can leave the
    # thread's state lock released early, so that is_alive() says False while it still runs.
    t = threading.Thread(target=target, name="chute-run", daemon=True)
    interrupted = False
    t.start()
    while not done.is_set():
        try:
            done.wait(0.05)
        except KeyboardInterrupt:
            cancel()
            interrupted = True
    t.join()
    if "exc" in box:
        raise box["exc"]
    return box["rc"], interrupted
