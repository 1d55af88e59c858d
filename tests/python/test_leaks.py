"""Reference counts and memory stay flat over 1e5 calls (a leak of one object or one 14 x 14 array
per call would show as a refcount drift or as megabytes of resident memory)."""

import gc
import resource
import sys

import numpy as np

import liftdyn


def resident_kib():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * resource.getpagesize() // 1024


def test_refcounts_and_memory_are_flat_over_1e5_calls(lifts):
    p = lifts["GouPitan2"]
    designs = {**p.to_dict(), "K": np.full(1, p.K)}
    calls = [lambda: liftdyn.state_matrix(p, 20.0), lambda: liftdyn.a_cr_eq18(p), p.to_dict,
             lambda: liftdyn.crane.Pendulum(7.0).period()]
    vectorised = lambda: liftdyn.stable(designs, 20.0, threads=1)  # noqa: E731
    for call in calls + [vectorised]:
        call()
    gc.collect()
    before = (sys.getrefcount(p), sys.getrefcount(designs["K"]), resident_kib(), len(gc.get_objects()))
    for i in range(25_000):  # 4 calls each: 1e5 calls, and 2500 vectorised ones (a dict of arrays each)
        for call in calls:
            call()
        if i % 10 == 0:
            vectorised()
    gc.collect()
    after = (sys.getrefcount(p), sys.getrefcount(designs["K"]), resident_kib(), len(gc.get_objects()))
    assert after[:2] == before[:2]
    assert after[2] - before[2] < 2048, f"resident memory grew by {after[2] - before[2]} KiB"
    assert after[3] - before[3] < 100
