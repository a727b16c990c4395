#pragma once
// The `lp` method: the contact-space linear program of each convex
// FC-subspace (box_lp.hpp with nonnegative = sign * sigma and
// nonpositive = sign * epsilon), solved by GLPK for every order of the fingers on shared edges; the best
// box over subspaces and orders. Fingers outside the subspace's four forces
// keep their whole allowed interval, bounded only by min_gap and z.

#include "methods/method.hpp"

namespace fcregions {

MethodOutcome run_lp(const SolveContext& context);

}  // namespace fcregions
