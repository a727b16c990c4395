#include "pipeline/threshold.hpp"

#include <algorithm>
#include <array>
#include <functional>
#include <limits>
#include <Eigen/Geometry>
#include <nlopt.hpp>

#include "solvers/nlopt_program.hpp"
#include "base/number_text.hpp"
#include "quality/quality.hpp"
#include "quality/quality_bound.hpp"
#include "quality/quality_frame.hpp"
#include "base/tolerance.hpp"
#include "constraints/constraints.hpp"

namespace fcregions {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Rounds of the facet refinement: each adds a facet or a longer box; a
// handful suffice where it gains at all (docs/quality.md section 7.3).
constexpr int kRefineRounds = 30;

// Rounds of the compass search for a box's best grasp: with steps halved
// whenever no coordinate move improves, 30 halvings take a quarter of a
// region below 1e-9 of it; the rest allow moves.
constexpr int kCompassRounds = 200;
// Fingers up to which the best grasp's search starts from every corner of
// the box too (2^10 corners, each two hemisphere minima).
constexpr std::size_t kCornerFingers = 10;

using Objective = std::function<double(const std::vector<double>&)>;

// Runs COBYLA from x within [lower, upper], maximising f subject to
// g(x) <= 0; returns the best point it met (its last one when it failed).
std::vector<double> cobyla(const Objective& f, const Objective& g, std::vector<double> x,
                           const std::vector<double>& lower, const std::vector<double>& upper, double step) {
  auto eval = [](unsigned n, const double* v, double*, void* data) {
    return (*static_cast<const Objective*>(data))(std::vector<double>(v, v + n));
  };
  nlopt::opt opt = nlopt_program::cobyla(lower, upper, step);
  opt.set_max_objective(eval, const_cast<Objective*>(&f));
  opt.add_inequality_constraint(eval, const_cast<Objective*>(&g), 0.0);
  return nlopt_program::optimize_from(opt, std::move(x));
}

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

class Threshold {
 public:
  Threshold(const Problem& problem, const QualityFrame& frame) : problem_(&problem), frame_(&frame) {}

  // Whether the box is within the constraints and keeps q.
  bool keeps(const std::vector<Interval>& box) const {
    return !constraint_violation(*problem_, box) && frame_->keeps(frame_->low(box), frame_->high(box));
  }

  // A grasp of the box with a large epsilon (frame coordinates): compass
  // search (epsilon is a minimum of smooth pieces, on which a
  // derivative-free local search with shrinking steps is robust), each
  // finger's step starting at a quarter of its region, from the best of
  // the box's centre and, up to kCornerFingers fingers, its corners (where
  // epsilon, a minimum of functions monotone along each finger's
  // direction, is often largest).
  std::vector<double> best_grasp(const std::vector<Interval>& box) const {
    const std::vector<double> a = frame_->low(box), b = frame_->high(box);
    auto epsilon = [&](const std::vector<double>& t) { return std::min(frame_->up(t).value, frame_->down(t).value); };
    std::vector<double> x, step;
    for (std::size_t i = 0; i < a.size(); ++i) {
      x.push_back(a[i] + (b[i] - a[i]) / 2);
      step.push_back((b[i] - a[i]) / 4);
    }
    double value = epsilon(x);
    if (a.size() <= kCornerFingers)
      for (std::size_t mask = 0; mask < (std::size_t{1} << a.size()); ++mask) {
        std::vector<double> corner = a;
        for (std::size_t i = 0; i < a.size(); ++i)
          if (mask >> i & 1) corner[i] = b[i];
        const double v = epsilon(corner);
        if (v > value) value = v, x = std::move(corner);
      }
    const double smallest = tol::kConstraint * frame_->length_scale();
    for (int round = 0; round < kCompassRounds; ++round) {
      bool moved = false;
      for (std::size_t i = 0; i < x.size(); ++i)
        for (const double sign : {1.0, -1.0}) {
          std::vector<double> y = x;
          y[i] = std::clamp(y[i] + sign * step[i], a[i], b[i]);
          const double v = epsilon(y);
          if (v > value) value = v, x = std::move(y), moved = true;
        }
      if (moved) continue;
      bool small = true;
      for (double& h : step) small = (h /= 2) <= smallest && small;
      if (small) break;
    }
    return x;
  }

