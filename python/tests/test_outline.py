"""Outlines as they come (issue 28): closed rings accepted wherever a polygon
is read, and the importer (fcregions.outline, Problem.from_contour,
Problem.from_shapely) on the shipped SVG and PNG mask, its tolerance
checked independently of its own check (docs/python.md, "Outlines")."""

from __future__ import annotations

import json
import math
import os
import runpy
import subprocess
import sys
import warnings

import numpy as np
import pytest

import fcregions
from fcregions import outline
from conftest import ROOT, run_cli, without_seconds

shapely_geometry = pytest.importorskip("shapely.geometry")

OUTLINES = ROOT / "python" / "examples" / "outlines"
SQUARE = [[0.0, 0.0], [3.0, 0.0], [3.0, 3.0], [0.0, 3.0]]


def closed(ring):
    return list(ring) + [list(ring[0])]


# --- closed rings ----------------------------------------------------------------


def test_a_closed_ring_is_the_open_one_with_one_warning_wherever_a_polygon_is_read(tmp_path):
    open_problem = fcregions.Problem(SQUARE, fingers=[1, 3], friction=0.5)
    readers = {
        "list": lambda: fcregions.Problem(closed(SQUARE), fingers=[1, 3], friction=0.5),
        "array": lambda: fcregions.Problem(np.array(closed(SQUARE)), fingers=[1, 3], friction=0.5),
        "dict": lambda: fcregions.Problem.from_dict(
            {"name": "problem", "polygon": closed(SQUARE), "fingers": [1, 3], "friction": 0.5}),
    }
    path = tmp_path / "problem.json"
    path.write_text(json.dumps({"polygon": closed(SQUARE), "fingers": [1, 3], "friction": 0.5}))
    readers["file"] = lambda: fcregions.Problem.load(path)
    for how, read in readers.items():
        with pytest.warns(fcregions.ClosedRingWarning) as caught:
            p = read()
        assert len(caught) == 1, how
        prefix = f"{path}: " if how == "file" else ""
        assert str(caught[0].message) == (
            prefix + "polygon: the last vertex (4) repeats vertex 0 (a closed ring): it is dropped, leaving 4 vertices")
        assert p.to_dict() | {"name": "problem"} == open_problem.to_dict(), how
    # An object (no fingers) too; and the open ring warns of nothing.
    with pytest.warns(fcregions.ClosedRingWarning):
        assert fcregions.Problem(closed(SQUARE)) == fcregions.Problem(SQUARE)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        fcregions.Problem(SQUARE, fingers=[1, 3])
        # A last vertex merely near the first is a fifth, short edge, as before.
        near = SQUARE + [[0.0, 1e-12]]
        assert len(fcregions.Problem(near, fingers=[1, 3]).vertices) == 5


def test_the_cli_says_it_once_on_stderr_and_answers_as_for_the_open_ring(tmp_path):
    shipped = json.loads((ROOT / "problems" / "square-friction-mu0.5.json").read_text())
    ring = tmp_path / "ring.json"
    ring.write_text(json.dumps(shipped | {"polygon": closed(shipped["polygon"])}))
    plain = run_cli("solve", ROOT / "problems" / "square-friction-mu0.5.json", "--out", "-")
    done = run_cli("solve", ring, "--out", "-")
    notes = [line for line in done.stderr.splitlines() if line.startswith("note: ")]
    assert notes == [f"note: {ring}: polygon: the last vertex (4) repeats vertex 0 (a closed ring): it is dropped, "
                     "leaving 4 vertices"]
    assert without_seconds(json.loads(done.stdout)) == without_seconds(json.loads(plain.stdout))
    library = run_cli("library", ring, "--fingers", "2", "--details", "none")
    assert sum(line.startswith("note: ") for line in library.stderr.splitlines()) == 1


# --- from_contour and from_shapely --------------------------------------------------


