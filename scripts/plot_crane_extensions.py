#!/usr/bin/python3
"""Draws the figures of the crane extensions (bounds, time-optimal braking, nonlinear pendulum,
hoisting) from the engine's CSV and JSON output; paper 2's own figures are scripts/plot_crane.py's.

Usage: /usr/bin/python3 scripts/plot_crane_extensions.py [path/to/liftdyn] [output directory]
Defaults: build/apps/liftdyn/liftdyn and docs/figures. Needs Debian's python3-matplotlib.
Writes crane_methods_bounded.png (drive force and sway against time of every method under
|u| <= 0.45 m/s^2, with the bounded optimum and the time-optimal braking), crane_min_time.png (minimum
braking time against u_max beside the fixed-T methods' durations) and crane_nonlinear_hoist.png (sway
of the linear designs on the nonlinear pendulum and with the rope hoisted at 0.5 m/s).
"""
import json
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


def run(liftdyn, *args):
    out = subprocess.run([liftdyn, *args], check=True, capture_output=True, text=True).stdout
    rows = list(csv.DictReader(io.StringIO(out)))
    return {key: [float(r[key]) for r in rows] for key in rows[0]}


def bounded_methods(liftdyn, path):
    """Force and sway against time, every method under |u| <= 0.45 m/s^2 (L = 7 m, V = 1.05 m/s)."""
    Tn = 2.0 * math.pi * math.sqrt(L / G)
    u_max = 0.45
    fig, (ax_f, ax_p) = plt.subplots(2, 1, figsize=(9, 8), sharex=True)
    runs = [(m, ["--method", m]) for m in ["adaptive", "digital", "zv", "zvd", "ei"]]
    runs.append(("optimal, T = 0.75 T_n, bounded", ["--method", "optimal", "--T", repr(0.75 * Tn)]))
    runs.append(("time-optimal", None))
    for label, args in runs:
        if args is None:
            data = run(liftdyn, "pendulum", "time-optimal", "--L", str(L), "--V", "1.05", "--u-max", str(u_max),
                       "--dt", "0.01", "--format", "csv")
        else:
            data = run(liftdyn, "pendulum", "brake", *args, "--L", str(L), "--V", "1.05", "--u-max", str(u_max),
                       "--dt", "0.01", "--format", "csv")
        style = "--" if label.startswith(("optimal", "time")) else "-"
        # F_d up to the stop, not at t = T: there v reaches 0 only to the planner's accuracy (~1e-9 m/s)
        # and the motion resistance F_w sign(v) (3.41 kN), discontinuous at v = 0, is 0, +F_w or -F_w
        # depending on the last bits of v.
        ax_f.plot(data["t"][:-1], [f / 1000.0 for f in data["F_d"][:-1]], style, label=label)
        ax_p.plot(data["t"], data["psi"], style, label=label)
    ax_f.set_ylabel("drive force $F_d$ [kN]")
    ax_f.set_title("drawn up to the stop: at t = T the motion resistance F_w = 3.41 kN, discontinuous at v = 0, "
                   "is left out", fontsize=9)
    ax_p.set_ylabel(r"sway $\psi$ [rad]")
    ax_p.set_xlabel("t [s]")
    for ax in (ax_f, ax_p):
        ax.grid(True, alpha=0.3)
    ax_f.legend(fontsize=8)
    fig.suptitle(f"Braking from V = 1.05 m/s, L = 7 m, |u| <= {u_max} m/s$^2$")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def minimum_time(liftdyn, path):
    """Minimum braking time against u_max, and the durations of the fixed-T methods under the bound."""
    bounds = [0.05 * 1.08 ** i for i in range(50)]
    rows = []
    for u_max in bounds:
        out = subprocess.run([liftdyn, "pendulum", "time-optimal", "--L", str(L), "--V", "1.05", "--u-max",
                              repr(u_max), "--format", "json"], check=True, capture_output=True, text=True).stdout
        rows.append(json.loads(out))
    fig, ax = plt.subplots(figsize=(8, 5))
    ax.plot(bounds, [r["T_min"] for r in rows], "k-", linewidth=2, label="time-optimal $T_{min}$ (bang-bang)")
    # The dual bound lies on T_min: open markers on every third point keep both visible, in the legend too.
    ax.plot(bounds, [r["T_min_dual"] for r in rows], "o", mfc="white", mec="k", ms=4, markevery=3,
            label="same, from the dual bound")
    # Digital damping and ZV need the same time over part of the range: distinct line styles and markers.
    styles = {"adaptive": dict(ls="--"), "digital": dict(ls="-", lw=3, alpha=0.6),
              "zv": dict(ls="--", marker="s", ms=4, markevery=4), "zvd": dict(ls="-.")}
    for method, style in styles.items():
        T = [r["T_fixed_methods"][method] for r in rows]
        ax.plot([b for b, t in zip(bounds, T) if t is not None], [t for t in T if t is not None], label=method,
                **style)
    ax.plot(bounds, [1.05 / b for b in bounds], ":", color="gray", label="V / u_max")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("u_max [m/s$^2$]")
    ax.set_ylabel("braking time [s]")
    ax.set_title("Minimum zero-sway braking time, L = 7 m, V = 1.05 m/s")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def nonlinear_hoist(liftdyn, path):
    """Sway of digital damping and the optimal control on the nonlinear pendulum (V = 10.5 m/s) and
    with the rope hoisted at 0.5 m/s (V = 1.05 m/s), beside the linear constant-length design. Both
    panels in degrees (the engine's psi is in rad)."""
    Tn = 2.0 * math.pi * math.sqrt(L / G)
    T = repr(0.75 * Tn)
    fig, (ax_n, ax_h) = plt.subplots(1, 2, figsize=(12, 5.2))

    def degrees(values):
        return [math.degrees(p) for p in values]

    for method, args in [("digital", []), ("optimal", ["--T", T])]:
        base = ["pendulum", "brake", "--method", method, "--L", str(L), *args, "--dt", "0.01", "--format", "csv"]
        lin = run(liftdyn, *base, "--V", "10.5")
        nl = run(liftdyn, *base, "--V", "10.5", "--nonlinear")
        ax_n.plot(lin["t"], degrees(lin["psi"]), "-", label=f"{method}, linear model")
        ax_n.plot(nl["t"], degrees(nl["psi"]), "--",
                  label=f"{method}, nonlinear" + (" (re-optimised)" if method == "optimal" else " (linear design)"))
        lin = run(liftdyn, *base, "--V", "1.05")
        hoist = run(liftdyn, *base, "--V", "1.05", "--hoist-speed", "-0.5")
        ax_h.plot(lin["t"], degrees(lin["psi"]), "-", label=f"{method}, constant L")
        ax_h.plot(hoist["t"], degrees(hoist["psi"]), "--",
                  label=f"{method}, hoisting" + (" (re-optimised)" if method == "optimal" else " (designed for 7 m)"))
    ax_n.set_title("V = 10.5 m/s: linear vs nonlinear pendulum")
    ax_h.set_title("V = 1.05 m/s: rope hoisted at 0.5 m/s from 7 m")
    for ax in (ax_n, ax_h):
        ax.set_xlabel("t [s]")
        ax.set_ylabel(r"sway $\psi$ [deg]")
        ax.axhline(0.0, color="0.6", lw=0.6)
        ax.grid(True, alpha=0.3)
        # Below the axes, where no curve runs.
        ax.legend(fontsize=8, ncol=2, loc="upper center", bbox_to_anchor=(0.5, -0.14))
    fig.suptitle("Digital damping and the optimal control (T = 0.75 T_n), L = 7 m", fontsize=11)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    liftdyn = sys.argv[1] if len(sys.argv) > 1 else "build/apps/liftdyn/liftdyn"
    out = Path(sys.argv[2] if len(sys.argv) > 2 else "docs/figures")
    out.mkdir(parents=True, exist_ok=True)
    bounded_methods(liftdyn, out / "crane_methods_bounded.png")
    minimum_time(liftdyn, out / "crane_min_time.png")
    nonlinear_hoist(liftdyn, out / "crane_nonlinear_hoist.png")


if __name__ == "__main__":
    main()
