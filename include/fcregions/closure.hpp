#pragma once
// Exact force-closure test of one grasp and certificate of a box of grasps,
// by linear programming (GLPK). This is the library's reference answer.
//
// A grasp is FC iff its primitive wrenches w_j positively span R^3, i.e. no
// y != 0 has y . w_j <= 0 for every j. A box B = prod [a_i, b_i] of contact
// positions holds a non-FC grasp iff such a y exists for some t in B. Split
// on the torque component y_z of the separating direction:
//  (A) y_z = 0: the force directions alone do not positively span R^2 (this
//      does not depend on t);
//  (B)/(C) y_z = +1 / -1: the LP in (y_x, y_y, t, m)
//        maximise m  s.t.  y_x f_xj + y_y f_yj +- tau_j(t) + m <= 0 for all j,
//                          a_i <= t_i <= b_i,
//      is linear because each torque is affine in its finger's arc length;
//      a non-FC grasp exists iff its optimum m* >= 0, and the optimal t is one.
//      Once (A) has found the forces spanning, the LP is bounded; it is solved
//      in a frame of the force plane in which the forces' second moment is
//      the identity, so that nearly collinear forces (a needle's) do not need
//      a separating (y_x, y_y) beyond the simplex's tolerances. It starts
//      from a feasible point (m bounded below where y = 0 and t = the low
//      corner satisfy every row) and with (y_x, y_y) in a box proven to hold
//      every point the optimum can be, so GLPK has nothing to call
//      infeasible or unbounded. A run that ends in anything but an optimum
//      proves nothing (solver_failed).
// The margin of a grasp is -max(m*_B, m*_C): positive for FC grasps, zero for
// critical ones (lines of action concurrent, the paper's critical grasps),
// negative otherwise. It is a length (a torque of unit forces) and is
// compared with tol::kMargin * L, widened by the rounding of a margin taken
// at a long separating direction (tol::kLpRoundingUlps).

#include <optional>
#include <string>
#include <vector>

#include "fcregions/problem.hpp"

namespace fcregions {

// Three states, because regions are open intervals whose ends may be
// critical grasps: a critical grasp is on the boundary of the FC-space.
enum class Closure { not_fc, critical, fc };
std::string to_string(Closure c);

// The state of a grasp (or of the worst grasp of a box) from its margin, in
// the units of `tolerance` (tol::kMargin relative to L, or tol::kMargin * L
// in the problem's units): fc above the tolerance, critical within it of
// zero, not_fc below. Every test of the library classifies this one way.
Closure classify(double margin, double tolerance);

// Whether the force directions positively span the plane: `critical` when the
// largest angular gap between consecutive directions is pi within tol::kAngle
// (its two directions antiparallel by the test of a dependent pair).
Closure forces_span_plane(const GraspModel& model);

struct ClosureVerdict {
  Closure closure = Closure::not_fc;
  bool forces_span = false;   // part (A) holds robustly
  // -max(m*_B, m*_C) in the problem's length units; only set when forces_span.
  std::optional<double> margin;
  // For a box that is not independent: a grasp in it that is not FC.
  std::vector<double> counter_example;
  std::string reason;         // human-readable, why not FC (empty otherwise)
  // GLPK proved nothing (a pivot or time limit, a numerical failure): the
  // verdict is unknown, reported as not_fc with no margin and no
  // counter-example, so that a failure never counts as a certificate.
  bool solver_failed = false;
};

// The LP's exact verdict on the grasp with finger i at arc length s[i] (the
// reference for the library's fast exact test).
ClosureVerdict grasp_verdict(const GraspModel& model, const std::vector<double>& s);

// Certificate of the box prod [box[i].lo, box[i].hi]: closure is `fc` when
// every grasp of the closed box is FC, `critical` when every grasp is FC or
// critical (the box's open interior is then independent: its boundary may
// touch critical grasps), and `not_fc` with a counter-example otherwise, or
// `not_fc` with solver_failed when GLPK proved nothing.
ClosureVerdict certify_box(const GraspModel& model, const std::vector<Interval>& box);

}  // namespace fcregions
