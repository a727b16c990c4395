#include "fcregions/dependent_sets.hpp"

#include <cmath>
#include <initializer_list>

#include "fcregions/tolerance.hpp"

namespace fcregions {

namespace {

// The weights of n = 2 or 3 directions into w, or false when they are not
// minimal positively dependent. No allocation: most candidates are not.
bool weights_of(const Vec2* f, std::size_t n, double* w) {
  if (n == 2) {
    if (std::abs(cross(f[0], f[1])) > tol::kAngle || f[0].dot(f[1]) >= 0) return false;
    w[0] = w[1] = 0.5;
    return true;
  }
  if (n != 3) return false;
  // cross(b,c) a + cross(c,a) b + cross(a,b) c = 0 for any three vectors.
  w[0] = cross(f[1], f[2]);
  w[1] = cross(f[2], f[0]);
  w[2] = cross(f[0], f[1]);
  const double sign = w[0] > 0 ? 1.0 : -1.0;
  double sum = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    w[k] *= sign;
    if (w[k] <= tol::kAngle) return false;
    sum += w[k];
  }
  for (std::size_t k = 0; k < 3; ++k) w[k] /= sum;
  return true;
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
                     AffineForm{0.0, std::vector<double>(model.finger_count, 0.0)}};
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
