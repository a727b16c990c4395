#include "model/dependent_sets.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>

#include "base/fma_clones.hpp"
#include "base/tolerance.hpp"
#include "geometry/directions.hpp"
#include "model/set_numbers.hpp"
#include "model/side_table.hpp"

namespace fcregions {

namespace {

// The weights of n = 2 or 3 directions into w, or false when they are not
// minimal positively dependent. No allocation: most candidates are not.
// A triple's weight of each force is the sine of its other two, so it
// counts exactly when those two are not parallel within kAngle, decided on
// direction_sine as the pair test decides: a pair of forces is then either a
// dependent pair or inside triples, never both nor neither. The weights
// themselves are taken in the cycle's order, (b, c), (c, a), (a, b); the
// sine in direction_sine's fixed order may differ from them in the last bit,
// which no weight feels but the test at kAngle would.
bool weights_of(const Vec2* f, std::size_t n, double* w) {
  if (n == 2) {
    if (!antiparallel(f[0], f[1])) return false;
    w[0] = w[1] = 0.5;
    return true;
  }
  if (n != 3) return false;
  const double sign = direction_sine(f[1], f[2]) > 0 ? 1.0 : -1.0;
  for (std::size_t k = 0; k < 3; ++k) {
    const double sine = sign * direction_sine(f[(k + 1) % 3], f[(k + 2) % 3]);
    if (!(sine > 0) || tol::lines_parallel(sine)) return false;
  }
  // cross(b,c) a + cross(c,a) b + cross(a,b) c = 0 for any three vectors.
  double sum = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    w[k] = sign * accurate_cross(f[(k + 1) % 3], f[(k + 2) % 3]);
    sum += w[k];
  }
  for (std::size_t k = 0; k < 3; ++k) w[k] /= sum;
  return true;
}

// T_v from the cone edges, scaled by unit_exponent: a positive multiple of
// the torque from unit forces, exact on axis-parallel dyadic data.
AffineForm cone_torque(const GraspModel& model, const std::size_t* members, std::size_t count) {
  const std::vector<Primitive>& prims = model.primitives;
  double w[3];
  cone_weights(prims, members, count, w);
  AffineForm form{0.0, std::vector<double>(model.finger_count, 0.0)};
  for (std::size_t k = 0; k < count; ++k) {
    const Primitive& p = prims[members[k]];
    form.constant += w[k] * p.cone_tau0;
    form.coef[p.finger] += w[k] * model.orientation;
  }
  const PowerOfTwoScale scale(unit_exponent(form.coef));
  form.constant = scale(form.constant);
  for (double& c : form.coef) c = scale(c);
  return form;
}

// The numbers of each ordered pair of primitives (x, y) that the triples
// read, at [x * n + y] (PairNumber), with the sides' screen. Computed once a
// pair instead of once a triple holding it (up to n - 2 of them): the same
// functions of the same two vectors, so the weights are weights_of's and
// cone_weights' to the bit.
// Six fma a pair (three accurate_cross): FMA copies (base/fma_clones.hpp).
FCREGIONS_FMA_CLONES std::vector<PairNumber> every_pair_number(const std::vector<Primitive>& prims) {
  const std::size_t n = prims.size();
  std::vector<PairNumber> pair(n * n);
  for (std::size_t x = 0; x < n; ++x)
    for (std::size_t y = 0; y < n; ++y) pair[x * n + y] = pair_number(prims[x], prims[y]);
  return pair;
}

struct PairNumbers {
  PairNumbers(const std::vector<Primitive>& prims, const SideTable& table)
      : sides(table.view()), n(prims.size()), pair(every_pair_number(prims)) {}

  // triple_weights of the triple whose cycle of pairs (b, c), (c, a), (a, b)
  // is at `cycle`.
  bool weights(const std::size_t cycle[3], double* w, double* cone_w) const {
    const PairNumber* const p[3] = {&pair[cycle[0]], &pair[cycle[1]], &pair[cycle[2]]};
    return triple_weights(p, w, cone_w);
  }

