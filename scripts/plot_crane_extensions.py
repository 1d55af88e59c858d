#!/usr/bin/env python3
"""Draws the figures of the crane extensions (bounds, time-optimal braking, nonlinear pendulum,
hoisting) with the liftdyn module, the plans by Manoeuvre.plot(); paper 2's own figures are
scripts/plot_crane.py's.

Usage: plot_crane_extensions.py [OUT_DIR] [--L L]
Defaults: docs/figures and L = 7 m. Needs the liftdyn module (scripts/figures.sh puts the build's on
PYTHONPATH) and matplotlib.
Writes crane_methods_bounded.png (drive force and sway against time of every method under
|u| <= 0.45 m/s^2, with the bounded optimum and the time-optimal braking), crane_min_time.png (minimum
braking time against u_max beside the fixed-T methods' durations) and crane_nonlinear_hoist.png (sway
of the linear designs on the nonlinear pendulum and with the rope hoisted at 0.5 m/s).
"""
import argparse
from pathlib import Path

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from liftdyn import crane  # noqa: E402

DT = 0.01  # [s]


def bounded_methods(L, path):
    """Force and sway against time, every method under |u| <= 0.45 m/s^2 (V = 1.05 m/s)."""
    Tn = crane.Pendulum(L).period()
    u_max = 0.45
    fig, (ax_f, ax_p) = plt.subplots(2, 1, figsize=(9, 8), sharex=True)
    plans = [(m, crane.plan("brake", m, L=L, V=1.05, u_max=u_max)) for m in ["adaptive", "digital", "zv", "zvd", "ei"]]
    plans.append(("optimal, T = 0.75 T_n, bounded", crane.plan("brake", "optimal", L=L, V=1.05, T=0.75 * Tn, u_max=u_max)))
    plans.append(("time-optimal", crane.time_optimal(L, 1.05, u_max).manoeuvre))
    for label, m in plans:
        style = "--" if label.startswith(("optimal", "time")) else "-"
        lines = m.plot(ax=[ax_f, ax_p], dt=DT, quantities=("F_d", "psi"), ls=style, lw=1.5, label=label).artists
        # F_d in kN up to the stop, not at t = T: there v reaches 0 only to the planner's accuracy (~1e-9 m/s)
        # and the motion resistance F_w sign(v) (3.41 kN), discontinuous at v = 0, is 0, +F_w or -F_w
        # depending on the last bits of v.
        t, F = lines["F_d"].get_data()
        lines["F_d"].set_data(t[:-1], np.asarray(F[:-1]) / 1000.0)
    ax_f.relim()
    ax_f.autoscale_view()
    ax_f.set_ylabel("drive force $F_d$ [kN]")
    ax_f.set_title("drawn up to the stop: at t = T the motion resistance F_w = 3.41 kN, discontinuous at v = 0, "
                   "is left out", fontsize=9)
    ax_p.set_ylabel(r"sway $\psi$ [rad]")
    ax_p.set_xlabel("t [s]")
    for ax in (ax_f, ax_p):
        ax.grid(True, alpha=0.3)
    ax_f.legend(fontsize=8)
    fig.suptitle(f"Braking from V = 1.05 m/s, L = {L:g} m, |u| <= {u_max} m/s$^2$")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def minimum_time(L, path):
    """Minimum braking time against u_max, and the durations of the fixed-T methods under the bound."""
    bounds = [0.05 * 1.08 ** i for i in range(50)]
    rows = [crane.time_optimal(L, 1.05, u_max).to_dict() for u_max in bounds]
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
    ax.set_title(f"Minimum zero-sway braking time, L = {L:g} m, V = 1.05 m/s")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def nonlinear_hoist(L, path):
    """Sway of digital damping and the optimal control on the nonlinear pendulum (V = 10.5 m/s) and
    with the rope hoisted at 0.5 m/s (V = 1.05 m/s), beside the linear constant-length design, each by
    Manoeuvre.plot(). Both panels in degrees (the engine's psi is in rad)."""
    T = 0.75 * crane.Pendulum(L).period()
    fig, (ax_n, ax_h) = plt.subplots(1, 2, figsize=(12, 5.2))

    def draw(ax, m, style, label):
        line = m.plot(ax=[ax], dt=DT, quantities=("psi",), ls=style, lw=1.5, label=label).artists["psi"]
        line.set_ydata(np.degrees(line.get_ydata()))

    for method in ("digital", "optimal"):
        plan = dict(L=L, T=T if method == "optimal" else None)
        how = " (re-optimised)" if method == "optimal" else " (linear design)"
        draw(ax_n, crane.plan("brake", method, V=10.5, **plan), "-", f"{method}, linear model")
        draw(ax_n, crane.plan("brake", method, V=10.5, nonlinear=True, **plan), "--", f"{method}, nonlinear{how}")
        how = " (re-optimised)" if method == "optimal" else f" (designed for {L:g} m)"
        draw(ax_h, crane.plan("brake", method, V=1.05, **plan), "-", f"{method}, constant L")
        draw(ax_h, crane.plan("brake", method, V=1.05, hoist_speed=-0.5, **plan), "--", f"{method}, hoisting{how}")
    ax_n.set_title("V = 10.5 m/s: linear vs nonlinear pendulum")
    ax_h.set_title(f"V = 1.05 m/s: rope hoisted at 0.5 m/s from {L:g} m")
    for ax in (ax_n, ax_h):
        ax.relim()
        ax.autoscale_view()
        ax.set_xlabel("t [s]")
        ax.set_ylabel(r"sway $\psi$ [deg]")
        ax.axhline(0.0, color="0.6", lw=0.6)
        ax.grid(True, alpha=0.3)
        # Below the axes, where no curve runs.
        ax.legend(fontsize=8, ncol=2, loc="upper center", bbox_to_anchor=(0.5, -0.14))
    fig.suptitle(f"Digital damping and the optimal control (T = 0.75 T_n), L = {L:g} m", fontsize=11)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=Path, nargs="?", default=Path("docs/figures"))
    parser.add_argument("--L", type=float, default=7.0, help="rope length [m]")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    bounded_methods(args.L, args.out / "crane_methods_bounded.png")
    minimum_time(args.L, args.out / "crane_min_time.png")
    nonlinear_hoist(args.L, args.out / "crane_nonlinear_hoist.png")


if __name__ == "__main__":
    main()
