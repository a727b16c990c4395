#include "pipeline/threshold_refine.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <utility>
#include <Eigen/Geometry>

#include "base/tolerance.hpp"
#include "methods/method.hpp"
#include "quality/quality_frame.hpp"
#include "solvers/simplex.hpp"

namespace fcregions {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Rounds of the facet refinement: each adds a facet or a longer box; a
// handful suffice where it gains at all (docs/quality.md section 7.3).
constexpr int kRefineRounds = 30;
// How far a round's end that misses q by its slack is moved back towards
// the last kept point, as powers of two of the step: 2^-44 of it is a few
// 1e-14 of a length, below the exact stage's kReduceMargin.
constexpr int kBackOff[] = {44, 32, 20};
// How far inside q the ascent keeps each facet it linearises, in wrench
// units (unit forces, torques over rho, offsets of order one): above the
// rounding of a plane's offset (a few 1e-16), so that the points Newton's
// steps converge to land inside the curved facets, and so small that the
// box is shorter than the optimum by about as little, less than the exact
// stage's kReduceMargin (1e-13 relative, threshold_exact.cpp): a box 1e-12
// short (an inset of 1e-12) left the stage a node at the optimum to bisect
// for 128 nodes on star-mu0.02-N8 at q = 0.05.
constexpr double kFacetInset = 1e-14;
// The ascent stops when a step gains, or the trust region is, below this
// fraction of the length scale (the rounding of coordinates is a few
// 1e-16 of it), or after kAscentSteps steps (most ascents take 3 to 20; one
// that mends a facet whose slope vanishes there converges only linearly).
constexpr double kAscentStop = 1e-13;
constexpr int kAscentSteps = 60;
// The weight of a point's distance outside the facets against its length
// in the ascent's merit: above the multipliers of the facets that bind
// (order one where the facets are normalised by their gradients).
constexpr double kPenalty = 10.0;
// What a unit of a finger's movement costs a step against a unit of
// length: it only breaks the ties between steps of one gain (so a finger
// that gains nothing stays where it is), three orders above the small
// simplex's tolerance on reduced costs (1e-12) so that it is seen; it
// blocks only a move of 1e9 times what it gains. (At 1e-3 it blocked
// star-mu0.02-N8's optimum, reached by moving one finger 2 240 times the
// gain.)
constexpr double kStepCost = 1e-9;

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

