"""Type stubs of liftdyn (paper 1: ship-lift stability; liftdyn.crane: paper 2). SI units."""

import os
from typing import Any, Callable, Dict, List, Literal, Mapping, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

from . import crane as crane

__version__: str
_Model = Literal["eq12", "appendix-a"]
_Integrator = Literal["rk45", "cvode", "exact"]
_FloatArray = npt.NDArray[np.float64]
_ComplexArray = npt.NDArray[np.complex128]
#: Many designs: one entry per field (FIELDS, optional OPTIONAL_FIELDS), equal lengths or scalars.
_Designs = Union[Mapping[str, Union[float, npt.ArrayLike]], np.ndarray]
#: progress=: None or False (no reports), True (a tqdm bar, or a line on stderr), or callable(done, total).
_Progress = Union[None, bool, Callable[[int, int], object]]
#: An uncertainty spec: a file's path, a pandas DataFrame with its columns, or parameter -> row.
_Spec = Union[str, os.PathLike[str], Any, Mapping[str, Union[Sequence[Any], Mapping[str, Any]]]]

FIELDS: Tuple[str, ...]
OPTIONAL_FIELDS: Tuple[str, ...]
DOFS: Tuple[str, ...]
CRITICAL_STATUS_NAMES: Tuple[str, ...]
PAPER_INITIAL_ALPHA: float  # alpha0 = 0.24 deg [rad], paper 1 Sec. 4
PAPER_INITIAL_THETA: float  # theta0 = 0.2 deg [rad]
PAPER_SIMULATION_TIME: float  # 500 s

class LiftDataError(ValueError):
    """A malformed lifts file: "FILE:LINE: column 'K' (field 12): <problem>"."""

class LiftParameters:
    """Parameters of one ship lift (paper 1, Sec. 2). Keyword names as the lifts file's columns."""
    name: str
    a0: float  # as-built distance of the lifting points [m], Table 1
    L: float  # chamber length [m]
    h: float  # water depth [m], Eq. (5)
    m1: float  # chamber and water [kg]
    m2: float  # one gravity-counterweight group [kg]
    J1: float  # hoist inertia [kg m^2]
    J2: float  # pulley inertia [kg m^2]
    J3: float  # chamber pitch inertia [kg m^2]
    Js: float  # sloshing inertia [kg m^2], Eq. (8)
    Cs: float  # hydrostatic overturning coefficient [N m/rad], Eq. (9)
    K: float  # chamber rope stiffness [N/m]
    C: float  # synchronous-shaft stiffness [N m/rad]
    R: float  # hoist radius [m]
    t1: float  # [-]
    t2: float  # [-]
    gamma1: float  # [N m s/rad]
    gamma2: float  # [N m s/rad]
    gamma3: float  # [N s/m]
    H: Optional[float]  # lifting height [m], Eq. (32)
    B: Optional[float]  # chamber width [m]
    d: Optional[float]  # rope diameter [m], Eq. (32)
    N: Optional[float]  # number of ropes [-], Eq. (32)
    E: Optional[float]  # rope modulus [Pa], Eq. (32)
    def __init__(self, **fields: Union[float, str, None]) -> None: ...
    @staticmethod
    def from_dict(fields: Mapping[str, Any]) -> LiftParameters: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def replace(self, **changes: Union[float, str, None]) -> LiftParameters: ...
    def validate(self) -> None: ...
    def undamped(self) -> LiftParameters: ...
    def hoist_stiffness(self) -> float: ...
    def sloshing_omega_squared(self) -> float: ...

class LiftRecord:
    @property
    def parameters(self) -> LiftParameters: ...
    @property
    def published(self) -> Dict[str, float]: ...
    @property
    def source(self) -> str: ...
    @property
    def line(self) -> int: ...
    def to_dict(self) -> Dict[str, Any]: ...

class LiftTable:
    """The rows of one lifts file and its path (or label)."""
    @property
    def file(self) -> str: ...
    @property
    def lifts(self) -> List[LiftRecord]: ...
    def find(self, name: str) -> LiftRecord:
        """The record of lift `name`, case-insensitively as --lift; ValueError naming the known lifts."""
    def __len__(self) -> int: ...
    def to_dict(self) -> Dict[str, Any]: ...

class Lifts(Dict[str, LiftParameters]):
    """dict name -> LiftParameters; lookups, get and `in` match names case-insensitively."""
    table: LiftTable
    def __init__(self, table: LiftTable) -> None: ...
    def __missing__(self, name: str) -> LiftParameters: ...
    def get(self, name: str, default: Optional[LiftParameters] = ...) -> Optional[LiftParameters]:  # type: ignore[override]
        """The lift `name` (case-insensitively), or default."""

BUNDLED_DAMPING_RATIO: float  # 0.02, the modal damping ratio of data/ship_lifts.csv [-]

