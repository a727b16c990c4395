#include "model/set_finder.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include "base/fma_clones.hpp"
#include "base/tolerance.hpp"
#include "model/set_numbers.hpp"
#include "model/wrench_vectors.hpp"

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

// The end of the ranks a third member c of a set with first members of
// ranks i < j may have when the set reaches the floor (depth[] by rank,
// `reach` as in shallow, `sine` = |f_x x f_y| by the plain cross product).
// T = alpha - sum lambda d, and with d_y >= d_x the sum is at least
// lambda_c d_c + (1 - lambda_c) d_x, so lambda_c (d_c - d_x) <= reach / 2 -
// d_x; and lambda_c = |f_x x f_y| / (the sum of the three |cross
// products|, each at most 1 for unit vectors) >= sine / 3. Hence d_c <= d_x
// + 3 (reach / 2 - d_x) / sine. The sine is taken kSineSlack lower (a
// plain cross product of unit vectors is within about 4.4e-16 of the
// exact one), the factor 3 (1 + kUnitSlack) for the vectors' lengths; the
// depths' own rounding is inside reach's slack, which the factor 3 / sine
// scales with d_c's room. No limit when the sine is not above the slack.
constexpr double kSineSlack = 1e-15;
constexpr double kUnitSlack = 1e-12;

std::size_t third_ranks_end(const std::vector<double>& depth, std::size_t i, std::size_t j, double reach,
                            double sine) {
  const double d_x = depth[i], room = reach / 2 - d_x, lower_sine = sine - kSineSlack;
  if (!(lower_sine > 0) || !(room >= 0)) return depth.size();
  const double deepest = d_x + 3 * (1 + kUnitSlack) * room / lower_sine;
  if (!std::isfinite(deepest)) return depth.size();
  return static_cast<std::size_t>(std::upper_bound(depth.begin() + static_cast<std::ptrdiff_t>(j) + 1, depth.end(),
                                                   deepest) -
                                  depth.begin());
}

}  // namespace

SetFinder::SetFinder(const GraspModel& model)
    : SetFinder(model, angular_order(wrenches(model, std::vector<double>(model.finger_count, 0.0)))) {}

SetFinder::SetFinder(const GraspModel& model, std::vector<std::size_t> angular)
    : model_(model), sides_(model.primitives), order_(std::move(angular)) {}

// The triples that pass the side screen are the cyclic triples of the
// sides (side(a, b) = side(b, c) = side(c, a) != 0), counted without
// visiting them (docs/theory.md section 12.1, "the count"): with x -> y
// for side(x, y) = +1, every triple whose three sides are not 0 is cyclic
// or has one member with two out-edges in it, and sum_x C(out_x, 2) counts
// those members once each and once more each (x, {y, z}) with side(y, z) =
// 0. The triples with a side 0 come from the pairs with side 0 (parallel
// lines: few), by inclusion and exclusion. Every screened triple is a set
// (triple_weights) unless one of its pairs' plain cross products is within
// kSideSlack of kAngle (SideTable::marginal): only those triples are
// decided one by one, each from the first such pair it holds. The pairs are
// the antiparallel pairs among those with side 0 or within kSideSlack.
std::size_t SetFinder::count() const {
  const SideView sides = sides_.view();
  const std::vector<Primitive>& prims = model_.primitives;
  const std::size_t n = prims.size();
  const auto antiparallel = [&](std::size_t x, std::size_t y) {
    return antiparallel_pair(prims[x], prims[y], direction_sine(prims[x].force, prims[y].force));
  };
  const auto row_count = [&](const std::uint64_t* a, const std::uint64_t* b, std::size_t first) {
    std::size_t c = 0;
    for (std::size_t w = first / 64; w < sides.words; ++w) {
      std::uint64_t bits = a[w] & b[w];
      if (w == first / 64) bits &= ~std::uint64_t{0} << (first % 64);
      c += bit_count(bits);
    }
    return c;
  };
  // The y != x with side(x, y) = 0, as bit rows.
  std::vector<std::uint64_t> zero(n * sides.words);
  for (std::size_t x = 0; x < n; ++x)
    for (std::size_t w = 0; w < sides.words; ++w) {
      std::uint64_t bits = ~(sides.out_of(x, 1)[w] | sides.out_of(x, -1)[w]);
      if (w == n / 64) bits &= (std::uint64_t{1} << (n % 64)) - 1;  // no y past the last
      if (w == x / 64) bits &= ~(std::uint64_t{1} << (x % 64));
      zero[x * sides.words + w] = bits;
    }
  const auto pairs_of = [](std::uint64_t k) { return k < 2 ? 0 : k * (k - 1) / 2; };
  std::uint64_t out_pairs = 0, zero_pairs = 0, zero_wedges = 0, zero_triangles = 0, zero_out = 0;
  std::size_t count = 0;
  for (std::size_t x = 0; x < n; ++x) {
    const std::uint64_t* zx = &zero[x * sides.words];
    std::uint64_t out = 0, zeros = 0;
    for (std::size_t w = 0; w < sides.words; ++w) {
      out += bit_count(sides.out_of(x, 1)[w]);
      zeros += bit_count(zx[w]);
    }
    out_pairs += pairs_of(out);
    zero_wedges += pairs_of(zeros);
    for (std::size_t w = (x + 1) / 64; w < sides.words; ++w) {
      std::uint64_t bits = zx[w];
      if (w == (x + 1) / 64) bits &= ~std::uint64_t{0} << ((x + 1) % 64);
      for (; bits != 0; bits &= bits - 1) {
        const std::size_t y = w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits));
        ++zero_pairs;
        zero_out += row_count(sides.into(x, 1), sides.into(y, 1), 0);
        zero_triangles += row_count(zx, &zero[y * sides.words], y + 1);
        if (antiparallel(x, y)) ++count;
      }
    }
  }
  const std::uint64_t m = n;
  const std::uint64_t triples = m < 3 ? 0 : m * (m - 1) * (m - 2) / 6;
  // Triples with no side 0: all less those with one, two or three.
  const std::uint64_t no_zero = triples + zero_wedges - zero_pairs * (m < 2 ? 0 : m - 2) - zero_triangles;
  count += static_cast<std::size_t>(no_zero + zero_out - out_pairs);
  if (sides.marginal == 0) return count;
  const auto clear_of_angle = [&](std::size_t x, std::size_t y) {
    return sides.at(x, y) != 0 && beyond_angle(prims[x].force, prims[y].force);
  };
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      const std::int8_t s = sides.at(a, b);
      if (s == 0 || clear_of_angle(a, b)) continue;
      if (antiparallel(a, b)) ++count;
      sides.for_each_closing(a, b, s, [&](std::size_t c) {
        std::uint32_t mem[3] = {index32(a), index32(b), index32(c)};
        std::sort(mem, mem + 3);
        // Decided from the first of its pairs (m0, m1), (m0, m2), (m1, m2) within kSideSlack.
        const std::uint32_t pairs[3][2] = {{mem[0], mem[1]}, {mem[0], mem[2]}, {mem[1], mem[2]}};
        for (const auto& pair : pairs)
          if (!clear_of_angle(pair[0], pair[1])) {
            if (pair[0] != a || pair[1] != b) return;
            break;
          }
        if (!set(mem, 3)) --count;
      });
    }
  return count;
}

