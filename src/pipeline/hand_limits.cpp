#include "pipeline/hand_limits.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "subspaces/grow.hpp"
#include "geometry/kinematics.hpp"
#include "io/method_details_json.hpp"
#include "fcregions/result.hpp"
#include "base/number_text.hpp"
#include "base/tolerance.hpp"
#include "constraints/constraints.hpp"

namespace fcregions::hand_limits {
namespace {

// Numbers in the messages: ten significant digits.
std::string show(double x) { return format_number(x, 10); }

// One combination of pieces as an ordinary problem: each finger's reach is
// its piece (so allowed() is the piece), no workspace, no distance limit,
// no threshold.
Problem ordinary(const Problem& p, const std::vector<Interval>& pieces) {
  Problem out = p;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    out.fingers[i].reach = pieces[i];
    out.fingers[i].workspace.reset();
  }
  out.distances.clear();
  out.min_quality.reset();  // the threshold stage runs on the whole problem, after the combinations
  return out;
}

std::vector<Combination> combinations(const Problem& p) {
  std::vector<Combination> all{{{}, std::numeric_limits<double>::infinity()}};
  for (std::size_t i = 0; i < p.fingers.size(); ++i) {
    std::vector<Combination> next;
    for (const Interval& piece : p.allowed_pieces(i))
      for (Combination c : all) {
        c.pieces.push_back(piece);
        c.bound = std::min(c.bound, piece.length());
        next.push_back(std::move(c));
      }
    all = std::move(next);
  }
  std::stable_sort(all.begin(), all.end(), [](const Combination& a, const Combination& b) { return a.bound > b.bound; });
  return all;
}

// The distance limits that some grasp of the pieces breaks: the others
// constrain nothing there, and a method that honours limits itself sees the
// same problem as without them.
std::vector<DistanceLimit> limits_that_bind(const Problem& p, const std::vector<Interval>& pieces) {
  std::vector<DistanceLimit> out;
  for (const DistanceLimit& d : p.distances) {
    const Edge& e_i = p.polygon.edge(p.fingers[d.i].edge);
    const Edge& e_j = p.polygon.edge(p.fingers[d.j].edge);
    if ((d.max && kinematics::max_distance(e_i, pieces[d.i], e_j, pieces[d.j]).distance > *d.max) ||
        (d.min && kinematics::min_distance(e_i, pieces[d.i], e_j, pieces[d.j]).distance < *d.min))
      out.push_back(d);
  }
  return out;
}

// No box in the pieces whose regions keep every max distance limit (with
// the checker's slack) has a longer min length than this.
double max_limits_bound(const Problem& p, const std::vector<Interval>& pieces) {
  double bound = std::numeric_limits<double>::infinity();
  for (const DistanceLimit& d : p.distances)
    if (d.max)
      bound = std::min(bound, kinematics::longest_within_max(p.polygon.edge(p.fingers[d.i].edge), pieces[d.i],
                                                             p.polygon.edge(p.fingers[d.j].edge), pieces[d.j], *d.max,
                                                             tol::kConstraint * p.length_scale()));
  return bound;
}

}  // namespace

bool active(const Problem& problem) {
  if (!problem.distances.empty()) return true;
  for (const Finger& f : problem.fingers)
    if (f.workspace && f.workspace->inner_radius > 0) return true;
  return false;
}

double combination_count(const Problem& problem) {
  double n = 1;
  for (std::size_t i = 0; i < problem.fingers.size(); ++i)  // without a workspace, one piece (not made)
    if (problem.fingers[i].workspace) n *= static_cast<double>(problem.allowed_pieces(i).size());
  return n;
}

CombinationSearch::CombinationSearch(const Problem& problem, const ClosureModel& closure)
    : problem_(problem),
      closure_(closure),
      all_(combinations(problem)),
      incumbent_(tol::kRegion * problem.length_scale()) {}

