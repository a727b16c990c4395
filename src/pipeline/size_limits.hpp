#pragma once
// How large a problem each method accepts. Beyond these sizes a method would
// run for minutes or hours, or exhaust memory; solve() then answers with
// status `refused`, naming the count that is too large and its limit, and
// does not run the method. Each method is refused only on the counts that
// drive its own work.
//
// The counts: P primitive forces (one per frictionless finger, two per
// friction finger), and the orders of the fingers on shared edges: all O of
// them (the product over edges of k! for k fingers on an edge), or the
// distinguishable ones (orders that differ only by swapping interchangeable
// fingers, same friction and same allowed interval, count once).

#include <optional>
#include <string>

#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"
#include "fcregions/solve.hpp"

namespace fcregions::size_limits {

// The paper's methods solve one problem per order of the fingers on shared
// edges (the heuristic places its regions in every order of each Algorithm 2
// run): 5040 = 7! keeps each of them under a minute.
inline constexpr double kMaxOrders = 5040;

// The global method solves its pair LPs once per distinguishable order; it
// takes as many of those as the paper's methods take orders.
inline constexpr double kMaxDistinguishableOrders = kMaxOrders;

// The global method lists all O orders before it drops those that only swap
// interchangeable fingers (global.cpp): 9! = 362880 orders (nine fingers on
// one edge) take about 0.4 s and 55 MB here; 10! would take ten times that.
inline constexpr double kMaxListedOrders = 362880;

// The paper's methods visit every convex FC-subspace, up to 2 C(P, 4) of
// them, once per order: at 3e5 such visits lp takes about 20 s here and
// optimize holds about 0.6 GB of subspaces.
inline constexpr double kMaxSubspaceVisits = 3e5;

// The fast exact test (ClosureModel, which every method and `fc`, `check`
// build) holds the minimal dependent sets, up to C(P, 2) + C(P, 3), each with
// one coefficient per finger: 4e5 sets of 64 fingers are 0.2 GB.
inline constexpr double kMaxDependentSets = 4e5;

// With annular workspaces every method runs once per combination of the
// pieces the annuli cut the edges into (pipeline/hand_limits.hpp), up to 2^N:
// 16 = 2^4 lets four fingers each have two pieces, and multiplies a
// method's time by at most 16.
inline constexpr double kMaxPieceCombinations = 16;

// Why `method` refuses `problem`, or nothing when it takes it.
std::optional<Refusal> refusal(const Problem& problem, Method method);

// Why the fast exact test refuses `problem` (too many dependent sets), or
// nothing when it takes it.
std::optional<Refusal> closure_refusal(const Problem& problem);

}  // namespace fcregions::size_limits
