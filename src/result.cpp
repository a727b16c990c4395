#include "fcregions/result.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fcregions/kinematic_limits.hpp"
#include "fcregions/tolerance.hpp"

namespace fcregions {

std::string to_string(LengthBounds::Kind k) { return k == LengthBounds::Kind::proven ? "proven" : "relaxation"; }

std::string to_string(ThresholdRegions::Made m) {
  switch (m) {
    case ThresholdRegions::Made::shrunk: return "shrunk";
    case ThresholdRegions::Made::improved: return "improved";
    case ThresholdRegions::Made::optimal: break;
  }
  return "optimal";
}

std::string to_string(Status s) {
  switch (s) {
    case Status::found: return "found";
    case Status::none: return "none";
    case Status::refused: break;
  }
  return "refused";
}

std::optional<Status> status_from_string(const std::string& name) {
  for (Status s : {Status::found, Status::none, Status::refused})
    if (to_string(s) == name) return s;
  return std::nullopt;
}

double Result::min_length() const {
  if (regions.empty()) return 0.0;
  double m = std::numeric_limits<double>::infinity();
  for (const Region& r : regions) m = std::min(m, r.s.length());
  return m;
}

std::vector<Interval> box_of(const std::vector<Region>& regions) {
  std::vector<Interval> box;
  for (const Region& r : regions) box.push_back(r.s);
  return box;
}

std::optional<std::string> constraint_violation(const Problem& problem, const std::vector<Interval>& box) {
  const double slack = tol::kConstraint * problem.length_scale();
  const std::size_t n = problem.fingers.size();
  if (box.size() != n)
    return "there are " + std::to_string(box.size()) + " regions for " + std::to_string(n) + " fingers";
  for (std::size_t i = 0; i < n; ++i) {
    const std::optional<Interval> allowed = problem.allowed(i);
    const std::string who = "finger " + std::to_string(i);
    const std::string region =
        who + "'s region [" + std::to_string(box[i].lo) + ", " + std::to_string(box[i].hi) + "]";
    // A non-finite or reversed end is a method's bug; NaN would slip through
    // every comparison below.
    if (!std::isfinite(box[i].lo) || !std::isfinite(box[i].hi))
      return region + " has an end that is not a finite number";
    if (box[i].lo > box[i].hi) return region + " has its ends reversed";
    if (!allowed) return who + " has no allowed position (its workspace misses its edge)";
    if (box[i].lo < allowed->lo - slack || box[i].hi > allowed->hi + slack)
      return region + " leaves its allowed interval [" + std::to_string(allowed->lo) + ", " +
             std::to_string(allowed->hi) + "]";
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (problem.fingers[i].edge != problem.fingers[j].edge) continue;
      const double gap = std::max(box[j].lo - box[i].hi, box[i].lo - box[j].hi);
      if (gap < problem.min_gap - slack)
        return "fingers " + std::to_string(i) + " and " + std::to_string(j) + " share edge " +
               std::to_string(problem.fingers[i].edge) + " and their regions are " +
               (gap < 0 ? "overlapping" : "closer than min_gap");
    }
  return kinematic_limits::violation(problem, box);  // annulus pieces and distance limits
}

}  // namespace fcregions