def read_lift_table(path: str, *, damping_ratio: Optional[float] = ...) -> LiftTable: ...
def parse_lift_table(text: str, label: str = ..., *, damping_ratio: Optional[float] = ...) -> LiftTable: ...
def bundled_lift_table(*, damping_ratio: Optional[float] = ...) -> LiftTable: ...
def read_lifts(path: Union[str, os.PathLike[str]], *, damping_ratio: Optional[float] = ...) -> Lifts:
    """dict name -> LiftParameters of a lifts file; damping_ratio [-] as --damping-ratio."""
def parse_lifts(text: str, label: str = ..., *, damping_ratio: Optional[float] = ...) -> Lifts: ...
def bundled_lifts(*, damping_ratio: Optional[float] = ...) -> Lifts: ...
def read_lift_records(path: Union[str, os.PathLike[str]], *, damping_ratio: Optional[float] = ...) -> List[LiftRecord]: ...
def bundled_lift_records(*, damping_ratio: Optional[float] = ...) -> List[LiftRecord]: ...
def with_modal_damping(p: LiftParameters, zeta: float) -> LiftParameters:
    """gamma = 2 zeta sqrt(k m) of each motion at a0 [N m s/rad, N s/m] (shiplift/modal_damping.hpp)."""

class LiftsCheck:
    """liftdyn lifts check: the columns the engine reads (table), their units, the warnings."""
    lifts_file: str
    lift_count: int
    damping_ratio: float
    table: Dict[str, Any]
    units: Dict[str, str]
    warnings: List[str]
    def to_dict(self) -> Dict[str, Any]: ...
    def to_pandas(self) -> Any: ...

def lifts_check(path: Union[str, os.PathLike[str]], *, damping_ratio: Optional[float] = ...) -> LiftsCheck: ...

class SecondOrderSystem:
    @property
    def M(self) -> _FloatArray: ...  # (7, 7) [kg, kg m^2]
    @property
    def D(self) -> _FloatArray: ...  # (7, 7) [N s/m, N m s/rad]
    @property
    def S(self) -> _FloatArray: ...  # (7, 7) [N/m, N m/rad], Eqs. (12)
    def to_dict(self) -> Dict[str, Any]: ...

def second_order_system(p: LiftParameters, a: float, *, model: _Model = ..., undamped: bool = ...) -> SecondOrderSystem: ...
def state_matrix(p: LiftParameters, a: float, *, model: _Model = ..., undamped: bool = ...) -> _FloatArray:
    """The 14 x 14 state matrix A of Eq. (14) at a [m], state order of Eq. (15)."""
def eigenvalues(A: _FloatArray) -> _ComplexArray: ...
def state_space(p: LiftParameters, a: float, *, inputs: Optional[List[str]] = ..., outputs: Optional[List[str]] = ...,
                model: _Model = ...) -> Tuple[_FloatArray, _FloatArray, _FloatArray, _FloatArray]:
    """(A, B, C, D) of the forced model at a [m], usable by control.ss and scipy.signal.StateSpace."""
def balance(A: _FloatArray) -> _FloatArray: ...
def characteristic_polynomial(eigenvalues: _ComplexArray) -> _FloatArray: ...
def coefficient_scales(eigenvalues: _ComplexArray) -> _FloatArray: ...
def descartes_sign_changes(b: _FloatArray, scales: _FloatArray = ...) -> int: ...

class Mode:
    @property
    def eigenvalue(self) -> complex: ...  # [1/s]
    @property
    def natural_frequency(self) -> float: ...  # [rad/s]
    @property
    def damping_ratio(self) -> float: ...  # [-]
    @property
    def dominant_dof(self) -> str: ...
    def to_dict(self) -> Dict[str, Any]: ...

class Stability:
    @property
    def eigenvalues(self) -> _ComplexArray: ...  # (14,) [1/s]
    @property
    def spectral_abscissa(self) -> float: ...  # [1/s]
    @property
    def coefficients(self) -> _FloatArray: ...  # b0..b14, Eq. (16)
    @property
    def b14_determinant_mismatch(self) -> float: ...
    @property
    def sign_changes(self) -> int: ...  # Eq. (17)
    @property
    def hurwitz_positive(self) -> Optional[bool]: ...  # Eq. (21); None: unresolved
    @property
    def hurwitz_sign(self) -> _FloatArray: ...
    @property
    def hurwitz_log10_abs(self) -> _FloatArray: ...
    @property
    def hurwitz_values(self) -> _FloatArray: ...
    @property
    def hurwitz_relative_uncertainty(self) -> _FloatArray: ...
    @property
    def verdict(self) -> str: ...  # 'stable' | 'marginal' | 'unstable'
    @property
    def hurwitz_verdict(self) -> str: ...
    @property
    def verdicts_agree(self) -> bool: ...
    @property
    def modes(self) -> List[Mode]: ...
    @property
    def state_matrix(self) -> _FloatArray: ...
    def damp(self) -> Tuple[_FloatArray, _FloatArray, _ComplexArray]:
        """(wn [rad/s], zeta [-], poles [1/s]) of the 14 eigenvalues, like python-control's damp."""
    def plot(self, ax: Any = ...) -> Any:
        """The eigenvalues in the complex plane by dominant coordinate (matplotlib)."""
    def to_dict(self) -> Dict[str, Any]: ...
    def to_pandas(self) -> Any: ...

