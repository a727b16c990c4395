// The readers of a JSON Lines library (the resume of `library`, `query`)
// refuse a line whose members are not what the program writes in one line
// naming the file, the line and the field, exit status 2, and leave the
// file alone (the query reads fewer members than the resume checks). Each case is a find of tests/fuzz/fuzz_library.cpp (inputs in
// tests/fuzz/library-regressions/); the "before" in the comments is the
// binary of 762e063.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/run_cli.hpp"

namespace {

using fcregions::test::CliRun;
using fcregions::test::run_cli;
using fcregions::test::lines_of;
using fcregions::test::shipped_problem;
using fcregions::test::slurp;
using nlohmann::json;

}  // namespace

TEST_CASE("a library line with a member of a wrong type or an edge no object has is bad input to library and query") {
  const auto dir = fcregions::test::scratch_dir("library-readers");
  const std::string run =
      "library " + shipped_problem("regular-12gon.json") + " --fingers 2 --method heuristic --jobs 1";
  const std::string good = (dir / "good.jsonl").string();
  REQUIRE(run_cli(run + " --out " + good).status == 0);
  const std::vector<std::string> lines = lines_of(slurp(good));
  REQUIRE(lines.size() == 78);
  const json found = json::parse(lines[0]);  // ranked first: a found line, with a quality
  REQUIRE(found.at("status") == "found");
  struct Case {
    json::json_pointer member;
    json value;
    std::string message;  // after "FIELD: "
  };
  // before: "BUG: [json.exception.type_error.302] type must be string, but is number" (boolean for
  // pruned), exit 3, from both; the edge: query answered with "holds 1 lines for the 0 assignments
  // ...: some assignment is there more than once" and refused --edge 5 as "not an edge".
  const Case cases[] = {
      {json::json_pointer("/problem"), 12, "must be a string"},
      {json::json_pointer("/method"), 7, "must be a string"},
      {json::json_pointer("/details"), false, "must be a string"},
      {json::json_pointer("/pruned"), "yes", "must be true or false"},
      {json::json_pointer("/quality/torque_scale"), "0.1", "must be a number"},
      {json::json_pointer("/edges"), json::array({5, UINT64_MAX}),
       "18446744073709551615 is not an edge index: an object has at most 20000 edges"},
  };
  for (const Case& c : cases) {
    json bad = found;
    bad[c.member] = c.value;
    std::string field = c.member.to_string().substr(1);
    std::replace(field.begin(), field.end(), '/', '.');
    const std::string file = (dir / ("bad-" + c.member.back() + ".jsonl")).string();
    std::ofstream(file) << lines[1] << "\n" << bad.dump() << "\n";
    const std::string before = slurp(file);
    INFO(bad.dump());
    const CliRun resumed = run_cli(run + " --out " + file);
    CHECK(resumed.status == 2);
    CHECK(resumed.err == "error: " + file + ": line 2." + field + ": " + c.message + "\n");
    CHECK(slurp(file) == before);
    const CliRun queried = run_cli("query " + file + " --edge 5");
    CHECK(queried.status == 2);
    CHECK(queried.err == "error: " + file + ": line 2: " + field + ": " + c.message + "\n");
    CHECK(queried.out.empty());
  }
  // A quality without its torque_scale: no run's line (before: "BUG: [json.exception.out_of_range.403]
  // key 'torque_scale' not found", exit 3). The query reads no torque_scale, and takes the line.
  json bare = found;
  bare["quality"].erase("torque_scale");
  const std::string file = (dir / "bare-quality.jsonl").string();
  std::ofstream(file) << lines[1] << "\n" << bare.dump() << "\n";
  const std::string before = slurp(file);
  const CliRun resumed = run_cli(run + " --out " + file);
  CHECK(resumed.status == 2);
  CHECK(resumed.err == "error: " + file +
                           ": line 2.quality.torque_scale: is missing (a line with a quality records its object's, "
                           "this run's 0.10000000000000012); use another --out\n");
  CHECK(slurp(file) == before);
  CHECK(run_cli("query " + file + " --top 0").status == 0);
}
