"""liftdyn: dynamic stability of fully balanced hoist vertical ship lifts (paper 1) and anti-sway
motion planning of crane trolleys (paper 2), from the same C++ engine as the ``liftdyn`` program.

SI units throughout (m, kg, s, N, rad). Bad arguments raise ``ValueError`` / ``TypeError`` with the
library's messages; numerical outcomes (no critical distance, a failed integration) are statuses of
the result objects. ``a_cr_static``, ``a_cr_eigen``, ``spectral_abscissa`` and ``stable`` also take
many designs at once (a dict of equal-length arrays or a structured array, one entry per field) and
evaluate them in one C++ call on all cores. See docs/python.md.
"""

import numpy as _np

from . import _liftdyn, _plot, _results
from ._liftdyn import (  # noqa: F401  (re-exported)
    DOFS,
    FIELDS,
    OPTIONAL_FIELDS,
    PAPER_INITIAL_ALPHA,
    PAPER_INITIAL_THETA,
    PAPER_SIMULATION_TIME,
    BatchRow,
    CoefficientMinimum,
    CriticalDistance,
    CRITICAL_STATUS_NAMES,
    CriticalStatus,
    Eq19Terms,
    HdDesign,
    HdOptimum,
    HdVariableKkt,
    IntegrationSummary,
    LiftDataError,
    LiftParameters,
    LiftRecord,
    LiftTable,
    BUNDLED_DAMPING_RATIO,
    Mode,
    RootLocus,
    RootLocusCrossing,
    SearchSummary,
    SecondOrderSystem,
    Simulation,
    Stability,
    __version__,
    a_cr_eq18,
    a_cr_eq18_result,
    a_cr_static_closed_form,
    a_cr_time,
    a_dprime_eq29,
    a_prime_eq23,
    balance,
    bundled_lift_table,
    batch_row,
    characteristic_polynomial,
    coeff_curve,
    coeff_min,
    coefficient_scales,
    coefficients_at,
    descartes_sign_changes,
    deta_dt2_eq25,
    deta_dt2_exact,
    dxi_dC_eq31,
    eigenvalues,
    eq19_terms,
    eta_eq24,
    hd_critical_distance,
    initial_state,
    optimize_hd,
    parse_lift_table,
    read_lift_table,
    report,
    paper_initial_state,
    root_locus,
    rope_stiffness_eq32,
    safety_factor,
    second_order_system,
    simulate,
    stability,
    state_matrix,
    state_space,
    t2_extrema_eq26_printed,
    t2_extrema_of_eta,
    with_modal_damping,
    with_parameter,
    xi_eq30,
)
from ._vectorised import (  # noqa: F401
    CriticalDistances,
    a_cr_eigen,
    a_cr_static,
    spectral_abscissa,
    stable,
)
from ._sampling import SobolResult, UncertaintyResult, sobol, uncertainty  # noqa: F401
from ._reliability import ReliabilityDesignResult, ReliabilityResult, reliability, reliability_design  # noqa: F401
from ._frames import to_dataframe  # noqa: F401
from ._lifts import (  # noqa: F401
    Lifts, LiftsCheck, bundled_lift_records, bundled_lifts, lifts_check, parse_lifts, read_lift_records, read_lifts)
from ._reports import BatchTable, Sensitivity, Sweep, batch, sensitivity, sweep  # noqa: F401
from ._loads import (  # noqa: F401
    ForcedResponse, FrequencyResponse, RandomResponse, forced_response, frequency_response, random_response)
from . import crane  # noqa: F401