def stability(p: LiftParameters, a: float, *, model: _Model = ..., undamped: bool = ...) -> Stability: ...

class CriticalStatus:
    found: CriticalStatus
    no_crossing: CriticalStatus
    unstable_at_maximum: CriticalStatus
    failed: CriticalStatus
    __members__: Dict[str, CriticalStatus]
    def __init__(self, value: int) -> None: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

class CriticalDistance:
    """a_cr [m] (None unless status is 'found'), status, evaluations, message."""
    @property
    def a_cr(self) -> Optional[float]: ...
    @property
    def status(self) -> str: ...
    @property
    def evaluations(self) -> int: ...
    @property
    def message(self) -> str: ...
    @property
    def found(self) -> bool: ...
    def __float__(self) -> float: ...
    def to_dict(self) -> Dict[str, Any]: ...

class CriticalDistances:
    """Many designs: a_cr [m] (NaN where not found), status codes, found, evaluations."""
    a_cr: _FloatArray
    status: npt.NDArray[np.int8]
    found: npt.NDArray[np.bool_]
    evaluations: npt.NDArray[np.int32]
    def __init__(self, a_cr: _FloatArray, status: npt.NDArray[np.int8], evaluations: npt.NDArray[np.int32]) -> None: ...
    def status_names(self) -> npt.NDArray[np.str_]: ...
    def __len__(self) -> int: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def to_pandas(self) -> Any: ...

@overload
def a_cr_static(p: LiftParameters, *, model: _Model = ..., undamped: bool = ..., threads: int = ..., progress: _Progress = ..., a_min: float = ..., a_max: float = ..., step_ratio: float = ..., relative_tolerance: float = ...) -> CriticalDistance:
    """Largest root of det S(a) = 0 [m] (paper 1 Eqs. 12; b14 = 0 of Eq. 16)."""
@overload
def a_cr_static(p: _Designs, *, model: _Model = ..., undamped: bool = ..., threads: int = ..., progress: _Progress = ..., a_min: float = ..., a_max: float = ..., step_ratio: float = ..., relative_tolerance: float = ...) -> CriticalDistances: ...
@overload
def a_cr_eigen(p: LiftParameters, *, model: _Model = ..., undamped: bool = ..., threads: int = ..., progress: _Progress = ..., a_min: float = ..., a_max: float = ..., step_ratio: float = ..., relative_tolerance: float = ...) -> CriticalDistance:
    """Smallest a [m] above which every eigenvalue of A(a) (Eq. 14) has Re < 0."""
@overload
def a_cr_eigen(p: _Designs, *, model: _Model = ..., undamped: bool = ..., threads: int = ..., progress: _Progress = ..., a_min: float = ..., a_max: float = ..., step_ratio: float = ..., relative_tolerance: float = ...) -> CriticalDistances: ...
@overload
def spectral_abscissa(p: LiftParameters, a: float, *, model: _Model = ..., undamped: bool = ..., threads: int = ..., progress: _Progress = ...) -> float: ...
@overload
def spectral_abscissa(p: _Designs, a: npt.ArrayLike, *, model: _Model = ..., undamped: bool = ..., threads: int = ..., progress: _Progress = ...) -> _FloatArray: ...
@overload
def stable(p: LiftParameters, a: float, *, model: _Model = ..., undamped: bool = ..., threads: int = ..., progress: _Progress = ...) -> Optional[bool]: ...
@overload
def stable(p: _Designs, a: npt.ArrayLike, *, model: _Model = ..., undamped: bool = ..., threads: int = ..., progress: _Progress = ...) -> npt.NDArray[np.object_]: ...
class UncertaintyResult:
    """Monte Carlo distribution of a_cr (liftdyn uncertainty); estimates are dicts value, ci95_lower, ci95_upper, status."""
    lift: str
    criterion: str
    inputs: Dict[str, str]
    samples: int
    seed: int
    n_required: float
    found: int
    no_crossing: int
    unstable_at_maximum: int
    failed: int
    failures: Dict[str, int]
    first_failure: Optional[str]
    mean_a_cr: Dict[str, Any]  # [m]
    sd_a_cr: Dict[str, Any]  # [m]
    quantiles_a_cr: Dict[float, Dict[str, Any]]  # probability -> estimate [m]
    unstable_at_a0: int
    below_required: int
    decided: int
    p_unstable: Dict[str, Any]
    p_below_required: Dict[str, Any]
    histogram_lower: _FloatArray  # [m]
    histogram_upper: _FloatArray  # [m]
    histogram_count: npt.NDArray[np.uint64]
    outside_histogram: int
    below_histogram: int  # found samples below the first bin
    above_histogram: int  # found samples above the last bin
    @property
    def histogram(self) -> Dict[str, Any]:
        """bin_lower, bin_upper [m], count: the histogram's table."""
    def plot(self, ax: Any = ..., a0: Optional[float] = ...) -> Any:
        """Histogram of a_cr, the required margin marked (matplotlib)."""
    def to_dict(self) -> Dict[str, Any]: ...
    def to_pandas(self) -> Any: ...

