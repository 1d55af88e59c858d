#!/usr/bin/env python3
"""Figures of docs/uncertainty.md from the CSV output of `liftdyn sensitivity`, `uncertainty` and `sobol`.

Usage: plot_uncertainty.py DATA_DIR FIGURE_DIR A0 N_REQUIRED LIFTDYN SPEC SEED
(scripts/figures.sh runs the commands and then this script; with LIFTDYN, SPEC and SEED, the ones of the
Monte Carlo run, this script counts the samples in the histogram's tails).
"""
import csv
import io
import subprocess
import sys
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    return float(text) if text not in ("", None) else None


def tornado(data, out):
    r = [x for x in rows(f"{data}/sensitivity_goupitan2.csv")]
    r = [x for x in r if abs(number(x["elasticity_static"]) or 0) > 1e-9 or abs(number(x["elasticity_eq18"]) or 0) > 1e-9]
    r.sort(key=lambda x: abs(number(x["elasticity_static"]) or 0))
    names = [x["parameter"] for x in r]
    y = range(len(r))
    fig, ax = plt.subplots(figsize=(6.4, 3.8))
    ax.barh([i + 0.2 for i in y], [number(x["elasticity_static"]) for x in r], height=0.4,
            label="model: det S(a) = 0")
    ax.barh([i - 0.2 for i in y], [number(x["elasticity_eq18"]) for x in r], height=0.4, label="Eq. (18) as printed")
    ax.set_yticks(list(y))
    ax.set_yticklabels(names)
    ax.axvline(0, color="k", lw=0.6)
    ax.set_xlabel("elasticity (p / a_cr) d a_cr / d p [-]")
    ax.set_title("GouPitan2: which input moves a_cr")
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(f"{out}/tornado_goupitan2.png", dpi=120)


def samples_above(liftdyn, spec, seed, samples, a0, x):
    """How many of the samples of `uncertainty --spec SPEC --seed SEED` have a_cr > x [m], exactly.

    a_cr does not depend on a0, so the same run with a0 held at A0 (a uniform on [A0, A0 (1 + 1e-12)],
    first in the spec as before, so every other input gets the same numbers) counts a0 / a_cr <
    n_required, i.e. a_cr > A0 / n_required: n_required = A0 / x counts the samples above x. Returns
    that count and the run's median, which must be the original run's (the same samples)."""
    lines = spec.read_text().splitlines()
    held = [f"a0,uniform,{a0!r},{a0 * (1 + 1e-12)!r},,," if line.startswith("a0,") else line for line in lines]
    if held == lines:
        raise SystemExit("plot_uncertainty.py: the spec has no a0 row to hold")
    with tempfile.NamedTemporaryFile("w", suffix=".csv") as f:
        f.write("\n".join(held) + "\n")
        f.flush()
        out = subprocess.run([liftdyn, "uncertainty", "--lift", "GouPitan2", "--spec", f.name, "--samples",
                              str(samples), "--seed", seed, "--n-required", repr(a0 / x), "--format", "csv"],
                             check=True, capture_output=True, text=True).stdout
    stats = {r["statistic"]: r for r in csv.DictReader(io.StringIO(out))}
    return int(stats["p_below_required"]["count"]), number(stats["q50_a_cr"]["value"])


