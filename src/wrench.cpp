#include "fcregions/wrench.hpp"

#include <cmath>

namespace fcregions {

std::string label(const Primitive& p) {
  const char kind = p.kind == PrimitiveKind::normal ? 'n' : p.kind == PrimitiveKind::left ? 'l' : 'r';
  return std::to_string(p.finger) + kind;
}

std::vector<Eigen::Vector3d> GraspModel::wrenches(const std::vector<double>& s) const {
  std::vector<Eigen::Vector3d> w;
  w.reserve(primitives.size());
  for (const Primitive& p : primitives) w.push_back(p.wrench(s[p.finger]));
  return w;
}

GraspModel build_grasp_model(const Problem& problem) {
  GraspModel model;
  model.finger_count = problem.fingers.size();
  model.length_scale = problem.length_scale();
  model.orientation = problem.polygon.orientation();
  for (std::size_t i = 0; i < problem.fingers.size(); ++i) {
    const Edge& e = problem.polygon.edge(problem.fingers[i].edge);
    const Vec2 arm = e.start - problem.center_of_mass;
    auto add = [&](PrimitiveKind kind, double angle) {
      const double c = std::cos(angle), s = std::sin(angle);
      const Vec2 f(c * e.inward.x() - s * e.inward.y(), s * e.inward.x() + c * e.inward.y());
      model.primitives.push_back({i, kind, f, cross(arm, f), cross(e.direction, f)});
    };
    const double mu = problem.friction_of(i);
    if (mu == 0) {
      add(PrimitiveKind::normal, 0.0);
    } else {
      const double phi = std::atan(mu);
      add(PrimitiveKind::left, phi);
      add(PrimitiveKind::right, -phi);
    }
  }
  return model;
}

}  // namespace fcregions