def critical(p, method, *, undamped=False, model="eq12", integrator="rk45", **options):
    """The critical distance a_cr [m] of one lift by ``method``, as ``liftdyn critical``.

    method: 'eq18' (Eq. 18 as printed), 'static' (det S(a) = 0), 'eigen' (max Re(lambda) = 0) or
    'time' (paper 1, Sec. 4, with ``integrator`` 'rk45' | 'cvode' | 'exact'). Returns a
    CriticalDistance (a_cr [m], status, evaluations, message).
    """
    if method == "eq18":
        return a_cr_eq18_result(p)
    if method == "static":
        return a_cr_static(p, undamped=undamped, model=model, **options)
    if method == "eigen":
        return a_cr_eigen(p, undamped=undamped, model=model, **options)
    if method == "time":
        return a_cr_time(p, undamped=undamped, model=model, integrator=integrator, **options)
    raise ValueError(f"method must be 'eq18', 'static', 'eigen' or 'time', got {method!r}")


def _damp(self):
    """(wn, zeta, poles) like python-control's ``damp``: for every one of the 14 eigenvalues its natural
    frequency |lambda| [rad/s], damping ratio -Re(lambda) / |lambda| [-] and the eigenvalue [1/s], arrays
    in the order of ``modes`` (increasing natural frequency, a complex pair as lambda, conj(lambda))."""
    wn, zeta, poles = [], [], []
    for mode in self.modes:
        pair = [mode.eigenvalue, mode.eigenvalue.conjugate()] if mode.eigenvalue.imag > 0 else [mode.eigenvalue]
        for pole in pair:
            wn.append(mode.natural_frequency)
            zeta.append(mode.damping_ratio)
            poles.append(pole)
    return _np.array(wn), _np.array(zeta), _np.array(poles, dtype=complex)


def damp(p, a, *, model="eq12", undamped=False):
    """(wn [rad/s], zeta [-], poles [1/s]) of A(a), like python-control's ``damp``: Stability.damp()."""
    return stability(p, a, model=model, undamped=undamped).damp()


Stability.damp = _damp


def _simulation_dataframe(self):
    """A pandas DataFrame: columns t, phi1, ..., y3."""
    return to_dataframe(self)


Simulation.to_dataframe = _simulation_dataframe
Simulation.y = property(lambda self: self.x.T, doc="States (14, n) in the order of Eq. (15), one column per "
                        "sample time: the shape of scipy's solve_ivp(...).y and python-control's responses "
                        "(a view of x, which is (n, 14) as the program's csv rows).")


def _simulation_columns(s):
    return {"t": s.t, **{dof: s.q[:, i] for i, dof in enumerate(DOFS)}}


def _locus_columns(r):
    return {"a": r.a, **{f"lambda_{j}": r.branches[:, j] for j in range(r.branches.shape[1])}}


def _mode_columns(s):
    return {"eigenvalue": [m.eigenvalue for m in s.modes],
            "natural_frequency": [m.natural_frequency for m in s.modes],
            "damping_ratio": [m.damping_ratio for m in s.modes],
            "dominant_dof": [m.dominant_dof for m in s.modes]}


RootLocus.plot = _plot.root_locus
Stability.plot = _plot.modes
Simulation.plot = _plot.simulation
crane.Manoeuvre.plot = _plot.manoeuvre

_results.install_all([_liftdyn, _liftdyn.crane], {
    "Simulation": {"columns": _simulation_columns},
    "RootLocus": {"columns": _locus_columns, "key_fields": ("a", "branches", "crossings")},
    "Stability": {"columns": _mode_columns},
    "BatchRow": {"key_fields": ("name", "a0", "a_cr_eq18", "a_cr_static", "a_cr_eigen", "a_cr_time_damped",
                                "n_eigen", "stable_at_a0", "status", "message")},
    "HdDesign": {"key_fields": ("eq18.H", "eq18.d", "eq18.a_min", "exact.H", "exact.d", "exact.a_min",
                                "a_cr_static_check")},
    "HdOptimum": {"key_fields": ("criterion", "H", "d", "a_min", "K", "R", "summary.status")},
    "SearchSummary": {"key_fields": ("status", "global_evaluations", "local_evaluations", "global_result",
                                     "local_result")},
    "Manoeuvre": {"key_fields": ("task", "method", "L", "V", "T", "status", "stages")},
    "OptimalSolution": {"key_fields": ("T", "condition_number", "conditioning", "message")},
})
