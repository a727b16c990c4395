#include "fcregions/dependent_sets.hpp"

#include <cmath>

#include "fcregions/tolerance.hpp"

namespace fcregions {

std::vector<double> dependence_weights(const std::vector<Vec2>& f) {
  if (f.size() == 2) {
    if (std::abs(cross(f[0], f[1])) <= tol::kAngle && f[0].dot(f[1]) < 0) return {0.5, 0.5};
    return {};
  }
  if (f.size() != 3) return {};
  // cross(b,c) a + cross(c,a) b + cross(a,b) c = 0 for any three vectors.
  double w[3] = {cross(f[1], f[2]), cross(f[2], f[0]), cross(f[0], f[1])};
  const double sign = w[0] > 0 ? 1.0 : -1.0;
  double sum = 0;
  for (double& x : w) {
    x *= sign;
    if (x <= tol::kAngle) return {};
    sum += x;
  }
  return {w[0] / sum, w[1] / sum, w[2] / sum};
}

std::vector<DependentSet> dependent_sets(const GraspModel& model) {
  const auto& prims = model.primitives;
  const std::size_t n = prims.size();
  std::vector<DependentSet> sets;
  auto add = [&](std::vector<std::size_t> members) {
    std::vector<Vec2> forces;
    for (std::size_t m : members) forces.push_back(prims[m].force);
    std::vector<double> weights = dependence_weights(forces);
    if (weights.empty()) return;
    AffineForm torque{0.0, std::vector<double>(model.finger_count, 0.0)};
    for (std::size_t k = 0; k < members.size(); ++k) {
      const Primitive& p = prims[members[k]];
      torque.constant += weights[k] * p.tau0;
      torque.coef[p.finger] += weights[k] * p.kappa;
    }
    sets.push_back({std::move(members), std::move(weights), std::move(torque)});
  };
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      add({a, b});
      for (std::size_t c = b + 1; c < n; ++c) add({a, b, c});
    }
  return sets;
}

}  // namespace fcregions
