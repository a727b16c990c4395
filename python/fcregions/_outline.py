"""The importer of outlines (fcregions.outline, its public face and
command; docs/python.md "Outlines"): an SVG path, a binary image's outer
contour or a list of points, simplified within a stated tolerance, as a
problem or object file.

Here rather than in outline.py so that the package can import it
(Problem.from_contour, Problem.from_shapely) and `python3 -m
fcregions.outline` still runs outline.py fresh as __main__.

shapely (python3-shapely) simplifies; svgelements (python3-svgelements)
reads SVG, scikit-image (python3-skimage) and PIL (python3-pil) read
images. Each is imported only by the path that needs it.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tempfile
from typing import Any, Dict, List, Optional, Sequence, Tuple

import numpy as np

from . import _core

__all__ = [
    "DEFAULT_TOLERANCE",
    "OutlineError",
    "centroid",
    "from_contour",
    "from_shapely",
    "main",
    "max_deviation",
    "open_ring",
    "outline_dict",
    "read_image",
    "read_points",
    "read_svg",
    "signed_area",
    "simplify",
]

#: Relative slack of the tolerance check, in units of the outline's size
#: (its largest distance from the centroid, the library's L): the deviation
#: is computed from the same doubles GEOS compared with the tolerance, so it
#: can exceed it by rounding only, a few ulps of L; 1e-9 L is the library's
#: resolution of lengths (kConstraint, src/base/tolerance.hpp).
DEVIATION_SLACK = 1e-9

#: Default tolerance, relative to the diagonal of the outline's bounding box:
#: half a percent (a pixel on an image 140 pixels across).
DEFAULT_TOLERANCE = 0.005

#: Points per curved SVG segment: one every `tolerance` of its length, within
#: these bounds (the chord of a circle of radius r sampled every t is within
#: t^2 / (8 r) of it, so below t / 8 once r >= t).
CURVE_SAMPLES = (8, 1000)

IMAGE_SUFFIXES = (".png", ".bmp", ".gif", ".jpg", ".jpeg", ".tif", ".tiff", ".pgm", ".ppm")


class OutlineError(_core.InputError):
    """Bad input to the importer (an InputError, so a ValueError): no
    contour, no closed path, a tolerance that breaks simplicity, points
    that are not a polygon. Its text names the cause; the command prefixes
    the file."""


def _error(message: str) -> OutlineError:
    error = OutlineError(message)
    error.field = ""
    return error


# --- rings -----------------------------------------------------------------------


def open_ring(points: Any) -> np.ndarray:
    """The points as an (n, 2) float array, a closed ring's repeated last
    point dropped (exactly equal, as Problem drops it) and consecutive
    repeats merged (marching squares and sampled curves repeat points)."""
    a = np.asarray(points, dtype=float)
    if a.ndim != 2 or a.shape[1] != 2:
        raise _error(f"the points must be an (n, 2) array, got shape {a.shape}")
    if not np.all(np.isfinite(a)):
        raise _error("the points must be finite numbers")
    keep = np.ones(len(a), dtype=bool)
    keep[1:] = np.any(a[1:] != a[:-1], axis=1)
    a = a[keep]
    if len(a) > 1 and np.array_equal(a[0], a[-1]):
        a = a[:-1]
    if len(a) < 3:
        raise _error(f"an outline needs at least 3 distinct points, got {len(a)}")
    return a


def signed_area(ring: np.ndarray) -> float:
    """The shoelace area of an open ring: > 0 counter-clockwise."""
    d = ring - ring[0]
    return 0.5 * float(np.sum(d[:-1, 0] * d[1:, 1] - d[1:, 0] * d[:-1, 1]))


def counter_clockwise(ring: np.ndarray) -> np.ndarray:
    """The ring counter-clockwise, from the same first vertex."""
    return ring if signed_area(ring) >= 0 else np.vstack([ring[:1], ring[:0:-1]])


def _segment_distances(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance of each point p[i] to the segment [a[i], b[i]]."""
    d = b - a
    dd = np.einsum("ij,ij->i", d, d)
    t = np.clip(np.einsum("ij,ij->i", p - a, d) / np.where(dd > 0, dd, 1.0), 0.0, 1.0)
    return np.hypot(*(p - a - t[:, None] * d).T)


