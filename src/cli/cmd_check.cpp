#include <iostream>

#include "commands.hpp"
#include "fcregions/fast_closure.hpp"
#include "fcregions/result_io.hpp"
#include "format.hpp"

namespace fcregions::cli {

int run_check(const std::string& problem_file, const std::string& result_file) {
  const Problem problem = with_file(problem_file, load_problem);
  const Result result =
      with_file(result_file, [&](const std::string& f) { return parse_result(read_json_file(f), problem); });
  if (result.status == Status::none) {
    std::cout << "nothing to certify: " << result_file << " has status none\n";
    return 1;
  }
  const std::vector<Interval> box = box_of(result.regions);
  if (auto why = constraint_violation(problem, box)) {
    std::cout << "not within the constraints: " << *why << "\n";
    return 1;
  }
  // The two-corner certificate decides; the LP certificate is a second,
  // independent opinion, and a disagreement between them is a bug.
  const GraspModel model = build_grasp_model(problem);
  const ClosureVerdict v = FastClosure(model).certify(box);
  if ((certify_box(model, box).closure == Closure::not_fc) != (v.closure == Closure::not_fc)) {
    std::cerr << "BUG: the two-corner and LP certificates disagree on " << result_file << "; please report it with "
              << problem_file << "\n";
    return 3;
  }
  if (v.closure == Closure::not_fc) {
    std::cout << "not independent: the grasp s = " << format_list(v.counter_example)
              << " is not FC (" << v.reason << ")\n";
    return 1;
  }
  std::cout << "certified: every grasp in the regions is FC";
  if (v.closure == Closure::critical) std::cout << " (the region ends touch critical grasps)";
  std::cout << "  min length " << format_number(result.min_length());
  if (v.margin) std::cout << "  margin " << format_number(*v.margin);
  std::cout << "\n";
  return 0;
}

}  // namespace fcregions::cli
