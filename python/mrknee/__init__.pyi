import os
from typing import Any, Callable, Dict, Iterator, List, Mapping, Optional, Sequence, Tuple, Union

import numpy

ArrayLike = Union[float, Sequence[float], numpy.ndarray]
# A pandas DataFrame when pandas is installed (table="auto" or "pandas"), else a dict of numpy arrays.
Table = Union[Any, Dict[str, numpy.ndarray]]

class InputError(ValueError):
    """Bad input: the message names the key (and for a file its path and line)."""

Value = Union[float, int, bool, str, List[float]]

class Scenario:
    """A mapping of every scenario key to its value (in the key's unit)."""
    def __init__(self, values: Optional[Mapping[str, Any]] = ...) -> None: ...
    @staticmethod
    def load(path: Union[str, os.PathLike]) -> Scenario: ...
    def __setitem__(self, key: str, value: Any) -> None: ...
    def __getitem__(self, key: str) -> Value: ...
    def get(self, key: str, default: Any = ...) -> Any: ...
    def __contains__(self, key: object) -> bool: ...
    def __len__(self) -> int: ...
    def __iter__(self) -> Iterator[str]: ...
    def items(self) -> List[Tuple[str, Value]]: ...
    def values(self) -> List[Value]: ...
    def __eq__(self, other: object) -> bool: ...
    def __copy__(self) -> Scenario: ...
    def __deepcopy__(self, memo: Any) -> Scenario: ...
    def to_yaml(self) -> str: ...
    @staticmethod
    def keys() -> List[str]: ...
    @staticmethod
    def key_info() -> List[Dict[str, Any]]: ...

class Result:
    timeseries: Dict[str, Union[numpy.ndarray, List[str]]]
    metrics: Dict[str, Any]
    run: Dict[str, Any]
    scenario: Scenario
    complete: bool
    failure: str
    def to_pandas(self) -> Any: ...
    def save(self, dir: Union[str, os.PathLike], overwrite: bool = ..., plots: bool = ...) -> None: ...

class SimulationError(RuntimeError):
    result: Result

class DamperState:
    """The Bouc-Wen damper's internal states (mm); zero for the other damper laws."""
    y_mm: float
    z_mm: float

class Measurement:
    """What a controller knows at one sample (controllers::Measurement): SI units, angles in rad."""
    t_s: float
    dt_s: float
    gait_percent: float
    thigh_rad: float
    thigh_d: float
    thigh_dd: float
    knee_rad: float
    knee_d: float
    shank_ref_rad: float
    shank_ref_d: float
    shank_ref_dd: float
    hip_ax: float
    hip_ay: float
    has_load: bool
    pylon_axial_n: float
    pylon_moment_nm: float
    body_weight_n: float
    gait_event: int
    damper_state: DamperState
    shank_rad: float
    shank_d: float

# A float: the coil current (A); {"torque_nm": x}: a wanted torque on the shank (N m, + extending).
Command = Union[float, Dict[str, float]]

def simulate(scenario: Scenario, controller: Optional[Callable[[Measurement], Command]] = ...) -> Result: ...

def sweep(spec: Union[str, os.PathLike, Dict[str, Any]], jobs: Optional[int] = ..., out: Optional[Union[str, os.PathLike]] = ...,
          shard: Optional[Union[str, Tuple[int, int]]] = ..., resume: bool = ..., force: bool = ..., keep_runs: bool = ...,
          plots: bool = ..., progress: Optional[Callable[[int, int, bool], None]] = ..., table: str = ...,
          allow_large: bool = ..., controller: Optional[Callable[[Measurement], Command]] = ...) -> Table: ...
def merge(dirs: Union[str, os.PathLike, Sequence[Union[str, os.PathLike]]], out: Optional[Union[str, os.PathLike]] = ...,
          table: str = ...) -> Table: ...

class Gait:
    name: str
    stride_s: float
    speed_mps: float
    incline_deg: float
    gait_percent: numpy.ndarray
    thigh_sagittal_deg: numpy.ndarray
    knee_flexion_deg: numpy.ndarray
    shank_deg: numpy.ndarray
    def columns(self) -> Dict[str, numpy.ndarray]: ...
    def to_pandas(self) -> Any: ...

def gait(name: Union[str, os.PathLike], speed: float = ..., incline: float = ..., extrapolate: bool = ..., cycle: float = ...,
         percent: Optional[ArrayLike] = ...) -> Gait: ...
def damper_force(current_a: ArrayLike, x_mm: ArrayLike, v_mm_s: ArrayLike, scenario: Optional[Scenario] = ...) -> numpy.ndarray: ...
def damper_current(force_n: ArrayLike, x_mm: ArrayLike, v_mm_s: ArrayLike,
                   scenario: Optional[Scenario] = ...) -> Tuple[numpy.ndarray, numpy.ndarray]: ...
def geometry(scenario: Optional[Scenario] = ..., knee_deg: Optional[ArrayLike] = ...) -> Dict[str, numpy.ndarray]: ...
def geometry_variants(variants: Optional[Union[str, os.PathLike, Scenario]] = ..., table: str = ...) -> Tuple[Table, Table]: ...
def render(result: Result, at_percent: Optional[float] = ..., strobe: int = ..., from_percent: Optional[float] = ...,
           to_percent: Optional[float] = ..., cycle: int = ..., width: int = ..., height: int = ..., samples: int = ...,
           view: str = ..., background: str = ..., overlay: bool = ..., ghost: bool = ..., markers: bool = ...) -> numpy.ndarray: ...
