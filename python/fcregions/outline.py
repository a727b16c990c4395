"""Outlines as they come, into problem and object files: an SVG path, a binary
image's outer contour or a list of points, simplified within a stated
tolerance (docs/python.md, "Outlines"; the code is in _outline.py).

As a command (exit 0 when written, 2 on bad input, with one line
``error: FILE: what is wrong`` on stderr and nothing written)::

    python3 -m fcregions.outline INPUT [--out FILE] [--tolerance T] [--scale S]
        [--fingers 0,5] [--friction MU] [--center-of-mass X,Y] [--name NAME]
        [--threshold F] [--invert] [--flip-y | --no-flip-y] [--kind svg|image|points]

From Python: from_contour and from_shapely (also Problem.from_contour and
Problem.from_shapely), and outline_dict, the file as a dict.
"""

import sys

from ._outline import *  # noqa: F401,F403
from ._outline import __all__, main  # noqa: F401

if __name__ == "__main__":
    sys.exit(main())
