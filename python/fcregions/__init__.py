"""Force-closure independent regions on planar polygons.

The C++ library fcregions, from Python: numpy arrays in and out, results
equal to the command line's files, solves that release the GIL. See
docs/python.md.

>>> import fcregions
>>> result = fcregions.solve("problems/square-friction-mu0.5.json")
>>> result.status, round(result.min_length, 12), result.regions.shape
('found', 1.5, (2, 2))
"""

from __future__ import annotations

import enum
import functools
import inspect
import json
import operator
import os
import random
import stat
import string
import warnings
from typing import Any, Callable, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core
from ._core import ClosedRingWarning, FileNotFoundInputError, InputError, Problem, Result

__version__: str = _core.__version__

for _public in (InputError, Problem, Result):
    _public.__module__ = __name__  # fcregions.Problem, not fcregions._core.Problem

__all__ = [
    "METHODS",
    "ClosedRingWarning",
    "Closure",
    "FileNotFoundInputError",
    "InputError",
    "PartialLibraryWarning",
    "Problem",
    "Result",
    "compare",
    "fc",
    "fc_many",
    "draw",
    "library",
    "line_result",
    "plot",
    "query",
    "solve",
    "tradeoff",
]

class PartialLibraryWarning(UserWarning):
    """query() of a partial library: shards missing, or lines (an
    interrupted run, a shard, library --top), or a torn last line. The
    message is the CLI's warning line without its "warning: " ("LIB: holds
    shards [1] of 2: a partial library (library-merge joins the shards of a
    run)"); the lines returned are those the library has."""


#: The methods of solve(), as the CLI names them; "all" runs each in this order.
METHODS: Tuple[str, ...] = tuple(_core.METHODS)

PathLike = Union[str, "os.PathLike[str]"]


def _refuse_unknown_keywords(where: str, kwargs: dict, names: Sequence[str]) -> None:
    """An unknown keyword argument is refused as a file's unknown field is, in
    the library's words: TypeError naming it, the nearest name suggested."""
    for key in kwargs:
        if key not in names:
            raise TypeError(f"{where}(): {key}: {_core.unknown_name_message(key, list(names), 'keyword argument')}")


def _strict(function: Callable, names: Optional[Sequence[str]] = None, where: Optional[str] = None) -> Callable:
    """`function`, refusing unknown keyword arguments; `names` are its
    parameters' (by default read from its signature)."""
    if names is None:
        kinds = (inspect.Parameter.POSITIONAL_OR_KEYWORD, inspect.Parameter.KEYWORD_ONLY)
        names = [n for n, p in inspect.signature(function).parameters.items() if p.kind in kinds]
    where = where or function.__name__

    @functools.wraps(function)
    def checked(*args: Any, **kwargs: Any) -> Any:
        _refuse_unknown_keywords(where, kwargs, names)
        return function(*args, **kwargs)

    return checked


# The keyword arguments of the C++ classes' methods, as python/bind_*.cpp
# names them (the stub declares them too; tests/test_field_typos.py checks
# that every one is accepted and every misspelling refused).
_CORE_KEYWORDS = {
    (Problem, "__init__"): ("vertices", "fingers", "friction", "min_gap", "center_of_mass", "name", "distances",
                            "hand", "min_quality", "torque_scale", "meta"),
    (Problem, "load"): ("path",),
    (Problem, "from_json"): ("text", "name"),
    (Problem, "from_dict"): ("d", "name"),
    (Problem, "to_json"): ("indent",),
    (Result, "from_dict"): ("d", "problem"),
    (Result, "to_json"): ("indent",),
}
for (_class, _name), _names in _CORE_KEYWORDS.items():
    _where = _class.__name__ if _name == "__init__" else f"{_class.__name__}.{_name}"
    _method = _strict(getattr(_class, _name), _names, _where)
    setattr(_class, _name, staticmethod(_method) if isinstance(_class.__dict__[_name], staticmethod) else _method)


class Closure(enum.IntEnum):
    """The exact verdict on one grasp.

    CRITICAL grasps lie on the boundary of the FC-space (some lines of action
    are concurrent within tolerance): not FC, but allowed at region ends.
    """

    NOT_FC = 0
    CRITICAL = 1
    FC = 2


