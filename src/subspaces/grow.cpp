#include "subspaces/grow.hpp"
#include "model/dependent_sets.hpp"
#include "model/set_cursor.hpp"
#include "base/large_array.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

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

// The sets that count at one corner of the box (the low corner for
// need = +1, the high one for need = -1): need * T not below the critical
// band. Moving an end outwards only lowers need * T of every set
// (docs/theory.md section 9), and so does its rounding (each term c * t
// and each sum of them is rounded monotonically): a set below the band
// never counts again, and is never read after it is found there. A set is
// read at the corner as it is when asked (T_v reads only its own fingers'
// ends, so that is the number a fresh pass gives), not kept up to date as
// the ends move: finger i is unbounded as soon as one set that counts does
// not use it, and the sets read so far are asked first, oldest first. So
// an end reads the sets that count and use that finger ahead of the first
// that does not, and a whole read only where every set that counts uses
// the finger (at an optimum few sets count at a corner: on
// nearregular-mu0.01 at N = 64, 13 of the 87 360 sets have a ccw bound
// that reaches the optimum, which one counting there must). The answer
// does not depend on the order of the reads (an end is unbounded when
// some set that counts does not use its finger, else it moves to the
// largest root), only the number of reads does.
// The sets come from ClosureModel::reaching when it finds them on demand
// (few count at an optimum's corners); else from the model's rows when
// they are made, read from the last: a set of late fingers, which the
// pass reaches last, stays the one that frees the ends before it (on
// alternate-mu0 at N = 64, where 8 614 of the 9 952 sets count at the
// high corner, reading from the first had read every row and 8 673 again,
// the first set not using finger i being one of finger i + 1); else in
// index order as far as the reads go from the model's cursor (a set read
// at the corner as it is then counts exactly when it would still be in a
// list made at the start: a set that stops counting never counts again).
// An end's read that has gone on for kAskAgainFrom sets with as many
// unread asks the surface again (once a corner), at the corner as it is
// then: the sets that count there, all of them, are often few by then,
// and reading the rest would cost every one of them.
class CornerTorques {
 public:
  CornerTorques(const ClosureModel& closure, const std::vector<double>& corner, int need, GrowthReads& reads)
      : closure_(&closure), need_(need), band_(closure.tolerance()), reads_(&reads), side_(need > 0 ? 0 : 1) {
    rows_ = &found_;
    const bool found = adopt(corner);
    ++(found ? reads.surface_found : reads.surface_declined)[side_];
    if (found) return;
    if (closure.has_rows()) {
      rows_ = &closure.torques();
      unread_ = rows_->size();
      return;
    }
    cursor_.emplace(closure.cursor());
    // No more than there are sets (counted, not made; one more for the top set):
    // 4 096 rows are 196 KB, which malloc took from the top of the heap and
    // gave back to the system at every solve (brk, page faults, a TLB
    // flush: 70 % of a solve of the regular 12-gon with 12 fingers at
    // mu = 0.3, whose 452 sets need 22 KB).
    const std::size_t rows = std::min(kCursorRows, closure.set_count() + 1);
    found_.reserve(rows);
    live_.reserve(rows);
    // The surface's set at the corner first, when it counts: room(i) is
    // infinite as soon as a set that counts does not use finger i, which
    // this one settles for all but its own fingers at once (room is a
    // maximum over the sets that count: one read twice changes nothing).
    if (const std::optional<SetRow> top = closure.top_set(corner, need); top && counts(need * top->torque.at(corner))) {
      live_.push_back(0);
      found_.push_back(top->torque);
    }
  }

  // Largest move of finger i's coordinate from `corner` (the corner now)
  // keeping max_v T_v >= 0 (need = +1) or min_w T_w <= 0 (need = -1). A
  // set within the critical band counts as exactly 0 there: at an optimum
  // the binding set sits at 0 up to rounding, and a set that does not
  // involve finger i (slope 0: no limit) must still let it move.
  double room(std::size_t i, const std::vector<double>& corner) {
    double best = 0;
    for (std::size_t k = first_; k < live_.size(); ++k) {
      if (live_[k] == kDropped) continue;
      const TorqueRow& row = (*rows_)[live_[k]];
      const double value = need_ * row.at(corner);
      if (!counts(value)) {
        drop(k);
        continue;
      }
      const double slope = row.coefficient(i);
      if (slope == 0) return kInf;
      best = std::max(best, std::max(value, 0.0) / std::abs(slope));
    }
    // Past the sets read so far: the next ones that count now; the
    // surface asked instead once a long read is under way.
    read_now_ = 0;
    for (;;) {
      while (read_on(corner)) {
        const TorqueRow& row = (*rows_)[live_.back()];
        const double slope = row.coefficient(i);
        if (slope == 0) return kInf;
        best = std::max(best, std::max(need_ * row.at(corner), 0.0) / std::abs(slope));
      }
      if (!ask_now_) break;
      ask_now_ = false;
      const bool found = adopt(corner);
      ++(found ? reads_->long_reads_found : reads_->long_reads_declined)[side_];
      if (found) return room(i, corner);
    }
    compact();  // a whole read: the dropped go
    return best;
  }

 private:
  // Room made at once for the sets that count from the cursor (a few
  // thousand on the star family's high corner, 3 014 at N = 64: grown by
  // doubling, each move a fresh block and its page faults).
  static constexpr std::size_t kCursorRows = 4096;
  // An end's read that has gone on for this many sets (about what the
  // surface costs in reads of made rows), with as many left, stops to ask
  // the surface at the corner as it is then; once a corner (a second
  // question that declines would be the last's cost again).
  static constexpr std::size_t kAskAgainFrom = 512;
  static constexpr std::uint32_t kDropped = std::numeric_limits<std::uint32_t>::max();

