"""The program's table-shaped lift commands: ``batch`` over a lifts file (one table) and
``sensitivity`` (the local sensitivities of a_cr by forward AD), the same library calls and columns."""

import numpy as np

from . import _liftdyn, _plot
from ._lifts import Lifts
from ._results import Result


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
