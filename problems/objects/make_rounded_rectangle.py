#!/usr/bin/python3
"""Writes a rounded rectangle object file (no fingers) for `library --faces`
(docs/library.md, "Faces"):

    /usr/bin/python3 problems/objects/make_rounded_rectangle.py K OUT.json

A 4 x 2 rectangle whose corners are quarter circles of radius 0.5, each
sampled by K edges (K + 1 points at angles 90 / K degrees apart, from the
corner's first tangent point to its last), counter-clockwise from the upper
right corner; the four flat sides are one edge each, so 4 K + 4 edges.
Friction 0.3, min_gap 0.01, the centre of mass at the centre (the outline is
symmetric about both axes). Coordinates are rounded to 15 decimals, as
bench/make_star_object.py rounds them.

The shipped file is `rounded-rectangle.json` (K = 16); the C++ test
(tests/test_library_faces.cpp) builds the same outline with fewer corner
edges in its own code.
"""

import json
import math
import sys

k, out = int(sys.argv[1]), sys.argv[2]
assert k >= 1
half_w, half_h, r = 2.0, 1.0, 0.5
# Corner centres, each with the angle its arc starts at, counter-clockwise.
corners = [(half_w - r, half_h - r, 0), (-(half_w - r), half_h - r, 90),
           (-(half_w - r), -(half_h - r), 180), (half_w - r, -(half_h - r), 270)]
poly = []
for cx, cy, start in corners:
    for j in range(k + 1):
        t = math.radians(start + 90.0 * j / k)
        poly.append([round(cx + r * math.cos(t), 15) + 0.0, round(cy + r * math.sin(t), 15) + 0.0])
name = "rounded-rectangle" if k == 16 else f"rounded-rectangle-{k}"
note = (f"problems/objects/make_rounded_rectangle.py {k}: a 4 x 2 rectangle, corners quarter circles of radius 0.5 "
        f"of {k} edges each, flat sides of one edge")
points = ",\n".join("    " + json.dumps(p) for p in poly)
with open(out, "w") as f:
    f.write(f'{{\n  "name": {json.dumps(name)},\n  "note": {json.dumps(note)},\n  "polygon": [\n{points}\n  ],\n'
            f'  "center_of_mass": [0.0, 0.0],\n  "friction": 0.3,\n  "min_gap": 0.01\n}}\n')
