import sys

import matplotlib.pyplot as plt
import numpy as np
from PIL import Image

import fcregions
from fcregions import outline

# A mask 72 by 52 pixels (python/examples/outlines/pebble.png), a pixel 0.1 long:
# its outer contour, simplified within one pixel, with its area centroid as the centre of mass.
mask = "python/examples/outlines/pebble.png"
contour, _ = outline.read_image(mask)  # pixels, y up
obj = fcregions.Problem.from_contour(contour, tolerance=0.1, scale=0.1, name="pebble")
print(len(obj.vertices), "vertices from", len(contour) - 1, "- within", obj.meta["outline"]["max_deviation"])

# Every pair of edges with friction 0.5, the best pair solved again as a problem.
best = max(fcregions.library(obj, 2, friction=0.5, details="none"), key=lambda line: line["min_length"])
problem = fcregions.Problem.from_contour(contour, tolerance=0.1, scale=0.1, name="pebble", fingers=best["edges"],
                                         friction=0.5)
result = fcregions.solve(problem)
print(best["edges"], result.status, round(result.min_length, 4))

fig, ax = plt.subplots(figsize=(6, 4.5))
pixels = np.asarray(Image.open(mask).convert("L"))
ax.imshow(pixels, cmap="Greys_r", alpha=0.25, extent=(-0.05, 7.15, -0.05, 5.15))  # pixel centres at 0.1 k
ax.plot(*(0.1 * contour).T, color="tab:blue", linewidth=0.8, label="contour (marching squares)")
fcregions.plot(result, problem, ax=ax)
ax.legend(loc="upper left", bbox_to_anchor=(0, -0.08), fontsize=8)
ax.set_title(f"pebble.png: {len(problem.vertices)} edges within 0.1 of its contour,\n"
             f"two fingers with friction 0.5 on edges {best['edges']}", fontsize=10)
fig.savefig(sys.argv[1] if len(sys.argv) > 1 else "pebble.png", dpi=100, bbox_inches="tight")
