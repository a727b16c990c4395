#include <algorithm>
#include <iostream>

#include "commands.hpp"
#include "fcregions/fast_closure.hpp"
#include "fcregions/limits.hpp"
#include "fcregions/result_io.hpp"
#include "format.hpp"

namespace fcregions::cli {
namespace {

// Certifies one result; `label` prefixes its lines when the file holds several.
int check_one(const Problem& problem, const GraspModel& model, const FastClosure& closure, const Result& result,
              const std::string& label, const std::string& result_file) {
  if (result.status == Status::none) {
    std::cout << label << "nothing to certify: the result has status none\n";
    return 1;
  }
  const std::vector<Interval> box = box_of(result.regions);
  if (auto why = constraint_violation(problem, box)) {
    std::cout << label << "not within the constraints: " << *why << "\n";
    return 1;
  }
  // The two-corner certificate decides; the LP certificate is a second,
  // independent opinion (and finds a counter-example inside the open
  // regions); a disagreement between them is a bug.
  const ClosureVerdict v = closure.certify(box), lp = certify_box(model, box);
  if ((lp.closure == Closure::not_fc) != (v.closure == Closure::not_fc)) {
    std::cerr << "BUG: the two-corner and LP certificates disagree on " << result_file << "\n";
    return 3;
  }
  if (v.closure == Closure::not_fc) {
    std::cout << label << "not independent: the grasp s = " << format_list(lp.counter_example) << " is not FC ("
              << lp.reason << ")\n";
    return 1;
  }
  std::cout << label << "certified: every grasp in the regions is FC";
  if (v.closure == Closure::critical) std::cout << " (the region ends touch critical grasps)";
  std::cout << "  min length " << format_number(result.min_length());
  if (v.margin) std::cout << "  margin " << format_number(*v.margin);
  std::cout << "\n";
  return 0;
}

}  // namespace

int run_check(const std::string& problem_file, const std::string& result_file) {
  const Problem problem = with_file(problem_file, load_problem);
  if (auto why = limits::refusal(problem, Method::global)) throw FileError(problem_file, InputError("fingers", *why));
  // A result file holds one result, or an array of them (solve --method all).
  const std::vector<Result> results = with_file(result_file, [&](const std::string& f) {
    const nlohmann::json j = read_json_file(f);
    std::vector<Result> out;
    if (!j.is_array()) return std::vector<Result>{parse_result(j, problem)};
    if (j.empty()) throw InputError("", "is an empty array: there is no result to check");
    for (std::size_t k = 0; k < j.size(); ++k) try {
        out.push_back(parse_result(j[k], problem));
      } catch (const InputError& e) {
        const std::string where = "[" + std::to_string(k) + "]";
        throw InputError(e.field().empty() ? where : where + "." + e.field(),
                         std::string(e.what()).substr(e.field().empty() ? 0 : e.field().size() + 2));
      }
    return out;
  });
  const GraspModel model = build_grasp_model(problem);
  const FastClosure closure(model);
  int status = 0;
  for (const Result& r : results)
    status = std::max(status, check_one(problem, model, closure, r, results.size() > 1 ? r.method + ": " : "",
                                        result_file));
  return status;
}

}  // namespace fcregions::cli
