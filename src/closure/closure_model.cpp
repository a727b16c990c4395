#include "closure/closure_model.hpp"

#include <algorithm>
#include <limits>
#include <mutex>

#include "model/dependent_sets.hpp"
#include "base/tolerance.hpp"

namespace fcregions {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

struct ClosureModel::DenseSets {
  std::once_flag once;
  std::vector<DependentSet> sets;
};

double TorqueRow::coefficient(std::size_t i) const {
  double c = 0;
  for (std::size_t k = 0; k < 3; ++k)
    if (finger[k] == i) c += coef[k];
  return c;
}

ClosureModel::ClosureModel(const GraspModel& model)
    : model_(model),
      dense_(std::make_shared<DenseSets>()),
      span_(forces_span_plane(model)),
      tolerance_(tol::kMargin * model.length_scale) {
  DependentRows rows = dependent_rows(model);
  members_ = std::move(rows.members);
  rows_ = std::move(rows.torque);
  cone_rows_ = std::move(rows.cone);
}

std::size_t ClosureModel::set_count() const { return rows_.size(); }
const SetMembers& ClosureModel::members(std::size_t k) const { return members_[k]; }

const std::vector<DependentSet>& ClosureModel::sets() const {
  std::call_once(dense_->once, [this] { dense_->sets = dependent_sets(model_); });
  return dense_->sets;
}

ClosureModel::ClosureModel(const ClosureModel&) = default;
ClosureModel::ClosureModel(ClosureModel&&) noexcept = default;
ClosureModel& ClosureModel::operator=(const ClosureModel&) = default;
ClosureModel& ClosureModel::operator=(ClosureModel&&) noexcept = default;
ClosureModel::~ClosureModel() = default;

double ClosureModel::best_ccw(const std::vector<double>& t) const {
  double best = -kInf;
  for (const TorqueRow& r : rows_) best = std::max(best, r.at(t.data()));
  return best;
}

double ClosureModel::best_cw(const std::vector<double>& t) const {
  double best = kInf;
  for (const TorqueRow& r : rows_) best = std::min(best, r.at(t.data()));
  return best;
}

double ClosureModel::margin(const std::vector<double>& t) const {
  double ccw = -kInf, cw = kInf;
  for (const TorqueRow& r : rows_) {
    const double v = r.at(t.data());
    ccw = std::max(ccw, v);
    cw = std::min(cw, v);
  }
  return std::min(ccw, -cw);
}

Closure ClosureModel::test(const std::vector<double>& t) const {
  if (span_ != Closure::fc) return span_;
  const double* x = t.data();
  double ccw = -kInf, cw = kInf;
  for (const TorqueRow& r : rows_) {
    const double v = r.at(x);
    ccw = std::max(ccw, v);
    cw = std::min(cw, v);
    if (ccw > tolerance_ && cw < -tolerance_) return Closure::fc;  // nothing later can change it
  }
  return classify(std::min(ccw, -cw), tolerance_);
}

std::vector<double> ClosureModel::low_corner(const std::vector<Interval>& box) const {
  std::vector<double> t;
  t.reserve(box.size());
  for (const Interval& iv : box) t.push_back(model_.orientation > 0 ? iv.lo : iv.hi);
  return t;
}

std::vector<double> ClosureModel::high_corner(const std::vector<Interval>& box) const {
  std::vector<double> t;
  t.reserve(box.size());
  for (const Interval& iv : box) t.push_back(model_.orientation > 0 ? iv.hi : iv.lo);
  return t;
}

ClosureVerdict ClosureModel::certify(const std::vector<Interval>& box) const {
  ClosureVerdict v;
  if (span_ != Closure::fc) {
    v.closure = Closure::not_fc;
    v.counter_example = low_corner(box);
    v.reason = "the force directions do not positively span the plane";
    return v;
  }
  v.forces_span = true;
  const std::vector<double> low = low_corner(box), high = high_corner(box);
  const double ccw = best_ccw(low), cw = best_cw(high);
  v.margin = std::min(ccw, -cw);
  v.closure = classify(*v.margin, tolerance_);
  if (v.closure == Closure::not_fc) {
    const bool ccw_fails = ccw < -tolerance_;
    v.counter_example = ccw_fails ? low : high;
    v.reason = std::string("no combination of the finger forces makes a pure ") +
               (ccw_fails ? "counter-clockwise" : "clockwise") + " torque";
  } else if (v.closure == Closure::critical) {
    v.reason = "critical: the lines of action of some forces are concurrent";
  }
  return v;
}

}  // namespace fcregions