def max_deviation(dense: np.ndarray, simple: np.ndarray) -> float:
    """An upper bound on the Hausdorff distance between the closed outlines
    through `dense` and through `simple`, whose vertices must be some of
    dense's, in the same cyclic order (what Douglas-Peucker keeps):
    the largest distance from a vertex of `dense` to the segment of `simple`
    that spans it. It bounds both directions: distance to a segment is
    convex, so a dense edge lies as close to its spanning segment as its
    farther end; and the dense chain between a segment's ends projects onto
    all of it, so each point of the segment has a chain point within the
    bound. Raises AssertionError when `simple` is not such a subsequence."""
    index = {tuple(p): i for i, p in enumerate(dense)}
    kept = [index.get(tuple(p)) for p in simple]
    assert None not in kept, "a simplified vertex is not an input vertex"
    start = int(np.argmin(kept))
    kept = kept[start:] + kept[:start]
    assert all(a < b for a, b in zip(kept, kept[1:])), "the simplified vertices are out of order"
    n = len(dense)
    span = np.empty(n, dtype=int)  # span[i]: the k of the simple segment kept[k] -> kept[k + 1] holding vertex i
    for k, first in enumerate(kept):
        last = kept[k + 1] if k + 1 < len(kept) else kept[0] + n
        span[np.arange(first, last) % n] = k
    ends = np.asarray(kept + [kept[0]])
    return float(np.max(_segment_distances(dense, dense[ends[span]], dense[ends[span + 1]])))


def _size(ring: np.ndarray) -> float:
    """The outline's largest distance from its vertex mean: its length scale."""
    return float(np.max(np.hypot(*(ring - ring.mean(axis=0)).T)))


def _validity(polygon: Any) -> Optional[str]:
    """Why a shapely polygon is not a simple polygon, or None."""
    from shapely.validation import explain_validity

    if polygon.is_empty or polygon.geom_type != "Polygon":
        return f"it collapses to {'nothing' if polygon.is_empty else 'a ' + polygon.geom_type}"
    if not polygon.is_valid:
        return explain_validity(polygon)
    if len(polygon.exterior.coords) < 4:
        return "fewer than 3 vertices are left"
    return None


def simplify(ring: np.ndarray, tolerance: float) -> Tuple[np.ndarray, float]:
    """The counter-clockwise open ring through `ring`, simplified by GEOS's
    Douglas-Peucker within `tolerance` (shapely's simplify with
    preserve_topology=False, on the ring as a closed line: on a Polygon
    GEOS would repair a self-intersecting result by buffer(0), moving
    vertices), and its max_deviation from the input, checked to be within
    the tolerance. Raises OutlineError when the input is not a simple
    polygon, or the tolerance breaks its simplicity."""
    from shapely.geometry import LineString, Polygon

    if not tolerance >= 0 or not math.isfinite(tolerance):
        raise _error(f"the tolerance must be a finite number >= 0, got {tolerance!r}")
    ring = counter_clockwise(ring)
    why = _validity(Polygon(ring))
    if why:
        raise _error(f"the outline is not a simple polygon: {why}")
    kept = np.asarray(LineString(np.vstack([ring, ring[:1]])).simplify(tolerance, preserve_topology=False).coords)
    if len(kept) < 4:
        raise _error(f"tolerance {tolerance!r} breaks simplicity: fewer than 3 vertices are left")
    simple = open_ring(kept)
    why = _validity(Polygon(simple))
    if why or signed_area(simple) <= 0:
        raise _error(f"tolerance {tolerance!r} breaks simplicity: {why or 'the outline turns inside out'}")
    deviation = max_deviation(ring, simple)
    assert deviation <= tolerance + DEVIATION_SLACK * _size(ring), (
        f"BUG: the simplified outline is {deviation!r} from the input, beyond the tolerance {tolerance!r}"
    )
    return simple, deviation


