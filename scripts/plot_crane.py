#!/usr/bin/env python3
"""Redraws paper 2's Figs. 3-4 and the robustness curve with the liftdyn module: each plan by
Manoeuvre.plot() and the residual sway of every method by Robustness.plot(), edited for the figure
(the runs of scripts/figures.sh, which writes their CSV data beside them).

Usage: plot_crane.py OUT_DIR [--L L] [--V V ...]
Defaults: L = 7 m and paper 2's three speeds 5/6, 1.05 and 4/3 m/s (Tables 1-2: 3, 3.78, 4.8 km/h); the
robustness curve at the middle speed. Writes crane_fig3.png (adaptive vs optimal, T = 2 pi sqrt(L/g)),
crane_fig4.png (digital vs optimal, T = (3 pi / 2) sqrt(L/g)) and crane_robustness.png (residual sway vs
rope-length error). Needs the liftdyn module (scripts/figures.sh puts the build's on PYTHONPATH) and
matplotlib.
"""
import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import PercentFormatter  # noqa: E402

from liftdyn import crane  # noqa: E402

PANELS = [("psi", r"$\psi$ [rad]"), ("psi_dot", r"$\dot\psi$ [rad/s]"), ("v", r"$\dot z$ [m/s]"),
          ("u", r"$\ddot z$ [m/s$^2$]")]
DT = 0.02  # [s], as the CSV of scripts/figures.sh


def figure(L, speeds, method, T_factor, title, path):
    T = T_factor * crane.Pendulum(L).period()
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    quantities = tuple(key for key, _ in PANELS)
    for V, color in zip(speeds, ["tab:blue", "tab:orange", "tab:green"]):
        crane.plan("brake", "optimal", L=L, V=V, T=T).plot(ax=axes, dt=DT, quantities=quantities, color=color,
                                                            lw=1.5, label=f"optimal, V = {V:.2f} m/s")
        # The method's samples as stars, every 8th (0.16 s): the optimal curve stays visible between them.
        crane.plan("brake", method, L=L, V=V, T=T).plot(ax=axes, dt=DT, quantities=quantities, color=color,
                                                         ls="", marker="*", markersize=5, markevery=8,
                                                         label=f"{method} (*), V = {V:.2f} m/s")
    for ax, (_, label) in zip(axes.flat, PANELS):
        ax.set_ylabel(label)
        ax.set_title("")
        ax.grid(True, alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("t [s]")
    axes[0, 1].set_xlabel("")
    axes[1, 0].legend(fontsize=7, loc="upper right")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def robustness(L, V, path):
    """Residual sway against the rope-length error. Adaptive damping and the optimal control nearly
    coincide, and digital damping is the ZV shaper (damping.hpp): pairs that would hide each other
    get different line styles and markers."""
    styles = {
        "optimal": dict(color="k", lw=2.5, ls="-"),
        "adaptive": dict(color="tab:orange", lw=1.2, ls="--", marker="o", markevery=8, ms=5),
        "digital": dict(color="tab:blue", lw=2.5, ls="-"),
        "zv": dict(color="tab:cyan", lw=1.2, ls="--", marker="s", markevery=(4, 8), ms=5),
        "zvd": dict(color="tab:green", lw=1.5, ls="-."),
        "ei": dict(color="tab:red", lw=1.5, ls=":"),
    }
    fig, ax = plt.subplots(figsize=(8, 5.5))
    plot = crane.robustness(L, V, T=crane.Pendulum(L).period(), steps=81).plot(ax=ax)
    for method, line in plot.artists.items():
        line.set(**styles[method])
    ax.xaxis.set_major_formatter(PercentFormatter(1.0))
    ax.set_xlabel("rope-length error (L_true / L - 1) [%]")
    ax.set_ylabel(r"residual sway $\sqrt{\psi^2 + (\dot\psi/k)^2}$ at T, $k = \sqrt{g/L_{true}}$ [rad]")
    ax.set_title(f"Braking from V = {V:g} m/s, planned for L = {L:g} m (optimal: T = 2 pi sqrt(L/g))\n"
                 "adaptive (circles) lies on optimal, digital damping is the ZV shaper (squares)", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=Path)
    parser.add_argument("--L", type=float, default=7.0, help="rope length [m]")
    parser.add_argument("--V", type=float, nargs="+", default=list(crane.TABLE_SPEEDS), help="speeds [m/s]")
    args = parser.parse_args()
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    L = args.L
    figure(L, args.V, "adaptive", 1.0,
           f"Paper 2, Fig. 3: adaptive (*) and optimal damping, L = {L:g} m, T = 2 pi sqrt(L/g)", out / "crane_fig3.png")
    figure(L, args.V, "digital", 0.75,
           f"Paper 2, Fig. 4: digital (*) and optimal damping, L = {L:g} m, T = (3 pi/2) sqrt(L/g)",
           out / "crane_fig4.png")
    robustness(L, args.V[len(args.V) // 2], out / "crane_robustness.png")
    for name in ("crane_fig3.png", "crane_fig4.png", "crane_robustness.png"):
        print(f"wrote {out / name}")


if __name__ == "__main__":
    main()
