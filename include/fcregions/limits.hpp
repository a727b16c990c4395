#pragma once
// How large a problem each method accepts. Beyond these sizes a method would
// run for minutes or hours, or exhaust memory; solve() refuses instead, with
// a message that says which count is too large.
//
// The counts: P primitive forces (one per frictionless finger, two per
// friction finger), and O orders of the fingers on shared edges (the product
// over edges of k! for k fingers on an edge), each of which is a separate
// linear program for the region methods.

#include <optional>
#include <string>

#include "fcregions/problem.hpp"
#include "fcregions/solve.hpp"

namespace fcregions::limits {

// Orders of fingers on shared edges any method takes (8! = 40320 would be
// one edge with 8 fingers; 5040 keeps every method under a minute).
inline constexpr double kMaxOrders = 5040;

// The paper's methods visit every convex FC-subspace, up to 2 C(P, 4) of
// them, once per order: at 3e5 such visits lp takes about 20 s here and
// optimize holds about 0.6 GB of subspaces.
inline constexpr double kMaxSubspaceVisits = 3e5;

// The global method holds the minimal dependent sets, up to C(P, 2) + C(P, 3),
// each with one coefficient per finger: 4e5 sets of 64 fingers are 0.2 GB.
inline constexpr double kMaxDependentSets = 4e5;

// Why `method` refuses `problem`, or nothing when it takes it.
std::optional<std::string> refusal(const Problem& problem, Method method);

}  // namespace fcregions::limits
