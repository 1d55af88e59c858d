"""One name for one design and for many: a_cr_static, a_cr_eigen, spectral_abscissa, stable.

Many designs are a dict of arrays (one entry per field of LiftParameters, equal lengths; a scalar
entry is the same for every design) or a NumPy structured array with those field names, every value a
real number (bool, complex, strings, objects and masked arrays raise TypeError). They are evaluated in
one C++ call by the library's batch (shiplift/design_batch.hpp: ``threads``: 0 = all cores; the result
does not depend on it), without the GIL; Ctrl-C raises KeyboardInterrupt within a fraction of a second.
``progress`` (many designs only): None, a callable(done, total) counting designs, or True for a bar
(liftdyn/_progress.py); it changes no result.
"""

import numpy as np

from . import _liftdyn
from ._liftdyn import FIELDS, OPTIONAL_FIELDS, LiftParameters
from ._progress import reporting
from ._results import html_repr, to_pandas

_SEARCH_DEFAULTS = {name: getattr(_liftdyn.RootSearchOptions(), name)
                    for name in ("a_min", "a_max", "step_ratio", "relative_tolerance")}


class CriticalDistances:
    """Critical distances of many designs: arrays of one entry per design.

    a_cr [m] (NaN where the status is not 'found'), status (codes, ``status_names()`` gives the
    words), found (bool), evaluations.
    """

    def __init__(self, a_cr, status, evaluations):
        self.a_cr = a_cr
        self.status = status
        self.evaluations = evaluations
        self.found = status == int(_liftdyn.CriticalStatus.found)

    def status_names(self):
        """The status of every design as words ('found', 'no-crossing', ...)."""
        return np.array(_liftdyn.CRITICAL_STATUS_NAMES)[self.status]

    def __len__(self):
        return len(self.a_cr)

    def __repr__(self):
        return f"CriticalDistances({len(self)} designs, {int(self.found.sum())} found)"

    def to_dict(self):
        """a_cr [m], status (words), found, evaluations: one entry per design."""
        return {"a_cr": self.a_cr, "status": self.status_names(), "found": self.found,
                "evaluations": self.evaluations}

    _table = "_columns"

    @property
    def _columns(self):
        return self.to_dict()

    _repr_html_ = html_repr
    to_pandas = to_pandas


def _real(what, value):
    """value as float64 (an array, 0-d for a number; no copy where it is float64 already). TypeError for
    what NumPy would convert silently: bool, complex, strings, objects (None, Decimal, pandas NA, ...),
    dates, and masked arrays, whose mask the conversion would drop."""
    if isinstance(value, np.ma.MaskedArray):
        raise TypeError(f"{what}: masked arrays are not accepted (the mask would be ignored); pass the "
                        "designs meant, e.g. value.compressed() or value.filled(x)")
    array = np.asarray(value)
    if array.dtype.kind not in "iuf":
        raise TypeError(f"{what} must be real numbers (int or float), got {array.dtype} values")
    return array.astype(np.float64, copy=False)


def _columns(designs):
    """(dict field -> 1-D float64 array, every one of the same length n; n)."""
    if isinstance(designs, np.ndarray):
        if designs.dtype.names is None:
            raise TypeError("designs: a NumPy array of designs must be a structured array with named fields")
        designs = {name: designs[name] for name in designs.dtype.names}
    for key in designs:
        if key != "name" and key not in FIELDS and key not in OPTIONAL_FIELDS:
            raise ValueError(f"designs: unknown field '{key}'")
    missing = [f for f in FIELDS if f not in designs]
    if missing:
        raise ValueError(f"designs: missing field '{missing[0]}'")
    names = list(FIELDS) + [f for f in OPTIONAL_FIELDS if designs.get(f) is not None]
    values = [_real(f"designs: {f}", designs[f]) for f in names]
    try:
        arrays = np.broadcast_arrays(*values)
    except ValueError:
        lengths = sorted({np.shape(v) for v in values})
        raise ValueError(f"designs: fields of different lengths {lengths}") from None
    if arrays[0].ndim != 1:
        raise ValueError("designs: every field must be a number or a one-dimensional array")
    return dict(zip(names, arrays)), len(arrays[0])


def _is_many(p):
    if isinstance(p, LiftParameters):
        return False
    if isinstance(p, (dict, np.ndarray)):
        return True
    raise TypeError(f"expected LiftParameters, a dict of arrays or a structured array, got {type(p).__name__}")


def _critical(name, scalar, many, p, model, undamped, threads, progress, search):
    unknown = set(search) - set(_SEARCH_DEFAULTS)
    if unknown:
        raise TypeError(f"unexpected keyword argument '{sorted(unknown)[0]}'")
    options = {**_SEARCH_DEFAULTS, **search}
    if not _is_many(p):
        return scalar(p, model=model, undamped=undamped, **options)
    columns, _ = _columns(p)
    with reporting(progress, name) as callback:
        return CriticalDistances(*many(columns, model, undamped, threads=threads, progress=callback, **options))


def a_cr_static(p, *, model="eq12", undamped=False, threads=0, progress=None, **search):
    """The static critical distance [m]: the largest root of det S(a) on (0, a_max], S the stiffness
    matrix of paper 1, Eqs. (12) (b14 = 0 of Eq. 16). One design: a CriticalDistance; many designs:
    CriticalDistances. search: a_min [m], a_max [m], step_ratio, relative_tolerance."""
    return _critical("a_cr_static", _liftdyn._a_cr_static, _liftdyn._a_cr_static_many, p, model, undamped,
                     threads, progress, search)


def a_cr_eigen(p, *, model="eq12", undamped=False, threads=0, progress=None, **search):
    """The smallest a [m] above which every eigenvalue of A(a) (Eq. 14) has Re < 0 (Re <= tol for the
    undamped model). One design: a CriticalDistance; many designs: CriticalDistances."""
    return _critical("a_cr_eigen", _liftdyn._a_cr_eigen, _liftdyn._a_cr_eigen_many, p, model, undamped,
                     threads, progress, search)


def _at_distance(name, scalar, many, p, a, model, undamped, threads, progress):
    if not _is_many(p):
        a = _real("a", a)
        if a.ndim != 0:
            raise TypeError(f"a must be a number for one design, got an array of shape {a.shape}")
        return scalar(p, float(a), model, undamped)
    columns, n = _columns(p)
    with reporting(progress, name) as callback:
        return many(columns, np.broadcast_to(_real("a", a), (n,)), model, undamped, threads, progress=callback)


def spectral_abscissa(p, a, *, model="eq12", undamped=False, threads=0, progress=None):
    """max Re(lambda) [1/s] of A(a) at the distance of the lifting points a [m] (a number, or one per
    design). One design: a float; many designs: a float array."""
    return _at_distance("spectral_abscissa", _liftdyn._spectral_abscissa, _liftdyn._spectral_abscissa_many, p, a,
                        model, undamped, threads, progress)


_TRI_STATE = {1: True, 0: False, -1: None}


def stable(p, a, *, model="eq12", undamped=False, threads=0, progress=None):
    """The spectral verdict of A(a) as True (stable: every eigenvalue certainly in Re < 0), False
    (unstable: one certainly in Re > 0) or None (unresolved: marginal, e.g. a mode no damper reaches).
    One design: True, False or None; many designs: an object array of them."""
    codes = _at_distance("stable", _liftdyn._stable, _liftdyn._stable_many, p, a, model, undamped, threads, progress)
    if np.ndim(codes) == 0:
        return _TRI_STATE[int(codes)]
    out = np.full(codes.shape, None, dtype=object)
    out[codes == 1] = True
    out[codes == 0] = False
    return out
