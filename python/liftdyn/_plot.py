"""``.plot()`` of the results where a picture fits (matplotlib optional: ImportError says so when it is
absent). Each returns a :class:`Plot` with the figure, its axes and the artists drawn, for editing, as
python-control's ControlPlot does; ``ax=`` draws into existing axes instead of a new figure."""

import numpy as np


def _pyplot():
    try:
        import matplotlib.pyplot as plt
    except ImportError as error:
        raise ImportError("plot() needs matplotlib, which is not installed (pip install '.[plot]', or "
                          "Debian's python3-matplotlib)") from error
    return plt


class Plot:
    """What a plot() drew: figure, axes (a list) and artists (name -> matplotlib artist or list)."""

    def __init__(self, figure, axes, artists):
        self.figure = figure
        self.axes = list(axes)
        self.artists = artists

    def __repr__(self):
        return f"Plot({len(self.axes)} axes: {', '.join(self.artists)})"


def _axes(ax, rows=1):
    plt = _pyplot()
    if ax is not None:
        axes = list(np.ravel(np.asarray(ax, dtype=object)))
        return axes[0].figure, axes
    figure, axes = plt.subplots(rows, 1, sharex=True, figsize=(7, 2.2 + 1.6 * rows), squeeze=False)
    return figure, list(axes[:, 0])


def root_locus(self, ax=None):
    """Every branch of the eigenvalues in the complex plane [1/s], the crossings of Re = 0 marked."""
    figure, (axis,) = _axes(ax)
    lines = [axis.plot(b.real, b.imag, lw=1)[0] for b in np.asarray(self.branches).T]
    marks = axis.plot([c.eigenvalue.real for c in self.crossings], [c.eigenvalue.imag for c in self.crossings],
                      "kx", ms=8, label="Re = 0 crossing")
    axis.axvline(0.0, color="0.5", lw=0.8)
    axis.set_xlabel("Re(lambda) [1/s]")
    axis.set_ylabel("Im(lambda) [1/s]")
    axis.set_title(f"root locus, a = {self.a[0]:g} .. {self.a[-1]:g} m")
    return Plot(figure, [axis], {"branches": lines, "crossings": marks})


def simulation(self, ax=None, coordinates=("alpha", "theta"), **style):
    """The coordinates against t [s] (default the pitch alpha and the sloshing theta [rad]), one axes
    each; ``style`` goes to every line."""
    from ._liftdyn import DOFS
    figure, axes = _axes(ax, len(coordinates))
    lines = {}
    for axis, name in zip(axes, coordinates):
        lines[name] = axis.plot(self.t, self.q[:, DOFS.index(name)], **{"lw": 1, **style})[0]
        axis.set_ylabel(f"{name} [{'m' if name.startswith('y') else 'rad'}]")
    axes[-1].set_xlabel("t [s]")
    return Plot(figure, axes, lines)


def modes(self, ax=None):
    """The 14 eigenvalues of A(a) in the complex plane [1/s], one marker style per dominant coordinate of
    the mode (its conjugate drawn alike), with the imaginary axis marked."""
    figure, (axis,) = _axes(ax)
    groups = {}
    for mode in self.modes:
        pair = [mode.eigenvalue, mode.eigenvalue.conjugate()] if mode.eigenvalue.imag > 0 else [mode.eigenvalue]
        groups.setdefault(mode.dominant_dof, []).extend(pair)
    points = {dof: axis.plot([z.real for z in poles], [z.imag for z in poles], "x", ms=7, label=dof)[0]
              for dof, poles in groups.items()}
    axis.axvline(0.0, color="0.5", lw=0.8)
    axis.set_xlabel("Re(lambda) [1/s]")
    axis.set_ylabel("Im(lambda) [1/s]")
    axis.set_title(f"modes: {self.verdict}, max Re(lambda) = {self.spectral_abscissa:.3g} 1/s")
    axis.legend(loc="best", title="dominant")
    return Plot(figure, [axis], points)


