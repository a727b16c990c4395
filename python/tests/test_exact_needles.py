"""Force closure of regions on needles, checked in exact rational arithmetic.

On a needle (a polygon stretched by K along one axis, every edge within
about 1/K rad of it) all force directions are nearly collinear and the
library's floating-point certificates work at the edge of their precision.
This test checks the regions of every method there with an independent,
exact test: frictionless contact wrenches are rational in the polygon's
(binary, hence rational) coordinates when the normals are left unnormalised
(a positive factor per wrench does not change force closure), and a set of
rational wrenches positively spans R^3 iff it has rank 3 and no plane through
two independent wrenches w_a, w_b has all of them on one closed side (the
normals of the facets of a pointed cone are such cross products w_a x w_b).
"""

from __future__ import annotations

import itertools
import json
import math
from fractions import Fraction

import numpy as np
import pytest

import fcregions
from conftest import ROOT

NEEDLE = ROOT / "tests" / "fuzz" / "regressions" / "lp-certificate-needle-quadrilateral.json"
# Grasps are taken this fraction of each region's length inside its ends: the
# ends are critical grasps, computed in floating point, so they may lie on
# either side of the exact critical set.
INSET = Fraction(1, 10**6)


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def is_force_closure(wrenches) -> bool:
    triples = itertools.combinations(wrenches, 3)
    if not any(dot(cross(a, b), c) != 0 for a, b, c in triples):
        return False
    for a, b in itertools.combinations(wrenches, 2):
        normal = cross(a, b)
        if normal == (0, 0, 0):
            continue
        for sign in (1, -1):
            if all(sign * dot(normal, w) <= 0 for w in wrenches):
                return False
    return True


class ExactPolygon:
    def __init__(self, vertices):
        self.v = [(Fraction(x), Fraction(y)) for x, y in vertices]
        n = len(self.v)
        area = sum(self.v[k][0] * self.v[(k + 1) % n][1] - self.v[(k + 1) % n][0] * self.v[k][1] for k in range(n))
        self.ccw = area > 0
        self.lengths = [math.dist(vertices[k], vertices[(k + 1) % n]) for k in range(n)]

    def wrench(self, edge: int, s: float | Fraction):
        """The unnormalised wrench of a frictionless contact at arc length s of
        `edge`, with s / length taken as an exact fraction of the edge."""
        a, b = self.v[edge], self.v[(edge + 1) % len(self.v)]
        d = (b[0] - a[0], b[1] - a[1])
        u = Fraction(s) / Fraction(self.lengths[edge])
        p = (a[0] + u * d[0], a[1] + u * d[1])
        f = (-d[1], d[0]) if self.ccw else (d[1], -d[0])
        return (f[0], f[1], p[0] * f[1] - p[1] * f[0])


def inner_grasps(rng, regions, count):
    """Corners of the box inset by INSET (at most `count` of them, at random),
    then as many uniformly random grasps of the box."""
    boxes = [(Fraction(lo), Fraction(hi)) for lo, hi in regions]
    corners = list(itertools.product((0, 1), repeat=len(boxes)))
    picked = [corners[k] for k in rng.permutation(len(corners))[:count]]
    for corner in picked:
        yield [lo + INSET * (hi - lo) if c == 0 else hi - INSET * (hi - lo) for (lo, hi), c in zip(boxes, corner)]
    for _ in range(count):
        yield [lo + Fraction(float(rng.uniform(INSET, 1 - INSET))) * (hi - lo) for lo, hi in boxes]


def stretched(rng, factor):
    """A random convex frictionless problem, 4 to 6 fingers on distinct edges
    where it has enough, with y multiplied by `factor`."""
    n = int(rng.integers(4, 9))
    angles = np.sort(rng.uniform(0, 2 * math.pi, n))
    while np.diff(np.append(angles, angles[0] + 2 * math.pi)).max() > math.pi - 0.2:
        angles = np.sort(rng.uniform(0, 2 * math.pi, n))
    vertices = np.column_stack([np.cos(angles), factor * np.sin(angles)])
    fingers = int(rng.integers(4, 7))
    edges = rng.permutation(n)[:fingers].tolist() + rng.integers(0, n, max(0, fingers - n)).tolist()
    return {"name": "needle", "polygon": vertices.tolist(), "friction": 0.0, "fingers": [{"edge": int(e)} for e in edges]}


def check_every_method(problem_dict, rng, count):
    problem = fcregions.Problem.from_dict(problem_dict)
    polygon = ExactPolygon(problem_dict["polygon"])
    found = 0
    for result in fcregions.solve(problem, "all"):
        if result.status != "found":
            continue
        assert result.certified, (result.method, json.dumps(problem_dict))
        found += 1
        for grasp in inner_grasps(rng, result.regions.tolist(), count):
            wrenches = [polygon.wrench(int(e), s) for e, s in zip(result.edges, grasp)]
            assert is_force_closure(wrenches), (result.method, [float(s) for s in grasp], json.dumps(problem_dict))
    return found


def test_the_exact_check_tells_force_closure_from_its_absence():
    # The unit square, one frictionless finger per edge (arc lengths b, r, t, l
    # counter-clockwise from (0, 0)): the forces balance only in equal pairs,
    # and the torques then cancel iff (x_b - x_t) and (y_r - y_l) have
    # opposite signs, x_b = b, x_t = 1 - t, y_r = r, y_l = 1 - l.
    square = ExactPolygon([[0, 0], [1, 0], [1, 1], [0, 1]])
    grasp = lambda b, r, t, l: [square.wrench(0, b), square.wrench(1, r), square.wrench(2, t), square.wrench(3, l)]
    assert is_force_closure(grasp(0.25, 0.75, 0.25, 0.75))  # -0.5 and +0.5
    assert not is_force_closure(grasp(0.25, 0.25, 0.25, 0.25))  # -0.5 and -0.5
    assert not is_force_closure(grasp(0.5, 0.75, 0.5, 0.75))  # 0 and +0.5: critical


def test_the_fuzzers_needle_gets_exactly_force_closure_regions():
    rng = np.random.default_rng(1)
    assert check_every_method(json.loads(NEEDLE.read_text()), rng, 64) == 4


@pytest.mark.parametrize("factor", [1e3, 1e6, 1e9])
def test_random_needles_get_exactly_force_closure_regions(factor):
    rng = np.random.default_rng(int(math.log10(factor)))
    found = sum(check_every_method(stretched(rng, factor), rng, 8) for _ in range(15))
    assert found >= 15
