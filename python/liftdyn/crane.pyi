"""Type stubs of liftdyn.crane (paper 2: trolley with a constant-length pendulum). SI units."""

import os
from typing import Any, Dict, List, Literal, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

_Task = Literal["brake", "accelerate"]
_Method = Literal["adaptive", "digital", "optimal", "zv", "zvd", "ei", "time-optimal"]
_Path = Union[str, os.PathLike[str]]
_FloatArray = npt.NDArray[np.float64]

STANDARD_GRAVITY: float
EI_VIBRATION_TOLERANCE: float
MAX_BOUNDARY_CONDITION_NUMBER: float
METHODS: Tuple[str, ...]
TABLE_LENGTHS: Tuple[float, ...]  # L [m] of Tables 1-2
TABLE_SPEEDS: Tuple[float, ...]  # V [m/s] of Tables 1-2

class Pendulum:
    @property
    def L(self) -> float: ...  # [m]
    @property
    def g(self) -> float: ...  # [m/s^2]
    def __init__(self, L: float, g: float = ...) -> None: ...
    def omega(self) -> float:
        """k = sqrt(g/L) [rad/s], Eq. (16)."""
    def period(self) -> float:
        """T_n = 2 pi sqrt(L/g) [s], Eq. (19)."""
    def to_dict(self) -> Dict[str, Any]: ...

class TrolleyData:
    m1: float  # [kg]
    m2: float  # [kg]
    m_w: float  # [kg]
    r_w: float  # [m]
    d: float  # [m]
    mu: float  # [-]
    f: float  # [m]
    beta: float  # [-]
    def __init__(self, **fields: float) -> None: ...
    def validate(self) -> None: ...
    def to_dict(self) -> Dict[str, Any]: ...

class ControlStage:
    @property
    def duration(self) -> float: ...  # [s]
    @property
    def u(self) -> float: ...  # [m/s^2]
    def to_dict(self) -> Dict[str, Any]: ...

class ShaperImpulse:
    @property
    def amplitude(self) -> float: ...
    @property
    def time(self) -> float: ...  # [s]
    def to_dict(self) -> Dict[str, Any]: ...

class OptimalSolution:
    @property
    def T(self) -> float: ...
    @property
    def initial(self) -> _FloatArray: ...
    @property
    def condition_number(self) -> float: ...
    @property
    def well_conditioned(self) -> bool: ...
    @property
    def conditioning(self) -> str: ...  # "well-conditioned" | "ill-conditioned"
    @property
    def message(self) -> str: ...
    def state_at(self, t: float) -> _FloatArray: ...
    def cost(self) -> float: ...
    def to_dict(self) -> Dict[str, Any]: ...

class ManoeuvreSummary:
    @property
    def T(self) -> float: ...  # [s]
    @property
    def cost(self) -> float: ...  # Eq. (8)
    @property
    def psi_max(self) -> float: ...  # [rad]
    @property
    def u_peak(self) -> float: ...  # [m/s^2]
    @property
    def F_max(self) -> float: ...  # [N]
    @property
    def residual_psi(self) -> float: ...  # [rad]
    @property
    def residual_psi_dot(self) -> float: ...  # [rad/s]
    def to_dict(self) -> Dict[str, Any]: ...

class Manoeuvre:
    @property
    def T(self) -> float: ...
    @property
    def task(self) -> str: ...
    @property
    def method(self) -> str: ...
    @property
    def L(self) -> float: ...
    @property
    def V(self) -> float: ...
    @property
    def start(self) -> _FloatArray: ...
    @property
    def stages(self) -> List[ControlStage]: ...
    @property
    def optimal(self) -> OptimalSolution: ...
    def sample(self, dt: float = ..., trolley: TrolleyData = ...) -> Dict[str, _FloatArray]:
        """Arrays t [s], psi [rad], psi_dot [rad/s], v [m/s], u [m/s^2], F_d [N]."""
    def summary(self, trolley: TrolleyData = ...) -> ManoeuvreSummary: ...
    def residual_sway(self, length_error: float) -> float: ...
    def terminal_state(self, L_actual: float) -> _FloatArray: ...
    @property
    def status(self) -> str: ...
    def model_response(self) -> Optional[Dict[str, Any]]:
        """The plan's plant (nonlinear, hoist_speed, length_profile) driven by u(t); None for paper 2's."""
    def plot(self, ax: Any = ..., dt: Optional[float] = ..., quantities: Tuple[str, ...] = ..., **style: Any) -> Any:
        """u [m/s^2], v [m/s] and psi [rad] (or `quantities` of sample()) against t [s] (matplotlib)."""
    def to_dict(self) -> Dict[str, Any]: ...

