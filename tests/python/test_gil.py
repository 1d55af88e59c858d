"""Long calls release the GIL: a Python thread keeps running while another waits in the engine."""

import threading
import time

import numpy as np
import pytest

import liftdyn


@pytest.mark.parametrize("call", ["vectorised", "simulate"])
def test_python_runs_during_a_long_call(lifts, call):
    p = lifts["GouPitan2"]
    work = {
        "vectorised": lambda: liftdyn.a_cr_eigen({**p.to_dict(), "K": np.linspace(2e7, 4e7, 600)}, threads=1),
        "simulate": lambda: liftdyn.simulate(p, 18.5, t_end=50000.0, dt=10.0),
    }[call]
    inside = threading.Event()
    done = threading.Event()

    def worker():
        inside.set()
        work()
        done.set()

    thread = threading.Thread(target=worker)
    start = time.perf_counter()
    thread.start()
    inside.wait()
    last, gap = time.perf_counter(), 0.0
    while not done.is_set():  # a call holding the GIL would stop this loop for its whole duration
        now = time.perf_counter()
        gap, last = max(gap, now - last), now
    thread.join()
    duration = time.perf_counter() - start
    assert gap < 0.5 * duration, f"{call}: the main thread stalled {gap:.3f} s of {duration:.3f} s"
