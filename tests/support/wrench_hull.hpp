#pragma once
// The convex hull of a grasp's primitive wrenches by qhull (Debian's
// libqhull_r), the way the grasp planners GraspIt! and Dex-Net test force
// closure: a grasp is FC when the origin lies strictly inside the hull of
// its primitive wrenches. The distance from the origin to the nearest facet
// is the grasp's quality (the radius of the largest ball about the origin
// inside the hull, Ferrari and Canny's epsilon).
//
// Wrenches are (f_x, f_y, tau / L), L the problem's length scale, so that
// forces and torques are numbers of one order (icrcpp divides torques by
// the largest torque arm for the same reason).

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "fcregions/problem.hpp"

namespace fcregions::test {

// One facet of the hull: normal . w + offset = 0 on it and < 0 inside
// (normal outwards, of unit length); points are indices into the wrenches.
struct HullFacet {
  Eigen::Vector3d normal;
  double offset = 0.0;
  std::vector<int> points;
};

// The primitive wrenches of the grasp t, scaled as above.
std::vector<Eigen::Vector3d> scaled_wrenches(const GraspModel& model, const std::vector<double>& t);

// The facets of the hull (triangulated, qhull's `Qt`); nothing when the
// points do not span R^3 (qhull stops: the initial simplex is flat).
std::optional<std::vector<HullFacet>> wrench_hull(const std::vector<Eigen::Vector3d>& wrenches);

// min over facets of -offset (the quality above); -infinity when the hull
// is flat. Builds no facet list, only reads the offsets.
double hull_quality(const std::vector<Eigen::Vector3d>& wrenches);

// The FC test of GraspIt! and Dex-Net: the origin strictly inside, i.e. the
// quality above tol::kMargin (the wrenches are scaled by L, so the tolerance
// of closure.hpp's margin applies as it is).
bool hull_force_closure(const GraspModel& model, const std::vector<double>& t);

}  // namespace fcregions::test
