"""Crane trolley with a constant-length pendulum (paper 2, Bugaric & Vukovic 2002).

plan(task, method, L=..., V=..., T=..., u_max=...) plans a 'brake' or 'accelerate' manoeuvre by
'adaptive' (Eqs. 17-19), 'digital' (Eqs. 20-24), 'optimal' (Eqs. 8-13, 25-28), the 'zv', 'zvd',
'ei' input shapers or 'time-optimal' (needs u_max); the Manoeuvre gives its trajectory (sample),
summary, residual sway for a rope length error (robustness) and terminal state. nonlinear, hoist_speed
and length_profile drive the full pendulum or a hoisted rope (the program's --nonlinear, --hoist-speed,
--length-profile). time_optimal, robustness and compare are the program's ``pendulum time-optimal |
robustness | compare``. SI units: m, s, rad, m/s, m/s^2, N.
"""

from ._liftdyn.crane import *  # noqa: F401,F403  (the compiled crane module)
from ._liftdyn.crane import STANDARD_GRAVITY, Pendulum, TrolleyData, integration_constants
from ._liftdyn import crane as _crane
from . import _plot
from ._results import Result as _Result

#: Rope lengths L [m] and trolley speeds V [m/s] of paper 2, Tables 1-2 (3, 3.78 and 4.8 km/h).
TABLE_LENGTHS = (6.0, 7.0, 8.0)
TABLE_SPEEDS = (5.0 / 6.0, 1.05, 4.0 / 3.0)


def table_constants(T_factor=1.0, task="brake"):
    """Rows (L, V, C) of paper 2, Tables 1-2: C = C1..C6 of Eqs. (25)-(28) for T = T_factor * 2 pi
    sqrt(L/g) (Table 1: T_factor = 1; Table 2: 0.75, the digital-damping time), as
    ``liftdyn pendulum constants --T-factor F``."""
    return [(L, V, integration_constants(L, task, V, T_factor * Pendulum(L).period()))
            for L in TABLE_LENGTHS for V in TABLE_SPEEDS]


def _model(nonlinear, hoist_speed, length_profile):
    return _crane._SwayModelKeywords(bool(nonlinear), hoist_speed,
                                     None if length_profile is None else str(length_profile))


def plan(task, method, *, L, V, T=None, u_max=None, g=STANDARD_GRAVITY, nonlinear=False, hoist_speed=None,
         length_profile=None):
    """Plans a 'brake' or 'accelerate' manoeuvre by 'adaptive', 'digital', 'optimal' (needs T [s]), 'zv',
    'zvd', 'ei' or 'time-optimal' (needs u_max) for rope length L [m] and trolley speed V [m/s]; u_max
    [m/s^2] limits |u|. nonlinear (sin psi, cos psi), hoist_speed [m/s] (< 0 hoists) or length_profile
    (a file of rows t,L) give the plant: 'optimal' is then solved on it, the others are designed for L
    and drive it (Manoeuvre.sample() and model_response() show the plant's response)."""
    return _crane._plan(task, method, L, V, T, u_max, g, _model(nonlinear, hoist_speed, length_profile))


class TimeOptimal(_Result):
    """``liftdyn pendulum time-optimal``: T_min [s] (and T_min_dual, the same time from the dual bound),
    pulses, pulse_width [s], switching times [s], the summary (T, cost, psi_max, u_peak, residuals, F_max),
    the bang-bang stages, T_fixed_methods (method -> T [s] under the same bound, None where the method
    cannot meet it) and the Manoeuvre (``manoeuvre.sample()`` for the trajectory)."""

    _key_fields = ("task", "L", "V", "u_max", "T_min", "T_min_dual", "pulses", "pulse_width", "cost",
                   "psi_max")


def time_optimal(L, V, u_max, *, task="brake", trolley=None, g=STANDARD_GRAVITY):
    """The shortest zero-sway braking (or acceleration) under |u| <= u_max [m/s^2] (bang-bang), as
    ``liftdyn pendulum time-optimal``. A TimeOptimal."""
    return TimeOptimal(_crane._time_optimal(L, V, u_max, task, trolley or TrolleyData(), g))


class Robustness(_Result):
    """``liftdyn pendulum robustness``: ``rows`` the columns length_error [-], L_true [m] and the residual
    sway amplitude [rad] of every method; T_optimal [s]."""

    _table = "rows"
    _key_fields = ("task", "L", "V", "T_optimal")
    plot = _plot.robustness


def robustness(L, V, *, task="brake", T=None, u_max=None, error_max=_crane._RobustnessOptions().error_max,
               steps=_crane._RobustnessOptions().steps, g=STANDARD_GRAVITY, nonlinear=False, hoist_speed=None,
               length_profile=None):
    """Residual sway amplitude [rad] of every method against the relative rope-length error from
    -error_max to +error_max (steps values), as ``liftdyn pendulum robustness``; T [s] of the optimal
    plan (default one period). A Robustness."""
    options = _crane._RobustnessOptions()
    options.error_max, options.steps = error_max, steps
    return Robustness(_crane._robustness(L, V, task, T, u_max, options, _model(nonlinear, hoist_speed, length_profile),
                                         g))


class Comparison(_Result):
    """``liftdyn pendulum compare``: ``methods`` the columns method, T [s], u_peak [m/s^2], psi_max [rad],
    cost [-], F_max [N], residual_minus10, residual_plus10 (and residual_model with a plant) [rad],
    status ('ok', 'refused' or the plan's failure) and message; numerical_failure names the first method
    that failed numerically (the program's exit 3), None otherwise."""

    _table = "methods"
    _key_fields = ("task", "L", "V", "numerical_failure")


def compare(L, V, *, task="brake", T=None, u_max=None, trolley=None, g=STANDARD_GRAVITY, nonlinear=False,
            hoist_speed=None, length_profile=None):
    """Every method side by side, as ``liftdyn pendulum compare`` (without T: optimal at both paper
    times; with u_max: also time-optimal). A method that is refused or fails keeps its row with the
    status and message; ValueError when no method is usable. A Comparison."""
    return Comparison(_crane._compare(L, V, task, T, u_max, trolley or TrolleyData(),
                                      _model(nonlinear, hoist_speed, length_profile), g))