def histogram(data, out, a0, n_required, liftdyn, spec, seed):
    """The 40 bins `uncertainty` prints span its 0.5 % and 99.5 % quantiles; the samples beyond them are
    drawn as two hatched overflow bins with their exact counts."""
    stats = {x["statistic"]: x for x in rows(f"{data}/uncertainty_goupitan2.csv")}
    bins = rows(f"{data}/uncertainty_histogram_goupitan2.csv")
    samples = int(stats["mean_a_cr"]["samples"])
    lo, hi = number(bins[0]["bin_lower"]), number(bins[-1]["bin_upper"])
    width = (hi - lo) / len(bins)
    above_lo, median_lo = samples_above(liftdyn, spec, seed, samples, a0, lo)
    above_hi, median_hi = samples_above(liftdyn, spec, seed, samples, a0, hi)
    median = number(stats["q50_a_cr"]["value"])
    if median_lo != median or median_hi != median:
        raise SystemExit(f"plot_uncertainty.py: holding a0 changed the samples (median {median} -> "
                         f"{median_lo}, {median_hi})")
    below, above = samples - above_lo, above_hi
    fig, ax = plt.subplots(figsize=(7.2, 4.8))
    for b in bins:
        ax.bar(number(b["bin_lower"]), int(b["count"]), width=width, align="edge", color="tab:blue",
               edgecolor="white", lw=0.3)
    # The overflow bins stand one bin apart from the histogram: they hold every sample beyond its range,
    # wherever it lies, so their place on the a_cr axis means nothing.
    for x, count, text in ((lo - 2 * width, below, f"a_cr < {lo:.2f} m"), (hi + width, above, f"a_cr >= {hi:.2f} m")):
        ax.bar(x, count, width=width, align="edge", color="0.85", edgecolor="0.3", hatch="///", lw=0.6)
        ax.annotate(f"{text}:\n{count:,} ({100 * count / samples:.2f} %)", (x + width / 2, count),
                    textcoords="offset points", xytext=(0, 4), ha="center", fontsize=7)
    overflow = Patch(facecolor="0.85", edgecolor="0.3", hatch="///",
                     label=f"overflow: every sample beyond [{lo:.2f}, {hi:.2f}] m "
                           "(about the 0.5 % and 99.5 % quantiles)")
    ax.axvline(a0 / n_required, color="tab:red", ls="--",
               label=f"a0 / n_required = {a0 / n_required:.2f} m: a_cr above it misses n = {n_required}")
    ax.axvline(median, color="k", lw=0.8, label=f"median a_cr = {median:.3f} m")
    ax.set_ylim(top=ax.get_ylim()[1] * 1.08)
    ax.set_xlim(lo - 6 * width, hi + 6 * width)
    ax.set_xlabel("a_cr [m] (static criterion)")
    ax.set_ylabel(f"samples per bin ({width * 100:.1f} cm)")
    p = stats["p_below_required"]
    ax.set_title(f"GouPitan2, {samples:,} samples: P(a0/a_cr < {n_required}) = {number(p['value']):.4f}"
                 f"\n(a0 = {a0} m lies far right of the histogram: P(a0 <= a_cr) = {number(stats['p_unstable']['value']):g})",
                 fontsize=9)
    # Below the axes: inside, the legend would cover bars.
    handles = ax.get_legend_handles_labels()[0] + [overflow]
    ax.legend(handles=handles, fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16))
    fig.tight_layout()
    fig.savefig(f"{out}/uncertainty_histogram_goupitan2.png", dpi=120)


def sobol(data, out):
    r = rows(f"{data}/sobol_goupitan2.csv")
    names = [x["parameter"] for x in r]
    x = range(len(r))
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    for offset, key, label in ((-0.2, "S1", "first order S1"), (0.2, "ST", "total ST")):
        v = [number(e[key]) for e in r]
        # An index without an interval (its status says why) has no error bar.
        lo = [number(e[key]) - number(e[f"{key}_ci95_lower"]) if e[f"{key}_ci95_lower"] else 0.0 for e in r]
        hi = [number(e[f"{key}_ci95_upper"]) - number(e[key]) if e[f"{key}_ci95_upper"] else 0.0 for e in r]
        ax.bar([i + offset for i in x], v, width=0.4, yerr=[lo, hi], capsize=2, label=label)
    ax.set_xticks(list(x))
    ax.set_xticklabels(names, rotation=45)
    ax.set_ylabel("Sobol index of a_cr")
    ax.set_title("GouPitan2: share of the variance of a_cr (95 % bootstrap intervals)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(f"{out}/sobol_goupitan2.png", dpi=120)


def main():
    data, out, a0, n_required = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
    liftdyn, spec, seed = sys.argv[5], Path(sys.argv[6]), sys.argv[7]
    tornado(data, out)
    histogram(data, out, a0, n_required, liftdyn, spec, seed)
    sobol(data, out)


if __name__ == "__main__":
    main()
