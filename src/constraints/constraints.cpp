#include "constraints/constraints.hpp"

#include <algorithm>
#include <cmath>

#include "base/number_text.hpp"
#include "base/tolerance.hpp"
#include "geometry/kinematics.hpp"

namespace fcregions {
namespace {

// Numbers in the messages: ten significant digits.
std::string show(double x) { return format_number(x, 10); }

std::string pair_name(const DistanceLimit& d) {
  return "fingers " + std::to_string(d.i) + " and " + std::to_string(d.j);
}

// Why the box breaks distance limit k, allowing `slack`.
std::optional<std::string> distance_violation(const Problem& p, const std::vector<Interval>& box, std::size_t k,
                                              double slack) {
  const DistanceLimit& d = p.distances[k];
  const Edge& e_i = p.polygon.edge(p.fingers[d.i].edge);
  const Edge& e_j = p.polygon.edge(p.fingers[d.j].edge);
  const auto broken = [&](const kinematics::Extreme& x, const std::string& bound, double value) {
    return "distances[" + std::to_string(k) + "]: the grasp (s_" + std::to_string(d.i) + ", s_" +
           std::to_string(d.j) + ") = (" + show(x.grasp.s_i) + ", " + show(x.grasp.s_j) + ") puts " + pair_name(d) +
           " " + show(x.distance) + " apart, " + bound + " " + show(value);
  };
  if (d.max) {
    const kinematics::Extreme x = kinematics::max_distance(e_i, box[d.i], e_j, box[d.j]);
    if (x.distance > *d.max + slack) return broken(x, "more than the max", *d.max);
  }
  if (d.min) {
    const kinematics::Extreme x = kinematics::min_distance(e_i, box[d.i], e_j, box[d.j]);
    if (x.distance < *d.min - slack) return broken(x, "less than the min", *d.min);
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> distances_violation(const Problem& p, const std::vector<Interval>& box, double slack) {
  for (std::size_t k = 0; k < p.distances.size(); ++k)
    if (auto why = distance_violation(p, box, k, slack)) return why;
  return std::nullopt;
}

std::vector<Interval> shrunk_about_centres(const Problem& p, const std::vector<Interval>& box, double t) {
  std::vector<Interval> out = box;
  for (const DistanceLimit& d : p.distances)
    for (std::size_t i : {d.i, d.j}) {
      const double mid = 0.5 * (box[i].lo + box[i].hi), half = 0.5 * t * box[i].length();
      out[i] = {std::max(box[i].lo, mid - half), std::min(box[i].hi, mid + half)};
    }
  return out;
}

// A solve() asks this of its box three times (the growth, the length test,
// the certificate), so what is read of the problem is kept small: a
// finger without a workspace has one piece, its allowed interval, which
// violation() has checked before hand_violation() (its pieces are not
// made), and the fingers' edges are copied out, for the pairs on one edge.
ConstraintCheck::ConstraintCheck(const Problem& problem)
    : problem_(&problem), slack_(tol::kConstraint * problem.length_scale()) {
  const std::size_t n = problem.fingers.size();
  allowed_.reserve(n);
  pieces_.resize(n);
  pieces_made_.reserve(n);
  edges_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    allowed_.push_back(problem.allowed(i));
    pieces_made_.push_back(problem.fingers[i].workspace.has_value());
    if (pieces_made_.back()) pieces_[i] = problem.allowed_pieces(i);
    edges_.push_back(problem.fingers[i].edge);
  }
  std::vector<std::size_t> sorted = edges_;
  std::sort(sorted.begin(), sorted.end());
  shared_edge_ = std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
}

std::optional<std::string> ConstraintCheck::hand_violation(const std::vector<Interval>& box) const {
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    if (!pieces_made_[i]) continue;  // one piece: the allowed interval, checked
    const std::vector<Interval>& pieces = pieces_[i];
    const auto holds = [&](const Interval& piece) {
      return box[i].lo >= piece.lo - slack_ && box[i].hi <= piece.hi + slack_;
    };
    if (std::none_of(pieces.begin(), pieces.end(), holds)) {
      std::string list;
      for (const Interval& piece : pieces)
        list += (list.empty() ? "[" : ", [") + show(piece.lo) + ", " + show(piece.hi) + "]";
      return "finger " + std::to_string(i) + "'s region [" + show(box[i].lo) + ", " + show(box[i].hi) +
             "] lies in no piece of its allowed set {" + list + "} (its workspace is an annulus)";
    }
  }
  return distances_violation(*problem_, box, slack_);
}

std::optional<std::string> constraint_violation(const Problem& problem, const std::vector<Interval>& box) {
  return ConstraintCheck(problem).violation(box);
}

std::optional<std::string> ConstraintCheck::violation(const std::vector<Interval>& box) const {
  const Problem& problem = *problem_;
  const double slack = slack_;
  const std::size_t n = problem.fingers.size();
  if (box.size() != n)
    return "there are " + std::to_string(box.size()) + " regions for " + std::to_string(n) + " fingers";
  for (std::size_t i = 0; i < n; ++i) {
    const std::optional<Interval>& allowed = allowed_[i];
    // The texts only for a box that breaks a constraint: the threshold
    // searches ask this of thousands of boxes that keep them.
    const auto who = [&] { return "finger " + std::to_string(i); };
    const auto region = [&] {
      return who() + "'s region [" + std::to_string(box[i].lo) + ", " + std::to_string(box[i].hi) + "]";
    };
    // A non-finite or reversed end is a method's bug; NaN would slip through
    // every comparison below.
    if (!std::isfinite(box[i].lo) || !std::isfinite(box[i].hi))
      return region() + " has an end that is not a finite number";
    if (box[i].lo > box[i].hi) return region() + " has its ends reversed";
    if (!allowed) return who() + " has no allowed position (its workspace misses its edge)";
    if (box[i].lo < allowed->lo - slack || box[i].hi > allowed->hi + slack)
      return region() + " leaves its allowed interval [" + std::to_string(allowed->lo) + ", " +
             std::to_string(allowed->hi) + "]";
  }
  for (std::size_t i = 0; i < n && shared_edge_; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (edges_[i] != edges_[j]) continue;
      const double gap = std::max(box[j].lo - box[i].hi, box[i].lo - box[j].hi);
      if (gap < problem.min_gap - slack)
        return "fingers " + std::to_string(i) + " and " + std::to_string(j) + " share edge " +
               std::to_string(edges_[i]) + " and their regions are " +
               (gap < 0 ? "overlapping" : "closer than min_gap");
    }
  return hand_violation(box);  // annulus pieces and distance limits
}

std::optional<std::vector<Interval>> fit_distances(const Problem& problem, const std::vector<Interval>& box) {
  // No slack here: the fitted box holds with the whole of the checker's.
  if (!distances_violation(problem, box, 0.0)) return box;
  if (distances_violation(problem, shrunk_about_centres(problem, box, 0.0), 0.0)) return std::nullopt;
  double lo = 0.0, hi = 1.0;  // lo holds, hi breaks
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (distances_violation(problem, shrunk_about_centres(problem, box, mid), 0.0) ? hi : lo) = mid;
  }
  return shrunk_about_centres(problem, box, lo);
}

}  // namespace fcregions
