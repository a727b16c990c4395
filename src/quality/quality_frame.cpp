#include "quality/quality_frame.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

namespace fcregions {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Halvings of a bisection: 2^-64 of the starting interval is below the
// rounding of any coordinate in it.
constexpr int kBisectionSteps = 64;
// A wrench is on a miss's plane within this many times the largest
// wrench's norm (the plane came from three of them, through rounding).
constexpr double kOnMissPlane = 1e-12;
// Newton on one plane's offset converges quadratically from a start near
// its root; a plane that needs more is left to bisection.
constexpr int kPlaneNewtonSteps = 20;
// Newton stops once a step is below this fraction of the lengths: the
// rounding of the offset (a few 1e-16) makes its last steps noise.
constexpr double kPlaneNewtonStop = 1e-13;
// ... or once the offset is within a few of its own ulps of q (a slope
// near 0, a vertex whose weight at the foot is small, turns them into
// steps that go to and fro).
constexpr double kPlaneResidual = 4e-16;

// Where the plane through the three points p_k + s rate_k e_z, oriented
// as u, is at distance q from the origin: Newton from s = 0, the offset's
// derivative from the barycentric coordinates lambda of the origin's foot
// on the plane (moving vertex k by d moves the plane by lambda_k d); none
// when the slope is not positive (the plane would tilt nearer) or Newton
// does not settle. `length`: the scale of s.
std::optional<double> facet_root(const std::array<Eigen::Vector3d, 3>& p0, const std::array<double, 3>& rate,
                                 const Eigen::Vector3d& u, double q, double length) {
  auto plane = [&](double s, double& slope) {
    std::array<Eigen::Vector3d, 3> p = p0;
    for (int k = 0; k < 3; ++k) p[k].z() += rate[k] * s;
    const Eigen::Vector3d m = (p[1] - p[0]).cross(p[2] - p[0]);  // the vertices' own orientation
    const double area2 = m.squaredNorm();
    if (!(area2 > 0)) return std::numeric_limits<double>::quiet_NaN();
    const Eigen::Vector3d n = (m.dot(u) < 0 ? -m : m) / std::sqrt(area2);
    const double d = n.dot(p[0]);
    const Eigen::Vector3d foot = d * n;
    slope = 0;
    for (int k = 0; k < 3; ++k)
      slope += m.dot((p[(k + 1) % 3] - foot).cross(p[(k + 2) % 3] - foot)) / area2 * n.z() * rate[k];
    return d;
  };
  double s = 0;
  for (int step = 0; step < kPlaneNewtonSteps; ++step) {
    double slope = 0;
    const double d = plane(s, slope);
    if (!std::isfinite(d) || !(slope > 0)) return std::nullopt;
    const double next = s + (q - d) / slope;
    if (std::abs(next - s) <= kPlaneNewtonStop * (std::abs(s) + length) ||
        std::abs(q - d) <= kPlaneResidual * std::max(1.0, q))
      return next;
    s = next;
  }
  return std::nullopt;
}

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

QualityFrame::Miss QualityFrame::miss(const std::vector<Eigen::Vector3d>& w, Hemisphere hemisphere) const {
  if (!equator_reaches_) return {};
  const std::optional<Support> below = plane_below(w, hemisphere, q_);
  if (!below) return {true, std::nullopt};
  // The plane supports the wrenches up to rounding: a cut only when every
  // wrench is below q along its normal.
  for (const Eigen::Vector3d& v : w)
    if (!(below->direction.dot(v) < q_)) return {};
  return {false, below->direction, below->value};
}

double QualityFrame::torque_rate(std::size_t primitive) const {
  return o_ * closure_->model().primitives[primitive].kappa / rho_;
}

Probe QualityFrame::up_probe(const std::vector<double>& base, const std::vector<double>& dir, double s) const {
  return probe(base, dir, s, Hemisphere::up);
}

Probe QualityFrame::down_probe(const std::vector<double>& base, const std::vector<double>& dir, double s) const {
  return probe(base, dir, s, Hemisphere::down);
}

Probe QualityFrame::probe(const std::vector<double>& base, const std::vector<double>& dir, double s,
                          Hemisphere hemisphere) const {
  const bool up = hemisphere == Hemisphere::up;
  // c_up rises along dir >= 0 and falls along dir <= 0; c_down the reverse.
  const bool forward = std::any_of(dir.begin(), dir.end(), [](double d) { return d > 0; });
  const bool rising = up == forward;
  std::vector<double> x = base, raise = dir;
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += s * dir[i], raise[i] = rising ? dir[i] : -dir[i];
  const std::vector<Eigen::Vector3d> w = wrenches(x);
  const Miss m = miss(w, hemisphere);
  if (m.keeps || !m.direction) return {m.keeps, s};
  // Finger i reaches its threshold at base_i + s' dir_i = reach_i: where
  // the path rises, every s' short of the least such s' misses along the
  // direction; where it falls, every s' beyond the greatest.
  const std::vector<double> reach = up ? up_thresholds(*m.direction) : down_thresholds(*m.direction);
  double cut = rising ? kInf : -kInf;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (dir[i] == 0) continue;
    const double at = (reach[i] - base[i]) / dir[i];
    cut = rising ? std::min(cut, at) : std::max(cut, at);
  }
  const std::optional<double> step = plane_reaches(w, raise, m, hemisphere);
  return {false, cut, step ? (rising ? s + *step : s - *step) : kNaN};
}

std::optional<double> QualityFrame::plane_reaches(const std::vector<Eigen::Vector3d>& w,
                                                  const std::vector<double>& dir, const Miss& miss,
                                                  Hemisphere hemisphere) const {
  if (const std::optional<double> s = plane_root(w, dir, *miss.direction, miss.offset)) return s;
  // The first plane found below q need not be the nearest: the origin's
  // foot may lie outside its triangle, and then raising the wrenches can
  // tilt it closer. The nearest plane of the hemisphere has its foot inside.
  const Support nearest = min_support(w, hemisphere);
  if (!(nearest.value < q_) || nearest.direction.z() == 0) return std::nullopt;
  return plane_root(w, dir, nearest.direction, nearest.value);
}

std::optional<double> QualityFrame::plane_root(const std::vector<Eigen::Vector3d>& w, const std::vector<double>& dir,
                                               const Eigen::Vector3d& u, double offset) const {
  const auto& primitives = closure_->model().primitives;
  double largest = 0;
  for (const Eigen::Vector3d& v : w) largest = std::max(largest, v.norm());
  // The wrenches on the plane, and how fast each one's torque moves along dir.
  std::vector<std::size_t> on;
  for (std::size_t j = 0; j < w.size(); ++j)
    if (std::abs(u.dot(w[j]) - offset) <= kOnMissPlane * largest) on.push_back(j);
  if (on.size() < 3) return std::nullopt;
  auto rate_of = [&](std::size_t j) { return torque_rate(j) * dir[primitives[j].finger]; };
  // A facet of more than three wrenches that all move alike (the same
  // friction, every finger moved) moves as a whole: its offset is linear.
  const bool alike = std::all_of(on.begin(), on.end(), [&](std::size_t j) { return rate_of(j) == rate_of(on[0]); });
  if (alike) {
    const double slope = u.z() * rate_of(on[0]);
    if (!(slope > 0)) return std::nullopt;
    return (q_ - offset) / slope;
  }
  if (on.size() != 3) return std::nullopt;
  return facet_root({w[on[0]], w[on[1]], w[on[2]]}, {rate_of(on[0]), rate_of(on[1]), rate_of(on[2])}, u, q_,
                    length_scale());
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
