#include "model/set_finder.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "base/tolerance.hpp"
#include "model/set_numbers.hpp"

namespace fcregions {
namespace {

// Rounding allowed for on the filter's numbers, relative to the sizes of
// their terms (the plane's coefficients, the torques): each depth and each
// row's value is a sum of a few products of such numbers (a few eps of
// them), and a computed weight is within a few eps of the exact weight,
// relatively (a ratio of products of the vectors' lengths), so no more
// than that beyond 1/2. 1e-12 covers those hundreds of times over; a larger
// slack only lets more candidates be made and dropped by their own rows.
constexpr double kFilterRounding = 1e-12;

// A candidate triple is first judged by plain cross products: its weights,
// each the cross product of the other two forces, are then off by at most
// 4 delta / (S - 3 delta) (delta = 4.5e-16 bounds a plain cross product's
// error for unit vectors, S the weights' sum before normalising), so where
// S > kPlainSum its T is within 2e-11 of the largest |torque| per weight,
// 6e-11 in all; one found below the floor by more than kPlainMargin times
// the torques' size is not made (making it costs the accurate products of
// its three pairs). Slivers (S below kPlainSum) are always made.
constexpr double kPlainSum = 2e-4;
constexpr double kPlainMargin = 1e-9;

std::uint32_t index32(std::size_t i) { return static_cast<std::uint32_t>(i); }

SetMembers members_of(const std::size_t* m, std::size_t count) {
  SetMembers out;
  for (std::size_t k = 0; k < count; ++k) out.index[k] = index32(m[k]);
  out.count = index32(count);
  return out;
}

}  // namespace

SetFinder::SetFinder(const GraspModel& model)
    : model_(model),
      sides_(model.primitives),
      order_(angular_order(lifted(std::vector<double>(model.finger_count, 0.0), 1.0))) {}

// The pairs by their sine where the side table does not rule them out; the
// triples from the bit rows, every screened triple dependent
// (triple_weights) unless one of its pairs' plain cross products is within
// kSideSlack of kAngle (SideTable::marginal): only those are decided one by
// one.
std::size_t SetFinder::count() const {
  const SideView sides = sides_.view();
  const std::vector<Primitive>& prims = model_.primitives;
  const std::size_t n = prims.size();
  const auto clear_of_angle = [&](std::size_t x, std::size_t y) {
    return sides.at(x, y) != 0 && beyond_angle(prims[x].force, prims[y].force);
  };
  std::size_t count = 0;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      const std::int8_t s = sides.at(a, b);
      // A side beyond kAngle + kSideSlack: the sine is beyond kAngle, no pair.
      if ((s == 0 || (sides.marginal > 0 && !clear_of_angle(a, b))) &&
          antiparallel_pair(prims[a], prims[b], direction_sine(prims[a].force, prims[b].force)))
        ++count;
      if (s == 0) continue;
      count += sides.count_thirds(a, b, s);
      if (sides.marginal == 0) continue;
      sides.for_each_third(a, b, s, [&](std::size_t c) {
        if (clear_of_angle(a, b) && clear_of_angle(b, c) && clear_of_angle(c, a)) return;
        const std::uint32_t m[3] = {index32(a), index32(b), index32(c)};
        if (!set(m, 3)) --count;
      });
    }
  return count;
}

std::optional<SetRow> set_row_of(const GraspModel& model, const std::uint32_t* members, std::size_t count) {
  const std::vector<Primitive>& prims = model.primitives;
  const std::size_t m[3] = {members[0], members[1], count == 3 ? members[2] : 0};
  double weights[3], cone_w[3];
  if (count == 2) {
    const Primitive &a = prims[m[0]], &b = prims[m[1]];
    if (!antiparallel_pair(a, b, direction_sine(a.force, b.force))) return std::nullopt;
    weights[0] = weights[1] = 0.5;
    cone_weights(prims, m, 2, cone_w);
  } else {
    const PairNumber cycle[3] = {pair_number(prims[m[1]], prims[m[2]]), pair_number(prims[m[2]], prims[m[0]]),
                                 pair_number(prims[m[0]], prims[m[1]])};
    const PairNumber* const p[3] = {&cycle[0], &cycle[1], &cycle[2]};
    if (!triple_weights(p, weights, cone_w)) return std::nullopt;
  }
  SetRow row;
  row.members = members_of(m, count);
  set_rows(model, m, count, weights, cone_w, row.torque, row.cone);
  return row;
}

