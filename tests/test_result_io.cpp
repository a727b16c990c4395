// Result files through the public API (io/result_json.hpp): the text solve --out
// writes reads back as the same results, and bad files name their field.

#include <catch2/catch.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <variant>
#include <vector>

#include "fcregions/problem.hpp"
#include "io/result_json.hpp"
#include "fcregions/solve.hpp"
#include "support/run_cli.hpp"

using namespace fcregions;

namespace {

// The InputError's field of parsing `text` as a result file for `p`.
std::string rejected_field(const std::string& text, const Problem& p) {
  try {
    parse_result_file_text(text, p);
  } catch (const InputError& e) {
    return e.field();
  }
  FAIL("accepted: " << text);
  return {};
}

}  // namespace

TEST_CASE("a result file's text reads back as its results, region ends exact") {
  for (const char* name : {"fig5a-quadrilateral.json", "square-friction-mu0.5.json"}) {
    CAPTURE(name);
    const Problem p = load_problem(test::source_dir() + "/problems/" + name);
    std::vector<Result> results;
    for (Method m : kAllMethods) results.push_back(solve(p, m));
    const std::optional<std::string> text = result_file_text(results, p);
    REQUIRE(text);
    const std::vector<Result> back = parse_result_file_text(*text, p);
    REQUIRE(back.size() == results.size());
    for (std::size_t k = 0; k < back.size(); ++k) {
      CHECK(back[k].method == results[k].method);
      CHECK(back[k].status == results[k].status);
      REQUIRE(back[k].regions.size() == results[k].regions.size());
      for (std::size_t i = 0; i < back[k].regions.size(); ++i) {
        CHECK(back[k].regions[i].s.lo == results[k].regions[i].s.lo);
        CHECK(back[k].regions[i].s.hi == results[k].regions[i].s.hi);
      }
    }
    // One result is written as an object, and read as one result.
    REQUIRE(parse_result_file_text(*result_file_text({results.back()}, p), p).size() == 1);
  }
}

TEST_CASE("a bad result file names its field, prefixed by the entry in an array") {
  const Problem p = load_problem(test::source_dir() + "/problems/square-friction-mu0.5.json");
  CHECK(rejected_field(R"({"status": "found"})", p) == "regions");
  CHECK(rejected_field(R"([{"status": "none"}, {"status": "found"}])", p) == "[1].regions");
  CHECK(rejected_field(R"([{"status": "maybe"}])", p) == "[0].status");
  CHECK_THROWS_WITH(parse_result_file_text("[]", p), "is an empty array: there is no result to check");
  CHECK_THROWS_WITH(parse_result_file_text("{", p), Catch::StartsWith("is not valid JSON: "));
  CHECK_THROWS_WITH(load_result_file(test::source_dir() + "/no-such-file.json", p), "cannot be read");
}

TEST_CASE("a result read back with one malformed member of its details is an error naming it, not details dropped",
          "[details]") {
  const Problem p = load_problem(test::source_dir() + "/problems/square-friction-mu0.5.json");
  std::vector<Result> results;
  for (Method m : kAllMethods) results.push_back(solve(p, m));
  const nlohmann::json file = nlohmann::json::parse(*result_file_text(results, p));
  for (const Result& r : parse_result_file_text(file.dump(), p))
    CHECK_FALSE(std::holds_alternative<std::monostate>(r.details));
  const std::vector<std::pair<std::function<void(nlohmann::json&)>, std::string>> cases = {
      {[](nlohmann::json& f) { f[0]["subspace"]["sign"] = "plus"; }, "[0].subspace.sign"},
      {[](nlohmann::json& f) { f[1]["choices"]["X"] = {1}; }, "[1].choices.X"},
      {[](nlohmann::json& f) { f[1]["nlopt"].erase("result"); }, "[1].nlopt.result"},
      {[](nlohmann::json& f) { f[2]["glpk"]["simplex"] = 0.5; }, "[2].glpk.simplex"},
      {[](nlohmann::json& f) { f[3]["bounding_sets"][0]["role"] = "left"; }, "[3].bounding_sets[0].role"},
      {[](nlohmann::json& f) { f[3]["search"]["sets"] = -1; }, "[3].search.sets"},
  };
  for (const auto& [spoil, field] : cases) {
    nlohmann::json spoilt = file;
    spoil(spoilt);
    CHECK(rejected_field(spoilt.dump(), p) == field);
  }
}
