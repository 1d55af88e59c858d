#!/usr/bin/env python3
"""Side by side in one run: the Python module against the same calls in C++ (bench/python_bench),
and the vectorised a_cr_static over many designs against a Python loop and against NumPy/SciPy.

  1. Call overhead: liftdyn.state_matrix(p, a) and liftdyn.stability(p, a) from Python (timeit)
     minus BM_PyStateMatrix / BM_PyStability, which do exactly the binding's work in C++. Rounds
     alternate between the two; medians of ROUNDS rounds. Targets: 2 us and 5 us.
  2. a_cr_static over N designs (default 1e6; GouPitan2 with K, C, t2, Cs scattered by 0.8-1.25):
     one vectorised call (all cores) against
       - a Python loop of the scalar call over prebuilt LiftParameters (timed on LOOP designs and
         scaled to N: the loop's cost is linear in N);
       - NumPy/SciPy per design: numpy.linalg.det of S(a) (Eqs. 12, assembled in NumPy) inside
         scipy.optimize.brentq on [1e-3, 1000] m (timed on SCIPY designs, scaled to N);
       - NumPy vectorised: det S(a) = c0 + c2 a^2 (even quadratic in a, coefficient_search.hpp) from
         batched numpy.linalg.det at two a per design, root sqrt(-c0/c2), on all N designs.
     Targets: >= 50x the loop, >= 20x the faster NumPy/SciPy formulation.
Run: /usr/bin/python3 bench/python_overhead.py BUILD (a build with -DLIFTDYN_PYTHON=ON
-DLIFTDYN_BUILD_BENCHMARKS=ON; bench/run_benchmarks.sh does this).
"""
import json
import os
import statistics
import subprocess
import sys
import time
import timeit

import numpy as np
from scipy.optimize import brentq

BUILD = sys.argv[1] if len(sys.argv) > 1 else "build-bench"
sys.path.insert(0, os.path.join(BUILD, "python"))
import liftdyn  # noqa: E402

ROUNDS = 5
N = int(float(os.environ.get("LIFTDYN_BENCH_DESIGNS", "1e6")))
LOOP = min(N, 20000)
SCIPY = min(N, 300)


def cpp_us():
    out = subprocess.run([f"{BUILD}/bench/python_bench", "--benchmark_format=json", "--benchmark_min_time=0.2"],
                         check=True, capture_output=True, text=True).stdout
    return {b["name"]: b["real_time"] / 1e3 for b in json.loads(out)["benchmarks"]}


def python_us(call, number):
    return timeit.timeit(call, number=number) / number * 1e6


def overhead(p):
    rows = {"state_matrix": ([], []), "stability": ([], [])}
    for _ in range(ROUNDS):
        rows["state_matrix"][0].append(python_us(lambda: liftdyn.state_matrix(p, p.a0), 20000))
        rows["stability"][0].append(python_us(lambda: liftdyn.stability(p, p.a0), 3000))
        c = cpp_us()
        rows["state_matrix"][1].append(c["BM_PyStateMatrix"])
        rows["stability"][1].append(c["BM_PyStability"])
    print(f"call overhead ({ROUNDS} alternating rounds, medians)")
    for name, target in (("state_matrix", 2.0), ("stability", 5.0)):
        py, cpp = (statistics.median(x) for x in rows[name])
        print(f"  {name:13s} python {py:8.2f} us   C++ {cpp:8.2f} us   overhead {py - cpp:6.2f} us"
              f"   (target <= {target:g} us: {'met' if py - cpp <= target else 'NOT met'})")


def stiffness(d, a):
    """S(a) of paper 1, Eqs. (12) (model eq12) for arrays of designs d: shape (n, 7, 7)."""
    n = len(d["K"])
    K, R, C, t1, t2, Cs, Js, J3 = (d[f] for f in ("K", "R", "C", "t1", "t2", "Cs", "Js", "J3"))
    ws2 = 10.0 * 9.80665 * d["h"] / d["L"] ** 2
    k_phi = K * R**2 * (1 + t2) + (1 + t1) * C
    S = np.zeros((n, 7, 7))
    f1, f2, al, th, y1, y2, y3 = range(7)
    S[:, f1, f1] = S[:, f2, f2] = k_phi
    S[:, f1, f2] = S[:, f2, f1] = -C
    S[:, f1, al] = S[:, al, f1] = -0.5 * a * K * R
    S[:, f2, al] = S[:, al, f2] = 0.5 * a * K * R
    S[:, f1, y1] = S[:, f2, y1] = S[:, y1, f1] = S[:, y1, f2] = -K * R
    S[:, f1, y2] = S[:, f2, y3] = S[:, y2, f1] = S[:, y3, f2] = t2 * K * R
    S[:, al, al] = 0.5 * a * a * K - Cs
    S[:, al, th] = Cs - Js * ws2
    S[:, th, :] = S[:, al, :]
    S[:, th, th] = (J3 + Js) * ws2 + Cs
    S[:, y1, y1] = 2.0 * K
    S[:, y2, y2] = S[:, y3, y3] = t2 * K
    return S


