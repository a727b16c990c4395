#include "global/bound_order.hpp"

#include <cmath>
#include <limits>

#include "fcregions/error.hpp"

namespace fcregions {
namespace {


// Newton steps towards the largest bound: each moves to the top set's
// bound at the last point, which the largest bound is at least; a few
// suffice (the steps stop when the top set's bound does not rise).
constexpr int kNewtonSteps = 16;

// The first band reaches this fraction of the way from the largest bound
// down to the floor; each next one four times as far.
constexpr double kFirstBand = 1.0 / 64;

// How many times a band the surface is not selective for is halved (its
// lower end moved half way up) before every set is read for it.
constexpr int kBandHalvings = 3;

}  // namespace

// The grasp (arc lengths) at frame point hi - z (ccw) or lo + z (cw).
std::vector<double> OnDemandOrder::grasp(double z) const {
  const std::vector<double>& ends = ccw_ ? lp_->frame_hi() : lp_->frame_lo();
  const int o = closure_->model().orientation;
  std::vector<double> t(ends.size());
  for (std::size_t i = 0; i < ends.size(); ++i) t[i] = o * (ccw_ ? ends[i] - z : ends[i] + z);
  return t;
}

double OnDemandOrder::bound(const TorqueRow& cone) const {
  double ccw, cw;
  lp_->bounds(cone, ccw, cw);
  return ccw_ ? ccw : cw;
}

// The largest bound, or about it (a wrap that rounding bent may name a set
// below the top): `from` when the top set's bound does not beat it.
double OnDemandOrder::top_bound(double from) const {
  double z = from;
  for (int step = 0; step < kNewtonSteps && z < lp_->length_cap(); ++step) {
    const std::optional<SetRow> top = closure_->top_set(grasp(z), sign());
    if (!top) break;
    const double b = bound(top->cone);
    if (!(b > z)) break;
    z = b;
  }
  return z;
}

// The largest bound, and the first band below it when the surface is
// selective for it (false, and no set made, when it is not).
bool OnDemandOrder::start(double stop) {
  const double base = std::max(floor_, stop);
  top_ = top_bound(base);
  if (top_ >= lp_->length_cap() && !closure_->has_rows()) {
    ties_.emplace(closure_->cursor());
    return true;
  }
  width_ = (top_ - base) * kFirstBand;
  return next_band(stop, false);
}

std::optional<Candidate> OnDemandOrder::at(std::size_t k, double stop) {
  const double cap = lp_->length_cap();
  while (served_.size() <= k) {
    if (band_next_ < band_.size()) {
      const Pending& p = band_[band_next_++];
      const std::optional<SetRow> row = set_row_of(closure_->model(), p.members.begin(), p.members.count);
      // The members are a set's: each_reaching or rows() made it from them.
      if (!row) throw InternalError("bound order: a band's members make no set");
      served_.push_back({table_->add(*row), p.bound});
      continue;
    }
    if (ties_) {
      if (!(cap > stop)) return std::nullopt;  // no bound exceeds the cap
      if (next_tie()) continue;
      // The sets at the cap are served: the bands below it follow.
      ties_.reset();
      upper_ = std::nextafter(cap, 0.0);
      width_ = (cap - std::max(floor_, stop)) * kFirstBand;
    }
    // Every set not served has a bound of at most upper_: the loops stop
    // at the first of them when that is not above `stop`.
    if (exhausted_ || !(upper_ > stop)) return std::nullopt;
    next_band(stop, true);
  }
  return served_[k];
}

bool OnDemandOrder::next_tie() {
  const double cap = lp_->length_cap();
  while (const std::optional<SetRow> set = ties_->next()) {
    const double b = bound(set->cone);
    if (b >= cap && b > floor_) {
      served_.push_back({table_->add(*set), b});
      return true;
    }
  }
  return false;
}

// The sets with a bound in (lower, upper_], lower = top_ - width_ (or the
// base, the loops' stop or the floor, when that is higher: the last band),
// sorted into band_ (served from there as the walk asks); the band after
// it reaches four times as far. A band the surface is not selective for is
// narrowed (kBandHalvings), and read from every set when it still is not;
// the first (`read_all` false) is neither: false, and nothing made, so that
// the order is read from every set at once (BoundOrder).
bool OnDemandOrder::next_band(double stop, bool read_all) {
  const double base = std::max(floor_, stop);
  double lower = top_ - width_;
  // Also when the top is unknown or not above base, and when the reach is
  // not positive (a floor above the cap, which the search never asks).
  const bool last = !(lower > base) || !(width_ > 0);
  if (last) {
    lower = base;
    exhausted_ = true;
  }
  band_.clear();
  band_next_ = 0;
  if (lower < lp_->length_cap()) {  // no bound exceeds the cap
    const auto offer = [&](const SetMembers& members, const TorqueRow& cone) {
      const double b = bound(cone);
      if (b > lower && b <= upper_) band_.push_back({b, set_key(members), members});
    };
    const auto reaching = [&] {
      return closure_->each_reaching(grasp(lower), sign(), -closure_->tolerance(),
                                     [&](const SetRow& set) { offer(set.members, set.cone); });
    };
    // A band the surface is not selective for (each_reaching then makes no
    // set) has its lower end moved half way up, up to kBandHalvings times,
    // before every set is read for it; not the last band (down to the
    // base), which would only leave the rest for more bands, nor once every
    // set has been made (each_reaching then declines at once). The next
    // band reaches as far as it would have (width_ is not narrowed), so the
    // bands still reach the base in as many steps.
    const double top = std::min(upper_, top_);
    bool found = reaching();
    if (!found && !read_all) return false;
    for (int h = 0; !found && !last && !closure_->has_rows() && h < kBandHalvings; ++h) {
      const double half_way = lower + (top - lower) / 2;
      if (!(half_way > lower && half_way < top)) break;
      lower = half_way;
      found = reaching();
    }
    if (!found) {
      const DependentRows& rows = closure_->rows();
      for (std::size_t k = 0; k < rows.members.size(); ++k) offer(rows.members[k], rows.cone[k]);
    }
  }
  std::sort(band_.begin(), band_.end(), [](const Pending& a, const Pending& b) {
    return a.bound > b.bound || (a.bound == b.bound && a.key < b.key);
  });
  // Every set above upper_ has been served: a band above the cap (none of
  // its bounds) leaves upper_ where the ties at the cap put it.
  upper_ = std::min(upper_, lower);
  width_ *= 4;
  return true;
}

}  // namespace fcregions