def _problem(problem: Union[Problem, PathLike]) -> Problem:
    if isinstance(problem, Problem):
        return problem
    if isinstance(problem, (str, os.PathLike)):
        return Problem.load(problem)
    raise TypeError(f"expected a fcregions.Problem or a path, got {type(problem).__name__}")


def _object(problem: Union[Problem, PathLike, dict]) -> Problem:
    if isinstance(problem, Problem):
        return problem
    if isinstance(problem, (str, os.PathLike)):
        return _core.load_object(problem)
    if isinstance(problem, dict):
        return _core.object_from_dict(problem)
    raise TypeError(f"expected a fcregions.Problem, a path or a dict, got {type(problem).__name__}")


def _input_error(field: str, message: str) -> InputError:
    error = InputError(f"{field}: {message}")
    error.field = field
    return error


def _count(value: Any, field: str) -> int:
    """An integer argument that must be at least 0 (TypeError when not an integer)."""
    n = operator.index(value)
    if n < 0:
        raise _input_error(field, f"must be at least 0, got {n}")
    return n


# A file that is not a regular one, in the words of the refusal (as src/base/replace_file.cpp says them).
_KINDS = ((stat.S_ISLNK, "a symbolic link"), (stat.S_ISDIR, "a folder"), (stat.S_ISCHR, "a character device"),
          (stat.S_ISBLK, "a block device"), (stat.S_ISFIFO, "a FIFO"), (stat.S_ISSOCK, "a socket"))


def _file_error(name: str, message: str) -> InputError:
    error = InputError(f"{name}: {message}")
    error.field = ""
    return error


def _check_replaceable(name: str) -> None:
    """Refuses, as the CLI does, to replace anything at `name` that is not a regular file."""
    try:
        mode = os.lstat(name).st_mode
    except OSError:
        return  # nothing there (or unreadable: writing says so)
    if not stat.S_ISREG(mode):
        kind = next((k for test, k in _KINDS if test(mode)), "not a file")
        raise _file_error(name, f"is not a regular file (it is {kind}); it is not replaced")


def _create_temporary(name: str) -> Tuple[int, str]:
    """A new file PATH.XXXXXX.tmp beside `name`, with the mode of a new file (O_EXCL, as mkstemp, but 0o666)."""
    letters = string.ascii_letters + string.digits
    for attempt in range(101):
        temporary = f"{name}.{''.join(random.SystemRandom().choice(letters) for _ in range(6))}.tmp"
        try:
            return os.open(temporary, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_CLOEXEC, 0o666), temporary
        except FileExistsError:
            if attempt == 100:
                raise _file_error(name, "cannot be written: no free temporary name") from None
        except OSError as e:
            raise _file_error(name, f"cannot be written: {e.strerror}") from None
    raise AssertionError("unreachable")


def _flush_folder(name: str) -> None:
    """Makes a rename in the folder of `name` last across a power loss, where the folder can be flushed."""
    try:
        folder = os.open(os.path.dirname(name) or ".", os.O_RDONLY | os.O_DIRECTORY)
    except OSError:
        return
    try:
        os.fsync(folder)
    except OSError:
        pass
    finally:
        os.close(folder)


def _write_atomically(path: PathLike, text: str) -> None:
    """Writes `text` as the whole of the file at `path` by the CLI's rules
    (src/base/replace_file.hpp): a temporary of a name of its own in the same
    folder, flushed to the disk and renamed over PATH; only a regular file, or
    nothing, is replaced. InputError, and PATH left as it was, otherwise."""
    name = os.fspath(path)
    _check_replaceable(name)
    fd, temporary = _create_temporary(name)
    try:
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as f:
                f.write(text)
                f.flush()
                os.fsync(f.fileno())
        except OSError as e:
            raise _file_error(name, f"cannot be written: {e.strerror}") from None
        _check_replaceable(name)  # once more: something may have appeared there meanwhile
        try:
            os.replace(temporary, name)
        except OSError as e:
            raise _file_error(name, f"cannot be replaced: {e.strerror}") from None
    except BaseException:
        if os.path.lexists(temporary):
            os.unlink(temporary)
        raise
    _flush_folder(name)


def _bug(what: str, name: str) -> str:
    return f"BUG: {what}; please report it with the problem ({name})"


