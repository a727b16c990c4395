#pragma once
// The facet refinement of the threshold stage (threshold.hpp, for optimize
// and global; docs/quality.md section 7.1, step 5): COBYLA over the box of
// equal lengths [A, A + z] with each binding facet plane of the corner
// hulls as its own smooth constraint. Internal.

#include <vector>

#include "fcregions/problem.hpp"
#include "pipeline/threshold_search.hpp"

namespace fcregions {

// From a box that keeps q: the box of equal lengths [A, A + z] refined
// by the facets that bind. Near A the up-hemisphere minimum c_up is the
// smallest distance from the origin to the planes of the hull's facets
// whose normals point up, each the plane through three primitive
// wrenches, a smooth function of at most three fingers' positions
// (likewise c_down at A + z); the minimum of them is what stalls COBYLA on
// c_up itself. So COBYLA maximises z with each facet met so far as its own
// smooth constraint (its plane at least q from the origin), and the
// allowed intervals and the order of shared edges as linear ones. Its end
// is checked exactly: kept when it keeps q and is longer; otherwise the
// facets that bind there join the set (or, with none new, the step
// towards it is halved until it keeps q). Up to kRefineRounds rounds
// (threshold_refine.cpp). The longest box met when longer, else the box.
std::vector<Interval> refine(const ThresholdSearch& search, const std::vector<Interval>& box);

}  // namespace fcregions
