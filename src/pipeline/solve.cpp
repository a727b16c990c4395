#include "fcregions/solve.hpp"

#include <chrono>

#include "closure/certificate.hpp"
#include "fcregions/closure.hpp"
#include "fcregions/error.hpp"
#include "global/global.hpp"
#include "subspaces/grow.hpp"
#include "methods/heuristic.hpp"
#include "pipeline/hand_limits.hpp"
#include "pipeline/size_limits.hpp"
#include "methods/lp.hpp"
#include "io/method_details_json.hpp"
#include "methods/optimize.hpp"
#include "quality/quality.hpp"
#include "pipeline/threshold.hpp"
#include "base/tolerance.hpp"
#include "constraints/constraints.hpp"

namespace fcregions {
namespace {

MethodOutcome run_method(Method method, const SolveContext& context) {
  switch (method) {
    case Method::heuristic: return run_heuristic(context);
    case Method::optimize: return run_optimize(context);
    case Method::lp: return run_lp(context);
    case Method::global: {
      SolveContext with_seeds = context;
      with_seeds.seeds = [](const SolveContext& c) { return Seeds{run_optimize(c), run_heuristic(c)}; };
      return solve_global(with_seeds);
    }
  }
  throw InternalError("unknown method");
}

// The box solve() returns for an outcome without a threshold: grown
// within the constraints (with kinematic limits run_combinations has grown
// and fitted it already); a box outside them is the method's bug, left as
// it is for the certificate to report.
std::vector<Interval> as_returned(const Problem& problem, const ClosureModel& closure, const std::vector<Interval>& box,
                                  bool kinematic) {
  return constraint_violation(problem, box) || kinematic ? box : grow_regions(problem, closure, box);
}

double returned_length(const Problem& problem, const ClosureModel& closure, const MethodOutcome& o, bool kinematic) {
  return o.box ? min_length(as_returned(problem, closure, *o.box, kinematic)) : 0.0;
}

// Whether the heuristic could end longer than optimize's outcome: no box,
// grown or not, is longer than global's optimum over the whole FC-space
// (exact, and microseconds where optimize takes milliseconds), so an
// outcome within tol::kConstraint of it needs no heuristic run. With
// kinematic limits global's answer is no bound of that kind: always.
bool heuristic_could_win(const Problem& problem, const ClosureModel& closure, const std::vector<Interval>& allowed,
                         const MethodOutcome& optimize, bool kinematic) {
  if (kinematic) return true;
  const std::optional<GlobalOptimum> optimum = global_optimum(problem, closure, allowed);
  return optimum && returned_length(problem, closure, optimize, kinematic) <
                        optimum->best.length - tol::kConstraint * problem.length_scale();
}

// optimize's outcome; or, when the heuristic's box as returned is longer
// by more than the resolution of every length check (tol::kConstraint:
// rounding never swaps them), that box, with optimize's details describing
// the heuristic's construction and keeping NLopt's optimum apart
// (OptimizeDetails::nlopt_min_length). Growing can leave the subspace, so a
// shorter construction can grow longer than NLopt's (about 1 % of random
// problems); taking the longer keeps optimize >= heuristic.
MethodOutcome longer_of(const Problem& problem, const ClosureModel& closure, bool kinematic, MethodOutcome optimize,
                        MethodOutcome heuristic) {
  if (!heuristic.box || constraint_violation(problem, *heuristic.box) ||
      !(returned_length(problem, closure, heuristic, kinematic) >
        returned_length(problem, closure, optimize, kinematic) + tol::kConstraint * problem.length_scale()))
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

}  // namespace

Result solve(const Problem& problem, Method method) {
  validate(problem);  // a problem built in code gets the loader's checks
  const auto start = std::chrono::steady_clock::now();
  Result result;
  result.problem = problem.name;
  result.method = to_string(method);
  auto finish = [&](Result& r) -> Result& {
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  };
  std::vector<Interval> allowed;
  for (std::size_t i = 0; i < problem.fingers.size(); ++i) {
    const std::optional<Interval> a = problem.allowed(i);
    if (!a) {
      result.reason = "finger " + std::to_string(i) + " cannot reach its edge: its workspace disk and reach interval miss it";
      return finish(result);
    }
    allowed.push_back(*a);
  }
  const GraspModel model = build_grasp_model(problem);
  if (forces_span_plane(model) != Closure::fc) {
    result.reason = "no grasp on these edges is FC: the finger forces cannot positively span the plane";
    return finish(result);
  }
  // The size limits come after the answers that need no method, so only a
  // problem the method would really have to work on is refused.
  if (std::optional<Refusal> why = size_limits::refusal(problem, method)) {
    result.status = Status::refused;
    result.reason = why->reason;
    result.refusal = std::move(why);
    return finish(result);
  }
  const ClosureModel closure(model);
  // With annulus holes or distance limits, the method runs once per
  // combination of pieces and its box comes back grown and fitted.
  const bool kinematic = hand_limits::active(problem);
  const auto run = [&](Method m) {
    return kinematic ? hand_limits::run_combinations(problem, closure,
                                                          [&](const SolveContext& c) { return run_method(m, c); })
                     : run_method(m, SolveContext{problem, closure, allowed});
  };
  MethodOutcome outcome = run(method);
  if (method == Method::optimize && min_quality(problem) == 0 &&
      heuristic_could_win(problem, closure, allowed, outcome, kinematic))
    outcome = longer_of(problem, closure, kinematic, std::move(outcome), run(Method::heuristic));
  result.details = std::move(outcome.details);
  if (!outcome.box) {
    result.reason = std::move(outcome.reason);
    return finish(result);
  }
  // With min_quality q > 0 the method's box is brought to q (and grown
  // within it) by the threshold stage, pipeline/threshold.hpp.
  std::optional<ThresholdOutcome> threshold;
  if (min_quality(problem) > 0 && !constraint_violation(problem, *outcome.box)) {
    // global starts from optimize's boxes too: it ends at least as long.
    const std::optional<MethodOutcome> optimize =
        method == Method::global && !kinematic
            ? std::optional<MethodOutcome>(run_optimize(SolveContext{problem, closure, allowed}))
            : std::nullopt;
    threshold = meet_threshold(problem, closure, allowed, method, outcome, kinematic, optimize ? &*optimize : nullptr);
    if (!threshold->box) {
      result.reason = std::move(threshold->reason);
      result.details = counters_only(result.details);  // no construction drew regions
      return finish(result);
    }
    result.threshold = threshold->record;
  }
  result.status = Status::found;
  // A box outside the constraints, or with an end that is not a finite
  // number, is the method's bug: it is neither grown nor certified (NaN
  // would pass the comparisons that should stop it).
  const std::vector<Interval> box = threshold ? *threshold->box : as_returned(problem, closure, *outcome.box, kinematic);
  for (std::size_t i = 0; i < box.size(); ++i) result.regions.push_back({i, box[i]});
  finish(result);
  result.certified = passes_certificates(problem, closure, box);  // not part of the method's time
  if (result.certified) result.quality = box_quality(closure, torque_scale(problem), box);
  // Regions below the threshold are not an answer (box_quality, exact).
  if (threshold) result.certified = result.quality && result.quality->epsilon >= min_quality(problem);
  // The bound: the threshold's (global with min_quality > 0), else the
  // distance limits' (global and lp).
  std::optional<LengthBounds> bounds;
  if (threshold && threshold->upper)
    bounds = LengthBounds{LengthBounds::Kind::proven, *threshold->upper};
  else if (!problem.distances.empty() && (method == Method::global || method == Method::lp))
    bounds = LengthBounds{method == Method::global ? LengthBounds::Kind::proven : LengthBounds::Kind::relaxation,
                          outcome.unfitted};
  if (bounds) {
    // global's polish keeps its certifying rows to within tol::kSolver, so
    // its answer can pass the bound by rounding (a few ulps seen): the gap
    // is then 0. Anything more stays visible as a negative gap.
    const double found = result.min_length(), slack = tol::kConstraint * problem.length_scale();
    if (found > bounds->upper && found <= bounds->upper + slack) bounds->upper = found;
    result.bounds = bounds;
  }
  return result;
}


}  // namespace fcregions