def disk(n: int = 64):
    """shapely's disk: a regular polygon of 4 * 16 = 64 sides, a closed ring."""
    return shapely_geometry.Point(0.0, 0.0).buffer(1.0, resolution=n // 4)


def test_a_closed_ring_from_shapely_gives_the_same_problem_as_the_open_one():
    polygon = disk()
    coords = np.asarray(polygon.exterior.coords)
    assert np.array_equal(coords[0], coords[-1])  # shapely's rings are closed
    kwargs = dict(fingers=[0, 32], friction=0.3, tolerance=1e-3)
    from_shapely = fcregions.Problem.from_shapely(polygon, **kwargs)
    assert from_shapely == fcregions.Problem.from_contour(coords[:-1], **kwargs)
    assert from_shapely == fcregions.Problem.from_contour(coords, **kwargs)
    assert from_shapely == fcregions.Problem.from_contour(coords[::-1], **kwargs)  # clockwise in, the same out
    # The regular 64-gon's vertices are at distance 1 from the centre, its
    # sides' midpoints at cos(pi / 64) = 0.9988: no vertex is within 1e-3 of
    # the chord of its neighbours (1 - cos(2 pi / 64) = 0.0048), none goes.
    assert len(from_shapely.vertices) == 64
    assert from_shapely.meta["outline"]["tolerance"] == 1e-3
    # The centroid: the centre, by the polygon's symmetry.
    assert np.allclose(from_shapely.center_of_mass, [0.0, 0.0], atol=1e-15)
    assert fcregions.solve(from_shapely).status == "found"


def test_holes_are_mass_not_edges():
    outer = shapely_geometry.box(0.0, 0.0, 4.0, 2.0)
    holed = shapely_geometry.Polygon(outer.exterior.coords, [[(2.5, 0.5), (3.5, 0.5), (3.5, 1.5), (2.5, 1.5)]])
    p = fcregions.Problem.from_shapely(holed)
    assert len(p.vertices) == 4
    # Area 8 at x = 2 less area 1 at x = 3: (16 - 3) / 7.
    assert np.allclose(p.center_of_mass, [13 / 7, 1.0], rtol=0, atol=1e-12)


# --- the importer on the shipped files ------------------------------------------------


def import_outline(tmp_path, *args):
    out = tmp_path / "imported.json"
    assert outline.main([*map(str, args), "--out", str(out)]) == 0
    return json.loads(out.read_text())


def densified(ring: np.ndarray, step: float) -> np.ndarray:
    """Points along the closed outline through `ring`, at most `step` apart."""
    points = []
    for a, b in zip(ring, np.roll(ring, -1, axis=0)):
        k = max(1, math.ceil(np.hypot(*(b - a)) / step))
        points.extend(a + (b - a) * t for t in np.arange(k) / k)
    return np.array(points)


def distances_to_outline(points: np.ndarray, ring: np.ndarray) -> np.ndarray:
    """Each point's distance to the closed outline through `ring`: the
    nearest of its edges, each point projected onto each edge (numpy)."""
    a, b = ring, np.roll(ring, -1, axis=0)
    d = b - a
    rel = points[:, None, :] - a[None, :, :]
    t = np.clip(np.sum(rel * d, axis=2) / np.sum(d * d, axis=1), 0.0, 1.0)
    return np.min(np.linalg.norm(rel - t[:, :, None] * d, axis=2), axis=1)


def hausdorff_below(input_ring: np.ndarray, simple: np.ndarray, tolerance: float) -> float:
    """The Hausdorff distance between the two closed outlines, measured
    apart from the importer's bound: GEOS's (vertices to the other outline,
    both ways), and every point of each outline, sampled at tolerance / 5,
    to the other outline. Each is at most the true distance, so all must be
    within the tolerance; returns the largest."""
    # Closed LineStrings: GEOS 3.11 measures LinearRings of opposite
    # orientations 80 apart where their lines are 0.48 apart.
    a = shapely_geometry.LineString(np.vstack([input_ring, input_ring[:1]]))
    b = shapely_geometry.LineString(np.vstack([simple, simple[:1]]))
    step = tolerance / 5
    sampled = max(distances_to_outline(densified(input_ring, step), simple).max(),
                  distances_to_outline(densified(simple, step), input_ring).max())
    return max(a.hausdorff_distance(b), sampled)


@pytest.mark.parametrize("name, tolerance, fingers", [("pill.svg", 0.5, "10,22"), ("pebble.png", 1.0, "6,13")])
def test_the_shipped_outlines_import_within_their_tolerance_and_solve(tmp_path, name, tolerance, fingers):
    source = OUTLINES / name
    d = import_outline(tmp_path, source, "--tolerance", tolerance, "--fingers", fingers, "--friction", 0.5)
    record = d["meta"]["outline"]
    assert record["tolerance"] == tolerance and record["source"] == name
    assert record["vertices"] == len(d["polygon"]) < record["input_vertices"]
    # The input outline, read again and oriented as the importer orients it.
    if name.endswith(".svg"):
        points, _ = outline.read_svg(str(source), tolerance)
        points[:, 1] = -points[:, 1]
    else:
        points, _ = outline.read_image(str(source))
    ring = outline.open_ring(points)
    simple = np.array(d["polygon"])
    assert outline.signed_area(simple) > 0  # counter-clockwise, y up
    measured = hausdorff_below(ring, simple, tolerance)
    assert measured <= record["max_deviation"] * (1 + 1e-12) + 1e-12  # the bound holds
    assert record["max_deviation"] <= tolerance
    # A problem file by the schema too (the loader has read it back already).
    jsonschema = pytest.importorskip("jsonschema")
    jsonschema.Draft202012Validator(json.loads((ROOT / "schema" / "problem.schema.json").read_text())).validate(d)
    # The fingers are on the written polygon's edges; the problem solves.
    result = fcregions.solve(fcregions.Problem.from_dict(d))
    assert result.status == "found" and result.certified


def test_the_svg_flips_and_the_image_keeps_its_top_up(tmp_path):
    from PIL import Image

    # The pill's path spans x 10..110, y 10..60 after its viewBox (the
    # viewport shifts by (60, 35)); flipped: y -60..-10, centred at (60, -35).
    # The simplified outline's vertices are input vertices, so its extremes
    # are within the tolerance inside the input's.
    pill = import_outline(tmp_path, OUTLINES / "pill.svg", "--tolerance", 0.5)
    xy = np.array(pill["polygon"])
    lo, hi = xy.min(axis=0), xy.max(axis=0)
    assert np.all((lo >= [10, -60]) & (lo <= [10.5, -59.5]) & (hi <= [110, -10]) & (hi >= [109.5, -10.5])), (lo, hi)
    assert np.allclose(pill["center_of_mass"], [60, -35], atol=1e-9)  # the pill's symmetry
    assert "fingers" not in pill  # no fingers: an object file
    # A blob in the image's top-left corner: small x, large y, in pixels times the scale.
    mask = np.zeros((40, 60), dtype=bool)
    mask[2:12, 3:20] = True
    Image.fromarray(mask).convert("1").save(tmp_path / "corner.png")
    corner = import_outline(tmp_path, tmp_path / "corner.png", "--scale", 0.1)
    c = np.array(corner["center_of_mass"])
    # Rows 2..11 are y = 39 - row = 37..28 (centre 32.5), columns 3..19 centre 11: times 0.1.
    assert np.allclose(c, [1.1, 3.25], atol=1e-9)
    assert corner["meta"]["outline"]["tolerance"] == pytest.approx(0.1)  # one pixel by default
    # Points as JSON, a closed ring clockwise: read counter-clockwise from the same first point, not flipped.
    (tmp_path / "ring.json").write_text(json.dumps({"points": closed([[0, 0], [0, 2], [1, 2], [1, 0]])}))
    ring = import_outline(tmp_path, tmp_path / "ring.json", "--tolerance", 0)
    assert ring["polygon"] == [[0, 0], [1, 0], [1, 2], [0, 2]] and ring["center_of_mass"] == [0.5, 1.0]


def test_the_module_runs_as_a_command(tmp_path):
    out = tmp_path / "pill.json"
    done = subprocess.run([sys.executable, "-m", "fcregions.outline", str(OUTLINES / "pill.svg"), "--out", str(out)],
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert done.stderr.startswith(f"outline: {out}: ")  # and nothing before it (no runpy warning)
    assert run_cli("library", out, "--fingers", "2", "--friction", "0.5", "--details", "none").returncode == 0


def test_the_pebble_example_runs_as_the_readme_says(tmp_path, capsys, monkeypatch):
    import matplotlib

    matplotlib.use("Agg")
    monkeypatch.chdir(ROOT)
    monkeypatch.setattr(sys, "argv", ["pebble.py", str(tmp_path / "pebble.png")])
    runpy.run_path(str(ROOT / "python" / "examples" / "pebble.py"), run_name="__main__")
    printed = capsys.readouterr().out.splitlines()
    # The README's numbers: 15 vertices from 216, edges 6 and 13 best, regions 2.0259 long.
    assert printed[0].startswith("15 vertices from 216 - within 0.0779")
    assert printed[1] == "[6, 13] found 2.0259"
    assert (tmp_path / "pebble.png").stat().st_size > 10000


# --- bad input ------------------------------------------------------------------------


def bad(tmp_path, capsys, *args):
    """The importer's exit status and stderr lines on bad input; nothing written."""
    out = tmp_path / "never.json"
    status = outline.main([*map(str, args), "--out", str(out)])
    assert not out.exists()
    return status, capsys.readouterr().err.splitlines()


def test_bad_input_is_one_line_naming_the_file_and_the_cause(tmp_path, capsys):
    from PIL import Image

    Image.fromarray(np.zeros((8, 8), dtype=bool)).convert("1").save(tmp_path / "black.png")
    (tmp_path / "open.svg").write_text('<svg xmlns="http://www.w3.org/2000/svg"><path d="M 0,0 L 10,0 L 10,10"/></svg>')
    # A square with a bump out of its bottom side and a spike from its top
    # down past the bump's base: Douglas-Peucker at 0.9 drops the bump (0.8
    # from its chord), and the chord crosses the spike.
    spike = [(0, 0), (4, 0), (5, -0.8), (6, 0), (10, 0), (10, 10), (5.2, 10), (5, -0.4), (4.8, 10), (0, 10)]
    (tmp_path / "spike.csv").write_text("x,y\n" + "".join(f"{x},{y}\n" for x, y in spike))
    cases = [
        (tmp_path / "black.png", [], "has no contour: no pixel is brighter than the threshold 0.5"),
        (tmp_path / "open.svg", [], "has no closed path"),
        (tmp_path / "spike.csv", ["--tolerance", "0.9"], "tolerance 0.9 breaks simplicity"),
        (tmp_path / "missing.png", [], "cannot be read"),
    ]
    for path, extra, cause in cases:
        status, lines = bad(tmp_path, capsys, path, *extra)
        assert status == 2 and len(lines) == 1, (path, lines)
        assert lines[0].startswith(f"error: {path}: ") and cause in lines[0], lines
    # The same spike at 0.5 keeps the bump and is a valid object.
    assert len(import_outline(tmp_path, tmp_path / "spike.csv", "--tolerance", 0.5)["polygon"]) == 10
    with pytest.raises(fcregions.InputError, match="breaks simplicity"):
        fcregions.Problem.from_contour(spike, tolerance=0.9)