FCREGIONS_FMA_CLONES std::optional<SetRow> set_row_of(const GraspModel& model, const std::uint32_t* members,
                                                      std::size_t count) {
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
  std::iota(out.order.begin(), out.order.end(), std::size_t{0});
  std::sort(out.order.begin(), out.order.end(),
            [&](std::size_t x, std::size_t y) { return depth[x] < depth[y] || (depth[x] == depth[y] && x < y); });
  out.depth.resize(n);
  for (std::size_t r = 0; r < n; ++r) out.depth[r] = depth[out.order[r]];
  out.reach = reach;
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

bool SetFinder::each_reaching(const std::vector<double>& t, double sign, double floor, std::size_t limit,
                              const std::function<void(const SetRow&)>& found) const {
  const std::optional<Shallow> shallow_pairs = shallow(t, sign, floor, limit);
  if (!shallow_pairs) return false;
  const std::vector<Primitive>& prims = model_.primitives;
  const std::size_t n = prims.size();
  const std::vector<Eigen::Vector3d>& w = shallow_pairs->w;
  const std::vector<std::size_t>& order = shallow_pairs->order;
  const std::vector<double>& depth = shallow_pairs->depth;
  const double size = shallow_pairs->size;
  const SideView sides = sides_.view();
  // below[r]: the bit row of the primitives of rank below r.
  std::vector<std::uint64_t> below((n + 1) * sides.words, 0);
  for (std::size_t r = 0; r < n; ++r) {
    std::copy_n(&below[r * sides.words], sides.words, &below[(r + 1) * sides.words]);
    below[(r + 1) * sides.words + order[r] / 64] |= std::uint64_t{1} << (order[r] % 64);
  }
  const auto keep = [&](const std::optional<SetRow>& row) {
    if (row && sign * row->torque.at(t) >= floor) found(*row);
  };
  for (const std::pair<std::size_t, std::size_t>& ranks : shallow_pairs->pairs) {
    const std::size_t i = ranks.first, j = ranks.second, x = order[i], y = order[j];
    const std::int8_t s = sides.at(x, y);
    // A pair clear of kAngle is not parallel, so no antiparallel pair.
    if (s == 0 || !beyond_angle(prims[x].force, prims[y].force)) {
      const std::uint32_t pair[2] = {index32(std::min(x, y)), index32(std::max(x, y))};
      keep(set(pair, 2));
    }
    if (s == 0) continue;
    // The thirds: of rank above j, and not deeper than a set reaching the
    // floor allows (ranks below `end`, docs/theory.md section 12.1).
    const std::size_t end = third_ranks_end(depth, i, j, shallow_pairs->reach,
                                            std::abs(fcregions::cross(prims[x].force, prims[y].force)));
    if (end <= j + 1) continue;
    const std::uint64_t* upto = &below[end * sides.words];
    const std::uint64_t* past_j = &below[(j + 1) * sides.words];
    for (std::size_t word = 0; word < sides.words; ++word)
      for (std::uint64_t bits = sides.closing_word(x, y, s, word) & upto[word] & ~past_j[word]; bits != 0;
           bits &= bits - 1) {
        const std::size_t c = word * 64 + static_cast<std::size_t>(__builtin_ctzll(bits));
        const Vec2 &fx = prims[x].force, &fy = prims[y].force, &fc = prims[c].force;
        const double wx = s * fcregions::cross(fy, fc), wy = s * fcregions::cross(fc, fx);
        const double wc = s * fcregions::cross(fx, fy), sum = wx + wy + wc;
        const double plain_t = (wx * w[x].z() + wy * w[y].z() + wc * w[c].z()) / sum;
        if (sum > kPlainSum && plain_t < floor - kPlainMargin * size) continue;
        std::uint32_t m[3] = {index32(x), index32(y), index32(c)};
        std::sort(m, m + 3);
        keep(set(m, 3));
      }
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
