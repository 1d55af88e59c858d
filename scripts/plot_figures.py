#!/usr/bin/env python3
"""Draws paper 1's Figs. 3-9 and the root locus in a for a lift with the liftdyn module: the sweeps by
Sweep.plot(), the root locus by RootLocus.plot(), the time responses by Simulation.plot(), each edited
for the figure (the runs of scripts/figures.sh, which writes their CSV data beside them).

Usage: plot_figures.py OUT_DIR [--lift NAME] [--hd-lift NAME] [--lifts FILE]
Defaults: GouPitan2 (Figs. 3-5, 7-9, root locus) and ShuiKou (Fig. 6) of the bundled lifts. Paper 1's
Sec. 4 distances are drawn beside the engine's in Figs. 8-9 for GouPitan2, the lift they belong to;
for another lift those panels show its time-domain a_cr -/+ 10 cm instead. Needs the liftdyn module
(scripts/figures.sh puts the build's on PYTHONPATH) and matplotlib.

Every figure draws the printed formula (dashed) beside the engine's exact criterion (solid):
a_cr_static, the root of det S(a) = 0 of the model of Eqs. (12). A value that does not exist (the
reason in the sweep's `status`) is a gap in its curve.
"""
import argparse
import math
from pathlib import Path

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import FuncFormatter  # noqa: E402

import liftdyn  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent


def published(key):
    """A number printed in the papers, from data/published_values.csv (key, printed, source)."""
    for line in (ROOT / "data" / "published_values.csv").read_text().splitlines():
        if line.startswith(key + ","):
            return float(line.split(",")[1])
    raise KeyError(key)


def scale_axis(axis, unit_scale):
    """Tick labels of `axis` (ax.xaxis) in units of unit_scale (GN m/rad, MN/m, mm, ...)."""
    axis.set_major_formatter(FuncFormatter(lambda v, _: f"{v / unit_scale:g}"))


def power_of_ten(values):
    """The power of ten of the largest |value|, for labels like "b12 [10^8 s^-12]"."""
    finite = np.abs(np.asarray(values, dtype=float))
    largest = np.nanmax(finite) if np.isfinite(finite).any() else 1.0
    return int(math.floor(math.log10(largest))) if largest > 0 else 0


def save(fig, out, name):
    fig.tight_layout()
    fig.savefig(out / name, dpi=120)
    plt.close(fig)
    print(f"wrote {out / name}")


def printed_and_exact(ax, sweep, color, label, printed="a_cr_eq18", exact="a_cr_static"):
    """The printed formula (dashed) and the engine's criterion (solid) of one sweep, by Sweep.plot()."""
    sweep.plot(ax=ax, columns=[printed], ls="--", color=color, label="_nolegend_")
    return sweep.plot(ax=ax, columns=[exact], color=color, label=label)


def formula_legend(ax, printed="Eq. (18) as printed", exact="engine: a_cr_static"):
    ax.plot([], [], "k--", label=printed)
    ax.plot([], [], "k-", label=exact)


def fig3(p, out):
    """b12, b13, b14 against a (coeff_curve(), Fig. 3's grid) with their minima (coeff_min())."""
    curve = liftdyn.coeff_curve(p)
    minima = {m.i: m for m in liftdyn.coeff_min(p)}
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    for ax, i in zip(axes, (12, 13, 14)):
        b = curve[f"b{i}"]
        e = power_of_ten(b)
        ax.plot(curve["a"], b / 10.0 ** e, color="C0")
        ax.axhline(0.0, color="0.6", lw=0.8)
        ax.set_xlabel("distance of the lifting points a [m]")
        ax.set_ylabel(f"b{i} [$10^{{{e}}}$ s$^{{-{i}}}$]")
        m = minima[i]
        ax.set_title(f"b{i}(a), min {m.min:.4g} s$^{{-{i}}}$ at a = {m.argmin:g} m", fontsize=10)
        ax.grid(alpha=0.3)
    fig.suptitle(f"Fig. 3 ({p.name}): coefficients of det(rI - A(a)), SI units, monic; b_i = p_i + q_i a^2",
                 fontsize=11)
    save(fig, out, "fig3_coefficients.png")