def centroid(ring: np.ndarray) -> Tuple[float, float]:
    """The centroid of the area the ring bounds (shoelace about vertex 0)."""
    d = ring - ring[0]
    x0, y0, x1, y1 = d[:, 0], d[:, 1], np.roll(d[:, 0], -1), np.roll(d[:, 1], -1)
    c = x0 * y1 - x1 * y0
    a3 = 3.0 * float(np.sum(c))
    return (float(ring[0, 0] + np.sum((x0 + x1) * c) / a3), float(ring[0, 1] + np.sum((y0 + y1) * c) / a3))


# --- the file ----------------------------------------------------------------------


def outline_dict(
    points: Any,
    *,
    tolerance: Optional[float] = None,
    scale: float = 1.0,
    flip_y: bool = False,
    fingers: Optional[Sequence[Any]] = None,
    friction: float = 0.0,
    center_of_mass: Optional[Sequence[float]] = None,
    name: str = "outline",
    source: Optional[Dict[str, Any]] = None,
) -> Dict[str, Any]:
    """The problem file (an object file without `fingers`) of an outline,
    as a dict: the points (a closed or open ring) scaled by `scale`, y
    negated when `flip_y`, made counter-clockwise and, with a `tolerance`
    (object units; None: not simplified), simplified within it. The centre
    of mass defaults to the area centroid of the outline before
    simplification. `meta.outline` records what was done: `tolerance`,
    `max_deviation` (the bound of max_deviation, <= tolerance),
    `input_vertices`, `vertices`, `scale`, `flip_y`, and `source`'s
    entries."""
    if not scale > 0 or not math.isfinite(scale):
        raise _error(f"the scale must be a finite number > 0, got {scale!r}")
    ring = open_ring(points) * scale
    if flip_y:
        ring[:, 1] = -ring[:, 1]
    ring = counter_clockwise(ring)
    record: Dict[str, Any] = dict(source or {})
    record.update({"input_vertices": len(ring), "scale": scale, "flip_y": flip_y})
    polygon = ring
    if tolerance is not None:
        polygon, deviation = simplify(ring, float(tolerance))
        record.update({"tolerance": float(tolerance), "max_deviation": deviation})
    record["vertices"] = len(polygon)
    d: Dict[str, Any] = {
        "name": name,
        "polygon": polygon.tolist(),
        "center_of_mass": list(center_of_mass) if center_of_mass is not None else list(centroid(ring)),
        "friction": friction,
        "meta": {"outline": record},
    }
    if fingers:
        d["fingers"] = list(fingers)
    return d


def _problem(d: Dict[str, Any], meta: Any = None, **problem_args: Any) -> "_core.Problem":
    if meta is not None:
        d["meta"] = meta
    return _core.Problem(d["polygon"], fingers=d.get("fingers"), friction=d["friction"],
                         center_of_mass=d["center_of_mass"], name=d["name"], meta=d["meta"], **problem_args)


def from_contour(
    points: Any,
    *,
    tolerance: Optional[float] = None,
    fingers: Optional[Sequence[Any]] = None,
    friction: float = 0.0,
    center_of_mass: Optional[Sequence[float]] = None,
    name: str = "problem",
    scale: float = 1.0,
    flip_y: bool = False,
    meta: Any = None,
    min_gap: float = 0.0,
    distances: Optional[Sequence[Any]] = None,
    hand: Any = None,
    min_quality: Optional[float] = None,
    torque_scale: Optional[float] = None,
) -> "_core.Problem":
    """A Problem (an object without fingers) from a contour: an (n, 2)
    array or list of points, a closed ring (last point the first again) or
    an open one, either orientation, made counter-clockwise. With
    `tolerance`, simplified within it (GEOS Douglas-Peucker, checked). The
    centre of mass defaults to the centroid of the contour's area. `meta`
    defaults to {"outline": ...}, the record outline_dict writes; min_gap,
    distances, hand, min_quality and torque_scale are Problem's."""
    d = outline_dict(points, tolerance=tolerance, scale=scale, flip_y=flip_y, fingers=fingers, friction=friction,
                     center_of_mass=center_of_mass, name=name)
    return _problem(d, meta, min_gap=min_gap, distances=distances, hand=hand, min_quality=min_quality,
                    torque_scale=torque_scale)


