#include "pipeline/dominance.hpp"

#include <variant>

#include "base/tolerance.hpp"
#include "constraints/constraints.hpp"
#include "global/global.hpp"
#include "methods/heuristic.hpp"
#include "methods/optimize.hpp"
#include "pipeline/dispatch.hpp"
#include "subspaces/grow.hpp"

namespace fcregions {
namespace {

double returned_length(const Problem& problem, const ClosureModel& closure, const MethodOutcome& o, bool kinematic) {
  return o.box ? min_length(as_returned(problem, closure, *o.box, kinematic)) : 0.0;
}

}  // namespace

std::vector<Interval> as_returned(const Problem& problem, const ClosureModel& closure, const std::vector<Interval>& box,
                                  bool kinematic) {
  return constraint_violation(problem, box) || kinematic ? box : grow_regions(problem, closure, box);
}

bool heuristic_could_win(const Problem& problem, const ClosureModel& closure, const std::vector<Interval>& allowed,
                         const MethodOutcome& optimize, bool kinematic) {
  if (kinematic) return true;
  const std::optional<GlobalOptimum> optimum = global_optimum(problem, closure, allowed);
  return optimum && tol::longer(optimum->best.length, returned_length(problem, closure, optimize, kinematic),
                                problem.length_scale());
}

MethodOutcome longer_of(const Problem& problem, const ClosureModel& closure, bool kinematic, MethodOutcome optimize,
                        MethodOutcome heuristic) {
  if (!heuristic.box || constraint_violation(problem, *heuristic.box) ||
      !tol::longer(returned_length(problem, closure, heuristic, kinematic),
                   returned_length(problem, closure, optimize, kinematic), problem.length_scale()))
    return optimize;
  // With kinematic limits and no combination tried there are no details.
  auto* found = std::get_if<OptimizeDetails>(&optimize.details);
  OptimizeDetails& details = found ? *found : optimize.details.emplace<OptimizeDetails>();
  const auto& from = std::get<HeuristicDetails>(heuristic.details);
  details.nlopt_min_length = optimize.box ? details.subspace_min_length.value_or(0.0) : 0.0;
  details.subspace = from.subspace;
  details.subspace_min_length = from.subspace_min_length;
  details.choices = from.choices;
  details.nlopt = NloptSummary{};
  optimize.box = heuristic.box;
  optimize.reason.clear();
  return optimize;
}

Seeds global_seeds(const SolveContext& context) { return Seeds{run_optimize(context), run_heuristic(context)}; }

std::optional<MethodOutcome> threshold_seed(Method method, const Problem& problem, const ClosureModel& closure,
                                            const std::vector<Interval>& allowed, bool kinematic) {
  if (method != Method::global) return std::nullopt;
  return run_on_problem(Method::optimize, problem, closure, allowed, kinematic);
}

}  // namespace fcregions