def _warn_uncertified(uncertified: List[List[int]], method: str, name: str) -> None:
    if uncertified:
        warnings.warn(_bug(f"{method} regions on edges {uncertified} failed their certificate and were left out", name),
                      RuntimeWarning, stacklevel=3)


@_strict
def solve(
    problem: Union[Problem, PathLike],
    method: str = "global",
    *,
    out: Optional[PathLike] = None,
    min_quality: Optional[float] = None,
) -> Union[Result, List[Result]]:
    """Computes independent regions, as ``fcregions solve`` does.

    problem: a Problem or the path of a problem file. method: "heuristic",
    "optimize", "lp", "global" (the default) or "all", which returns a list
    of the four results. out: also write the result file there, as
    ``--out`` does (the array of results with "all"). min_quality: every
    grasp in the regions has Ferrari-Canny quality at least this, overriding
    the problem's min_quality, as ``--min-quality`` does (docs/quality.md
    section 7).

    A problem beyond the method's size limits gets status "refused" (see
    Result.refusal). Found regions that fail their certificate are a bug:
    result.certified is False, and with `out` nothing is written and
    RuntimeError is raised (the CLI exits 3). Raises InputError (a
    ValueError) for bad input. Releases the GIL while it solves, so threads
    solve in parallel.
    """
    p = _problem(problem)
    methods = list(METHODS) if method == "all" else [method]
    results = [_core.solve(p, m, min_quality) for m in methods]
    if out is not None:
        text = _core.result_file_text(results)
        if text is None:
            raise RuntimeError(_bug(f"the {' and '.join(r.method for r in results if r.status == 'found' and not r.certified)} "
                                    f"result failed its certificate, so {os.fspath(out)} was not written", p.name))
        _write_atomically(out, text)
    return results if method == "all" else results[0]


@_strict
def compare(problems: Sequence[Union[Problem, PathLike]], *, html: Optional[PathLike] = None) -> dict:
    """Every method on every problem, as ``fcregions compare PROBLEM...
    --json`` writes it (docs/formats.md, "Comparison reports"): a dict
    ``{"problems": [{"problem", "file", "results": [{method, status,
    min_length, seconds, certified}], "ratio_to_global": {method: ratio or
    None}}]}``, made by the CLI's own code, so that every number but the
    timings equals the CLI's. ``file`` is the path as given, "" for a
    Problem. html: also write the HTML report there, as ``--html`` does.

    Results that fail their certificate are a bug: nothing is written and
    RuntimeError is raised (the CLI exits 3). Raises InputError for bad
    input. Releases the GIL while it solves.
    """
    if isinstance(problems, (str, os.PathLike, Problem)):
        raise TypeError("problems: expected a sequence of Problems or paths, not one")
    loaded = [_problem(p) for p in problems]
    files = ["" if isinstance(p, Problem) else os.fspath(p) for p in problems]
    text, page, uncertified = _core.compare_texts(loaded, files, html is not None)
    if uncertified:
        raise RuntimeError(_bug(f"results failed their certificate ({'; '.join(uncertified)}), so nothing was written",
                                ", ".join(p.name for p in loaded)))
    if html is not None:
        _write_atomically(html, page)
    return json.loads(text)


@_strict
def fc(problem: Union[Problem, PathLike], s: Sequence[float]) -> Tuple[Closure, Optional[float]]:
    """Tests one grasp exactly, as ``fcregions fc`` does.

    s[i] is finger i's arc length on its edge, from 0 to the edge's length
    (a value off it by at most 1e-9 of that length is clipped onto it;
    farther is bad input). Returns the verdict and the
    margin (a length: positive for FC grasps, within 1e-9 L of zero for
    critical ones), or None for the margin when the finger forces cannot
    positively span the plane.
    """
    verdict, margin = _core.fc(_problem(problem), s)
    return Closure(verdict), (None if np.isnan(margin) else margin)


@_strict
def fc_many(problem: Union[Problem, PathLike], S: Any) -> Tuple[np.ndarray, np.ndarray]:
    """Tests many grasps exactly: row k of the (M, N) array S is one grasp.

    Returns (verdicts, margins): an int8 array of Closure values (compare
    with Closure.FC) and a float array of margins (NaN where fc() returns
    None). Row k equals fc(problem, S[k]). Builds the problem's dependent
    force sets once and releases the GIL.
    """
    return _core.fc_many(_problem(problem), S)