class SobolResult:
    """Sobol indices of a_cr (liftdyn sobol): S1, ST and their 95 % intervals, one entry per parameter
    (NaN where the index's status says why it has no interval)."""
    lift: str
    criterion: str
    inputs: Dict[str, str]
    samples: int
    seed: int
    bootstrap: int
    model_evaluations: int
    rows: int
    excluded_rows: int
    ok: bool
    status: str
    mean: Optional[float]  # [m]
    variance: Optional[float]  # [m^2]
    parameters: List[str]
    S1: _FloatArray
    S1_ci95_lower: _FloatArray
    S1_ci95_upper: _FloatArray
    S1_status: List[str]
    ST: _FloatArray
    ST_ci95_lower: _FloatArray
    ST_ci95_upper: _FloatArray
    ST_status: List[str]
    @property
    def indices(self) -> Dict[str, Any]:
        """parameter, S1, ..., ST_status: the indices' table."""
    def plot(self, ax: Any = ...) -> Any:
        """S1 and ST bars with their intervals (matplotlib)."""
    def to_dict(self) -> Dict[str, Any]: ...
    def to_pandas(self) -> Any: ...

class ReliabilityResult:
    """Pf = P(a0 <= n_required a_cr) by one method (liftdyn reliability): beta, pf, its 95 % interval
    and cov (sampling methods), the design point [units of each input] and the importance factors
    alpha^2 (None without a design point), the evaluations, status and message."""
    lift: str
    criterion: str
    n_required: float
    inputs: Dict[str, str]
    parameters: List[str]
    method: str
    samples: int
    seed: int
    beta: Optional[float]
    pf: Optional[float]
    pf_ci95_lower: Optional[float]
    pf_ci95_upper: Optional[float]
    cov: Optional[float]
    design_point: Optional[Dict[str, float]]
    importance: Optional[Dict[str, float]]
    a_cr_at_design_point: Optional[float]  # [m]
    form_status: str
    pf_form: Optional[float]
    pf_breitung: Optional[float]
    pf_hohenbichler: Optional[float]
    pf_tvedt: Optional[float]
    curvatures: List[float]
    levels: int
    failing_samples: int
    model_evaluations: int
    model_failures: int
    design_points: int
    status: str
    message: str
    def plot(self, ax: Any = ...) -> Any:
        """Importance factors alpha^2 at the design point (matplotlib)."""
    def to_dict(self) -> Dict[str, Any]: ...
    def to_pandas(self) -> Any: ...

class ReliabilityDesignResult:
    """The design for a target Pf (liftdyn reliability-design): a0 (vary 'a0') or H, d [m] (vary 'H,d'),
    FORM's pf_form and the importance-sampling check pf_check with its interval; the entries of the
    other design variable are absent."""
    lift: str
    criterion: str
    n_required: float
    inputs: Dict[str, str]
    vary: str
    pf_target: float
    a0: Optional[float]  # [m]
    delta_a0: float  # [m]
    H: Optional[float]  # [m]
    d: Optional[float]  # [m]
    cost: str
    cost_value: Optional[float]  # [m] or [m^3]
    a_cr: Optional[float]  # [m]
    K: Optional[float]  # [N/m]
    R: Optional[float]  # [m]
    performance_measure: Optional[float]  # [m]
    constraint_active: bool
    unconstrained: Dict[str, float]
    beta_form: Optional[float]
    pf_form: Optional[float]
    design_point: Optional[Dict[str, float]]
    importance: Optional[Dict[str, float]]
    check_method: str
    check_samples: int
    pf_check: Optional[float]
    pf_check_ci95_lower: Optional[float]
    pf_check_ci95_upper: Optional[float]
    cov_check: Optional[float]
    model_evaluations: int
    status: str
    message: str
    def plot(self, ax: Any = ...) -> Any:
        """Importance factors alpha^2 at the design's design point (vary 'H,d'; matplotlib)."""
    def to_dict(self) -> Dict[str, Any]: ...
    def to_pandas(self) -> Any: ...

