"""fcregions.solve and Result: every method on every shipped problem equals
the CLI's result file, field by field."""

import concurrent.futures
import json
import math
import os
import re
import subprocess
import sys
import threading

import numpy as np
import pytest

import fcregions
from conftest import PROBLEM_FILES, ROOT, cli_path, cli_results, run_cli, without_seconds

STANDARD_FIELDS = {"problem", "method", "status", "reason", "refusal", "quality", "bounds", "threshold", "min_length",
                   "regions", "certified", "seconds"}


@pytest.mark.parametrize("path", PROBLEM_FILES, ids=lambda p: p.stem)
def test_every_method_equals_the_cli(tmp_path, path):
    expected = cli_results(path, tmp_path)
    assert [r["method"] for r in expected] == list(fcregions.METHODS)
    problem = fcregions.Problem.load(path)
    for method, cli in zip(fcregions.METHODS, expected):
        result = fcregions.solve(problem, method)
        assert without_seconds(result.to_dict()) == without_seconds(cli), method
        assert_fields_match_the_file(result, result.to_dict())


def assert_fields_match_the_file(result, d):
    assert (result.problem, result.method, result.status) == (d["problem"], d["method"], d["status"])
    assert result.min_length == d["min_length"]
    assert result.certified == d["certified"] and result.seconds == d["seconds"]
    assert result.reason == d.get("reason", "")
    assert result.refusal == d.get("refusal")
    assert result.quality == d.get("quality")
    assert result.bounds == d.get("bounds")
    assert result.threshold == d.get("threshold")
    assert result.regions.shape == (len(d["regions"]), 2) and result.regions.dtype == np.float64
    assert result.regions.tolist() == [r["s"] for r in d["regions"]]
    assert result.edges.tolist() == [r["edge"] for r in d["regions"]]
    assert [r["finger"] for r in d["regions"]] == list(range(len(d["regions"])))
    assert result.details == {k: v for k, v in d.items() if k not in STANDARD_FIELDS}
    assert json.loads(result.to_json()) == d


def test_all_methods_and_the_result_file(tmp_path):
    path = ROOT / "problems" / "global-triangle-three-friction.json"
    out = tmp_path / "python.json"
    results = fcregions.solve(path, "all", out=out)
    assert [r.method for r in results] == list(fcregions.METHODS)
    written = json.loads(out.read_text())
    assert written == [r.to_dict() for r in results]  # seconds included: the same results
    assert [without_seconds(r) for r in written] == [without_seconds(r) for r in cli_results(path, tmp_path)]
    cli_file = tmp_path / (path.stem + "-result.json")  # written by cli_results
    assert mask_seconds(out.read_text()) == mask_seconds(cli_file.read_text())

    single = tmp_path / "one.json"
    result = fcregions.solve(path, "lp", out=single)
    assert single.read_text() == result.to_json(indent=2) + "\n"
    assert not any(p.name.endswith(".tmp") for p in tmp_path.iterdir())


def test_min_quality_equals_the_cli(tmp_path):
    path = ROOT / "problems" / "square-pinwheel.json"
    out = tmp_path / "q.json"
    run_cli("solve", path, "--method", "all", "--min-quality", "0.1", "--out", out)
    cli = json.loads(out.read_text())
    results = fcregions.solve(path, "all", min_quality=0.1)
    assert [without_seconds(r.to_dict()) for r in results] == [without_seconds(r) for r in cli]
    for result, d in zip(results, cli):
        assert_fields_match_the_file(result, {**d, "seconds": result.seconds})
        assert result.threshold["min_quality"] == 0.1 and result.quality["epsilon"] >= 0.1
    assert results[-1].bounds["upper_is"] == "proven"
    assert fcregions.Problem.load(path).min_quality is None
    with pytest.raises(fcregions.InputError) as e:
        fcregions.solve(path, min_quality=-1)
    assert e.value.field == "min_quality"


def mask_seconds(text):
    masked, count = re.subn(r'"seconds": [-+.eE0-9]+', '"seconds": _', text)
    assert count > 0
    return masked


def test_the_quick_start_command():
    done = subprocess.run(
        [sys.executable, "-c",
         "import fcregions; print(fcregions.solve('problems/square-friction-mu0.5.json').min_length)"],
        cwd=ROOT, capture_output=True, text=True, timeout=60, env=os.environ)
    assert done.returncode == 0, done.stderr
    # min(mu, 1) w with mu = 0.5, w = 3: the README shows this line's output.
    assert done.stdout == "1.5\n"