def fig4(p, out):
    """Three routes to a_cr(t2) / a_cr(t2 -> 0): eta = a / a' as printed (Eq. 24), eta by its definition
    (Eq. 18 over Eq. 23, a' being Eq. 18 at t2 = 0) and the engine's exact criterion."""
    sweep = liftdyn.sweep(p, "t2", 0, 10, 101)
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    sweep.plot(ax=ax, columns=["eta_eq24"], ls="--", label="eta = a / a', Eq. (24) as printed")
    ax.plot(sweep["t2"], sweep["a_cr_eq18"] / sweep["a_prime_eq23"], ":",
            label="Eq. (18) / Eq. (23): eta by its definition")
    sweep.plot(ax=ax, columns=["eta_static"], lw=2, label="engine: a_cr_static(t2) / a_cr_static(t2 -> 0)")
    ax.set_xlabel("counterweight-rope stiffness ratio t2 [-]")
    ax.set_ylabel("critical distance at t2 / at t2 -> 0 [-]")
    ax.set_title(f"Fig. 4 ({p.name}): influence of t2 on the critical distance", fontsize=11)
    ax.legend(fontsize=9)
    ax.grid(alpha=0.3)
    save(fig, out, "fig4_eta_t2.png")


def fig5(p, out):
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for k, t1 in enumerate((0.5, 1, 2, 4)):
        sweep = liftdyn.sweep(p, "C", 5e8, 5e9, 91, fixed=[("t1", t1)])
        printed_and_exact(ax, sweep, f"C{k}", f"t1 = {t1:g}", printed="xi_eq30", exact="xi_static")
    formula_legend(ax, "xi = a' / a'', Eq. (30) as printed", "engine: a_cr_static(t2 -> 0) / a''")
    scale_axis(ax.xaxis, 1e9)
    ax.set_xlabel("synchronous-shaft stiffness C [GN m/rad]")
    ax.set_ylabel("critical distance (t2 -> 0) / a'' [-]")
    ax.set_title(f"Fig. 5 ({p.name}): influence of C and t1; a'' = sqrt(2 Cs / K), Eq. (29)", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, out, "fig5_xi_C.png")


def fig6(p, out):
    optimum = liftdyn.optimize_hd(p)
    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 6.4))
    for k, d in enumerate((0.032, 0.040, 0.048, 0.056, 0.064, 0.072, 0.080)):
        printed_and_exact(left, liftdyn.sweep(p, "H", 120, 200, 81, fixed=[("d", d)]), f"C{k}",
                          f"d = {d * 1e3:.0f} mm")
    for k, H in enumerate((120, 140, 160, 180, 200)):
        printed_and_exact(right, liftdyn.sweep(p, "d", 0.032, 0.080, 97, fixed=[("H", H)]), f"C{k}", f"H = {H} m")
    e, x = optimum.eq18, optimum.exact
    paper = (published("p1.sec34.d"), published("p1.sec34.a_min"))
    # The optima go into the legend: a label beside each marker would cover the curves around it.
    right.plot([e.d], [e.a_min], "kv", ms=8, label=f"Eq. (18) min {e.a_min:.2f} m (H = {e.H:g} m, d = {e.d * 1e3:.1f} mm)")
    right.plot([x.d], [x.a_min], "k^", ms=8, label=f"static min {x.a_min:.2f} m (H = {x.H:g} m, d = {x.d * 1e3:.1f} mm)")
    if p.name == "ShuiKou":  # the lift of paper 1's Sec. 3.4
        right.plot([paper[0]], [paper[1]], "rX", ms=9, label=f"paper 1 (Sec. 3.4): {paper[1]:g} m "
                   f"(H = {published('p1.sec34.H'):g} m, d = {paper[0] * 1e3:.0f} mm)")
    scale_axis(right.xaxis, 1e-3)
    for ax in (left, right):
        formula_legend(ax)
        ax.set_ylabel("critical distance a [m]")
        ax.grid(alpha=0.3)
        # Below the axes: inside, the legend would cover the d = 32 mm (left) or H = 200 m (right) curve.
        ax.legend(fontsize=8, ncol=3 if ax is left else 2, loc="upper center", bbox_to_anchor=(0.5, -0.13))
    left.set_xlabel("lifting height H [m]")
    right.set_xlabel("rope diameter d [mm]")
    fig.suptitle(f"Fig. 6 ({p.name}): K = E pi (d/2)^2 N / H (Eq. 32, N = 48, E = 4.91e10 Pa), R = 33 d", fontsize=11)
    save(fig, out, "fig6_a_H_d.png")


