# Type stub of the fcregions package (the C++ classes Problem, Result and
# InputError come from its _core extension). Documentation: the docstrings
# (help(fcregions)) and docs/python.md.

import enum
import os
from typing import Any, Dict, List, Literal, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str
METHODS: Tuple[str, ...]

PathLike = Union[str, os.PathLike[str]]
Json = Dict[str, Any]

class InputError(ValueError):
    field: str

class ClosedRingWarning(UserWarning): ...
class FileNotFoundInputError(InputError, FileNotFoundError): ...
class PartialLibraryWarning(UserWarning): ...

class Closure(enum.IntEnum):
    NOT_FC = 0
    CRITICAL = 1
    FC = 2

class Problem:
    def __init__(
        self,
        vertices: npt.ArrayLike,
        *,
        fingers: Optional[Sequence[Union[int, Json]]] = ...,
        friction: float = ...,
        min_gap: float = ...,
        center_of_mass: Optional[npt.ArrayLike] = ...,
        name: str = ...,
        distances: Optional[Sequence[Json]] = ...,
        hand: Optional[Json] = ...,
        min_quality: Optional[float] = ...,
        torque_scale: Optional[float] = ...,
        meta: Any = ...,
    ) -> None: ...
    @staticmethod
    def load(path: PathLike) -> Problem: ...
    @staticmethod
    def from_json(text: str, name: str = ...) -> Problem: ...
    @staticmethod
    def from_dict(d: Json, name: str = ...) -> Problem: ...
    @staticmethod
    def from_contour(
        points: npt.ArrayLike,
        *,
        tolerance: Optional[float] = ...,
        fingers: Optional[Sequence[Union[int, Json]]] = ...,
        friction: float = ...,
        center_of_mass: Optional[npt.ArrayLike] = ...,
        name: str = ...,
        scale: float = ...,
        flip_y: bool = ...,
        meta: Any = ...,
        min_gap: float = ...,
        distances: Optional[Sequence[Json]] = ...,
        hand: Optional[Json] = ...,
        min_quality: Optional[float] = ...,
        torque_scale: Optional[float] = ...,
    ) -> Problem: ...
    @staticmethod
    def from_shapely(
        polygon: Any,
        *,
        tolerance: Optional[float] = ...,
        fingers: Optional[Sequence[Union[int, Json]]] = ...,
        friction: float = ...,
        center_of_mass: Optional[npt.ArrayLike] = ...,
        name: str = ...,
        scale: float = ...,
        flip_y: bool = ...,
        meta: Any = ...,
        min_gap: float = ...,
        distances: Optional[Sequence[Json]] = ...,
        hand: Optional[Json] = ...,
        min_quality: Optional[float] = ...,
        torque_scale: Optional[float] = ...,
    ) -> Problem: ...
    def to_json(self, indent: Optional[int] = ...) -> str: ...
    def to_dict(self) -> Json: ...
    @property
    def name(self) -> str: ...
    @property
    def vertices(self) -> npt.NDArray[np.float64]: ...
    @property
    def edge_lengths(self) -> npt.NDArray[np.float64]: ...
    @property
    def center_of_mass(self) -> npt.NDArray[np.float64]: ...
    @property
    def friction(self) -> float: ...
    @property
    def min_gap(self) -> float: ...
    @property
    def min_quality(self) -> Optional[float]: ...
    @property
    def torque_scale(self) -> Optional[float]: ...
    @property
    def meta(self) -> Any: ...
    @property
    def distances(self) -> List[Json]: ...
    @property
    def finger_edges(self) -> npt.NDArray[np.int64]: ...
    @property
    def length_scale(self) -> float: ...
    def __len__(self) -> int: ...
    def __hash__(self) -> int: ...

class Result:
    @staticmethod
    def from_dict(d: Json, problem: Problem) -> Result: ...
    @property
    def success(self) -> bool: ...
    def __bool__(self) -> bool: ...
    def __hash__(self) -> int: ...
    @property
    def problem(self) -> str: ...
    @property
    def solved(self) -> Problem: ...
    @property
    def method(self) -> str: ...
    @property
    def status(self) -> str: ...
    @property
    def reason(self) -> str: ...
    @property
    def refusal(self) -> Optional[Json]: ...
    @property
    def quality(self) -> Optional[Json]: ...
    @property
    def bounds(self) -> Optional[Json]: ...
    @property
    def threshold(self) -> Optional[Json]: ...
    @property
    def min_length(self) -> float: ...
    @property
    def regions(self) -> npt.NDArray[np.float64]: ...
    @property
    def edges(self) -> npt.NDArray[np.int64]: ...
    @property
    def endpoints(self) -> npt.NDArray[np.float64]: ...
    @property
    def certified(self) -> bool: ...
    @property
    def seconds(self) -> float: ...
    @property
    def details(self) -> Json: ...
    def to_dict(self) -> Json: ...
    def to_json(self, indent: Optional[int] = ...) -> str: ...

@overload
def solve(
    problem: Union[Problem, PathLike],
    method: Literal["all"],
    *,
    out: Optional[PathLike] = ...,
    min_quality: Optional[float] = ...,
) -> List[Result]: ...
@overload
def solve(
    problem: Union[Problem, PathLike],
    method: str = ...,
    *,
    out: Optional[PathLike] = ...,
    min_quality: Optional[float] = ...,
) -> Result: ...
def fc(problem: Union[Problem, PathLike], s: npt.ArrayLike) -> Tuple[Closure, Optional[float]]: ...
def fc_many(
    problem: Union[Problem, PathLike], S: npt.ArrayLike
) -> Tuple[npt.NDArray[np.int8], npt.NDArray[np.float64]]: ...
def tradeoff(problem: Union[Problem, PathLike], points: int = ..., method: str = ...) -> Json: ...
def compare(problems: Sequence[Union[Problem, PathLike]], *, html: Optional[PathLike] = ...) -> Json: ...
def library(
    problem: Union[Problem, PathLike, Json],
    fingers: int,
    friction: Optional[float] = ...,
    method: str = ...,
    jobs: int = ...,
    *,
    shard: str = ...,
    top: int = ...,
    details: str = ...,
    min_quality: Optional[float] = ...,
    faces: Optional[float] = ...,
) -> List[Json]: ...
def query(
    library_path: PathLike,
    edges: Sequence[int] = ...,
    min_length: Optional[float] = ...,
    top: int = ...,
    min_quality: Optional[float] = ...,
    object: Union[Problem, PathLike, Json, None] = ...,
) -> Union[List[Json], List[Result]]: ...
def line_result(line: Json, object: Union[Problem, PathLike, Json]) -> Result: ...
def plot(result: Union[Result, Json], problem: Optional[Problem] = ..., ax: Any = ..., *, cones: bool = ...) -> Any: ...
def draw(
    lines: Sequence[Union[Json, Result]], object: Optional[Problem] = ..., top: int = ..., *, columns: int = ...,
    cones: bool = ...
) -> Any: ...
