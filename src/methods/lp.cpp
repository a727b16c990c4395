#include "methods/lp.hpp"

#include "base/tolerance.hpp"
#include "model/affine.hpp"
#include "model/dependent_sets.hpp"
#include "subspaces/algorithm2.hpp"
#include "subspaces/box_lp.hpp"
#include "subspaces/subspaces.hpp"

namespace fcregions {

MethodOutcome run_lp(const SolveContext& context) {
  const GraspModel& model = context.closure.model();
  BoxLp lp = box_lp_of(context.problem, context.allowed);
  // The distance limits it can state exactly; the others it leaves to the
  // fitting, and its bound is then its own relaxation (Result::bounds).
  for (const DistanceLimit& d : context.distances)
    if (context.problem.fingers[d.i].edge == context.problem.fingers[d.j].edge) lp.same_edge_limits.push_back(d);
  const double floor = tol::kRegion * lp.length_scale;
  std::optional<Subspace> best_subspace;
  BoxLpSolution best;
  std::size_t subspaces = 0, lps = 0, failures = 0;
  std::string first_failure;
  for_each_fc_subspace(model, [&](const Subspace& s) {
    ++subspaces;
    lp.nonnegative = times(s.sign, s.sigma);
    lp.nonpositive = times(s.sign, s.epsilon);
    const double to_beat = best_subspace ? best.min_length : floor;
    BoxLpSolution solution = solve_box_lp(lp, to_beat);
    lps += solution.lps_solved;
    if (solution.status == LpStatus::failed && failures++ == 0) first_failure = solution.reason;
    if (solution.status == LpStatus::optimal && solution.min_length > to_beat) {
      best_subspace = s;
      best = std::move(solution);
    }
  });
  MethodOutcome out;
  LpDetails& details = out.details.emplace<LpDetails>();
  details.subspaces = subspaces;
  details.lps_solved = lps;
  details.lp_failures = failures;
  if (failures > 0) details.lp_failure = first_failure;
  if (!best_subspace) {
    if (subspaces == 0) {
      out.reason = "no convex FC-subspace: no four primitive forces positively span the plane";
    } else if (failures == 0) {
      out.reason = "no convex FC-subspace holds a box of positive size within the allowed intervals (" +
                   std::to_string(subspaces) + " subspaces, " + std::to_string(lps) + " LPs)";
    } else {
      // A failed LP proves nothing: no claim that no box exists.
      out.reason = "GLPK failed on " + std::to_string(failures) + " of " + std::to_string(lps) +
                   " LPs (first: " + first_failure + "), and the other LPs of the " + std::to_string(subspaces) +
                   " subspaces found no box of positive size";
    }
    return out;
  }
  out.box = best.box;
  details.subspace = subspace_details(model, *best_subspace);
  details.subspace_min_length = best.min_length;
  details.order = best.order;
  details.glpk = GlpkCodes{best.simplex_code, best.glpk_status};
  return out;
}

}  // namespace fcregions
