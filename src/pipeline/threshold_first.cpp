#include "pipeline/threshold_first.hpp"

#include <algorithm>
#include <cstddef>
#include <optional>
#include <vector>

#include "methods/method.hpp"
#include "pipeline/threshold_refine.hpp"
#include "quality/boundary_search.hpp"
#include "quality/quality_bound.hpp"
#include "quality/quality_frame.hpp"

namespace fcregions {

namespace {

// Halvings of the searches that shrink the force-closure box: 2^-45 of
// the way to the centre, far below kExactGap.
constexpr int kShrinkSteps = 45;

// The force-closure box shrunk about its centre until it keeps q (each
// corner moving towards the centre, along which its quality is monotone:
// docs/quality.md, Lemma 2), then refined by the facets that bind
// (threshold_refine.hpp); none when the centre misses q or the shrunk box
// leaves the constraints (their hand limits without slack).
std::optional<std::vector<Interval>> centre_start(const ThresholdSearch& search, const std::vector<Interval>& box) {
  const QualityFrame& frame = search.frame();
  const std::vector<double> a = frame.low(box), b = frame.high(box);
  std::vector<double> c = a, to_a(a.size()), to_b(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    c[i] += (b[i] - a[i]) / 2;
    to_a[i] = c[i] - a[i];  // >= 0: c_up rises along it
    to_b[i] = c[i] - b[i];  // <= 0: c_down rises along it
  }
  if (!frame.up_keeps(c) || !frame.down_keeps(c)) return std::nullopt;
  auto along = [](std::vector<double> x, const std::vector<double>& dir, double s) {
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += s * dir[i];
    return x;
  };
  const double sa = rising_boundary([&](double s) { return frame.up_probe(a, to_a, s); }, 0.0, 1.0, kShrinkSteps).second;
  const double sb =
      rising_boundary([&](double s) { return frame.down_probe(b, to_b, s); }, 0.0, 1.0, kShrinkSteps).second;
  const std::vector<Interval> shrunk = frame.box(along(a, to_a, sa), along(b, to_b, sb));
  if (!search.keeps(shrunk)) return std::nullopt;
  std::vector<Interval> refined = refine(search, shrunk);
  if (!search.keeps(refined)) return shrunk;
  return refined;
}

}  // namespace

FirstStage exact_first(const ThresholdSearch& search, double known, const std::vector<Interval>& fc_box) {
  const std::optional<std::vector<Interval>> start = centre_start(search, fc_box);
  FirstStage first{exact_threshold(search, start, known, kFirstNodes)};
  ExactThreshold& e = first.exact;
  // The search reports a box only when it finds one longer than its incumbent.
  if (start && !e.box) e.box = start;
  if (e.closed || !e.box) return first;
  // Open: where the search's bound converges slowly (the optimum's low
  // corners not isolated: star-mu0.02-N8 at q = 0.02), the relaxation
  // above the box found (its nodes no longer than that box are dropped,
  // so it is cheap when the box is near the optimum) may meet it.
  const QualityBound bound = bound_min_length(search.frame(), e.lower, {*e.box},
                                              [&](const std::vector<Interval>& b) { return search.keeps(b); });
  first.cuts = bound.cuts;
  if (bound.found && min_length(*bound.found) > e.lower && search.keeps(*bound.found)) {
    e.box = bound.found;
    e.lower = min_length(*bound.found);
  }
  // The relaxation's bound holds for every box that keeps q; below the
  // box found only when it has dropped every node (nothing is longer).
  e.upper = std::max(e.lower, std::min(e.upper, bound.upper));
  e.closed = e.upper <= e.lower + kExactGap * e.lower;
  return first;
}

}  // namespace fcregions
