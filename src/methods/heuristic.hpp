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
// first choice that succeeds is that subspace's answer.
//
// When every one of them fails, the subspace may still hold regions (its
// feasible step-1 choices can be a sliver near the end of an edge). The
// choices that work are exactly those read off a box in the subspace's
// closure, so the heuristic takes the subspace's LP box (box_lp.hpp, as
// lp.hpp sets it up) and rebuilds it by Algorithm2::run_from_box; it does so
// only where Algorithm2::length_bound says the subspace could beat the best
// box found so far. Hence the heuristic finds regions whenever some subspace
// holds a box longer than tol::kRegion * L (docs/methods.md). With none in
// any subspace the outcome says which steps failed.
//
// The best box over subspaces: a later subspace replaces it only when longer
// by more than tol::kConstraint * L, so that rounding never decides between
// equally long boxes (the first one found stays, in any frame).

#include "methods/method.hpp"

namespace fcregions {

MethodOutcome run_heuristic(const SolveContext& context);

}  // namespace fcregions
