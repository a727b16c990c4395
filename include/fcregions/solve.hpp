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


}  // namespace fcregions
