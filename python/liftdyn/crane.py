"""Crane trolley with a constant-length pendulum (paper 2, Bugaric & Vukovic 2002).

plan(task, method, L=..., V=..., T=..., u_max=...) plans a 'brake' or 'accelerate' manoeuvre by
'adaptive' (Eqs. 17-19), 'digital' (Eqs. 20-24), 'optimal' (Eqs. 8-13, 25-28), or the 'zv', 'zvd',
'ei' input shapers; the Manoeuvre gives its trajectory (sample), summary, residual sway for a rope
length error (robustness) and terminal state. SI units: m, s, rad, m/s, m/s^2, N.
"""

from ._liftdyn.crane import *  # noqa: F401,F403  (the compiled crane module)
from ._liftdyn.crane import Pendulum, integration_constants

#: Rope lengths L [m] and trolley speeds V [m/s] of paper 2, Tables 1-2 (3, 3.78 and 4.8 km/h).
TABLE_LENGTHS = (6.0, 7.0, 8.0)
TABLE_SPEEDS = (5.0 / 6.0, 1.05, 4.0 / 3.0)


def table_constants(T_factor=1.0, task="brake"):
    """Rows (L, V, C) of paper 2, Tables 1-2: C = C1..C6 of Eqs. (25)-(28) for T = T_factor * 2 pi
    sqrt(L/g) (Table 1: T_factor = 1; Table 2: 0.75, the digital-damping time), as
    ``liftdyn pendulum constants --T-factor F``."""
    return [(L, V, integration_constants(L, task, V, T_factor * Pendulum(L).period()))
            for L in TABLE_LENGTHS for V in TABLE_SPEEDS]
