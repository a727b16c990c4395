// Result files through the public API (io/result_json.hpp): the text solve --out
// writes reads back as the same results, and bad files name their field.

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "fcregions/problem.hpp"
#include "io/result_json.hpp"
#include "fcregions/solve.hpp"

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
    const Problem p = load_problem(std::string(FCREGIONS_SOURCE_DIR) + "/problems/" + name);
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
  const Problem p = load_problem(std::string(FCREGIONS_SOURCE_DIR) + "/problems/square-friction-mu0.5.json");
  CHECK(rejected_field(R"({"status": "found"})", p) == "regions");
  CHECK(rejected_field(R"([{"status": "none"}, {"status": "found"}])", p) == "[1].regions");
  CHECK(rejected_field(R"([{"status": "maybe"}])", p) == "[0].status");
  CHECK_THROWS_WITH(parse_result_file_text("[]", p), "is an empty array: there is no result to check");
  CHECK_THROWS_WITH(parse_result_file_text("{", p), Catch::StartsWith("is not valid JSON: "));
  CHECK_THROWS_WITH(load_result_file(std::string(FCREGIONS_SOURCE_DIR) + "/no-such-file.json", p), "cannot be read");
}