def numpy_vectorised(d, chunk=100000):
    roots = np.empty(len(d["K"]))
    a1 = np.sqrt(2.0 * d["Cs"] / d["K"])  # a'' of Eq. (29), the scale of the root
    for s in range(0, len(roots), chunk):
        part = {f: v[s:s + chunk] for f, v in d.items()}
        x1 = a1[s:s + chunk]
        d1 = np.linalg.det(stiffness(part, x1))
        d2 = np.linalg.det(stiffness(part, 2 * x1))
        c2 = (d2 - d1) / (3 * x1**2)
        roots[s:s + chunk] = np.sqrt(-(d1 - c2 * x1**2) / c2)
    return roots


def numpy_scipy_per_design(d, i):
    one = {f: v[i:i + 1] for f, v in d.items()}
    return brentq(lambda a: np.linalg.det(stiffness(one, a)[0]), 1e-3, 1000.0, xtol=1e-12, rtol=1e-13)


def vectorised(p):
    rng = np.random.default_rng(2024)
    base = {k: v for k, v in p.to_dict().items() if k != "name"}
    d = {f: np.full(N, float(v)) for f, v in base.items()}
    for f in ("K", "C", "t2", "Cs"):
        d[f] = d[f] * rng.uniform(0.8, 1.25, N)
    # Seven calls, the median: steady state, as in a loop that rebinds one result. The first two calls
    # also pay for fresh pages for their 13 MB of outputs (the previous result is alive during a call),
    # 16-30 ms on the development VM; they are printed too.
    times = []
    for _ in range(7):
        start = time.perf_counter()
        result = liftdyn.a_cr_static(d)
        times.append(time.perf_counter() - start)
    t_vec = statistics.median(times)
    t_first = times[0]
    assert result.found.all()
    ps = [liftdyn.LiftParameters(**{f: v[i] for f, v in d.items()}) for i in range(LOOP)]
    start = time.perf_counter()
    loop = [liftdyn.a_cr_static(q).a_cr for q in ps]
    t_loop = (time.perf_counter() - start) / LOOP * N
    assert np.array_equal(loop, result.a_cr[:LOOP])
    start = time.perf_counter()
    scipy_roots = [numpy_scipy_per_design(d, i) for i in range(SCIPY)]
    t_scipy = (time.perf_counter() - start) / SCIPY * N
    start = time.perf_counter()
    numpy_roots = numpy_vectorised(d)
    t_numpy = time.perf_counter() - start
    dev_numpy = np.max(np.abs(numpy_roots / result.a_cr - 1))
    dev_scipy = np.max(np.abs(np.array(scipy_roots) / result.a_cr[:SCIPY] - 1))
    best = min(t_scipy, t_numpy)
    print(f"a_cr_static over {N} designs ({os.cpu_count()} cores)")
    print(f"  liftdyn vectorised (one call)       {t_vec:9.3f} s   median of 7 (the first call: {t_first:.3f} s,"
          f" {t_loop / t_first:.1f}x the loop)")
    print(f"  Python loop of the scalar call      {t_loop:9.3f} s   ({LOOP} designs timed)   ratio {t_loop / t_vec:7.1f}x"
          f" (target >= 50x: {'met' if t_loop / t_vec >= 50 else 'NOT met'})")
    print(f"  NumPy det + SciPy brentq per design {t_scipy:9.3f} s   ({SCIPY} designs timed)    ratio {t_scipy / t_vec:7.1f}x"
          f"   max rel. deviation from liftdyn {dev_scipy:.1e}")
    print(f"  NumPy vectorised det S = c0 + c2 a^2 {t_numpy:8.3f} s   (all designs)          ratio {t_numpy / t_vec:7.1f}x"
          f"   max rel. deviation from liftdyn {dev_numpy:.1e}")
    print(f"  against the faster NumPy/SciPy formulation: {best / t_vec:.1f}x"
          f" (target >= 20x: {'met' if best / t_vec >= 20 else 'NOT met'})")


def main():
    p = liftdyn.bundled_lifts()["GouPitan2"]
    overhead(p)
    vectorised(p)


if __name__ == "__main__":
    main()
