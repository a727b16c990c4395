#pragma once
// The facet refinement of the threshold stage (threshold.hpp, for optimize
// and global; docs/quality.md section 7.1, step 5): an ascent by sequential
// linear programs over the box of equal lengths [A, A + z] with each
// binding facet plane of the corner hulls as its own smooth constraint.
// Internal.

#include <vector>

#include "fcregions/problem.hpp"
#include "pipeline/threshold_search.hpp"

namespace fcregions {

// From a box that keeps q: the box of equal lengths [A, A + z] refined
// by the facets that bind. Near A the up-hemisphere minimum c_up is the
// smallest distance from the origin to the planes of the hull's facets
// whose normals point up, each the plane through three primitive
// wrenches, a smooth function of at most three fingers' positions
// (likewise c_down at A + z); the minimum of them is what stalls a local
// method on c_up itself. So z is maximised with each facet met so far as
// its own smooth constraint (its plane at least q from the origin, its
// gradient in closed form), and the allowed intervals (with an annulus,
// the piece each region starts in) and the order of shared edges as
// linear ones: linear programs in a trust region, with a
// second-order correction where a step breaks a curved facet (Newton's
// method on the facets that bind at a vertex). Its end is checked
// exactly: kept when it keeps q and is longer; otherwise the facets that
// bind there join the set and the next round starts from that end (with
// none new, the refinement ends). Up to kRefineRounds rounds
// (threshold_refine.cpp). The longest box met when longer, else the box.
std::vector<Interval> refine(const ThresholdSearch& search, const std::vector<Interval>& box);

}  // namespace fcregions