def reliability(p: LiftParameters, spec: _Spec, *, method: Literal["form", "sorm", "importance", "subset", "monte-carlo"], samples: int = ..., seed: int = ..., criterion: Literal["static", "eigen", "eq18"] = ..., n_required: float = ..., model: _Model = ..., threads: int = ..., target_cov: float = ..., design_points: int = ...) -> ReliabilityResult:
    """Pf = P(a0 <= n_required a_cr) over the spec's inputs, as liftdyn reliability."""
def reliability_design(p: LiftParameters, spec: _Spec, *, pf_target: float, vary: Literal["a0", "H,d"], samples: int = ..., seed: int = ..., criterion: Literal["static", "eigen", "eq18"] = ..., n_required: float = ..., model: _Model = ..., threads: int = ..., H_min: float = ..., H_max: float = ..., d_min: float = ..., d_max: float = ..., cost: Literal["a-cr", "rope"] = ...) -> ReliabilityDesignResult:
    """The smallest mean a0 or the (H, d) of least cost with Pf <= pf_target, as liftdyn reliability-design."""
def uncertainty(p: LiftParameters, spec: _Spec, *, samples: int, seed: int, criterion: Literal["static", "eigen", "eq18"] = ..., n_required: float = ..., model: _Model = ..., threads: int = ..., max_samples: int = ..., progress: _Progress = ...) -> UncertaintyResult:
    """Monte Carlo distribution of a_cr [m] over the spec's inputs, as liftdyn uncertainty."""
def sobol(p: LiftParameters, spec: _Spec, *, samples: int, seed: int, criterion: Literal["static", "eigen", "eq18"] = ..., model: _Model = ..., bootstrap: int = ..., threads: int = ..., max_samples: int = ..., progress: _Progress = ...) -> SobolResult:
    """First-order and total Sobol indices of a_cr over the spec's inputs, as liftdyn sobol."""
def a_cr_time(p: LiftParameters, *, integrator: _Integrator = ..., undamped: bool = ..., model: _Model = ..., tolerance: float = ..., t_end: float = ..., growth_factor: float = ..., rtol: float = ..., atol: float = ..., cvode_method: Literal["bdf", "adams"] = ..., step: float = ...) -> CriticalDistance:
    """Time-domain a_cr [m] of paper 1, Sec. 4 (500 s runs from alpha0, theta0), bisected to tolerance [m]."""
def a_cr_static_closed_form(p: LiftParameters, *, model: _Model = ...) -> Optional[float]: ...
def critical(p: LiftParameters, method: Literal["eq18", "static", "eigen", "time"], *, undamped: bool = ..., model: _Model = ..., integrator: _Integrator = ..., **options: Any) -> CriticalDistance: ...
def a_cr_eq18_result(p: LiftParameters) -> CriticalDistance:
    """Eq. (18) as printed as a CriticalDistance [m]."""

def a_cr_eq18(p: LiftParameters) -> Optional[float]:
    """a_cr [m], Eq. (18) as printed."""
def a_prime_eq23(p: LiftParameters) -> Optional[float]:
    """a' [m], Eq. (23)."""
def a_dprime_eq29(p: LiftParameters) -> float:
    """a'' = sqrt(2 Cs / K) [m], Eq. (29)."""
def eta_eq24(p: LiftParameters, t2: float) -> Optional[float]: ...
def deta_dt2_eq25(p: LiftParameters, t2: float) -> float: ...
def deta_dt2_exact(p: LiftParameters, t2: float) -> Optional[float]: ...
def t2_extrema_eq26_printed(p: LiftParameters) -> Optional[Tuple[float, float]]: ...
def t2_extrema_of_eta(p: LiftParameters) -> Optional[Tuple[float, float]]: ...
def xi_eq30(p: LiftParameters) -> Optional[float]: ...
def dxi_dC_eq31(p: LiftParameters) -> Optional[float]: ...
def rope_stiffness_eq32(E: float, d: float, N: float, H: float) -> float:
    """K = E pi (d/2)^2 N / H [N/m], Eq. (32)."""
def safety_factor(a0: float, a: float) -> float: ...

class Eq19Terms:
    @property
    def A1(self) -> float: ...
    @property
    def A2(self) -> float: ...
    @property
    def B1(self) -> float: ...
    @property
    def B2(self) -> float: ...
    @property
    def B3(self) -> float: ...
    def to_dict(self) -> Dict[str, Any]: ...

def eq19_terms(p: LiftParameters) -> Eq19Terms: ...

