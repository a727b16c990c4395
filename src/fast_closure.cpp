#include "fcregions/fast_closure.hpp"

#include <algorithm>
#include <limits>

#include "fcregions/tolerance.hpp"

namespace fcregions {
namespace {

Closure classify(double ccw, double cw, double tol) {
  if (ccw > tol && cw < -tol) return Closure::fc;
  if (ccw < -tol || cw > tol) return Closure::not_fc;
  return Closure::critical;
}

}  // namespace

FastClosure::FastClosure(const GraspModel& model)
    : model_(model),
      sets_(dependent_sets(model)),
      span_(forces_span_plane(model)),
      tolerance_(tol::kMargin * model.length_scale) {}

double FastClosure::best_ccw(const std::vector<double>& t) const {
  double best = -std::numeric_limits<double>::infinity();
  for (const DependentSet& v : sets_) best = std::max(best, v.torque.at(t));
  return best;
}

double FastClosure::best_cw(const std::vector<double>& t) const {
  double best = std::numeric_limits<double>::infinity();
  for (const DependentSet& w : sets_) best = std::min(best, w.torque.at(t));
  return best;
}

Closure FastClosure::test(const std::vector<double>& t) const {
  if (span_ != Closure::fc) return span_;
  return classify(best_ccw(t), best_cw(t), tolerance_);
}

std::vector<double> FastClosure::low_corner(const std::vector<Interval>& box) const {
  std::vector<double> t;
  for (const Interval& iv : box) t.push_back(model_.orientation > 0 ? iv.lo : iv.hi);
  return t;
}

std::vector<double> FastClosure::high_corner(const std::vector<Interval>& box) const {
  std::vector<double> t;
  for (const Interval& iv : box) t.push_back(model_.orientation > 0 ? iv.hi : iv.lo);
  return t;
}

ClosureVerdict FastClosure::certify(const std::vector<Interval>& box) const {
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
  v.closure = classify(ccw, cw, tolerance_);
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
