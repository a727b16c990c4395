#pragma once
// Solving a problem: one entry point over every method, and the pipeline
// they share (kinematic feasibility, growing, certification, timing). The
// methods themselves are internal (src/fcregions/).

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

// Answers what needs no method (a finger that cannot reach its edge, forces
// that cannot span the plane: `none`), refuses a problem beyond the method's
// size limits (limits.hpp: status `refused`, with the count and its limit),
// otherwise runs `method`, grows the regions it found, certifies them with
// both the two-corner certificate and the LP certificate, and times it all.
// A found result whose certificate fails, or whose regions are outside the
// constraints or not finite, has `certified == false`: that is a bug.
// Throws InputError naming the field when `problem` is not valid
// (validate(), problem.hpp), and InternalError when a solver proves nothing
// where the method owes an answer (a bug; error.hpp).
Result solve(const Problem& problem, Method method);

// What solve() sets `certified` from: `box` is within the constraints (one
// finite interval per finger, see constraint_violation), and neither the
// two-corner certificate nor the LP certificate finds a grasp in it that is
// not FC (critical grasps on its boundary are allowed).
bool passes_certificates(const Problem& problem, const ClosureModel& closure, const std::vector<Interval>& box);

}  // namespace fcregions