def from_shapely(
    polygon: Any,
    *,
    tolerance: Optional[float] = None,
    center_of_mass: Optional[Sequence[float]] = None,
    **kwargs: Any,
) -> "_core.Problem":
    """A Problem from a shapely Polygon's exterior, as from_contour takes
    it (the same keyword arguments, `kwargs`). Holes are not edges fingers can touch, but
    they are not mass: the centre of mass defaults to the polygon's own
    centroid, holes removed."""
    if getattr(polygon, "geom_type", None) != "Polygon":
        raise TypeError(f"from_shapely() needs a shapely Polygon, got {type(polygon).__name__}")
    if polygon.is_empty:
        raise _error("the polygon is empty")
    if center_of_mass is None and len(polygon.interiors) > 0:
        center_of_mass = (polygon.centroid.x, polygon.centroid.y)
    return from_contour(np.asarray(polygon.exterior.coords), tolerance=tolerance, center_of_mass=center_of_mass, **kwargs)


# --- readers: each returns the points, in its own units, and what it records ---------


def _sample_segment(segment: Any, step: float) -> List[Tuple[float, float]]:
    """A path segment's points after its start: its end for a line, else
    points every `step` of its length (CURVE_SAMPLES bounds the count)."""
    from svgelements import Line

    end = segment.end
    if isinstance(segment, Line):
        return [(end.x, end.y)]
    length = segment.length(error=1e-9)
    lo, hi = CURVE_SAMPLES
    count = hi if step <= 0 else min(hi, max(lo, math.ceil(length / step)))
    return [(p.x, p.y) for p in (segment.point(t) for t in np.linspace(0.0, 1.0, count + 1)[1:])]


def _closed_subpaths(svg_path: str) -> List[Any]:
    from svgelements import SVG, Close, Move, Path, Shape

    try:
        document = SVG.parse(svg_path)
    except Exception as error:  # svgelements raises what its XML parser raises
        raise _error(f"is not an SVG file ({type(error).__name__}: {error})") from None
    closed = []
    for element in document.elements():
        if not isinstance(element, Shape):
            continue
        for sub in Path(element).as_subpaths():
            segments = list(sub)
            if not segments:
                continue
            start = segments[0].end if isinstance(segments[0], Move) else segments[0].start
            if isinstance(segments[-1], Close) or (start is not None and segments[-1].end == start):
                closed.append(sub)
    return closed


def read_svg(path: str, tolerance: Optional[float]) -> Tuple[np.ndarray, Dict[str, Any]]:
    """The largest closed subpath of an SVG (after its transforms), its
    curves sampled every `tolerance` (of the SVG's units; None: its default,
    DEFAULT_TOLERANCE of the subpath's bounding box diagonal)."""
    from svgelements import Move

    closed = _closed_subpaths(path)
    if not closed:
        raise _error("has no closed path (a path ending in Z, or a closed shape)")
    best, best_area = None, -1.0
    for sub in closed:
        x0, y0, x1, y1 = sub.bbox()
        step = tolerance if tolerance is not None else DEFAULT_TOLERANCE * math.hypot(x1 - x0, y1 - y0)
        points: List[Tuple[float, float]] = []
        for segment in sub:
            if isinstance(segment, Move):
                points.append((segment.end.x, segment.end.y))
            elif segment.start is not None and segment.end is not None:
                points.extend(_sample_segment(segment, step))
        if len(points) < 3:
            continue
        area = abs(signed_area(np.asarray(points, dtype=float)))
        if area > best_area:
            best, best_area = points, area
    if best is None or best_area <= 0:
        raise _error("has no closed path that bounds an area")
    return np.asarray(best, dtype=float), {"closed_paths": len(closed)}