class IntegrationSummary:
    @property
    def status(self) -> str: ...
    @property
    def steps(self) -> int: ...
    @property
    def rejected_steps(self) -> int: ...
    @property
    def rhs_evaluations(self) -> int: ...
    @property
    def t_final(self) -> float: ...  # [s]
    @property
    def message(self) -> str: ...
    @property
    def failed(self) -> bool: ...
    def to_dict(self) -> Dict[str, Any]: ...

class Simulation:
    @property
    def t(self) -> _FloatArray: ...  # (n,) [s]
    @property
    def x(self) -> _FloatArray: ...  # (n, 14), Eq. (15)
    @property
    def q(self) -> _FloatArray: ...  # (n, 7): phi1, phi2, alpha, theta [rad], y1, y2, y3 [m]
    @property
    def summary(self) -> IntegrationSummary: ...
    @property
    def status(self) -> str: ...
    @property
    def message(self) -> str: ...
    @property
    def y(self) -> _FloatArray:
        """States (14, n): the shape of solve_ivp(...).y."""
    def __len__(self) -> int: ...
    def to_dataframe(self) -> Any: ...
    def plot(self, ax: Any = ..., coordinates: Sequence[str] = ..., **style: Any) -> Any:
        """The coordinates against t [s] (matplotlib)."""
    def to_dict(self) -> Dict[str, Any]: ...
    def to_pandas(self) -> Any: ...

def paper_initial_state() -> _FloatArray: ...
def initial_state(q0: npt.ArrayLike, v0: npt.ArrayLike = ...) -> _FloatArray: ...
def simulate(p: LiftParameters, a: float, *, t_end: float = ..., dt: float = ..., integrator: _Integrator = ..., undamped: bool = ..., model: _Model = ..., q0: Optional[npt.ArrayLike] = ..., v0: Optional[npt.ArrayLike] = ..., rtol: float = ..., atol: float = ..., cvode_method: Literal["bdf", "adams"] = ...) -> Simulation:
    """Response of X' = A(a) X (paper 1, Sec. 4), sampled every dt [s] up to t_end [s]."""
def to_dataframe(result: Any) -> Any: ...

def with_parameter(p: LiftParameters, name: str, value: float) -> LiftParameters: ...
class Sweep(Dict[str, Any]):
    """liftdyn sweep: a dict of the program's columns (arrays, 'status'), the swept values under `parameter`."""
    parameter: str
    def __init__(self, columns: Dict[str, Any], parameter: str) -> None: ...
    def plot(self, ax: Any = ..., columns: Optional[Sequence[str]] = ..., **style: Any) -> Any:
        """Columns (default the a_cr_* critical distances) against the swept parameter (matplotlib)."""
    def to_dict(self) -> Dict[str, Any]: ...
    def to_pandas(self) -> Any: ...

def sweep(p: LiftParameters, parameter: str, start: float, stop: float, steps: int, *, fixed: Sequence[Tuple[str, float]] = ..., model: _Model = ..., threads: int = ...) -> Sweep:
    """Critical distances [m] over a parameter range (paper 1, Figs. 4-7): a Sweep (dict of arrays + 'status')."""

class SearchSummary:
    @property
    def status(self) -> str: ...
    @property
    def global_evaluations(self) -> int: ...
    @property
    def local_evaluations(self) -> int: ...
    @property
    def global_result(self) -> str: ...
    @property
    def local_result(self) -> str: ...
    def brief_report(self) -> str: ...
    def to_dict(self) -> Dict[str, Any]: ...

class HdVariableKkt:
    @property
    def at_lower(self) -> bool: ...
    @property
    def at_upper(self) -> bool: ...
    @property
    def derivative(self) -> float: ...
    @property
    def multiplier(self) -> float: ...
    def to_dict(self) -> Dict[str, Any]: ...

class HdOptimum:
    @property
    def criterion(self) -> str: ...
    @property
    def H(self) -> float: ...  # [m]
    @property
    def d(self) -> float: ...  # [m]
    @property
    def a_min(self) -> float: ...  # [m]
    @property
    def K(self) -> float: ...  # [N/m]
    @property
    def R(self) -> float: ...  # [m]
    @property
    def kkt(self) -> List[HdVariableKkt]: ...
    @property
    def summary(self) -> SearchSummary: ...
    def to_dict(self) -> Dict[str, Any]: ...

class HdDesign:
    @property
    def eq18(self) -> HdOptimum: ...
    @property
    def exact(self) -> HdOptimum: ...
    @property
    def a_cr_static_check(self) -> float: ...
    def to_dict(self) -> Dict[str, Any]: ...

def optimize_hd(p: LiftParameters, *, H_min: float = ..., H_max: float = ..., d_min: float = ..., d_max: float = ..., N: float = ..., E: float = ..., hoist_diameter_ratio: float = ..., model: _Model = ...) -> HdDesign:
    """min a(H, d) of Eq. (33) over the box (paper 1, Sec. 3.4)."""
