#pragma once
// Which method runs, and on what: once on the problem, or, when the hand
// has annuli with holes or distance limits, once per combination of annulus
// pieces (hand_limits.hpp), its box grown and fitted to the limits there.

#include <vector>

#include "closure/closure_model.hpp"
#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"
#include "methods/method.hpp"

namespace fcregions {

// The method on one context. global gets the other methods' answers on the
// same context as its seeds (SolveContext::seeds; dominance.hpp says why).
MethodOutcome run_method(Method method, const SolveContext& context);

// The method on the whole problem: on SolveContext{problem, closure,
// allowed}, or on every combination of pieces when `kinematic`
// (hand_limits::active).
MethodOutcome run_on_problem(Method method, const Problem& problem, const ClosureModel& closure,
                             const std::vector<Interval>& allowed, bool kinematic);

}  // namespace fcregions
