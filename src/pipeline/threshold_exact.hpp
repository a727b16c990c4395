#pragma once
// The exact threshold stage of global (docs/quality.md section 7.4):
// branch and bound over the low corner A of equal-length boxes [A, A + z],
// on the monotone structure of the two corner qualities. Internal.
//
// A node is a box [P, Q] of low corners. Every A in it has
// c_up(A) <= c_up(Q) and c_down(A + z) <= c_down(P + z) (Lemma 2), and
// every constraint of its boxes is implied by one of a box that all of
// them contain or are contained in, so
//   ub(P, Q) = 0 when c_up(Q) < q, else the largest z with
//              c_down(P + z) >= q and the node's caps (allowed intervals,
//              shared edges' order, annulus pieces, distance limits on the
//              core [Q, P + z] every box of the node contains)
// bounds the length of every box of the node that keeps q, and so does the
// ball's bound (quality/ball_bound.hpp: one cut of a point of the q-ball
// on each hemisphere, the optimum itself about an optimum where one facet
// binds on each side, where ub exceeds it by about its slope times the
// node's width); the node's bound is the smaller. A point of the
// node (where c_up first reaches q on the segment P -> Q) gives a box that
// keeps q, checked exactly: a lower bound. Nodes are split in half along
// the widest finger of the facets, caps or cuts that decide it, best first;
// two fingers that can trade places (twins) are searched in one order
// only, and the boxes of the early nodes (every other one of the first 32)
// and of every power-of-two node are polished by the facet refinement
// (threshold_refine.hpp); the reductions seek boxes kReduceMargin longer
// than the best (the bound reported covers the difference); the search
// ends when the best open bound
// is within kExactGap of the best box (closed), when a bound known before
// meets the best box, or at the node budget (the bracket is reported).

#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

#include "pipeline/threshold_search.hpp"

namespace fcregions {

// The relative gap (upper - lower) / lower at which the bracket counts as
// closed: the 1e-9, far above the rounding of the corner qualities
// (tol::kHullPlane, 1e-12) and of the bisections (2^-52 of a length).
inline constexpr double kExactGap = 1e-9;
// The relative margin within which the bound known before the search
// (docs/quality.md section 7.2) meets the best box: that bound is proven
// only to the rounding of its hemisphere tests (tol::kHullPlane, 1e-12) and
// of its bisections. Then the search ends after kMetNodes nodes (the
// shipped problems whose known bound met their box closed within 7, some
// tightening the bound's last bits); star-mu0.02-N8 at q = 0.02, a known
// gap of 1.7e-16, had run the whole budget without tightening it.
inline constexpr double kKnownMeets = 1e-12;
inline constexpr std::size_t kMetNodes = 16;
// Nodes of one search: each costs two bisections of about 50 hemisphere
// tests and a reduction of 2N bisections of 20 (planes_reach, 1 to 10 us
// each up to 8 fingers): about 0.1 ms a node at 4 fingers (measured on the
// seeded sweep's open problems, bench/RESULTS.md), so the budget is about
// 0.5 s there. 4 000 rather than 2 000: before the ball's bound, the
// sweep's problems that closed between the two (2 414, 3 416 and 3 676
// nodes) closed; with it every one of the sweep's closes in at most 43.
inline constexpr std::size_t kExactNodes = 4000;

struct ExactThreshold {
  std::optional<std::vector<Interval>> box;  // the longest box found that keeps q, within every constraint
  double lower = 0.0;                        // its min length (or the incumbent's)
  double upper = 0.0;                        // no box that keeps q within the constraints is longer
  bool closed = false;                       // upper - lower <= kExactGap * lower
  std::size_t nodes = 0;
};

// `incumbent`: a box known to keep q (within the constraints), the first
// best box;
// `known`: a bound proven otherwise (no box that keeps q is longer), which
// ends the search soon after the best box meets it (kKnownMeets, kMetNodes).
ExactThreshold exact_threshold(const ThresholdSearch& search, const std::optional<std::vector<Interval>>& incumbent,
                               double known = std::numeric_limits<double>::infinity(),
                               std::size_t budget = kExactNodes);

}  // namespace fcregions
