#include "solvers/simplex.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include "base/large_array.hpp"
#include "fcregions/error.hpp"
#include "solvers/glpk_simplex.hpp"

namespace fcregions {
namespace {

constexpr double kPivot = 1e-12;

// Pivots per row and column after which a solve counts as cycling, a bug:
// the pair LPs take a few dozen at most.
constexpr Eigen::Index kMaxPivots = 50;

// Relative slack of the optimality check (primal rows, dual rows, duality
// gap), each relative to the sizes of the terms it sums: a hundred times
// kPivot, the rounding a few dozen pivots of order-one data leave. A
// tableau that pivoted on an entry e ~ 1e-11 carries errors ~ u / e ~ 1e-5
// and fails it.
constexpr double kCheck = 1e-10;

// A phase 1 that ends with artificials summing to more than kPivot but not
// more than this may be rounding of that same size (u / entry, 1e-5 at
// entries ~1e-11): GLPK decides. Beyond it the LP is infeasible.
constexpr double kDoubtful = 1e-4;

// Tableau of m rows over columns [x (n) | slacks (m) | artificials (a) | rhs],
// one artificial for each of the a rows whose right-hand side is negative
// (the others start with their slack basic); row m is the objective row,
// holding reduced costs (maximise: an entering column has a positive entry).
class Tableau {
 public:
  Tableau(const Eigen::MatrixXd& A, const Eigen::VectorXd& b)
      : m_(A.rows()), n_(A.cols()), a_((b.array() < 0).count()),
        storage_(static_cast<std::size_t>((m_ + 1) * (n_ + m_ + a_ + 1)), 0.0),
        t_(storage_.data(), m_ + 1, n_ + m_ + a_ + 1), basis_(m_) {
    Eigen::Index artificial = n_ + m_;
    for (Eigen::Index i = 0; i < m_; ++i) {
      // Row i: A_i x + s_i = b_i; negated when b_i < 0 so that the right-hand
      // side is >= 0, with an artificial variable as its first basic one.
      const double sign = b(i) < 0 ? -1.0 : 1.0;
      t_.row(i).head(n_) = sign * A.row(i);
      t_(i, n_ + i) = sign;
      t_(i, rhs()) = sign * b(i);
      if (sign > 0) {
        basis_[i] = n_ + i;
      } else {
        t_(i, artificial) = 1.0;
        basis_[i] = artificial++;
      }
    }
  }

  // Phase 1: minimise the sum of artificials; returns that sum (0 up to
  // kPivot when the LP is feasible, and the basis is then feasible).
  double phase_one() {
    Eigen::VectorXd cost = Eigen::VectorXd::Zero(n_ + m_ + a_);
    cost.tail(a_).setConstant(-1.0);
    set_objective(cost);
    iterate(n_ + m_ + a_);
    // The objective row's right-hand side is minus the objective: here the
    // sum of the artificials.
    const double residual = t_(m_, rhs());
    if (residual > kPivot) return residual;
    // Drive artificials at zero out of the basis where a pivot exists: on
    // the row's largest entry, with its right-hand side (0 up to kPivot) set
    // to 0, so that no variable moves.
    for (Eigen::Index i = 0; i < m_; ++i) {
      if (basis_[i] < n_ + m_) continue;
      Eigen::Index j = 0;
      const double largest = t_.row(i).head(n_ + m_).cwiseAbs().maxCoeff(&j);
      if (largest <= kPivot) continue;
      t_(i, rhs()) = 0.0;
      pivot(i, j);
    }
    return residual;
  }

  // Phase 2 over the original columns; false when unbounded.
  bool phase_two(const Eigen::VectorXd& c) {
    Eigen::VectorXd cost = Eigen::VectorXd::Zero(n_ + m_ + a_);
    cost.head(n_) = c;
    set_objective(cost);
    return iterate(n_ + m_);
  }

  Eigen::VectorXd solution() const {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n_);
    for (Eigen::Index i = 0; i < m_; ++i)
      if (basis_[i] < n_) x(basis_[i]) = t_(i, rhs());
    return x;
  }

  // The row duals y of the final basis, read off the slacks' reduced costs
  // (-y_i, whichever sign row i was stored with).
  Eigen::VectorXd duals() const { return -t_.row(m_).segment(n_, m_).transpose(); }

 private:
  Eigen::Index rhs() const { return n_ + m_ + a_; }

  // Objective row = cost expressed in the non-basic variables (value in rhs).
  void set_objective(const Eigen::VectorXd& cost) {
    t_.row(m_).setZero();
    t_.row(m_).head(n_ + m_ + a_) = cost.transpose();
    for (Eigen::Index i = 0; i < m_; ++i)
      if (cost(basis_[i]) != 0) t_.row(m_) -= cost(basis_[i]) * t_.row(i);
  }

  void pivot(Eigen::Index r, Eigen::Index c) {
    t_.row(r) /= t_(r, c);
    for (Eigen::Index i = 0; i <= m_; ++i)
      if (i != r && t_(i, c) != 0) t_.row(i) -= t_(i, c) * t_.row(r);
    basis_[r] = c;
  }

  // Over columns [0, columns): the entering column by Bland's rule (the
  // first with a positive reduced cost), the leaving row by Harris' ratio
  // test. False when unbounded.
  bool iterate(Eigen::Index columns) {
    for (Eigen::Index pivots = 0;; ++pivots) {
      if (pivots > kMaxPivots * (m_ + n_)) throw InternalError("simplex: no optimum after many pivots");
      Eigen::Index enter = -1;
      for (Eigen::Index j = 0; j < columns && enter < 0; ++j)
        if (t_(m_, j) > kPivot) enter = j;
      if (enter < 0) return true;
      const Eigen::Index leave = leaving_row(enter);
      if (leave < 0) return false;
      // The step is max(0, ratio): a right-hand side below 0 is rounding
      // (within kPivot, or Harris' test would not pick the row) and counts
      // as 0. Pivoting on it as it is would set the entering variable to
      // rhs / entry, which for a tiny entry is far below 0 (-0.0028 * L
      // from -9.6e-14 / 3.4e-11 on the fuzzer's shared-edge square).
      if (t_(leave, rhs()) < 0) t_(leave, rhs()) = 0.0;
      pivot(leave, enter);
    }
  }

