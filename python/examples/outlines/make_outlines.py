"""Writes the shipped outlines of the importer's examples and tests
(python3 -m fcregions.outline, docs/python.md "Outlines"), run from this
folder: /usr/bin/python3 make_outlines.py

- pill.svg: a pill 100 by 50 SVG units, two straight sides and two ends
  of two cubic Beziers each (SVG's y points down; the importer flips it).
- pebble.png: a 1-bit mask 72 by 52 pixels of the superellipse
  |x/30|^4 + |y/20|^4 <= 1 about the image's centre, tilted by 15 degrees:
  four nearly flat sides joined by rounded corners.
"""

import numpy as np
from PIL import Image

# The cubic Bezier of a quarter circle of radius r: control points at
# k r from the ends, k = 4 (sqrt 2 - 1) / 3.
K = 4 * (2**0.5 - 1) / 3
R = 25.0
SVG = f"""<svg xmlns="http://www.w3.org/2000/svg" width="120" height="70" viewBox="-60 -35 120 70">
  <path d="M -25,-25 L 25,-25 C {25 + K * R:.4f},-25 50,{-K * R:.4f} 50,0
           C 50,{K * R:.4f} {25 + K * R:.4f},25 25,25 L -25,25
           C {-25 - K * R:.4f},25 -50,{K * R:.4f} -50,0
           C -50,{-K * R:.4f} {-25 - K * R:.4f},-25 -25,-25 Z" fill="black"/>
</svg>
"""


def pebble() -> np.ndarray:
    h, w = 52, 72
    y, x = np.mgrid[0:h, 0:w].astype(float)
    x, y = x - (w - 1) / 2, y - (h - 1) / 2
    c, s = np.cos(np.radians(15)), np.sin(np.radians(15))
    u, v = c * x + s * y, -s * x + c * y
    return (u / 30) ** 4 + (v / 20) ** 4 <= 1


if __name__ == "__main__":
    with open("pill.svg", "w", encoding="utf-8") as f:
        f.write(SVG)
    Image.fromarray(pebble()).convert("1").save("pebble.png", optimize=True)
