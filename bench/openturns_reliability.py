#!/usr/bin/env python3
"""Side by side: OpenTURNS and liftdyn on the same limit state and spec (docs/reliability-analysis.md).

g = a0 - n_required a_cr, a_cr^2 = 2 Cs / K + 2 Cs R^2 / ((2 + t1) C) (the static criterion), the inputs
of data/uncertainty_example.csv (normal, lognormal with median and sigma, uniform, triangular, truncated
where the spec says). OpenTURNS runs FORM (Abdo-Rackwitz), SORM (Breitung, Hohenbichler, Tvedt) and subset
sampling; liftdyn the same methods through its command line. Prints Pf, the interval where there is one,
the evaluations and the wall time of each.

Needs OpenTURNS (`python3 -m venv venv && venv/bin/pip install openturns`, then run with venv/bin/python);
without it the script says so and exits 0. Not a test: nothing in ctest runs it.

Usage: openturns_reliability.py [build dir with apps/liftdyn/liftdyn] [n_required]
"""
import csv
import json
import math
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SPEC = os.path.join(ROOT, "data", "uncertainty_example.csv")


def read_spec(path):
    rows = []
    with open(path, newline="") as f:
        lines = [line for line in f if not line.lstrip().startswith("#")]
    for row in csv.DictReader(lines):
        rows.append(row)
    return rows


def marginal(ot, row):
    kind = row["distribution"]
    p = [float(row[k]) for k in ("p1", "p2", "p3") if row[k].strip()]
    if kind == "normal":
        d = ot.Normal(p[0], p[1])
    elif kind == "lognormal":  # the spec's lognormal: median p1, sigma p2 of ln x
        d = ot.LogNormal(math.log(p[0]), p[1], 0.0)
    elif kind == "uniform":
        d = ot.Uniform(p[0], p[1])
    elif kind == "triangular":  # spec: low, mode, high; OpenTURNS: a, m, b
        d = ot.Triangular(p[0], p[1], p[2])
    else:
        raise ValueError(f"unknown distribution {kind}")
    lower, upper = row["lower"].strip(), row["upper"].strip()
    if lower and upper:
        d = ot.TruncatedDistribution(d, ot.Interval(float(lower), float(upper)))
    elif lower:
        d = ot.TruncatedDistribution(d, float(lower), ot.TruncatedDistribution.LOWER)
    elif upper:
        d = ot.TruncatedDistribution(d, float(upper), ot.TruncatedDistribution.UPPER)
    return d


def liftdyn_run(cli, method, n_required, extra):
    start = time.perf_counter()
    out = subprocess.run([cli, "reliability", "--lift", "GouPitan2", "--spec", SPEC, "--method", method,
                          "--n-required", str(n_required), "--format", "json", *extra],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out), time.perf_counter() - start


def main():
    try:
        import openturns as ot
    except ImportError:
        print("openturns is not installed: python3 -m venv venv && venv/bin/pip install openturns, then run "
              "this script with venv/bin/python. Nothing compared.")
        return 0
    build = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build")
    n_required = float(sys.argv[2]) if len(sys.argv) > 2 else 1.85
    cli = os.path.join(build, "apps", "liftdyn", "liftdyn")
    rows = read_spec(SPEC)
    names = [r["parameter"] for r in rows]
    joint = getattr(ot, "JointDistribution", None) or ot.ComposedDistribution  # renamed in OpenTURNS 1.24
    distribution = joint([marginal(ot, r) for r in rows])

    def g(x):
        v = dict(zip(names, x))
        a2 = 2.0 * v["Cs"] / v["K"] + 2.0 * v["Cs"] * v["R"] ** 2 / ((2.0 + v["t1"]) * v["C"])
        return [v["a0"] - n_required * math.sqrt(a2)]

    function = ot.PythonFunction(len(names), 1, g)
    # Finite-difference steps scaled to each input's spread: OpenTURNS' defaults (relative to 1) make the
    # Hessian of an input of 5e9 N m/rad meaningless (SORM then reports curvatures of 1e9).
    sd = [distribution.getMarginal(i).getStandardDeviation()[0] for i in range(len(names))]
    function.setGradient(ot.CenteredFiniteDifferenceGradient([1e-5 * s for s in sd], function.getEvaluation()))
    function.setHessian(ot.CenteredFiniteDifferenceHessian([1e-3 * s for s in sd], function.getEvaluation()))
    model = ot.MemoizeFunction(function)
    vector = ot.CompositeRandomVector(model, ot.RandomVector(distribution))
    event = ot.ThresholdEvent(vector, ot.LessOrEqual(), 0.0)
    print(f"GouPitan2, {SPEC}, n_required = {n_required}, static criterion; OpenTURNS {ot.__version__}")
    print(f"{'method':<28} {'Pf':>12} {'95 % interval':>27} {'evaluations':>12} {'wall [s]':>9}")

    def show(name, pf, lo, hi, evaluations, seconds):
        interval = f"[{lo:.4g}, {hi:.4g}]" if lo is not None else "-"
        print(f"{name:<28} {pf:>12.5g} {interval:>27} {evaluations:>12} {seconds:>9.3f}")

    for label, algorithm in (("FORM", ot.FORM), ("SORM", ot.SORM)):
        model.clearHistory()
        start = time.perf_counter()
        solver = ot.AbdoRackwitz()
        solver.setMaximumIterationNumber(1000)
        solver.setStartingPoint(distribution.getMean())
        try:
            run = algorithm(solver, event)  # OpenTURNS >= 1.23: the start is the solver's
        except TypeError:
            run = algorithm(solver, event, distribution.getMean())
        run.run()
        seconds = time.perf_counter() - start
        result = run.getResult()
        evaluations = model.getInputHistory().getSize()
        if label == "FORM":
            show("OpenTURNS FORM", result.getEventProbability(), None, None, evaluations, seconds)
        else:
            for formula in ("Breitung", "Hohenbichler", "Tvedt"):
                try:
                    pf = getattr(result, f"getEventProbability{formula}")()
                except RuntimeError as error:
                    print(f"OpenTURNS SORM ({formula}): not defined ({str(error).splitlines()[0][:80]})")
                    continue
                show(f"OpenTURNS SORM ({formula})", pf, None, None, evaluations, seconds)
    model.clearHistory()
    ot.RandomGenerator.SetSeed(1)
    start = time.perf_counter()
    subset = ot.SubsetSampling(event)
    subset.setMaximumOuterSampling(2000)
    subset.setBlockSize(1)
    subset.run()
    seconds = time.perf_counter() - start
    result = subset.getResult()
    pf = result.getProbabilityEstimate()
    half = 1.959963984540054 * pf * result.getCoefficientOfVariation()  # OpenTURNS' normal interval
    show("OpenTURNS subset (N = 2000)", pf, pf - half, pf + half, model.getInputHistory().getSize(), seconds)

    for label, method, extra in (("liftdyn FORM", "form", ["--design-points", "1"]),
                                 ("liftdyn SORM (Tvedt)", "sorm", ["--design-points", "1"]),
                                 ("liftdyn importance (N = 4000)", "importance", ["--samples", "4000"]),
                                 ("liftdyn subset (N = 2000)", "subset", ["--samples", "2000", "--seed", "1"])):
        j, seconds = liftdyn_run(cli, method, n_required, extra)
        show(label, j["pf"], j["pf_ci95_lower"], j["pf_ci95_upper"], j["model_evaluations"], seconds)
    print("liftdyn's wall time includes starting the program and reading the files (a few ms).")
    return 0


if __name__ == "__main__":
    sys.exit(main())
