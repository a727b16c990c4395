#include "quality/quality_frame.hpp"

#include <algorithm>
#include <limits>

namespace fcregions {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Halvings of a bisection: 2^-64 of the starting interval is below the
// rounding of any coordinate in it.
constexpr int kBisectionSteps = 64;

}  // namespace

double smallest_keeping(const std::function<bool(double)>& keeps, double lo, double hi) {
  if (keeps(lo)) return lo;
  for (int step = 0; step < kBisectionSteps; ++step) {
    const double mid = lo + (hi - lo) / 2;
    if (!(mid > lo && mid < hi)) break;  // adjacent doubles
    (keeps(mid) ? hi : lo) = mid;
  }
  return hi;
}

QualityFrame::QualityFrame(const ClosureModel& closure, double rho, double q, const std::vector<Interval>& allowed)
    : closure_(&closure), rho_(rho), q_(q), o_(closure.model().orientation) {
  for (const Interval& a : allowed) {
    lo_.push_back(o_ > 0 ? a.lo : -a.hi);
    hi_.push_back(o_ > 0 ? a.hi : -a.lo);
  }
  // The forces, hence the equator, are the same at every grasp on these
  // edges (docs/quality.md section 2): decided once, at the low corner.
  equator_reaches_ = equator_support(wrenches(lo_)).value >= q_;
}

std::vector<double> QualityFrame::grasp(const std::vector<double>& x) const {
  std::vector<double> t = x;
  for (double& v : t) v *= o_;
  return t;
}

std::vector<Eigen::Vector3d> QualityFrame::wrenches(const std::vector<double>& x) const {
  return quality_wrenches(closure_->model(), rho_, grasp(x));
}

Support QualityFrame::up(const std::vector<double>& x) const { return min_support(wrenches(x), Hemisphere::up); }

Support QualityFrame::down(const std::vector<double>& x) const { return min_support(wrenches(x), Hemisphere::down); }

bool QualityFrame::up_keeps(const std::vector<double>& x) const {
  return equator_reaches_ && planes_reach(wrenches(x), Hemisphere::up, q_);
}

bool QualityFrame::down_keeps(const std::vector<double>& x) const {
  return equator_reaches_ && planes_reach(wrenches(x), Hemisphere::down, q_);
}

std::vector<Interval> QualityFrame::box(const std::vector<double>& a, const std::vector<double>& b) const {
  std::vector<Interval> out;
  for (std::size_t i = 0; i < a.size(); ++i) out.push_back(o_ > 0 ? Interval{a[i], b[i]} : Interval{-b[i], -a[i]});
  return out;
}

std::vector<double> QualityFrame::low(const std::vector<Interval>& box) const {
  std::vector<double> x;
  for (const Interval& r : box) x.push_back(o_ > 0 ? r.lo : -r.hi);
  return x;
}

std::vector<double> QualityFrame::high(const std::vector<Interval>& box) const {
  std::vector<double> x;
  for (const Interval& r : box) x.push_back(o_ > 0 ? r.hi : -r.lo);
  return x;
}

// u . w_j at frame coordinate x is c0 + slope * x, slope = u_tau o kappa_j / rho
// (o kappa_j = cos phi > 0: docs/quality.md, Lemma 2), so its sign is u_tau's.
std::vector<double> QualityFrame::up_thresholds(const Eigen::Vector3d& u) const {
  std::vector<double> out(size(), kInf);
  for (const Primitive& p : closure_->model().primitives) {
    const double c0 = u.x() * p.force.x() + u.y() * p.force.y() + u.z() * p.tau0 / rho_;
    const double slope = u.z() * o_ * p.kappa / rho_;
    const double at = slope > 0 ? (q_ - c0) / slope : c0 >= q_ ? -kInf : kInf;
    out[p.finger] = std::min(out[p.finger], at);
  }
  return out;
}

std::vector<double> QualityFrame::down_thresholds(const Eigen::Vector3d& u) const {
  std::vector<double> out(size(), -kInf);
  for (const Primitive& p : closure_->model().primitives) {
    const double c0 = u.x() * p.force.x() + u.y() * p.force.y() + u.z() * p.tau0 / rho_;
    const double slope = u.z() * o_ * p.kappa / rho_;
    const double at = slope < 0 ? (q_ - c0) / slope : c0 >= q_ ? kInf : -kInf;
    out[p.finger] = std::max(out[p.finger], at);
  }
  return out;
}

}  // namespace fcregions