  bool counts(double value) const { return !(value < -band_); }

  // Whether the read of one end has gone on for about kAskAgainFrom sets with
  // at least as many left, the first time at this corner: then ask_now_,
  // and the read stops for the surface to be asked.
  bool long_read() {
    if (asked_again_ || ++read_now_ < kAskAgainFrom || unread() < kAskAgainFrom) return false;
    asked_again_ = ask_now_ = true;
    return true;
  }

  // The sets not read yet: the made rows', or the cursor's (counted).
  std::size_t unread() const {
    if (cursor_) return closure_->set_count() - std::min(closure_->set_count(), cursor_->made());
    return unread_;
  }

  // Every set that counts at `corner` as the surface finds them, in place
  // of those read and unread (the sets read that still count are among
  // them); false, and nothing changed, where it declines.
  bool adopt(const std::vector<double>& corner) {
    std::optional<DependentRows> found = closure_->reaching(corner, need_, -band_);
    if (!found) return false;
    found_ = std::move(found->torque);
    rows_ = &found_;
    live_.clear();
    live_.resize(found_.size());
    for (std::size_t k = 0; k < found_.size(); ++k) live_[k] = static_cast<std::uint32_t>(k);
    first_ = 0;
    unread_ = 0;
    cursor_.reset();
    return true;
  }

  // The next set not read yet that counts at `corner`, appended to live_
  // (from the model's rows, the last first, or from the cursor, into
  // found_); false past the last.
  bool read_on(const std::vector<double>& corner) {
    if (long_read()) return false;
    while (unread_ > 0)
      if (long_read()) return false;
      else if (++reads_->rows_read[side_], counts(need_ * (*rows_)[--unread_].at(corner))) {
        live_.push_back(static_cast<std::uint32_t>(unread_));
        return true;
      }
    while (cursor_) {
      if (long_read()) return false;
      ++reads_->cursor_read[side_];
      const std::optional<SetRow> set = cursor_->next();
      if (!set) {
        cursor_.reset();
        break;
      }
      if (!counts(need_ * set->torque.at(corner))) continue;
      live_.push_back(static_cast<std::uint32_t>(found_.size()));
      found_.push_back(set->torque);
      return true;
    }
    return false;
  }

  // Set live_[k] stopped counting: the read starts past it when it was the
  // first; else it is marked, and skipped until the next whole read.
  void drop(std::size_t k) {
    live_[k] = kDropped;
    while (first_ < live_.size() && live_[first_] == kDropped) ++first_;
  }

  void compact() {
    live_.erase(std::remove(live_.begin() + static_cast<std::ptrdiff_t>(first_), live_.end(), kDropped),
                live_.end());
    live_.erase(live_.begin(), live_.begin() + static_cast<std::ptrdiff_t>(first_));
    first_ = 0;
  }

  // In a LargeArray: on the star family's high corner most of the 81 440
  // sets count, and ordinary pages doubled a CLI solve's page faults
  // (553 -> 1 346 at N = 64).
  const ClosureModel* closure_;
  const LargeArray<TorqueRow>* rows_;  // found_, or every set's
  LargeArray<TorqueRow> found_;        // the sets found on demand, or made by the cursor so far
  std::optional<SetCursor> cursor_;    // while it has sets left
  std::size_t unread_ = 0;             // the model's rows [0, unread_) are unread (read from the last)
  bool asked_again_ = false;           // by a long read
  bool ask_now_ = false;               // a long read stopped for it
  std::size_t read_now_ = 0;           // the sets read for the end being read
  int need_;
  double band_;                      // tol::kMargin * L
  GrowthReads* reads_;               // counted
  int side_;                         // the corner's index in reads_
  LargeArray<std::uint32_t> live_;   // the sets that counted when last read, in the order read
  std::size_t first_ = 0;            // live_ before it holds only dropped sets
};

}  // namespace

std::vector<Interval> grow_regions(const Problem& problem, const ClosureModel& closure,
                                   std::vector<Interval> box, GrowthReads* reads) {
  GrowthReads unused;
  if (closure.forces_span() != Closure::fc) return box;
  const int o = closure.model().orientation;
  // The corners as the ends move: an end's move changes its own coordinate
  // of one corner (the same number low_corner(box) or high_corner(box)
  // would read), not made again for every end.
  std::vector<double> corner[2] = {closure.low_corner(box), closure.high_corner(box)};
  GrowthReads& counted = reads ? *reads : unused;
  CornerTorques low(closure, corner[0], +1, counted), high(closure, corner[1], -1, counted);
  for (std::size_t i = 0; i < box.size(); ++i) {
    // The low corner holds finger i's lower end when o = +1, its upper end otherwise.
    for (int need : {+1, -1}) {
      const int direction = need * -o;  // outwards from the box at that end
      CornerTorques& torques = need > 0 ? low : high;
      std::vector<double>& at = corner[need > 0 ? 0 : 1];
      // An end at its limit stays (room is never negative): its sets are not read.
      const double limit = room(problem, box, i, direction);
      if (!(limit > 0)) continue;
      const double step = std::min(limit, torques.room(i, at));
      double& end = direction < 0 ? box[i].lo : box[i].hi;
      end += direction * step;
      at[i] = end;
    }
  }
  return box;
}

}  // namespace fcregions
