// The `hand` block of a problem file (docs/formats.md, docs/kinematics.md
// section 7): it expands to the workspaces and distance limits written out
// by hand, bit for bit, and its bad input names its field.

#include <catch2/catch.hpp>
#include <algorithm>
#include <filesystem>
#include <functional>
#include <fstream>
#include <nlohmann/json.hpp>

#include "model/problem_json.hpp"
#include "io/result_json.hpp"
#include "fcregions/solve.hpp"
#include "support/run_cli.hpp"

using namespace fcregions;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// A result's file text without its time: equal texts are equal results,
// every number to 17 digits.
std::string timeless_text(Result r, const Problem& p) {
  r.seconds = 0;
  return result_file_text({r}, p).value_or("(not written: " + r.reason + ")");
}

// The expanded problem and the one written out by hand are the same problem
// and every method gives them the same answer.
void check_same(const json& with_hand, const json& by_hand) {
  const Problem a = parse_problem(with_hand, "p"), b = parse_problem(by_hand, "p");
  CHECK(problem_text(a) == problem_text(b));
  for (Method m : kAllMethods) {
    INFO(to_string(m));
    CHECK(timeless_text(solve(a, m), a) == timeless_text(solve(b, m), b));
  }
}

json shipped(const std::string& name) {
  return read_json_file(test::shipped_problem(name));
}

json annulus(double x, double y, double inner, double outer) {
  return {{"center", {x, y}}, {"inner_radius", inner}, {"radius", outer}};
}

}  // namespace

TEST_CASE("a hand's two-link fingers expand to their workspace annuli", "[kinematics][hand]") {
  // The shipped three-finger hand states links 2.5 and 1.5 from each base:
  // annuli [1, 4], as the file's note derives them.
  const json with_hand = shipped("hand-three-fingers-l-shape.json");
  REQUIRE(with_hand.contains("hand"));
  json by_hand = with_hand;
  by_hand.erase("hand");
  by_hand["fingers"][0]["workspace"] = annulus(-0.5, 2, 1, 4);
  by_hand["fingers"][1]["workspace"] = annulus(5.5, 0.75, 1, 4);
  by_hand["fingers"][2]["workspace"] = annulus(0.75, 5.5, 1, 4);
  check_same(with_hand, by_hand);

  // Unequal links the other way round, a null entry (no chain: the finger
  // keeps its own workspace, or none), equal links (a disk, inner radius 0).
  json mixed = with_hand;
  mixed["hand"]["fingers"] = {{{"base", {-0.5, 2}}, {"links", {1.25, 3}}}, nullptr,
                              {{"base", {0.75, 5.5}}, {"links", {2, 2}}}};
  mixed["fingers"][1]["workspace"] = annulus(5.5, 0.75, 0.5, 3);
  json mixed_by_hand = mixed;
  mixed_by_hand.erase("hand");
  mixed_by_hand["fingers"][0]["workspace"] = annulus(-0.5, 2, 1.75, 4.25);
  mixed_by_hand["fingers"][2]["workspace"] = annulus(0.75, 5.5, 0, 4);
  check_same(mixed, mixed_by_hand);
}

TEST_CASE("a hand's fingertip radius expands to a minimum distance between every pair", "[kinematics][hand]") {
  // Three fingers, fingertip radius 0.3: min 0.6 for each of the three
  // pairs, merged into the explicit limits by the tighter bound.
  json with_hand = shipped("hand-three-fingers-l-shape.json");
  with_hand["distances"] = {{{"fingers", {1, 0}}, {"min", 0.2}, {"max", 7}},  // min 0.2 -> 0.6
                            {{"fingers", {0, 2}}, {"min", 1.5}}};             // 1.5 stays
  with_hand["hand"]["fingertip_radius"] = 0.3;
  json by_hand = with_hand;
  by_hand.erase("hand");
  by_hand["fingers"][0]["workspace"] = annulus(-0.5, 2, 1, 4);
  by_hand["fingers"][1]["workspace"] = annulus(5.5, 0.75, 1, 4);
  by_hand["fingers"][2]["workspace"] = annulus(0.75, 5.5, 1, 4);
  by_hand["distances"] = {{{"fingers", {1, 0}}, {"min", 0.6}, {"max", 7}},
                          {{"fingers", {0, 2}}, {"min", 1.5}},
                          {{"fingers", {1, 2}}, {"min", 0.6}}};
  check_same(with_hand, by_hand);

  // A hand of fingertips only, on a problem without workspaces.
  json gripper = shipped("gripper-square-max-opening.json");
  gripper["hand"] = {{"fingertip_radius", 0.25}};
  json gripper_by_hand = gripper;
  gripper_by_hand.erase("hand");
  gripper_by_hand["distances"][0]["min"] = 0.5;
  check_same(gripper, gripper_by_hand);
}

TEST_CASE("bad hand input exits with status 2 and names its field", "[kinematics][hand]") {
  const fs::path dir = test::scratch_dir("hand-bad-input");
  const json base = shipped("hand-three-fingers-l-shape.json");
  struct Case {
    std::string name;
    std::function<void(json&)> edit;
    std::string field_and_message;  // as the error line has it
  };
  const std::vector<Case> cases = {
      {"both", [](json& j) { j["fingers"][1]["workspace"] = annulus(5.5, 0.75, 1, 4); },
       ": fingers[1].workspace: is given, and hand.fingers[1] gives this finger's workspace too"},
      {"zero-link", [](json& j) { j["hand"]["fingers"][2]["links"][1] = 0; },
       ": hand.fingers[2].links[1]: must be > 0, got 0"},
      {"negative-link", [](json& j) { j["hand"]["fingers"][0]["links"][0] = -1; },
       ": hand.fingers[0].links[0]: must be > 0, got -1"},
      {"one-link", [](json& j) { j["hand"]["fingers"][0]["links"] = {2}; },
       ": hand.fingers[0].links: must be two link lengths [l1, l2]"},
      {"text-link", [](json& j) { j["hand"]["fingers"][0]["links"][1] = "long"; },
       ": hand.fingers[0].links[1]: must be a number, got string"},
      {"no-base", [](json& j) { j["hand"]["fingers"][1].erase("base"); }, ": hand.fingers[1].base: is required"},
      {"bad-base", [](json& j) { j["hand"]["fingers"][1]["base"] = {1}; },
       ": hand.fingers[1].base: must be a point [x, y]"},
      {"entry", [](json& j) { j["hand"]["fingers"][2] = 3; }, ": hand.fingers[2]: must be an object"},
      {"count", [](json& j) { j["hand"]["fingers"].erase(2); },
       ": hand.fingers: has 2 entries; the problem has 3 fingers"},
      {"not-array", [](json& j) { j["hand"]["fingers"] = json::object(); }, ": hand.fingers: must be an array"},
      {"not-object", [](json& j) { j["hand"] = 1; }, ": hand: must be an object"},
      {"radius", [](json& j) { j["hand"]["fingertip_radius"] = 0; }, ": hand.fingertip_radius: must be > 0, got 0"},
      {"radius-max",
       [](json& j) {
         j["hand"]["fingertip_radius"] = 3;
         j["distances"][0]["max"] = 5;
       },
       ": hand.fingertip_radius: gives fingers 0 and 1 a minimum distance 6 above distances[0].max 5"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    json j = base;
    c.edit(j);
    const fs::path file = dir / (c.name + ".json"), out = dir / (c.name + "-result.json");
    std::ofstream(file) << j.dump(2);
    const test::CliRun r = test::run_cli("solve " + file.string() + " --out " + out.string());
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::StartsWith("error: " + file.string() + c.field_and_message));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(out));
  }
}
