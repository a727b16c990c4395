#include "pipeline/threshold.hpp"

#include <algorithm>

#include "base/number_text.hpp"
#include "base/tolerance.hpp"
#include "pipeline/threshold_exact.hpp"
#include "pipeline/threshold_first.hpp"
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
    // A start outside the constraints without their slack (a force-closure
    // box on a distance limit, shrunk by nothing where q does not bind at
    // its corners) is no answer: it was the answer when it tied with a box
    // that keeps them (a random problem with a distance limit, global
    // `none` where optimize found 0.459).
    if (!search.keeps(b)) continue;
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

// The exact stage's box grown when that keeps q (the exact stage keeps to
// equal lengths; growing lifts the regions longer than the min).
std::vector<Interval> grown(const ThresholdSearch& search, const std::vector<Interval>& box) {
  const std::vector<Interval> g = search.grow(box);
  return search.keeps(g) ? g : box;
}

// Global's exact stage (threshold_exact.hpp) from the best box so far and
// the first stage's (threshold_first.hpp), with the nodes the first left
// and under its bound: its box when longer (grown), its bound when lower.
void close_bracket(const ThresholdSearch& search, std::optional<std::vector<Interval>>& best, ThresholdOutcome& out,
                   const ExactThreshold& first) {
  if (first.box && (!best || min_length(*first.box) > min_length(*best))) {
    best = grown(search, *first.box);
    out.record.made = ThresholdRegions::Made::improved;
  }
  const bool kept = best && search.keeps(*best);
  const double known = std::min(first.upper, out.upper.value_or(first.upper));
  const ExactThreshold exact = exact_threshold(search, kept ? best : std::nullopt, known,
                                               kExactNodes - std::min(kExactNodes, first.nodes));
  out.record.nodes = first.nodes + exact.nodes;
  if (exact.box && (!kept || min_length(*exact.box) > min_length(*best))) {
    best = grown(search, *exact.box);
    out.record.made = ThresholdRegions::Made::improved;
  }
  out.upper = std::min(known, exact.upper);
}

// Global's first stage (threshold_first.hpp) under the force-closure
// optimum (section 7.2: a box that keeps q > 0 is FC; with annuli or
// distance limits global's unfitted bound); when it closes, its box
// (grown) and bound are the answer, into `best` and `out`.
FirstStage first_stage(const ThresholdSearch& search, const MethodOutcome& outcome, bool kinematic,
                       std::optional<std::vector<Interval>>& best, ThresholdOutcome& out) {
  FirstStage first = exact_first(search, kinematic ? outcome.unfitted : min_length(*outcome.box), *outcome.box);
  if (!first.exact.closed) return first;
  out.record.nodes = first.exact.nodes;
  out.record.cuts = first.cuts;
  out.upper = first.exact.upper;
  if (first.exact.box) best = grown(search, *first.exact.box);
  out.record.made = ThresholdRegions::Made::improved;
  return first;
}

}  // namespace

ThresholdOutcome meet_threshold(const Problem& problem, const ClosureModel& closure,
                                const std::vector<Interval>& allowed, Method method, const MethodOutcome& outcome,
                                bool kinematic, const ThresholdSeed& also) {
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
  // global: the exact stage first; when it closes none of the starts run
  // (nor optimize's seed for them).
  std::optional<std::vector<Interval>> best;
  const FirstStage first = method == Method::global ? first_stage(search, outcome, kinematic, best, out) : FirstStage{};
  ThresholdStarts starts;
  if (!first.exact.closed) {
    const std::optional<MethodOutcome> seed = also ? also() : std::nullopt;
    starts = threshold_starts(search, method, outcome, kinematic, seed ? &*seed : nullptr, out);
    best = longest_grown(search, method, kinematic, starts, out.record.made);
    if (method == Method::global) close_bracket(search, best, out, first.exact);
  }
  // Optimal when the bracket has closed to kExactGap relative.
  if (best && out.upper && *out.upper - min_length(*best) <= kExactGap * min_length(*best))
    out.record.made = ThresholdRegions::Made::optimal;
  if (!best || !tol::is_region(min_length(*best), frame.length_scale()) || !search.keeps(*best)) {
    out.reason = "no regions of positive length whose every grasp has quality " + exact_number(q) +
                 (first.exact.closed
                      ? " exist: the exact search bounds their min length by " + exact_number(first.exact.upper)
                      : " were found: the best grasp of the method's force-closure box has quality " +
                            exact_number(std::max(0.0, starts.best_epsilon)));
    return out;
  }
  out.box = best;
  return out;
}

}  // namespace fcregions
