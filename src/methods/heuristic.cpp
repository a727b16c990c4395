#include "methods/heuristic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "base/tolerance.hpp"
#include "constraints/constraints.hpp"
#include "fcregions/result.hpp"
#include "model/affine.hpp"
#include "model/dependent_sets.hpp"
#include "subspaces/algorithm2.hpp"
#include "subspaces/box_lp.hpp"
#include "subspaces/grow.hpp"
#include "subspaces/subspaces.hpp"

namespace fcregions {
namespace {

// The shortest region of the box grown (grow.hpp), as solve() reports it:
// a box outside the constraints it does not grow.
double grown_length(const SolveContext& context, const std::vector<Interval>& box) {
  if (constraint_violation(context.problem, box)) return min_length(box);
  return min_length(grow_regions(context.problem, context.closure, box));
}

// Algorithm 2 rebuilt from the subspace's LP box, when that box could beat
// `bar` (length_bound bounds every choice's result, so below it no LP runs)
// and the construction succeeds from it; `lps` counts the LPs solved.
std::optional<Algorithm2::Run> run_from_lp_box(const Algorithm2& algorithm, BoxLp& lp, double bar, std::size_t& lps) {
  if (!(algorithm.length_bound() > bar)) return std::nullopt;
  const Subspace& s = algorithm.subspace();
  lp.nonnegative = times(s.sign, s.sigma);
  lp.nonpositive = times(s.sign, s.epsilon);
  const BoxLpSolution box = solve_box_lp(lp, bar);
  lps += box.lps_solved;
  if (box.status != LpStatus::optimal) return std::nullopt;
  Algorithm2::Run run = algorithm.run_from_box(box.box, box.order);
  if (run.failed_step != 0) return std::nullopt;
  return run;
}

// Why no subspace gave regions: the steps at which the default choices
// failed (how many subspaces each) and the first failure's reason.
std::string no_regions_reason(std::size_t subspaces, const std::map<int, std::size_t>& failed_steps,
                              const std::string& first_reason) {
  if (subspaces == 0) return "no convex FC-subspace: no four primitive forces positively span the plane";
  std::string counts;
  for (const auto& [step, n] : failed_steps)
    counts += (counts.empty() ? "" : ", ") + std::string("step ") + std::to_string(step) + " in " + std::to_string(n);
  return "Algorithm 2 found no regions in any of the " + std::to_string(subspaces) +
         " subspaces, with the default choices, their alternatives or the subspace's LP box; the default "
         "choice failed at " +
         counts + " (first: " + first_reason + ")";
}

}  // namespace

MethodOutcome run_heuristic(const SolveContext& context) {
  const GraspModel& model = context.closure.model();
  const double L = context.problem.length_scale();
  const double floor = tol::kRegion * L;
  BoxLp lp = box_lp_of(context.problem, context.allowed);
  std::optional<Subspace> best_subspace;
  Algorithm2::Run best;
  Algorithm2Choices best_choices;
  std::size_t best_alternative = 0, subspaces = 0, lps = 0;
  bool best_from_lp = false;
  std::map<int, std::size_t> failed_steps;  // of each subspace's default choice
  std::string first_reason;
  // Boxes are ranked by their shortest region, and must beat the best by
  // more than the resolution of every length check (tol::kConstraint), so
  // that rounding never decides between equally long boxes of two subspaces
  // (the first one found stays). Such a tie is broken by the shortest region
  // of the boxes grown (grow.hpp), the answer the user gets: two boxes of
  // one length may grow to different ones. Growth runs on ties only (it
  // scans every dependent set per finger end), and the LP fallback below is
  // pruned by the un-grown length. "Longer" is tol::longer; a box within
  // the margin either way is a tie, and a NaN length is never one.
  std::optional<double> best_grown;  // of the best box, once a tie asked for it
  auto to_beat = [&] { return best_subspace ? tol::tie_bound(best.placement.min_length, L) : floor; };
  auto consider = [&](const Subspace& s, const Algorithm2& algorithm, Algorithm2::Run run, std::size_t alternative,
                      bool from_lp) {
    const double z = run.placement.min_length;
    std::optional<double> grown;
    if (!best_subspace) {
      if (!tol::is_region(z, L)) return;
    } else if (!tol::longer(z, best.placement.min_length, L)) {
      if (std::isnan(z) || tol::longer(best.placement.min_length, z, L)) return;
      if (!best_grown) best_grown = grown_length(context, best.placement.box);
      grown = grown_length(context, run.placement.box);
      if (!tol::longer(*grown, *best_grown, L)) return;
    }
    best_grown = grown;
    best_subspace = s;
    best_choices = algorithm.choices(run);
    best = std::move(run);
    best_alternative = alternative;
    best_from_lp = from_lp;
  };
  for_each_fc_subspace(model, [&](const Subspace& s) {
    ++subspaces;
    const Algorithm2 algorithm(context.problem, model, s, context.allowed);
    const std::vector<std::vector<double>> choices = algorithm.step1_choices();
    for (std::size_t c = 0; c < choices.size(); ++c) {
      Algorithm2::Run run = algorithm.run(choices[c]);
      if (run.failed_step == 0) return consider(s, algorithm, std::move(run), c, false);
      if (c == 0) {
        ++failed_steps[run.failed_step];
        if (first_reason.empty()) first_reason = run.reason;
      }
    }
    // Every choice failed. The step-1 choices that work are the sigma-side
    // ends of the boxes in this subspace's closure: take those of the
    // subspace's LP box, when it has one that could beat the best so far.
    if (std::optional<Algorithm2::Run> run = run_from_lp_box(algorithm, lp, to_beat(), lps))
      consider(s, algorithm, std::move(*run), choices.size(), true);
  });
  MethodOutcome out;
  HeuristicDetails& details = out.details.emplace<HeuristicDetails>();
  details.subspaces = subspaces;
  details.lps_solved = lps;
  if (!best_subspace) {
    out.reason = no_regions_reason(subspaces, failed_steps, first_reason);
    return out;
  }
  out.box = best.placement.box;
  details.subspace = subspace_details(model, *best_subspace);
  details.subspace_min_length = best.placement.min_length;
  details.choices = best_choices;
  details.alternative = best_alternative;
  details.from_lp_box = best_from_lp;
  return out;
}

}  // namespace fcregions
