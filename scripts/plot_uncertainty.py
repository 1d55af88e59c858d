#!/usr/bin/env python3
"""Figures of docs/uncertainty.md from the CSV output of `liftdyn sensitivity`, `uncertainty` and `sobol`.

Usage: plot_uncertainty.py DATA_DIR FIGURE_DIR A0 N_REQUIRED
(scripts/figures.sh runs the commands and then this script).
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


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
    ax.set_xlabel("elasticity (p / a_cr) d a_cr / d p")
    ax.set_title("GouPitan2: which input moves a_cr")
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(f"{out}/tornado_goupitan2.png", dpi=120)


def histogram(data, out, a0, n_required):
    stats = {x["statistic"]: x for x in rows(f"{data}/uncertainty_goupitan2.csv")}
    bins = rows(f"{data}/uncertainty_histogram_goupitan2.csv")
    fig, ax = plt.subplots(figsize=(6.4, 3.8))
    for b in bins:
        lo, hi, c = number(b["bin_lower"]), number(b["bin_upper"]), int(b["count"])
        ax.bar(lo, c, width=hi - lo, align="edge", color="tab:blue", edgecolor="white", lw=0.3)
    ax.axvline(a0 / n_required, color="tab:red", ls="--",
               label=f"a0 / n_required = {a0 / n_required:.2f} m: a_cr above it misses n = {n_required}")
    ax.axvline(number(stats["q50_a_cr"]["value"]), color="k", lw=0.8, label="median a_cr")
    ax.set_xlabel("a_cr [m] (static criterion)")
    ax.set_ylabel("samples per bin")
    p = stats["p_below_required"]
    ax.set_title(f"GouPitan2, {int(p['samples']):,} samples: P(a0/a_cr < {n_required}) = {number(p['value']):.4f}"
                 f"\n(a0 = {a0} m lies far right of the histogram: P(a0 <= a_cr) = {number(stats['p_unstable']['value']):g})",
                 fontsize=9)
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(f"{out}/uncertainty_histogram_goupitan2.png", dpi=120)


def sobol(data, out):
    r = rows(f"{data}/sobol_goupitan2.csv")
    names = [x["parameter"] for x in r]
    x = range(len(r))
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    for offset, key, label in ((-0.2, "S1", "first order S1"), (0.2, "ST", "total ST")):
        v = [number(e[key]) for e in r]
        lo = [number(e[key]) - number(e[f"{key}_ci95_lower"]) for e in r]
        hi = [number(e[f"{key}_ci95_upper"]) - number(e[key]) for e in r]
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
    tornado(data, out)
    histogram(data, out, a0, n_required)
    sobol(data, out)


if __name__ == "__main__":
    main()
