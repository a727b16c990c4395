#pragma once
// A small dense linear program solver: maximise c.x subject to A x <= b,
// x >= 0, by the two-phase tableau simplex method: the entering column by
// Bland's rule, the leaving row by Harris' ratio test (the largest pivot
// among the rows that a step keeps feasible within kPivot), so that a
// near-degenerate row with a tiny entry is not pivoted on. Meant for the
// few-variable pair LPs of global.cpp when fingers share an edge; data
// should be of order one (scale lengths by L). A solve that has not ended
// after 50 pivots per row and column (the pair LPs take a few dozen) throws
// std::logic_error rather than run on.
//
// Pivots, reduced costs and phase-1 infeasibility are compared with
// kPivot = 1e-12: entries of order one carry rounding errors around 1e-15
// after a few dozen pivots, so 1e-12 separates them from genuine nonzeros by
// three orders. A solution may break a constraint by up to about kPivot (in
// the scaled data): for a pair LP, 1e-12 * L of torque, three orders below
// the certificate's band.

#include <Eigen/Core>

namespace fcregions {

enum class SimplexStatus { optimal, infeasible, unbounded };

struct SimplexResult {
  SimplexStatus status = SimplexStatus::infeasible;
  Eigen::VectorXd x;  // an optimal vertex when optimal
  double value = 0.0;
};

SimplexResult simplex_maximize(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& c);

}  // namespace fcregions