  // The offset's derivatives by the torque components of its three
  // wrenches: moving vertex k along the torque axis by d moves the plane
  // by lambda_k n_tau d, lambda the barycentric coordinates of the
  // origin's foot on it and n its unit normal (the derivative Newton's
  // facet_root uses, quality_frame.cpp). Zeros for collinear wrenches.
  std::array<double, 3> slopes(const std::vector<Eigen::Vector3d>& w) const {
    const Eigen::Vector3d &p0 = w[primitives[0]], &p1 = w[primitives[1]], &p2 = w[primitives[2]];
    const Eigen::Vector3d m = (p1 - p0).cross(p2 - p0);
    const double area2 = m.squaredNorm();
    if (!(area2 > 0)) return {0.0, 0.0, 0.0};
    const Eigen::Vector3d n = sign * m / std::sqrt(area2);
    const Eigen::Vector3d foot = n.dot(p0) * n;
    const std::array<const Eigen::Vector3d*, 3> p{&p0, &p1, &p2};
    std::array<double, 3> out{};
    for (int k = 0; k < 3; ++k)
      out[k] = m.dot((*p[(k + 1) % 3] - foot).cross(*p[(k + 2) % 3] - foot)) / area2 * n.z();
    return out;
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
    from_ = x_;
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
  // The bounds of the ascent's variables: A within the allowed piece each
  // finger's region is in at x_ (the allowed interval, or with an annulus
  // the piece of it outside the hole: a region must lie in one, and the
  // ascent keeps to the one it starts in), z from 0 to the span of them
  // all; the pieces' upper ends for the rows A_i + z <= hi_i.
  void bounds() {
    const int o = frame_.orientation();
    for (std::size_t i = 0; i < n_; ++i) {
      double lo = frame_.lo(i), hi = frame_.hi(i);
      for (const Interval& piece : search_.problem().allowed_pieces(i)) {
        const double a = o > 0 ? piece.lo : -piece.hi, b = o > 0 ? piece.hi : -piece.lo;
        if (a <= x_[i] && x_[i] + x_[n_] <= b) lo = std::max(lo, a), hi = std::min(hi, b);
      }
      lower_.push_back(lo);
      upper_.push_back(hi);
    }
    lower_.push_back(0.0);
    upper_.push_back(*std::max_element(upper_.begin(), upper_.end()) -
                     *std::min_element(lower_.begin(), lower_.end() - 1));
  }

  // One round; false when it ends the refinement.
  bool step() {
    const std::vector<double> end = ascent_end(from_);
    from_ = end;
    if (keeps_at(end) && end[n_] > x_[n_] + slack_) {
      x_ = end;
      meet(x_);
      return true;
    }
    if (meet(end)) return true;
    // With no new facet the end fails the exact test only by a plane
    // within its slack (tol::kHullPlane) of one met, or by one of several
    // wrenches tied along the support (four fingers of one torque at the
    // pole on alternate-mu0-N8, whose planes differ by 1e-13): the point a
    // hair back towards the last kept one, when it keeps q, ends the
    // refinement. (Halving the step back, as when COBYLA ended a hair
    // outside, found no longer box on the bench instances and cost a tenth
    // of their threshold solves.)
    for (const int back : kBackOff) {
      std::vector<double> near = end;
      for (std::size_t i = 0; i <= n_; ++i) near[i] -= std::ldexp(end[i] - x_[i], -back);
      if (keeps_at(near) && near[n_] > x_[n_] + slack_) {
        x_ = near;
        break;
      }
    }
    return false;
  }

  // One constraint g(v) <= 0 of the refined program, linearised at v.
  struct Linear {
    double value = 0.0;
    std::vector<double> gradient;
    bool facet = false;  // a facet's (curved), not a linear row
  };

  // Every constraint at v = (A, z) with its gradient: q minus each facet's
  // offset (the up facets at A, the down ones at A + z), then
  // A_i + z - hi_i (hi_i the upper end of finger i's piece, upper_), then
  // A_i + z + min_gap - A_j for consecutive fingers on an edge.
  std::vector<Linear> linearised(const std::vector<double>& v) const {
    const auto [a, b] = corners(v);
    const std::vector<Eigen::Vector3d> wa = frame_.wrenches(a), wb = frame_.wrenches(b);
    std::vector<Linear> out;
    auto facet = [&](const Facet& f, const std::vector<Eigen::Vector3d>& w, bool down) {
      Linear c{q_ - f.offset(w), std::vector<double>(n_ + 1, 0.0), true};
      const std::array<double, 3> slope = f.slopes(w);
      for (int k = 0; k < 3; ++k) {
        const std::size_t j = f.primitives[k];
        const double d = slope[k] * frame_.torque_rate(j);
        c.gradient[frame_.closure().model().primitives[j].finger] -= d;
        if (down) c.gradient[n_] -= d;
      }
      out.push_back(std::move(c));
    };
    for (const Facet& f : up_) facet(f, wa, false);
    for (const Facet& f : down_) facet(f, wb, true);
    auto row = [&](double value, std::size_t plus, std::optional<std::size_t> minus) {
      Linear c{value, std::vector<double>(n_ + 1, 0.0), false};
      c.gradient[plus] = 1.0;
      c.gradient[n_] = 1.0;
      if (minus) c.gradient[*minus] = -1.0;
      out.push_back(std::move(c));
    };
    for (std::size_t i = 0; i < n_; ++i) row(b[i] - upper_[i], i, std::nullopt);
    for (const auto& [i, j] : order_) row(b[i] + search_.problem().min_gap - a[j], i, j);
    return out;
  }

  // How far v is outside the facets met, as a length: the sum over the
  // facets it breaks of how far each is below q, over its gradient's norm.
  double violation(const std::vector<Linear>& rows) const {
    double out = 0.0;
    for (const Linear& row : rows)
      if (row.facet && row.value > 0) {
        double norm = 0.0;
        for (double g : row.gradient) norm += g * g;
        out += norm > 0 ? row.value / std::sqrt(norm) : kInf;
      }
    return out;
  }

  // The step d from v within the trust region |d_k| <= radius and the
  // variables' bounds that maximises d_z less kStepCost times its length
  // (|d|_1 over the fingers: a finger that the bound does not need stays
  // where it is, rather than going to a corner of the region where the
  // curvature of the facets it moves breaks them) under the constraints
  // linearised at v, each facet kept kFacetInset inside q. None when the
  // small simplex proves no optimum (the linearised facets out of reach).
  std::optional<std::vector<double>> linear_step(const std::vector<double>& v, const std::vector<Linear>& rows,
                                                 double radius) const {
    const double L = frame_.length_scale();
    // d_k = L (up_k - down_k), up, down >= 0: columns k and vars + k.
    const auto vars = static_cast<Eigen::Index>(n_ + 1), m = static_cast<Eigen::Index>(rows.size());
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * vars + m, 2 * vars);
    Eigen::VectorXd b(2 * vars + m), c(2 * vars);
    for (Eigen::Index k = 0; k < vars; ++k) {
      A(k, k) = 1.0;
      b(k) = std::max(0.0, std::min(radius, upper_[k] - v[k])) / L;
      A(vars + k, vars + k) = 1.0;
      b(vars + k) = std::max(0.0, std::min(radius, v[k] - lower_[k])) / L;
      c(k) = -kStepCost;
      c(vars + k) = -kStepCost;
    }
    c(n_) += 1.0;
    c(vars + n_) -= 1.0;
    for (Eigen::Index r = 0; r < m; ++r) {
      const Linear& row = rows[r];
      // A facet's row in wrench units (order one), a linear row in units of L.
      const double unit = row.facet ? L : 1.0;
      for (Eigen::Index k = 0; k < vars; ++k) {
        A(2 * vars + r, k) = row.gradient[k] * unit;
        A(2 * vars + r, vars + k) = -row.gradient[k] * unit;
      }
      b(2 * vars + r) = row.facet ? -row.value - kFacetInset : -row.value / L;
    }
    const SimplexResult lp = simplex_maximize(A, b, c);
    if (lp.status != SimplexStatus::optimal) return std::nullopt;
    std::vector<double> d(n_ + 1);
    for (Eigen::Index k = 0; k < vars; ++k) d[k] = (lp.x(k) - lp.x(vars + k)) * L;
    return d;
  }

