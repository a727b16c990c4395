#!/usr/bin/python3
"""Benchmark of the Python package against the C++ library it calls.

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py [--quick]

Prints a markdown report on stdout:

1. The overhead of fcregions.solve over the same solve() made from C++
   (fcregions._core._time_solve, a loop of solve() calls timed in C++):
   medians of single calls, on small problems where the overhead shows.
2. fc_many against a Python loop over fc, and against a loop over
   fc_many on one row (grasps per second).
3. Threads: the same batch of solves on 1 and 2 threads (the GIL is
   released during a solve), and fc_many split over threads, with the
   load average it ran under (--threads: this section alone).

Medians of many single calls (time.perf_counter_ns around each), so a
busy machine's outliers do not move them much; ratios come from one run.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import functools
import os
import pathlib
import platform
import statistics
import sys
import time
from typing import Callable, List

import numpy as np

import fcregions

ROOT = pathlib.Path(__file__).resolve().parents[1]
PROBLEMS = ROOT / "problems"


def per_call(f: Callable[[], object], repeats: int) -> List[float]:
    """Wall time of each of `repeats` calls, in seconds (after a warm-up)."""
    for _ in range(max(1, repeats // 10)):
        f()
    times = []
    for _ in range(repeats):
        start = time.perf_counter_ns()
        f()
        times.append((time.perf_counter_ns() - start) * 1e-9)
    return times


def us(seconds: float) -> str:
    return f"{seconds * 1e6:.2f} µs"


def overhead(repeats: int) -> None:
    print("## Python `solve` over the C++ call\n")
    print("Median of single calls. C++: `solve()` timed around the call, in a loop in C++.")
    print("Python: `fcregions.solve(problem, method)` with a loaded `Problem`, and then")
    print("reading `min_length` and `regions` (a numpy array).\n")
    print("| problem | method | C++ | Python `solve` | overhead | + `min_length`, `regions` | overhead |")
    print("|---|---|---:|---:|---:|---:|---:|")
    cases = [("square-friction-mu0.5", "global"), ("global-triangle-three-friction", "global"),
             ("square-friction-mu0.5", "lp"), ("fig5a-quadrilateral", "global"), ("regular-12gon", "global")]
    for name, method in cases:
        problem = fcregions.Problem.load(PROBLEMS / f"{name}.json")
        cpp = statistics.median(fcregions._core._time_solve(problem, method, repeats))
        py = statistics.median(per_call(lambda: fcregions.solve(problem, method), repeats))

        def solve_and_read():
            r = fcregions.solve(problem, method)
            return r.min_length, r.regions

        read = statistics.median(per_call(solve_and_read, repeats))
        print(f"| `{name}` | {method} | {us(cpp)} | {us(py)} | {us(py - cpp)} | {us(read)} | {us(read - cpp)} |")
    print()


def grasps(rows: int) -> None:
    print("## `fc_many` against loops over `fc`\n")
    print(f"{rows} random grasps per problem (uniform on the fingers' edges); grasps per second.\n")
    print("| problem | fingers | `fc_many` | loop over `fc` | loop over `fc_many` of one row | `fc_many` / `fc` loop |")
    print("|---|---:|---:|---:|---:|---:|")
    rng = np.random.default_rng(1)
    for name in ["square-friction-mu0.5", "global-triangle-three-friction", "regular-12gon", "fig5a-quadrilateral"]:
        problem = fcregions.Problem.load(PROBLEMS / f"{name}.json")
        S = rng.uniform(0, 1, (rows, len(problem))) * problem.edge_lengths[problem.finger_edges]
        many = statistics.median(per_call(lambda: fcregions.fc_many(problem, S), 5)) / rows
        few = S[: max(1, rows // 20)]
        loop = statistics.median(per_call(lambda: [fcregions.fc(problem, s) for s in few], 5)) / len(few)
        rows_loop = statistics.median(
            per_call(lambda: [fcregions.fc_many(problem, s[None, :]) for s in few], 5)) / len(few)
        print(f"| `{name}` | {len(problem)} | {1 / many:,.0f} /s | {1 / loop:,.0f} /s | {1 / rows_loop:,.0f} /s "
              f"| {loop / many:.1f} |")
    print()


def side_by_side(run: Callable[[int], object], repeats: int = 5) -> dict:
    """Median wall time of run(1) and run(2) (threads), the two taken in turn,
    so that whatever else loads the machine weighs on both alike."""
    wall: dict = {1: [], 2: []}
    for n in (1, 2):
        run(n)  # warm-up
    for _ in range(repeats):
        for n in (1, 2):
            start = time.perf_counter_ns()
            run(n)
            wall[n].append((time.perf_counter_ns() - start) * 1e-9)
    return {n: statistics.median(times) for n, times in wall.items()}


def load() -> str:
    return ", ".join(f"{x:.2f}" for x in os.getloadavg())


def threads(batch: int) -> None:
    print("## Threads\n")
    print("The same work on 1 and 2 threads (`concurrent.futures.ThreadPoolExecutor`, made before the")
    print("clock starts); wall time, median of 5 runs of each, taken in turn. This machine has")
    print(f"{os.cpu_count()} cores, shared with whatever else runs: load average (1, 5, 15 min) {load()} before.\n")
    print("| work | 1 thread | 2 threads | speed-up |")
    print("|---|---:|---:|---:|")
    shipped = [fcregions.Problem.load(PROBLEMS / f"{name}.json")
               for name in ["global-triangle-three-friction", "fig5a-quadrilateral", "regular-12gon"]]
    angles = np.linspace(0, 2 * np.pi, 16, endpoint=False)
    sixteen = fcregions.Problem(np.column_stack([np.cos(angles), np.sin(angles)]), fingers=list(range(16)),
                                friction=0.3, name="16-gon")
    work = {
        f"{batch} `lp` solves (shipped problems, 3 and 4 fingers)": (shipped, "lp"),
        f"{batch} `global` solves (shipped problems)": (shipped, "global"),
        f"{batch} `global` solves (16-gon, 16 fingers, mu = 0.3)": ([sixteen], "global"),
    }
    pools = {n: concurrent.futures.ThreadPoolExecutor(n) for n in (1, 2)}
    for label, (problems, method) in work.items():
        jobs = [problems[k % len(problems)] for k in range(batch)]
        solve = functools.partial(fcregions.solve, method=method)
        wall = side_by_side(lambda n: list(pools[n].map(solve, jobs)))
        print(f"| {label} | {wall[1] * 1e3:.1f} ms | {wall[2] * 1e3:.1f} ms | {wall[1] / wall[2]:.2f} |")
    problem = shipped[2]
    S = np.random.default_rng(2).uniform(0, 1, (200_000, len(problem))) * problem.edge_lengths[problem.finger_edges]
    parts = {n: np.array_split(S, n) for n in (1, 2)}
    wall = side_by_side(lambda n: list(pools[n].map(lambda q: fcregions.fc_many(problem, q), parts[n])))
    print(f"| `fc_many` of {len(S):,} grasps, split in one part per thread | {wall[1] * 1e3:.1f} ms "
          f"| {wall[2] * 1e3:.1f} ms | {wall[1] / wall[2]:.2f} |")
    for pool in pools.values():
        pool.shutdown()
    print(f"\nLoad average after: {load()}.\n")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="fewer repetitions (a smoke test, noisy)")
    parser.add_argument("--threads", action="store_true", help="only the threads section")
    args = parser.parse_args()
    repeats, rows, batch = (200, 2000, 30) if args.quick else (3000, 20000, 300)
    if args.threads:
        threads(batch)
        return
    print("# fcregions from Python\n")
    print(f"fcregions {fcregions.__version__}, Python {platform.python_version()} ({sys.executable}), "
          f"numpy {np.__version__}, {platform.machine()}, {os.cpu_count()} cores, "
          f"{time.strftime('%Y-%m-%d')}.\n")
    overhead(repeats)
    grasps(rows)
    threads(batch)


if __name__ == "__main__":
    main()
