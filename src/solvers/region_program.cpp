#include "solvers/region_program.hpp"

#include <algorithm>
#include <cmath>

#include "base/tolerance.hpp"

namespace fcregions {
namespace {

using nlopt_program::Row;

void rows_constraint(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  nlopt_program::rows_at(static_cast<const RegionProgram*>(data)->rows(), m, result, n, x, grad);
}

void distances_constraint(unsigned, double* result, unsigned, const double* x, double* grad, void* data) {
  static_cast<const RegionProgram*>(data)->distance_constraints(result, x, grad);
}

}  // namespace

RegionProgram::RegionProgram(const Problem& limited, std::size_t leading, const std::vector<std::size_t>& with_ends)
    : limited_(limited), L_(limited.length_scale()), n_(leading + 2 * with_ends.size() + 1) {
  slot_.assign(limited.fingers.size(), -1);
  for (std::size_t s = 0; s < with_ends.size(); ++s) slot_[with_ends[s]] = static_cast<int>(leading + 2 * s);
  lower_.assign(n_, -HUGE_VAL);
  upper_.assign(n_, HUGE_VAL);
}

bool RegionProgram::finite() const {
  for (const Row& r : rows_) {
    if (!std::isfinite(r.constant)) return false;
    for (double c : r.coef)
      if (!std::isfinite(c)) return false;
  }
  return true;
}

void RegionProgram::constrain(nlopt::opt& opt) const {
  opt.add_inequality_mconstraint(rows_constraint, const_cast<RegionProgram*>(this),
                                 std::vector<double>(rows_.size(), tol::kSolver));
  if (distance_constraint_count() > 0)
    opt.add_inequality_mconstraint(distances_constraint, const_cast<RegionProgram*>(this),
                                   std::vector<double>(distance_constraint_count(), tol::kSolver));
}

nlopt::opt RegionProgram::slsqp() const {
  nlopt::opt opt = nlopt_program::slsqp_maximising_z(lower_, upper_);
  constrain(opt);
  return opt;
}

std::vector<Interval> RegionProgram::ends(const std::vector<double>& x) const {
  std::vector<Interval> box;
  for (int s : slot_) box.push_back({x[s] * L_, x[s + 1] * L_});
  return box;
}

std::vector<Interval> RegionProgram::with_limited_ends(const std::vector<double>& x, std::vector<Interval> box) const {
  for (const DistanceLimit& d : limited_.distances)
    for (std::size_t f : {d.i, d.j}) {
      const Interval nlopt{x[slot_[f]] * L_, x[slot_[f] + 1] * L_};
      box[f] = {std::max(box[f].lo, nlopt.lo), std::min(box[f].hi, std::max(nlopt.hi, nlopt.lo))};
      box[f].hi = std::max(box[f].hi, box[f].lo);
    }
  return box;
}

void RegionProgram::distance_constraints(double* result, const double* x, double* grad) const {
  nlopt_program::distance_constraints(limited_, limited_.distances, slot_, L_, n_, x, result, grad);
}

std::size_t RegionProgram::distance_constraint_count() const {
  return nlopt_program::distance_constraint_count(limited_.distances);
}

Row RegionProgram::constant_row(double constant) const { return Row{std::vector<double>(n_, 0.0), constant}; }

void RegionProgram::add_length_row(std::size_t f) {
  Row r = constant_row(0.0);
  r.coef[n_ - 1] = 1.0;
  r.coef[slot_[f] + 1] = -1.0;
  r.coef[slot_[f]] = 1.0;
  rows_.push_back(r);
}

void RegionProgram::add_gap_row(std::size_t p, std::size_t q) {
  Row r = constant_row(limited_.min_gap / L_);
  r.coef[slot_[p] + 1] = 1.0;
  r.coef[slot_[q]] = -1.0;
  rows_.push_back(r);
}

void RegionProgram::bound(std::size_t v, double lo, double hi) {
  lower_[v] = lo;
  upper_[v] = hi;
}

void RegionProgram::bound_ends(const std::vector<Interval>& allowed) {
  for (std::size_t f = 0; f < slot_.size(); ++f)
    if (slot_[f] >= 0)
      for (int e : {0, 1}) bound(slot_[f] + e, allowed[f].lo / L_, allowed[f].hi / L_);
}

}  // namespace fcregions