  // A point of the ascent, its constraints linearised there, how far it
  // is outside the facets and its merit, v_z - kPenalty * that.
  struct Point {
    std::vector<double> v;
    std::vector<Linear> rows;
    double breaks = 0.0, merit = 0.0;
  };
  Point point(std::vector<double> v) const {
    Point p{std::move(v), {}, 0.0, 0.0};
    p.rows = linearised(p.v);
    p.breaks = violation(p.rows);
    p.merit = p.v[n_] - kPenalty * p.breaks;
    return p;
  }
  // The point v + d, d = linear_step(v, rows, radius) (its largest
  // coordinate in `reach`); none without a step. Where it breaks curved
  // facets and loses merit, the step the same program takes from there
  // corrects it to second order (the second-order correction of SQP
  // methods: Newton on the facets broken), returned when the two together
  // raise the merit.
  std::optional<Point> trial(const Point& p, double radius, double& reach) const {
    auto moved = [&](const Point& from, const std::vector<double>& d) {
      std::vector<double> v = from.v;
      for (std::size_t k = 0; k <= n_; ++k) v[k] += d[k];
      return point(std::move(v));
    };
    const std::optional<std::vector<double>> d = linear_step(p.v, p.rows, radius);
    if (!d) return std::nullopt;
    reach = 0.0;
    for (double e : *d) reach = std::max(reach, std::abs(e));
    const double stop = kAscentStop * frame_.length_scale();
    // Nothing to gain inside the facets: the linearised program's optimum.
    if (!(reach > stop) || (p.breaks == 0 && !((*d)[n_] > stop))) return std::nullopt;
    Point next = moved(p, *d);
    if (next.merit > p.merit || !(next.breaks > 0)) return next;
    if (const std::optional<std::vector<double>> back = linear_step(next.v, next.rows, radius)) {
      Point corrected = moved(next, *back);
      if (corrected.merit > p.merit) return corrected;
    }
    return next;
  }

  // Where the ascent ends from `start`: sequential linear programs in a trust
  // region (linear_step), which at a vertex of the constraints is
  // Newton's method on the ones that bind. Its points may be outside the
  // curved facets by the linearisation's error (second order in the
  // step): a trial is kept when it raises the merit (the radius doubled
  // when the step reached it), else the radius is cut to a quarter of the
  // step; it ends when a kept point inside every facet gains less than
  // kAscentStop. The inset brings the points that converge inside every
  // facet; the longest point inside them all is returned (x_ when none is
  // longer). COBYLA, which stood here, took 60 to 260 evaluations a run
  // and ended a hair outside.
  std::vector<double> ascent_end(const std::vector<double>& start) const {
    const double stop = kAscentStop * frame_.length_scale();
    Point p = point(start);
    std::vector<double> best = x_;
    double radius = upper_[n_] / 4;
    for (int step = 0; step < kAscentSteps && radius > stop; ++step) {
      double reach = 0.0;
      std::optional<Point> next = trial(p, radius, reach);
      if (!next) break;
      if (!(next->merit > p.merit)) {
        radius = reach / 4;
        continue;
      }
      const double gain = next->merit - p.merit;
      if (reach >= radius / 2) radius *= 2;
      p = std::move(*next);
      if (p.breaks > 0) continue;
      if (p.v[n_] > best[n_]) best = p.v;
      if (gain <= stop) break;
    }
    return best;
  }

  const ThresholdSearch& search_;
  const QualityFrame& frame_;
  const std::size_t n_;
  std::vector<double> x_;  // A, then z
  // Where the next round's ascent starts: where the last one ended (which
  // broke a facet not met then, now met: Newton from there mends it in a
  // step or two), first x_.
  std::vector<double> from_;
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
