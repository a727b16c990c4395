// libFuzzer target: any bytes as a problem file, then every method of solve
// and the certificates on what was parsed. Bad input must end as an
// InputError; a found result must be certified; nothing may crash.

#include <cstdint>
#include <nlohmann/json.hpp>

#include "fcregions/closure.hpp"
#include "model/face.hpp"
#include "model/problem_json.hpp"
#include "io/result_json.hpp"
#include "fcregions/solve.hpp"

namespace {

// Keeps each input's work bounded so the fuzzer explores instead of waiting.
constexpr std::size_t kMaxFuzzVertices = 40;
constexpr std::size_t kMaxFuzzFingers = 6;
// Choices of one edge per finger on faces: each may cost a run of every
// method, so a handful keeps one input within the fuzzer's time.
constexpr double kMaxFuzzEdgeCombinations = 64;

double edge_combinations(const fcregions::Problem& problem) {
  double count = 1;
  for (const fcregions::Finger& f : problem.fingers)
    count *= static_cast<double>(fcregions::face_of(problem.polygon, f).edges.size());
  return count;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json j = nlohmann::json::parse(data, data + size, nullptr, false);
  if (j.is_discarded()) return 0;
  try {
    const fcregions::Problem problem = fcregions::parse_problem(j, "fuzz");
    if (problem.polygon.size() > kMaxFuzzVertices || problem.fingers.size() > kMaxFuzzFingers) return 0;
    if (edge_combinations(problem) > kMaxFuzzEdgeCombinations) return 0;
    for (fcregions::Method m : fcregions::kAllMethods) {
      const fcregions::Result r = fcregions::solve(problem, m);
      if (r.status == fcregions::Status::found && !r.certified) __builtin_trap();
      // The result must read back as what was written.
      const fcregions::Result back = fcregions::parse_result(fcregions::to_json(r, problem), problem);
      if (back.regions.size() != r.regions.size()) __builtin_trap();
    }
    const auto model = fcregions::build_grasp_model(problem);
    std::vector<double> mid;
    for (const auto& f : problem.fingers) mid.push_back(problem.polygon.edge(f.edge).length / 2);
    fcregions::grasp_verdict(model, mid);
  } catch (const fcregions::InputError&) {
  }
  return 0;
}
