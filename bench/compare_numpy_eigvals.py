#!/usr/bin/env python3
"""Side-by-side: deciding stability of one ship-lift design from its eigenvalues, liftdyn vs NumPy.

Both work on the same 14x14 state matrix A (GouPitan2 at a = a0, exported by `liftdyn stability
--format json`). NumPy's task: numpy.linalg.eigvals(A) and max(Re) < 0 on the ready matrix. liftdyn's:
BM_AssembleAndDecide (assembles A from the parameters too) and BM_EigenvaluesOnly of
bench/stability_bench. The two are timed alternately in one run; medians and ratios are printed.
Run with Debian's python3 (/usr/bin/python3) after building with -DLIFTDYN_BUILD_BENCHMARKS=ON.
"""
import json
import statistics
import subprocess
import sys
import timeit

import numpy as np

BUILD = sys.argv[1] if len(sys.argv) > 1 else "build-bench"
CLI = f"{BUILD}/apps/liftdyn/liftdyn"
BENCH = f"{BUILD}/bench/stability_bench"
ROUNDS = 5


def numpy_decide_us(A, number=20000):
    def decide():
        return np.linalg.eigvals(A).real.max() < 0.0
    return timeit.timeit(decide, number=number) / number * 1e6


def liftdyn_us():
    out = subprocess.run([BENCH, "--benchmark_filter=BM_AssembleAndDecide|BM_EigenvaluesOnly",
                          "--benchmark_format=json", "--benchmark_min_time=0.2"],
                         check=True, capture_output=True, text=True).stdout
    return {b["name"]: b["real_time"] / 1e3 for b in json.loads(out)["benchmarks"]}


def main():
    report = json.loads(subprocess.run([CLI, "stability", "--lift", "GouPitan2", "--a", "36.2", "--format", "json"],
                                       check=True, capture_output=True, text=True).stdout)
    A = np.array(report["state_matrix"])
    ours = np.sort_complex(np.array([complex(*z) for z in report["eigenvalues"]]))
    theirs = np.sort_complex(np.linalg.eigvals(A))
    print(f"max |lambda_liftdyn - lambda_numpy| = {np.abs(ours - theirs).max():.2e} 1/s")
    numpy_times, decide_times, eig_times = [], [], []
    for _ in range(ROUNDS):
        numpy_times.append(numpy_decide_us(A))
        t = liftdyn_us()
        decide_times.append(t["BM_AssembleAndDecide"])
        eig_times.append(t["BM_EigenvaluesOnly"])
    n, d, e = (statistics.median(x) for x in (numpy_times, decide_times, eig_times))
    print(f"numpy.linalg.eigvals + decide      median {n:8.2f} us")
    print(f"liftdyn assemble A + decide         median {d:8.2f} us   ratio numpy/liftdyn = {n / d:.2f}x")
    print(f"liftdyn eigenvalues only            median {e:8.2f} us   ratio numpy/liftdyn = {n / e:.2f}x")


if __name__ == "__main__":
    main()
