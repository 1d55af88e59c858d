#!/usr/bin/python3
"""Draws paper 1's Figs. 3-9 and the root locus in a from the CSV files scripts/figures.sh writes.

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


def published(key):
    """A number printed in the papers, from data/published_values.csv (key, printed, source)."""
    path = Path(__file__).resolve().parent.parent / "data" / "published_values.csv"
    for line in path.read_text().splitlines():
        if line.startswith(key + ","):
            return float(line.split(",")[1])
    raise KeyError(key)


def column(rows, name):
    """Values of a numeric column, NaN where the cell is empty (plotted as a gap)."""
    return [float(r[name]) if r[name] != "" else math.nan for r in rows]


def scaled(values, unit_scale):
    """values / unit_scale, NaN kept (for axes labelled in GN m/rad, MN/m, ...)."""
    return [v / unit_scale for v in values]


def power_of_ten(values):
    """The power of ten of the largest |value|, for labels like "b12 [10^8 s^-12]"."""
    largest = max((abs(v) for v in values if not math.isnan(v)), default=1.0)
    return int(math.floor(math.log10(largest))) if largest > 0 else 0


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
        b = column(rows, f"b{i}")
        e = power_of_ten(b)
        ax.plot(a, scaled(b, 10.0 ** e), color="C0")
        ax.axhline(0.0, color="0.6", lw=0.8)
        ax.set_xlabel("distance of the lifting points a [m]")
        ax.set_ylabel(f"b{i} [$10^{{{e}}}$ s$^{{-{i}}}$]")
        m = minima[i]
        ax.set_title(f"b{i}(a), min {float(m['min']):.4g} s$^{{-{i}}}$ at a = {float(m['argmin']):g} m", fontsize=10)
        ax.grid(alpha=0.3)
    fig.suptitle("Fig. 3 (GouPitan2): coefficients of det(rI - A(a)), SI units, monic; b_i = p_i + q_i a^2",
                 fontsize=11)
    save(fig, out, "fig3_coefficients.png")


def fig4(data, out):
    """Three routes to a_cr(t2) / a_cr(t2 -> 0): eta = a / a' as printed (Eq. 24), eta by its definition
    (Eq. 18 over Eq. 23, a' being Eq. 18 at t2 = 0) and the engine's exact criterion."""
    rows = read_csv(data / "fig4_eta_t2.csv")
    t2 = column(rows, "t2")
    eq18_over_eq23 = [x / y for x, y in zip(column(rows, "a_cr_eq18"), column(rows, "a_prime_eq23"))]
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    ax.plot(t2, column(rows, "eta_eq24"), "--", label="eta = a / a', Eq. (24) as printed")
    ax.plot(t2, eq18_over_eq23, ":", label="Eq. (18) / Eq. (23): eta by its definition")
    ax.plot(t2, column(rows, "eta_static"), "-", lw=2, label="engine: a_cr_static(t2) / a_cr_static(t2 -> 0)")
    ax.set_xlabel("counterweight-rope stiffness ratio t2 [-]")
    ax.set_ylabel("critical distance at t2 / at t2 -> 0 [-]")
    ax.set_title("Fig. 4 (GouPitan2): influence of t2 on the critical distance", fontsize=11)
    ax.legend(fontsize=9)
    ax.grid(alpha=0.3)
    save(fig, out, "fig4_eta_t2.png")


def fig5(data, out):
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for k, t1 in enumerate(("0.5", "1", "2", "4")):
        rows = read_csv(data / f"fig5_xi_C_t1_{t1}.csv")
        C = scaled(column(rows, "C"), 1e9)
        ax.plot(C, column(rows, "xi_eq30"), "--", color=f"C{k}")
        ax.plot(C, column(rows, "xi_static"), "-", color=f"C{k}", label=f"t1 = {t1}")
    ax.plot([], [], "k--", label="xi = a' / a'', Eq. (30) as printed")
    ax.plot([], [], "k-", label="engine: a_cr_static(t2 -> 0) / a''")
    ax.set_xlabel("synchronous-shaft stiffness C [GN m/rad]")
    ax.set_ylabel("critical distance (t2 -> 0) / a'' [-]")
    ax.set_title("Fig. 5 (GouPitan2): influence of C and t1; a'' = sqrt(2 Cs / K), Eq. (29)", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, out, "fig5_xi_C.png")


def fig6(data, out):
    optimum = json.loads((data / "fig6_optimum.json").read_text())
    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 6.4))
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
    e, x = optimum, optimum["exact"]
    paper = (published("p1.sec34.d") * 1e3, published("p1.sec34.a_min"))
    # The optima go into the legend: a label beside each marker would cover the curves around it.
    right.plot([e["d"] * 1e3], [e["a_min"]], "kv", ms=8,
               label=f"Eq. (18) min {e['a_min']:.2f} m (H = {e['H']:g} m, d = {e['d'] * 1e3:.1f} mm)")
    right.plot([x["d"] * 1e3], [x["a_min"]], "k^", ms=8,
               label=f"static min {x['a_min']:.2f} m (H = {x['H']:g} m, d = {x['d'] * 1e3:.1f} mm)")
    right.plot([paper[0]], [paper[1]], "rX", ms=9,
               label=f"paper 1 (Sec. 3.4): {paper[1]:g} m (H = {published('p1.sec34.H'):g} m, d = {paper[0]:.0f} mm)")
    for ax in (left, right):
        ax.plot([], [], "k--", label="Eq. (18) as printed")
        ax.plot([], [], "k-", label="engine: a_cr_static")
        ax.set_ylabel("critical distance a [m]")
        ax.grid(alpha=0.3)
        # Below the axes: inside, the legend would cover the d = 32 mm (left) or H = 200 m (right) curve.
        ax.legend(fontsize=8, ncol=3 if ax is left else 2, loc="upper center", bbox_to_anchor=(0.5, -0.13))
    left.set_xlabel("lifting height H [m]")
    right.set_xlabel("rope diameter d [mm]")
    fig.suptitle("Fig. 6 (ShuiKou): K = E pi (d/2)^2 N / H (Eq. 32, N = 48, E = 4.91e10 Pa), R = 33 d", fontsize=11)
    save(fig, out, "fig6_a_H_d.png")


def fig7(data, out):
    fig, axes = plt.subplots(2, 2, figsize=(13, 8.5), sharex="col", gridspec_kw={"height_ratios": [3, 2]})
    panels = (("fig7a_a_C_R", "C", 1e9, "synchronous-shaft stiffness C [GN m/rad]"),
              ("fig7b_a_K_R", "K", 1e6, "chamber rope stiffness K [MN/m]"))
    for col, (stem, name, unit, label) in enumerate(panels):
        top, bottom = axes[0, col], axes[1, col]
        for k, R in enumerate(("1.5", "2.0", "2.5", "3.0")):
            rows = read_csv(data / f"{stem}_{R}.csv")
            x = scaled(column(rows, name), unit)
            static, dprime = column(rows, "a_cr_static"), column(rows, "a_dprime_eq29")
            top.plot(x, column(rows, "a_cr_eq18"), "--", color=f"C{k}")
            top.plot(x, static, "-", color=f"C{k}", label=f"R = {R} m")
            bottom.plot(x, [100.0 * (s / d - 1.0) for s, d in zip(static, dprime)], "-", color=f"C{k}",
                        marker="os^D"[k], markevery=10, ms=4, label=f"R = {R} m")
        top.plot([], [], "k--", label="Eq. (18) as printed")
        top.plot([], [], "k-", label="engine: a_cr_static")
        top.set_ylabel("critical distance a [m]")
        top.legend(fontsize=8)
        bottom.set_ylabel("engine: a_cr_static / a'' - 1 [%]")
        bottom.set_xlabel(label)
        bottom.legend(fontsize=8)
        for ax in (top, bottom):
            ax.grid(alpha=0.3)
    axes[0, 0].set_title("(a) a against C and R", fontsize=10)
    axes[0, 1].set_title("(b) a against K and R", fontsize=10)
    axes[1, 0].set_title("what separates the engine's R curves: the hoists' compliance, K R^2 against (1 + t1) C",
                         fontsize=9)
    axes[1, 1].set_title("a'' = sqrt(2 Cs / K) is free of R: the ratio shows what R changes", fontsize=9)
    fig.suptitle("Fig. 7 (GouPitan2): influence of the hoist radius", fontsize=11)
    save(fig, out, "fig7_a_C_K_R.png")


def root_locus(data, out):
    rows = read_csv(data / "root_locus.csv")
    summary = json.loads((data / "root_locus.json").read_text())
    branches = {}
    for r in rows:
        branches.setdefault(int(r["branch"]), []).append(r)
    a_cr = summary["crossings"][0]["a"] if summary["crossings"] else None
    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 5))
    # Left: the slow part of the plane, where the branches that carry the instability move; the points
    # are coloured by a, so the path of each eigenvalue as a grows can be followed.
    moving, still = [], 0
    for j, b in sorted(branches.items()):
        re, im = column(b, "re"), column(b, "im")
        if max(abs(v) for v in re) < 0.6 and max(abs(v) for v in im) < 1.5:
            moving.append((j, b))
        else:
            still += 1
    for j, b in moving:
        crosses = b[0]["crosses"] == "true"
        left.plot(column(b, "re"), column(b, "im"), color="C3" if crosses else "0.55", lw=1.0, zorder=1)
        points = left.scatter(column(b, "re"), column(b, "im"), c=column(b, "a"), cmap="viridis", s=9, zorder=2)
        left.annotate(f"a = {float(b[0]['a']):g} m", (float(b[0]["re"]), float(b[0]["im"])),
                      textcoords="offset points", xytext=(-10, 8), fontsize=7)
    fig.colorbar(points, ax=left, label="distance of the lifting points a [m]")
    for c in summary["crossings"]:
        left.plot([c["re"]], [c["im"]], "k*", ms=12, zorder=3,
                  label=f"crossing of Re = 0 at a = {c['a']:.4f} m")
    left.axvline(0.0, color="0.3", lw=0.8)
    left.axhline(0.0, color="0.7", lw=0.6)
    left.set_xlabel("Re(lambda) [1/s]")
    left.set_ylabel("Im(lambda) [rad/s]")
    left.set_title(f"near the origin, a in [5, 40] m: the pitch pair, real +-sigma below a_cr, a slow "
                   f"oscillation above\n(red: the crossing branch; {still} fast branches lie outside)", fontsize=9)
    left.legend(fontsize=8, loc="lower left")
    for j, b in sorted(branches.items()):
        crosses = b[0]["crosses"] == "true"
        style = dict(color="C3", lw=2.2) if crosses else dict(color="0.45", lw=0.9)
        right.plot(column(b, "a"), column(b, "re"), **style)
    for c in summary["crossings"]:
        right.axvline(c["a"], color="k", ls=":", lw=1)
        right.annotate(f"branch {c['branch']} crosses at a = {c['a']:.4f} m", (c["a"], 0.0),
                       textcoords="offset points", xytext=(6, 10), fontsize=8)
    right.axhline(0.0, color="0.7", lw=0.8)
    right.set_xlabel("distance of the lifting points a [m]")
    right.set_ylabel("Re(lambda) [1/s]")
    right.set_title("real parts of the 14 branches (unstable for a < a_cr: a real eigenvalue > 0)", fontsize=9)
    for ax in (left, right):
        ax.grid(alpha=0.3)
    fig.suptitle("Root locus in a (GouPitan2, damped model of Eqs. 12)"
                 + (f": static divergence at a_cr = {a_cr:.4f} m" if a_cr else ""), fontsize=11)
    save(fig, out, "root_locus.png")


# Eqs. (12) are linear in the angles: they take sin x = x and cos x = 1. Past the angle where the larger
# of the two errors, 1 - cos x, reaches 1 % (8.1 deg) the responses of Figs. 8-9 no longer describe the
# lift; they stay the linear model's solution (its growth rate, not a motion).
LINEAR_LIMIT_DEG = math.degrees(math.acos(0.99))


def mark_validity_limit(ax, t, y, a):
    """Shades |angle| > LINEAR_LIMIT_DEG on a log axis and marks when the trace y(t) [deg] at distance a
    [m] leaves the range of the linear model."""
    ax.axhspan(LINEAR_LIMIT_DEG, 1e30, color="0.88", zorder=0)
    ax.axhline(LINEAR_LIMIT_DEG, color="0.35", lw=0.8, ls="-.")
    ax.text(0.02, 0.93, f"linear model invalid: |angle| > {LINEAR_LIMIT_DEG:.1f} deg (1 - cos = 1 %)",
            transform=ax.transAxes, fontsize=8, va="top", color="0.2")
    leaves = next((tk for tk, v in zip(t, y) if v > LINEAR_LIMIT_DEG), None)
    if leaves is not None:
        ax.axvline(leaves, color="0.35", lw=0.8, ls=":")
        ax.annotate(f"leaves it at t = {leaves:g} s (a = {a:.4f} m)", (leaves, LINEAR_LIMIT_DEG),
                    textcoords="offset points", xytext=(4, -12), fontsize=8, color="0.2")


def time_response(data, out, figure, damping):
    """Figs. 8-9: pitch alpha and sloshing theta from the paper's disturbance, 500 s. Left: the paper's
    two distances on a log axis, with the limit of the linear model shaded. Right: 1 cm below / above the
    engine's critical distance, one distance per axes (overlaid, the undamped oscillations hide each
    other), on shared y limits, sampled every 0.25 s (scripts/figures.sh)."""
    distances = {r["case"]: float(r["a"]) for r in read_csv(data / "fig8_9_distances.csv")
                 if r["figure"] == str(figure)}
    fig = plt.figure(figsize=(13, 9))
    outer = fig.add_gridspec(2, 2, hspace=0.25, wspace=0.22)
    angles = (("alpha", "pitch alpha"), ("theta", "sloshing theta"))
    styles = {"below": dict(color="C3", lw=1.0), "above": dict(color="C0", lw=1.0, ls="--")}

    def trace(case, name):
        r = read_csv(data / f"fig{figure}_{case}.csv")
        return column(r, "t"), [math.degrees(v) for v in column(r, name)]

    left_axes, right_axes = [], []
    for row, (name, label) in enumerate(angles):
        ax = fig.add_subplot(outer[row, 0], sharex=left_axes[0] if left_axes else None)
        left_axes.append(ax)
        for side in ("below", "above"):
            t, y = trace(f"paper_{side}", name)
            ax.plot(t, [abs(v) for v in y], label=f"a = {distances[f'paper_{side}']:.4f} m", **styles[side])
        mark_validity_limit(ax, t, [abs(v) for v in trace("paper_below", name)[1]], distances["paper_below"])
        ax.set_yscale("log")
        ax.set_ylim(top=max(abs(v) for v in trace("paper_below", name)[1]) * 1e3)
        ax.set_ylabel(f"|{label}| [deg]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower right")
        inner = outer[row, 1].subgridspec(2, 1, hspace=0.08)
        pair = []
        for k, side in enumerate(("below", "above")):
            ax = fig.add_subplot(inner[k], sharex=left_axes[0], sharey=pair[0] if pair else None)
            t, y = trace(f"engine_{side}", name)
            ax.plot(t, y, color=styles[side]["color"], lw=0.6)
            ax.axhline(0.0, color="0.5", lw=0.6)
            # The distance names the axes in its y-label: a legend inside would cover the oscillation.
            ax.set_ylabel(f"{name} [deg]\na = {distances[f'engine_{side}']:.4f} m", color=styles[side]["color"])
            ax.grid(alpha=0.3)
            pair.append(ax)
        largest = max(abs(v) for case in ("engine_below", "engine_above") for v in trace(case, name)[1])
        head = f"engine's time-domain a_cr = {distances['engine_critical']:.4f} m -/+ 1 cm\n" if row == 0 else ""
        pair[0].set_title(f"{head}{label}: |{name}| <= {largest:.2g} deg, inside the linear model's "
                          f"{LINEAR_LIMIT_DEG:.1f} deg", fontsize=10 if row == 0 else 9)
        right_axes.extend(pair)
    for ax in left_axes[:-1] + right_axes[:-1]:
        ax.tick_params(labelbottom=False)
    left_axes[-1].set_xlabel("t [s]")
    right_axes[-1].set_xlabel("t [s]")
    left_axes[0].set_title("paper's a (Sec. 4), engine's model\nthe two curves nearly coincide", fontsize=10)
    paper = published("p1.sec4.a_cr_damped" if figure == 8 else "p1.sec4.a_cr_undamped")
    fig.suptitle(f"Fig. {figure} (GouPitan2, {damping}): paper's critical distance {paper:.2f} m, engine's "
                 f"{distances['engine_critical']:.4f} m; alpha0 = 0.24 deg, theta0 = 0.2 deg", fontsize=11)
    fig.savefig(out / f"fig{figure}_time_response_{damping}.png", dpi=120, bbox_inches="tight")
    plt.close(fig)
    print(f"wrote {out / f'fig{figure}_time_response_{damping}.png'}")


def fig8(data, out):
    time_response(data, out, 8, "damped")


def fig9(data, out):
    time_response(data, out, 9, "undamped")


def main():
    data, out = Path(sys.argv[1]), Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    for draw in (fig3, fig4, fig5, fig6, fig7, fig8, fig9, root_locus):
        draw(data, out)


if __name__ == "__main__":
    main()
