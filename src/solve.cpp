#include "fcregions/solve.hpp"

#include <chrono>
#include <stdexcept>

#include "fcregions/closure.hpp"
#include "fcregions/global.hpp"
#include "fcregions/grow.hpp"
#include "fcregions/heuristic.hpp"
#include "fcregions/limits.hpp"
#include "fcregions/lp.hpp"
#include "fcregions/optimize.hpp"

namespace fcregions {
namespace {

MethodOutcome run_method(Method method, const SolveContext& context) {
  switch (method) {
    case Method::heuristic: return run_heuristic(context);
    case Method::optimize: return run_optimize(context);
    case Method::lp: return run_lp(context);
    case Method::global: return solve_global(context);
  }
  throw std::logic_error("unknown method");
}

}  // namespace

std::string to_string(Method m) {
  switch (m) {
    case Method::heuristic: return "heuristic";
    case Method::optimize: return "optimize";
    case Method::lp: return "lp";
    case Method::global: break;
  }
  return "global";
}

std::optional<Method> method_from_string(const std::string& name) {
  for (Method m : kAllMethods)
    if (to_string(m) == name) return m;
  return std::nullopt;
}

Result solve(const Problem& problem, Method method) {
  if (auto why = limits::refusal(problem, method)) throw InputError("fingers", *why);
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
  const FastClosure closure(model);
  if (closure.forces_span() != Closure::fc) {
    result.reason = "no grasp on these edges is FC: the finger forces cannot positively span the plane";
    return finish(result);
  }
  MethodOutcome outcome = run_method(method, SolveContext{problem, closure, allowed});
  result.details = std::move(outcome.details);
  if (!outcome.box) {
    result.reason = std::move(outcome.reason);
    return finish(result);
  }
  const std::vector<Interval> box = grow_regions(problem, closure, *outcome.box);
  result.status = Status::found;
  for (std::size_t i = 0; i < box.size(); ++i) result.regions.push_back({i, box[i]});
  finish(result);
  // Certification is not part of the method's time.
  const bool fast_ok = closure.certify(box).closure != Closure::not_fc;
  const bool lp_ok = certify_box(model, box).closure != Closure::not_fc;
  result.certified = fast_ok && lp_ok && !constraint_violation(problem, box);
  return result;
}

}  // namespace fcregions
