#pragma once
// A small dense linear program solver: maximise c.x subject to A x <= b,
// x >= 0, by the two-phase tableau simplex method: the entering column by
// Bland's rule, the leaving row by Harris' ratio test (the largest pivot
// among the rows that a step keeps feasible within kPivot), so that a
// near-degenerate row with a tiny entry is not pivoted on when another row
// can be. Meant for the few-variable pair LPs of global.cpp when fingers
// share an edge; data should be of order one (scale lengths by L). A solve
// that has not ended after 50 pivots per row and column (the pair LPs take
// a few dozen) throws std::logic_error rather than run on.
//
// Pivots, reduced costs and phase-1 infeasibility are compared with
// kPivot = 1e-12: entries of order one carry rounding errors around 1e-15
// after a few dozen pivots, so 1e-12 separates them from genuine nonzeros by
// three orders. Sometimes a tiny entry is the only pivot there is (a
// coupling row of a near-degenerate triple, weights ~1e-11), and a tableau
// then carries errors of u / entry ~ 1e-5. So the tableau's answer stands
// only when it is clear or proven: an optimum with its proof (the final
// basis' x and row duals y checked on the original data: x, y >= -1e-10,
// A x <= b and A^T y >= c within 1e-10 of the sizes of their terms, and
// c.x = b.y within 1e-10 of the objective's size), infeasibility when
// phase 1 ends above 1e-4. Everything else (a failed proof, a phase 1
// ending between kPivot and 1e-4, unboundedness, which LPs with box rows
// cannot have) is solved again by GLPK (`by_glpk`), whose LU factorisation
// does not accumulate rounding; GLPK's optimum must pass the same primal
// check, and is `failed` when it does not or when GLPK proves nothing.

#include <Eigen/Core>

namespace fcregions {

enum class SimplexStatus { optimal, infeasible, unbounded, failed };

struct SimplexResult {
  SimplexStatus status = SimplexStatus::infeasible;
  Eigen::VectorXd x;  // an optimal vertex when optimal
  double value = 0.0;
  bool by_glpk = false;  // GLPK answered: the tableau's answer was not clear or proven
};

SimplexResult simplex_maximize(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& c);

}  // namespace fcregions
