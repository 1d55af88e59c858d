"""Type stubs of liftdyn (paper 1: ship-lift stability; liftdyn.crane: paper 2). SI units."""

import os
from typing import Any, Callable, Dict, List, Literal, Mapping, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

from . import crane as crane

__version__: str
Model = Literal["eq12", "appendix-a"]
Integrator = Literal["rk45", "cvode", "exact"]
FloatArray = npt.NDArray[np.float64]
ComplexArray = npt.NDArray[np.complex128]
#: Many designs: one entry per field (FIELDS, optional OPTIONAL_FIELDS), equal lengths or scalars.
Designs = Union[Mapping[str, Union[float, npt.ArrayLike]], np.ndarray]
#: progress=: None or False (no reports), True (a tqdm bar, or a line on stderr), or callable(done, total).
Progress = Union[None, bool, Callable[[int, int], object]]
#: An uncertainty spec: a file's path, a pandas DataFrame with its columns, or parameter -> row.
Spec = Union[str, os.PathLike[str], Any, Mapping[str, Union[Sequence[Any], Mapping[str, Any]]]]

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
    parameters: LiftParameters
    published: Dict[str, float]
    source: str
    line: int

class LiftTable:
    """The rows of one lifts file and its path (or label)."""
    file: str
    lifts: List[LiftRecord]
    def find(self, name: str) -> LiftRecord:
        """The record of lift `name`, case-insensitively as --lift; ValueError naming the known lifts."""
    def __len__(self) -> int: ...

class Lifts(Dict[str, LiftParameters]):
    """dict name -> LiftParameters; lookups, get and `in` match names case-insensitively."""
    table: LiftTable
    def __init__(self, table: LiftTable) -> None: ...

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
    M: FloatArray  # (7, 7) [kg, kg m^2]
    D: FloatArray  # (7, 7) [N s/m, N m s/rad]
    S: FloatArray  # (7, 7) [N/m, N m/rad], Eqs. (12)

def second_order_system(p: LiftParameters, a: float, *, model: Model = ..., undamped: bool = ...) -> SecondOrderSystem: ...
def state_matrix(p: LiftParameters, a: float, *, model: Model = ..., undamped: bool = ...) -> FloatArray:
    """The 14 x 14 state matrix A of Eq. (14) at a [m], state order of Eq. (15)."""
def eigenvalues(A: FloatArray) -> ComplexArray: ...
def balance(A: FloatArray) -> FloatArray: ...
def characteristic_polynomial(eigenvalues: ComplexArray) -> FloatArray: ...
def coefficient_scales(eigenvalues: ComplexArray) -> FloatArray: ...
def descartes_sign_changes(b: FloatArray, scales: FloatArray = ...) -> int: ...

class Mode:
    eigenvalue: complex  # [1/s]
    natural_frequency: float  # [rad/s]
    damping_ratio: float  # [-]
    dominant_dof: str

class Stability:
    eigenvalues: ComplexArray  # (14,) [1/s]
    spectral_abscissa: float  # [1/s]
    coefficients: FloatArray  # b0..b14, Eq. (16)
    b14_determinant_mismatch: float
    sign_changes: int  # Eq. (17)
    hurwitz_positive: Optional[bool]  # Eq. (21); None: unresolved
    hurwitz_sign: FloatArray
    hurwitz_log10_abs: FloatArray
    hurwitz_values: FloatArray
    hurwitz_relative_uncertainty: FloatArray
    verdict: str  # 'stable' | 'marginal' | 'unstable'
    hurwitz_verdict: str
    verdicts_agree: bool
    modes: List[Mode]
    state_matrix: FloatArray
    def damp(self) -> Tuple[FloatArray, FloatArray, ComplexArray]:
        """(wn [rad/s], zeta [-], poles [1/s]) of the 14 eigenvalues, like python-control's damp."""

def stability(p: LiftParameters, a: float, *, model: Model = ..., undamped: bool = ...) -> Stability: ...

