#include "quality/quality.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <tuple>

#include "closure/closure_model.hpp"
#include "base/tolerance.hpp"
#include "model/wrench_vectors.hpp"

namespace fcregions {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool in_hemisphere(const Eigen::Vector3d& u, Hemisphere hemisphere) {
  switch (hemisphere) {
    case Hemisphere::up: return u.z() >= 0;
    case Hemisphere::down: return u.z() <= 0;
    case Hemisphere::whole: break;
  }
  return true;
}

// Every wrench on the inner side of the plane u . w = offset (u . w <= offset).
bool supports(const std::vector<Eigen::Vector3d>& wrenches, const Eigen::Vector3d& u, double offset) {
  for (const Eigen::Vector3d& w : wrenches)
    if (u.dot(w) > offset) return false;
  return true;
}

// The wrenches that can be vertices of the hull: of those sharing one force
// (fingers on one edge with one friction), the least and the largest torque
// only. The others lie on the segment between these two, so every plane
// that supports the hull through three non-collinear wrenches also passes
// through three non-collinear ones kept, and the forces, hence the equator,
// are unchanged (docs/quality.md, section 3).
std::vector<Eigen::Vector3d> extreme_torques(std::vector<Eigen::Vector3d> w) {
  std::sort(w.begin(), w.end(), [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::tie(a.x(), a.y(), a.z()) < std::tie(b.x(), b.y(), b.z());
  });
  std::vector<Eigen::Vector3d> kept;
  for (std::size_t k = 0; k < w.size(); ++k) {
    const bool first = k == 0 || w[k].head<2>() != w[k - 1].head<2>();
    const bool last = k + 1 == w.size() || w[k].head<2>() != w[k + 1].head<2>();
    if (first || last) kept.push_back(w[k]);
  }
  return kept;
}

double largest_norm(const std::vector<Eigen::Vector3d>& wrenches) {
  double r = 0;
  for (const Eigen::Vector3d& w : wrenches) r = std::max(r, w.norm());
  return r;
}

}  // namespace

double torque_scale(const Problem& problem) { return problem.torque_scale.value_or(problem.length_scale()); }

std::vector<Eigen::Vector3d> quality_wrenches(const GraspModel& model, double rho, const std::vector<double>& t) {
  std::vector<Eigen::Vector3d> w = wrenches(model, t);
  for (Eigen::Vector3d& x : w) x.z() /= rho;
  return w;
}

Support equator_support(const std::vector<Eigen::Vector3d>& wrenches) {
  std::vector<double> angle;
  angle.reserve(wrenches.size());
  for (const Eigen::Vector3d& w : wrenches) angle.push_back(std::atan2(w.y(), w.x()));
  std::sort(angle.begin(), angle.end());
  // The widest gap between consecutive directions, the last one wrapping
  // round to the first; u bisects it (the direction farthest from every
  // force), and h(u) = cos(G / 2).
  double gap = 2 * kPi - (angle.back() - angle.front()), from = angle.back();
  for (std::size_t k = 1; k < angle.size(); ++k)
    if (angle[k] - angle[k - 1] > gap) {
      gap = angle[k] - angle[k - 1];
      from = angle[k - 1];
    }
  const double middle = from + gap / 2;
  return {std::cos(gap / 2), {std::cos(middle), std::sin(middle), 0.0}};
}

Support min_support(const std::vector<Eigen::Vector3d>& all, Hemisphere hemisphere) {
  // Candidates (docs/quality.md, Theorem 1): the equator, and every plane
  // through three wrenches that supports all of them, oriented either way,
  // whose normal lies in the hemisphere. A plane can only help when its
  // offset is below the best so far, so most are never tested.
  const std::vector<Eigen::Vector3d> wrenches = extreme_torques(all);
  Support best = equator_support(wrenches);
  const double slack = tol::kHullPlane * largest_norm(wrenches);
  const std::size_t n = wrenches.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        const Eigen::Vector3d a = wrenches[j] - wrenches[i], b = wrenches[k] - wrenches[i];
        Eigen::Vector3d u = a.cross(b);
        const double length = u.norm();
        if (!(length > 0)) continue;  // collinear or repeated wrenches: no plane
        u /= length;
        const double offset = u.dot(wrenches[i]);
        for (const double side : {1.0, -1.0}) {
          const Eigen::Vector3d v = side * u;
          const double d = side * offset;
          if (d < best.value && in_hemisphere(v, hemisphere) && supports(wrenches, v, d + slack)) best = {d, v};
        }
      }
  return best;
}

bool planes_reach(const std::vector<Eigen::Vector3d>& all, Hemisphere hemisphere, double q) {
  // min_support's value is the least of the equator and of every candidate
  // plane's offset, whatever the order they are met in; so no candidate
  // below q may support the wrenches. Planes at q or above need no support
  // test, and the first one found below q settles it.
  const std::vector<Eigen::Vector3d> wrenches = extreme_torques(all);
  const double slack = tol::kHullPlane * largest_norm(wrenches);
  const std::size_t n = wrenches.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        const Eigen::Vector3d a = wrenches[j] - wrenches[i], b = wrenches[k] - wrenches[i];
        Eigen::Vector3d u = a.cross(b);
        const double length = u.norm();
        if (!(length > 0)) continue;
        u /= length;
        const double offset = u.dot(wrenches[i]);
        for (const double side : {1.0, -1.0}) {
          const Eigen::Vector3d v = side * u;
          const double d = side * offset;
          if (d < q && in_hemisphere(v, hemisphere) && supports(wrenches, v, d + slack)) return false;
        }
      }
  return true;
}

GraspQuality grasp_quality(const GraspModel& model, double rho, const std::vector<double>& t) {
  const Support s = min_support(quality_wrenches(model, rho, t), Hemisphere::whole);
  return {std::max(0.0, s.value), to_direction(s.direction)};
}

BoxQuality box_quality(const ClosureModel& closure, double rho, const std::vector<Interval>& box) {
  // Every u . w_j(t) is nondecreasing along the box from A to B when
  // u_tau >= 0 and nonincreasing when u_tau <= 0 (docs/quality.md, Lemma 2).
  const std::vector<double> a = closure.low_corner(box), b = closure.high_corner(box);
  const Support up = min_support(quality_wrenches(closure.model(), rho, a), Hemisphere::up);
  const Support down = min_support(quality_wrenches(closure.model(), rho, b), Hemisphere::down);
  const bool up_binds = up.value <= down.value;
  const Support& s = up_binds ? up : down;
  return {std::max(0.0, s.value), up_binds ? a : b, to_direction(s.direction), rho};
}

}  // namespace fcregions
