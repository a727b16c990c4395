#pragma once
// The exact max-min optimum over the whole FC-space (`--method global`;
// the proof is in docs/theory.md).
//
// A box is independent iff some dependent set v has T_v >= 0 at its low
// corner and some w has T_w <= 0 at its high corner (closure/closure_model.hpp). So
// the best box is the best, over the pairs (v, w) and over the orders of the
// fingers that share an edge, of the pair LP (pair_lp.hpp). The enumeration
// is pruned without losing the optimum:
//  - bounds before solving: a set alone bounds every pair it is in
//    (PairLp::ccw_bound / cw_bound); sets whose bound cannot beat the
//    incumbent are dropped, the rest visited in decreasing order of it, and
//    both loops stop as soon as the bound cannot beat the incumbent;
//  - dominated sets: for a given v, once a w using none of v's fingers is met
//    (its pair optimum then equals the bound), every later w is dominated;
//  - each remaining pair costs one closed form, an upper bound on its
//    optimum; only when it beats the incumbent is the pair solved (the
//    closed form's box, or the simplex when fingers share an edge), and the
//    incumbent becomes the length of the box found.

#include <optional>
#include <vector>

#include "model/dependent_sets.hpp"
#include "model/set_finder.hpp"
#include "global/pair_lp.hpp"
#include "methods/method.hpp"

namespace fcregions {

// single_subspace keeps only the pairs within one subspace (below). Its
// optimum is the best box inside a single subspace, for comparisons.
enum class GlobalScope { whole_fc_space, single_subspace };

// Whether v and w together hold at most four primitive forces, and four that
// positively span the plane: both sets of one convex FC-subspace of the
// paper (Proposition 2's particular cases included; two antiparallel pairs
// along one line are four forces too, but no subspace).
bool within_one_subspace(const GraspModel& model, const DependentSet& v, const DependentSet& w);

struct GlobalStats {
  std::size_t sets = 0;            // minimal positively dependent sets
  std::size_t edge_orders = 0;     // orders of the shared-edge fingers tried
  std::size_t pairs_solved = 0;    // pairs whose closed form was evaluated
  std::size_t simplex_solves = 0;  // of which solved by the simplex (fingers sharing an edge)
};

struct GlobalOptimum {
  PairBox best;                    // regions of equal length, before growing
  SetRow ccw_set;                  // v: T_v >= 0 at the low corner
  SetRow cw_set;                   // w: T_w <= 0 at the high corner
  GlobalStats stats;
};

// With fingers sharing an edge, a pair whose closed-form bound beats the
// incumbent by no more than this many ulps of it is not solved: its bound is
// then tight up to rounding, and the simplex (a run per pair) would return
// the incumbent again, an ulp or so below the bound (3 562 such pairs on a
// star-shaped 16-gon, bench/, each 1 ulp above). The optimum is exact up to
// that: within 4 ulps of the incumbent, far below the simplex's own rounding.
inline constexpr double kPairTieUlps = 4;

// The optimum over boxes of positive length (longer than tol::kRegion * L,
// below which a region is a point); nothing when there is none.
std::optional<GlobalOptimum> global_optimum(const Problem& problem, const ClosureModel& closure,
                                            const std::vector<Interval>& allowed,
                                            GlobalScope scope = GlobalScope::whole_fc_space);

// The `global` method for solve(): the optimum, plus in `details` the two
// bounding sets with their concurrency points at the optimum's corners (for
// the figure) and the search statistics.
MethodOutcome solve_global(const SolveContext& context);

}  // namespace fcregions
