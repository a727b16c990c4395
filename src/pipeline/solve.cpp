#include "fcregions/solve.hpp"

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "base/number_text.hpp"
#include "base/tolerance.hpp"
#include "closure/certificate.hpp"
#include "constraints/constraints.hpp"
#include "fcregions/closure.hpp"
#include "io/method_details_json.hpp"
#include "methods/method.hpp"
#include "pipeline/dispatch.hpp"
#include "pipeline/face_solve.hpp"
#include "pipeline/dominance.hpp"
#include "pipeline/hand_limits.hpp"
#include "pipeline/size_limits.hpp"
#include "pipeline/threshold.hpp"
#include "quality/quality.hpp"

namespace fcregions {
namespace {

// Each finger's allowed interval, or why a finger has none.
std::optional<std::string> allowed_intervals(const Problem& problem, std::vector<Interval>& allowed) {
  for (std::size_t i = 0; i < problem.fingers.size(); ++i) {
    const std::optional<Interval> a = problem.allowed(i);
    if (!a)
      return "finger " + std::to_string(i) + " cannot reach its edge: its workspace disk and reach interval miss it";
    allowed.push_back(*a);
  }
  return std::nullopt;
}

// The method's outcome, under the dominance rule (dominance.hpp).
MethodOutcome method_outcome(Method method, const Problem& problem, const ClosureModel& closure,
                             const std::vector<Interval>& allowed, bool kinematic) {
  MethodOutcome outcome = run_on_problem(method, problem, closure, allowed, kinematic);
  if (method == Method::optimize && min_quality(problem) == 0 &&
      heuristic_could_win(problem, closure, allowed, outcome, kinematic))
    outcome = longer_of(problem, closure, kinematic, std::move(outcome),
                        run_on_problem(Method::heuristic, problem, closure, allowed, kinematic));
  return outcome;
}

// The bound on the answer: the threshold's (global with min_quality > 0),
// else the distance limits' (global and lp).
std::optional<LengthBounds> length_bounds(const Problem& problem, Method method, const MethodOutcome& outcome,
                                          const std::optional<ThresholdOutcome>& threshold, double found) {
  std::optional<LengthBounds> bounds;
  if (threshold && threshold->upper)
    bounds = LengthBounds{LengthBounds::Kind::proven, *threshold->upper};
  else if (!problem.distances.empty() && (method == Method::global || method == Method::lp))
    bounds = LengthBounds{method == Method::global ? LengthBounds::Kind::proven : LengthBounds::Kind::relaxation,
                          outcome.unfitted};
  // global's polish keeps its certifying rows to within tol::kSolver, so
  // its answer can pass the bound by rounding (a few ulps seen): the gap
  // is then 0. Anything more stays visible as a negative gap.
  const double slack = tol::kConstraint * problem.length_scale();
  if (bounds && found > bounds->upper && found <= bounds->upper + slack) bounds->upper = found;
  return bounds;
}

// Why the box holds no regions, by the one test of kRegion on the regions
// reported: each method decided on its own number (an LP's z, a
// construction's placement), which can be a rounding apart from the box's
// shortest region, so that a box at kRegion * L came back `found` from one
// method and `none` from another. A box outside the constraints is a
// method's bug, reported uncertified (fill_found).
std::optional<std::string> too_short(const Problem& problem, const std::vector<Interval>& box) {
  const double L = problem.length_scale();
  if (constraint_violation(problem, box) || tol::is_region(min_length(box), L)) return std::nullopt;
  return "no independent regions of positive length: the box found has min length " + exact_number(min_length(box)) +
         ", not above the shortest region reported, " + exact_number(tol::kRegion * L);
}

// The found result's regions, certificate, quality and bounds. A box
// outside the constraints, or with an end that is not a finite number, is
// the method's bug: it is neither grown nor certified (NaN would pass the
// comparisons that should stop it). `finish` stamps the method's time.
template <class Finish>
void fill_found(Result& result, const Problem& problem, const ClosureModel& closure, Method method,
                const MethodOutcome& outcome, const std::optional<ThresholdOutcome>& threshold,
                const std::vector<Interval>& box, bool quality, Finish finish) {
  result.status = Status::found;
  for (std::size_t i = 0; i < box.size(); ++i) result.regions.push_back({i, box[i]});
  finish(result);
  result.certified = passes_certificates(problem, closure, box);  // not part of the method's time
  if (result.certified && (quality || threshold)) result.quality = box_quality(closure, torque_scale(problem), box);
  // Regions below the threshold are not an answer (box_quality, exact).
  if (threshold) result.certified = result.quality && result.quality->epsilon >= min_quality(problem);
  result.bounds = length_bounds(problem, method, outcome, threshold, result.min_length());
}

}  // namespace

Result solve(const Problem& problem, Method method) { return solve(problem, method, SolveOptions{}); }

Result solve(const Problem& problem, Method method, const SolveOptions& options) {
  validate(problem);  // a problem built in code gets the loader's checks
  return problem.has_faces() ? solve_on_faces(problem, method) : solve_on_edges(problem, method, options);
}

Result solve_on_edges(const Problem& problem, Method method, const SolveOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Result result;
  result.problem = problem.name;
  result.method = to_string(method);
  auto finish = [&](Result& r) -> Result& {
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return r;
  };
  std::vector<Interval> allowed;
  if (std::optional<std::string> why = allowed_intervals(problem, allowed)) {
    result.reason = std::move(*why);
    return finish(result);
  }
  // The model makes nothing on construction but the span of the forces
  // (forces_span_plane), read here.
  const ClosureModel closure(build_grasp_model(problem));
  if (closure.forces_span() != Closure::fc) {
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
  // With annulus holes or distance limits, the method runs once per
  // combination of pieces and its box comes back grown and fitted.
  const bool kinematic = hand_limits::active(problem);
  MethodOutcome outcome = method_outcome(method, problem, closure, allowed, kinematic);
  result.details = std::move(outcome.details);
  if (!outcome.box) {
    result.reason = std::move(outcome.reason);
    return finish(result);
  }
  // With min_quality q > 0 the method's box is brought to q (and grown
  // within it) by the threshold stage, pipeline/threshold.hpp.
  std::optional<ThresholdOutcome> threshold;
  if (min_quality(problem) > 0 && !constraint_violation(problem, *outcome.box)) {
    const ThresholdSeed seed = [&] { return threshold_seed(method, problem, closure, allowed, kinematic); };
    threshold = meet_threshold(problem, closure, allowed, method, outcome, kinematic, seed);
    if (!threshold->box) {
      result.reason = std::move(threshold->reason);
      result.details = counters_only(result.details);  // no construction drew regions
      return finish(result);
    }
    result.threshold = threshold->record;
  }
  const std::vector<Interval> box = threshold ? *threshold->box : as_returned(problem, closure, *outcome.box, kinematic);
  if (std::optional<std::string> why = too_short(problem, box)) {
    result.reason = std::move(*why);
    result.details = counters_only(result.details);
    return finish(result);
  }
  fill_found(result, problem, closure, method, outcome, threshold, box, options.quality, finish);
  return result;
}

}  // namespace fcregions
