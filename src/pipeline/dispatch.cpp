#include "pipeline/dispatch.hpp"

#include <optional>

#include "fcregions/error.hpp"
#include "global/global.hpp"
#include "methods/heuristic.hpp"
#include "methods/lp.hpp"
#include "methods/optimize.hpp"
#include "pipeline/dominance.hpp"
#include "pipeline/hand_limits.hpp"

namespace fcregions {

MethodOutcome run_method(Method method, const SolveContext& context) {
  switch (method) {
    case Method::heuristic: return run_heuristic(context);
    case Method::optimize: return run_optimize(context);
    case Method::lp: return run_lp(context);
    case Method::global: {
      SolveContext with_seeds = context;
      with_seeds.seeds = global_seeds;
      return solve_global(with_seeds);
    }
  }
  throw InternalError("unknown method");
}

MethodOutcome run_on_problem(Method method, const Problem& problem, const ClosureModel& closure,
                             const std::vector<Interval>& allowed, bool kinematic) {
  if (!kinematic) return run_method(method, SolveContext{problem, closure, allowed});
  hand_limits::CombinationSearch search(problem, closure);
  while (const std::optional<SolveContext> context = search.next()) search.take(run_method(method, *context));
  return std::move(search).result();
}

}  // namespace fcregions
