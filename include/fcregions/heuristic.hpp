#pragma once
// The `heuristic` method: Algorithm 2 (algorithm2.hpp) on every convex
// FC-subspace with its default choices, the best box over subspaces.
//
// Default choices: step 1 puts the sigma-side ends of f_h and f_k at the
// middle of their allowed intervals; step 5 puts Y at the area centroid of
// the step-4 polygon (the midpoint when it is a segment of an edge). When a
// choice fails (step 3: no room for some finger; step 4: no room for Y;
// step 6: no region left after cutting and min_gap), the step-1 points move
// to the quarter points, in the order of Algorithm2::step1_choices, and the
// first choice that succeeds is that subspace's answer. With none in any
// subspace the outcome says which steps failed.

#include "fcregions/solve.hpp"

namespace fcregions {

MethodOutcome run_heuristic(const SolveContext& context);

}  // namespace fcregions
