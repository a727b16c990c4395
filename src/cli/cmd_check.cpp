#include <algorithm>
#include <cmath>
#include <iostream>

#include "commands.hpp"
#include "closure/closure_model.hpp"
#include "pipeline/size_limits.hpp"
#include "quality/quality.hpp"
#include "io/result_json.hpp"
#include "format.hpp"
#include "constraints/constraints.hpp"

namespace fcregions::cli {
namespace {

// What checking one result says: its regions are certified, are not, or it
// has none (status none or refused); or the certificates disagree (a bug).
enum class Checked { certified, rejected, nothing, bug };

// Certifies one result, and that its worst quality reaches `min_quality`
// when given; `label` prefixes its lines when the file holds several.
Checked check_one(const Problem& problem, const GraspModel& model, const ClosureModel& closure,
                  const Result& result, const std::string& label, const std::string& result_file,
                  std::optional<double> min_quality) {
  if (result.status != Status::found) {
    std::cout << label << "nothing to certify: the result has status " << to_string(result.status);
    if (result.status == Status::refused) std::cout << " (" << result.reason << ")";
    std::cout << "\n";
    return Checked::nothing;
  }
  const std::vector<Interval> box = box_of(result.regions);
  if (auto why = constraint_violation(problem, box)) {
    std::cout << label << "not within the constraints: " << *why << "\n";
    return Checked::rejected;
  }
  // The two-corner certificate decides; the LP certificate is a second,
  // independent opinion (and finds a counter-example inside the open
  // regions); a disagreement between them is a bug.
  const ClosureVerdict v = closure.certify(box), lp = certify_box(model, box);
  if (lp.solver_failed) {
    std::cerr << "BUG: the LP certificate proved nothing on " << result_file << ": " << lp.reason << "\n";
    return Checked::bug;
  }
  if ((lp.closure == Closure::not_fc) != (v.closure == Closure::not_fc)) {
    std::cerr << "BUG: the two-corner and LP certificates disagree on " << result_file << "\n";
    return Checked::bug;
  }
  if (v.closure == Closure::not_fc) {
    std::cout << label << "not independent: the grasp s = " << format_list(lp.counter_example) << " is not FC ("
              << lp.reason << ")\n";
    return Checked::rejected;
  }
  // The worst quality, computed from the regions (not read from the file).
  const BoxQuality q = box_quality(closure, torque_scale(problem), box);
  if (min_quality && !(q.epsilon >= *min_quality)) {
    std::cout << label << "below the quality threshold: the grasp s = " << format_list(q.grasp) << " has epsilon "
              << format_number(q.epsilon) << " < " << format_number(*min_quality) << " (direction u = "
              << format_list({q.direction[0], q.direction[1], q.direction[2]}) << ")\n";
    return Checked::rejected;
  }
  std::cout << label << "certified: every grasp in the regions is FC";
  if (v.closure == Closure::critical) std::cout << " (the region ends touch critical grasps)";
  std::cout << "  min length " << format_number(result.min_length());
  if (v.margin) std::cout << "  margin " << format_number(*v.margin);
  std::cout << "  quality " << format_number(q.epsilon);
  if (min_quality) std::cout << " >= " << format_number(*min_quality);
  std::cout << "\n";
  return Checked::certified;
}

}  // namespace

int run_check(const std::string& problem_file, const std::string& result_file, std::optional<double> min_quality) {
  if (min_quality && !(std::isfinite(*min_quality) && *min_quality >= 0))
    throw InputError("--min-quality", "must be a finite number >= 0");
  const Problem problem = with_file(problem_file, load_problem);
  // Without --min-quality, the problem's own threshold, when it sets one.
  if (!min_quality && problem.min_quality && *problem.min_quality > 0) min_quality = problem.min_quality;
  if (auto why = size_limits::closure_refusal(problem))
    throw FileError(problem_file, InputError("fingers", why->reason));
  // A result file holds one result, or an array of them (solve --method all).
  const std::vector<Result> results =
      with_file(result_file, [&](const std::string& f) { return load_result_file(f, problem); });
  const GraspModel model = build_grasp_model(problem);
  const ClosureModel closure(model);
  // 0 when some result has regions and all that have are certified; results
  // without regions (none, refused) have nothing to certify.
  std::vector<Checked> checked;
  for (const Result& r : results)
    checked.push_back(check_one(problem, model, closure, r, results.size() > 1 ? r.method + ": " : "", result_file,
                                min_quality));
  auto any = [&](Checked c) { return std::find(checked.begin(), checked.end(), c) != checked.end(); };
  if (any(Checked::bug)) return 3;
  return any(Checked::rejected) || !any(Checked::certified) ? 1 : 0;
}

}  // namespace fcregions::cli
