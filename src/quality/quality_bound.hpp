#pragma once
// A proven upper bound on the min length of the regions whose every grasp
// keeps the quality threshold q > 0 (docs/quality.md section 7.2): the
// relaxation to finitely many directions, refined at the directions its own
// optimum violates (constraint generation). Internal.
//
// For a direction u of the up hemisphere, "h_A(u) >= q" holds iff some
// finger i has A_i >= a_i(u) (QualityFrame::up_thresholds), for one of the
// down hemisphere "h_B(u) >= q" iff some finger has B_i <= b_i(u). Every box
// whose grasps keep q satisfies these for every u, so the longest box of
// equal lengths z = B_i - A_i within the allowed intervals that satisfies
// them for finitely many u (the cuts) is at least as long: an upper bound,
// valid at every round. The relaxation (order constraints of shared edges
// dropped too) is solved exactly by a best-first search over which finger
// meets each cut: a node fixes per finger the range [L_i, R_i] its region
// must lie in, and its worth min_i (R_i - L_i) is the relaxation's optimum
// once every cut is met by some finger's range. A search that exhausts its
// node budget returns the worth of the best node it left open, still an
// upper bound.

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "fcregions/problem.hpp"
#include "quality/quality_frame.hpp"

namespace fcregions {

// Rounds of constraint generation and node expansions of all its searches
// together (each costs a pass over the cuts, about 2 us with 100 cuts on 3
// fingers): the bound stays proven whichever stops it; the budgets keep its
// time bounded, to about 10 ms. The exact stage after it (issue 31,
// docs/quality.md section 7.4) closes what it leaves open: with 100 rounds
// and 40 000 expansions, global took 0.36 s instead of 0.055 s on
// fig5a-quadrilateral at q = 0.05, for the same closed bracket.
inline constexpr std::size_t kMaxCutRounds = 20;
inline constexpr std::size_t kMaxExpansions = 4000;
// Nodes meeting every cut that one round refines, longest first: symmetric
// problems have many of equal length, which one cut each would take as
// many rounds to remove.
inline constexpr std::size_t kNodesPerRound = 8;

struct QualityBound {
  double upper = 0.0;      // no box whose grasps keep q has a longer min length
  std::size_t cuts = 0;    // directions in the final relaxation
  bool complete = true;    // every search ran to its end (no node budget hit)
  // A box whose grasps keep q and that is `feasible`, found when the best
  // node of the last search holds one: its min length is then `upper`
  // when `complete` (the exact optimum), a lower bound otherwise.
  std::optional<std::vector<Interval>> found;
};

// `floor`: the min length of a box known to keep q (a certified lower
// bound; 0 when none), whose relaxation nodes need not be searched.
// `seeds`: boxes whose corners give the first cuts. `feasible` tells
// whether a box keeps the constraints the relaxation drops (order and
// min_gap of shared edges).
QualityBound bound_min_length(const QualityFrame& frame, double floor, const std::vector<std::vector<Interval>>& seeds,
                              const std::function<bool(const std::vector<Interval>&)>& feasible);

}  // namespace fcregions
