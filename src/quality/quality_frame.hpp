#pragma once
// The two corner qualities of a box in the frame x_i = o t_i of
// docs/quality.md section 4, where they are monotone: c_up(A), the minimum
// of h_A over the hemisphere u_tau >= 0, is nondecreasing in every
// coordinate of the low corner A, and c_down(B), over u_tau <= 0,
// nonincreasing in every coordinate of the high corner B. A box [A, B] has
// worst quality >= q iff both are >= q (Theorem 2). Internal: the
// threshold methods (pipeline/threshold.hpp, quality_bound.hpp) stand on it.

#include <functional>
#include <optional>
#include <vector>

#include "closure/closure_model.hpp"
#include "fcregions/problem.hpp"
#include "quality/boundary_search.hpp"
#include "quality/quality.hpp"

namespace fcregions {

// The smallest s in [lo, hi] with keeps(s), to the resolution of doubles,
// for a monotone predicate (false below some s, true above) with keeps(hi):
// bisection that always returns a point where keeps holds.
double smallest_keeping(const std::function<bool(double)>& keeps, double lo, double hi);

class QualityFrame {
 public:
  // `allowed[i]`: finger i's allowed interval (arc length); q: the threshold.
  QualityFrame(const ClosureModel& closure, double rho, double q, const std::vector<Interval>& allowed);

  std::size_t size() const { return lo_.size(); }
  double threshold() const { return q_; }
  double length_scale() const { return closure_->model().length_scale; }
  const ClosureModel& closure() const { return *closure_; }
  // The polygon's orientation o: frame coordinates are o times arc lengths.
  int orientation() const { return o_; }
  // Finger i's allowed interval in the frame.
  double lo(std::size_t i) const { return lo_[i]; }
  double hi(std::size_t i) const { return hi_[i]; }

  // The hemisphere minima at the grasp with frame coordinates x, and a
  // direction attaining each (quality/quality.hpp; not clipped at 0).
  Support up(const std::vector<double>& x) const;
  Support down(const std::vector<double>& x) const;
  // Whether up(x).value >= q and down(x).value >= q (planes_reach).
  bool up_keeps(const std::vector<double>& x) const;
  bool down_keeps(const std::vector<double>& x) const;
  // Probes for boundary_search.hpp along a path x(s) = base + s * dir of
  // frame coordinates, every dir_i >= 0 (c_up rises along it and c_down
  // falls) or every dir_i <= 0 (the reverse): up_probe holds iff
  // up_keeps(x(s)), down_probe iff down_keeps(x(s)). A miss's cut is the
  // first s (where the side rises; the last s where it falls) at which
  // some moving finger reaches its threshold (up_thresholds,
  // down_thresholds) for a direction along which every wrench at x(s) is
  // below q: short of it every wrench stays below q along that direction.
  // Its guess is the s at which the plane missed, moving with its three
  // wrenches (or with a flat facet's, all moving alike), reaches q.
  Probe up_probe(const std::vector<double>& base, const std::vector<double>& dir, double s) const;
  Probe down_probe(const std::vector<double>& base, const std::vector<double>& dir, double s) const;
  // How fast each primitive wrench's torque component moves per unit of
  // its finger's frame coordinate (o kappa / rho > 0).
  double torque_rate(std::size_t primitive) const;
  // The primitive wrenches at x (quality_wrenches).
  std::vector<Eigen::Vector3d> wrenches(const std::vector<double>& x) const;
  // Whether the box [a, b] (frame corners) has worst quality >= q.
  bool keeps(const std::vector<double>& a, const std::vector<double>& b) const {
    return up_keeps(a) && down_keeps(b);
  }

  // Arc-length box of the frame corners a <= b, and the frame corners of a box.
  std::vector<Interval> box(const std::vector<double>& a, const std::vector<double>& b) const;
  std::vector<double> low(const std::vector<Interval>& box) const;
  std::vector<double> high(const std::vector<Interval>& box) const;
  // Arc lengths of frame coordinates.
  std::vector<double> grasp(const std::vector<double>& x) const;

  // The thresholds of one direction u (docs/quality.md section 7): for u in
  // the up hemisphere, h_A(u) >= q iff some finger i has A_i >= result[i];
  // for u in the down hemisphere, h_B(u) >= q iff some finger i has
  // B_i <= result[i]. +-infinity when no position of the finger (or every
  // one) gives a primitive wrench of component q along u.
  std::vector<double> up_thresholds(const Eigen::Vector3d& u) const;
  std::vector<double> down_thresholds(const Eigen::Vector3d& u) const;

 private:
  // Whether x keeps q on a hemisphere (as up_keeps, down_keeps) and when
  // not, a direction along which every wrench at x is below q, when the
  // plane found shows one (none for the equator, or a plane within
  // rounding of q), with that plane's offset.
  struct Miss {
    bool keeps = false;
    std::optional<Eigen::Vector3d> direction;
    double offset = 0.0;
  };
  Miss miss(const std::vector<Eigen::Vector3d>& w, Hemisphere hemisphere) const;
  // up_probe (hemisphere up) and down_probe.
  Probe probe(const std::vector<double>& base, const std::vector<double>& dir, double s, Hemisphere hemisphere) const;
  // How far along dir (raising the missed side's quality) the missed plane
  // of the wrenches w reaches q: Newton on its own offset as its wrenches
  // move, from the plane found and else from the nearest one
  // (min_support); none when the plane holds other than three wrenches
  // that move apart, or Newton does not settle.
  std::optional<double> plane_reaches(const std::vector<Eigen::Vector3d>& w, const std::vector<double>& dir,
                                      const Miss& miss, Hemisphere hemisphere) const;
  // plane_reaches for the plane of normal u and offset d.
  std::optional<double> plane_root(const std::vector<Eigen::Vector3d>& w, const std::vector<double>& dir,
                                   const Eigen::Vector3d& u, double d) const;

  const ClosureModel* closure_;
  double rho_;
  double q_;
  int o_;
  std::vector<double> lo_, hi_;
  bool equator_reaches_ = false;  // the equator's support is >= q (the same for every grasp)
};

}  // namespace fcregions
