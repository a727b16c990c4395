#include "subspaces/grow.hpp"
#include "model/dependent_sets.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fcregions {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// How far finger i's end may move outwards (by `direction` = -1 down,
// +1 up) before it leaves its allowed interval or comes within min_gap of
// another finger's region on the same edge.
double room(const Problem& problem, const std::vector<Interval>& box, std::size_t i, int direction) {
  const Interval allowed = *problem.allowed(i);
  double limit = direction < 0 ? box[i].lo - allowed.lo : allowed.hi - box[i].hi;
  for (std::size_t j = 0; j < box.size(); ++j) {
    if (j == i || problem.fingers[j].edge != problem.fingers[i].edge) continue;
    // Which side j is on, by midpoints: regions that touch may overlap by
    // rounding, and must still block each other.
    const bool below = box[j].lo + box[j].hi < box[i].lo + box[i].hi;
    if (direction < 0 && below) limit = std::min(limit, box[i].lo - box[j].hi - problem.min_gap);
    if (direction > 0 && !below) limit = std::min(limit, box[j].lo - box[i].hi - problem.min_gap);
  }
  return std::max(limit, 0.0);
}

// Largest move of finger i's coordinate in `corner` keeping
// max_v T_v >= 0 (need = +1) or min_w T_w <= 0 (need = -1). A set within
// the critical band counts as exactly 0 there: at an optimum the binding
// set sits at 0 up to rounding, and a set that does not involve finger i
// must still let it move.
double torque_room(const ClosureModel& closure, const std::vector<double>& corner, std::size_t i, int need) {
  double best = 0;
  for (const TorqueRow& v : closure.torques()) {
    const double value = need * v.at(corner);
    if (value < -closure.tolerance()) continue;
    const double slope = std::abs(v.coefficient(i));
    best = std::max(best, slope == 0 ? kInf : std::max(value, 0.0) / slope);
  }
  return best;
}

}  // namespace

std::vector<Interval> grow_regions(const Problem& problem, const ClosureModel& closure,
                                   std::vector<Interval> box) {
  if (closure.forces_span() != Closure::fc) return box;
  const int o = closure.model().orientation;
  for (std::size_t i = 0; i < box.size(); ++i) {
    // The low corner holds finger i's lower end when o = +1, its upper end otherwise.
    for (int need : {+1, -1}) {
      const int direction = need * -o;  // outwards from the box at that end
      const std::vector<double> corner = need > 0 ? closure.low_corner(box) : closure.high_corner(box);
      const double step = std::min(room(problem, box, i, direction), torque_room(closure, corner, i, need));
      (direction < 0 ? box[i].lo : box[i].hi) += direction * step;
    }
  }
  return box;
}

}  // namespace fcregions
