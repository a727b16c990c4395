"""Threads: every call that runs C++ for long releases the GIL (python/*.cpp),
so threads run it at once; what they compute must not depend on that. The
calls here run on 4 threads at once, 5 per thread, and each must give
exactly what the same call gives alone (the JSON of the results, to the last
bit: the files write the shortest text that reads back as the same double),
all but `seconds`, which is a timing. GLPK (lp, heuristic, global's LPs)
keeps its state per thread (glp_config("TLS")), NLopt (optimize) in the
objects each solve makes; see docs/python.md, "Threads"."""

import concurrent.futures

import numpy as np
import pytest

import fcregions
from conftest import ROOT, run_cli

THREADS, ROUNDS = 4, 5
PROBLEMS = [fcregions.Problem.load(ROOT / "problems" / f"{name}.json")
            for name in ["global-triangle-three-friction", "fig5a-quadrilateral", "square-friction-workspace",
                         "hand-three-fingers-l-shape", "regular-12gon"]]


def timeless(value):
    """`value` without its `seconds`, at any depth (the trade-off's results have them)."""
    if isinstance(value, dict):
        return {k: timeless(v) for k, v in value.items() if k != "seconds"}
    if isinstance(value, list):
        return [timeless(v) for v in value]
    return value


def same_as_alone(call, kinds, key=lambda x: x, calls=THREADS * ROUNDS):
    """call(k) for k < calls, on THREADS threads at once, equals call(k) made
    alone; call(k) depends on k % kinds only."""
    with concurrent.futures.ThreadPoolExecutor(THREADS) as pool:
        together = list(pool.map(call, range(calls)))
    alone = [key(call(k)) for k in range(kinds)]
    for k, got in enumerate(together):
        assert key(got) == alone[k % kinds], k


@pytest.mark.parametrize("method", fcregions.METHODS)
def test_solves_on_threads_equal_solves_alone(method):
    same_as_alone(lambda k: fcregions.solve(PROBLEMS[k % len(PROBLEMS)], method), len(PROBLEMS),
                  key=lambda r: timeless(r.to_dict()))


def test_grasp_tests_on_threads_equal_tests_alone():
    problem = PROBLEMS[1]
    rng = np.random.default_rng(29)
    grasps = [rng.uniform(0, 1, (500, len(problem))) * problem.edge_lengths[problem.finger_edges]
              for _ in range(THREADS)]
    same_as_alone(lambda k: fcregions.fc_many(problem, grasps[k % THREADS]), THREADS,
                  key=lambda vm: (vm[0].tobytes(), vm[1].tobytes()))
    same_as_alone(lambda k: fcregions.fc(problem, grasps[k % THREADS][0]), THREADS)


def test_libraries_tradeoffs_and_queries_on_threads_equal_them_alone(tmp_path):
    square = ROOT / "problems" / "square-friction-mu0.5.json"
    # library() on 1 job: its threads are these; lp and global (GLPK), optimize (NLopt).
    methods = ["lp", "global", "optimize", "heuristic"]
    same_as_alone(lambda k: fcregions.library(square, 2, method=methods[k % 4], jobs=1), 4,
                  key=timeless)
    same_as_alone(lambda k: fcregions.tradeoff(PROBLEMS[k % 2], points=3, method="lp"), 2,
                  key=timeless, calls=THREADS)
    library = tmp_path / "square.sqlite"
    run_cli("library", square, "--fingers", "3", "--method", "lp", "--out", library)
    same_as_alone(lambda k: fcregions.query(library, edges=[k % 4], top=5), 4)
