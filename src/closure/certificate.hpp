#pragma once
// The certificate of a box of regions: what solve() sets `certified` from,
// and what every method's polish checks its candidates with.

#include <vector>

#include "closure/closure_model.hpp"
#include "fcregions/problem.hpp"

namespace fcregions {

// What solve() sets `certified` from: `box` is within the constraints (one
// finite interval per finger, see constraint_violation), and neither the
// two-corner certificate nor the LP certificate finds a grasp in it that is
// not FC (critical grasps on its boundary are allowed).
bool passes_certificates(const Problem& problem, const ClosureModel& closure, const std::vector<Interval>& box);

}  // namespace fcregions