def sweep(self, ax=None, columns=None, **style):
    """Columns of the sweep (default every a_cr_* critical distance [m]) against the swept parameter; a
    row without a value is a gap in its curve. ``style`` goes to every line (e.g. ls="--", label=...)."""
    figure, (axis,) = _axes(ax)
    names = columns or [k for k in self if k.startswith("a_cr_")]
    x = np.asarray(self[self.parameter], dtype=float)
    lines = {name: axis.plot(x, np.asarray(self[name], dtype=float), **{"label": name, **style})[0]
             for name in names}
    axis.set_xlabel(self.parameter)
    if any(not line.get_label().startswith("_") for line in lines.values()):
        axis.legend(loc="best")
    return Plot(figure, [axis], lines)


def sensitivity(self, ax=None, criterion="static"):
    """Tornado chart: the elasticities d ln a_cr / d ln p [-] of the criterion, largest on top (zeros left
    out). ``criterion`` may also be a sequence ('static', 'eq18'): one bar per criterion and parameter,
    ordered by the first."""
    figure, (axis,) = _axes(ax)
    criteria = [criterion] if isinstance(criterion, str) else list(criterion)
    e = [self.elasticities(c) for c in criteria]
    shown = [k for k in e[0] if any(np.isfinite(x[k]) and abs(x[k]) > 1e-12 for x in e)]
    shown.sort(key=lambda k: abs(np.nan_to_num(e[0][k])))
    artists = {}
    height = 0.8 / len(criteria)
    for n, (name, values) in enumerate(zip(criteria, e)):
        widths = [np.nan_to_num(values[k]) for k in shown]
        if len(criteria) == 1:
            bars = axis.barh(shown, widths, color=["tab:red" if v > 0 else "tab:blue" for v in widths])
        else:
            offset = 0.4 - height * (n + 0.5)
            bars = axis.barh(np.arange(len(shown)) + offset, widths, height=height, label=name)
        artists["bars" if n == 0 else f"bars_{name}"] = bars
    if len(criteria) > 1:
        axis.set_yticks(np.arange(len(shown)), shown)
        axis.legend(loc="lower right")
    axis.axvline(0.0, color="k", lw=0.8)
    axis.set_xlabel(f"elasticity of a_cr ({', '.join(criteria)}) [-]")
    axis.set_title(f"{self.lift}: d ln a_cr / d ln p")
    return Plot(figure, [axis], artists)


def uncertainty(self, ax=None, a0=None):
    """Histogram of a_cr [m]: the 40 bins and, one bin apart either side, the tails (below_histogram,
    above_histogram) as hatched bars with their counts; the mean marked and, given the lift's a0 [m],
    the a_cr = a0 / n_required beyond which the lift misses its required margin (shaded)."""
    figure, (axis,) = _axes(ax)
    lower, upper, count = self.histogram_lower, self.histogram_upper, self.histogram_count
    bars = axis.bar(lower, count, width=upper - lower, align="edge", color="tab:blue", alpha=0.7)
    artists = {"bars": bars}
    if len(lower):
        width = upper[0] - lower[0]
        tails = ((lower[0] - 2 * width, self.below_histogram, f"a_cr < {lower[0]:.4g} m"),
                 (upper[-1] + width, self.above_histogram, f"a_cr >= {upper[-1]:.4g} m"))
        # Every sample beyond the bins, wherever it lies: the tail bars' place on the axis means nothing.
        artists["tails"] = axis.bar([x for x, _, _ in tails], [n for _, n, _ in tails], width=width, align="edge",
                                    color="0.85", edgecolor="0.3", hatch="///", label="beyond the bins")
        for x, n, text in tails:
            axis.annotate(f"{text}:\n{n:,} ({100 * n / max(self.found, 1):.2f} %)", (x + width / 2, n),
                          textcoords="offset points", xytext=(0, 4), ha="center", fontsize=7)
    mean = self.mean_a_cr["value"]
    if mean is not None:
        artists["mean"] = axis.axvline(mean, color="k", lw=1, label=f"mean {mean:.4g} m")
    if a0 is not None:
        limit = a0 / self.n_required
        artists["required"] = axis.axvline(limit, color="tab:red", ls="--",
                                           label=f"a0 / n_required = {limit:.4g} m")
        right = max(limit, axis.get_xlim()[1])
        artists["missed"] = axis.axvspan(limit, right, color="tab:red", alpha=0.1, label="margin missed")
    p = self.p_below_required["value"]
    axis.set_title(f"{self.lift}: {self.samples} samples, P(a0 / a_cr < {self.n_required:g}) = "
                   f"{'none' if p is None else f'{p:.3g}'}, {self.outside_histogram} outside the bins")
    axis.set_xlabel("a_cr [m]")
    axis.set_ylabel("samples")
    axis.legend(loc="best")
    return Plot(figure, [axis], artists)


