#pragma once
// Solving a problem: one entry point over every method, and the pipeline
// they share (kinematic feasibility, growing, certification, timing).

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fcregions/fast_closure.hpp"
#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"

namespace fcregions {

enum class Method { heuristic, optimize, lp, global };
std::string to_string(Method m);
std::optional<Method> method_from_string(const std::string& name);
inline constexpr Method kAllMethods[] = {Method::heuristic, Method::optimize, Method::lp, Method::global};

// What one method found before the shared pipeline: its best box (one
// interval per finger, within the constraints and independent), or nothing
// and why; plus what produced it (subspace, choices, solver codes).
struct MethodOutcome {
  std::optional<std::vector<Interval>> box;
  std::string reason;
  nlohmann::json details = nlohmann::json::object();
};

// What every method may assume: each finger has an allowed interval
// (`allowed[i]`, already cut by reach and workspace) and the force
// directions positively span the plane.
struct SolveContext {
  const Problem& problem;
  const FastClosure& closure;
  std::vector<Interval> allowed;
};

// Runs `method`, grows the regions it found, certifies them with both the
// two-corner certificate and the LP certificate, and times it all. A result
// whose certificate fails has `certified == false`: that is a bug. Throws
// InputError (field "fingers") for a problem beyond the method's size limits
// (limits.hpp).
Result solve(const Problem& problem, Method method);

}  // namespace fcregions
