import sys

import fcregions

# Every assignment of 3 interchangeable fingers to the edges of a hexagon, friction 0.3, ranked
# best first (fcregions library HEXAGON --fingers 3 --friction 0.3); the 6 best, drawn.
hexagon = fcregions.Problem([[2, 0], [1, 1.6], [-1, 1.8], [-2.2, 0], [-1, -1.5], [1.2, -1.7]], name="hexagon")
lines = fcregions.library(hexagon, 3, friction=0.3, method="global")
best = fcregions.line_result(lines[0], hexagon)  # a line as a Result: best.solved has its fingers
print(len(lines), "assignments; best:", lines[0]["edges"], best.status, best.min_length)
figure = fcregions.draw(lines, hexagon, top=6)
figure.savefig(sys.argv[1] if len(sys.argv) > 1 else "library-grid.png", dpi=80)
