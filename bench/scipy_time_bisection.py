#!/usr/bin/env python3
"""Side-by-side: the time-domain bisection for a_cr of GouPitan2 (damped, 1 mm), liftdyn vs SciPy.

Both bisect on a between diverging and non-diverging 500 s runs of X' = A(a) X from the disturbance of
paper 1, Sec. 4 (alpha0 = 0.24 deg, theta0 = 0.2 deg, at rest), with the rule of
include/liftdyn/divergence.hpp: a run diverges when sqrt(alpha^2 + theta^2) reaches 2 times its initial
value (a terminal event of solve_ivp; liftdyn tests it at the end of every RK45 step), otherwise it does
not. Same integrator family (Dormand-Prince RK45), same tolerances (rtol 1e-6, atol 1e-9), same bracket
search from a0 (doubled / halved) and the same 1 mm tolerance; a_cr is the smallest non-diverging a.

A(a) comes from liftdyn itself: `liftdyn stability --format json` exports the state matrix, and its
entries are polynomials of degree <= 2 in a (Eqs. 12), so three exports (a = 1, 2, 3) give A(a) exactly
for every a; the fit is checked against a fourth export at a0. The liftdyn side is BM_TimeBisection/0
of bench/time_bench (RK45), run in the same session. Run with Debian's python3 (/usr/bin/python3):
  /usr/bin/python3 bench/scipy_time_bisection.py build-bench
"""
import json
import math
import statistics
import subprocess
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

BUILD = sys.argv[1] if len(sys.argv) > 1 else "build-bench"
CLI = f"{BUILD}/apps/liftdyn/liftdyn"
BENCH = f"{BUILD}/bench/time_bench"
LIFT = "GouPitan2"
T_END = 500.0          # s, paper 1 Sec. 4
GROWTH = 2.0           # DivergenceRule::growth_factor
RTOL, ATOL = 1e-6, 1e-9  # Rk45Options defaults
TOLERANCE = 1e-3       # m, DivergenceBisectionOptions::tolerance
A_MIN, A_MAX = 1e-3, 1e3
ALPHA, THETA = 5, 7    # position_index(kAlpha), position_index(kTheta) in the state order of Eq. (15)
ROUNDS = 3


def exported_matrix(a):
    out = subprocess.run([CLI, "stability", "--lift", LIFT, "--a", repr(a), "--format", "json"],
                         check=True, capture_output=True, text=True).stdout
    return np.array(json.loads(out)["state_matrix"])


def state_matrix_family():
    """A(a) = A0 + a A1 + a^2 A2 from exports at a = 1, 2, 3."""
    m1, m2, m3 = (exported_matrix(a) for a in (1.0, 2.0, 3.0))
    a2 = (m3 - 2.0 * m2 + m1) / 2.0
    a1 = m2 - m1 - 3.0 * a2
    a0 = m1 - a1 - a2
    return lambda a: a0 + a * a1 + a * a * a2


def initial_state():
    x0 = np.zeros(14)
    x0[ALPHA] = math.radians(0.24)
    x0[THETA] = math.radians(0.2)
    return x0


def diverges(A, x0):
    threshold = GROWTH * math.hypot(x0[ALPHA], x0[THETA])

    def event(t, x):
        return math.hypot(x[ALPHA], x[THETA]) - threshold
    event.terminal = True
    event.direction = 1.0
    sol = solve_ivp(lambda t, x: A @ x, (0.0, T_END), x0, method="RK45", rtol=RTOL, atol=ATOL, events=event)
    if sol.status < 0:
        raise RuntimeError(sol.message)
    return sol.status == 1, sol.nfev


def bisect(family, a_start, x0):
    runs, nfev = 0, 0
    a_div, a_stable = 0.0, math.inf

    def run(a):
        nonlocal runs, nfev, a_div, a_stable
        d, n = diverges(family(a), x0)
        runs += 1
        nfev += n
        if d:
            a_div = max(a_div, a)
        else:
            a_stable = min(a_stable, a)
        return d

    a = a_start
    if run(a):
        while a < A_MAX:
            a = min(2.0 * a, A_MAX)
            if not run(a):
                break
    else:
        while a > A_MIN:
            a = max(0.5 * a, A_MIN)
            if run(a):
                break
    while a_stable - a_div > TOLERANCE:
        run(0.5 * (a_div + a_stable))
    return a_stable, a_div, runs, nfev


def liftdyn_bisection_ms():
    out = subprocess.run([BENCH, "--benchmark_filter=BM_TimeBisection/0", "--benchmark_format=json",
                          "--benchmark_repetitions=5", "--benchmark_report_aggregates_only=true"],
                         check=True, capture_output=True, text=True).stdout
    for b in json.loads(out)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            return b["real_time"]
    raise RuntimeError("no median in the benchmark output")


def main():
    family = state_matrix_family()
    a0 = 36.2
    fit_error = np.abs(family(a0) - exported_matrix(a0)).max() / np.abs(exported_matrix(a0)).max()
    print(f"A(a) fit vs export at a0: max relative deviation {fit_error:.1e}")
    x0 = initial_state()
    ours = json.loads(subprocess.run([CLI, "critical", "--lift", LIFT, "--method", "time", "--integrator", "rk45",
                                      "--format", "json"], check=True, capture_output=True, text=True).stdout)
    scipy_times, liftdyn_times = [], []
    for _ in range(ROUNDS):
        start = time.perf_counter()
        a_cr, a_div, runs, nfev = bisect(family, a0, x0)
        scipy_times.append((time.perf_counter() - start) * 1e3)
        liftdyn_times.append(liftdyn_bisection_ms())
    s, l = statistics.median(scipy_times), statistics.median(liftdyn_times)
    print(f"a_cr: scipy {a_cr:.4f} m (diverging at {a_div:.4f} m, {runs} runs, {nfev} rhs evaluations); "
          f"liftdyn {ours['a_cr']:.4f} m ({ours['evaluations']} runs)")
    print(f"scipy solve_ivp RK45 bisection   median {s:10.1f} ms")
    print(f"liftdyn RK45 bisection           median {l:10.1f} ms   ratio scipy/liftdyn = {s / l:.0f}x")


if __name__ == "__main__":
    main()
