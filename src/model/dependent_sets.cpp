#include "model/dependent_sets.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>

#include "base/tolerance.hpp"
#include "geometry/directions.hpp"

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

// T_v from the members' cone edges (problem.hpp), a positive multiple of the
// torque from unit forces: weights (1, |g_a| / |g_b|) for a pair (so (1, 1)
// when both fingers have the same friction), the cross products of the
// cone edges for a triple, and the whole form scaled by a power of two (no
// rounding) so that its largest coefficient lies in [0.5, 1).
AffineForm cone_torque(const GraspModel& model, const std::size_t* members, std::size_t count) {
  const std::vector<Primitive>& prims = model.primitives;
  double w[3] = {1.0, 1.0, 1.0};
  if (count == 2) {
    w[1] = prims[members[0]].cone_length / prims[members[1]].cone_length;
  } else {
    const Vec2 g[3] = {prims[members[0]].cone_edge, prims[members[1]].cone_edge, prims[members[2]].cone_edge};
    for (std::size_t k = 0; k < 3; ++k) w[k] = accurate_cross(g[(k + 1) % 3], g[(k + 2) % 3]);
    const double sign = w[0] > 0 ? 1.0 : -1.0;
    for (double& x : w) x *= sign;
  }
  AffineForm form{0.0, std::vector<double>(model.finger_count, 0.0)};
  for (std::size_t k = 0; k < count; ++k) {
    const Primitive& p = prims[members[k]];
    form.constant += w[k] * p.cone_tau0;
    form.coef[p.finger] += w[k] * model.orientation;
  }
  double largest = 0;
  for (double c : form.coef) largest = std::max(largest, std::abs(c));
  int exponent = 0;
  std::frexp(largest, &exponent);
  form.constant = std::ldexp(form.constant, -exponent);
  for (double& c : form.coef) c = std::ldexp(c, -exponent);
  return form;
}

}  // namespace

std::vector<double> dependence_weights(const std::vector<Vec2>& f) {
  double w[3];
  if (!weights_of(f.data(), f.size(), w)) return {};
  return std::vector<double>(w, w + f.size());
}

std::vector<DependentSet> dependent_sets(const GraspModel& model) {
  const auto& prims = model.primitives;
  const std::size_t n = prims.size();
  std::vector<DependentSet> sets;
  auto add = [&](std::initializer_list<std::size_t> candidate) {
    std::size_t members[3], count = 0;
    Vec2 forces[3];
    for (std::size_t m : candidate) {
      members[count] = m;
      forces[count++] = prims[m].force;
    }
    double weights[3];
    if (!weights_of(forces, count, weights)) return;
    DependentSet set{std::vector<std::size_t>(members, members + count), std::vector<double>(weights, weights + count),
                     AffineForm{0.0, std::vector<double>(model.finger_count, 0.0)},
                     cone_torque(model, members, count)};
    for (std::size_t k = 0; k < count; ++k) {
      const Primitive& p = prims[members[k]];
      set.torque.constant += weights[k] * p.tau0;
      set.torque.coef[p.finger] += weights[k] * p.kappa;
    }
    sets.push_back(std::move(set));
  };
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      add({a, b});
      for (std::size_t c = b + 1; c < n; ++c) add({a, b, c});
    }
  return sets;
}

}  // namespace fcregions
