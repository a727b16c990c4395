// Every shipped problem in problems/ against the answers it carries in its
// "expected" block:
//   independent / not_independent: boxes (one [s0, s1] per finger) that the
//     certificate must accept / reject (with a counter-example that is not FC);
//   <method>: {"min_length": x}: the optimum that method must reproduce
//     (relative 1e-9), certified;
//   status / reason_mentions: for problems whose answer is `none`.

#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "fcregions/closure.hpp"
#include "model/problem_json.hpp"
#include "fcregions/solve.hpp"
#include "support/refuted_box.hpp"
#include "support/shipped_problems.hpp"

using namespace fcregions;
namespace fs = std::filesystem;

namespace {

std::vector<Interval> box_from(const nlohmann::json& j) {
  std::vector<Interval> box;
  for (const auto& iv : j) box.push_back({iv[0].get<double>(), iv[1].get<double>()});
  return box;
}

}  // namespace

TEST_CASE("every shipped problem loads and meets the expectations it carries") {
  const std::vector<std::string> files = test::shipped_problem_files();
  REQUIRE(files.size() >= 3);
  int boxes = 0, optima = 0;  // the expectations really met, counted
  for (const fs::path file : files) {
    INFO(file.filename().string());
    const nlohmann::json j = read_json_file(file.string());
    const Problem problem = parse_problem(j, file.stem().string());
    const GraspModel model = build_grasp_model(problem);
    const nlohmann::json expected = j.value("expected", nlohmann::json::object());
    for (const auto& box : expected.value("independent", nlohmann::json::array())) {
      CHECK(certify_box(model, box_from(box)).closure != Closure::not_fc);
      ++boxes;
    }
    for (const auto& box : expected.value("not_independent", nlohmann::json::array())) {
      test::check_refuted(ClosureModel(model), box_from(box), "a not_independent box");
      ++boxes;
    }
    for (Method m : kAllMethods) {
      const Result r = solve(problem, m);
      INFO("method " << to_string(m) << ": " << r.reason);
      if (expected.value("status", "found") == "none") {
        CHECK(r.status == Status::none);
        CHECK_THAT(r.reason, Catch::Contains(expected.value("reason_mentions", "")));
      }
      if (!expected.contains(to_string(m))) continue;
      REQUIRE(r.status == Status::found);
      CHECK(r.certified);
      const double want = expected[to_string(m)]["min_length"].get<double>();
      CHECK(r.min_length() == Approx(want).epsilon(1e-9));
      ++optima;
    }
  }
  CHECK(boxes >= 4);
  CHECK(optima >= 20);
}
