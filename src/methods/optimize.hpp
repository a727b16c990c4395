#pragma once
// The `optimize` method: NLopt chooses Algorithm 2's free parameters (the
// step-1 arc lengths and the step-5 point Y, algorithm2.hpp) to maximise the
// shortest region, for every convex FC-subspace and every order of the
// fingers on shared edges; the best over all.
//
// Epigraph form: maximise z subject to z <= length_i for every finger, where
// length_i = min(upper ends) - max(lower ends) over the ends that X and Y pin
// down and the allowed interval's, written as one inequality per pair of
// candidate ends; fingers on shared edges get their region ends as extra
// variables, with b_p + min_gap <= a_q along the order. Every constraint is
// affine in the parameters (the lines of action move with their points), so
// the gradients are exact: the Jacobian of the construction is taken once
// from its values at the parameters' unit points.
//
// Global stage: every step-1 choice of the heuristic (with Y at the centre
// of its step-4 polygon, or at widest_y when that is empty) is evaluated;
// local stage: LD_SLSQP from the best two, started feasible (z at the
// start's shortest region), each run stopped after 500 evaluations or 1 s
// at the latest. Deterministic: SLSQP draws no random numbers (and the
// time limit never binds in a normal run). Unlike the heuristic, optimize
// never starts from the LP box (heuristic.hpp), so that its agreement with
// lp stays a check of two independent solvers.
// The box returned is rebuilt from the optimal X and Y by the construction
// itself, so it lies in the subspace whatever the solver's accuracy.
//
// A box replaces the best only when longer by more than tol::kConstraint * L
// (as in the heuristic): rounding never decides between equal optima.
//
// Branch and bound over (subspace, order), by decreasing upper bound
// (Algorithm2::length_bound and the regions laid in Algorithm2::reach): the
// rest is skipped once the bound cannot beat the best found. The bound is
// geometric, not the LP's, so optimize stays independent of lp.
//
// With distance limits (docs/kinematics.md section 7) NLopt keeps them as
// constraints; when no start ends within them, the box found without them
// is polished within them (methods/polish.hpp) and competes as the answer.

#include "methods/method.hpp"

namespace fcregions {

MethodOutcome run_optimize(const SolveContext& context);

}  // namespace fcregions