def test_status_none_has_a_reason_and_no_regions():
    path = ROOT / "problems" / "workspace-misses-edge.json"
    result = fcregions.solve(path)
    assert result.status == "none" and result.reason and result.min_length == 0
    assert result.regions.shape == (0, 2) and result.edges.shape == (0,)


def test_bad_method_and_bad_arguments(square_file):
    with pytest.raises(fcregions.InputError) as e:
        fcregions.solve(square_file, "simplex")
    assert str(e.value) == "method: 'simplex' is not one of heuristic, optimize, lp, global, all"
    assert e.value.field == "method"
    with pytest.raises(TypeError):
        fcregions.solve(square_file, svg="figure.svg")
    with pytest.raises(TypeError):
        fcregions.solve(42)


def test_too_large_problems_are_refused_with_the_count():
    n = 64  # friction fingers: 128 primitive forces
    angles = np.linspace(0, 2 * np.pi, n, endpoint=False)
    problem = fcregions.Problem(np.column_stack([np.cos(angles), np.sin(angles)]), fingers=list(range(n)), friction=0.5)
    result = fcregions.solve(problem, "lp")
    assert result.status == "refused" and "subspace" in result.reason
    # lp visits up to 2 C(P, 4) subspaces, once per finger order (one here).
    assert result.refusal == {"count": "subspace_visits", "value": 2 * math.comb(2 * n, 4), "limit": 3e5}
    assert result.to_dict()["refusal"] == result.refusal and result.regions.shape == (0, 2)
    assert fcregions.solve(problem, "global").status == "found"


def test_threads_share_a_problem():
    problem = fcregions.Problem.load(ROOT / "problems" / "regular-12gon.json")
    expected = [without_seconds(fcregions.solve(problem, m).to_dict()) for m in fcregions.METHODS * 3]
    with concurrent.futures.ThreadPoolExecutor(4) as pool:
        got = list(pool.map(lambda m: without_seconds(fcregions.solve(problem, m).to_dict()), fcregions.METHODS * 3))
    assert got == expected


def test_threads_free_their_solver_memory():
    # GLPK keeps an environment per thread (lp solves use it): about 5 KiB
    # that the thread must free before it ends. 2000 threads that each
    # solve once must not keep 2000 of them.
    problem = fcregions.Problem.load(ROOT / "problems" / "global-triangle-three-friction.json")

    def resident_kib():
        with open("/proc/self/statm") as f:
            return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") // 1024

    def solve_in_threads(count):
        for _ in range(count):
            t = threading.Thread(target=fcregions.solve, args=(problem, "lp"))
            t.start()
            t.join()

    solve_in_threads(200)  # warm-up: allocator arenas, caches
    before = resident_kib()
    solve_in_threads(2000)
    assert resident_kib() - before < 2000 * 5 / 4, "threads keep their solver environments"


def test_the_result_file_is_refused_where_something_else_than_a_regular_file_is(tmp_path):
    """As the CLI: a symbolic link (as /dev/stdout is), a FIFO or a folder is
    not replaced, in the CLI's words; nothing is written, no temporary left."""
    path = ROOT / "problems" / "fig5a-quadrilateral.json"
    target = tmp_path / "target.json"
    target.write_text("target\n")
    (tmp_path / "link.json").symlink_to(target)
    (tmp_path / "stdout").symlink_to("/dev/null")
    os.mkfifo(tmp_path / "fifo")
    (tmp_path / "folder").mkdir()
    before = sorted(p.name for p in tmp_path.iterdir())
    for name, kind in [("link.json", "a symbolic link"), ("stdout", "a symbolic link"), ("fifo", "a FIFO"),
                       ("folder", "a folder")]:
        out = tmp_path / name
        refusal = f"{out}: is not a regular file (it is {kind}); it is not replaced"
        with pytest.raises(fcregions.InputError) as e:
            fcregions.solve(path, "lp", out=out)
        assert str(e.value) == refusal and e.value.field == ""
        done = subprocess.run([cli_path(), "solve", str(path), "--method", "lp", "--out", str(out)],
                              capture_output=True, text=True)
        assert (done.returncode, done.stderr) == (2, f"error: {refusal}\n")
    assert sorted(p.name for p in tmp_path.iterdir()) == before
    assert target.read_text() == "target\n" and os.readlink(tmp_path / "stdout") == "/dev/null"
    with pytest.raises(fcregions.InputError, match="missing/out.json: cannot be written: No such file or directory"):
        fcregions.solve(path, "lp", out=tmp_path / "missing" / "out.json")
