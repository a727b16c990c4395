#pragma once
// The NLopt program over region ends that optimize (methods/optimize.hpp)
// and the polish under distance limits (methods/polish.hpp) both solve:
// maximise the min length z over the ends a_f, b_f of regions, subject to
// affine rows (each region at least z long, the order of fingers on shared
// edges, and what the caller adds: the construction's ends or the corner
// torques) and the distance limits as smooth constraints with exact
// gradients (kinematics.hpp, four per bound).
//
// Variables, every length / L: x = [the caller's leading variables (none
// for the polish; Algorithm 2's free choices for optimize), then a_f, b_f of
// each finger with ends, in the order given, then z]; every row is <= 0.
// The caller adds its rows and bounds; the variables are unbounded until
// then. Internal.

#include <nlopt.hpp>

#include <vector>

#include "fcregions/problem.hpp"
#include "solvers/nlopt_program.hpp"

namespace fcregions {

class RegionProgram {
 public:
  // `limited`: the problem with the distance limits the program keeps; it
  // must outlive the program. `with_ends`: the fingers whose ends are
  // variables, in the order of their variables.
  RegionProgram(const Problem& limited, std::size_t leading, const std::vector<std::size_t>& with_ends);

  std::size_t size() const { return n_; }
  const std::vector<nlopt_program::Row>& rows() const { return rows_; }
  const std::vector<double>& lower() const { return lower_; }
  const std::vector<double>& upper() const { return upper_; }
  // The index of a_f (b_f follows), -1 when finger f's ends are no variables.
  int slot(std::size_t f) const { return slot_[f]; }
  // Whether every coefficient is a finite number (not so when a
  // construction overflows): NLopt runs only on programs that are.
  bool finite() const;

  // The rows and the distance limits as NLopt's constraints on `opt`, each
  // kept to within tol::kSolver; the program must outlive `opt`'s runs.
  void constrain(nlopt::opt& opt) const;
  // LD_SLSQP maximising z within the bounds and under constrain().
  nlopt::opt slsqp() const;

  // The regions [a_f, b_f] at x, one per finger (every finger's ends must
  // be variables).
  std::vector<Interval> ends(const std::vector<double>& x) const;
  // The regions of the fingers in a distance limit at x, cut to `box`; the
  // other regions as in `box`.
  std::vector<Interval> with_limited_ends(const std::vector<double>& x, std::vector<Interval> box) const;

  // The distance constraints at x (<= 0 when kept), in units of L^2, and
  // their gradients (size() per constraint) when `grad` is not null.
  void distance_constraints(double* result, const double* x, double* grad) const;
  std::size_t distance_constraint_count() const;

 protected:
  // A row of no coefficients.
  nlopt_program::Row constant_row(double constant) const;
  void add_row(nlopt_program::Row row) { rows_.push_back(std::move(row)); }
  // z - b_f + a_f <= 0: finger f's region is at least z long.
  void add_length_row(std::size_t f);
  // b_p + min_gap - a_q <= 0: finger q's region follows p's on their edge.
  void add_gap_row(std::size_t p, std::size_t q);
  // Variable v within [lo, hi] (in units of L already).
  void bound(std::size_t v, double lo, double hi);
  // Both ends of every finger with ends within its allowed interval.
  void bound_ends(const std::vector<Interval>& allowed);

  const Problem& limited_;
  double L_;

 private:
  std::size_t n_;
  std::vector<int> slot_;
  std::vector<nlopt_program::Row> rows_;
  std::vector<double> lower_, upper_;
};

}  // namespace fcregions