  // Each corner of the box moved towards c (a grasp of quality >= q) until
  // it keeps q: the corners are nested along the way, so each corner's
  // quality is monotone in the step (docs/quality.md, Lemma 2).
  std::vector<Interval> shrink(const std::vector<Interval>& box, const std::vector<double>& c) const {
    const std::vector<double> a = frame_->low(box), b = frame_->high(box);
    auto towards = [&](const std::vector<double>& from, double s) {
      std::vector<double> x = from;
      for (std::size_t i = 0; i < x.size(); ++i) x[i] += s * (c[i] - from[i]);
      return x;
    };
    const double q = frame_->threshold();
    const double sa = smallest_keeping([&](double s) { return frame_->up(towards(a, s)).value >= q; }, 0.0, 1.0);
    const double sb = smallest_keeping([&](double s) { return frame_->down(towards(b, s)).value >= q; }, 0.0, 1.0);
    return frame_->box(towards(a, sa), towards(b, sb));
  }

  // The longest z for the low corner a: within the allowed intervals, the
  // order of the fingers sharing an edge (as in `order`, min_gap apart),
  // and c_down(a + z) >= q; negative when no z >= 0 qualifies, by how far.
  double length_at(const std::vector<double>& a, const std::vector<std::pair<std::size_t, std::size_t>>& order) const {
    double cap = kInf;
    for (std::size_t i = 0; i < a.size(); ++i) cap = std::min(cap, frame_->hi(i) - a[i]);
    for (const auto& [i, j] : order) cap = std::min(cap, a[j] - a[i] - problem_->min_gap);
    if (cap < 0) return cap;
    const double q = frame_->threshold();
    auto b = [&](double z) {
      std::vector<double> x = a;
      for (double& v : x) v += z;
      return x;
    };
    const double at0 = frame_->down(a).value;
    if (at0 < q) return (at0 - q) * frame_->length_scale();
    const double t = smallest_keeping([&](double s) { return frame_->down(b(cap - s)).value >= q; }, 0.0, cap);
    return cap - t;
  }

  // From a box that keeps q: NLopt over the low corner a, maximising
  // length_at(a) under c_up(a) >= q; the box it ends at when it keeps q
  // and is longer, else the box itself.
  std::vector<Interval> improve(const std::vector<Interval>& box) const {
    if (!(min_length(box) > 0)) return box;  // no step to start COBYLA with (a grasp of quality exactly q)
    const std::vector<double> a0 = frame_->low(box);
    const std::vector<std::pair<std::size_t, std::size_t>> order = order_of(a0);
    const double q = frame_->threshold();
    const Objective length = [&](const std::vector<double>& a) { return length_at(a, order); };
    const Objective below = [&](const std::vector<double>& a) { return q - frame_->up(a).value; };
    std::vector<double> lower, upper;
    for (std::size_t i = 0; i < a0.size(); ++i) {
      lower.push_back(frame_->lo(i));
      upper.push_back(frame_->hi(i));
    }
    const std::vector<double> end = cobyla(length, below, a0, lower, upper, min_length(box) / 4);
    // COBYLA may end a hair outside its constraint: moving towards
    // max(end, a0), where c_up >= c_up(a0) >= q, raises c_up monotonically.
    auto towards = [&](double s) {
      std::vector<double> x = end;
      for (std::size_t i = 0; i < x.size(); ++i) x[i] += s * (std::max(end[i], a0[i]) - end[i]);
      return x;
    };
    const std::vector<double> a = towards(smallest_keeping([&](double s) { return below(towards(s)) <= 0; }, 0.0, 1.0));
    const double z = length_at(a, order);
    if (!(z > min_length(box))) return box;
    std::vector<double> b = a;
    for (double& v : b) v += z;
    const std::vector<Interval> out = frame_->box(a, b);
    return keeps(out) ? out : box;
  }

