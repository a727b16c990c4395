#pragma once
// The threshold stage of solve() for a problem with min_quality q > 0
// (docs/quality.md section 7): a method's force-closure box is brought to
// regions whose every grasp has quality >= q, certified by box_quality.
// Internal.
//
// - shrink: each corner of the method's box moves towards the best grasp c
//   of the box (the largest epsilon NLopt finds in it) until it keeps q, by
//   bisection; each corner's quality is monotone along the way (Lemma 2).
//   The result is a lower bound on the optimum, not an answer.
// - improve (optimize, global): from the shrunk box, NLopt (COBYLA) moves
//   the low corner A under the constraint c_up(A) >= q, the length for each
//   A being the longest z with c_down(A + z) >= q (bisection; monotone in
//   z); likewise from the box optimize built under the threshold itself
//   (MethodOutcome::within_threshold: NLopt over Algorithm 2's choices).
// - bound (global): a proven upper bound (quality_bound.hpp), capped by the
//   method's own optimum at q = 0, and the longest box of the relaxation
//   that keeps q when it beats the others (exact when it is the
//   relaxation's optimum).
// - first (global, before all of these): the exact branch and bound of
//   threshold_exact.hpp from no incumbent under the force-closure optimum,
//   then the relaxation above its box (threshold_first.hpp); when the
//   bracket closes its box (grown) is the answer and none of the above
//   run. Otherwise they do, and the exact stage resumes from the best box
//   of all with the nodes left.
// Every box found is then grown, each region on its own as far as the box
// keeps q and the constraints (not with annuli or distance limits, whose
// boxes are only shrunk: a sub-box keeps them), for optimize and global
// refined with each binding facet of the corner hulls as its own smooth
// constraint (threshold_refine.hpp: linear programs in a trust region) and
// grown again, and the longest is the answer.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "closure/closure_model.hpp"
#include "methods/method.hpp"
#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"
#include "fcregions/solve.hpp"

namespace fcregions {


// Optimize's outcome on the same problem, for global's starts (dominance.hpp,
// threshold_seed): called only when the starts run.
using ThresholdSeed = std::function<std::optional<MethodOutcome>()>;

struct ThresholdOutcome {
  std::optional<std::vector<Interval>> box;  // within the constraints, every grasp of quality >= q
  std::string reason;                        // why there is no box
  ThresholdRegions record;                   // Result::threshold
  std::optional<double> upper;               // with `bound`: no box that keeps q has a longer min length
};

// `outcome`: what `method` found at q = 0, with a box (independent, within
// the constraints). heuristic and lp are shrunk, optimize also improved,
// global also bounded; the bound is capped by global's own optimum at
// q = 0 (outcome.unfitted with annuli or distance limits). `kinematic`:
// the problem has annuli or distance limits (hand_limits::active):
// shrink only, and the box is not grown. `also`: for global, optimize's
// outcome on the same problem, whose boxes are starts too (so that global
// ends at least as long as optimize), computed only when the starts run
// (when the first stage closes, global's box is within kExactGap of a bound
// on optimize's too). Of every box found, the longest once grown is the
// answer.
ThresholdOutcome meet_threshold(const Problem& problem, const ClosureModel& closure,
                                const std::vector<Interval>& allowed, Method method, const MethodOutcome& outcome,
                                bool kinematic, const ThresholdSeed& also = {});

}  // namespace fcregions
