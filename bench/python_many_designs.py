#!/usr/bin/env python3
"""The certified verdict and the eigen critical distance over many designs, from Python, against NumPy's
uncertified eigvals on the stacked state matrices, in one run.

Designs: GouPitan2 with K, C, t2, Cs, gamma1..3 scattered by 0.8-1.25 (seeded). Figures:
  1. stable(designs, a=30.0, threads=1): CPU time per design (time.process_time), against
     numpy.linalg.eigvals on the stacked (n, 14, 14) state matrices of the same designs + max Re < 0.
  2. stable() over 1e6 designs with threads=2: wall time (target <= 3 s on the 2 cores).
  3. a_cr_eigen(designs, threads=1): designs per CPU second (target >= 1e5).
  4. `liftdyn uncertainty --spec data/uncertainty_example.csv --criterion eigen --samples 1000000`: wall time (target <= 10 s on 2 cores).
Each of 1 and 3 alternates ROUNDS times with the NumPy side; medians are printed. The machine may be
shared: CPU times are the comparable figures (CPU time / 2 is the wall time of an idle 2-core machine
at best), wall times are printed with the load average.
Run: /usr/bin/python3 bench/python_many_designs.py BUILD (a build with -DLIFTDYN_PYTHON=ON).
"""
import os
import resource
import statistics
import subprocess
import sys
import time

import numpy as np

BUILD = sys.argv[1] if len(sys.argv) > 1 else "build-bench"
sys.path.insert(0, f"{BUILD}/python")
import liftdyn  # noqa: E402

ROUNDS = 5
N_CPU = 20000
N_NUMPY = 2000
N_WALL = 1_000_000


def designs(p, n, seed=2024):
    rng = np.random.default_rng(seed)
    base = {k: v for k, v in p.to_dict().items() if k != "name"}
    d = {f: np.full(n, float(v)) for f, v in base.items()}
    for f in ("K", "C", "t2", "Cs", "gamma1", "gamma2", "gamma3"):
        d[f] = d[f] * rng.uniform(0.8, 1.25, n)
    return d


def cpu(call):
    start = time.process_time()
    result = call()
    return time.process_time() - start, result


def main():
    p = liftdyn.bundled_lifts()["GouPitan2"]
    d = designs(p, N_CPU)
    sub = {f: v[:N_NUMPY] for f, v in d.items()}
    stack = np.array([liftdyn.state_matrix(liftdyn.LiftParameters(**{f: float(v[i]) for f, v in sub.items()}), 30.0)
                      for i in range(N_NUMPY)])
    verdicts = liftdyn.stable(sub, 30.0, threads=1)
    numpy_verdicts = np.linalg.eigvals(stack).real.max(axis=1) < 0.0
    agree = all(v is None or v == n for v, n in zip(verdicts, numpy_verdicts))
    stable_t, numpy_t, acr_t = [], [], []
    for _ in range(ROUNDS):
        t, _ = cpu(lambda: liftdyn.stable(d, 30.0, threads=1))
        stable_t.append(t / N_CPU * 1e6)
        t, _ = cpu(lambda: np.linalg.eigvals(stack).real.max(axis=1) < 0.0)
        numpy_t.append(t / N_NUMPY * 1e6)
        t, result = cpu(lambda: liftdyn.a_cr_eigen(d, threads=1))
        acr_t.append(N_CPU / t)
    s, n, a = (statistics.median(x) for x in (stable_t, numpy_t, acr_t))
    print(f"CPU-time medians of {ROUNDS} alternating rounds, load average {os.getloadavg()[0]:.1f}")
    print(f"stable(designs, 30 m, threads=1), {N_CPU} designs   {s:8.3f} us/design")
    print(f"numpy eigvals on the stacked (n, 14, 14) + max Re < 0 {n:8.3f} us/matrix   ratio numpy/liftdyn = "
          f"{n / s:.1f}x (verdicts agree where certified: {agree})")
    print(f"a_cr_eigen(designs, threads=1)                       {a:8.0f} designs/s (target >= 1e5)")
    big = designs(p, N_WALL, seed=7)
    start, start_cpu = time.perf_counter(), time.process_time()
    v = liftdyn.stable(big, 30.0, threads=2)
    wall, used = time.perf_counter() - start, time.process_time() - start_cpu
    print(f"stable() over {N_WALL} designs, threads=2            {wall:8.2f} s wall, {used:.2f} s CPU (target <= 3 s "
          f"wall), {sum(x is None for x in v)} unresolved, load average {os.getloadavg()[0]:.1f}")
    start, start_cpu = time.perf_counter(), resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([f"{BUILD}/apps/liftdyn/liftdyn", "uncertainty", "--lift", "GouPitan2", "--spec",
                    "data/uncertainty_example.csv", "--seed", "1", "--criterion", "eigen", "--samples", "1000000",
                    "--threads", "2"], check=True, stdout=subprocess.DEVNULL)
    wall, end_cpu = time.perf_counter() - start, resource.getrusage(resource.RUSAGE_CHILDREN)
    used = end_cpu.ru_utime + end_cpu.ru_stime - start_cpu.ru_utime - start_cpu.ru_stime
    print(f"uncertainty --criterion eigen --samples 1000000      {wall:8.2f} s wall, {used:.2f} s CPU (target <= 10 s "
          f"wall), load average {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
