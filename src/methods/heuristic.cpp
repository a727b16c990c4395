#include "methods/heuristic.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <optional>

#include "subspaces/algorithm2.hpp"
#include "subspaces/box_lp.hpp"
#include "model/dependent_sets.hpp"
#include "subspaces/grow.hpp"
#include "fcregions/result.hpp"
#include "subspaces/subspaces.hpp"
#include "base/tolerance.hpp"
#include "constraints/constraints.hpp"

namespace fcregions {
namespace {

AffineForm times(int sign, AffineForm f) {
  f.constant *= sign;
  for (double& c : f.coef) c *= sign;
  return f;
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
  // pruned by the un-grown length.
  const double margin = tol::kConstraint * L;
  std::optional<double> best_grown;  // of the best box, once a tie asked for it
  auto grown_length = [&](const std::vector<Interval>& box) {
    if (constraint_violation(context.problem, box)) return min_length(box);  // solve() does not grow it
    return min_length(grow_regions(context.problem, context.closure, box));
  };
  auto to_beat = [&] { return best_subspace ? best.placement.min_length + margin : floor; };
  auto consider = [&](const Subspace& s, const Algorithm2& algorithm, Algorithm2::Run run, std::size_t alternative,
                      bool from_lp) {
    const double z = run.placement.min_length;
    std::optional<double> grown;
    if (!best_subspace) {
      if (!(z > floor)) return;
    } else if (!(z > best.placement.min_length + margin)) {
      if (!(z >= best.placement.min_length - margin)) return;
      if (!best_grown) best_grown = grown_length(best.placement.box);
      grown = grown_length(run.placement.box);
      if (!(*grown > *best_grown + margin)) return;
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
    // subspace's LP box, when it has one that could beat the best so far
    // (length_bound bounds every choice's result, so below it no LP runs).
    const double bar = to_beat();
    if (!(algorithm.length_bound() > bar)) return;
    lp.nonnegative = times(s.sign, s.sigma);
    lp.nonpositive = times(s.sign, s.epsilon);
    const BoxLpSolution box = solve_box_lp(lp, bar);
    lps += box.lps_solved;
    if (box.status != LpStatus::optimal) return;
    Algorithm2::Run run = algorithm.run_from_box(box.box, box.order);
    if (run.failed_step == 0) consider(s, algorithm, std::move(run), choices.size(), true);
  });
  MethodOutcome out;
  HeuristicDetails& details = out.details.emplace<HeuristicDetails>();
  details.subspaces = subspaces;
  details.lps_solved = lps;
  if (!best_subspace) {
    if (subspaces == 0) {
      out.reason = "no convex FC-subspace: no four primitive forces positively span the plane";
      return out;
    }
    std::string counts;
    for (const auto& [step, n] : failed_steps)
      counts += (counts.empty() ? "" : ", ") + std::string("step ") + std::to_string(step) + " in " + std::to_string(n);
    out.reason = "Algorithm 2 found no regions in any of the " + std::to_string(subspaces) +
                 " subspaces, with the default choices, their alternatives or the subspace's LP box; the default "
                 "choice failed at " +
                 counts + " (first: " + first_reason + ")";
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
