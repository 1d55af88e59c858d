#!/usr/bin/env python3
"""Side-by-side: deciding stability of one ship-lift design from its eigenvalues, liftdyn vs NumPy.

Both work on the same 14x14 state matrix A (GouPitan2 at a = a0, exported by `liftdyn stability
--format json`). liftdyn's decision from the parameters is model_verdict(p, a) (BM_ModelVerdict of
bench/stability_bench: the energy verdict of shiplift/energy_verdict.hpp, proved from a certified Cholesky
of the symmetrised stiffness); from the assembled A it is spectral_verdict(A) (BM_AssembleAndDecide):
every eigenvalue with its error bound 14 u ||A||_F kappa_i from the right and left eigenvectors. The same work in SciPy: scipy.linalg.eig(A, left=True)
and kappa_i = ||x_i|| ||y_i|| / |y_i^H x_i|, then Re(lambda_i) + bound_i < 0 for all i. NumPy's
uncertified numpy.linalg.eigvals(A) and max(Re) < 0 is set beside BM_EigenvaluesOnly and beside the
certified decision (the target of docs/benchmarks.md: the certified verdict >= 8x faster). The sides are
timed alternately in one run; every figure is CPU time (time.process_time, Google Benchmark's cpu_time),
so that a machine shared with other work inflates neither side; medians and ratios are printed.
Run with Debian's python3 (/usr/bin/python3) after building with -DLIFTDYN_BUILD_BENCHMARKS=ON.
"""
import json
import statistics
import subprocess
import sys
import time
import timeit

import numpy as np
import scipy.linalg

BUILD = sys.argv[1] if len(sys.argv) > 1 else "build-bench"
CLI = f"{BUILD}/apps/liftdyn/liftdyn"
BENCH = f"{BUILD}/bench/stability_bench"
ROUNDS = 5


def numpy_decide_us(A, number=20000):
    def decide():
        return np.linalg.eigvals(A).real.max() < 0.0
    return timeit.timeit(decide, number=number, timer=time.process_time) / number * 1e6


def scipy_certified_decide_us(A, number=5000):
    u = np.finfo(float).eps / 2
    backward_error = 14 * u * np.linalg.norm(A)

    def decide():
        lam, y, x = scipy.linalg.eig(A, left=True, right=True)
        kappa = np.linalg.norm(x, axis=0) * np.linalg.norm(y, axis=0) / np.abs(np.sum(y.conj() * x, axis=0))
        return bool(np.all(lam.real + backward_error * kappa < 0.0))
    return timeit.timeit(decide, number=number, timer=time.process_time) / number * 1e6


def liftdyn_us():
    out = subprocess.run([BENCH, "--benchmark_filter=BM_ModelVerdict|BM_AssembleAndDecide|BM_EigenvaluesOnly",
                          "--benchmark_format=json", "--benchmark_min_time=0.2"],
                         check=True, capture_output=True, text=True).stdout
    return {b["name"]: b["cpu_time"] / 1e3 for b in json.loads(out)["benchmarks"]}


def main():
    report = json.loads(subprocess.run([CLI, "stability", "--lift", "GouPitan2", "--a", "36.2", "--format", "json"],
                                       check=True, capture_output=True, text=True).stdout)
    A = np.array(report["state_matrix"])
    ours = np.sort_complex(np.array([complex(*z) for z in report["eigenvalues"]]))
    theirs = np.sort_complex(np.linalg.eigvals(A))
    print(f"max |lambda_liftdyn - lambda_numpy| = {np.abs(ours - theirs).max():.2e} 1/s")
    numpy_times, certified_times, decide_times, eig_times, unscreened_times, model_times = [], [], [], [], [], []
    for _ in range(ROUNDS):
        numpy_times.append(numpy_decide_us(A))
        certified_times.append(scipy_certified_decide_us(A))
        t = liftdyn_us()
        decide_times.append(t["BM_AssembleAndDecide"])
        eig_times.append(t["BM_EigenvaluesOnly"])
        unscreened_times.append(t["BM_AssembleAndDecideWithoutScreen"])
        model_times.append(t["BM_ModelVerdict"])
    n, c, d, e, w, m = (statistics.median(x)
                        for x in (numpy_times, certified_times, decide_times, eig_times, unscreened_times,
                                  model_times))
    print(f"CPU-time medians of {ROUNDS} alternating rounds")
    print(f"scipy eig (left, right) + bounds + decide  median {c:8.2f} us")
    print(f"liftdyn certified verdict from parameters  median {m:8.2f} us   ratio scipy/liftdyn = {c / m:.2f}x")
    print(f"liftdyn assemble A + certified decide      median {d:8.2f} us   ratio scipy/liftdyn = {c / d:.2f}x")
    print(f"liftdyn the same without the screen        median {w:8.2f} us   ratio scipy/liftdyn = {c / w:.2f}x")
    print(f"numpy.linalg.eigvals + max Re < 0          median {n:8.2f} us")
    print(f"liftdyn eigenvalues only                   median {e:8.2f} us   ratio numpy/liftdyn = {n / e:.2f}x")
    print(f"numpy eigvals (uncertified) / liftdyn certified verdict (model_verdict) = {n / m:.2f}x "
          "(target >= 8x, and <= 3 us)")
    print(f"numpy eigvals (uncertified) / liftdyn certified decide from A = {n / d:.2f}x")


if __name__ == "__main__":
    main()
