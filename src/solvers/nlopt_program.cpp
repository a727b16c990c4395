#include "solvers/nlopt_program.hpp"

#include <algorithm>

#include "geometry/kinematics.hpp"
#include "base/tolerance.hpp"

namespace fcregions::nlopt_program {

namespace {

double last_variable(const std::vector<double>& x, std::vector<double>& grad, void*) {
  if (!grad.empty()) {
    std::fill(grad.begin(), grad.end(), 0.0);
    grad.back() = 1.0;
  }
  return x.back();
}

}  // namespace

nlopt::opt slsqp_maximising_z(const std::vector<double>& lower, const std::vector<double>& upper) {
  nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(lower.size()));
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_max_objective(last_variable, nullptr);
  opt.set_xtol_rel(kStepTolerance);
  opt.set_maxeval(kMaxEvaluations);
  opt.set_maxtime(kMaxSeconds);
  return opt;
}

nlopt::opt cobyla(const std::vector<double>& lower, const std::vector<double>& upper, double step) {
  constexpr int kFloor = 200, kPerVariable = 60;
  nlopt::opt opt(nlopt::LN_COBYLA, static_cast<unsigned>(lower.size()));
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_initial_step(step);
  opt.set_xtol_abs(tol::kSolver * step);
  opt.set_maxeval(kFloor + kPerVariable * static_cast<int>(lower.size()));
  return opt;
}

std::vector<double> optimize_from(nlopt::opt& opt, std::vector<double> x) {
  double value = 0;
  try {
    opt.optimize(x, value);
  } catch (const std::exception&) {
    // x holds the run's last point.
  }
  return x;
}

void rows_at(const std::vector<Row>& rows, unsigned m, double* result, unsigned n, const double* x, double* grad) {
  for (unsigned r = 0; r < m; ++r) {
    double v = rows[r].constant;
    for (unsigned c = 0; c < n; ++c) v += rows[r].coef[c] * x[c];
    result[r] = v;
    if (grad)
      for (unsigned c = 0; c < n; ++c) grad[r * n + c] = rows[r].coef[c];
  }
}

std::size_t distance_constraint_count(const std::vector<DistanceLimit>& limits) {
  std::size_t m = 0;
  for (const DistanceLimit& d : limits) m += (d.max ? 4 : 0) + (d.min ? 4 : 0);
  return m;
}

void distance_constraints(const Problem& problem, const std::vector<DistanceLimit>& limits,
                          const std::vector<int>& slot, double L, std::size_t n, const double* x, double* result,
                          double* grad) {
  std::size_t k = 0;
  for (const DistanceLimit& d : limits) {
    const Edge& e_i = problem.polygon.edge(problem.fingers[d.i].edge);
    const Edge& e_j = problem.polygon.edge(problem.fingers[d.j].edge);
    const int a_i = slot[d.i], a_j = slot[d.j];
    const Interval r_i{x[a_i] * L, x[a_i + 1] * L}, r_j{x[a_j] * L, x[a_j + 1] * L};
    std::vector<kinematics::Constraint> cs;
    if (d.max)
      for (const kinematics::Constraint& c : kinematics::max_distance_constraints(e_i, r_i, e_j, r_j, *d.max))
        cs.push_back(c);
    if (d.min)
      for (const kinematics::Constraint& c : kinematics::min_distance_constraints(e_i, r_i, e_j, r_j, *d.min))
        cs.push_back(c);
    for (const kinematics::Constraint& c : cs) {
      result[k] = c.value / (L * L);
      if (grad) {
        double* g = grad + k * n;
        std::fill(g, g + n, 0.0);
        const int column[4] = {a_i, a_i + 1, a_j, a_j + 1};
        for (int v = 0; v < 4; ++v) g[column[v]] += c.gradient[v] / L;
      }
      ++k;
    }
  }
}

}  // namespace fcregions::nlopt_program
