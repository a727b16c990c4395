// Every method on every problem (comparison.hpp).
#include "report/comparison.hpp"

#include "base/file_error.hpp"
#include "fcregions/solve.hpp"

namespace fcregions::report {

ProblemComparison compare_problem(const Problem& problem, const std::string& file) {
  ProblemComparison c{file, problem, {}};
  for (Method m : kAllMethods) c.results.push_back(solve(c.problem, m));
  return c;
}

std::vector<ProblemComparison> compare_problems(const std::vector<std::string>& files) {
  std::vector<ProblemComparison> out;
  for (const std::string& file : files)
    out.push_back(with_file(file, [&](const std::string&) { return compare_problem(load_problem(file), file); }));
  return out;
}

const Result& global_of(const ProblemComparison& c) { return c.results.back(); }

std::optional<double> ratio_to_global(const Result& result, const Result& global) {
  if (result.status != Status::found || global.status != Status::found || !(global.min_length() > 0))
    return std::nullopt;
  return result.min_length() / global.min_length();
}

}  // namespace fcregions::report
