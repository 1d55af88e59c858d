#!/usr/bin/python3
"""Redraws paper 2's Figs. 3-4 (L = 7 m) and the robustness curve from the CSV files scripts/figures.sh
writes (the engine's `pendulum brake` and `pendulum robustness` output).

Usage: /usr/bin/python3 scripts/plot_crane.py DATA_DIR OUT_DIR   (Debian's python3-matplotlib)
Writes crane_fig3.png (adaptive vs optimal, T = 2 pi sqrt(L/g)), crane_fig4.png (digital vs optimal,
T = (3 pi / 2) sqrt(L/g)) and crane_robustness.png (residual sway vs rope-length error).
"""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SPEEDS = ("0.83", "1.05", "1.33")  # paper 2, Tables 1-2: 5/6, 1.05, 4/3 m/s (3, 3.78, 4.8 km/h)
PANELS = [("psi", r"$\psi$ [rad]"), ("psi_dot", r"$\dot\psi$ [rad/s]"), ("v", r"$\dot z$ [m/s]"),
          ("u", r"$\ddot z$ [m/s$^2$]")]


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {key: [float(r[key]) for r in rows] for key in rows[0]}


def figure(data, name, method, title, path):
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    for V, color in zip(SPEEDS, ["tab:blue", "tab:orange", "tab:green"]):
        opt = read(data / f"crane_{name}_optimal_V{V}.csv")
        ref = read(data / f"crane_{name}_{method}_V{V}.csv")
        for ax, (key, label) in zip(axes.flat, PANELS):
            ax.plot(opt["t"], opt[key], color=color, label=f"optimal, V = {V} m/s")
            ax.plot(ref["t"][::8], ref[key][::8], "*", color=color, markersize=5, label=f"{method} (*), V = {V} m/s")
            ax.set_ylabel(label)
            ax.grid(True, alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("t [s]")
    axes[1, 0].legend(fontsize=7, loc="upper right")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def robustness(data, path):
    """Residual sway against the rope-length error. Adaptive damping and the optimal control nearly
    coincide, and digital damping is the ZV shaper (damping.hpp): pairs that would hide each other
    get different line styles and markers."""
    d = read(data / "crane_robustness.csv")
    error = [100 * e for e in d["length_error"]]
    styles = {
        "optimal": dict(color="k", lw=2.5, ls="-"),
        "adaptive": dict(color="tab:orange", lw=1.2, ls="--", marker="o", markevery=8, ms=5),
        "digital": dict(color="tab:blue", lw=2.5, ls="-"),
        "zv": dict(color="tab:cyan", lw=1.2, ls="--", marker="s", markevery=(4, 8), ms=5),
        "zvd": dict(color="tab:green", lw=1.5, ls="-."),
        "ei": dict(color="tab:red", lw=1.5, ls=":"),
    }
    fig, ax = plt.subplots(figsize=(8, 5.5))
    for method, style in styles.items():
        ax.plot(error, d[method], label=method, **style)
    ax.set_xlabel("rope-length error (L_true / L - 1) [%]")
    ax.set_ylabel(r"residual sway $\sqrt{\psi^2 + (\dot\psi/k)^2}$ at T, $k = \sqrt{g/L_{true}}$ [rad]")
    ax.set_title("Braking from V = 1.05 m/s, planned for L = 7 m (optimal: T = 2 pi sqrt(L/g))\n"
                 "adaptive (circles) lies on optimal, digital damping is the ZV shaper (squares)", fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    data, out = Path(sys.argv[1]), Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    figure(data, "fig3", "adaptive", "Paper 2, Fig. 3: adaptive (*) and optimal damping, L = 7 m, T = 2 pi sqrt(L/g)",
           out / "crane_fig3.png")
    figure(data, "fig4", "digital", "Paper 2, Fig. 4: digital (*) and optimal damping, L = 7 m, T = (3 pi/2) sqrt(L/g)",
           out / "crane_fig4.png")
    robustness(data, out / "crane_robustness.png")
    for name in ("crane_fig3.png", "crane_fig4.png", "crane_robustness.png"):
        print(f"wrote {out / name}")


if __name__ == "__main__":
    main()
