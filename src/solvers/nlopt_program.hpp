#pragma once
// What the NLopt programs of optimize (methods/optimize.hpp) and of the
// polish under distance limits (methods/polish.hpp) share: the stops of
// every run, the one way a run is made (optimize_from), affine rows, the
// objective "maximise the last variable" (z), and the distance-limit
// constraints on region ends (the program itself: region_program.hpp).
// Internal.

#include <nlopt.hpp>

#include <vector>

#include "fcregions/problem.hpp"

namespace fcregions::nlopt_program {

// SLSQP stops when a step changes every variable by less than this,
// relative; the variables are of order one (lengths / L). Well below
// tol::kSolver, so the optimum is as exact as its constraints.
inline constexpr double kStepTolerance = 1e-14;
// No NLopt run goes unbounded. SLSQP on optimize's programs (at most a few
// dozen variables, affine constraints) takes 7 evaluations on average, and
// at most 28 on average over one problem's runs (600 random problems); 500
// stops only a run that cycles (NLOPT_MAXEVAL_REACHED, result code 5).
inline constexpr int kMaxEvaluations = 500;
// A second stop, in wall-clock time, for a run whose time is not in its
// evaluations (SLSQP's own linear algebra, a stalled line search). A whole
// solve takes under 10 ms per local run; 1 s never binds in a normal run,
// and must not: a run it stops depends on the machine's speed (result code
// 6, NLOPT_MAXTIME_REACHED, in details.nlopt).
inline constexpr double kMaxSeconds = 1.0;

// An affine constraint constant + coef . x <= 0.
struct Row {
  std::vector<double> coef;
  double constant = 0.0;
};

// An LD_SLSQP run that maximises the last variable, z, within the bounds,
// with the stops above; the caller adds the constraints.
nlopt::opt slsqp_maximising_z(const std::vector<double>& lower, const std::vector<double>& upper);

// An LN_COBYLA run on the threshold programs (derivative-free: the corner
// qualities are piecewise smooth; docs/quality.md section 7.1) within the
// bounds, first steps of `step`, stopping at steps below tol::kSolver *
// step or after a budget per variable plus a floor (every result is
// certified whatever the run returns, so the budget only trades time for
// length); the caller sets the objective and the constraints. `step`
// must be positive (NLopt refuses a zero step).
nlopt::opt cobyla(const std::vector<double>& lower, const std::vector<double>& upper, double step);

// Runs opt from x and returns where it ended: a failed run (NLopt throws)
// keeps its last point, which the caller checks like any other. Every
// NLopt run goes through here; opt's last_optimize_result() and
// get_numevals() tell how it went.
std::vector<double> optimize_from(nlopt::opt& opt, std::vector<double> x);

// The m rows at x into result, and their gradients (n per row) when grad is
// not null: NLopt's mconstraint form.
void rows_at(const std::vector<Row>& rows, unsigned m, double* result, unsigned n, const double* x, double* grad);

// The number of distance constraints of the limits: four per bound.
std::size_t distance_constraint_count(const std::vector<DistanceLimit>& limits);

// The distance constraints of `limits` at x (<= 0 when kept; kinematics.hpp,
// four per bound), in units of L^2, with their gradients (n per constraint)
// when grad is not null. Finger f's region is [x[slot[f]], x[slot[f] + 1]]
// times L.
void distance_constraints(const Problem& problem, const std::vector<DistanceLimit>& limits,
                          const std::vector<int>& slot, double L, std::size_t n, const double* x, double* result,
                          double* grad);

}  // namespace fcregions::nlopt_program
