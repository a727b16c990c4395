#pragma once
// A proven upper bound on q_max, the best epsilon of a single feasible
// grasp (tradeoff.hpp; docs/quality.md section 8): branch and bound over
// boxes [A, B] of grasps in the frame of docs/quality.md section 4, where
// every grasp x of the box has c_up(x) <= c_up(B) and c_down(x) <= c_down(A)
// (Lemma 2), so its epsilon = max(0, min(c_up(x), c_down(x))) is at most
// max(0, min(c_up(B), c_down(A))). The grasps are those of the allowed
// intervals (the hull of a finger's annulus pieces; the order of shared
// edges, min_gap and the distance limits dropped): a superset of the
// feasible ones, so the bound holds for them. Internal.

#include <cstddef>

#include "fcregions/problem.hpp"

namespace fcregions {

// Nodes of one bound: each costs four hemisphere minima (its two corners
// and its centre, about 1 to 15 us each up to 8 fingers), so the budget is
// at most a few tens of ms.
inline constexpr std::size_t kQMaxNodes = 2000;

struct QMaxBound {
  double upper = 0.0;     // no grasp within the allowed intervals has a larger epsilon
  std::size_t nodes = 0;  // boxes opened
};

// `best`: the epsilon of a grasp known (best_single_grasp); the search ends
// when the best open box's bound is within kExactGap (1e-9 relative) of the
// best epsilon met, or at `budget` nodes.
QMaxBound q_max_upper(const Problem& problem, double best, std::size_t budget = kQMaxNodes);

}  // namespace fcregions