def fig7(p, out):
    fig, axes = plt.subplots(2, 2, figsize=(13, 8.5), sharex="col", gridspec_kw={"height_ratios": [3, 2]})
    panels = (("C", 5e8, 5e9, 91, 1e9, "synchronous-shaft stiffness C [GN m/rad]"),
              ("K", 1e7, 2e8, 96, 1e6, "chamber rope stiffness K [MN/m]"))
    for col, (name, start, stop, steps, unit, label) in enumerate(panels):
        top, bottom = axes[0, col], axes[1, col]
        for k, R in enumerate((1.5, 2.0, 2.5, 3.0)):
            sweep = liftdyn.sweep(p, name, start, stop, steps, fixed=[("R", R)])
            printed_and_exact(top, sweep, f"C{k}", f"R = {R:.1f} m")
            bottom.plot(sweep[name], 100.0 * (sweep["a_cr_static"] / sweep["a_dprime_eq29"] - 1.0), "-",
                        color=f"C{k}", marker="os^D"[k], markevery=10, ms=4, label=f"R = {R:.1f} m")
        formula_legend(top)
        top.set_ylabel("critical distance a [m]")
        top.legend(fontsize=8)
        bottom.set_ylabel("engine: a_cr_static / a'' - 1 [%]")
        bottom.set_xlabel(label)
        bottom.legend(fontsize=8)
        scale_axis(bottom.xaxis, unit)
        for ax in (top, bottom):
            ax.grid(alpha=0.3)
    axes[0, 0].set_title("(a) a against C and R", fontsize=10)
    axes[0, 1].set_title("(b) a against K and R", fontsize=10)
    axes[1, 0].set_title("what separates the engine's R curves: the hoists' compliance, K R^2 against (1 + t1) C",
                         fontsize=9)
    axes[1, 1].set_title("a'' = sqrt(2 Cs / K) is free of R: the ratio shows what R changes", fontsize=9)
    fig.suptitle(f"Fig. 7 ({p.name}): influence of the hoist radius", fontsize=11)
    save(fig, out, "fig7_a_C_K_R.png")