  // From a box that keeps q: the box of equal lengths [A, A + z] refined
  // by the facets that bind (docs/quality.md section 7.1, step 5). Near A
  // the up-hemisphere minimum c_up is the smallest distance from the
  // origin to the planes of the hull's facets whose normals point up, each
  // the plane through three primitive wrenches, a smooth function of at
  // most three fingers' positions (likewise c_down at A + z); the minimum
  // of them is what stalls COBYLA on c_up itself. So COBYLA maximises z
  // with each facet met so far as its own smooth constraint (its plane at
  // least q from the origin), and the allowed intervals and the order of
  // shared edges as linear ones. Its end is checked exactly: kept when it
  // keeps q and is longer; otherwise the facets that bind there join the
  // set (or, with none new, the step towards it is halved until it keeps
  // q). Up to kRefineRounds rounds. The longest box met when longer, else
  // the box.
  std::vector<Interval> refine(const std::vector<Interval>& box) const {
    const std::size_t n = frame_->size();
    std::vector<double> x = frame_->low(box);  // A, then z
    x.push_back(min_length(box));
    const std::vector<std::pair<std::size_t, std::size_t>> order = order_of(frame_->low(box));
    const double q = frame_->threshold(), slack = tol::kConstraint * frame_->length_scale();
    std::vector<Facet> up, down;  // the facets met so far, at A and at A + z
    auto corners = [&](const std::vector<double>& v) {
      std::vector<double> a(v.begin(), v.begin() + static_cast<long>(n)), b = a;
      for (double& e : b) e += v[n];
      return std::pair{a, b};
    };
    // Adds the facets that bind at v; whether one was new.
    auto meet = [&](const std::vector<double>& v) {
      const auto [a, b] = corners(v);
      const bool new_up = add_facet(up, frame_->wrenches(a), frame_->up(a));
      const bool new_down = add_facet(down, frame_->wrenches(b), frame_->down(b));
      return new_up || new_down;
    };
    auto keeps_at = [&](const std::vector<double>& v) {
      const auto [a, b] = corners(v);
      return v[n] > 0 && keeps(frame_->box(a, b));
    };
    if (!keeps_at(x)) return box;
    meet(x);
    std::vector<double> lower, upper;
    for (std::size_t i = 0; i < n; ++i) {
      lower.push_back(frame_->lo(i));
      upper.push_back(frame_->hi(i));
    }
    lower.push_back(0.0);
    upper.push_back(*std::max_element(upper.begin(), upper.end()) - *std::min_element(lower.begin(), lower.end() - 1));
    for (int round = 0; round < kRefineRounds; ++round) {
      // Constraints <= 0: q minus each facet's offset, then A_i + z - hi_i,
      // then A_i + z + min_gap - A_j for consecutive fingers on an edge.
      struct Data {
        const Threshold* self;
        const std::vector<Facet>* up;
        const std::vector<Facet>* down;
        const std::vector<std::pair<std::size_t, std::size_t>>* order;
        std::size_t n;
        double q;
      } data{this, &up, &down, &order, n, q};
      auto constraints = [](unsigned m, double* result, unsigned size, const double* v, double*, void* raw) {
        const Data& d = *static_cast<const Data*>(raw);
        std::vector<double> a(v, v + d.n), b = a;
        for (double& e : b) e += v[d.n];
        const std::vector<Eigen::Vector3d> wa = d.self->frame_->wrenches(a), wb = d.self->frame_->wrenches(b);
        unsigned k = 0;
        for (const Facet& f : *d.up) result[k++] = d.q - f.offset(wa);
        for (const Facet& f : *d.down) result[k++] = d.q - f.offset(wb);
        for (std::size_t i = 0; i < d.n; ++i) result[k++] = b[i] - d.self->frame_->hi(i);
        for (const auto& [i, j] : *d.order) result[k++] = b[i] + d.self->problem_->min_gap - a[j];
        (void)m, (void)size;
      };
      nlopt::opt opt = nlopt_program::cobyla(lower, upper, x[n] / 16);
      opt.set_max_objective([](unsigned size, const double* v, double*, void*) { return v[size - 1]; }, nullptr);
      opt.add_inequality_mconstraint(constraints, &data,
                                     std::vector<double>(up.size() + down.size() + n + order.size(), 0.0));
      const std::vector<double> end = nlopt_program::optimize_from(opt, x);
      if (keeps_at(end) && end[n] > x[n] + slack) {
        x = end;
        meet(x);
        continue;
      }
      if (meet(end)) continue;
      // COBYLA's tolerance: back along the step until it keeps q.
      std::optional<std::vector<double>> kept;
      for (double s = 0.5; s > 1e-6 && !kept; s /= 2) {
        std::vector<double> mid = x;
        for (std::size_t i = 0; i <= n; ++i) mid[i] += s * (end[i] - x[i]);
        if (keeps_at(mid) && mid[n] > x[n] + slack) kept = mid;
      }
      if (!kept) break;
      x = *kept;
      meet(x);
    }
    if (!(x[n] > min_length(box))) return box;
    const auto [a, b] = corners(x);
    return frame_->box(a, b);
  }

