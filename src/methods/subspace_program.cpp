#include "methods/subspace_program.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fcregions {
namespace {

using nlopt_program::Row;

// The fingers whose ends are variables, in the order of their variables:
// those of the chains of `order`, then those in a distance limit, then
// (every_end) the others.
std::vector<std::size_t> fingers_with_ends(const EdgeOrder& order, const std::vector<DistanceLimit>& distances,
                                           bool every_end, std::size_t fingers) {
  std::vector<std::size_t> slotted;
  for (const std::vector<std::size_t>& chain : order) slotted.insert(slotted.end(), chain.begin(), chain.end());
  std::vector<std::size_t> more;
  for (const DistanceLimit& d : distances) more.insert(more.end(), {d.i, d.j});
  if (every_end)
    for (std::size_t f = 0; f < fingers; ++f) more.push_back(f);
  for (std::size_t f : more)
    if (std::find(slotted.begin(), slotted.end(), f) == slotted.end()) slotted.push_back(f);
  return slotted;
}

}  // namespace

SubspaceProgram::SubspaceProgram(const Algorithm2& algorithm, const Problem& limited,
                                 const std::vector<Interval>& allowed, const EdgeOrder& order, bool every_end)
    : RegionProgram(limited, algorithm.step1_fingers().size() + algorithm.step5_size(),
                    fingers_with_ends(order, limited.distances, every_end, allowed.size())),
      algorithm_(algorithm),
      m1_(algorithm.step1_fingers().size()),
      m_(m1_ + algorithm.step5_size()) {
  bounds(allowed);
  rows(allowed, order);
}

std::vector<double> SubspaceProgram::step1(const std::vector<double>& x) const {
  std::vector<double> s;
  for (std::size_t a = 0; a < m1_; ++a) s.push_back(x[a] * L_);
  return s;
}

Vec2 SubspaceProgram::y_of(const std::vector<double>& x) const {
  if (m_ - m1_ == 1) return algorithm_.point_y({x[m1_] * L_});
  return {x[m1_], x[m1_ + 1]};
}

std::vector<double> SubspaceProgram::start(const Algorithm2::Run& run) const {
  const std::size_t n = size();
  std::vector<double> x(n, 0.0);
  for (std::size_t a = 0; a < m1_; ++a) x[a] = run.step1[a] / L_;
  if (m_ - m1_ == 1) {
    x[m1_] = algorithm_.step5_of(run.y)[0] / L_;
  } else {
    x[m1_] = run.y.x();
    x[m1_ + 1] = run.y.y();
  }
  for (std::size_t f = 0; f < limited_.fingers.size(); ++f)
    if (slot(f) >= 0) {
      x[slot(f)] = run.placement.box[f].lo / L_;
      x[slot(f) + 1] = run.placement.box[f].hi / L_;
    }
  x[n - 1] = run.placement.min_length / L_;
  for (std::size_t v = 0; v < n; ++v) x[v] = std::clamp(x[v], lower()[v], upper()[v]);
  return x;
}

std::vector<Interval> SubspaceProgram::regions_at(const std::vector<double>& q) const {
  std::vector<double> x(size(), 0.0);
  std::copy(q.begin(), q.end(), x.begin());
  const Vec2 nowhere = Vec2::Constant(std::numeric_limits<double>::quiet_NaN());
  std::vector<Interval> r = algorithm_.directional_regions(algorithm_.point_x(step1(x)).value_or(nowhere), y_of(x));
  for (Interval& iv : r) iv = {iv.lo / L_, iv.hi / L_};
  return r;
}

void SubspaceProgram::bounds(const std::vector<Interval>& allowed) {
  for (std::size_t a = 0; a < m1_; ++a) {
    const Interval& iv = allowed[algorithm_.step1_fingers()[a]];
    bound(a, iv.lo / L_, iv.hi / L_);
  }
  bound_ends(allowed);
}

void SubspaceProgram::rows(const std::vector<Interval>& allowed, const EdgeOrder& order) {
  // The pinned ends as affine functions of q, from the construction's
  // values at q = 0 and at the unit points.
  const std::vector<Interval> base = regions_at(std::vector<double>(m_, 0.0));
  std::vector<std::vector<Interval>> unit;
  for (std::size_t k = 0; k < m_; ++k) {
    std::vector<double> q(m_, 0.0);
    q[k] = 1.0;
    unit.push_back(regions_at(q));
  }
  // sign * (the pinned end of finger f) as a row.
  auto end_row = [&](std::size_t f, bool upper, double sign) {
    const double at_zero = upper ? base[f].hi : base[f].lo;
    Row r = constant_row(sign * at_zero);
    for (std::size_t k = 0; k < m_; ++k) r.coef[k] = sign * ((upper ? unit[k][f].hi : unit[k][f].lo) - at_zero);
    return r;
  };
  const std::size_t n = size(), z = n - 1;
  for (std::size_t f = 0; f < allowed.size(); ++f) {
    const bool lo_pinned = std::isfinite(base[f].lo), hi_pinned = std::isfinite(base[f].hi);
    if (slot(f) >= 0) {
      add_length_row(f);
      if (lo_pinned) {  // lo(q) - a <= 0
        Row r = end_row(f, false, 1.0);
        r.coef[slot(f)] -= 1;
        add_row(std::move(r));
      }
      if (hi_pinned) {  // b - hi(q) <= 0
        Row r = end_row(f, true, -1.0);
        r.coef[slot(f) + 1] += 1;
        add_row(std::move(r));
      }
      continue;
    }
    // z - upper + lower <= 0 for every pair of candidate ends.
    std::vector<Row> uppers{constant_row(-allowed[f].hi / L_)}, lowers{constant_row(allowed[f].lo / L_)};
    if (hi_pinned) uppers.push_back(end_row(f, true, -1.0));
    if (lo_pinned) lowers.push_back(end_row(f, false, 1.0));
    for (const Row& u : uppers)
      for (const Row& l : lowers) {
        Row r = constant_row(u.constant + l.constant);
        for (std::size_t v = 0; v < n; ++v) r.coef[v] = u.coef[v] + l.coef[v];
        r.coef[z] += 1;
        add_row(std::move(r));
      }
  }
  for (const std::vector<std::size_t>& chain : order)
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) add_gap_row(chain[k], chain[k + 1]);
}

}  // namespace fcregions