  // Harris' two-pass ratio test. The plain test (the row of the smallest
  // ratio) can be forced onto a tiny pivot: a row whose right-hand side is 0
  // up to rounding and whose entry is a few 1e-12 (a near-degenerate
  // triple's weight) wins with ratio 0, and pivoting on it multiplies
  // entries of the tableau, and their rounding, by the inverse of that entry
  // (1e11 on the fuzzer's 12-gon, whose optimum came out 5.3e-10 * L short). Pass 1 finds the largest step that leaves every
  // row feasible within kPivot; pass 2 takes, among the rows whose ratio is
  // within that step, the one with the largest entry (then the lowest basic
  // variable). A right-hand side below 0 (rounding, within kPivot) counts as 0.
  Eigen::Index leaving_row(Eigen::Index enter) const {
    double step = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < m_; ++i)
      if (t_(i, enter) > kPivot) step = std::min(step, (std::max(t_(i, rhs()), 0.0) + kPivot) / t_(i, enter));
    Eigen::Index leave = -1;
    for (Eigen::Index i = 0; i < m_; ++i) {
      if (t_(i, enter) <= kPivot || std::max(t_(i, rhs()), 0.0) / t_(i, enter) > step) continue;
      if (leave < 0 || t_(i, enter) > t_(leave, enter) ||
          (t_(i, enter) == t_(leave, enter) && basis_[i] < basis_[leave]))
        leave = i;
    }
    return leave;
  }

  Eigen::Index m_, n_, a_;
  // The entries, column-major, in a LargeArray: 150 KB for a pair of a
  // 64-finger hand with shared edges, which malloc took from the top of
  // the heap and gave back to the system at every pair solved (brk, page
  // faults, a TLB flush); a kept block instead (base/large_array.hpp).
  LargeArray<double> storage_;
  Eigen::Map<Eigen::MatrixXd> t_;
  std::vector<Eigen::Index> basis_;
};

// Whether x >= 0 and A x <= b, within kCheck of the terms' sizes.
bool primal_feasible(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x) {
  const Eigen::VectorXd row_size = (A.cwiseAbs() * x.cwiseAbs()).array() + b.cwiseAbs().array() + 1.0;
  return (x.array() >= -kCheck).all() && ((A * x - b).array() <= kCheck * row_size.array()).all();
}

// Whether x and y prove each other optimal for max c.x, A x <= b, x >= 0:
// primal and dual feasible within kCheck of the terms' sizes, and no gap
// within kCheck of the objective's size (not of b.y's terms, which large
// duals on an ill-conditioned basis would make loose).
bool proves_optimum(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& c,
                    const Eigen::VectorXd& x, const Eigen::VectorXd& y) {
  const Eigen::MatrixXd absA = A.cwiseAbs();
  const Eigen::VectorXd column_size = (absA.transpose() * y.cwiseAbs()).array() + c.cwiseAbs().array() + 1.0;
  const double gap_size = 1.0 + c.cwiseAbs().dot(x.cwiseAbs());
  return primal_feasible(A, b, x) && (y.array() >= -kCheck).all() &&
         ((A.transpose() * y - c).array() >= -kCheck * column_size.array()).all() &&
         std::abs(c.dot(x) - b.dot(y)) <= kCheck * gap_size;
}

// The same LP by GLPK, whose LU factorisation of the basis does not carry a
// tableau's rounding from pivot to pivot. Its optimum is checked for
// feasibility on the data as the tableau's is (GLPK's own tolerances are
// tighter), and is `failed` should it not pass.
SimplexResult glpk_maximize(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& c) {
  const glpk::ProblemPtr lp = glpk::dense_lp(A, b, c);
  const int n = static_cast<int>(A.cols());
  SimplexResult result;
  result.by_glpk = true;
  switch (glpk::simplex(lp.get()).outcome) {
    case glpk::Outcome::optimal: result.status = SimplexStatus::optimal; break;
    case glpk::Outcome::infeasible: result.status = SimplexStatus::infeasible; return result;
    case glpk::Outcome::unbounded: result.status = SimplexStatus::unbounded; return result;
    case glpk::Outcome::failed: result.status = SimplexStatus::failed; return result;
  }
  result.x.resize(n);
  for (int j = 1; j <= n; ++j) result.x(j - 1) = glp_get_col_prim(lp.get(), j);
  result.value = c.dot(result.x);
  if (!primal_feasible(A, b, result.x)) result.status = SimplexStatus::failed;
  return result;
}

}  // namespace

SimplexResult simplex_maximize(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& c) {
  SimplexResult result;
  Tableau tableau(A, b);
  const double residual = tableau.phase_one();
  if (residual > kDoubtful) return result;  // infeasible
  // Near-infeasible, or unbounded (which no LP with box rows is): not
  // proven by the tableau.
  if (residual > kPivot || !tableau.phase_two(c)) return glpk_maximize(A, b, c);
  result.x = tableau.solution();
  if (!proves_optimum(A, b, c, result.x, tableau.duals())) return glpk_maximize(A, b, c);
  result.status = SimplexStatus::optimal;
  result.value = c.dot(result.x);
  return result;
}

}  // namespace fcregions
