#!/usr/bin/env python3
"""Figures of docs/uncertainty.md for one lift, drawn by the module's plot() methods: the tornado of the
elasticities (Sensitivity.plot), the histogram of a_cr with its tails and the required margin
(UncertaintyResult.plot) and the Sobol indices with their intervals (SobolResult.plot).

Usage: plot_uncertainty.py OUT_DIR [--lift NAME] [--lifts FILE] [--spec SPEC] [--samples N]
                           [--sobol-samples N] [--seed S] [--n-required N]
Defaults: GouPitan2 of the bundled lifts, data/uncertainty_example.csv, 1e6 Monte Carlo samples and 1e5
Sobol rows, seed 1, n_required 1.9 (the runs of scripts/figures.sh, which writes their CSV beside).
Writes tornado_<lift>.png, uncertainty_histogram_<lift>.png and sobol_<lift>.png (<lift> in lower case).
Needs the liftdyn module (scripts/figures.sh puts the build's on PYTHONPATH) and matplotlib.
"""
import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import liftdyn  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent


def tornado(p, out):
    fig, ax = plt.subplots(figsize=(6.4, 3.8))
    plot = liftdyn.sensitivity(p).plot(ax=ax, criterion=("static", "eq18"))
    for container, label in ((plot.artists["bars"], "model: det S(a) = 0"), (plot.artists["bars_eq18"],
                                                                            "Eq. (18) as printed")):
        container.set_label(label)
    ax.legend(loc="lower right", fontsize=8)
    ax.set_xlabel("elasticity (p / a_cr) d a_cr / d p [-]")
    ax.set_title(f"{p.name}: which input moves a_cr")
    fig.tight_layout()
    fig.savefig(out / f"tornado_{p.name.lower()}.png", dpi=120)


def histogram(p, u, out):
    fig, ax = plt.subplots(figsize=(7.2, 4.8))
    plot = u.plot(ax=ax, a0=p.a0)
    lo, hi = u.histogram_lower[0], u.histogram_upper[-1]
    width = u.histogram_upper[0] - lo
    plot.artists["tails"].set_label(f"tails: every sample beyond [{lo:.2f}, {hi:.2f}] m "
                                    "(about the 0.5 % and 99.5 % quantiles)")
    plot.artists["required"].set_label(f"a0 / n_required = {p.a0 / u.n_required:.2f} m: a_cr above it misses "
                                       f"n = {u.n_required:g}")
    plot.artists["mean"].remove()
    median = u.quantiles_a_cr[0.5]["value"]
    ax.axvline(median, color="k", lw=0.8, label=f"median a_cr = {median:.3f} m")
    ax.set_ylim(top=ax.get_ylim()[1] * 1.08)
    ax.set_xlim(lo - 6 * width, max(hi + 6 * width, p.a0 / u.n_required + 2 * width))
    ax.set_xlabel(f"a_cr [m] ({u.criterion} criterion)")
    ax.set_ylabel(f"samples per bin ({width * 100:.1f} cm)")
    ax.set_title(f"{p.name}, {u.samples:,} samples: P(a0/a_cr < {u.n_required:g}) = "
                 f"{u.p_below_required['value']:.4f}\n(a0 = {p.a0:g} m: P(a0 <= a_cr) = "
                 f"{u.p_unstable['value']:g})", fontsize=9)
    # Below the axes: inside, the legend would cover bars.
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16))
    fig.tight_layout()
    fig.savefig(out / f"uncertainty_histogram_{p.name.lower()}.png", dpi=120)


def sobol(p, s, out):
    fig, ax = plt.subplots(figsize=(6.4, 3.6))
    plot = s.plot(ax=ax)
    plot.artists["S1"].set_label("first order S1")
    plot.artists["ST"].set_label("total ST")
    ax.tick_params(axis="x", labelrotation=45)
    ax.set_ylabel("Sobol index of a_cr")
    ax.set_title(f"{p.name}: share of the variance of a_cr (95 % bootstrap intervals)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / f"sobol_{p.name.lower()}.png", dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=Path)
    parser.add_argument("--lift", default="GouPitan2")
    parser.add_argument("--lifts", help="lifts file (default: the bundled lifts)")
    parser.add_argument("--spec", default=str(ROOT / "data" / "uncertainty_example.csv"))
    parser.add_argument("--samples", type=int, default=1_000_000)
    parser.add_argument("--sobol-samples", type=int, default=100_000)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--n-required", type=float, default=1.9)
    args = parser.parse_args()
    lifts = liftdyn.read_lifts(args.lifts) if args.lifts else liftdyn.bundled_lifts()
    p = lifts[args.lift]
    args.out.mkdir(parents=True, exist_ok=True)
    tornado(p, args.out)
    histogram(p, liftdyn.uncertainty(p, args.spec, samples=args.samples, seed=args.seed,
                                     n_required=args.n_required), args.out)
    sobol(p, liftdyn.sobol(p, args.spec, samples=args.sobol_samples, seed=args.seed), args.out)


if __name__ == "__main__":
    main()
