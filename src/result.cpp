#include "fcregions/result.hpp"

#include <algorithm>
#include <limits>

#include "fcregions/tolerance.hpp"

namespace fcregions {

std::string to_string(Status s) { return s == Status::found ? "found" : "none"; }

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
  for (std::size_t i = 0; i < n; ++i) {
    const std::optional<Interval> allowed = problem.allowed(i);
    const std::string who = "finger " + std::to_string(i);
    if (!allowed) return who + " has no allowed position (its workspace misses its edge)";
    if (box[i].lo < allowed->lo - slack || box[i].hi > allowed->hi + slack)
      return who + "'s region [" + std::to_string(box[i].lo) + ", " + std::to_string(box[i].hi) +
             "] leaves its allowed interval [" + std::to_string(allowed->lo) + ", " +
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
  return std::nullopt;
}

}  // namespace fcregions
