#pragma once
// The fast exact force-closure test and the two-corner box certificate
// (proof in docs/theory.md, sections 1-4).
//
// A grasp t is FC iff (i) the force directions positively span the plane,
// (ii) max_v T_v(t) > 0 and (iii) min_w T_w(t) < 0, over the minimal
// positively dependent sets v, w. Every T_v is affine in t with coefficients
// lambda_j * kappa_j = lambda_j * orientation * cos(phi): all of one sign,
// so T_v is monotone in every t_i in the same direction. Hence over a box,
// min_box T_v and max_box T_w are reached at two fixed opposite corners, and
// a box is independent iff (i), max_v min_box T_v >= 0 and
// min_w max_box T_w <= 0: two corner grasps decide the box.
//
// Margin: min(max_v T_v(t), -min_w T_w(t)) with the weights of each set
// summing to 1. This is exactly the LP margin of closure.hpp (the LP's dual
// is the maximum of sum lambda_j tau_j over the normalised dependent weights,
// whose vertices are the sets), so the two tests share one scale, and both
// compare it with tol::kMargin * L: within that band of zero the answer is
// `critical`.

#include <array>
#include <cstdint>
#include <vector>

#include "fcregions/closure.hpp"
#include "fcregions/dependent_sets.hpp"

namespace fcregions {

// T_v of one dependent set, stored flat: a set has at most three forces, so
// at most three fingers. Unused slots have coefficient 0 and finger 0.
struct TorqueRow {
  double constant = 0.0;
  std::array<double, 3> coef{};
  std::array<std::uint32_t, 3> finger{};

  double at(const double* t) const {
    return constant + coef[0] * t[finger[0]] + coef[1] * t[finger[1]] + coef[2] * t[finger[2]];
  }
  double at(const std::vector<double>& t) const { return at(t.data()); }
  // d T_v / d t_i.
  double coefficient(std::size_t i) const;
};

class FastClosure {
 public:
  explicit FastClosure(const GraspModel& model);

  // Exact three-state test of the grasp with finger i at arc length t[i].
  Closure test(const std::vector<double>& t) const;
  // The grasp's margin (see above); -inf when no set is dependent. Only
  // meaningful when forces_span() is fc.
  double margin(const std::vector<double>& t) const;
  // Two-corner certificate of a box, with its margin (the smaller corner
  // margin, equal to the LP certificate's); a counter-example corner when
  // not_fc.
  ClosureVerdict certify(const std::vector<Interval>& box) const;

  // The corner of `box` where every T_v is smallest (lower ends when the
  // polygon is counter-clockwise) and the opposite one.
  std::vector<double> low_corner(const std::vector<Interval>& box) const;
  std::vector<double> high_corner(const std::vector<Interval>& box) const;

  // max_v T_v(t) (a pure counter-clockwise torque is available iff > 0) and
  // min_w T_w(t) (a clockwise one iff < 0); -inf / +inf without any set.
  double best_ccw(const std::vector<double>& t) const;
  double best_cw(const std::vector<double>& t) const;

  const GraspModel& model() const { return model_; }
  const std::vector<DependentSet>& sets() const { return sets_; }
  const std::vector<TorqueRow>& torques() const { return rows_; }  // rows_[k] is sets()[k].torque
  Closure forces_span() const { return span_; }
  double tolerance() const { return tolerance_; }  // tol::kMargin * L

 private:
  GraspModel model_;
  std::vector<DependentSet> sets_;
  std::vector<TorqueRow> rows_;
  Closure span_;
  double tolerance_;
};

}  // namespace fcregions