std::optional<SolveContext> CombinationSearch::next() {
  if (position_ == all_.size()) return std::nullopt;
  const Combination& c = all_[position_];
  // By decreasing bound: none later can beat it, by take()'s rule.
  const double L = problem_.length_scale();
  if (!(best_.box ? tol::longer(c.bound, incumbent_, L) : tol::is_region(c.bound, L))) {
    unfitted_ = std::max(unfitted_, c.bound);
    position_ = all_.size();
    return std::nullopt;
  }
  ++tried_;
  sub_.emplace(ordinary(problem_, c.pieces));
  return SolveContext{*sub_, closure_, c.pieces, limits_that_bind(problem_, c.pieces)};
}

std::optional<std::vector<Interval>> CombinationSearch::fitted(const std::vector<Interval>& as_found,
                                                               const MethodOutcome& out) const {
  std::optional<std::vector<Interval>> fitted = fit_distances(problem_, *out.box);
  // Growing past a limit and shrinking back about the centres can lose
  // what the method had (optimize keeps the limits itself): keep the
  // better of the box grown and fitted and the box as found, fitted.
  if (!problem_.distances.empty() && !constraint_violation(*sub_, as_found))
    if (const auto kept = fit_distances(problem_, as_found); kept && (!fitted || min_length(*kept) > min_length(*fitted)))
      fitted = kept;
  if (out.within_distances)  // the method's own box within the limits (global's polish)
    if (const auto kept = fit_distances(problem_, *out.within_distances);
        kept && (!fitted || min_length(*kept) > min_length(*fitted)))
      fitted = kept;
  return fitted;
}

void CombinationSearch::take(MethodOutcome out) {
  const Combination& c = all_[position_++];
  if (tried_ == 1) first_counters_ = counters_only(out.details);
  if (!out.box) {
    if (!best_.box && best_.reason.empty()) best_.reason = std::move(out.reason);
    return;
  }
  // A box outside its combination's constraints is the method's bug:
  // solve() reports it uncertified, as without kinematic limits.
  const std::vector<Interval> as_found = *out.box;
  if (!constraint_violation(*sub_, as_found)) out.box = grow_regions(*sub_, closure_, as_found);
  const std::optional<std::vector<Interval>> fit = fitted(as_found, out);
  // The method's own value bounds this combination; when fitting shrank
  // it, so does the longest pair within each maximum (else that pair
  // bound is at least the fitted box's length, and costs milliseconds).
  const double relaxed = min_length(*out.box);
  unfitted_ = std::max(unfitted_, fit && min_length(*fit) == relaxed
                                      ? relaxed
                                      : std::min(relaxed, max_limits_bound(problem_, c.pieces)));
  if (!fit) {
    if (!best_.box && best_.reason.empty())
      best_.reason = "the centre of the regions found breaks a distance limit: " +
                     *distances_violation(problem_, shrunk_about_centres(problem_, *out.box, 0.0), 0.0);
    return;
  }
  const double length = min_length(*fit), L = problem_.length_scale();
  if (!tol::is_region(length, L) && !best_.box && best_.reason.empty())
    best_.reason = "shrunk to meet the distance limits, the regions are too short (" + show(length) + ")";
  // The first box must hold regions (incumbent_ is kRegion * L then), a
  // later one be longer by the tie rule.
  if (!(best_.box ? tol::longer(length, incumbent_, L) : tol::is_region(length, L))) return;
  incumbent_ = length;
  best_ = MethodOutcome{};
  best_.box = fit;
  best_.details = std::move(out.details);
}

MethodOutcome CombinationSearch::result() && {
  MethodOutcome best = std::move(best_);
  if (!best.box && all_.size() > 1)
    best.reason = "none of the " + std::to_string(tried_) + " combinations of annulus pieces tried (of " +
                  std::to_string(all_.size()) + ") holds regions" + (best.reason.empty() ? "" : "; the first: ") +
                  best.reason;
  if (!best.box && best.reason.empty()) best.reason = "every allowed piece is too short to hold a region";
  if (!best.box) best.details = std::move(first_counters_);
  best.unfitted = unfitted_;
  return best;
}

}  // namespace fcregions::hand_limits
