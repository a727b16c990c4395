"""fcregions.plot: a problem and its regions on a matplotlib axis."""

from __future__ import annotations

import math
from typing import Any, List, Tuple

import matplotlib.pyplot as plt
import numpy as np

# Cone and label sizes, as fractions of the problem's size L.
_CONE = 0.18
_LABEL = 0.09


def _inward_normals(vertices: np.ndarray) -> np.ndarray:
    """Unit inward normal of each edge: its direction turned by +90 degrees
    times the polygon's orientation."""
    edges = np.roll(vertices, -1, axis=0) - vertices
    x, y = vertices[:, 0], vertices[:, 1]
    orientation = np.sign(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))
    directions = edges / np.linalg.norm(edges, axis=1)[:, None]
    return orientation * np.column_stack([-directions[:, 1], directions[:, 0]])


def _rotate(v: np.ndarray, angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([c * v[0] - s * v[1], s * v[0] + c * v[1]])


def _what_to_draw(result: Any, problem: Any) -> Tuple[dict, List[dict], float]:
    """The result file (or library line) and the fingers it places: a
    library line's on its `edges`, with its `friction`, on the object;
    otherwise the problem's."""
    d = result if isinstance(result, dict) else result.to_dict()
    spec = problem.to_dict()
    if not spec["fingers"] and not isinstance(result, dict):  # an object: the Result's own fingers
        spec = result.solved.to_dict()
    if "edges" in d or "assigned_faces" in d:  # a library line (with faces: of library --faces)
        fingers = [{"edge": first, "face": [first, last]} for first, last in d["assigned_faces"]] \
            if "assigned_faces" in d else [{"edge": edge} for edge in d["edges"]]
        friction = d.get("friction", spec["friction"])
    else:
        fingers, friction = spec["fingers"], spec["friction"]
    n = len(problem.vertices)
    if any(not 0 <= f["edge"] < n for f in fingers) or (d["regions"] and len(d["regions"]) != len(fingers)):
        raise ValueError(f"the result ({len(d['regions'])} regions on edges {[f['edge'] for f in fingers]}) "
                         f"is not one of this problem ({n} edges, {len(spec['fingers'])} fingers)")
    return d, fingers, friction


def _along(vertices: Any, edge: int, t: float) -> Any:
    """The point at arc length t along `edge` from its first vertex."""
    a, b = vertices[edge], vertices[(edge + 1) % len(vertices)]
    return a + t / np.linalg.norm(b - a) * (b - a)


def plot(result: Any, problem: Any, ax: Any = None, *, cones: bool = True) -> Any:
    if problem is None:
        if isinstance(result, dict):
            raise ValueError("plot: a dict needs the problem (or object) it answers")
        problem = result.solved
    d, fingers, friction = _what_to_draw(result, problem)
    if ax is None:
        _, ax = plt.subplots()
    vertices = problem.vertices
    normals = _inward_normals(vertices)
    scale = problem.length_scale

    labels = []  # where the text goes, so that the view takes it in

    closed = np.vstack([vertices, vertices[:1]])
    ax.fill(closed[:, 0], closed[:, 1], color="0.93", zorder=0)
    ax.plot(closed[:, 0], closed[:, 1], color="0.2", linewidth=1, zorder=1)
    for k, (a, b) in enumerate(zip(vertices, np.roll(vertices, -1, axis=0))):
        at = a + 0.3 * (b - a) - _LABEL * scale * normals[k]
        ax.text(at[0], at[1], f"e{k}", color="0.4", ha="center", va="center", fontsize=8)
        labels.append(at)
    com = problem.center_of_mass
    ax.plot(com[0], com[1], "+", color="0.2", markersize=10)
    ax.annotate("CM", com, textcoords="offset points", xytext=(4, 4), fontsize=8, color="0.2")

    regions = d["regions"]
    for i, finger in enumerate(fingers):
        color = f"C{i % 10}"
        edge = finger["edge"]
        if not regions:  # no regions: the fingers' edges, lightly
            a, b = vertices[edge], vertices[(edge + 1) % len(vertices)]
            ax.plot([a[0], b[0]], [a[1], b[1]], color=color, alpha=0.35, linewidth=4, zorder=2)
            continue
        region = regions[i]
        # On a face, along the boundary through its pieces (each edge's part), else from `from` to `to`.
        pieces = region.get("pieces", [{"edge": edge, "s": region["s"]}])
        path = np.array([_along(vertices, p["edge"], t) for p in pieces for t in p["s"]])
        path[0], path[-1] = region["from"], region["to"]  # the file's own end points
        ax.plot(path[:, 0], path[:, 1], color=color, linewidth=5, solid_capstyle="butt", zorder=3)
        middle = path[len(path) // 2 - 1: len(path) // 2 + 1].mean(axis=0) - 1.8 * _LABEL * scale * normals[
            pieces[(len(pieces) - 1) // 2]["edge"]]
        ax.text(middle[0], middle[1], f"F{i}", color=color, ha="center", va="center", fontsize=10, weight="bold")
        labels.append(middle)
        if cones:
            half_angle = math.atan(finger.get("friction", friction))
            for end, piece in ((path[0], pieces[0]), (path[-1], pieces[-1])):
                for angle in {-half_angle, half_angle}:
                    tip = end + _CONE * scale * _rotate(normals[piece["edge"]], angle)
                    ax.plot([end[0], tip[0]], [end[1], tip[1]], color=color, linewidth=0.8, zorder=2)

    title = f"{d['problem']}  {d['method']}: {d['status']}"
    if d["status"] == "found":
        title += f", min length {d['min_length']:.4g}" + ("" if d["certified"] else " (NOT CERTIFIED)")
    ax.set_title(title, fontsize=10)
    ax.update_datalim(labels)
    ax.set_aspect("equal")
    ax.margins(0.08)
    ax.autoscale_view()
    return ax


def draw(lines: List[Any], obj: Any, columns: int, cones: bool) -> Any:
    """A figure with one plot per line, `columns` to a row, each titled with
    its rank and edges."""
    if not lines:
        raise ValueError("draw: no lines to draw")
    rows = -(-len(lines) // columns)
    columns = min(columns, len(lines))
    figure, axes = plt.subplots(rows, columns, figsize=(3.2 * columns, 3.2 * rows), squeeze=False)
    for k, (ax, line) in enumerate(zip(axes.flat, lines)):
        plot(line, obj, ax, cones=cones)
        d = line if isinstance(line, dict) else line.to_dict()
        edges = d.get("assigned_faces", d.get("edges")) if isinstance(line, dict) else line.solved.finger_edges.tolist()
        length = f", min length {d['min_length']:.4g}" if d["status"] == "found" else f": {d['status']}"
        ax.set_title(f"#{k + 1}: {'faces' if 'assigned_faces' in d else 'edges'} {edges}{length}", fontsize=9)
    for ax in axes.flat[len(lines):]:
        ax.set_axis_off()
    figure.tight_layout()
    return figure