def root_locus(p, out):
    """RootLocus.plot() of a in [5, 40] m, zoomed on the slow branches that carry the instability (the
    crossing branch red, points coloured by a), beside the real parts of all 14 branches against a."""
    locus = liftdyn.root_locus(p, 5, 40, 141)
    crossing = {c.branch for c in locus.crossings}
    a_cr = locus.crossings[0].a if locus.crossings else None
    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 5))
    plot = locus.plot(ax=left)
    still = 0
    for j, line in enumerate(plot.artists["branches"]):
        b = locus.branches[:, j]
        if np.abs(b.real).max() >= 0.6 or np.abs(b.imag).max() >= 1.5:
            line.set_visible(False)  # a fast branch, outside the slow part of the plane
            still += 1
            continue
        line.set(color="C3" if j in crossing else "0.55", zorder=1)
        points = left.scatter(b.real, b.imag, c=locus.a, cmap="viridis", s=9, zorder=2)
        left.annotate(f"a = {locus.a[0]:g} m", (b[0].real, b[0].imag), textcoords="offset points",
                      xytext=(-10, 8), fontsize=7)
    fig.colorbar(points, ax=left, label="distance of the lifting points a [m]")
    plot.artists["crossings"][0].set(marker="*", color="k", ms=12, zorder=3,
                                     label=", ".join(f"crossing of Re = 0 at a = {c.a:.4f} m" for c in locus.crossings))
    left.relim(visible_only=True)
    left.autoscale_view()
    left.axhline(0.0, color="0.7", lw=0.6)
    left.set_ylabel("Im(lambda) [rad/s]")
    left.set_title(f"near the origin, a in [5, 40] m: the pitch pair, real +-sigma below a_cr, a slow "
                   f"oscillation above\n(red: the crossing branch; {still} fast branches lie outside)", fontsize=9)
    left.legend(fontsize=8, loc="lower left")
    for j in range(locus.branches.shape[1]):
        style = dict(color="C3", lw=2.2) if j in crossing else dict(color="0.45", lw=0.9)
        right.plot(locus.a, locus.branches[:, j].real, **style)
    for c in locus.crossings:
        right.axvline(c.a, color="k", ls=":", lw=1)
        right.annotate(f"branch {c.branch} crosses at a = {c.a:.4f} m", (c.a, 0.0), textcoords="offset points",
                       xytext=(6, 10), fontsize=8)
    right.axhline(0.0, color="0.7", lw=0.8)
    right.set_xlabel("distance of the lifting points a [m]")
    right.set_ylabel("Re(lambda) [1/s]")
    right.set_title("real parts of the 14 branches (unstable for a < a_cr: a real eigenvalue > 0)", fontsize=9)
    for ax in (left, right):
        ax.grid(alpha=0.3)
    fig.suptitle(f"Root locus in a ({p.name}, damped model of Eqs. 12)"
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


def distances(p, undamped):
    """The distances of Figs. 8-9 [m]: the engine's time-domain a_cr (exact propagator, rounded to 0.1 mm)
    and 1 cm (the paper's bisection step) either side, and the paper's two (Sec. 4) for GouPitan2, the lift
    they belong to; for another lift its a_cr -/+ 10 cm instead. As scripts/figures.sh."""
    a_cr = round(float(liftdyn.a_cr_time(p, undamped=undamped, integrator="exact")), 4)
    d = {"engine_critical": a_cr, "engine_below": round(a_cr - 0.01, 4), "engine_above": round(a_cr + 0.01, 4)}
    if p.name.lower() == "goupitan2":
        damping = "undamped" if undamped else "damped"
        d.update(paper_below=published(f"p1.sec4.a_diverging_{damping}"), paper_above=published(f"p1.sec4.a_cr_{damping}"))
    else:
        d.update(paper_below=round(a_cr - 0.1, 4), paper_above=round(a_cr + 0.1, 4))
    return d


def time_response(p, out, figure, damping):
    """Figs. 8-9: pitch alpha and sloshing theta from the paper's disturbance, 500 s, by Simulation.plot()
    (in degrees). Left: the paper's two distances on a log axis, with the limit of the linear model shaded.
    Right: 1 cm below / above the engine's critical distance, one distance per axes (overlaid, the undamped
    oscillations hide each other), on shared y limits, sampled every 0.25 s (about 17 points per 4.2 s
    period of the slow pitch-sloshing mode; the paper's cases keep 1 s)."""
    undamped = damping == "undamped"
    at = distances(p, undamped)
    paper = p.name.lower() == "goupitan2"
    runs = {case: liftdyn.simulate(p, a, t_end=500, dt=0.25 if case.startswith("engine") else 1.0,
                                   integrator="exact", undamped=undamped)
            for case, a in at.items() if case != "engine_critical"}
    fig = plt.figure(figsize=(13, 9))
    outer = fig.add_gridspec(2, 2, hspace=0.25, wspace=0.22)
    angles = (("alpha", "pitch alpha"), ("theta", "sloshing theta"))
    styles = {"below": dict(color="C3", lw=1.0), "above": dict(color="C0", lw=1.0, ls="--")}

    def draw(ax, case, name, magnitude=False, **style):
        line = runs[case].plot(ax=[ax], coordinates=(name,), **style).artists[name]
        y = np.degrees(line.get_ydata())
        line.set_ydata(np.abs(y) if magnitude else y)
        return line

    left_axes, right_axes = [], []
    for row, (name, label) in enumerate(angles):
        ax = fig.add_subplot(outer[row, 0], sharex=left_axes[0] if left_axes else None)
        left_axes.append(ax)
        for side in ("below", "above"):
            draw(ax, f"paper_{side}", name, magnitude=True, label=f"a = {at[f'paper_{side}']:.4f} m", **styles[side])
        below = np.abs(np.degrees(runs["paper_below"].q[:, liftdyn.DOFS.index(name)]))
        mark_validity_limit(ax, runs["paper_below"].t, below, at["paper_below"])
        ax.set_yscale("log")
        ax.set_ylim(top=below.max() * 1e3)
        ax.set_ylabel(f"|{label}| [deg]")
        ax.set_xlabel("")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower right")
        inner = outer[row, 1].subgridspec(2, 1, hspace=0.08)
        pair = []
        for k, side in enumerate(("below", "above")):
            ax = fig.add_subplot(inner[k], sharex=left_axes[0], sharey=pair[0] if pair else None)
            draw(ax, f"engine_{side}", name, color=styles[side]["color"], lw=0.6)
            ax.relim()
            ax.autoscale_view()
            ax.axhline(0.0, color="0.5", lw=0.6)
            # The distance names the axes in its y-label: a legend inside would cover the oscillation.
            ax.set_ylabel(f"{name} [deg]\na = {at[f'engine_{side}']:.4f} m", color=styles[side]["color"])
            ax.set_xlabel("")
            ax.grid(alpha=0.3)
            pair.append(ax)
        largest = max(np.abs(np.degrees(runs[c].q[:, liftdyn.DOFS.index(name)])).max()
                      for c in ("engine_below", "engine_above"))
        head = f"engine's time-domain a_cr = {at['engine_critical']:.4f} m -/+ 1 cm\n" if row == 0 else ""
        pair[0].set_title(f"{head}{label}: |{name}| <= {largest:.2g} deg, inside the linear model's "
                          f"{LINEAR_LIMIT_DEG:.1f} deg", fontsize=10 if row == 0 else 9)
        right_axes.extend(pair)
    for ax in left_axes[:-1] + right_axes[:-1]:
        ax.tick_params(labelbottom=False)
    left_axes[-1].set_xlabel("t [s]")
    right_axes[-1].set_xlabel("t [s]")
    left_axes[0].set_title("paper's a (Sec. 4), engine's model\nthe two curves nearly coincide" if paper else
                           "the engine's a_cr -/+ 10 cm", fontsize=10)
    printed = (f"paper's critical distance {published('p1.sec4.a_cr_' + damping):.2f} m, engine's"
               if paper else "engine's critical distance")
    fig.suptitle(f"Fig. {figure} ({p.name}, {damping}): {printed} {at['engine_critical']:.4f} m; "
                 "alpha0 = 0.24 deg, theta0 = 0.2 deg", fontsize=11)
    fig.savefig(out / f"fig{figure}_time_response_{damping}.png", dpi=120, bbox_inches="tight")
    plt.close(fig)
    print(f"wrote {out / f'fig{figure}_time_response_{damping}.png'}")


def fig8(p, out):
    time_response(p, out, 8, "damped")


def fig9(p, out):
    time_response(p, out, 9, "undamped")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=Path)
    parser.add_argument("--lift", default="GouPitan2", help="the lift of Figs. 3-5, 7-9 and the root locus")
    parser.add_argument("--hd-lift", default="ShuiKou", help="the lift of Fig. 6, the (H, d) design")
    parser.add_argument("--lifts", help="lifts file (default: the bundled lifts)")
    args = parser.parse_args()
    lifts = liftdyn.read_lifts(args.lifts) if args.lifts else liftdyn.bundled_lifts()
    args.out.mkdir(parents=True, exist_ok=True)
    p = lifts[args.lift]
    for draw in (fig3, fig4, fig5, fig7, fig8, fig9, root_locus):
        draw(p, args.out)
    fig6(lifts[args.hd_lift], args.out)


if __name__ == "__main__":
    main()
