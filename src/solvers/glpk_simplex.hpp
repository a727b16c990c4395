#pragma once
// How the library runs GLPK's simplex method (the certifying LP of
// closure.cpp, the box LP of box_lp.cpp): quietly, with the feasibility
// tolerances tol::kSolver, within a pivot and a time limit, and with its
// outcome read so that only a run that ended normally proves anything.
// Private to the library (not installed); the tests include it to drive the
// limits and the reading of every outcome.

#include <glpk.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "base/tolerance.hpp"

namespace fcregions::glpk {

// Pivots allowed per row and column of an LP. GLPK's primal simplex has no
// anti-cycling rule, and it does cycle on LPs that are feasible or
// infeasible by a rounding error (boxes of length ~0, at high friction); a
// run that ends takes at most 1.07 times rows + columns pivots on the LPs
// solved here (measured over the test suite and 3900 random problems at
// friction 0.5 to 1e12), so a hundred times that is a run that will not
// end. Stopping it costs milliseconds at the sizes pipeline/size_limits.hpp accepts.
inline constexpr int kPivotsPerDimension = 100;

// Wall-clock limit of one run, in milliseconds: a backstop behind the pivot
// limit for a run whose pivots are slow. The LPs solved here take well under
// a millisecond each, so a second is far beyond any of them.
inline constexpr int kTimeLimitMs = 1000;

enum class Outcome { optimal, infeasible, unbounded, failed };

// What glp_simplex's return code and glp_get_status prove together. Only a
// run that ended normally (code 0) proves a status, and only three statuses
// are proofs: an optimum (GLP_OPT), no feasible point (GLP_NOFEAS) and an
// unbounded objective (GLP_UNBND). Everything else is `failed`: a limit
// reached (GLP_EITLIM, GLP_ETMLIM), a singular or ill-conditioned basis
// (GLP_ESING, GLP_ECOND), a numerical failure (GLP_EFAIL), or a status that
// is only feasible, infeasible at the last basis, or undefined.
inline Outcome outcome(int simplex_code, int status) {
  if (simplex_code != 0) return Outcome::failed;
  switch (status) {
    case GLP_OPT: return Outcome::optimal;
    case GLP_NOFEAS: return Outcome::infeasible;
    case GLP_UNBND: return Outcome::unbounded;
    default: return Outcome::failed;
  }
}

struct Run {
  int simplex_code = 0;  // glp_simplex's return code (of the last attempt)
  int status = 0;        // glp_get_status
  Outcome outcome = Outcome::failed;
  int attempts = 0;      // 1, or 2 when the first proved nothing
  int pivots = 0;        // simplex iterations of every attempt
};

// "glp_simplex returned 8 (the pivot limit), status 3, ...": why a run proved nothing.
inline std::string describe(const Run& run) {
  const char* why = run.simplex_code == 0           ? "ended normally"
                    : run.simplex_code == GLP_EITLIM ? "the pivot limit"
                    : run.simplex_code == GLP_ETMLIM ? "the time limit"
                                                     : "a numerical failure";
  return "glp_simplex returned " + std::to_string(run.simplex_code) + " (" + why + "), status " +
         std::to_string(run.status) + (run.attempts > 1 ? ", retried once with GLPK's scaling" : "");
}

// Runs the primal simplex on `lp` within kPivotsPerDimension * (rows +
// columns) pivots, or `pivot_limit` when it is positive (the tests' way to
// stop a run), and kTimeLimitMs. A run that proves nothing is tried once
// more from the starting basis with GLPK's own scaling of rows and columns,
// which takes another pivoting path (it ended all 14 cycling runs met on
// 900 random problems at mu = 1e5); that retry has the same limits, so one
// call takes at most twice kTimeLimitMs.
inline Run simplex(glp_prob* lp, int pivot_limit = 0) {
  glp_smcp parm;
  glp_init_smcp(&parm);
  parm.msg_lev = GLP_MSG_OFF;
  parm.tol_bnd = tol::kSolver;
  parm.tol_dj = tol::kSolver;
  parm.it_lim = pivot_limit > 0 ? pivot_limit
                                : kPivotsPerDimension * (glp_get_num_rows(lp) + glp_get_num_cols(lp));
  parm.tm_lim = kTimeLimitMs;
  Run run;
  const int pivots_before = glp_get_it_cnt(lp);
  for (run.attempts = 1;; ++run.attempts) {
    run.simplex_code = glp_simplex(lp, &parm);
    run.pivots = glp_get_it_cnt(lp) - pivots_before;
    run.status = glp_get_status(lp);
    run.outcome = outcome(run.simplex_code, run.status);
    if (run.outcome != Outcome::failed || run.attempts == 2) return run;
    const int terminal = glp_term_out(GLP_OFF);  // glp_scale_prob reports its factors
    glp_scale_prob(lp, GLP_SF_AUTO);
    glp_term_out(terminal);
    glp_std_basis(lp);
  }
}

using ProblemPtr = std::unique_ptr<glp_prob, decltype(&glp_delete_prob)>;

// maximise c.x subject to A x <= b, x >= 0, as a GLPK problem (the small
// simplex's LPs, simplex.hpp, when its own answer is not proven).
inline ProblemPtr dense_lp(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& c) {
  ProblemPtr lp(glp_create_prob(), glp_delete_prob);
  glp_set_obj_dir(lp.get(), GLP_MAX);
  const int m = static_cast<int>(A.rows()), n = static_cast<int>(A.cols());
  glp_add_rows(lp.get(), m);
  glp_add_cols(lp.get(), n);
  for (int j = 1; j <= n; ++j) {
    glp_set_col_bnds(lp.get(), j, GLP_LO, 0.0, 0.0);
    glp_set_obj_coef(lp.get(), j, c(j - 1));
  }
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  for (int i = 1; i <= m; ++i) {
    glp_set_row_bnds(lp.get(), i, GLP_UP, 0.0, b(i - 1));
    for (int j = 1; j <= n; ++j)
      if (A(i - 1, j - 1) != 0) ia.push_back(i), ja.push_back(j), ar.push_back(A(i - 1, j - 1));
  }
  glp_load_matrix(lp.get(), static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  return lp;
}

}  // namespace fcregions::glpk