@_strict
def tradeoff(problem: Union[Problem, PathLike], points: int = 9, method: str = "global") -> dict:
    """The trade-off curve between region length and grasp quality, as
    ``fcregions tradeoff PROBLEM --points K --method M -o CURVE.json`` writes
    it (docs/quality.md section 8, docs/formats.md "Trade-off files"): a dict
    with ``q_max`` (the best single grasp found) and ``points``, one per q
    from 0 to q_max, each with its certified ``lower`` length, global's
    proven ``upper`` bound, the envelopes, what binds, and the result as a
    result file has it. points: K >= 2. Raises InputError naming the field
    for bad input. Releases the GIL while it computes.
    """
    return json.loads(_core.tradeoff_text(_problem(problem), method, operator.index(points)))


@_strict
def library(
    problem: Union[Problem, PathLike, dict],
    fingers: int,
    friction: Optional[float] = None,
    method: str = "global",
    jobs: int = 0,
    *,
    shard: str = "1/1",
    top: int = 0,
    details: str = "full",
    min_quality: Optional[float] = None,
    faces: Optional[float] = None,
) -> List[dict]:
    """Solves every assignment of `fingers` interchangeable fingers to the
    object's edges, as ``fcregions library`` does (docs/library.md).

    problem: the object (a Problem, an object or problem file, or its dict;
    its fingers are ignored). friction: the mu of every finger (default: the
    object's). jobs: threads (0: one per core). shard: "I/K", slice I of K.
    top: keep only the `top` best lines (0, the default: all), as ``--top``
    does; every assignment is still solved. details: how much of each
    method's details a line keeps, "full" (the default), "summary" (only
    the counters) or "none", as ``--details`` does. min_quality: every grasp
    in each line's regions has Ferrari-Canny quality at least this,
    overriding the object's min_quality, as ``--min-quality`` does (each
    line then carries ``min_quality``; docs/quality.md section 7). faces:
    a turning angle DEG in degrees (0 to 180): the fingers are assigned to
    the faces of ``fcregions faces --max-turn DEG`` instead of to edges, as
    ``library --faces DEG`` does (each line then has ``assigned_faces`` and
    ``max_turn`` for ``edges``; docs/library.md, "Faces").
    Returns the library's lines, ranked best first, as dicts equal to the
    CLI's lines. Like the CLI, it leaves out regions that failed their
    certificate (a bug), with a RuntimeWarning.
    """
    obj = _object(problem)
    keep = _count(top, "top")
    lines, uncertified = _core.library_lines(obj, fingers, friction, method, jobs, shard, details, min_quality, faces)
    _warn_uncertified(uncertified, method, obj.name)
    return [json.loads(line) for line in (lines[:keep] if keep else lines)]


@_strict
def query(
    library_path: PathLike,
    edges: Sequence[int] = (),
    min_length: Optional[float] = None,
    top: int = 0,
    min_quality: Optional[float] = None,
    object: Union[Problem, PathLike, dict, None] = None,
) -> Union[List[dict], List[Result]]:
    """The lines of an SQLite library (``fcregions library OBJECT --out
    LIB.sqlite``) that match, best first, as dicts: the lines that
    ``fcregions query LIB.sqlite --edge E... --min-length X --top K --json``
    prints (docs/library.md, "Queries"), read by the same C++ code.

    edges: a finger on each of these edges (repeat an edge for more fingers
    on it: (3, 3) is at least two fingers on edge 3). min_length: only
    lines whose shortest region is at least this long (so > 0 leaves only
    lines with regions). top: the `top` best matches (0, the default: every
    match; the CLI's default is 10). min_quality: only lines whose regions'
    worst quality (``quality.epsilon``) is at least this, as
    ``--min-quality`` does. Raises InputError (a ValueError) with
    the CLI's text for a file that is not an SQLite library (naming the
    file) and for a min_length that is not finite. A partial library (its
    run's shards or lines are not all there) is answered from what it holds,
    with a PartialLibraryWarning for each of the warnings the CLI prints
    (the same text, after the library's path). Releases the GIL while it
    reads. object: the object the library was run on (a Problem, file or
    dict): then each line comes back as a Result (see line_result).
    """
    wanted = [_count(edge, f"edges[{k}]") for k, edge in enumerate(edges)]
    lines, partial = _core.query_lines(library_path, wanted, min_length, _count(top, "top"), min_quality)
    for warning in partial:
        warnings.warn(f"{os.fspath(library_path)}: {warning}", PartialLibraryWarning, stacklevel=3)
    found = [json.loads(line) for line in lines]
    if object is None:
        return found
    obj = _object(object)
    return [line_result(line, obj) for line in found]


