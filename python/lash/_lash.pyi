# Type stubs of the extension module lash._lash (bindings/python/*.cpp). Reference: docs/python.md.
# tests/python/test_package.py checks that every public name of the module and every attribute of its
# classes is declared here, and nothing else.
import os
from typing import Any, Callable, ClassVar, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

_Path = Union[str, "os.PathLike[str]"]
_Array = npt.NDArray[np.float64]
_ArrayLike = Union[npt.ArrayLike, float]
_ScenarioLike = Union["Scenario", _Path]
_LogLike = Union["Log", _Path]
_Axis = Union[Tuple[str, float, float, int], Tuple[str, float, float, int, str]]

__version__: str
version_info: Tuple[int, int, int]
PRESETS: Tuple[str, ...]
DEFAULT_PRESET: str
COLUMNS: Tuple[str, ...]
COLUMN_UNITS: Dict[str, str]
FAULTS: Dict[str, int]

# ------------------------------------------------------------------ errors
class Error(Exception):
    """Base of lash's exceptions: key (the key path or argument), exit_status (the CLI's: 2 bad input, 3 output)."""
    key: str
    exit_status: int

class ConfigError(Error, ValueError):
    """Bad input; the message names the key and the value, as the CLI's."""

class OutputError(Error, OSError):
    """An output that cannot be written; nothing is left half-written."""

