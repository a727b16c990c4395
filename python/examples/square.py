import sys

import matplotlib.pyplot as plt
import numpy as np

import fcregions

# Two fingers with friction 0.5 facing each other on a square of side 3.
problem = fcregions.Problem(np.array([[0, 0], [3, 0], [3, 3], [0, 3]]), fingers=[1, 3], friction=0.5,
                             name="square")
result = fcregions.solve(problem)  # the exact optimum, method "global"
print(result.status, result.min_length, result.regions.tolist())

# The FC-space: the margin of every grasp on a grid of arc lengths (s0, s1).
s = np.linspace(0, 3, 301)
s0, s1 = np.meshgrid(s, s)
verdicts, margins = fcregions.fc_many(problem, np.column_stack([s0.ravel(), s1.ravel()]))

fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.5))
fcregions.plot(result, problem, ax=left)
shade = right.contourf(s0, s1, margins.reshape(s0.shape), levels=20, cmap="RdBu")
right.contour(s0, s1, (verdicts == fcregions.Closure.FC).reshape(s0.shape), levels=[0.5], colors="k")
(lo0, hi0), (lo1, hi1) = result.regions
right.add_patch(plt.Rectangle((lo0, lo1), hi0 - lo0, hi1 - lo1, fill=False, color="gold", linewidth=3))
right.set(xlabel="finger 0: s on edge 1", ylabel="finger 1: s on edge 3", aspect="equal")
right.set_title("margin of every grasp: FC between the black lines,\nthe regions in gold", fontsize=10)
fig.colorbar(shade, ax=right)
fig.savefig(sys.argv[1] if len(sys.argv) > 1 else "square.png", dpi=100, bbox_inches="tight")
