#include "pipeline/threshold_starts.hpp"

#include <algorithm>
#include <cstddef>

#include "base/tolerance.hpp"
#include "quality/quality_bound.hpp"
#include "quality/quality_frame.hpp"

namespace fcregions {
namespace {

// Rounds of the compass search for a box's best grasp: with steps halved
// whenever no coordinate move improves, 30 halvings take a quarter of a
// region below 1e-9 of it; the rest allow moves.
constexpr int kCompassRounds = 200;
// Fingers up to which the best grasp's search starts from every corner of
// the box too (2^10 corners, each two hemisphere minima).
constexpr std::size_t kCornerFingers = 10;

// A grasp of the box with a large epsilon (frame coordinates): compass
// search (epsilon is a minimum of smooth pieces, on which a
// derivative-free local search with shrinking steps is robust), each
// finger's step starting at a quarter of its region, from the best of
// the box's centre and, up to kCornerFingers fingers, its corners (where
// epsilon, a minimum of functions monotone along each finger's
// direction, is often largest).
std::vector<double> best_grasp(const QualityFrame& frame, const std::vector<Interval>& box) {
  const std::vector<double> a = frame.low(box), b = frame.high(box);
  auto epsilon = [&](const std::vector<double>& t) { return std::min(frame.up(t).value, frame.down(t).value); };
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
  const double smallest = tol::kConstraint * frame.length_scale();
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
std::vector<Interval> shrink(const QualityFrame& frame, const std::vector<Interval>& box, const std::vector<double>& c) {
  const std::vector<double> a = frame.low(box), b = frame.high(box);
  auto towards = [&](const std::vector<double>& from, double s) {
    std::vector<double> x = from;
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += s * (c[i] - from[i]);
    return x;
  };
  const double sa = smallest_keeping([&](double s) { return frame.up_keeps(towards(a, s)); }, 0.0, 1.0);
  const double sb = smallest_keeping([&](double s) { return frame.down_keeps(towards(b, s)); }, 0.0, 1.0);
  return frame.box(towards(a, sa), towards(b, sb));
}

void add(ThresholdStarts& starts, std::vector<Interval> b, ThresholdRegions::Made made) {
  starts.floor = std::max(starts.floor, min_length(b));
  starts.found.push_back({std::move(b), made});
}

// Shrunk: the boxes of `outcomes` whose best grasp keeps q; they are added
// to `starts`, and returned.
std::vector<std::vector<Interval>> add_shrunk(const ThresholdSearch& search,
                                              const std::vector<const MethodOutcome*>& outcomes,
                                              ThresholdStarts& starts) {
  const QualityFrame& frame = search.frame();
  std::vector<std::vector<Interval>> shrunk;
  for (const MethodOutcome* o : outcomes) {
    const std::vector<double> c = best_grasp(frame, *o->box);
    const double epsilon = std::min(frame.up(c).value, frame.down(c).value);
    starts.best_epsilon = std::max(starts.best_epsilon, epsilon);
    if (epsilon >= frame.threshold()) shrunk.push_back(shrink(frame, *o->box, c));
  }
  for (const std::vector<Interval>& b : shrunk) add(starts, b, ThresholdRegions::Made::shrunk);
  return shrunk;
}

// Improved, from each shrunk box and from each box a method built under
// the threshold itself (optimize).
void add_improved(const ThresholdSearch& search, const std::vector<std::vector<Interval>>& shrunk,
                  const std::vector<const MethodOutcome*>& outcomes, ThresholdStarts& starts) {
  std::vector<std::pair<std::vector<Interval>, bool>> from;  // a box, and whether a method built it
  for (const std::vector<Interval>& b : shrunk) from.push_back({b, false});
  for (const MethodOutcome* o : outcomes)
    if (o->within_threshold && search.keeps(*o->within_threshold)) from.push_back({*o->within_threshold, true});
  for (const auto& [start, built] : from) {
    const std::vector<Interval> improved = search.improve(start);
    if (built || min_length(improved) > min_length(start)) add(starts, improved, ThresholdRegions::Made::improved);
  }
}

// Global's bound, seeded by the longest box so far (else the method's), and
// the relaxation's longest box that keeps q when it beats the others.
void add_bounded(const ThresholdSearch& search, const MethodOutcome& outcome, bool kinematic,
                 ThresholdStarts& starts, ThresholdOutcome& out) {
  const std::vector<Interval>& box = *outcome.box;
  const auto longest = std::max_element(starts.found.begin(), starts.found.end(), [](const auto& a, const auto& b) {
    return min_length(a.first) < min_length(b.first);
  });
  const QualityBound bound =
      bound_min_length(search.frame(), starts.floor, {longest == starts.found.end() ? box : longest->first},
                       [&](const std::vector<Interval>& b) { return search.keeps(b); });
  out.record.cuts = bound.cuts;
  out.upper = std::min(kinematic ? outcome.unfitted : min_length(box), bound.upper);
  if (bound.found && min_length(*bound.found) > starts.floor) add(starts, *bound.found, ThresholdRegions::Made::improved);
}

}  // namespace

ThresholdStarts threshold_starts(const ThresholdSearch& search, Method method, const MethodOutcome& outcome,
                                 bool kinematic, const MethodOutcome* also, ThresholdOutcome& out) {
  ThresholdStarts starts;
  // Shrunk: the method's box and, for global, optimize's.
  std::vector<const MethodOutcome*> outcomes{&outcome};
  if (also && also->box) outcomes.push_back(also);
  const std::vector<std::vector<Interval>> shrunk = add_shrunk(search, outcomes, starts);
  if (method == Method::optimize || method == Method::global) add_improved(search, shrunk, outcomes, starts);
  if (method == Method::global) add_bounded(search, outcome, kinematic, starts, out);
  return starts;
}

}  // namespace fcregions
