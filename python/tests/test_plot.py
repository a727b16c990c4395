"""fcregions.plot: draws on a matplotlib axis; matplotlib is imported only
when plotting."""

import os
import subprocess
import sys

import pytest

import fcregions
from conftest import ROOT


def test_import_does_not_load_matplotlib():
    done = subprocess.run(
        [sys.executable, "-c", "import sys, fcregions; print('matplotlib' in sys.modules)"],
        capture_output=True, text=True, timeout=60, env=os.environ)
    assert done.returncode == 0, done.stderr
    assert done.stdout == "False\n"


@pytest.mark.parametrize("name", ["global-triangle-three-friction", "workspace-misses-edge"])
def test_plot_draws_the_regions(tmp_path, name):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    problem = fcregions.Problem.load(ROOT / "problems" / f"{name}.json")
    result = fcregions.solve(problem)
    fig, ax = plt.subplots()
    assert fcregions.plot(result, problem, ax=ax) is ax
    regions = result.to_dict()["regions"]
    thick = [line for line in ax.get_lines() if line.get_linewidth() == 5]
    assert len(thick) == len(regions)
    for line, region in zip(thick, regions):  # each region from its `from` to its `to`
        assert list(zip(*line.get_data())) == [tuple(region["from"]), tuple(region["to"])]
    labels = {t.get_text() for t in ax.texts}
    assert {f"e{k}" for k in range(len(problem.vertices))} <= labels
    assert ({f"F{i}" for i in range(len(problem))} <= labels) == (result.status == "found")
    fig.savefig(tmp_path / "figure.png")
    assert (tmp_path / "figure.png").stat().st_size > 1000
    plt.close(fig)
    own = fcregions.plot(result, problem)  # a new figure's axis
    assert own.figure is not fig
    plt.close(own.figure)


def thick_lines(ax):
    return [list(zip(*line.get_data())) for line in ax.get_lines() if line.get_linewidth() == 5]


def test_plot_draws_a_library_line_and_a_result_file_dict():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    square = ROOT / "problems" / "square-friction-mu0.5.json"
    obj = fcregions._core.load_object(square)  # the object: the polygon, no fingers
    line = fcregions.library(obj, 2, friction=0.3, method="lp", top=1)[0]
    assert line["status"] == "found" and line["edges"] in ([0, 2], [1, 3]) and obj.friction == 0.5
    fig, ax = plt.subplots()
    fcregions.plot(line, obj, ax=ax)
    assert thick_lines(ax) == [[tuple(r["from"]), tuple(r["to"])] for r in line["regions"]]
    assert {"F0", "F1"} <= {t.get_text() for t in ax.texts} and "lp: found" in ax.get_title()

    def rays(line, obj):
        ax = plt.subplots()[1]
        fcregions.plot(line, obj, ax=ax)
        return [list(zip(*l.get_data())) for l in ax.get_lines() if l.get_linewidth() == 0.8]

    # The cones are the line's friction's (two rays at each end of each region), not the object's.
    at_03 = rays(line, fcregions.Problem(obj.vertices, friction=0.3))
    assert len(at_03) == 2 * 2 * 2 and rays(line, obj) == at_03 != rays(dict(line, friction=0.5), obj)

    problem = fcregions.Problem.load(square)
    result = fcregions.solve(problem, "lp")
    by_dict, by_result = plt.subplots()[1], plt.subplots()[1]
    fcregions.plot(fcregions.Result.from_dict(result.to_dict(), problem), problem, ax=by_result)
    fcregions.plot(result.to_dict(), problem, ax=by_dict)
    assert thick_lines(by_dict) == thick_lines(by_result) == [[tuple(a) for a in e] for e in result.endpoints]
    with pytest.raises(ValueError, match="is not one of this problem"):
        fcregions.plot(dict(line, edges=[0, 7]), obj)
    with pytest.raises(ValueError, match="is not one of this problem"):
        fcregions.plot(result, fcregions.Problem(problem.vertices, fingers=[0, 1, 2], friction=0.5))
    plt.close("all")


def test_a_line_result_plots_on_its_own_and_draw_makes_a_grid():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    obj = fcregions._core.load_object(ROOT / "problems" / "regular-12gon.json")
    lines = fcregions.library(obj, 2, friction=0.3, method="lp")
    result = fcregions.line_result(lines[0], obj)
    ends = [[tuple(r["from"]), tuple(r["to"])] for r in lines[0]["regions"]]
    assert thick_lines(fcregions.plot(result)) == thick_lines(fcregions.plot(result, obj)) == ends
    for drawn in (lines, [fcregions.line_result(line, obj) for line in lines[:4]]):
        figure = fcregions.draw(drawn, obj, top=4, columns=3)
        axes = figure.axes
        assert len(axes) == 6 and [ax.axison for ax in axes] == [True] * 4 + [False] * 2
        for k, (ax, line) in enumerate(zip(axes, lines[:4])):
            assert thick_lines(ax) == [[tuple(r["from"]), tuple(r["to"])] for r in line["regions"]]
            assert ax.get_title().startswith(f"#{k + 1}: edges {line['edges']}")
    with pytest.raises(ValueError, match="needs the problem"):
        fcregions.plot(lines[0])
    plt.close("all")


def test_the_library_grid_example_runs(tmp_path):
    figure = tmp_path / "grid.png"
    done = subprocess.run([sys.executable, ROOT / "python" / "examples" / "library_grid.py", figure],
                          capture_output=True, text=True, timeout=120, env=dict(os.environ, MPLBACKEND="Agg"))
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("56 assignments; best: [") and figure.stat().st_size > 10000


def test_the_example_runs_and_is_the_one_in_the_docs(tmp_path):
    example = ROOT / "python" / "examples" / "square.py"
    docs = (ROOT / "docs" / "python.md").read_text()
    block = docs.split("<!-- python/examples/square.py -->\n```python\n", 1)[1].split("```\n", 1)[0]
    assert block == example.read_text()
    figure = tmp_path / "square.png"
    done = subprocess.run([sys.executable, example, figure], capture_output=True, text=True, timeout=120,
                          env=dict(os.environ, MPLBACKEND="Agg"))
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("found 1.") and figure.stat().st_size > 10000


def test_plot_draws_regions_on_faces_along_the_boundary():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rounded = ROOT / "problems" / "objects" / "rounded-rectangle.json"
    best = fcregions.library(rounded, 2, jobs=1, faces=10)[0]
    ax = fcregions.plot(best, fcregions._core.load_object(rounded))
    thick = [line for line in ax.get_lines() if line.get_linewidth() == 5]
    # Through both ends of every piece: a region across k vertices is k + 1 pieces.
    assert [len(line.get_xydata()) for line in thick] == [2 * len(r.get("pieces", [0])) for r in best["regions"]]
    assert any(len(r.get("pieces", [])) > 1 for r in best["regions"])
    for line, region in zip(thick, best["regions"]):
        assert tuple(line.get_xydata()[0]) == tuple(region["from"]) and tuple(line.get_xydata()[-1]) == tuple(region["to"])
    plt.close(ax.figure)
