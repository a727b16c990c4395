#include "pipeline/threshold.hpp"

#include <algorithm>
#include <limits>

#include "base/number_text.hpp"
#include "base/tolerance.hpp"
#include "pipeline/threshold_exact.hpp"
#include "pipeline/threshold_refine.hpp"
#include "pipeline/threshold_search.hpp"
#include "pipeline/threshold_starts.hpp"
#include "quality/quality.hpp"
#include "quality/quality_frame.hpp"

namespace fcregions {
namespace {

// The longest of the starts once grown (each box of `found` is replaced by
// what it became), refined by the facets that bind and grown again for
// optimize and global; how it was made into `made_best`.
std::optional<std::vector<Interval>> longest_grown(const ThresholdSearch& search, Method method, bool kinematic,
                                                   ThresholdStarts& starts, ThresholdRegions::Made& made_best) {
  std::optional<std::vector<Interval>> best;
  (void)kinematic;
  for (auto& [b, made] : starts.found) {
    b = search.grow(b);
    // Refined by the facets that bind, and grown again (optimize, global).
    if (method == Method::optimize || method == Method::global) {
      const std::vector<Interval> refined = search.grow(refine(search, b));
      if (tol::longer(min_length(refined), min_length(b), search.frame().length_scale())) {
        b = refined;
        made = ThresholdRegions::Made::improved;
      }
    }
    if (!best || min_length(b) > min_length(*best)) {
      best = b;
      made_best = made;
    }
  }
  return best;
}

// Global's exact stage (threshold_exact.hpp) from the best box so far: its
// box when longer (grown), its bound when lower.
void close_bracket(const ThresholdSearch& search, std::optional<std::vector<Interval>>& best, ThresholdOutcome& out) {
  const bool kept = best && search.keeps(*best);
  const ExactThreshold exact = exact_threshold(search, kept ? min_length(*best) : 0.0,
                                               out.upper.value_or(std::numeric_limits<double>::infinity()));
  out.record.nodes = exact.nodes;
  if (exact.box && (!kept || min_length(*exact.box) > min_length(*best))) {
    const std::vector<Interval> grown = search.grow(*exact.box);
    best = search.keeps(grown) ? grown : *exact.box;
    out.record.made = ThresholdRegions::Made::improved;
  }
  out.upper = std::min(out.upper.value_or(exact.upper), exact.upper);
}

}  // namespace

ThresholdOutcome meet_threshold(const Problem& problem, const ClosureModel& closure,
                                const std::vector<Interval>& allowed, Method method, const MethodOutcome& outcome,
                                bool kinematic, const MethodOutcome* also) {
  const std::vector<Interval>& box = *outcome.box;
  const double q = min_quality(problem), rho = torque_scale(problem);
  const QualityFrame frame(closure, rho, q, allowed);
  const ThresholdSearch search(problem, frame);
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
  ThresholdStarts starts = threshold_starts(search, method, outcome, kinematic, also, out);
  std::optional<std::vector<Interval>> best = longest_grown(search, method, kinematic, starts, out.record.made);
  if (method == Method::global) close_bracket(search, best, out);
  // Optimal when the bracket has closed to kExactGap relative.
  if (best && out.upper && *out.upper - min_length(*best) <= kExactGap * min_length(*best))
    out.record.made = ThresholdRegions::Made::optimal;
  if (!best || !tol::is_region(min_length(*best), frame.length_scale()) || !search.keeps(*best)) {
    out.reason = "no regions of positive length whose every grasp has quality " + exact_number(q) +
                 " were found: the best grasp of the method's force-closure box has quality " +
                 exact_number(std::max(0.0, starts.best_epsilon));
    return out;
  }
  out.box = best;
  return out;
}

}  // namespace fcregions