std::optional<SetRow> triangle_set(const GraspModel& model, const Triple& triangle, const std::vector<double>& t,
                                   double sign) {
  const std::uint32_t key[3] = {index32(triangle[0]), index32(triangle[1]), index32(triangle[2])};
  if (std::optional<SetRow> triple = set_row_of(model, key, 3)) return triple;
  std::optional<SetRow> best;
  for (std::size_t skip = 0; skip < 3; ++skip) {
    std::uint32_t pair[2];
    for (std::size_t k = 0, m = 0; k < 3; ++k)
      if (k != skip) pair[m++] = key[k];
    std::optional<SetRow> row = set_row_of(model, pair, 2);
    if (row && (!best || sign * row->torque.at(t) > sign * best->torque.at(t))) best = std::move(row);
  }
  return best;
}

std::vector<Eigen::Vector3d> SetFinder::lifted(const std::vector<double>& t, double sign) const {
  std::vector<Eigen::Vector3d> w;
  w.reserve(model_.primitives.size());
  for (const Primitive& p : model_.primitives) w.emplace_back(p.force.x(), p.force.y(), sign * p.torque(t[p.finger]));
  return w;
}

std::optional<SetRow> SetFinder::top(const std::vector<double>& t, double sign) const {
  const std::optional<Triple> above = surface_above_origin(lifted(t, sign), order_, true);
  if (!above) return std::nullopt;
  return triangle_set(model_, *above, t, sign);
}

// The lifted primitives at t, their order by depth below the plane of the
// surface's triangle above the origin, and the pairs (of ranks in that
// order) whose depths let them be a set's two first members when it
// reaches `floor`; nothing without a plane, or when those pairs close more
// than `limit` triples (each counted from each of its pairs that qualifies:
// at most three times).
std::optional<SetFinder::Shallow> SetFinder::shallow(const std::vector<double>& t, double sign, double floor,
                                                     std::size_t limit) const {
  const std::vector<Primitive>& prims = model_.primitives;
  const std::size_t n = prims.size();
  if (n >= kMaxKeyedPrimitive) return std::nullopt;
  Shallow out;
  out.w = lifted(t, sign);
  const SideView sides = sides_.view();
  const std::vector<Eigen::Vector3d>& w = out.w;
  const std::optional<Triple> above = surface_above_origin(w, order_, true);
  if (!above) return std::nullopt;
  // The plane z = alpha + beta . f through the triangle's lifted points.
  const auto& [a0, b0, c0] = *above;
  Eigen::Vector3d normal = (w[b0] - w[a0]).cross(w[c0] - w[a0]);
  if (normal.z() < 0) normal = -normal;
  if (!(normal.z() > 0)) return std::nullopt;
  const double beta_x = -normal.x() / normal.z(), beta_y = -normal.y() / normal.z();
  const double alpha = w[a0].z() - beta_x * w[a0].x() - beta_y * w[a0].y();
  if (!std::isfinite(alpha) || !std::isfinite(beta_x) || !std::isfinite(beta_y)) return std::nullopt;
  out.size = model_.length_scale;
  for (const Primitive& p : prims) out.size = std::max(out.size, std::abs(p.tau0) + std::abs(p.kappa * t[p.finger]));
  std::vector<double> depth(n);
  for (std::size_t x = 0; x < n; ++x) depth[x] = alpha + beta_x * w[x].x() + beta_y * w[x].y() - w[x].z();
  const double slack = kFilterRounding * (std::abs(alpha) + std::abs(beta_x) + std::abs(beta_y) + out.size);
  const double reach = 2 * (alpha - floor + slack);  // the most two members' depths may sum to
  // The primitives by depth (ties by index): a set is made from its two
  // first members in this order, and so once.
  out.order.resize(n);
  out.rank.resize(n);
  std::iota(out.order.begin(), out.order.end(), std::size_t{0});
  std::sort(out.order.begin(), out.order.end(),
            [&](std::size_t x, std::size_t y) { return depth[x] < depth[y] || (depth[x] == depth[y] && x < y); });
  for (std::size_t r = 0; r < n; ++r) out.rank[out.order[r]] = r;
  const std::vector<std::size_t>& order = out.order;
  std::size_t closing = 0;
  for (std::size_t i = 0; i < n && 2 * depth[order[i]] <= reach; ++i)
    for (std::size_t j = i + 1; j < n && depth[order[i]] + depth[order[j]] <= reach; ++j) {
      out.pairs.emplace_back(i, j);
      if (const std::int8_t s = sides.at(order[i], order[j])) closing += sides.count_closing(order[i], order[j], s);
      if (closing > limit) return std::nullopt;
    }
  return out;
}