def plan(task: _Task, method: _Method, *, L: float, V: float, T: Optional[float] = ..., u_max: Optional[float] = ..., g: float = ..., nonlinear: bool = ..., hoist_speed: Optional[float] = ..., length_profile: Optional[_Path] = ...) -> Manoeuvre: ...

class TimeOptimal:
    """liftdyn pendulum time-optimal: T_min [s], the bang-bang command and the summary."""
    task: str
    L: float
    V: float
    u_max: float
    m1: float
    m2: float
    T_min: float  # [s]
    T_min_dual: float  # [s]
    pulses: int
    pulse_width: float  # [s]
    switching: _FloatArray  # [s]
    T: float
    cost: float
    psi_max: float
    u_peak: float
    residual_psi: float
    residual_psi_dot: float
    F_max: float
    stages: Dict[str, _FloatArray]
    T_fixed_methods: Dict[str, Optional[float]]
    manoeuvre: Manoeuvre
    def to_dict(self) -> Dict[str, Any]: ...

def time_optimal(L: float, V: float, u_max: float, *, task: _Task = ..., trolley: Optional[TrolleyData] = ..., g: float = ...) -> TimeOptimal: ...

class Robustness:
    """liftdyn pendulum robustness: residual sway [rad] of every method against the length error (rows)."""
    task: str
    L: float
    V: float
    T_optimal: float
    rows: Dict[str, _FloatArray]
    def plot(self, ax: Any = ...) -> Any:
        """Residual sway of every method against the length error (matplotlib)."""
    def to_dict(self) -> Dict[str, Any]: ...
    def to_pandas(self) -> Any: ...

def robustness(L: float, V: float, *, task: _Task = ..., T: Optional[float] = ..., u_max: Optional[float] = ..., error_max: float = ..., steps: int = ..., g: float = ..., nonlinear: bool = ..., hoist_speed: Optional[float] = ..., length_profile: Optional[_Path] = ...) -> Robustness: ...

class Comparison:
    """liftdyn pendulum compare: every method side by side (methods), with status and message."""
    task: str
    L: float
    V: float
    methods: Dict[str, Any]
    numerical_failure: Optional[str]
    def to_dict(self) -> Dict[str, Any]: ...
    def to_pandas(self) -> Any: ...

def compare(L: float, V: float, *, task: _Task = ..., T: Optional[float] = ..., u_max: Optional[float] = ..., trolley: Optional[TrolleyData] = ..., g: float = ..., nonlinear: bool = ..., hoist_speed: Optional[float] = ..., length_profile: Optional[_Path] = ...) -> Comparison: ...
def cross_check_optimal(manoeuvre: Manoeuvre) -> Dict[str, Any]:
    """An optimal plan checked by the closed form (25)-(28) and by shooting."""
def motion_resistance(trolley: TrolleyData = ..., g: float = ...) -> float:
    """F_w [N], Eq. (1)."""
def shaper_impulses(shaper: Literal["zv", "zvd", "ei"], L: float, g: float = ...) -> List[ShaperImpulse]: ...
def shaped_command(shaper: Literal["zv", "zvd", "ei"], L: float, dv: float, u_max: Optional[float] = ..., g: float = ...) -> List[ControlStage]: ...
def adaptive_damping(L: float, dv: float, u_max: Optional[float] = ..., g: float = ...) -> List[ControlStage]: ...
def digital_damping(L: float, dv: float, u_max: Optional[float] = ..., g: float = ...) -> List[ControlStage]: ...
def integration_constants(L: float, task: _Task, V: float, T: float, g: float = ...) -> _FloatArray:
    """C1..C6 of Eqs. (25)-(28)."""
def solve_optimal(L: float, task: _Task, V: float, T: float, g: float = ...) -> OptimalSolution: ...
def table_constants(T_factor: float = ..., task: _Task = ...) -> List[Tuple[float, float, _FloatArray]]:
    """Rows (L, V, C1..C6) of paper 2, Tables 1-2."""
