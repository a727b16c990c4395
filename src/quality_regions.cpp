#include "fcregions/quality_regions.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <nlopt.hpp>

#include "fcregions/nlopt_program.hpp"
#include "fcregions/number_text.hpp"
#include "fcregions/quality.hpp"
#include "fcregions/quality_bound.hpp"
#include "fcregions/quality_frame.hpp"
#include "fcregions/tolerance.hpp"

namespace fcregions {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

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
    const std::vector<double> a0 = frame_->low(box);
    // Consecutive fingers on one edge, in the box's order.
    std::vector<std::pair<std::size_t, std::size_t>> order;
    for (std::size_t i = 0; i < a0.size(); ++i) {
      std::optional<std::size_t> next;
      for (std::size_t j = 0; j < a0.size(); ++j)
        if (j != i && problem_->fingers[j].edge == problem_->fingers[i].edge && a0[j] > a0[i] &&
            (!next || a0[j] < a0[*next]))
          next = j;
      if (next) order.push_back({i, *next});
    }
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
