"""The program's table-shaped lift commands: ``batch`` over a lifts file (one table) and
``sensitivity`` (the local sensitivities of a_cr by forward AD), the same library calls and columns."""

import numpy as np

from . import _liftdyn, _plot
from ._lifts import Lifts
from ._results import Result, html_repr, to_pandas


class BatchTable(Result):
    """``liftdyn batch``: ``table`` the columns of the program (name, a0, a_cr_eq18, ..., stable_at_a0,
    status, message; NaN / None where a row has no value), ``rows`` the BatchRow of every lift."""

    _table = "table"
    _key_fields = ("lifts_file", "lifts", "time_domain")


def batch(lifts=None, *, time_domain=True, model="eq12", integrator="exact", damping_ratio=None):
    """Every critical distance of every lift of a lifts file, as ``liftdyn batch`` (time_domain=False:
    ``--no-time``). lifts: a path, a dict from read_lifts() / bundled_lifts(), or None (the bundled
    file); damping_ratio as --damping-ratio (with a path or None). A BatchTable."""
    if lifts is None:
        table = _liftdyn.bundled_lift_table(damping_ratio=damping_ratio)
    elif isinstance(lifts, Lifts):
        if damping_ratio is not None:
            raise ValueError("damping_ratio: give it when the lifts are read (read_lifts(..., damping_ratio=))")
        table = lifts.table
    else:
        table = _liftdyn.read_lift_table(str(lifts), damping_ratio=damping_ratio)
    columns, rows = _liftdyn._batch(table, time_domain, model, integrator)
    return BatchTable({"lifts_file": table.file, "lifts": len(rows), "time_domain": time_domain,
                       "table": columns, "rows": rows})


class Sensitivity(Result):
    """``liftdyn sensitivity``: lift, a [m], the critical distances [m], spectral_abscissa [1/s], status,
    and ``rows``: one entry per parameter (parameter, unit, value, d_a_cr_static, the elasticities
    d ln a / d ln p [-] of the static criterion, of its eigenvalue route and of Eqs. 18, 23, 29,
    d_sigma) as arrays (NaN where a value does not exist; status says why). ``units``: field -> unit."""

    _table = "rows"
    _key_fields = ("lift", "a", "a_cr_static", "a_cr_eq18", "spectral_abscissa", "status")
    plot = _plot.sensitivity

    def elasticities(self, criterion="static"):
        """dict parameter -> elasticity [-] of the criterion 'static', 'static_eigen', 'eq18', 'eq23' or
        'eq29' (NaN where it has no value)."""
        key = f"elasticity_{criterion}"
        if key not in self.rows:
            names = ", ".join(repr(k[len("elasticity_"):]) for k in self.rows if k.startswith("elasticity_"))
            raise ValueError(f"criterion must be one of {names}, got {criterion!r}")
        return dict(zip(self.rows["parameter"], np.asarray(self.rows[key]).tolist()))


def sensitivity(p, a=None, *, model="eq12"):
    """Exact local sensitivities of the critical distance of lift p to every parameter, by forward-mode
    AD, as ``liftdyn sensitivity`` (a [m]: where d(max Re lambda)/dp is evaluated, default a0). A
    Sensitivity."""
    return Sensitivity(_liftdyn._sensitivity(p, a, model))


class Sweep(dict):
    """``liftdyn sweep``: a dict of the program's columns keyed by its column names (arrays of float, NaN
    where a row has no value with the reason in 'status'), the swept values under the parameter's name
    (``parameter``). A dict, so ``s["a_cr_static"]`` as before; also to_dict(), to_pandas(), an HTML
    table and plot()."""

    def __init__(self, columns, parameter):
        super().__init__(columns)
        self.parameter = parameter
        self._columns = self  # the columns of the HTML table and of to_pandas(): the dict itself

    _table = "_columns"
    plot = _plot.sweep

    def to_dict(self):
        """The columns (a plain dict)."""
        return dict(self)

    def __repr__(self):
        values = self[self.parameter]
        return (f"Sweep(parameter={self.parameter!r}, steps={len(values)}, "
                f"from={values[0]:.6g}, to={values[-1]:.6g}, columns={list(self)})")

    _repr_html_ = html_repr
    to_pandas = to_pandas


def sweep(p, parameter, start, stop, steps, *, fixed=(), model="eq12", threads=0):
    """Every critical distance [m] while ``parameter`` runs over ``steps`` values from start to stop, as
    ``liftdyn sweep`` (paper 1, Figs. 4-7; fixed: (name, value) pairs set first, as --set). A Sweep."""
    return Sweep(_liftdyn.sweep(p, parameter, start, stop, steps, fixed=list(fixed), model=model,
                                threads=threads), parameter)
