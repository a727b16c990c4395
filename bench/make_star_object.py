#!/usr/bin/python3
"""Writes a star-shaped object file (no fingers) for the library scale
benchmark (bench/bench_library_scale.sh):

    /usr/bin/python3 bench/make_star_object.py N OUT.json

N vertices (N even) on circles of radius 1 and 0.7 in turn, counter-clockwise,
so N edges, every one facing a little away from the centre; friction 0.3,
min_gap 0.01, centre of mass at the centre (the polygon is symmetric under
rotation by 4 pi / N).
"""

import json
import math
import sys

n, out = int(sys.argv[1]), sys.argv[2]
assert n >= 4 and n % 2 == 0
poly = [[round((1.0 if k % 2 == 0 else 0.7) * f(2 * math.pi * k / n), 15) + 0.0 for f in (math.cos, math.sin)]
        for k in range(n)]
json.dump({"name": f"star-{n}gon", "note": "bench/make_star_object.py", "polygon": poly,
           "center_of_mass": [0.0, 0.0], "friction": 0.3, "min_gap": 0.01}, open(out, "w"), indent=1)
