#include "fcregions/heuristic.hpp"

#include <map>

#include "fcregions/algorithm2.hpp"
#include "fcregions/subspaces.hpp"
#include "fcregions/tolerance.hpp"

namespace fcregions {

MethodOutcome run_heuristic(const SolveContext& context) {
  const GraspModel& model = context.closure.model();
  const double floor = tol::kRegion * context.problem.length_scale();
  std::optional<Subspace> best_subspace;
  Algorithm2::Run best;
  nlohmann::json best_choices;
  std::size_t best_alternative = 0, subspaces = 0;
  std::map<int, std::size_t> failed_steps;  // of each subspace's default choice
  std::string first_reason;
  for_each_fc_subspace(model, [&](const Subspace& s) {
    ++subspaces;
    const Algorithm2 algorithm(context.problem, model, s, context.allowed);
    const std::vector<std::vector<double>> choices = algorithm.step1_choices();
    for (std::size_t c = 0; c < choices.size(); ++c) {
      Algorithm2::Run run = algorithm.run(choices[c]);
      if (run.failed_step != 0) {
        if (c == 0) {
          ++failed_steps[run.failed_step];
          if (first_reason.empty()) first_reason = run.reason;
        }
        continue;
      }
      if (run.placement.min_length > (best_subspace ? best.placement.min_length : floor)) {
        best_subspace = s;
        best_choices = algorithm.choices_json(run);
        best = std::move(run);
        best_alternative = c;
      }
      break;
    }
  });
  MethodOutcome out;
  out.details = {{"subspaces", subspaces}};
  if (!best_subspace) {
    if (subspaces == 0) {
      out.reason = "no convex FC-subspace: no four primitive forces positively span the plane";
      return out;
    }
    std::string counts;
    for (const auto& [step, n] : failed_steps)
      counts += (counts.empty() ? "" : ", ") + std::string("step ") + std::to_string(step) + " in " + std::to_string(n);
    out.reason = "Algorithm 2 found no regions in any of the " + std::to_string(subspaces) +
                 " subspaces, with the default choices or their alternatives; the default choice failed at " +
                 counts + " (first: " + first_reason + ")";
    return out;
  }
  out.box = best.placement.box;
  out.details["subspace"] = subspace_details(model, *best_subspace);
  out.details["subspace_min_length"] = best.placement.min_length;
  out.details["choices"] = best_choices;
  out.details["alternative"] = best_alternative;
  return out;
}

}  // namespace fcregions
