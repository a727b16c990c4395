#include "pipeline/threshold_first.hpp"

#include <algorithm>
#include <vector>

#include "methods/method.hpp"
#include "quality/quality_bound.hpp"

namespace fcregions {

FirstStage exact_first(const ThresholdSearch& search, double known) {
  FirstStage first{exact_threshold(search, 0.0, known, kFirstNodes)};
  ExactThreshold& e = first.exact;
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