def read_image(path: str, threshold: float = 0.5, invert: bool = False) -> Tuple[np.ndarray, Dict[str, Any]]:
    """The outer contour of the largest object of a binary image: the
    pixels brighter than `threshold` (0 to 1 of full scale; darker with
    `invert`), traced by marching squares (scikit-image's find_contours) at
    the half level, in pixel coordinates (x the column, y the row counted
    from the image's bottom row, so that y points up)."""
    from PIL import Image, UnidentifiedImageError
    from skimage import measure

    try:
        with Image.open(path) as image:
            gray = np.asarray(image.convert("L"), dtype=float) / 255.0
    except UnidentifiedImageError:
        raise _error("is not an image PIL can read") from None
    mask = (gray < threshold) if invert else (gray > threshold)
    if not mask.any():
        raise _error(f"has no contour: no pixel is {'darker' if invert else 'brighter'} than the threshold {threshold}")
    padded = np.pad(mask, 1).astype(float)  # zeros around: every contour closes
    contours = [c for c in measure.find_contours(padded, 0.5) if len(c) >= 4]
    if not contours:
        raise _error("has no contour")
    rings = [np.column_stack([c[:, 1] - 1.0, (mask.shape[0] - 1) - (c[:, 0] - 1.0)]) for c in contours]
    ring = max(rings, key=lambda r: abs(signed_area(open_ring(r))))
    return ring, {"contours": len(contours), "threshold": threshold, "invert": invert,
                  "pixels": [int(mask.shape[1]), int(mask.shape[0])]}


def read_points(path: str) -> Tuple[np.ndarray, Dict[str, Any]]:
    """Points from a JSON file (an array of [x, y], or an object with a
    `polygon` or `points` array) or a CSV file (x,y per line; lines that
    start with # and a first line that is not numbers are skipped)."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    if path.lower().endswith(".json"):
        try:
            value = json.loads(text)
        except ValueError as error:
            raise _error(f"is not valid JSON: {error}") from None
        if isinstance(value, dict):
            value = value.get("polygon", value.get("points"))
        if not isinstance(value, list):
            raise _error("must be an array of points [x, y] (or an object with one in `polygon` or `points`)")
        return _points_array(value), {}
    rows = []
    for number, line in enumerate(text.splitlines(), start=1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        fields = [x.strip() for x in line.replace(";", ",").split(",")]
        try:
            rows.append([float(x) for x in fields])
        except ValueError:
            if rows or number > 1:
                raise _error(f"line {number}: {line!r} is not two numbers x,y") from None
    return _points_array(rows), {}


def _points_array(rows: List[Any]) -> np.ndarray:
    try:
        a = np.asarray(rows, dtype=float)
    except (TypeError, ValueError):
        raise _error("the points must be pairs of numbers [x, y]") from None
    if a.ndim != 2 or a.shape[1] != 2:
        raise _error("the points must be pairs of numbers [x, y]")
    return a


# --- the command ---------------------------------------------------------------------


def _kind(path: str, kind: Optional[str]) -> str:
    if kind:
        return kind
    lower = path.lower()
    if lower.endswith(".svg"):
        return "svg"
    if lower.endswith(IMAGE_SUFFIXES):
        return "image"
    return "points"


def _numbers(text: str, what: str, count: Optional[int] = None) -> List[float]:
    try:
        values = [float(x) for x in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"{what}: {text!r} is not comma-separated numbers") from None
    if count is not None and len(values) != count:
        raise argparse.ArgumentTypeError(f"{what}: {text!r} is not {count} numbers")
    return values


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="python3 -m fcregions.outline",
        description="An outline (SVG path, binary image, points) as a problem file, or an object file "
        "without --fingers (docs/python.md, 'Outlines').",
    )
    p.add_argument("input", help="an .svg, an image (.png, ...) or points (.csv, .json)")
    p.add_argument("--out", default="-", help="the file to write ('-': stdout, the default)")
    p.add_argument("--kind", choices=("svg", "image", "points"), help="the input's kind (default: from its suffix)")
    p.add_argument("--tolerance", type=float, help="Douglas-Peucker tolerance in object units (default: one "
                   f"pixel for images, else {DEFAULT_TOLERANCE} of the outline's bounding-box diagonal; "
                   "0: collinear points only)")
    p.add_argument("--scale", type=float, default=1.0, help="object units per input unit (pixel, SVG unit)")
    p.add_argument("--flip-y", dest="flip_y", action="store_true", default=None,
                   help="negate y (the default for SVG, whose y points down)")
    p.add_argument("--no-flip-y", dest="flip_y", action="store_false")
    p.add_argument("--fingers", type=lambda t: [int(x) for x in _numbers(t, "--fingers")],
                   help="edges of the fingers, comma-separated (none: an object file for library)")
    p.add_argument("--friction", type=float, default=0.0)
    p.add_argument("--center-of-mass", type=lambda t: _numbers(t, "--center-of-mass", 2),
                   help="X,Y in object units (default: the outline's area centroid)")
    p.add_argument("--name", help="the problem's name (default: the input's name without extension)")
    p.add_argument("--threshold", type=float, default=0.5, help="images: the grey level (0 to 1) above which a pixel is the object")
    p.add_argument("--invert", action="store_true", help="images: the object is the dark pixels")
    return p


def _read(args: argparse.Namespace) -> Tuple[np.ndarray, Dict[str, Any], bool]:
    """The input's points in its own units, what to record, and whether y flips."""
    kind = _kind(args.input, args.kind)
    if not os.path.isfile(args.input):
        raise _error("cannot be read (no such file)" if not os.path.exists(args.input) else "is not a file")
    source: Dict[str, Any] = {"source": os.path.basename(args.input), "kind": kind}
    if kind == "svg":
        step = None if args.tolerance is None else args.tolerance / args.scale
        points, extra = read_svg(args.input, step)
        flip = True
    elif kind == "image":
        points, extra = read_image(args.input, args.threshold, args.invert)
        flip = False  # read_image's y already points up
    else:
        points, extra = read_points(args.input)
        flip = False
    source.update(extra)
    return points, source, flip if args.flip_y is None else args.flip_y


