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
        axes = list(np.atleast_1d(ax))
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


def simulation(self, ax=None, coordinates=("alpha", "theta")):
    """The coordinates against t [s] (default the pitch alpha and the sloshing theta [rad])."""
    from ._liftdyn import DOFS
    figure, axes = _axes(ax, len(coordinates))
    lines = {}
    for axis, name in zip(axes, coordinates):
        lines[name] = axis.plot(self.t, self.q[:, DOFS.index(name)], lw=1)[0]
        axis.set_ylabel(f"{name} [{'m' if name.startswith('y') else 'rad'}]")
    axes[-1].set_xlabel("t [s]")
    return Plot(figure, axes, lines)


def sensitivity(self, ax=None, criterion="static"):
    """Tornado chart: the elasticities d ln a_cr / d ln p [-] of the criterion, largest on top (zeros left
    out)."""
    figure, (axis,) = _axes(ax)
    e = self.elasticities(criterion)
    items = sorted(((k, v) for k, v in e.items() if np.isfinite(v) and abs(v) > 1e-12), key=lambda kv: abs(kv[1]))
    bars = axis.barh([k for k, _ in items], [v for _, v in items],
                     color=["tab:red" if v > 0 else "tab:blue" for _, v in items])
    axis.axvline(0.0, color="k", lw=0.8)
    axis.set_xlabel(f"elasticity of a_cr ({criterion}) [-]")
    axis.set_title(f"{self.lift}: d ln a_cr / d ln p")
    return Plot(figure, [axis], {"bars": bars})


def uncertainty(self, ax=None, a0=None):
    """Histogram of a_cr [m] with the tails (outside_histogram) stated, the mean marked and, given the
    lift's a0 [m], the a_cr = a0 / n_required beyond which the lift misses its required margin."""
    figure, (axis,) = _axes(ax)
    lower, upper, count = self.histogram_lower, self.histogram_upper, self.histogram_count
    bars = axis.bar(lower, count, width=upper - lower, align="edge", color="tab:blue", alpha=0.7)
    artists = {"bars": bars}
    mean = self.mean_a_cr["value"]
    if mean is not None:
        artists["mean"] = axis.axvline(mean, color="k", lw=1, label=f"mean {mean:.4g} m")
    if a0 is not None:
        limit = a0 / self.n_required
        artists["required"] = axis.axvline(limit, color="tab:red", ls="--",
                                           label=f"a0 / n_required = {limit:.4g} m")
        artists["missed"] = axis.axvspan(limit, max(limit, upper[-1]) if len(upper) else limit, color="tab:red",
                                         alpha=0.1, label="margin missed")
    p = self.p_below_required["value"]
    axis.set_title(f"{self.lift}: {self.samples} samples, P(n < {self.n_required:g}) = "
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


def manoeuvre(self, ax=None, dt=0.01):
    """The plan: trolley acceleration u [m/s^2], velocity v [m/s] and sway psi [rad] against t [s]."""
    figure, axes = _axes(ax, 3)
    trajectory = self.sample(dt)
    lines = {}
    for axis, (name, unit) in zip(axes, (("u", "m/s^2"), ("v", "m/s"), ("psi", "rad"))):
        lines[name] = axis.plot(trajectory["t"], trajectory[name], lw=1)[0]
        axis.set_ylabel(f"{name} [{unit}]")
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