def sobol(self, ax=None):
    """First-order and total indices with their 95 % intervals, one pair of bars per parameter."""
    figure, (axis,) = _axes(ax)
    x = np.arange(len(self.parameters))
    artists = {}
    for offset, key, colour in ((-0.2, "S1", "tab:blue"), (0.2, "ST", "tab:orange")):
        value = np.asarray(getattr(self, key), dtype=float)
        low = value - np.asarray(getattr(self, f"{key}_ci95_lower"), dtype=float)
        high = np.asarray(getattr(self, f"{key}_ci95_upper"), dtype=float) - value
        artists[key] = axis.bar(x + offset, value, width=0.4, color=colour, label=key,
                                yerr=np.nan_to_num(np.vstack([low, high])), capsize=3)
    axis.set_xticks(x, self.parameters)
    axis.set_ylabel("Sobol index [-]")
    axis.legend(loc="best")
    axis.set_title(f"{self.lift}: Sobol indices of a_cr ({self.criterion})")
    return Plot(figure, [axis], artists)


def reliability(self, ax=None):
    """The importance factors alpha^2 at the design point, one bar per uncertain input (a reliability
    result or design; ValueError without a design point: subset simulation and Monte Carlo have none)."""
    if not self.importance:
        raise ValueError(f"{type(self).__name__} has no design point ({self.status}): no importance factors")
    figure, (axis,) = _axes(ax)
    names = list(self.importance)
    bars = axis.bar(np.arange(len(names)), [self.importance[n] for n in names], color="tab:blue")
    axis.set_xticks(np.arange(len(names)), names)
    axis.set_ylabel("importance factor alpha^2 [-]")
    axis.set_ylim(0.0, 1.0)
    axis.set_title(f"{self.lift}: importance factors at the design point (n_required {self.n_required:g})")
    return Plot(figure, [axis], {"importance": bars})


_MOTION_UNITS = {"psi": "rad", "psi_dot": "rad/s", "v": "m/s", "u": "m/s^2", "F_d": "N"}


def manoeuvre(self, ax=None, dt=None, quantities=("u", "v", "psi"), **style):
    """The plan against t [s]: by default the trolley acceleration u [m/s^2], velocity v [m/s] and sway psi
    [rad], one axes each; ``quantities`` any of the trajectory's psi, psi_dot, v, u, F_d [N] (sample()).
    ``style`` goes to every line."""
    figure, axes = _axes(ax, len(quantities))
    trajectory = self.sample() if dt is None else self.sample(dt)
    lines = {}
    for axis, name in zip(axes, quantities):
        lines[name] = axis.plot(trajectory["t"], trajectory[name], **{"lw": 1, **style})[0]
        axis.set_ylabel(f"{name} [{_MOTION_UNITS[name]}]")
    axes[0].set_title(f"{self.task} by {self.method}, L = {self.L:g} m, V = {self.V:g} m/s, T = {self.T:.4g} s")
    axes[-1].set_xlabel("t [s]")
    return Plot(figure, axes, lines)


def robustness(self, ax=None):
    """Residual sway [rad] of every method against the relative rope-length error."""
    figure, (axis,) = _axes(ax)
    rows = self.rows
    lines = {k: axis.plot(rows["length_error"], v, lw=1, label=k)[0] for k, v in rows.items()
             if k not in ("length_error", "L_true")}
    axis.set_xlabel("rope length error [-]")
    axis.set_ylabel("residual sway [rad]")
    axis.legend(loc="best")
    return Plot(figure, [axis], lines)