def _write(text: str, out: str) -> None:
    """`text` into `out` whole (a temporary beside it, renamed over it), or on stdout."""
    if out == "-":
        sys.stdout.write(text)
        return
    folder = os.path.dirname(os.path.abspath(out))
    fd, tmp = tempfile.mkstemp(prefix=os.path.basename(out) + ".", suffix=".tmp", dir=folder)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, out)
    except BaseException:
        os.unlink(tmp)
        raise


def convert(args: argparse.Namespace) -> str:
    """The file's text for parsed arguments; raises OutlineError (InputError) on bad input."""
    points, source, flip = _read(args)
    tolerance = args.tolerance
    if tolerance is None and source["kind"] == "image":
        tolerance = args.scale  # one pixel: the contour's steps are half a pixel high
    elif tolerance is None:
        ring = open_ring(points) * args.scale
        span = ring.max(axis=0) - ring.min(axis=0)
        tolerance = DEFAULT_TOLERANCE * float(math.hypot(*span))
    name = args.name or os.path.splitext(os.path.basename(args.input))[0]
    d = outline_dict(points, tolerance=tolerance, scale=args.scale, flip_y=flip, fingers=args.fingers,
                     friction=args.friction, center_of_mass=args.center_of_mass, name=name, source=source)
    _problem(dict(d))  # the library's own checks, as solve and library will read the file
    return file_text(d)


def file_text(d: Dict[str, Any]) -> str:
    """The file's JSON: keys sorted, indented by two spaces, a point per line."""
    points = {"polygon": d["polygon"], "center_of_mass": d["center_of_mass"]}
    text = json.dumps({**d, **{k: f"@{k}@" for k in points}}, indent=2, sort_keys=True)
    rows = {"polygon": "[\n    " + ",\n    ".join(json.dumps(p) for p in d["polygon"]) + "\n  ]",
            "center_of_mass": json.dumps(d["center_of_mass"])}
    for key, value in rows.items():
        text = text.replace(f'"@{key}@"', value, 1)
    return text + "\n"


def main(argv: Optional[Sequence[str]] = None) -> int:
    args = _parser().parse_args(argv)
    try:
        text = convert(args)
        _write(text, args.out)
    except _core.InputError as error:
        print(f"error: {args.input}: {error}", file=sys.stderr)
        return 2
    except OSError as error:
        print(f"error: {error.filename or args.input}: {error.strerror or error}", file=sys.stderr)
        return 2
    if args.out != "-":
        record = json.loads(text)["meta"]["outline"]
        print(f"outline: {args.out}: {record['vertices']} vertices from {record['input_vertices']}, tolerance "
              f"{record['tolerance']:.6g}, max deviation {record['max_deviation']:.6g}", file=sys.stderr)
    return 0

