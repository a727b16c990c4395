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

// The torques at one corner of the box (the low corner for need = +1, the
// high one for need = -1), times need, of the sets that count there (not
// below the critical band), kept up to date as the ends move. Moving an end
// outwards only lowers need * T of every set (docs/theory.md section 9),
// and so does its rounding (each term c * t and each sum of them is
// rounded monotonically): a set below the band never counts again, and is
// never read after the first pass. At an optimum few sets count at a
// corner (on nearregular-mu0.01 at N = 64, 13 of the 87 360 sets have a
// ccw bound that reaches the optimum, which one counting there must).
// A move of finger i's end changes only the sets that use finger i, which
// are evaluated again on the new corner (the same numbers a fresh pass
// gives).
class CornerTorques {
 public:
  CornerTorques(const ClosureModel& closure, const std::vector<double>& corner, int need)
      : closure_(closure), need_(need) {
    const LargeArray<TorqueRow>& rows = closure.torques();
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const double value = need * rows[k].at(corner);
      if (counts(value)) live_.push_back({static_cast<std::uint32_t>(k), value});
    }
    alive_ = live_.size();
    by_finger(closure.model().finger_count);
  }

  // Largest move of finger i's coordinate keeping max_v T_v >= 0
  // (need = +1) or min_w T_w <= 0 (need = -1). A set within the critical
  // band counts as exactly 0 there: at an optimum the binding set sits at 0
  // up to rounding, and a set that does not involve finger i (slope 0: no
  // limit) must still let it move.
  double room(std::size_t i) const {
    double best = 0;
    std::size_t alive_using = 0;
    for (std::size_t k = first_[i]; k < first_[i + 1]; ++k) {
      const Live& set = live_[using_[k]];
      if (!counts(set.value)) continue;
      ++alive_using;
      best = std::max(best, std::max(set.value, 0.0) / std::abs(closure_.torques()[set.index].coefficient(i)));
    }
    return alive_ > alive_using ? kInf : best;
  }

  // Finger i's coordinate of the corner has moved: `corner` is the new one.
  void moved(std::size_t i, const std::vector<double>& corner) {
    for (std::size_t k = first_[i]; k < first_[i + 1]; ++k) {
      Live& set = live_[using_[k]];
      alive_ -= counts(set.value);
      set.value = need_ * closure_.torques()[set.index].at(corner);
      alive_ += counts(set.value);
    }
  }

 private:
  struct Live {
    std::uint32_t index;  // into closure.torques()
    double value;         // need * T there
  };

  bool counts(double value) const { return !(value < -closure_.tolerance()); }

  // By finger, the live sets using it (a non-zero coefficient), flat:
  // finger i's are using_[first_[i] .. first_[i + 1]), counted then filled.
  void by_finger(std::size_t fingers) {
    first_.assign(fingers + 1, 0);
    const LargeArray<TorqueRow>& rows = closure_.torques();
    for (const Live& set : live_)
      for (std::size_t slot = 0; slot < 3; ++slot)
        if (rows[set.index].coef[slot] != 0) ++first_[rows[set.index].finger[slot] + 1];
    for (std::size_t i = 1; i < first_.size(); ++i) first_[i] += first_[i - 1];
    using_.resize(first_.back());
    std::vector<std::size_t> next(first_.begin(), first_.end() - 1);
    for (std::size_t k = 0; k < live_.size(); ++k)
      for (std::size_t slot = 0; slot < 3; ++slot)
        if (rows[live_[k].index].coef[slot] != 0)
          using_[next[rows[live_[k].index].finger[slot]]++] = static_cast<std::uint32_t>(k);
  }

  // In LargeArrays: on the star family's high corner most of the 81 440
  // sets count, and ordinary pages for these arrays doubled a CLI solve's
  // page faults (553 -> 1 346 at N = 64).
  const ClosureModel& closure_;
  int need_;
  LargeArray<Live> live_;              // the sets that counted at the first corner, by increasing index
  std::size_t alive_ = 0;              // of them, those that count now
  std::vector<std::size_t> first_;     // by finger, where its entries of using_ start
  LargeArray<std::uint32_t> using_;    // indices into live_
};

}  // namespace

std::vector<Interval> grow_regions(const Problem& problem, const ClosureModel& closure,
                                   std::vector<Interval> box) {
  if (closure.forces_span() != Closure::fc) return box;
  const int o = closure.model().orientation;
  CornerTorques low(closure, closure.low_corner(box), +1), high(closure, closure.high_corner(box), -1);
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
