#!/usr/bin/python3
"""Draws paper 1's Figs. 3-7 and the root locus in a from the CSV files scripts/figures.sh writes.

Usage: /usr/bin/python3 scripts/plot_figures.py DATA_DIR OUT_DIR   (Debian's python3-matplotlib)

Every figure draws the printed formula (dashed) beside the engine's exact criterion (solid):
a_cr_static, the root of det S(a) = 0 of the model of Eqs. (12). Empty CSV cells (a value that does
not exist, with the reason in the `status` column) are left out of the curves.
"""
import csv
import json
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return rows


def column(rows, name):
    """Values of a numeric column, NaN where the cell is empty (plotted as a gap)."""
    return [float(r[name]) if r[name] != "" else math.nan for r in rows]


def save(fig, out, name):
    fig.tight_layout()
    fig.savefig(out / name, dpi=120)
    plt.close(fig)
    print(f"wrote {out / name}")


def fig3(data, out):
    rows = read_csv(data / "fig3_coefficients.csv")
    minima = {int(r["i"]): r for r in read_csv(data / "fig3_coefficient_minima.csv")}
    a = column(rows, "a")
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    for ax, i in zip(axes, (12, 13, 14)):
        ax.plot(a, column(rows, f"b{i}"), color="C0")
        ax.axhline(0.0, color="0.6", lw=0.8)
        ax.set_xlabel("distance of the lifting points a [m]")
        ax.set_ylabel(f"b{i} [1/s^{i}]")
        m = minima[i]
        ax.set_title(f"b{i}(a), min {float(m['min']):.3g} at a = {float(m['argmin']):.3g} m", fontsize=10)
        ax.ticklabel_format(axis="y", style="sci", scilimits=(0, 0))
        ax.grid(alpha=0.3)
    fig.suptitle("Fig. 3 (GouPitan2): coefficients of det(rI - A(a)), SI units, monic; b_i = p_i + q_i a^2",
                 fontsize=11)
    save(fig, out, "fig3_coefficients.png")


def fig4(data, out):
    rows = read_csv(data / "fig4_eta_t2.csv")
    t2 = column(rows, "t2")
    eq18_over_eq23 = [x / y for x, y in zip(column(rows, "a_cr_eq18"), column(rows, "a_prime_eq23"))]
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    ax.plot(t2, column(rows, "eta_eq24"), "--", label="eta, Eq. (24) as printed")
    ax.plot(t2, eq18_over_eq23, ":", label="Eq. (18) / Eq. (23)")
    ax.plot(t2, column(rows, "eta_static"), "-", lw=2, label="engine: a_cr_static(t2) / a_cr_static(t2 -> 0)")
    ax.set_xlabel("counterweight-rope stiffness ratio t2 [-]")
    ax.set_ylabel("eta = a / a' [-]")
    ax.set_title("Fig. 4 (GouPitan2): influence of t2 on the critical distance", fontsize=11)
    ax.legend(fontsize=9)
    ax.grid(alpha=0.3)
    save(fig, out, "fig4_eta_t2.png")


def fig5(data, out):
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for k, t1 in enumerate(("0.5", "1", "2", "4")):
        rows = read_csv(data / f"fig5_xi_C_t1_{t1}.csv")
        C = column(rows, "C")
        ax.plot(C, column(rows, "xi_eq30"), "--", color=f"C{k}")
        ax.plot(C, column(rows, "xi_static"), "-", color=f"C{k}", label=f"t1 = {t1}")
    ax.plot([], [], "k--", label="Eq. (30) as printed")
    ax.plot([], [], "k-", label="engine: a_cr_static(t2 -> 0) / a''")
    ax.set_xlabel("synchronous-shaft stiffness C [N m/rad]")
    ax.set_ylabel("xi = a' / a'' [-]")
    ax.set_title("Fig. 5 (GouPitan2): influence of C and t1", fontsize=11)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, out, "fig5_xi_C.png")


