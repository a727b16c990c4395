#pragma once
// Solving a problem: one entry point over every method, and the pipeline
// they share (kinematic feasibility, growing, certification, timing). The
// methods (Method, result.hpp) themselves are internal (src/methods/,
// src/global/; the pipeline is src/pipeline/).

#include <optional>
#include <string>
#include <vector>

#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"

namespace fcregions {


// Answers what needs no method (a finger that cannot reach its edge, forces
// that cannot span the plane: `none`), refuses a problem beyond the method's
// size limits (size limits: status `refused`, with the count and its limit),
// otherwise runs `method`, grows the regions it found, certifies them with
// both the two-corner certificate and the LP certificate, and times it all.
// A found result whose certificate fails, or whose regions are outside the
// constraints or not finite, has `certified == false`: that is a bug.
// Throws InputError naming the field when `problem` is not valid
// (validate(), problem.hpp), and InternalError when a solver proves nothing
// where the method owes an answer (a bug; error.hpp).
Result solve(const Problem& problem, Method method);

// What solve() computes beyond the regions and their two certificates.
struct SolveOptions {
  // The result's quality, the worst Ferrari-Canny epsilon over the regions
  // (Result::quality, docs/quality.md): two hemisphere minima over the
  // wrenches at the box's corners, 2 to 15 % of a global call (26 to 90 us
  // at N = 64). Without it a found result has no quality, except under
  // min_quality > 0 (the regions are held to it) and on faces (their
  // certificate computes it). The CLI and the Python package always ask
  // for it: the result file has it.
  bool quality = true;
};

// solve() with options; solve(problem, method) is solve(problem, method, {}).
Result solve(const Problem& problem, Method method, const SolveOptions& options);


}  // namespace fcregions
