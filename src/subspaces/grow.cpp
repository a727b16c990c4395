#include "subspaces/grow.hpp"
#include "model/dependent_sets.hpp"
#include "base/large_array.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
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

// By finger, the sets using it (a non-zero coefficient), in increasing
// order, flat: finger i's are set_[first_[i] .. first_[i + 1]), counted
// then filled (not a vector a finger grown by push_back), and built once
// for both corners.
class SetsByFinger {
 public:
  explicit SetsByFinger(const ClosureModel& closure) : first_(closure.model().finger_count + 1, 0) {
    const LargeArray<TorqueRow>& rows = closure.torques();
    for (const TorqueRow& row : rows)
      for (std::size_t slot = 0; slot < 3; ++slot)
        if (row.coef[slot] != 0) ++first_[row.finger[slot] + 1];
    for (std::size_t i = 1; i < first_.size(); ++i) first_[i] += first_[i - 1];
    set_.resize(first_.back());
    std::vector<std::size_t> next(first_.begin(), first_.end() - 1);
    for (std::size_t k = 0; k < rows.size(); ++k)
      for (std::size_t slot = 0; slot < 3; ++slot)
        if (rows[k].coef[slot] != 0) set_[next[rows[k].finger[slot]]++] = static_cast<std::uint32_t>(k);
  }

  struct Span {
    const std::uint32_t *from, *to;
    const std::uint32_t* begin() const { return from; }
    const std::uint32_t* end() const { return to; }
  };
  Span of(std::size_t i) const { return {set_.data() + first_[i], set_.data() + first_[i + 1]}; }

 private:
  std::vector<std::size_t> first_;
  LargeArray<std::uint32_t> set_;
};

// The torques of every set at one corner of the box (the low corner for
// need = +1, the high one for need = -1), times need, kept up to date as
// the ends move: a move of finger i's end there changes only the sets that
// use finger i, which are evaluated again on the new corner (the same
// numbers a fresh pass gives). So a pass of growing reads each set a few
// times, not once per finger's end.
class CornerTorques {
 public:
  CornerTorques(const ClosureModel& closure, const SetsByFinger& sets, const std::vector<double>& corner, int need)
      : closure_(closure), sets_(sets), need_(need) {
    const LargeArray<TorqueRow>& rows = closure.torques();
    value_.reserve(rows.size());
    for (const TorqueRow& row : rows) {
      value_.push_back(need * row.at(corner));
      alive_ += counts(value_.back());
    }
  }

  // Largest move of finger i's coordinate keeping max_v T_v >= 0
  // (need = +1) or min_w T_w <= 0 (need = -1). A set within the critical
  // band counts as exactly 0 there: at an optimum the binding set sits at 0
  // up to rounding, and a set that does not involve finger i (slope 0: no
  // limit) must still let it move.
  double room(std::size_t i) const {
    double best = 0;
    std::size_t alive_using = 0;
    for (std::size_t k : sets_.of(i)) {
      if (!counts(value_[k])) continue;
      ++alive_using;
      best = std::max(best, std::max(value_[k], 0.0) / std::abs(closure_.torques()[k].coefficient(i)));
    }
    return alive_ > alive_using ? kInf : best;
  }

  // Finger i's coordinate of the corner has moved: `corner` is the new one.
  void moved(std::size_t i, const std::vector<double>& corner) {
    for (std::size_t k : sets_.of(i)) {
      alive_ -= counts(value_[k]);
      value_[k] = need_ * closure_.torques()[k].at(corner);
      alive_ += counts(value_[k]);
    }
  }

 private:
  bool counts(double value) const { return !(value < -closure_.tolerance()); }

  const ClosureModel& closure_;
  const SetsByFinger& sets_;
  int need_;
  LargeArray<double> value_;  // need * T_k at the corner
  std::size_t alive_ = 0;      // sets that count (not below the band)
};

}  // namespace

std::vector<Interval> grow_regions(const Problem& problem, const ClosureModel& closure,
                                   std::vector<Interval> box) {
  if (closure.forces_span() != Closure::fc) return box;
  const int o = closure.model().orientation;
  const SetsByFinger sets(closure);
  CornerTorques low(closure, sets, closure.low_corner(box), +1), high(closure, sets, closure.high_corner(box), -1);
  for (std::size_t i = 0; i < box.size(); ++i) {
    // The low corner holds finger i's lower end when o = +1, its upper end otherwise.
    for (int need : {+1, -1}) {
      const int direction = need * -o;  // outwards from the box at that end
      CornerTorques& torques = need > 0 ? low : high;
      const double step = std::min(room(problem, box, i, direction), torques.room(i));
      (direction < 0 ? box[i].lo : box[i].hi) += direction * step;
      torques.moved(i, need > 0 ? closure.low_corner(box) : closure.high_corner(box));
    }
  }
  return box;
}

}  // namespace fcregions
