#include "pipeline/threshold_refine.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <utility>
#include <Eigen/Geometry>
#include <nlopt.hpp>

#include "base/tolerance.hpp"
#include "methods/method.hpp"
#include "quality/quality_frame.hpp"
#include "solvers/nlopt_program.hpp"

namespace fcregions {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Rounds of the facet refinement: each adds a facet or a longer box; a
// handful suffice where it gains at all (docs/quality.md section 7.3).
constexpr int kRefineRounds = 30;

// A facet of a grasp's hull: the plane through three primitive wrenches,
// oriented away from the origin as it was when it was met.
struct Facet {
  std::array<std::size_t, 3> primitives;
  double sign = 1.0;

  // The plane's distance from the origin at the wrenches w, positive on
  // the side it was met from; -infinity when the three are collinear.
  double offset(const std::vector<Eigen::Vector3d>& w) const {
    const Eigen::Vector3d normal =
        (w[primitives[1]] - w[primitives[0]]).cross(w[primitives[2]] - w[primitives[0]]);
    const double length = normal.norm();
    return length > 0 ? sign * normal.dot(w[primitives[0]]) / length : -kInf;
  }
};

// The facet of the wrenches w on which the support's direction attains its
// minimum (the three wrenches farthest along it), added to `facets` when
// new and not on the equator (there the minimum is the force-only support,
// the same for every grasp); whether it was added.
bool add_facet(std::vector<Facet>& facets, const std::vector<Eigen::Vector3d>& w, const Support& s) {
  if (w.size() < 3 || s.direction.z() == 0) return false;
  std::vector<std::size_t> by(w.size());
  for (std::size_t j = 0; j < w.size(); ++j) by[j] = j;
  std::partial_sort(by.begin(), by.begin() + 3, by.end(),
                    [&](std::size_t i, std::size_t j) { return s.direction.dot(w[i]) > s.direction.dot(w[j]); });
  Facet f{{by[0], by[1], by[2]}, 1.0};
  std::sort(f.primitives.begin(), f.primitives.end());
  for (const Facet& g : facets)
    if (g.primitives == f.primitives) return false;
  const Eigen::Vector3d normal = (w[f.primitives[1]] - w[f.primitives[0]]).cross(w[f.primitives[2]] - w[f.primitives[0]]);
  if (!(normal.norm() > 0)) return false;
  f.sign = normal.dot(s.direction) >= 0 ? 1.0 : -1.0;
  facets.push_back(f);
  return true;
}

// One refinement: the point x = (A, z) it stands at, which keeps q, and
// the facets met so far at A and at A + z.
class FacetRefinement {
 public:
  FacetRefinement(const ThresholdSearch& search, const std::vector<Interval>& box)
      : search_(search), frame_(search.frame()), n_(frame_.size()), x_(frame_.low(box)),
        order_(search.order_of(frame_.low(box))), q_(frame_.threshold()),
        slack_(tol::kConstraint * frame_.length_scale()) {
    x_.push_back(min_length(box));
  }

  // The end of the refinement, as refine() returns it.
  std::vector<Interval> run(const std::vector<Interval>& box) {
    if (!keeps_at(x_)) return box;
    meet(x_);
    bounds();
    for (int round = 0; round < kRefineRounds; ++round)
      if (!step()) break;
    if (!(x_[n_] > min_length(box))) return box;
    const auto [a, b] = corners(x_);
    return frame_.box(a, b);
  }