class CriticalStatus:
    found: CriticalStatus
    no_crossing: CriticalStatus
    unstable_at_maximum: CriticalStatus
    failed: CriticalStatus

class CriticalDistance:
    """a_cr [m] (None unless status is 'found'), status, evaluations, message."""
    a_cr: Optional[float]
    status: str
    evaluations: int
    message: str
    found: bool
    def __float__(self) -> float: ...

class CriticalDistances:
    """Many designs: a_cr [m] (NaN where not found), status codes, found, evaluations."""
    a_cr: FloatArray
    status: npt.NDArray[np.int8]
    found: npt.NDArray[np.bool_]
    evaluations: npt.NDArray[np.int32]
    def status_names(self) -> npt.NDArray[np.str_]: ...
    def __len__(self) -> int: ...

@overload
def a_cr_static(p: LiftParameters, *, model: Model = ..., undamped: bool = ..., threads: int = ..., progress: Progress = ..., a_min: float = ..., a_max: float = ..., step_ratio: float = ..., relative_tolerance: float = ...) -> CriticalDistance:
    """Largest root of det S(a) = 0 [m] (paper 1 Eqs. 12; b14 = 0 of Eq. 16)."""
@overload
def a_cr_static(p: Designs, *, model: Model = ..., undamped: bool = ..., threads: int = ..., progress: Progress = ..., a_min: float = ..., a_max: float = ..., step_ratio: float = ..., relative_tolerance: float = ...) -> CriticalDistances: ...
@overload
def a_cr_eigen(p: LiftParameters, *, model: Model = ..., undamped: bool = ..., threads: int = ..., progress: Progress = ..., a_min: float = ..., a_max: float = ..., step_ratio: float = ..., relative_tolerance: float = ...) -> CriticalDistance:
    """Smallest a [m] above which every eigenvalue of A(a) (Eq. 14) has Re < 0."""
@overload
def a_cr_eigen(p: Designs, *, model: Model = ..., undamped: bool = ..., threads: int = ..., progress: Progress = ..., a_min: float = ..., a_max: float = ..., step_ratio: float = ..., relative_tolerance: float = ...) -> CriticalDistances: ...
@overload
def spectral_abscissa(p: LiftParameters, a: float, *, model: Model = ..., undamped: bool = ..., threads: int = ..., progress: Progress = ...) -> float: ...
@overload
def spectral_abscissa(p: Designs, a: npt.ArrayLike, *, model: Model = ..., undamped: bool = ..., threads: int = ..., progress: Progress = ...) -> FloatArray: ...
@overload
def stable(p: LiftParameters, a: float, *, model: Model = ..., undamped: bool = ..., threads: int = ..., progress: Progress = ...) -> Optional[bool]: ...
@overload
def stable(p: Designs, a: npt.ArrayLike, *, model: Model = ..., undamped: bool = ..., threads: int = ..., progress: Progress = ...) -> npt.NDArray[np.object_]: ...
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
    histogram_lower: FloatArray  # [m]
    histogram_upper: FloatArray  # [m]
    histogram_count: npt.NDArray[np.uint64]
    outside_histogram: int
    def to_dict(self) -> Dict[str, Any]: ...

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
    S1: FloatArray
    S1_ci95_lower: FloatArray
    S1_ci95_upper: FloatArray
    S1_status: List[str]
    ST: FloatArray
    ST_ci95_lower: FloatArray
    ST_ci95_upper: FloatArray
    ST_status: List[str]
    def to_dict(self) -> Dict[str, Any]: ...

def uncertainty(p: LiftParameters, spec: Spec, *, samples: int, seed: int, criterion: Literal["static", "eigen", "eq18"] = ..., n_required: float = ..., model: Model = ..., threads: int = ..., max_samples: int = ..., progress: Progress = ...) -> UncertaintyResult:
    """Monte Carlo distribution of a_cr [m] over the spec's inputs, as liftdyn uncertainty."""