def hd_critical_distance(p: LiftParameters, H: float, d: float, *, criterion: Literal["eq18", "static"] = ..., N: float = ..., E: float = ..., hoist_diameter_ratio: float = ..., model: _Model = ...) -> Optional[float]: ...

class CoefficientMinimum:
    @property
    def i(self) -> int: ...
    @property
    def min(self) -> float: ...  # [1/s^i]
    @property
    def argmin(self) -> float: ...  # [m]
    @property
    def scale(self) -> float: ...
    @property
    def summary(self) -> SearchSummary: ...
    def to_dict(self) -> Dict[str, Any]: ...

def coeff_min(p: LiftParameters, *, a_min: float = ..., a_max: float = ..., model: _Model = ..., threads: int = ...) -> List[CoefficientMinimum]:
    """min b_i(a), i = 10..14 (paper 1, Sec. 3.1)."""
def coefficients_at(p: LiftParameters, a: float, *, model: _Model = ...) -> _FloatArray: ...

class RootLocusCrossing:
    @property
    def branch(self) -> int: ...
    @property
    def step(self) -> int: ...
    @property
    def a(self) -> float: ...  # [m]
    @property
    def direction(self) -> int: ...
    @property
    def eigenvalue(self) -> complex: ...
    @property
    def dominant_dof(self) -> str: ...
    def to_dict(self) -> Dict[str, Any]: ...

class RootLocus:
    @property
    def a(self) -> List[float]: ...
    @property
    def branches(self) -> _ComplexArray: ...  # (steps, 14)
    @property
    def crossings(self) -> List[RootLocusCrossing]: ...
    def plot(self, ax: Any = ...) -> Any:
        """Branches in the complex plane, crossings of Re = 0 marked (matplotlib)."""
    def to_dict(self) -> Dict[str, Any]: ...
    def to_pandas(self) -> Any: ...

def root_locus(p: LiftParameters, start: float, stop: float, steps: int, *, model: _Model = ..., threads: int = ...) -> RootLocus: ...

class BatchRow:
    @property
    def name(self) -> str: ...
    @property
    def a0(self) -> float: ...
    @property
    def a_cr_eq18(self) -> Optional[float]: ...
    @property
    def a_prime_eq23(self) -> Optional[float]: ...
    @property
    def a_dprime_eq29(self) -> float: ...
    @property
    def a_cr_static(self) -> CriticalDistance: ...
    @property
    def a_cr_eigen(self) -> CriticalDistance: ...
    @property
    def a_cr_time_damped(self) -> Optional[float]: ...
    @property
    def a_cr_time_undamped(self) -> Optional[float]: ...
    @property
    def n_eq18(self) -> Optional[float]: ...
    @property
    def n_eigen(self) -> Optional[float]: ...
    @property
    def stable_at_a0(self) -> Optional[bool]: ...  # None: unresolved (see message)
    @property
    def time_domain(self) -> bool: ...
    @property
    def pub_a_cr(self) -> Optional[float]: ...
    @property
    def pub_a_prime(self) -> Optional[float]: ...
    @property
    def pub_a_dprime(self) -> Optional[float]: ...
    @property
    def pub_n(self) -> Optional[float]: ...
    @property
    def dev_a_cr_eq18_pct(self) -> Optional[float]: ...
    @property
    def dev_a_prime_pct(self) -> Optional[float]: ...
    @property
    def dev_a_dprime_pct(self) -> Optional[float]: ...
    @property
    def status(self) -> str: ...  # "ok" | "invalid-input" | "numerical-failure"
    @property
    def message(self) -> str: ...
    def to_dict(self) -> Dict[str, Any]: ...

def batch_row(record: LiftRecord, *, time_domain: bool = ..., model: _Model = ...) -> BatchRow: ...

class BatchTable:
    """liftdyn batch: the program's columns (table) and the BatchRow of every lift (rows)."""
    lifts_file: str
    lifts: int
    time_domain: bool
    table: Dict[str, Any]
    rows: List[BatchRow]
    def to_dict(self) -> Dict[str, Any]: ...
    def to_pandas(self) -> Any: ...

def batch(lifts: Union[None, str, os.PathLike[str], Lifts] = ..., *, time_domain: bool = ..., model: _Model = ..., integrator: _Integrator = ..., damping_ratio: Optional[float] = ...) -> BatchTable:
    """Every critical distance [m] of every lift of a lifts file, as liftdyn batch."""

