#include "fcregions/problem.hpp"

#include <cmath>

#include "model/wrench_vectors.hpp"

namespace fcregions {

std::string label(const Primitive& p) {
  const char kind = p.kind == PrimitiveKind::normal ? 'n' : p.kind == PrimitiveKind::left ? 'l' : 'r';
  return std::to_string(p.finger) + kind;
}

std::vector<Eigen::Vector3d> wrenches(const GraspModel& model, const std::vector<double>& s) {
  std::vector<Eigen::Vector3d> w;
  w.reserve(model.primitives.size());
  for (const Primitive& p : model.primitives) w.push_back(wrench(p, s[p.finger]));
  return w;
}

GraspModel build_grasp_model(const Problem& problem) {
  GraspModel model;
  model.finger_count = problem.fingers.size();
  model.length_scale = problem.length_scale();
  model.orientation = problem.polygon.orientation();
  const int o = model.orientation;
  model.primitives.reserve(2 * problem.fingers.size());
  for (std::size_t i = 0; i < problem.fingers.size(); ++i) {
    const Edge& e = problem.polygon.edge(problem.fingers[i].edge);
    const Vec2 arm = e.start - problem.center_of_mass;
    const double arm_n = cross(arm, e.inward), arm_d = cross(arm, e.direction);
    const double mu = problem.friction_of(i);
    // cos(phi) and sin(phi) of phi = atan(mu), without atan: both to an ulp
    // at every mu (cos(atan(mu)) loses 1/mu once mu exceeds 1/epsilon).
    const double h = std::hypot(1.0, mu), c = 1 / h, s = mu / h;
    // `side` = -1 turns the normal counter-clockwise (l), +1 clockwise (r):
    // f = c n + side * o * s d, because n turned by +90 degrees is -o d.
    auto add = [&](PrimitiveKind kind, double side) {
      const Vec2 f = c * e.inward + side * o * s * e.direction;
      const Vec2 g = e.inward + side * o * mu * e.direction;
      model.primitives.push_back({i, kind, f, c * arm_n + side * o * s * arm_d, o * c, g, h, arm_n + side * o * mu * arm_d});
    };
    if (mu == 0) {
      add(PrimitiveKind::normal, 0.0);
    } else {
      add(PrimitiveKind::left, -1.0);
      add(PrimitiveKind::right, +1.0);
    }
  }
  return model;
}

}  // namespace fcregions