def sobol(p: LiftParameters, spec: Spec, *, samples: int, seed: int, criterion: Literal["static", "eigen", "eq18"] = ..., model: Model = ..., bootstrap: int = ..., threads: int = ..., max_samples: int = ..., progress: Progress = ...) -> SobolResult:
    """First-order and total Sobol indices of a_cr over the spec's inputs, as liftdyn sobol."""
def a_cr_time(p: LiftParameters, *, integrator: Integrator = ..., undamped: bool = ..., model: Model = ..., tolerance: float = ..., t_end: float = ..., growth_factor: float = ..., rtol: float = ..., atol: float = ..., cvode_method: Literal["bdf", "adams"] = ..., step: float = ...) -> CriticalDistance:
    """Time-domain a_cr [m] of paper 1, Sec. 4 (500 s runs from alpha0, theta0), bisected to tolerance [m]."""
def a_cr_static_closed_form(p: LiftParameters, *, model: Model = ...) -> Optional[float]: ...
def critical(p: LiftParameters, method: Literal["eq18", "static", "eigen", "time"], *, undamped: bool = ..., model: Model = ..., integrator: Integrator = ..., **options: Any) -> CriticalDistance: ...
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
    A1: float
    A2: float
    B1: float
    B2: float
    B3: float

def eq19_terms(p: LiftParameters) -> Eq19Terms: ...

class IntegrationSummary:
    status: str
    steps: int
    rejected_steps: int
    rhs_evaluations: int
    t_final: float  # [s]
    message: str
    failed: bool

class Simulation:
    t: FloatArray  # (n,) [s]
    x: FloatArray  # (n, 14), Eq. (15)
    q: FloatArray  # (n, 7): phi1, phi2, alpha, theta [rad], y1, y2, y3 [m]
    summary: IntegrationSummary
    status: str
    message: str
    @property
    def y(self) -> FloatArray:
        """States (14, n): the shape of solve_ivp(...).y."""
    def __len__(self) -> int: ...
    def to_dataframe(self) -> Any: ...

def paper_initial_state() -> FloatArray: ...
def initial_state(q0: npt.ArrayLike, v0: npt.ArrayLike = ...) -> FloatArray: ...
def simulate(p: LiftParameters, a: float, *, t_end: float = ..., dt: float = ..., integrator: Integrator = ..., undamped: bool = ..., model: Model = ..., q0: Optional[npt.ArrayLike] = ..., v0: Optional[npt.ArrayLike] = ..., rtol: float = ..., atol: float = ..., cvode_method: Literal["bdf", "adams"] = ...) -> Simulation:
    """Response of X' = A(a) X (paper 1, Sec. 4), sampled every dt [s] up to t_end [s]."""
def to_dataframe(result: Any) -> Any: ...

def with_parameter(p: LiftParameters, name: str, value: float) -> LiftParameters: ...
def sweep(p: LiftParameters, parameter: str, start: float, stop: float, steps: int, *, fixed: Sequence[Tuple[str, float]] = ..., model: Model = ..., threads: int = ...) -> Dict[str, Any]:
    """Critical distances [m] over a parameter range (paper 1, Figs. 4-7): dict of arrays + 'status'."""

class SearchSummary:
    status: str
    global_evaluations: int
    local_evaluations: int
    global_result: str
    local_result: str
    def brief_report(self) -> str: ...

class HdVariableKkt:
    at_lower: bool
    at_upper: bool
    derivative: float
    multiplier: float

class HdOptimum:
    criterion: str
    H: float  # [m]
    d: float  # [m]
    a_min: float  # [m]
    K: float  # [N/m]
    R: float  # [m]
    kkt: List[HdVariableKkt]
    summary: SearchSummary

class HdDesign:
    eq18: HdOptimum
    exact: HdOptimum
    a_cr_static_check: float

def optimize_hd(p: LiftParameters, *, H_min: float = ..., H_max: float = ..., d_min: float = ..., d_max: float = ..., N: float = ..., E: float = ..., hoist_diameter_ratio: float = ..., model: Model = ...) -> HdDesign:
    """min a(H, d) of Eq. (33) over the box (paper 1, Sec. 3.4)."""
