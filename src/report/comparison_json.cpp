// A comparison as JSON (comparison.hpp).
#include <nlohmann/json.hpp>

#include "report/comparison.hpp"

namespace fcregions::report {

std::string comparison_json(const std::vector<ProblemComparison>& comparisons) {
  using nlohmann::json;
  json problems = json::array();
  for (const ProblemComparison& c : comparisons) {
    json results = json::array(), ratios = json::object();
    for (const Result& r : c.results) {
      results.push_back({{"method", r.method},
                         {"status", to_string(r.status)},
                         {"min_length", r.min_length()},
                         {"seconds", r.seconds},
                         {"certified", r.certified}});
      if (&r == &global_of(c)) continue;
      const std::optional<double> ratio = ratio_to_global(r, global_of(c));
      ratios[r.method] = ratio ? json(*ratio) : json();
    }
    problems.push_back({{"problem", c.problem.name}, {"file", c.file}, {"results", results}, {"ratio_to_global", ratios}});
  }
  return json{{"problems", problems}}.dump(2) + "\n";
}

}  // namespace fcregions::report
