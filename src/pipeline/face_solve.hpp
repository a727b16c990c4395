#pragma once
// solve() on faces (docs/theory.md, "Regions on faces"): the method on every
// choice of one edge per finger that could beat the best so far, then the
// best answer's regions grown across the faces' vertices, by a bisection on
// a common growth certified at each step by every combination of pieces
// (faces/face_certificate.hpp), and the final regions certified by both
// certificates on every combination.

#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"
#include "fcregions/solve.hpp"

namespace fcregions {

// solve() on a validated problem without faces.
Result solve_on_edges(const Problem& problem, Method method, const SolveOptions& options);

// solve() on a validated problem with faces. Refused (count
// "edge_combinations") beyond kMaxEdgeCombinations choices of an edge per finger.
Result solve_on_faces(const Problem& problem, Method method);

// The choices of one edge per finger solve_on_faces accepts: each may cost a
// run of the method (most are bounded out).
inline constexpr double kMaxEdgeCombinations = 1e5;

}  // namespace fcregions
