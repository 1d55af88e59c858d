"""The sampling studies of docs/uncertainty.md, as the program's ``uncertainty`` and ``sobol``: the
same library calls, defaults and checks. The spec is a file's path (e.g. data/uncertainty_example.csv),
a pandas DataFrame with the spec's columns, or a dict parameter -> (distribution, p1, p2[, p3[, lower[,
upper]]]) or parameter -> dict with those keys; every form is read by the spec reader of the program,
with its messages. ``progress``: see liftdyn/_progress.py (samples for uncertainty, base rows for sobol).
"""

import os

from . import _liftdyn, _plot
from ._progress import reporting
from ._results import Result

_SPEC_COLUMNS = ("distribution", "p1", "p2", "p3", "lower", "upper")


def _cell(value):
    if value is None or (isinstance(value, float) and value != value):
        return ""
    return repr(float(value)) if isinstance(value, (int, float)) and not isinstance(value, bool) else str(value)


def _spec(spec):
    """(path or CSV text, whether it is text)."""
    if isinstance(spec, (str, os.PathLike)):
        return os.fspath(spec), False
    if hasattr(spec, "to_csv"):
        return spec.to_csv(index=False), True
    if isinstance(spec, dict):
        lines = ["parameter," + ",".join(_SPEC_COLUMNS)]
        for parameter, row in spec.items():
            if isinstance(row, dict):
                unknown = set(row) - set(_SPEC_COLUMNS)
                if unknown:
                    raise ValueError(f"spec: {parameter}: unknown key '{sorted(unknown)[0]}'")
                cells = [row.get(key) for key in _SPEC_COLUMNS]
            else:
                cells = list(row) + [None] * (len(_SPEC_COLUMNS) - len(row))
                if len(cells) != len(_SPEC_COLUMNS):
                    raise ValueError(f"spec: {parameter}: at most {len(_SPEC_COLUMNS)} values, got {len(row)}")
            lines.append(",".join([str(parameter)] + [_cell(c) for c in cells]))
        return "\n".join(lines) + "\n", True
    raise TypeError(f"spec must be a path, a DataFrame or a dict, got {type(spec).__name__}")


class UncertaintyResult(Result):
    """The Monte Carlo distribution of a_cr: counts of outcomes, estimates with 95 % intervals (dicts
    with value, ci95_lower, ci95_upper [m or -], status), quantiles_a_cr (probability -> estimate) and
    the histogram as arrays (histogram_lower, histogram_upper [m], histogram_count), its table."""

    @property
    def histogram(self):
        """The histogram's columns bin_lower, bin_upper [m], count (to_pandas() gives them)."""
        return {"bin_lower": self.histogram_lower, "bin_upper": self.histogram_upper, "count": self.histogram_count}

    _table = "histogram"
    plot = _plot.uncertainty

    def __repr__(self):
        mean = self.mean_a_cr["value"]
        p = self.p_below_required["value"]
        mean_text = "none" if mean is None else f"{mean:.6g} m"
        p_text = "none" if p is None else f"{p:.4g}"
        return (f"UncertaintyResult({self.lift}, {self.criterion}, {self.samples} samples: mean a_cr {mean_text}, "
                f"P(n < {self.n_required:g}) {p_text}, {self.failed} failed)")


class SobolResult(Result):
    """Sobol indices of a_cr: parameters, S1 and ST with their 95 % bootstrap intervals (arrays in the
    order of parameters; empty when ok is False, with the reason in status). An interval is NaN where
    S1_status / ST_status says why it is left out (too few rows for the tails)."""

    @property
    def indices(self):
        """The columns parameter, S1, S1_ci95_lower, ..., ST_status (to_pandas() gives them)."""
        keys = ("S1", "S1_ci95_lower", "S1_ci95_upper", "S1_status", "ST", "ST_ci95_lower", "ST_ci95_upper",
                "ST_status")
        return {"parameter": self.parameters, **{k: getattr(self, k) for k in keys}}

    _table = "indices"
    plot = _plot.sobol

    def __repr__(self):
        indices = ", ".join(f"{name} S1 {s1:.3g} ST {st:.3g}" for name, s1, st in zip(self.parameters, self.S1, self.ST))
        return f"SobolResult({self.lift}, {self.criterion}, {self.samples} rows, {self.status}: {indices})"


def uncertainty(p, spec, *, samples, seed, criterion="static", n_required=_liftdyn.DEFAULT_N_REQUIRED, model="eq12", threads=0,
                max_samples=_liftdyn.DEFAULT_MAX_SAMPLES, progress=None):
    """The Monte Carlo distribution of the critical distance of lift p over the spec's inputs, as
    ``liftdyn uncertainty``: the same numbers for any ``threads``. criterion 'static' | 'eigen' |
    'eq18'; n_required the required safety factor of P(a0 / a_cr < n_required). An UncertaintyResult."""
    text, is_text = _spec(spec)
    with reporting(progress, "uncertainty samples") as callback:
        return UncertaintyResult(_liftdyn._uncertainty(p, text, is_text, samples, seed, criterion, n_required,
                                                       model, threads, max_samples, callback))


def sobol(p, spec, *, samples, seed, criterion="static", model="eq12", bootstrap=_liftdyn.DEFAULT_BOOTSTRAP, threads=0,
          max_samples=_liftdyn.DEFAULT_MAX_SAMPLES, progress=None):
    """First-order and total Sobol indices of the critical distance over the spec's inputs, as
    ``liftdyn sobol`` (samples base rows, each k + 2 model evaluations; bootstrap >= 10 replicates of
    the intervals). A SobolResult."""
    text, is_text = _spec(spec)
    with reporting(progress, "sobol rows") as callback:
        return SobolResult(_liftdyn._sobol(p, text, is_text, samples, seed, criterion, model, bootstrap, threads,
                                           max_samples, callback))