class Sensitivity:
    """liftdyn sensitivity: d a_cr / dp and the elasticities d ln a / d ln p [-] of every parameter (rows)."""
    lift: str
    a: float  # [m]
    a_cr_static: Optional[float]  # [m]
    a_cr_eq18: Optional[float]  # [m]
    a_prime_eq23: Optional[float]  # [m]
    a_dprime_eq29: Optional[float]  # [m]
    spectral_abscissa: float  # [1/s]
    status: str
    rows: Dict[str, Any]
    units: Dict[str, str]
    def elasticities(self, criterion: Literal["static", "static_eigen", "eq18", "eq23", "eq29"] = ...) -> Dict[str, float]: ...
    def plot(self, ax: Any = ..., criterion: Union[str, Sequence[str]] = ...) -> Any:
        """Tornado chart of the elasticities (matplotlib)."""
    def to_dict(self) -> Dict[str, Any]: ...
    def to_pandas(self) -> Any: ...

def sensitivity(p: LiftParameters, a: Optional[float] = ..., *, model: _Model = ...) -> Sensitivity:
    """Exact local sensitivities of a_cr [m] to every parameter (forward AD), as liftdyn sensitivity."""
def coeff_curve(p: LiftParameters, *, a_min: float = ..., a_max: float = ..., steps: int = ..., model: _Model = ..., threads: int = ...) -> Dict[str, _FloatArray]:
    """b10..b14 [1/s^i] against a [m] (paper 1, Fig. 3), as liftdyn coeff-curve."""
def report() -> str:
    """docs/reproduction.md, as liftdyn report."""
def damp(p: LiftParameters, a: float, *, model: _Model = ..., undamped: bool = ...) -> Tuple[_FloatArray, _FloatArray, _ComplexArray]:
    """(wn [rad/s], zeta [-], poles [1/s]) of A(a), like python-control's damp."""


class FrequencyResponse:
    """liftdyn frequency-response: omega [rad/s], magnitude, phase [rad], the grid's peak and the H-infinity norm."""
    input: str
    output: str
    unit: str
    omega: _FloatArray
    magnitude: _FloatArray
    phase: _FloatArray
    peak_omega: float  # [rad/s]
    peak_magnitude: float
    hinf_norm: float  # NaN when unstable
    hinf_omega: float  # [rad/s]
    hinf_status: str  # "ok" | "unstable" | "not-converged"
    hinf_message: str
    def plot(self, ax: Any = ...) -> Any:
        """Bode plot with the H-infinity norm (matplotlib)."""
    def to_dict(self) -> Dict[str, Any]: ...
    def to_pandas(self) -> Any: ...

def frequency_response(p: LiftParameters, a: float, input: str, output: str, *, from_: float, to: float, steps: int, model: _Model = ...) -> FrequencyResponse:
    """H(i omega) of one load and one response, its peak and H-infinity norm, as liftdyn frequency-response."""

class ForcedResponse:
    """liftdyn forced-response: t [s], y (output -> array), the peaks (peak, peak_value, peak_time), units, status."""
    input: str
    t: _FloatArray
    y: Dict[str, _FloatArray]
    peak: Dict[str, float]
    peak_value: Dict[str, float]
    peak_time: Dict[str, float]  # [s]
    units: Dict[str, str]
    status: str  # "success" | "overflow"
    message: str
    def plot(self, ax: Any = ..., outputs: Sequence[str] = ...) -> Any:
        """The outputs against t with their peaks (matplotlib)."""
    def to_dict(self) -> Dict[str, Any]: ...
    def to_pandas(self) -> Any: ...

def forced_response(p: LiftParameters, a: float, input: str, t: Optional[npt.ArrayLike] = ..., value: Optional[npt.ArrayLike] = ..., *, record: Union[None, str, os.PathLike[str]] = ..., outputs: Optional[List[str]] = ..., model: _Model = ...) -> ForcedResponse:
    """The exact first-order-hold response to one sampled load from rest, as liftdyn forced-response."""

class RandomResponse:
    """liftdyn random-response: rows (output, rms, unit, rms_rate, upcrossing_rate, peak_factor, expected_peak, status, message)."""
    input: str
    spectrum: str
    S0: float
    duration: Optional[float]  # [s]
    status: str  # "ok" | "unstable"
    message: str
    rows: Dict[str, Any]
    def plot(self, ax: Any = ...) -> Any:
        """rms and expected peak of every output, relative (matplotlib)."""
    def to_dict(self) -> Dict[str, Any]: ...
    def to_pandas(self) -> Any: ...

def random_response(p: LiftParameters, a: float, input: str, spectrum: Literal["white", "kanai-tajimi", "clough-penzien"], S0: float, *, omega_g: Optional[float] = ..., zeta_g: Optional[float] = ..., omega_f: Optional[float] = ..., zeta_f: Optional[float] = ..., duration: Optional[float] = ..., model: _Model = ...) -> RandomResponse:
    """Stationary rms and Davenport's expected peaks under a random load (Lyapunov), as liftdyn random-response."""
