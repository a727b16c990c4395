#!/usr/bin/python3
"""Writes the benchmark instances to problems/bench/ (seeded: every run writes
the same files).

    /usr/bin/python3 bench/make_instances.py [OUT_DIR]

Families (N fingers; N = 4, 8, 12, 16, 32, 64 unless said), each chosen so
that force closure binds: the optimum is shorter than 0.9 times every
finger's allowed interval, so the methods have something to solve (every
benchmark asserts it, bench/bench_instances.hpp):

  alternate-mu<mu>-N<N>  regular 2N-gon of circumradius 1, a finger on every
      other edge (0, 2, ..., 2N - 2), centre of mass at the centre. At the
      corner where every finger sits at the same end of its edge, every
      force of every friction cone has a torque of one sign when
      tan(pi / 2N) > mu (the half edge over the apothem exceeds the cone's
      half angle), so no pure torque of the other sign exists and the whole
      edges are not independent. That holds for every N at mu = 0, for
      N <= 12 at mu = 0.1 and N <= 5 at mu = 0.3: mu = 0.1 is written for
      N = 3, 4, 8, 12 and mu = 0.3 for N = 3, 4.
  nearregular-mu0.01-N<N>  N points on the unit circle at angles jittered by
      up to JITTER of the spacing (distinct edge lengths), a finger per edge,
      mu = 0.01, centre of mass at the area centroid. (Jittered radii would
      tilt the short edges of large N so far that their torques keep one
      sign and nothing binds.)
  star-mu0.02-N<N>  a star-shaped polygon that is not convex: N/2 edges
      facing the centre (apothem 1, each covering FILL of its sector, a
      finger each) between notches (a vertex at radius NOTCH); every other
      notch carries two fingers on its first edge, min_gap = GAP times that
      edge's length apart; mu = 0.02, centre of mass at the centre.

And two instances that are not benchmarks of binding:

  easy-alternate-mu0.1-N64  the 128-gon with 64 fingers on alternate edges at
      mu = 0.1, where the whole edges are independent (tan(pi / 128) < 0.1):
      the answer needs one two-corner test.
  object-24gon  a regular 24-gon object file (no fingers) with mu = 0.3, for
      the grasp library of 4 fingers.
"""

import json
import math
import pathlib
import random
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
SIZES = [4, 8, 12, 16, 32, 64]
SEED = 14
JITTER = 0.1
FILL = 0.4
NOTCH = 0.3
GAP = 0.1


def regular(n, radius=1.0, phase=0.0):
    return [[radius * math.cos(phase + 2 * math.pi * k / n), radius * math.sin(phase + 2 * math.pi * k / n)]
            for k in range(n)]


def centroid(poly):
    a = cx = cy = 0.0
    for (x0, y0), (x1, y1) in zip(poly, poly[1:] + poly[:1]):
        c = x0 * y1 - x1 * y0
        a += c
        cx += (x0 + x1) * c
        cy += (y0 + y1) * c
    return [cx / (3 * a), cy / (3 * a)]


def problem(name, note, poly, mu, edges, com=None, min_gap=0.0):
    p = {"name": name, "note": note, "polygon": [[round(x, 15) + 0.0, round(y, 15) + 0.0] for x, y in poly],
         "center_of_mass": [round(c, 15) for c in (com if com is not None else centroid(poly))], "friction": mu,
         "fingers": [{"edge": e} for e in edges]}
    if min_gap:
        p["min_gap"] = min_gap
    return p


def alternate(n, mu):
    return problem(f"alternate-mu{mu:g}-N{n}",
                   f"regular {2 * n}-gon, fingers on alternate edges, mu = {mu:g} (bench/make_instances.py)",
                   regular(2 * n), mu, range(0, 2 * n, 2), com=[0, 0])


def near_regular(n, rng):
    angles = [2 * math.pi * (k + rng.uniform(-JITTER, JITTER)) / n for k in range(n)]
    poly = [[math.cos(a), math.sin(a)] for a in angles]
    return problem(f"nearregular-mu0.01-N{n}",
                   f"{n}-gon, jittered angles and radii, a finger per edge, mu = 0.01 (bench/make_instances.py, "
                   f"seed {SEED})", poly, 0.01, range(n))


def star(n, mu):
    # n/2 edges facing the centre at apothem 1, each covering FILL of its
    # sector, with a finger each; between consecutive ones a notch (a vertex
    # at radius NOTCH), whose two slanted edges keep the polygon star-shaped
    # about the centre but not convex. Every other notch carries two fingers
    # on its first edge, min_gap apart.
    facing = n // 2
    sector = 2 * math.pi / facing
    half = FILL * sector / 2
    poly, edges = [], []
    for k in range(facing):
        centre = k * sector
        for a in (centre - half, centre + half):
            poly.append([math.cos(a) / math.cos(half), math.sin(a) / math.cos(half)])
        edges.append(len(poly) - 2)
        if k % 2 == 0:
            edges += [len(poly) - 1] * 2
        a = centre + sector / 2
        poly.append([NOTCH * math.cos(a), NOTCH * math.sin(a)])
    gap = GAP * math.dist(poly[1], poly[2])
    return problem(f"star-mu{mu:g}-N{n}",
                   f"star-shaped polygon, {facing} edges facing the centre between notches, a finger on each and "
                   f"two on the first edge of every other notch, min_gap {gap:.3g}, mu = {mu:g} "
                   "(bench/make_instances.py)", poly, mu, edges, com=[0, 0], min_gap=round(gap, 12))


def instances():
    rng = random.Random(SEED)
    out = []
    for mu, sizes in ((0.0, SIZES), (0.1, [3, 4, 8, 12]), (0.3, [3, 4])):
        out += [alternate(n, mu) for n in sizes]
    out += [near_regular(n, rng) for n in SIZES]
    out += [star(n, 0.02) for n in SIZES]
    easy = alternate(64, 0.1)
    easy["name"] = "easy-alternate-mu0.1-N64"
    easy["note"] = "whole edges independent (tan(pi / 128) < mu): not binding (bench/make_instances.py)"
    out.append(easy)
    obj = problem("object-24gon", "regular 24-gon object for the grasp library (bench/make_instances.py)",
                  regular(24), 0.3, [], com=[0, 0])
    del obj["fingers"]
    out.append(obj)
    return out


def dump(p):
    """The problem as JSON, one key per line and one vertex or finger per line."""
    def value(v):
        if isinstance(v, list) and v and isinstance(v[0], (list, dict)):
            return "[\n    " + ",\n    ".join(json.dumps(x) for x in v) + "\n  ]"
        return json.dumps(v)
    return "{\n" + ",\n".join(f"  {json.dumps(k)}: {value(v)}" for k, v in p.items()) + "\n}\n"


def main():
    out_dir = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "problems" / "bench"
    out_dir.mkdir(parents=True, exist_ok=True)
    for p in instances():
        (out_dir / (p["name"] + ".json")).write_text(dump(p))


if __name__ == "__main__":
    main()