# What a library line adds to the result file of its assignment (docs/formats.md, "Library files").
_LINE_FIELDS = ("edges", "assigned_faces", "max_turn", "friction", "pruned", "details", "min_quality")


def _line_fingers(line: dict) -> List[Any]:
    """The fingers of a library line's assignment: its `edges`, or (library --faces) its `assigned_faces`."""
    if "assigned_faces" in line:
        return [{"edge": first} if first == last else {"face": [first, last]} for first, last in line["assigned_faces"]]
    return list(line["edges"])


@_strict
def line_result(line: dict, object: Union[Problem, PathLike, dict]) -> Result:
    """The Result of a library line (of library(), query() or a library
    file) run on `object`: the result of the line's assignment problem, the
    object with one plain finger on each of the line's `edges` (or, a line
    of ``library(..., faces=DEG)``, on each face of its `assigned_faces`), with its
    `friction` and its run's `min_quality` (docs/formats.md, "Library
    files"), read by Result.from_dict; its `solved` is that problem. A line
    kept with details "full" (the default) comes back whole:
    ``line_result(line, obj).to_dict()`` is the line without the fields a
    line adds. InputError naming the field when the line is not one of this
    object's.
    """
    obj = _object(object)
    spec = dict(obj.to_dict(), fingers=_line_fingers(line), friction=line["friction"])
    spec.pop("min_quality", None)
    if "min_quality" in line:
        spec["min_quality"] = line["min_quality"]
    problem = Problem.from_dict(spec)
    return Result.from_dict({k: v for k, v in line.items() if k not in _LINE_FIELDS}, problem)


@_strict
def plot(result: Union[Result, dict], problem: Optional[Problem] = None, ax: Any = None, *, cones: bool = True) -> Any:
    """Draws the problem and the result's regions on a matplotlib axis
    (a new figure's when ax is None) and returns the axis.

    result: a Result, a result file's dict (one result), or a line of
    library() (or of a library file) with `problem` the object it was run
    on: its fingers are then on the line's `edges`, with its `friction`.
    problem: by default (and when it is an object, without fingers) a
    Result's own (Result.solved). ValueError when the result does not fit
    the problem.

    Shows the polygon with its edge numbers, the centre of mass, each
    finger's region labelled F0, F1, ..., and, with cones=True, the friction
    cones (or inward normals) at both ends of every region. Needs matplotlib,
    imported only here.
    """
    from ._plot import plot as draw_one

    return draw_one(result, problem, ax, cones=cones)


@_strict
def draw(lines: Sequence[Union[dict, Result]], object: Optional[Problem] = None, top: int = 6, *, columns: int = 3,
         cones: bool = True) -> Any:
    """A grid of plots of the `top` best lines of a library (library() or
    query() lines, ranked best first, or their Results), one per axis, and
    returns the matplotlib figure. object: what the library was run on
    (a Problem, file or dict; needed for dicts). Needs matplotlib.
    """
    from ._plot import draw as draw_grid

    return draw_grid(list(lines)[:_count(top, "top")], None if object is None else _object(object), columns, cones)


# Problem.from_contour and Problem.from_shapely (fcregions.outline, whose
# code imports shapely, svgelements and scikit-image only when a call needs them).
from . import _outline  # noqa: E402

Problem.from_contour = staticmethod(_strict(_outline.from_contour, where="Problem.from_contour"))
Problem.from_shapely = staticmethod(_strict(
    _outline.from_shapely,
    ["polygon", *(n for n in inspect.signature(_outline.from_contour).parameters if n != "points")],
    "Problem.from_shapely"))
