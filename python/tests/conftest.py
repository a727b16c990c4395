"""Shared helpers of the Python tests: the CLI they compare with, the shipped
problems, and the random problem generator.

Run by .ci/python-install (CI: --split) from outside the source tree,
without PYTHONPATH, against the package pip installed into a virtual
environment and the wheel installed into another (it says where with
FCREGIONS_INSTALLED, test_install.py checks); against a build tree, by hand:
PYTHONPATH=build/python FCREGIONS_CLI=build/fcregions /usr/bin/python3 -m pytest python/tests
(or by ctest, configured with -DFCREGIONS_PYTHON_CTEST=ON). They import
whichever fcregions the interpreter finds; only the problems come from the
source tree (ROOT, found from this file).
"""

from __future__ import annotations

import json
import math
import os
import pathlib
import subprocess
from typing import List

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
PROBLEM_FILES = sorted((ROOT / "problems").glob("*.json"))


def cli_path() -> str:
    path = os.environ.get("FCREGIONS_CLI")
    if not path or not os.access(path, os.X_OK):
        raise RuntimeError("set FCREGIONS_CLI to the fcregions command these tests compare with")
    return path


def run_cli(*args: str, check: bool = True) -> subprocess.CompletedProcess:
    """Runs the CLI; with check, fails the test on exit status 2 or 3."""
    done = subprocess.run([cli_path(), *map(str, args)], capture_output=True, text=True, timeout=120)
    if check:
        assert done.returncode in (0, 1), f"fcregions {' '.join(map(str, args))}: exit {done.returncode}\n{done.stderr}"
    return done


def without_seconds(d: dict) -> dict:
    """A result file or library line but its `seconds`, which is a timing."""
    return {k: v for k, v in d.items() if k != "seconds"}


def cli_results(problem_file: pathlib.Path, tmp_path: pathlib.Path) -> List[dict]:
    """The CLI's results of every method (solve --method all --out)."""
    out = tmp_path / (problem_file.stem + "-result.json")
    run_cli("solve", problem_file, "--method", "all", "--out", out)
    return json.loads(out.read_text())


def cli_library(object_file: pathlib.Path, *args: str) -> List[dict]:
    done = run_cli("library", object_file, *args)
    return [json.loads(line) for line in done.stdout.splitlines()]


def random_problem(rng: np.random.Generator, name: str) -> dict:
    """A random problem dict: a convex polygon (points at sorted angles on an
    ellipse, moved, turned, scaled, either orientation), 2 to 4 fingers on
    random edges (shared edges too), friction or none, and now and then
    per-finger friction, reach intervals, workspace disks and min_gap."""
    n = int(rng.integers(3, 8))
    while True:
        angles = np.sort(rng.uniform(0, 2 * math.pi, n))
        gaps = np.diff(np.append(angles, angles[0] + 2 * math.pi))
        if gaps.min() > 0.3 and gaps.max() < math.pi - 0.1:  # no near-duplicate vertices, no slivers
            break
    a, b = rng.uniform(0.5, 2.0, 2)
    turn = rng.uniform(0, 2 * math.pi)
    rotation = np.array([[math.cos(turn), -math.sin(turn)], [math.sin(turn), math.cos(turn)]])
    vertices = (np.column_stack([a * np.cos(angles), b * np.sin(angles)]) @ rotation.T) * rng.uniform(0.1, 10)
    vertices += rng.uniform(-5, 5, 2)
    if rng.random() < 0.5:
        vertices = vertices[::-1]
    lengths = np.linalg.norm(np.roll(vertices, -1, axis=0) - vertices, axis=1)

    m = int(rng.integers(2, 5))
    edges = rng.integers(0, n, m)
    fingers = []
    for e in edges:
        finger: dict = {"edge": int(e)}
        if rng.random() < 0.15:
            lo, hi = np.sort(rng.uniform(0, lengths[e], 2))
            finger["reach"] = [float(lo), float(hi)]
        if rng.random() < 0.1:
            s = rng.uniform(0, lengths[e])
            start, end = vertices[e], vertices[(e + 1) % n]
            center = start + s / lengths[e] * (end - start) + rng.normal(0, 0.1 * lengths[e], 2)
            finger["workspace"] = {"center": center.tolist(), "radius": float(rng.uniform(0.2, 0.8) * lengths[e])}
        if rng.random() < 0.1:
            finger["friction"] = float(rng.uniform(0, 1))
        fingers.append(finger)
    problem = {
        "name": name,
        "polygon": vertices.tolist(),
        "friction": 0.0 if rng.random() < 0.3 else float(rng.uniform(0.05, 1.0)),
        "fingers": fingers,
    }
    if len(set(edges.tolist())) < m and rng.random() < 0.5:
        problem["min_gap"] = float(rng.uniform(0, 0.2) * lengths.min())
    if rng.random() < 0.2:
        problem["center_of_mass"] = (vertices.mean(axis=0) + rng.normal(0, 0.05, 2) * lengths.min()).tolist()
    return problem


@pytest.fixture
def square_file() -> pathlib.Path:
    return ROOT / "problems" / "square-friction-mu0.5.json"
