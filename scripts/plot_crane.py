#!/usr/bin/python3
"""Redraws paper 2's Figs. 3-4 (L = 7 m) and the robustness curve from the engine's CSV output.

Usage: /usr/bin/python3 scripts/plot_crane.py [path/to/liftdyn] [output directory]
Defaults: build/apps/liftdyn/liftdyn and docs/figures. Needs Debian's python3-matplotlib.
Writes crane_fig3.png (adaptive vs optimal, T = 2 pi sqrt(L/g)), crane_fig4.png (digital vs optimal,
T = (3 pi / 2) sqrt(L/g)) and crane_robustness.png (residual sway vs rope-length error).
"""
import csv
import io
import math
import subprocess
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

G = 9.80665
L = 7.0
SPEEDS = [5.0 / 6.0, 1.05, 4.0 / 3.0]  # paper 2, Tables 1-2 (3, 3.78, 4.8 km/h)
PANELS = [("psi", r"$\psi$ [rad]"), ("psi_dot", r"$\dot\psi$ [rad/s]"), ("v", r"$\dot z$ [m/s]"),
          ("u", r"$\ddot z$ [m/s$^2$]")]


def run(liftdyn, *args):
    out = subprocess.run([liftdyn, *args], check=True, capture_output=True, text=True).stdout
    rows = list(csv.DictReader(io.StringIO(out)))
    return {key: [float(r[key]) for r in rows] for key in rows[0]}


def manoeuvre(liftdyn, method, V, T):
    return run(liftdyn, "pendulum", "brake", "--method", method, "--L", str(L), "--V", repr(V), "--T", repr(T),
               "--dt", "0.02", "--format", "csv")


def figure(liftdyn, method, T, title, path):
    fig, axes = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    colors = ["tab:blue", "tab:orange", "tab:green"]
    for V, color in zip(SPEEDS, colors):
        opt = manoeuvre(liftdyn, "optimal", V, T)
        ref = manoeuvre(liftdyn, method, V, T)
        for ax, (key, label) in zip(axes.flat, PANELS):
            ax.plot(opt["t"], opt[key], color=color, label=f"optimal, V = {V:.4g} m/s")
            ax.plot(ref["t"][::8], ref[key][::8], "*", color=color, markersize=5, label=f"{method} (*), V = {V:.4g} m/s")
            ax.set_ylabel(label)
            ax.grid(True, alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("t [s]")
    axes[1, 0].legend(fontsize=7, loc="upper right")
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def robustness(liftdyn, path):
    Tn = 2.0 * math.pi * math.sqrt(L / G)
    data = run(liftdyn, "pendulum", "robustness", "--L", str(L), "--V", "1.05", "--T", repr(Tn), "--steps", "81",
               "--format", "csv")
    fig, ax = plt.subplots(figsize=(8, 5))
    for method in ["adaptive", "digital", "optimal", "zv", "zvd", "ei"]:
        ax.plot([100 * e for e in data["length_error"]], data[method], label=method,
                linestyle="--" if method in ("zv", "optimal") else "-")
    ax.set_xlabel("rope-length error (L_true / L - 1) [%]")
    ax.set_ylabel(r"residual sway amplitude $\sqrt{\psi^2 + (\dot\psi/k)^2}$ at T [rad]")
    ax.set_title("Braking from V = 1.05 m/s, planned for L = 7 m (optimal: T = 2 pi sqrt(L/g))")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    liftdyn = sys.argv[1] if len(sys.argv) > 1 else "build/apps/liftdyn/liftdyn"
    out = Path(sys.argv[2] if len(sys.argv) > 2 else "docs/figures")
    out.mkdir(parents=True, exist_ok=True)
    Tn = 2.0 * math.pi * math.sqrt(L / G)
    figure(liftdyn, "adaptive", Tn, "Paper 2, Fig. 3: adaptive (*) and optimal damping, L = 7 m, T = 2 pi sqrt(L/g)",
           out / "crane_fig3.png")
    figure(liftdyn, "digital", 0.75 * Tn,
           "Paper 2, Fig. 4: digital (*) and optimal damping, L = 7 m, T = (3 pi/2) sqrt(L/g)", out / "crane_fig4.png")
    robustness(liftdyn, out / "crane_robustness.png")


if __name__ == "__main__":
    main()