  SideView sides;
  std::size_t n;
  std::vector<PairNumber> pair;
};

// Calls add(members, count, weights, cone_weights) for every minimal
// positively dependent set, in lexicographic order of members (the pair
// {a, b}, then the triples {a, b, c}); the weights are weights_of's, the
// cone weights cone_weights'.
template <class Add>
void for_each_set(const GraspModel& model, const SideTable& sides, Add&& add) {
  const auto& prims = model.primitives;
  const std::size_t n = prims.size();
  const PairNumbers pairs(prims, sides);
  double weights[3], cone_w[3];
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      std::size_t members[3] = {a, b, 0};
      // antiparallel(f_a, f_b), as weights_of tests a pair.
      if (antiparallel_pair(prims[a], prims[b], pairs.pair[a * n + b].sine)) {
        weights[0] = weights[1] = 0.5;
        cone_weights(prims, members, 2, cone_w);
        add(members, 2, weights, cone_w);
      }
      const std::int8_t ab = pairs.sides.at(a, b);
      if (ab == 0) continue;
      pairs.sides.for_each_third(a, b, ab, [&](std::size_t c) {
        const std::size_t cycle[3] = {b * n + c, c * n + a, a * n + b};
        members[2] = c;
        if (pairs.weights(cycle, weights, cone_w)) add(members, 3, weights, cone_w);
      });
    }
}

}  // namespace

std::vector<double> dependence_weights(const std::vector<Vec2>& f) {
  double w[3];
  if (!weights_of(f.data(), f.size(), w)) return {};
  return std::vector<double>(w, w + f.size());
}

std::vector<DependentSet> dependent_sets(const GraspModel& model) {
  const auto& prims = model.primitives;
  std::vector<DependentSet> sets;
  for_each_set(model, SideTable(prims), [&](const std::size_t* members, std::size_t count, const double* weights, const double*) {
    DependentSet set{std::vector<std::size_t>(members, members + count), std::vector<double>(weights, weights + count),
                     AffineForm{0.0, std::vector<double>(model.finger_count, 0.0)},
                     cone_torque(model, members, count)};
    for (std::size_t k = 0; k < count; ++k) {
      const Primitive& p = prims[members[k]];
      set.torque.constant += weights[k] * p.tau0;
      set.torque.coef[p.finger] += weights[k] * p.kappa;
    }
    sets.push_back(std::move(set));
  });
  return sets;
}

DependentRows dependent_rows(const GraspModel& model) { return dependent_rows(model, SideTable(model.primitives)); }

DependentRows dependent_rows(const GraspModel& model, const SideTable& sides) {
  DependentRows rows;
  // Room for about as many sets as the binding instances have (a quarter
  // of the triples: 87 360 of 341 376 at 128 forces), so the rows are not
  // moved as they grow (a fifth of the constructor's time, measured); at
  // most 2^18 sets' room (29 MB) ahead, whatever the hand.
  const std::size_t n = model.primitives.size();
  const std::size_t expected = std::min<std::size_t>(n * n * n / 24 + n, std::size_t{1} << 18);
  rows.members.reserve(expected);
  rows.torque.reserve(expected);
  rows.cone.reserve(expected);
  for_each_set(model, sides, [&](const std::size_t* members, std::size_t count, const double* weights,
                                 const double* cone_w) {
    rows.members.emplace_back();
    SetMembers& m = rows.members.back();  // in place (RowSlots says why)
    for (std::size_t k = 0; k < count; ++k) m.index[k] = static_cast<std::uint32_t>(members[k]);
    m.count = static_cast<std::uint32_t>(count);
    rows.torque.emplace_back();
    rows.cone.emplace_back();
    set_rows(model, members, count, weights, cone_w, rows.torque.back(), rows.cone.back());
  });
  return rows;
}

}  // namespace fcregions
