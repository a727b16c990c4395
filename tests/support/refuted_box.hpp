#pragma once
// A box that must hold a grasp that is not FC (a box longer than an optimum,
// a problem file's not_independent box), asked of each certificate on its
// own: the two-corner certificate (ClosureModel::certify) and the LP's
// (certify_box) both say not_fc, and each counter-example is a grasp of the
// box that is not FC by the LP's verdict and by the fast test (the
// two-corner one's is a corner: one of the box's ends per finger).

#include <string>
#include <vector>

#include "closure/closure_model.hpp"

namespace fcregions::test {

// CHECKs the above; `what` names the box in the failure's message.
void check_refuted(const ClosureModel& closure, const std::vector<Interval>& box, const std::string& what);

}  // namespace fcregions::test
