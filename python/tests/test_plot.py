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