def fig6(data, out):
    optimum = json.loads((data / "fig6_optimum.json").read_text())
    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 4.8))
    for k, d in enumerate(("0.032", "0.040", "0.048", "0.056", "0.064", "0.072", "0.080")):
        rows = read_csv(data / f"fig6_a_H_d_{d}.csv")
        H = column(rows, "H")
        left.plot(H, column(rows, "a_cr_eq18"), "--", color=f"C{k}")
        left.plot(H, column(rows, "a_cr_static"), "-", color=f"C{k}", label=f"d = {float(d) * 1e3:.0f} mm")
    for k, H in enumerate((120, 140, 160, 180, 200)):
        rows = read_csv(data / f"fig6_a_d_H_{H}.csv")
        d = [x * 1e3 for x in column(rows, "d")]
        right.plot(d, column(rows, "a_cr_eq18"), "--", color=f"C{k}")
        right.plot(d, column(rows, "a_cr_static"), "-", color=f"C{k}", label=f"H = {H} m")
    for ax in (left, right):
        ax.plot([], [], "k--", label="Eq. (18) as printed")
        ax.plot([], [], "k-", label="engine: a_cr_static")
        ax.set_ylabel("critical distance a [m]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, ncol=2)
    e, x = optimum, optimum["exact"]
    right.plot([e["d"] * 1e3], [e["a_min"]], "kv", ms=8)
    right.plot([x["d"] * 1e3], [x["a_min"]], "k^", ms=8)
    right.annotate(f"Eq. (18) min {e['a_min']:.2f} m", (e["d"] * 1e3, e["a_min"]), textcoords="offset points",
                   xytext=(-95, -4), fontsize=8)
    right.annotate(f"static min {x['a_min']:.2f} m", (x["d"] * 1e3, x["a_min"]), textcoords="offset points",
                   xytext=(-85, -3), fontsize=8)
    left.set_xlabel("lifting height H [m]")
    right.set_xlabel("rope diameter d [mm]")
    fig.suptitle("Fig. 6 (ShuiKou): K = E pi (d/2)^2 N / H (Eq. 32, N = 48, E = 4.91e10 Pa), R = 33 d", fontsize=11)
    save(fig, out, "fig6_a_H_d.png")


def fig7(data, out):
    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 4.8))
    for k, R in enumerate(("1.5", "2.0", "2.5", "3.0")):
        rows = read_csv(data / f"fig7a_a_C_R_{R}.csv")
        C = column(rows, "C")
        left.plot(C, column(rows, "a_cr_eq18"), "--", color=f"C{k}")
        left.plot(C, column(rows, "a_cr_static"), "-", color=f"C{k}", label=f"R = {R} m")
        rows = read_csv(data / f"fig7b_a_K_R_{R}.csv")
        K = column(rows, "K")
        right.plot(K, column(rows, "a_cr_eq18"), "--", color=f"C{k}")
        right.plot(K, column(rows, "a_cr_static"), "-", color=f"C{k}", label=f"R = {R} m")
    for ax in (left, right):
        ax.plot([], [], "k--", label="Eq. (18) as printed")
        ax.plot([], [], "k-", label="engine: a_cr_static")
        ax.set_ylabel("critical distance a [m]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    left.set_xlabel("synchronous-shaft stiffness C [N m/rad]")
    right.set_xlabel("chamber rope stiffness K [N/m]")
    left.set_title("(a) a against C and R", fontsize=10)
    right.set_title("(b) a against K and R", fontsize=10)
    fig.suptitle("Fig. 7 (GouPitan2): influence of the hoist radius", fontsize=11)
    save(fig, out, "fig7_a_C_K_R.png")


def root_locus(data, out):
    rows = read_csv(data / "root_locus.csv")
    summary = json.loads((data / "root_locus.json").read_text())
    branches = {}
    for r in rows:
        branches.setdefault(int(r["branch"]), []).append(r)
    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 5))
    for j, b in sorted(branches.items()):
        crosses = b[0]["crosses"] == "true"
        a = column(b, "a")
        re, im = column(b, "re"), column(b, "im")
        style = dict(color="C3", lw=2.2) if crosses else dict(color="0.45", lw=0.9)
        left.plot(re, im, **style)
        left.plot(re[0], im[0], "o", color=style["color"], ms=3)
        right.plot(a, re, **style)
    for c in summary["crossings"]:
        left.plot([c["re"]], [c["im"]], "k*", ms=10)
        right.axvline(c["a"], color="k", ls=":", lw=1)
        right.annotate(f"branch {c['branch']} crosses at a = {c['a']:.4f} m", (c["a"], 0.0),
                       textcoords="offset points", xytext=(6, 10), fontsize=8)
    left.axvline(0.0, color="0.7", lw=0.8)
    right.axhline(0.0, color="0.7", lw=0.8)
    left.set_xlabel("Re(lambda) [1/s]")
    left.set_ylabel("Im(lambda) [rad/s]")
    left.set_title("eigenvalues for a in [5, 40] m (dot: a = 5 m; red: the crossing branch)", fontsize=9)
    all_re = [float(r["re"]) for r in rows]
    re_range = (min(all_re) - 0.05, max(all_re) + 0.05)
    left.set_xlim(*re_range)
    left.set_ylim(-25, 25)
    right.set_xlabel("distance of the lifting points a [m]")
    right.set_ylabel("Re(lambda) [1/s]")
    right.set_ylim(*re_range)
    right.set_title("real parts of the 14 branches", fontsize=9)
    for ax in (left, right):
        ax.grid(alpha=0.3)
    fig.suptitle("Root locus in a (GouPitan2, damped model of Eqs. 12)", fontsize=11)
    save(fig, out, "root_locus.png")


def main():
    data, out = Path(sys.argv[1]), Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    for draw in (fig3, fig4, fig5, fig6, fig7, root_locus):
        draw(data, out)


if __name__ == "__main__":
    main()