 private:
  // The corners A and A + z of the point v = (A, z).
  std::pair<std::vector<double>, std::vector<double>> corners(const std::vector<double>& v) const {
    std::vector<double> a(v.begin(), v.begin() + static_cast<long>(n_)), b = a;
    for (double& e : b) e += v[n_];
    return std::pair{a, b};
  }
  // Adds the facets that bind at v; whether one was new.
  bool meet(const std::vector<double>& v) {
    const auto [a, b] = corners(v);
    const bool new_up = add_facet(up_, frame_.wrenches(a), frame_.up(a));
    const bool new_down = add_facet(down_, frame_.wrenches(b), frame_.down(b));
    return new_up || new_down;
  }
  bool keeps_at(const std::vector<double>& v) const {
    const auto [a, b] = corners(v);
    return v[n_] > 0 && search_.keeps(frame_.box(a, b));
  }
  // The bounds of COBYLA's variables: A within the allowed intervals, z
  // from 0 to the span of them all.
  void bounds() {
    for (std::size_t i = 0; i < n_; ++i) {
      lower_.push_back(frame_.lo(i));
      upper_.push_back(frame_.hi(i));
    }
    lower_.push_back(0.0);
    upper_.push_back(*std::max_element(upper_.begin(), upper_.end()) -
                     *std::min_element(lower_.begin(), lower_.end() - 1));
  }

  // One round; false when it ends the refinement.
  bool step() {
    const std::vector<double> end = cobyla_end();
    if (keeps_at(end) && end[n_] > x_[n_] + slack_) {
      x_ = end;
      meet(x_);
      return true;
    }
    if (meet(end)) return true;
    // COBYLA's tolerance: back along the step until it keeps q.
    std::optional<std::vector<double>> kept;
    for (double s = 0.5; s > 1e-6 && !kept; s /= 2) {
      std::vector<double> mid = x_;
      for (std::size_t i = 0; i <= n_; ++i) mid[i] += s * (end[i] - x_[i]);
      if (keeps_at(mid) && mid[n_] > x_[n_] + slack_) kept = mid;
    }
    if (!kept) return false;
    x_ = *kept;
    meet(x_);
    return true;
  }

  // Where COBYLA ends from x, maximising z under the constraints (<= 0): q
  // minus each facet's offset, then A_i + z - hi_i, then A_i + z + min_gap
  // - A_j for consecutive fingers on an edge.
  std::vector<double> cobyla_end() const {
    nlopt::opt opt = nlopt_program::cobyla(lower_, upper_, x_[n_] / 16);
    opt.set_max_objective([](unsigned size, const double* v, double*, void*) { return v[size - 1]; }, nullptr);
    opt.add_inequality_mconstraint(constraints, const_cast<FacetRefinement*>(this),
                                   std::vector<double>(up_.size() + down_.size() + n_ + order_.size(), 0.0));
    return nlopt_program::optimize_from(opt, x_);
  }
  static void constraints(unsigned m, double* result, unsigned size, const double* v, double*, void* raw) {
    const FacetRefinement& d = *static_cast<const FacetRefinement*>(raw);
    std::vector<double> a(v, v + d.n_), b = a;
    for (double& e : b) e += v[d.n_];
    const std::vector<Eigen::Vector3d> wa = d.frame_.wrenches(a), wb = d.frame_.wrenches(b);
    unsigned k = 0;
    for (const Facet& f : d.up_) result[k++] = d.q_ - f.offset(wa);
    for (const Facet& f : d.down_) result[k++] = d.q_ - f.offset(wb);
    for (std::size_t i = 0; i < d.n_; ++i) result[k++] = b[i] - d.frame_.hi(i);
    for (const auto& [i, j] : d.order_) result[k++] = b[i] + d.search_.problem().min_gap - a[j];
    (void)m, (void)size;
  }

  const ThresholdSearch& search_;
  const QualityFrame& frame_;
  const std::size_t n_;
  std::vector<double> x_;  // A, then z
  const EdgeOrder order_;
  const double q_, slack_;
  std::vector<Facet> up_, down_;  // the facets met so far, at A and at A + z
  std::vector<double> lower_, upper_;
};

}  // namespace

std::vector<Interval> refine(const ThresholdSearch& search, const std::vector<Interval>& box) {
  return FacetRefinement(search, box).run(box);
}

}  // namespace fcregions
