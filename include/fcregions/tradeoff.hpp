#pragma once
// The trade-off between region length and grasp quality (docs/quality.md
// section 8): the maximal min length of regions whose every grasp has
// Ferrari-Canny epsilon >= q, as a function of q from 0 to q_max, the best
// epsilon of a single feasible grasp.
//
// Each point is one solve() at min_quality q: a certified lower bound (the
// regions it found) and, from global, a proven upper bound. The true curve
// is non-increasing in q (a box that keeps q keeps every smaller q), the
// per-point bounds need not be; the envelopes are, and still bound it:
//   lower_envelope(q_k) = max over j >= k of lower(q_j)   (a box certified at
//                         q_j >= q_k keeps q_k too), at least 0 (the best
//                         grasp: regions of length 0, for q <= q_max);
//   upper_envelope(q_k) = min over j <= k of upper(q_j)   (no box keeps q_k
//                         that does not keep q_j <= q_k).

#include <optional>
#include <string>
#include <vector>

#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"

namespace fcregions {

// q_max: the largest epsilon found among the feasible grasps (each finger
// in its allowed set, fingers sharing an edge in order and min_gap apart,
// the distance limits kept): the compass search of the threshold stage
// within `box` (when given: the method's force-closure regions), compass
// searches within the allowed pieces from the best of the box's centre
// and corners and seeded random grasps, then NLopt's Subplex and a compass
// search again from the best few. A best-found value, a lower bound on the
// true maximum. tradeoff_curve also probes it with solve() just above it
// (tradeoff.cpp) and proves an upper bound on the maximum (`upper`).
struct BestGrasp {
  double epsilon = 0.0;
  std::vector<double> grasp;  // one arc length per finger; empty when no feasible grasp was met
  std::size_t sampled = 0;    // feasible grasps evaluated before the searches
  std::size_t searches = 0;   // compass searches run before the Subplex runs
  std::size_t probes = 0;     // tradeoff_curve: probes that found regions above a previous q_max
  // tradeoff_curve: proven, no grasp within the allowed intervals (so no
  // feasible grasp) has a larger epsilon (docs/quality.md section 8).
  double upper = 0.0;
};
BestGrasp best_single_grasp(const Problem& problem, const std::vector<Interval>& box = {});

// The worst facets at one corner of a point's regions: every plane of the
// corner's hull at which its hemisphere minimum is attained
// (docs/quality.md section 4; ties within tol::kBindingQuality all listed),
// each as the labels (problem.hpp) of the primitive wrenches on it; the
// equator's direction (u_tau = 0) gives the forces bounding the widest gap.
struct CornerFacet {
  std::string corner;  // "low" (hemisphere u_tau >= 0) or "high" (u_tau <= 0)
  double value = 0.0;  // the corner's hemisphere minimum
  std::vector<std::vector<std::string>> facets;  // sorted
  bool binds = false;  // value within tol::kBindingQuality of q: this corner's facets hold the regions
};

// What holds a point's regions: at q = 0 the dependent sets the method's
// details report (global's bounding sets, else the subspace's forces); at
// q > 0 the facets of the corners that bind (none bind when only the
// kinematic limits stop the regions). `label` names them in one line.
struct Binding {
  std::vector<CornerFacet> facets;              // q > 0: the low corner, then the high one
  std::vector<std::vector<std::string>> sets;   // the details' dependent sets (labels), as reported
  std::string label;
};

struct TradeoffPoint {
  double q = 0.0;
  Result result;                 // solve() at min_quality q (none at q = 0: the plain answer; see tradeoff_curve)
  std::optional<double> lower;   // the certified min length, when found
  std::optional<double> upper;   // a proven upper bound on the maximal min length
  std::string upper_is;          // "exact" (global at q = 0), "proven" (global's bounds), or empty
  double lower_envelope = 0.0;
  std::optional<std::size_t> lower_from;  // the point whose regions give lower_envelope (none: the best grasp, 0)
  std::optional<double> upper_envelope;
  std::optional<Binding> binds;  // found points
  bool knee = false;             // binds differs from the previous found point's (q > 0 points only)
};

struct Tradeoff {
  std::string problem;
  std::string method;
  BestGrasp q_max;
  std::vector<TradeoffPoint> points;  // q_k = q_max k / (K - 1), k = 0 .. K - 1
};

// The curve with K = `points` >= 2 points (InputError "points" otherwise;
// validate() as solve() does). Every point but the last is
// solve(problem, method) with min_quality q_k (absent at q_0 = 0); the last,
// at q_max, is `none` without a solve: the best grasp is the only grasp known
// to keep q_max, regions of length 0, below what solve() answers. When
// q_max is 0 (no FC grasp found) every point is q = 0 and solve()'s answer.
Tradeoff tradeoff_curve(const Problem& problem, Method method, std::size_t points);

// The curve as a tradeoff file's text (docs/formats.md "Trade-off files"):
// 2-space indented JSON with each point's result as solve --out writes it.
// Nothing when a found result failed its certificate (a bug).
std::optional<std::string> tradeoff_text(const Tradeoff& curve, const Problem& problem);


}  // namespace fcregions
