#pragma once
// A slow, obviously correct force-closure measure, independent of the LP and
// of the dependent-set machinery, for cross-checks.
//
// A set W of wrenches positively spans R^3 iff it has rank 3 and no plane
// through the origin and two independent wrenches w_a, w_b has all of W on
// one closed side. (If W has rank 3 but does not positively span, its cone
// is a full-dimensional polyhedral cone other than R^3, so it has a facet; a
// facet of a cone is spanned by the generators in it, two of which are
// independent, and its normal is w_a x w_b.) O(n^3) per grasp.

#include <Eigen/Core>
#include <vector>

namespace fcregions::test {

// min over planes through two independent wrenches of the distance of the
// farther side's extreme wrench to the plane (both sides: min(max, -min)).
// Positive iff FC; 0 up to rounding when not FC or critical. Wrenches should
// be of order one (torques divided by the length scale).
double reference_margin(const std::vector<Eigen::Vector3d>& wrenches);

}  // namespace fcregions::test