  // Every region grown on its own, each end as far as the box stays
  // within the constraints and keeps q (both monotone in the step).
  std::vector<Interval> grow(std::vector<Interval> box) const {
    for (std::size_t i = 0; i < box.size(); ++i) {
      const Interval allowed = *problem_->allowed(i);
      for (const bool low_end : {true, false}) {
        const double room = low_end ? box[i].lo - allowed.lo : allowed.hi - box[i].hi;
        if (!(room > 0)) continue;
        auto moved = [&](double step) {
          std::vector<Interval> b = box;
          (low_end ? b[i].lo : b[i].hi) += low_end ? -step : step;
          return b;
        };
        const double t = smallest_keeping([&](double s) { return keeps(moved(room - s)); }, 0.0, room);
        box = moved(room - t);
      }
    }
    return box;
  }

 private:
  // Consecutive fingers on one edge, in the order of the corner a.
  std::vector<std::pair<std::size_t, std::size_t>> order_of(const std::vector<double>& a) const {
    std::vector<std::pair<std::size_t, std::size_t>> order;
    for (std::size_t i = 0; i < a.size(); ++i) {
      std::optional<std::size_t> next;
      for (std::size_t j = 0; j < a.size(); ++j)
        if (j != i && problem_->fingers[j].edge == problem_->fingers[i].edge && a[j] > a[i] &&
            (!next || a[j] < a[*next]))
          next = j;
      if (next) order.push_back({i, *next});
    }
    return order;
  }

  const Problem* problem_;
  const QualityFrame* frame_;
};

}  // namespace

