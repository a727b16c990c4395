// The small dense simplex (simplex.hpp) against GLPK's exact simplex on the LPs it is meant
// for: pair LPs with box rows, order rows and two coupling rows whose
// coefficients may be tiny (near-degenerate triples) and whose right-hand
// sides may be 0 up to rounding.

#include <glpk.h>

#include <catch2/catch.hpp>
#include <random>
#include <sstream>

#include "solvers/simplex.hpp"
#include "solvers/glpk_simplex.hpp"

namespace fcregions {
namespace {

// Feasibility slack allowed to the small simplex: the 1e-10 of the sizes of
// the terms that its optimality check promises (simplex.hpp).
constexpr double kFeasible = 1e-10;

struct Reference {
  glpk::Outcome outcome;
  double value = 0.0;
};

// maximise c.x s.t. A x <= b, x >= 0 by GLPK's exact (rational) simplex,
// glp_exact: the exact optimum of the data as given, by other code than the
// tableau and than its floating-point GLPK fallback (the two share only
// glpk::dense_lp, which loads the data).
Reference glpk_maximize(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& c) {
  const glpk::ProblemPtr lp = glpk::dense_lp(A, b, c);
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  const int code = glp_exact(lp.get(), &parm);
  return {glpk::outcome(code, glp_get_status(lp.get())), glp_get_obj_val(lp.get())};
}

std::string describe(const Eigen::MatrixXd& A, const Eigen::VectorXd& b) {
  std::ostringstream out;
  out.precision(17);
  out << "A =\n" << A << "\nb = " << b.transpose();
  return out.str();
}

// Whether x >= 0 and A x <= b within kFeasible of the terms' sizes.
bool feasible(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x) {
  const Eigen::VectorXd size = (A.cwiseAbs() * x.cwiseAbs()).array() + b.cwiseAbs().array() + 1.0;
  return (x.array() >= -kFeasible).all() && ((A * x - b).array() <= kFeasible * size.array()).all();
}

// x is feasible and attains the exact optimum, both within kFeasible.
SimplexResult check_against_glpk(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& c) {
  INFO(describe(A, b));
  const Reference reference = glpk_maximize(A, b, c);
  REQUIRE(reference.outcome == glpk::Outcome::optimal);
  const SimplexResult result = simplex_maximize(A, b, c);
  REQUIRE(result.status == SimplexStatus::optimal);
  INFO("x = " << result.x.transpose());
  CHECK(feasible(A, b, result.x));
  CHECK(std::abs(result.value - reference.value) <= kFeasible);
  return result;
}

TEST_CASE("a degenerate row with a tiny entry and a rounding-negative right-hand side leaves x >= 0") {
  // The pair LP behind tests/fuzz/regressions/global-region-outside-edge-shared-edge.json
  // (fingers 1 and 2 share an edge, so the order row 4 exists): the last
  // pivot of the old code entered x_3 on row 4, entry 3.4e-11, right-hand
  // side -9.6e-14, and set x_3 = -0.0028.
  Eigen::MatrixXd A(7, 5);
  A << 1, 0, 0, 0, 1,  //
      0, 1, 0, 0, 1,   //
      0, 0, 1, 0, 1,   //
      0, 0, 0, 1, 1,   //
      0, 1, -1, 0, 1,  //
      -0.35355339058720586, 0, -0.35355339058721474, -1.2126847822397959e-11, 0,  //
      0, 0.35342497938351136, 0, 0.35368180180303604, 0.70710678118654746;
  Eigen::VectorXd b(7);
  b << 1.4134907791842872, 1.413490779341019, 1.413490779341019, 1.4101772748544854, 0, -0.49974445754432872,
      0.99831698890708476;
  Eigen::VectorXd c = Eigen::VectorXd::Zero(5);
  c(4) = 1.0;
  // The tableau itself gets it right (without the clamp it gave x_3 = -0.0028
  // and only the GLPK fallback saved the answer).
  CHECK_FALSE(check_against_glpk(A, b, c).by_glpk);
}

TEST_CASE("the small simplex equals GLPK on random pair LPs with tiny coefficients and degenerate rows") {
  // n fingers with box rows beta_i + z <= len_i, a chain of order rows, and
  // two coupling rows whose coefficients are of order one or, with
  // probability 1/3, tiny (1e-13 to 1e-9), and whose right-hand sides are
  // 0 up to +-1e-13 with probability 1/2: the shapes near-degenerate
  // triples give the pair LP.
  std::mt19937_64 rng(20261215);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto coefficient = [&] { return unit(rng) < 1.0 / 3 ? std::pow(10.0, -13 + 4 * unit(rng)) : 0.1 + unit(rng); };
  auto near_zero = [&](double value) { return unit(rng) < 0.5 ? (unit(rng) - 0.5) * 2e-13 : value; };
  // The bracket: ten times the simplex's feasibility slack.
  constexpr double kBracket = 1e-9;
  int optimal = 0, infeasible = 0, by_glpk = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = 2 + static_cast<int>(rng() % 4), links = static_cast<int>(rng() % n);
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n + links + 2, n + 1);
    Eigen::VectorXd b(n + links + 2), c = Eigen::VectorXd::Zero(n + 1);
    c(n) = 1.0;
    int r = 0;
    for (int i = 0; i < n; ++i, ++r) A(r, i) = 1.0, A(r, n) = 1.0, b(r) = 0.5 + unit(rng);
    for (int k = 0; k < links; ++k, ++r) A(r, k) = 1.0, A(r, k + 1) = -1.0, A(r, n) = 1.0, b(r) = near_zero(unit(rng));
    double slope = 0.0;
    for (int i = 0; i < n; ++i) {
      A(r, i) = -coefficient();     // T_v(a) >= 0
      A(r + 1, i) = coefficient();  // T_w(a + z) <= 0
      slope += A(r + 1, i);
    }
    A(r + 1, n) = slope;
    b(r) = near_zero(-0.5 * unit(rng));
    b(r + 1) = near_zero(unit(rng));
    // A solver with tolerances may call an LP that is infeasible by less
    // than them feasible: the exact optima of b tightened and loosened by
    // kBracket bracket what it may answer, and a claimed optimum is checked
    // for feasibility on the data itself.
    const Reference tight = glpk_maximize(A, (b.array() - kBracket).matrix(), c);
    const Reference loose = glpk_maximize(A, (b.array() + kBracket).matrix(), c);
    INFO("trial " << trial << "\n" << describe(A, b));
    const SimplexResult result = simplex_maximize(A, b, c);
    if (result.status == SimplexStatus::optimal) {
      INFO("x = " << result.x.transpose());
      CHECK(feasible(A, b, result.x));
      if (tight.outcome == glpk::Outcome::optimal) CHECK(result.value >= tight.value - kFeasible);
      if (loose.outcome == glpk::Outcome::optimal) CHECK(result.value <= loose.value + kFeasible);
      ++optimal;
      by_glpk += result.by_glpk;
    } else {
      REQUIRE(result.status == SimplexStatus::infeasible);
      CHECK(tight.outcome == glpk::Outcome::infeasible);
      ++infeasible;
    }
  }
  // Most draws are decided, and both outcomes occur.
  CHECK(optimal > 1000);
  CHECK(infeasible > 100);
  // The check sends some optima to GLPK, and not most.
  CHECK(by_glpk > 0);
  CHECK(by_glpk < optimal / 10);
}

}  // namespace
}  // namespace fcregions