# ------------------------------------------------------------------ scenarios
class Scenario:
    """A simulation scenario (docs/scenarios.md): defaults -> preset -> document -> changes."""
    def __init__(self, preset: Optional[str] = None) -> None: ...
    @staticmethod
    def from_toml(path: _Path, preset: Optional[str] = None, overrides: Optional[Mapping[str, Any]] = None) -> Scenario: ...
    @staticmethod
    def from_string(text: str, preset: Optional[str] = None, source: str = "<string>") -> Scenario: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any], preset: Optional[str] = None) -> Scenario: ...
    @staticmethod
    def shipped(name: str, preset: Optional[str] = None) -> Scenario: ...
    def set(self, key: str, value: Any) -> Scenario: ...
    def update(self, changes: Mapping[str, Any]) -> Scenario: ...
    def get(self, key: str) -> Any: ...
    def to_dict(self) -> Dict[str, Any]: ...
    def to_toml(self) -> str: ...
    def copy(self) -> Scenario: ...
    @property
    def name(self) -> str: ...
    @property
    def description(self) -> str: ...
    @property
    def preset(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def runs(self) -> Dict[str, Any]: ...
    @property
    def sample_period(self) -> Optional[float]:
        """Controller sample period Ts [s] of a sampled scenario, else None."""
    @staticmethod
    def keys() -> List[str]: ...
    @staticmethod
    def key_table() -> List[Dict[str, str]]: ...

def shipped_scenarios() -> Dict[str, "os.PathLike[str]"]: ...

# ------------------------------------------------------------------ simulation
class SimulationResult:
    """One simulated run; every CSV column is a read-only float64 array (units: COLUMN_UNITS)."""
    columns: ClassVar[List[str]]
    @property
    def status(self) -> str:
        """"completed" or "diverged"."""
    @property
    def ok(self) -> bool: ...
    @property
    def t_end(self) -> float:
        """Time reached [s]."""
    @property
    def diverged_state(self) -> Optional[str]: ...
    @property
    def diverged_value(self) -> Optional[float]: ...
    @property
    def steps(self) -> int: ...
    @property
    def rhs_evaluations(self) -> int: ...
    @property
    def run(self) -> str: ...
    @property
    def controller_mode(self) -> str: ...
    @property
    def scenario(self) -> Scenario: ...
    @property
    def metrics(self) -> Dict[str, Any]:
        """The run's entry of `lash simulate`'s metrics.json."""
    @property
    def info(self) -> Dict[str, Any]:
        """run.json of this run."""
    @property
    def rows(self) -> int: ...
    @property
    def data(self) -> _Array:
        """(rows, len(COLUMNS)), read-only."""
    def __len__(self) -> int: ...
    def __getitem__(self, column: str) -> _Array: ...
    def to_pandas(self) -> Any: ...
    def to_csv(self, path: _Path, significant_digits: int = 10) -> None: ...
    # The columns (docs/signals.md): [unit]
    @property
    def t(self) -> _Array:
        """[s]"""
    @property
    def theta_sd(self) -> _Array:
        """[rad]"""
    @property
    def dtheta_sd(self) -> _Array:
        """[rad/s]"""
    @property
    def ddtheta_sd(self) -> _Array:
        """[rad/s^2]"""
    @property
    def theta_s(self) -> _Array:
        """[rad]"""
    @property
    def dtheta_s(self) -> _Array:
        """[rad/s]"""
    @property
    def ddtheta_s(self) -> _Array:
        """[rad/s^2]"""
    @property
    def theta_e(self) -> _Array:
        """[rad]"""
    @property
    def dtheta_e(self) -> _Array:
        """[rad/s]"""
    @property
    def dtheta(self) -> _Array:
        """[rad]"""
    @property
    def e_s(self) -> _Array:
        """[rad]"""
    @property
    def de_s(self) -> _Array:
        """[rad/s]"""
    @property
    def theta_ed(self) -> _Array:
        """[rad]"""
    @property
    def theta_eref(self) -> _Array:
        """[rad]"""
    @property
    def dtheta_eref(self) -> _Array:
        """[rad/s]"""
    @property
    def e_e_ref(self) -> _Array:
        """[rad]"""
    @property
    def U(self) -> _Array:
        """[N m]"""
    @property
    def C(self) -> _Array:
        """[N m]"""
    @property
    def w(self) -> _Array:
        """[N m]"""
    @property
    def F(self) -> _Array:
        """[N m]"""
    @property
    def F_hat(self) -> _Array:
        """[N m]"""
    @property
    def w_hat(self) -> _Array:
        """[N m]"""
    @property
    def F_tilde(self) -> _Array:
        """[N m]"""
    @property
    def w_tilde(self) -> _Array:
        """[N m]"""
    @property
    def mu_hat(self) -> _Array:
        """[-]"""
    @property
    def j0_hat(self) -> _Array:
        """[rad]"""
    @property
    def c_hat(self) -> _Array:
        """[1/rad]"""
    @property
    def z(self) -> _Array:
        """[N m]"""
    @property
    def z_d(self) -> _Array:
        """[N m]"""
    @property
    def z_f(self) -> _Array:
        """[N m]"""
    @property
    def e_z(self) -> _Array:
        """[N m]"""
    @property
    def mu(self) -> _Array:
        """[-]"""
    @property
    def theta_e_meas(self) -> _Array:
        """[rad]"""
    @property
    def theta_s_meas(self) -> _Array:
        """[rad]"""

def simulate(scenario: _ScenarioLike, mode: str = "compensated") -> SimulationResult: ...

# ------------------------------------------------------------------ stability
class RouthResult:
    @property
    def coefficients(self) -> _Array: ...
    @property
    def degree(self) -> int: ...
    @property
    def verdict(self) -> str: ...
    @property
    def stable(self) -> bool: ...
    @property
    def rhp(self) -> int: ...
    @property
    def imag(self) -> int: ...
    @property
    def lhp(self) -> int: ...
    @property
    def zero_roots(self) -> int: ...
    @property
    def analysed_coefficients(self) -> _Array: ...
    @property
    def shifts(self) -> _Array: ...
    @property
    def rows(self) -> List[Dict[str, Any]]: ...
    @property
    def array(self) -> _Array: ...
    @property
    def events(self) -> List[Dict[str, Any]]: ...
    @property
    def auxiliary_polynomials(self) -> List[_Array]: ...
    @property
    def sign_changes(self) -> int: ...
    @property
    def repeated_imaginary(self) -> bool: ...
    @property
    def imaginary_roots(self) -> npt.NDArray[np.complex128]: ...
    @property
    def roots(self) -> npt.NDArray[np.complex128]: ...
    @property
    def eigen_counts(self) -> Dict[str, int]: ...
    @property
    def max_real_part(self) -> Optional[float]: ...

def routh(coefficients: npt.ArrayLike) -> RouthResult: ...

class StabilityResult:
    states: ClassVar[List[str]]
    @property
    def verdict(self) -> str: ...
    @property
    def stable(self) -> bool: ...
    @property
    def max_real_part(self) -> Optional[float]:
        """[1/s]"""
    @property
    def roots(self) -> npt.NDArray[np.complex128]: ...
    @property
    def polynomial(self) -> RouthResult: ...
    @property
    def det_coefficients(self) -> _Array: ...
    @property
    def det_max_relative_difference(self) -> float: ...
    @property
    def base_loop(self) -> RouthResult: ...
    @property
    def paper_printed(self) -> RouthResult: ...
    @property
    def paper_printed_max_relative_difference(self) -> float: ...
    @property
    def state_matrix(self) -> _Array: ...
    @property
    def parameters(self) -> Dict[str, Any]: ...
    @property
    def limits(self) -> Optional[Dict[str, Dict[str, Any]]]: ...

def stability(
    scenario: Optional[_ScenarioLike] = None,
    *,
    preset: Optional[str] = None,
    gains: Optional[str] = None,
    side: str = "pos",
    variant: Optional[str] = None,
    params: Optional[Mapping[str, float]] = None,
    limits: Union[None, bool, str, Sequence[str]] = None,
) -> StabilityResult: ...
def stability_map(
    x: _Axis,
    y: _Axis,
    scenario: Optional[_ScenarioLike] = None,
    *,
    preset: Optional[str] = None,
    gains: Optional[str] = None,
    side: str = "pos",
    variant: Optional[str] = None,
    params: Optional[Mapping[str, float]] = None,
) -> Dict[str, Any]: ...

def tune(
    scenario: _ScenarioLike,
    *,
    seed: int = 1,
    samples: int = 16,
    evaluations: int = 200,
    threads: int = 0,
    uncertainty: float = 0.2,
    rate: float = 1000.0,
    delay: int = 1,
    min_margin: float = 0.3,
    torque_weight: float = 0.1,
    static_ratio: float = 0.05,
    max_overshoot: float = ...,
    max_ripple: float = ...,
    from_scenario: bool = False,
) -> Dict[str, Any]:
    """The report of ``lash tune`` (tune.json, schema lash.tune/1) plus 'tuned_scenario': a Scenario."""

# ------------------------------------------------------------------ real-time compensator
class CompensatorStatus:
    ok: ClassVar[CompensatorStatus]
    saturated: ClassVar[CompensatorStatus]
    load_encoder_lost: ClassVar[CompensatorStatus]
    invalid_measurement: ClassVar[CompensatorStatus]
    invalid_reference: ClassVar[CompensatorStatus]
    numerical_fault: ClassVar[CompensatorStatus]
    not_configured: ClassVar[CompensatorStatus]
    def __init__(self, value: int) -> None: ...
    def __int__(self) -> int: ...
    def __index__(self) -> int: ...
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

class Measurement:
    theta_e: float
    theta_s: float
    theta_e_valid: bool
    theta_s_valid: bool
    dtheta_e: Optional[float]
    dtheta_s: Optional[float]
    ddtheta_s: Optional[float]
    def __init__(
        self,
        theta_e: float = 0.0,
        theta_s: float = 0.0,
        theta_e_valid: bool = True,
        theta_s_valid: bool = True,
        dtheta_e: Optional[float] = None,
        dtheta_s: Optional[float] = None,
        ddtheta_s: Optional[float] = None,
    ) -> None: ...

class ReferenceSample:
    theta_sd: float
    dtheta_sd: float
    ddtheta_sd: float
    def __init__(self, theta_sd: float = 0.0, dtheta_sd: float = 0.0, ddtheta_sd: float = 0.0) -> None: ...

class LawSignals:
    @property
    def U(self) -> float: ...
    @property
    def F_hat(self) -> float: ...
    @property
    def w_hat(self) -> float: ...
    @property
    def mu_hat(self) -> float: ...
    @property
    def j0_hat(self) -> float: ...
    @property
    def c_hat(self) -> float: ...
    @property
    def z(self) -> float: ...
    @property
    def z_d(self) -> float: ...
    @property
    def z_f(self) -> float: ...
    @property
    def dz_f(self) -> float: ...
    @property
    def ddz_f(self) -> float: ...
    @property
    def e_z(self) -> float: ...
    @property
    def e_s(self) -> float: ...
    @property
    def de_s(self) -> float: ...
    @property
    def dde_s(self) -> float: ...
    @property
    def ddtheta_s(self) -> float: ...
    @property
    def theta_ed(self) -> float: ...
    @property
    def dtheta_ed(self) -> float: ...
    @property
    def theta_eref(self) -> float: ...
    @property
    def dtheta_eref(self) -> float: ...

class Diagnostics:
    @property
    def law(self) -> LawSignals: ...
    @property
    def theta_s(self) -> float: ...
    @property
    def dtheta_e(self) -> float: ...
    @property
    def dtheta_s(self) -> float: ...
    @property
    def ddtheta_s(self) -> float: ...
    @property
    def dtheta_e_est(self) -> float: ...
    @property
    def dtheta_s_est(self) -> float: ...
    @property
    def v_f(self) -> float: ...
    @property
    def friction_sign(self) -> float: ...
    @property
    def faults(self) -> int: ...
    @property
    def mu_frozen(self) -> bool: ...
    @property
    def j0_frozen(self) -> bool: ...
    @property
    def sample(self) -> int: ...

class Command:
    @property
    def U(self) -> float:
        """[N m]"""
    @property
    def status(self) -> CompensatorStatus: ...
    @property
    def saturated(self) -> bool: ...
    @property
    def diag(self) -> Diagnostics: ...
    @property
    def ok(self) -> bool: ...

class CompensatorRun:
    @property
    def U(self) -> _Array:
        """[N m]"""
    @property
    def status(self) -> npt.NDArray[np.uint8]: ...
    @property
    def saturated(self) -> npt.NDArray[np.bool_]: ...
    @property
    def faults(self) -> npt.NDArray[np.uint16]: ...
    @property
    def law(self) -> Optional[Dict[str, _Array]]: ...
    @property
    def diag(self) -> Optional[Dict[str, npt.NDArray[Any]]]: ...
    def __len__(self) -> int: ...
    def status_counts(self) -> Dict[str, int]: ...

_MeasurementLike = Union[Measurement, Tuple[float, float], Sequence[float]]
_ReferenceLike = Union[ReferenceSample, float, Tuple[float, ...], Sequence[float]]

class RealtimeCompensator:
    def __init__(self, params: Optional[Mapping[str, Any]] = None) -> None: ...
    @staticmethod
    def from_scenario(scenario: _ScenarioLike, mode: str = "compensated", sample_period: Optional[float] = None) -> RealtimeCompensator: ...
    def configure(self, params: Optional[Mapping[str, Any]] = None) -> None: ...
    def reset(self, measurement: _MeasurementLike, reference: _ReferenceLike = 0.0, U: Optional[float] = None) -> CompensatorStatus: ...
    def step(self, measurement: _MeasurementLike, reference: _ReferenceLike = 0.0) -> Command: ...
    def run(
        self,
        theta_e: npt.ArrayLike,
        theta_s: npt.ArrayLike,
        ref: _ArrayLike = 0.0,
        dref: Optional[_ArrayLike] = None,
        ddref: Optional[_ArrayLike] = None,
        *,
        dtheta_e: Optional[npt.ArrayLike] = None,
        dtheta_s: Optional[npt.ArrayLike] = None,
        ddtheta_s: Optional[npt.ArrayLike] = None,
        diagnostics: bool = False,
    ) -> CompensatorRun: ...
    @property
    def params(self) -> Dict[str, Any]: ...
    @property
    def sample_period(self) -> float:
        """Ts [s]"""
    @property
    def configured(self) -> bool: ...
    @property
    def initialised(self) -> bool: ...
    @property
    def default_profile(self) -> bool: ...
    @property
    def state(self) -> _Array: ...
    @property
    def last_command(self) -> float:
        """[N m]"""
    def copy(self) -> RealtimeCompensator: ...

# ------------------------------------------------------------------ identification
class Log:
    def __init__(
        self,
        t: npt.ArrayLike,
        motor_position: npt.ArrayLike,
        torque: npt.ArrayLike,
        load_position: Optional[npt.ArrayLike] = None,
        motor_velocity: Optional[npt.ArrayLike] = None,
        load_velocity: Optional[npt.ArrayLike] = None,
        reference: Optional[npt.ArrayLike] = None,
        source: str = "",
    ) -> None: ...
    @staticmethod
    def from_result(result: SimulationResult) -> Log: ...
    @property
    def t(self) -> Optional[_Array]:
        """[s]"""
    @property
    def motor_position(self) -> Optional[_Array]:
        """[rad]"""
    @property
    def load_position(self) -> Optional[_Array]:
        """[rad]"""
    @property
    def torque(self) -> Optional[_Array]:
        """[N m]"""
    @property
    def motor_velocity(self) -> Optional[_Array]:
        """[rad/s]"""
    @property
    def load_velocity(self) -> Optional[_Array]:
        """[rad/s]"""
    @property
    def reference(self) -> Optional[_Array]:
        """[rad]"""
    @property
    def source(self) -> str: ...
    @property
    def sample_period(self) -> float:
        """[s]"""
    @property
    def has_load(self) -> bool: ...
    @property
    def layout(self) -> str: ...
    @property
    def columns(self) -> List[Dict[str, Any]]: ...
    @property
    def median_period(self) -> float: ...
    @property
    def max_period_deviation(self) -> float: ...
    @property
    def dropped_rows(self) -> int: ...
    def __len__(self) -> int: ...

_Columns = Union[None, str, Mapping[str, Union[str, int]]]

def read_log(
    path: _Path,
    columns: _Columns = None,
    scales: Optional[Mapping[str, float]] = None,
    *,
    sampling_tolerance: float = 0.01,
    min_samples: int = 100,
    min_motion: float = 1e-3,
    require_load_position: bool = False,
) -> Log: ...
def parse_log(
    text: str,
    source: str = "<string>",
    columns: _Columns = None,
    scales: Optional[Mapping[str, float]] = None,
    *,
    sampling_tolerance: float = 0.01,
    min_samples: int = 100,
    min_motion: float = 1e-3,
    require_load_position: bool = False,
) -> Log: ...

class Estimate:
    @property
    def name(self) -> str: ...
    @property
    def unit(self) -> str: ...
    @property
    def value(self) -> float: ...
    @property
    def std(self) -> float: ...
    @property
    def rel_std_percent(self) -> float: ...
    @property
    def identifiable(self) -> bool: ...
    @property
    def note(self) -> str: ...

_IdentificationLike = Union["Identification", Mapping[str, Any]]

class Identification:
    def __init__(self, d: Mapping[str, Any]) -> None: ...
    @staticmethod
    def from_dict(d: Mapping[str, Any]) -> Identification: ...
    @property
    def model(self) -> str: ...
    @property
    def units(self) -> str: ...
    @property
    def gear_ratio(self) -> float: ...
    @property
    def parameters(self) -> Dict[str, Estimate]: ...
    def values(self) -> Dict[str, float]: ...
    def __getitem__(self, name: str) -> Estimate: ...
    def __contains__(self, name: str) -> bool: ...
    @property
    def fit(self) -> Dict[str, Any]: ...
    @property
    def validation(self) -> Optional[Dict[str, Any]]: ...
    @property
    def preprocessing(self) -> Dict[str, Any]: ...
    @property
    def diagnostics(self) -> Dict[str, _Array]: ...
    def to_dict(self, source: str = "") -> Dict[str, Any]: ...
    def scenario(self, base: Optional[_ScenarioLike] = None, source: str = "") -> Scenario: ...
    def plant(self) -> Dict[str, Any]: ...
    def modelica(self) -> str: ...
    def mujoco(self) -> str: ...
    def friction_curve(self, velocity: npt.ArrayLike) -> _Array: ...
    def transmission_curve(self, deflection: npt.ArrayLike) -> _Array: ...
    def write(self, dir: _Path, source: str = "", base: Optional[_ScenarioLike] = None) -> List["os.PathLike[str]"]: ...

def identify(
    log: _LogLike,
    model: str,
    *,
    gear_ratio: Optional[float] = None,
    units: str = "rotary",
    asymmetric: bool = False,
    stribeck: Optional[bool] = None,
    cutoff_hz: float = 0.0,
    filter_order: int = 4,
    decimation: int = 0,
    velocity_threshold: float = 0.0,
    torque_sampling: str = "hold",
    refine: Optional[str] = None,
    loop: Optional[_ScenarioLike] = None,
    loop_run: Optional[str] = None,
    validate: Optional[_LogLike] = None,
    validate_loop: Optional[_ScenarioLike] = None,
) -> Identification: ...
def validate(
    identification: _IdentificationLike, log: _LogLike, loop: Optional[_ScenarioLike] = None, loop_run: Optional[str] = None
) -> Dict[str, Any]: ...
def refine_output_error(
    log: _LogLike,
    loop: _ScenarioLike,
    start: _IdentificationLike,
    *,
    loop_run: Optional[str] = None,
    max_iterations: int = 20,
    tolerance: float = 1e-4,
    horizons: Sequence[float] = (0.1, 0.3, 1.0),
    torque_weight: float = 1.0,
    position_weight: float = 1.0,
    filter_cutoff_hz: float = 0.0,
    relative_step: float = 1e-3,
    central_differences: bool = False,
    ideal_encoders: bool = True,
    threads: int = 0,
    on_iteration: Optional[Callable[[Dict[str, Any]], None]] = None,
) -> Identification: ...