ThresholdOutcome meet_threshold(const Problem& problem, const ClosureModel& closure,
                                const std::vector<Interval>& allowed, Method method, const MethodOutcome& outcome,
                                bool kinematic, const MethodOutcome* also) {
  const std::vector<Interval>& box = *outcome.box;
  const double q = min_quality(problem), rho = torque_scale(problem);
  const QualityFrame frame(closure, rho, q, allowed);
  const Threshold threshold(problem, frame);
  ThresholdOutcome out;
  out.record.min_quality = q;
  // On the equator the support is the same for every grasp (docs/quality.md
  // section 2): when it is below q, no grasp reaches q.
  const double equator = equator_support(quality_wrenches(closure.model(), rho, frame.grasp(frame.low(box)))).value;
  if (equator < q) {
    out.upper = 0.0;
    out.reason = "no grasp on these edges has quality " + exact_number(q) +
                 ": the forces alone resist a unit force in the worst direction with " + exact_number(equator);
    return out;
  }
  // Boxes that keep q, each with how it was made; the longest once grown
  // is the answer (growing can lift a shorter box past a longer one).
  std::vector<std::pair<std::vector<Interval>, ThresholdRegions::Made>> found;
  double floor = 0.0;  // the longest of them before growing
  auto add = [&](std::vector<Interval> b, ThresholdRegions::Made made) {
    floor = std::max(floor, min_length(b));
    found.push_back({std::move(b), made});
  };
  // Shrunk: the method's box and, for global, optimize's.
  std::vector<const MethodOutcome*> outcomes{&outcome};
  if (also && also->box) outcomes.push_back(also);
  double best_epsilon = -kInf;
  std::vector<std::vector<Interval>> shrunk;
  for (const MethodOutcome* o : outcomes) {
    const std::vector<double> c = threshold.best_grasp(*o->box);
    const double epsilon = std::min(frame.up(c).value, frame.down(c).value);
    best_epsilon = std::max(best_epsilon, epsilon);
    if (epsilon >= q) shrunk.push_back(threshold.shrink(*o->box, c));
  }
  for (const std::vector<Interval>& b : shrunk) add(b, ThresholdRegions::Made::shrunk);
  if ((method == Method::optimize || method == Method::global) && !kinematic) {
    // Improved, from each shrunk box and from each box a method built under
    // the threshold itself (optimize).
    std::vector<std::pair<std::vector<Interval>, bool>> starts;  // a box, and whether a method built it
    for (const std::vector<Interval>& b : shrunk) starts.push_back({b, false});
    for (const MethodOutcome* o : outcomes)
      if (o->within_threshold && threshold.keeps(*o->within_threshold)) starts.push_back({*o->within_threshold, true});
    for (const auto& [start, built] : starts) {
      const std::vector<Interval> improved = threshold.improve(start);
      if (built || min_length(improved) > min_length(start)) add(improved, ThresholdRegions::Made::improved);
    }
  }
  if (method == Method::global) {
    const auto longest = std::max_element(found.begin(), found.end(), [](const auto& a, const auto& b) {
      return min_length(a.first) < min_length(b.first);
    });
    const QualityBound bound =
        bound_min_length(frame, floor, {longest == found.end() ? box : longest->first},
                         [&](const std::vector<Interval>& b) { return !kinematic && threshold.keeps(b); });
    out.record.cuts = bound.cuts;
    out.upper = std::min(kinematic ? outcome.unfitted : min_length(box), bound.upper);
    if (bound.found && min_length(*bound.found) > floor) add(*bound.found, ThresholdRegions::Made::improved);
  }
  std::optional<std::vector<Interval>> best;
  for (auto& [b, made] : found) {
    if (!kinematic) b = threshold.grow(b);
    // Refined by the facets that bind, and grown again (optimize, global).
    if ((method == Method::optimize || method == Method::global) && !kinematic) {
      const std::vector<Interval> refined = threshold.grow(threshold.refine(b));
      if (min_length(refined) > min_length(b) + tol::kConstraint * frame.length_scale()) {
        b = refined;
        made = ThresholdRegions::Made::improved;
      }
    }
    if (!best || min_length(b) > min_length(*best)) {
      best = b;
      out.record.made = made;
    }
  }
  // Optimal when the bracket has closed to the resolution of every length
  // check (tolerance.hpp: kConstraint).
  if (best && out.upper && min_length(*best) >= *out.upper - tol::kConstraint * frame.length_scale())
    out.record.made = ThresholdRegions::Made::optimal;
  if (!best || !(min_length(*best) > tol::kRegion * frame.length_scale()) || !threshold.keeps(*best)) {
    out.reason = "no regions of positive length whose every grasp has quality " + exact_number(q) +
                 " were found: the best grasp of the method's force-closure box has quality " +
                 exact_number(std::max(0.0, best_epsilon));
    return out;
  }
  out.box = best;
  return out;
}

}  // namespace fcregions