bool SetFinder::selective(const std::vector<double>& t, double sign, double floor, std::size_t limit) const {
  return shallow(t, sign, floor, limit).has_value();
}

bool SetFinder::each_reaching(const std::vector<double>& t, double sign, double floor, std::size_t limit,
                              const std::function<void(const SetRow&)>& found) const {
  const std::optional<Shallow> shallow_pairs = shallow(t, sign, floor, limit);
  if (!shallow_pairs) return false;
  const std::vector<Primitive>& prims = model_.primitives;
  const std::vector<Eigen::Vector3d>& w = shallow_pairs->w;
  const std::vector<std::size_t>&order = shallow_pairs->order, &rank = shallow_pairs->rank;
  const double size = shallow_pairs->size;
  const SideView sides = sides_.view();
  const auto keep = [&](const std::optional<SetRow>& row) {
    if (row && sign * row->torque.at(t) >= floor) found(*row);
  };
  for (const std::pair<std::size_t, std::size_t>& ranks : shallow_pairs->pairs) {
    const std::size_t j = ranks.second, x = order[ranks.first], y = order[j];
    const std::uint32_t pair[2] = {index32(std::min(x, y)), index32(std::max(x, y))};
    keep(set(pair, 2));
    const std::int8_t s = sides.at(x, y);
    if (s == 0) continue;
    sides.for_each_closing(x, y, s, [&](std::size_t c) {
      if (rank[c] <= j) return;
      const Vec2 &fx = prims[x].force, &fy = prims[y].force, &fc = prims[c].force;
      const double wx = s * fcregions::cross(fy, fc), wy = s * fcregions::cross(fc, fx);
      const double wc = s * fcregions::cross(fx, fy), sum = wx + wy + wc;
      const double plain_t = (wx * w[x].z() + wy * w[y].z() + wc * w[c].z()) / sum;
      if (sum > kPlainSum && plain_t < floor - kPlainMargin * size) return;
      std::uint32_t m[3] = {index32(x), index32(y), index32(c)};
      std::sort(m, m + 3);
      keep(set(m, 3));
    });
  }
  return true;
}

std::optional<DependentRows> SetFinder::reaching(const std::vector<double>& t, double sign, double floor,
                                                 std::size_t limit) const {
  std::vector<std::pair<std::uint64_t, SetRow>> made;  // (lexicographic key, set)
  if (!each_reaching(t, sign, floor, limit, [&](const SetRow& row) { made.emplace_back(set_key(row.members), row); }))
    return std::nullopt;
  std::sort(made.begin(), made.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  DependentRows out;
  out.members.reserve(made.size());
  out.torque.reserve(made.size());
  out.cone.reserve(made.size());
  for (const auto& [key, row] : made) {
    out.members.push_back(row.members);
    out.torque.push_back(row.torque);
    out.cone.push_back(row.cone);
  }
  return out;
}

}  // namespace fcregions
