#pragma once
// A small dense linear program solver: maximise c.x subject to A x <= b,
// x >= 0, by the two-phase tableau simplex method with Bland's rule (which
// cannot cycle). Meant for the few-variable pair LPs of global.cpp when
// fingers share an edge; data should be of order one (scale lengths by L).
//
// Pivots, reduced costs and phase-1 infeasibility are compared with
// kPivot = 1e-12: entries of order one carry rounding errors around 1e-15
// after a few dozen pivots, so 1e-12 separates them from genuine nonzeros by
// three orders.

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
