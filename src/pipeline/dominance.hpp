#pragma once
// The dominance rule, stated once: global >= optimize >= heuristic, for the
// answers as solve() returns them. A method that a cheaper one could beat
// takes that one's answer as a seed and keeps the better of its own and the
// seed's:
//  - optimize keeps the heuristic's box when that box, as returned (grown),
//    is longer (growing can leave the subspace NLopt worked in; about 1 % of
//    random problems): heuristic_could_win, longer_of;
//  - global, under distance limits, polishes optimize's and the heuristic's
//    boxes within the limits besides its own (global_seeds, handed to it as
//    SolveContext::seeds);
//  - global, with min_quality q > 0, starts the threshold stage from
//    optimize's boxes too (threshold_seed).
// Without distance limits or a threshold global needs no seed: its answer
// is the exact optimum.

#include <optional>
#include <vector>

#include "closure/closure_model.hpp"
#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"
#include "methods/method.hpp"

namespace fcregions {

// The box solve() returns for an outcome without a threshold: grown within
// the constraints (with kinematic limits the combination search has grown
// and fitted it already); a box outside them is the method's bug, left as
// it is for the certificate to report.
std::vector<Interval> as_returned(const Problem& problem, const ClosureModel& closure, const std::vector<Interval>& box,
                                  bool kinematic);

// Whether the heuristic could end longer than optimize's outcome: no box,
// grown or not, is longer than global's optimum over the whole FC-space
// (exact, and microseconds where optimize takes milliseconds), so an
// outcome within tol::kConstraint of it needs no heuristic run. With
// kinematic limits global's answer is no bound of that kind: always.
bool heuristic_could_win(const Problem& problem, const ClosureModel& closure, const std::vector<Interval>& allowed,
                         const MethodOutcome& optimize, bool kinematic);

// optimize's outcome; or, when the heuristic's box as returned is longer
// by more than the resolution of every length check (tol::kConstraint:
// rounding never swaps them), that box, with optimize's details describing
// the heuristic's construction and keeping NLopt's optimum apart
// (OptimizeDetails::nlopt_min_length).
MethodOutcome longer_of(const Problem& problem, const ClosureModel& closure, bool kinematic, MethodOutcome optimize,
                        MethodOutcome heuristic);

// global's seeds on a context: optimize's and the heuristic's answers there.
Seeds global_seeds(const SolveContext& context);

// The outcome the threshold stage also starts from: optimize's for global
// (with kinematic limits, over their combinations, as solve() runs it), so
// that global never ends below optimize; nothing otherwise.
std::optional<MethodOutcome> threshold_seed(Method method, const Problem& problem, const ClosureModel& closure,
                                            const std::vector<Interval>& allowed, bool kinematic);

}  // namespace fcregions
