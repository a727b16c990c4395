#include "geometry/hull_surface.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

namespace fcregions {
namespace {

// The surface's vertices in counter-clockwise order of their force
// direction: for each distinct force the wrench of the largest torque
// (upper) or the least (lower), as indices into the wrenches.
std::vector<std::size_t> polygon_of_forces(const std::vector<Eigen::Vector3d>& w,
                                           const std::vector<std::size_t>& order, bool upper) {
  std::vector<std::size_t> polygon;
  polygon.reserve(order.size());
  for (const std::size_t j : order) {
    // The same force means the same (x, y), exactly; of those, keep the
    // extreme torque.
    if (!polygon.empty() && w[polygon.back()].head<2>() == w[j].head<2>()) {
      if (upper ? w[j].z() > w[polygon.back()].z() : w[j].z() < w[polygon.back()].z()) polygon.back() = j;
      continue;
    }
    polygon.push_back(j);
  }
  // Distinct forces at one angle (a rounding of atan2) are both kept; the
  // support test catches any wrap they upset.
  return polygon;
}

// The sub-polygon from i to j (positions in the counter-clockwise order of
// the surface's vertices, `at` their lifted points, the lower surface
// mirrored) hangs from its base (i, j): its triangle on that base has the
// apex k in (i, j) whose plane through the base no other vertex of the
// sub-polygon lies above. The planes through the base line form a pencil,
// ordered by how high they reach on the side of the sub-polygon, so one
// pass finds the highest; the normal (w_k - w_i) x (w_j - w_i) points up
// because the projection (i, k, j) turns counter-clockwise.
template <class At>
std::size_t highest_apex(const At& at, std::size_t i, std::size_t j) {
  const Eigen::Vector3d wi = at(i), wj = at(j);
  std::size_t apex = i + 1;
  Eigen::Vector3d normal = (at(apex) - wi).cross(wj - wi);
  for (std::size_t k = i + 2; k < j; ++k) {
    const Eigen::Vector3d wk = at(k);
    if (normal.dot(wk - wi) > 0) {
      apex = k;
      normal = (wk - wi).cross(wj - wi);
    }
  }
  return apex;
}

// The cross product of the projections of b - a and c - a: positive when
// (a, b, c) turns counter-clockwise.
double turn(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

}  // namespace

std::vector<std::size_t> angular_order(const std::vector<Eigen::Vector3d>& w) {
  std::vector<double> angle(w.size());
  for (std::size_t k = 0; k < w.size(); ++k) angle[k] = std::atan2(w[k].y(), w[k].x());
  std::vector<std::size_t> order(w.size());
  for (std::size_t k = 0; k < w.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (angle[a] != angle[b]) return angle[a] < angle[b];
    // One angle, two forces an ulp apart: each force's wrenches together.
    return std::tie(w[a].x(), w[a].y(), a) < std::tie(w[b].x(), w[b].y(), b);
  });
  return order;
}

std::vector<Triple> hull_surface(const std::vector<Eigen::Vector3d>& wrenches, const std::vector<std::size_t>& order,
                                 bool upper) {
  const std::vector<std::size_t> polygon = polygon_of_forces(wrenches, order, upper);
  const std::size_t n = polygon.size();
  std::vector<Triple> triangles;
  if (n < 3) return triangles;
  // Work on the upper surface; the lower one is the upper one of the
  // mirror image in the torque.
  const double sign = upper ? 1.0 : -1.0;
  auto at = [&](std::size_t k) {
    const Eigen::Vector3d& w = wrenches[polygon[k]];
    return Eigen::Vector3d(w.x(), w.y(), sign * w.z());
  };
  // The edge (0, n - 1) of the polygon is on the surface; each base's
  // triangle comes from highest_apex, and its two other sides are the
  // bases of the two sub-polygons.
  std::vector<std::pair<std::size_t, std::size_t>> bases{{0, n - 1}};
  triangles.reserve(n - 2);
  while (!bases.empty()) {
    const auto [i, j] = bases.back();
    bases.pop_back();
    if (j - i < 2) continue;
    const std::size_t apex = highest_apex(at, i, j);
    Triple t{polygon[i], polygon[apex], polygon[j]};
    std::sort(t.begin(), t.end());
    triangles.push_back(t);
    bases.push_back({i, apex});
    bases.push_back({apex, j});
  }
  return triangles;
}

std::optional<Triple> surface_above_origin(const std::vector<Eigen::Vector3d>& wrenches, bool upper) {
  return surface_above_origin(wrenches, angular_order(wrenches), upper);
}

std::optional<Triple> surface_above_origin(const std::vector<Eigen::Vector3d>& wrenches,
                                           const std::vector<std::size_t>& order, bool upper) {
  const std::vector<std::size_t> polygon = polygon_of_forces(wrenches, order, upper);
  const std::size_t n = polygon.size();
  if (n < 3) return std::nullopt;
  const double sign = upper ? 1.0 : -1.0;
  auto at = [&](std::size_t k) {
    const Eigen::Vector3d& w = wrenches[polygon[k]];
    return Eigen::Vector3d(w.x(), w.y(), sign * w.z());
  };
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  // The origin must be inside the polygon's closing edge (0, n - 1): on
  // the side of the other vertices.
  if (!(turn(at(n - 1), at(0), origin) > 0)) return std::nullopt;
  std::size_t i = 0, j = n - 1;
  while (j - i >= 2) {
    const std::size_t k = highest_apex(at, i, j);
    const Eigen::Vector3d wi = at(i), wk = at(k), wj = at(j);
    // In the sub-polygon (i .. j) the origin is on the inner side of the
    // base; the chords (i, k) and (k, j) split it into the triangle and
    // the two sub-polygons beyond them.
    // The closed triangle holds it when it is beyond neither chord (on a
    // chord: an antiparallel pair, whose T both triangles on it give).
    const double beyond_ik = turn(wi, wk, origin), beyond_kj = turn(wk, wj, origin);
    if (beyond_ik < 0 && beyond_kj < 0) return std::nullopt;  // rounding says both sides
    if (beyond_ik < 0) {
      j = k;
    } else if (beyond_kj < 0) {
      i = k;
    } else {
      Triple t{polygon[i], polygon[k], polygon[j]};
      std::sort(t.begin(), t.end());
      return t;
    }
  }
  return std::nullopt;
}

}  // namespace fcregions
