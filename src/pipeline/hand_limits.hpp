#pragma once
// A hand's kinematic limits in the solve() pipeline (issue 12;
// docs/kinematics.md sections 2 and 7): the pieces an annulus cuts an edge
// into, and the limits on the distance between two fingertips. The methods
// see ordinary problems, one per combination of pieces, with the distance
// limits that can bind there (optimize keeps them in its NLopt run); a box
// that breaks a limit is shrunk about its centre until it holds. Sound;
// with distance limits the answer is a lower bound, bracketed by an upper
// bound (Result::bounds). The checks of a box against the limits, and the
// fitting of a box to them, are constraints/constraints.hpp.

#include <optional>
#include <string>
#include <vector>

#include "methods/method.hpp"
#include "fcregions/problem.hpp"

namespace fcregions::hand_limits {

// Whether the problem has a limit that allowed() does not express: a
// workspace with a hole or a distance limit. Without one, solve() runs as
// it always did.
bool active(const Problem& problem);

// The combinations of pieces solve() would visit: the product over the
// fingers of their number of pieces (0 when a finger has none).
double combination_count(const Problem& problem);


// One combination of annulus pieces, one piece per finger.
struct Combination {
  std::vector<Interval> pieces;
  double bound = 0.0;  // the smallest piece length: no region is longer
};

// A method run on every combination of pieces, as an ordinary problem
// (each finger's reach its piece, no workspace, no distance limit), by
// decreasing bound, skipping combinations that cannot beat the incumbent;
// each box is grown within its combination (grow_regions) and fitted to the
// distance limits (fit_distances), here and nowhere else. The pipeline
// drives it: while next() gives a context, it runs the method there and
// hands the outcome to take(); result() is then the best box, already grown
// and fitted, with the details of the combination that gave it; or none and
// why, with the counters of the first combination tried (none when none
// was); and in `unfitted` the best min length before fitting (an upper
// bound on the method's optimum under the limits when the method is exact
// on each combination).
class CombinationSearch {
 public:
  CombinationSearch(const Problem& problem, const ClosureModel& closure);
  // The next combination worth running, as its ordinary problem's context
  // (valid until the next call); nothing once none left can beat the best.
  std::optional<SolveContext> next();
  // The method's outcome on the context next() gave last.
  void take(MethodOutcome out);
  MethodOutcome result() &&;

 private:
  // The outcome's box (grown) fitted to the distance limits, or its box as
  // found, or its own box within them, whichever is longest.
  std::optional<std::vector<Interval>> fitted(const std::vector<Interval>& as_found, const MethodOutcome& out) const;

  const Problem& problem_;
  const ClosureModel& closure_;
  std::vector<Combination> all_;  // by decreasing bound
  std::size_t position_ = 0;      // the combination next() looks at
  std::optional<Problem> sub_;    // the combination of the context next() gave
  MethodOutcome best_;
  double incumbent_;  // the best fitted min length so far (tol::kRegion * L before any)
  std::size_t tried_ = 0;
  double unfitted_ = 0.0;
  MethodDetails first_counters_;  // a none answer's: the first combination's counters
};

}  // namespace fcregions::hand_limits
