#pragma once
// A hand's kinematic limits in the solve() pipeline (issue 12;
// docs/kinematics.md sections 2 and 7): the pieces an annulus cuts an edge
// into, and the limits on the distance between two fingertips. The methods
// see ordinary problems, one per combination of pieces, with the distance
// limits that can bind there (optimize keeps them in its NLopt run); a box
// that breaks a limit is shrunk about its centre until it holds. Sound;
// with distance limits the answer is a lower bound, bracketed by an upper
// bound (Result::bounds). Internal (src/fcregions/).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fcregions/method.hpp"
#include "fcregions/problem.hpp"

namespace fcregions::kinematic_limits {

// Whether the problem has a limit that allowed() does not express: a
// workspace with a hole or a distance limit. Without one, solve() runs as
// it always did.
bool active(const Problem& problem);

// The combinations of pieces solve() would visit: the product over the
// fingers of their number of pieces (0 when a finger has none).
double combination_count(const Problem& problem);

// Why the box breaks a limit of the problem that allowed() does not
// express, over the whole box, with the slack tol::kConstraint * L of
// constraint_violation: a region in no single piece of its finger's allowed
// set, or a distance limit, naming the grasp (s_i, s_j) that breaks it and
// its distance. Expects a box that passes constraint_violation's other
// checks (one finite, ordered region per finger).
std::optional<std::string> violation(const Problem& problem, const std::vector<Interval>& box);

// The box that passes every distance limit (within the slack), found by
// shrinking the regions of the fingers in a limit about their centres by a
// common factor (bisection; the boxes are nested, so each limit holds from
// some factor down). Nothing when the centre grasp itself breaks a limit.
std::optional<std::vector<Interval>> fit_distances(const Problem& problem, const std::vector<Interval>& box);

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

}  // namespace fcregions::kinematic_limits
