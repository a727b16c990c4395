#pragma once
// A hand's kinematic limits in the solve() pipeline (issue 12;
// docs/kinematics.md sections 2 and 7): the pieces an annulus cuts an edge
// into, and the limits on the distance between two fingertips. The methods
// see ordinary problems, one per combination of pieces, with the distance
// limits that can bind there (optimize keeps them in its NLopt run); a box
// that breaks a limit is shrunk about its centre until it holds. Sound;
// with distance limits the answer is a lower bound, bracketed by an upper
// bound (Result::bounds). The checks of a box against the limits, and the
// fitting of a box to them, are constraints/constraints.hpp.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "methods/method.hpp"
#include "fcregions/problem.hpp"

namespace fcregions::hand_limits {

// Whether the problem has a limit that allowed() does not express: a
// workspace with a hole or a distance limit. Without one, solve() runs as
// it always did.
bool active(const Problem& problem);

// The combinations of pieces solve() would visit: the product over the
// fingers of their number of pieces (0 when a finger has none).
double combination_count(const Problem& problem);


// Runs a method on every combination of pieces, as an ordinary problem
// (each finger's reach its piece, no workspace, no distance limit), by
// decreasing bound, skipping combinations that cannot beat the incumbent;
// each box is grown within its combination (grow_regions) and fitted to the
// distance limits. Returns the best box, already grown, with the details of
// the combination that gave it; or none and why, with the counters of the
// first combination tried (none when none was); and in `unfitted` the
// best min length before fitting (an upper bound on the method's optimum
// under the limits when the method is exact on each combination).
MethodOutcome run_combinations(const Problem& problem, const ClosureModel& closure,
                               const std::function<MethodOutcome(const SolveContext&)>& method);

}  // namespace fcregions::hand_limits