def hd_critical_distance(p: LiftParameters, H: float, d: float, *, criterion: Literal["eq18", "static"] = ..., N: float = ..., E: float = ..., hoist_diameter_ratio: float = ..., model: Model = ...) -> Optional[float]: ...

class CoefficientMinimum:
    i: int
    min: float  # [1/s^i]
    argmin: float  # [m]
    scale: float
    summary: SearchSummary

def coeff_min(p: LiftParameters, *, a_min: float = ..., a_max: float = ..., model: Model = ..., threads: int = ...) -> List[CoefficientMinimum]:
    """min b_i(a), i = 10..14 (paper 1, Sec. 3.1)."""
def coefficients_at(p: LiftParameters, a: float, *, model: Model = ...) -> FloatArray: ...

class RootLocusCrossing:
    branch: int
    step: int
    a: float  # [m]
    direction: int
    eigenvalue: complex
    dominant_dof: str

class RootLocus:
    a: List[float]
    branches: ComplexArray  # (steps, 14)
    crossings: List[RootLocusCrossing]

def root_locus(p: LiftParameters, start: float, stop: float, steps: int, *, model: Model = ..., threads: int = ...) -> RootLocus: ...

class BatchRow:
    name: str
    a0: float
    a_cr_eq18: Optional[float]
    a_prime_eq23: Optional[float]
    a_dprime_eq29: float
    a_cr_static: CriticalDistance
    a_cr_eigen: CriticalDistance
    a_cr_time_damped: Optional[float]
    a_cr_time_undamped: Optional[float]
    n_eq18: Optional[float]
    n_eigen: Optional[float]
    stable_at_a0: Optional[bool]  # None: unresolved (see message)
    time_domain: bool
    pub_a_cr: Optional[float]
    pub_a_prime: Optional[float]
    pub_a_dprime: Optional[float]
    pub_n: Optional[float]
    dev_a_cr_eq18_pct: Optional[float]
    dev_a_prime_pct: Optional[float]
    dev_a_dprime_pct: Optional[float]
    status: str  # "ok" | "invalid-input" | "numerical-failure"
    message: str
    def to_dict(self) -> Dict[str, Any]: ...

def batch_row(record: LiftRecord, *, time_domain: bool = ..., model: Model = ...) -> BatchRow: ...

class BatchTable:
    """liftdyn batch: the program's columns (table) and the BatchRow of every lift (rows)."""
    lifts_file: str
    lifts: int
    time_domain: bool
    table: Dict[str, Any]
    rows: List[BatchRow]
    def to_dict(self) -> Dict[str, Any]: ...
    def to_pandas(self) -> Any: ...

def batch(lifts: Union[None, str, os.PathLike[str], Lifts] = ..., *, time_domain: bool = ..., model: Model = ..., integrator: Integrator = ..., damping_ratio: Optional[float] = ...) -> BatchTable:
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
    def to_dict(self) -> Dict[str, Any]: ...
    def to_pandas(self) -> Any: ...

def sensitivity(p: LiftParameters, a: Optional[float] = ..., *, model: Model = ...) -> Sensitivity:
    """Exact local sensitivities of a_cr [m] to every parameter (forward AD), as liftdyn sensitivity."""
def coeff_curve(p: LiftParameters, *, a_min: float = ..., a_max: float = ..., steps: int = ..., model: Model = ..., threads: int = ...) -> Dict[str, FloatArray]:
    """b10..b14 [1/s^i] against a [m] (paper 1, Fig. 3), as liftdyn coeff-curve."""
def report() -> str:
    """docs/reproduction.md, as liftdyn report."""
def damp(p: LiftParameters, a: float, *, model: Model = ..., undamped: bool = ...) -> Tuple[FloatArray, FloatArray, ComplexArray]:
    """(wn [rad/s], zeta [-], poles [1/s]) of A(a), like python-control's damp."""
