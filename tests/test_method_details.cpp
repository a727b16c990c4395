// The methods' details (result.hpp) as typed values: written to a
// result file and read back unchanged, a malformed member an error naming
// it, and the figure's construction taken from the typed value.

#include <catch2/catch.hpp>
#include <filesystem>
#include <functional>

#include "fcregions/figure.hpp"
#include "io/method_details_json.hpp"
#include "fcregions/problem.hpp"
#include "io/result_json.hpp"
#include "fcregions/solve.hpp"
#include "support/closed_forms.hpp"
#include "support/run_cli.hpp"
#include "support/shipped_problems.hpp"

using namespace fcregions;
using nlohmann::json;

namespace {

// The details of `method` read back from their own JSON.
MethodDetails round_trip(const MethodDetails& d, const std::string& method) {
  json j = details_json(d);
  j["method"] = method;
  return parse_details(j);
}

SubspaceSummary some_subspace() {
  return {{"0n", "2l", "1r", "3n"}, {"infinite", "limited", "limited", "infinite"}, -1, 2, "a"};
}

Algorithm2Choices some_choices(bool with_x) {
  Algorithm2Choices c;
  c.step1 = {{0, 0.25}, {2, 1.5}};
  c.y = Vec2(-0.125, 3.0e-17);
  if (with_x) {
    c.x = Vec2(1.0 / 3, -2.5);
    c.step4_region = std::vector<Vec2>{{0, 0}, {1, 0}, {0.5, 1e-300}};
    c.y_on_edge_of_finger = 3;
  }
  return c;
}

}  // namespace

TEST_CASE("every method's details round-trip through a result file", "[details]") {
  for (const std::string& file : test::shipped_problem_files()) {
    const Problem p = load_problem(file);
    for (Method m : kAllMethods) {
      const Result r = solve(p, m);
      CAPTURE(file, to_string(m));
      const std::string text = to_json(r, p).dump();
      Result again = r;
      again.details = parse_result(json::parse(text), p).details;
      CHECK(again.details.index() == r.details.index());
      CHECK(to_json(again, p).dump() == text);
      // A method's found result reports all it is documented to.
      if (r.status != Status::found) continue;
      if (const auto* h = std::get_if<HeuristicDetails>(&r.details))
        CHECK((h->subspace && h->subspace_min_length && h->choices && h->alternative && h->from_lp_box));
      else if (const auto* o = std::get_if<OptimizeDetails>(&r.details))
        CHECK((o->subspace && o->subspace_min_length && o->choices && o->nlopt));
      else if (const auto* l = std::get_if<LpDetails>(&r.details))
        CHECK((l->subspace && l->subspace_min_length && l->order && l->glpk));
      else if (const auto* g = std::get_if<GlobalDetails>(&r.details))
        CHECK((g->bounding_sets && g->bounding_sets->size() == 2 && g->search));
      else
        FAIL("a found result without its method's details");
    }
  }
}

TEST_CASE("every optional field of the details round-trips, present or absent", "[details]") {
  HeuristicDetails h{9, 2, some_subspace(), 0.75, some_choices(true), 4, true};
  OptimizeDetails local{9, 18, 3, 2, 41, some_subspace(), 0.5, some_choices(false),
                        NloptSummary{NloptRun{"LD_SLSQP", -4, 17, 1}}, std::nullopt};
  OptimizeDetails global_stage = local;
  global_stage.nlopt = NloptSummary{};
  global_stage.nlopt_min_length = 0.25;  // the heuristic's box grew longer
  LpDetails lp{6, 12, 1, "GLPK: the simplex failed", some_subspace(), 1.5,
               std::vector<std::vector<std::size_t>>{{1, 0}, {3, 2, 4}}, GlpkCodes{0, 5}};
  LpDetails lp_none;  // counters only, as for status none
  lp_none.subspaces = 6;
  lp_none.lps_solved = 12;
  HeuristicDetails heuristic_none;
  heuristic_none.subspaces = 4;
  GlobalDetails g;
  g.bounding_sets = std::vector<BoundingSet>{
      {BoundingRole::ccw, {"0n", "1l", "2r"}, {0.5, 1, 2}, 0.0, std::nullopt, Vec2(0.5, -0.5)},
      {BoundingRole::cw, {"0r", "2l"}, {1, 2, 3}, -0.25, std::array<Vec2, 2>{Vec2(0, 1), Vec2(1, 0)}, std::nullopt}};
  g.search = GlobalSearch{10, 100, 7, 3, 2};
  const std::vector<std::pair<MethodDetails, std::string>> cases = {
      {h, "heuristic"}, {heuristic_none, "heuristic"}, {local, "optimize"}, {global_stage, "optimize"},
      {lp, "lp"},       {lp_none, "lp"},                       {g, "global"}};
  for (const auto& [details, method] : cases) {
    const json written = details_json(details);
    CAPTURE(method, written.dump());
    const MethodDetails back = round_trip(details, method);
    CHECK(back.index() == details.index());
    CHECK(details_json(back) == written);
  }
  // No details, and details without a method, are none.
  CHECK(details_json(MethodDetails{}) == json::object());
  CHECK(std::holds_alternative<std::monostate>(parse_details(details_json(h))));
}

TEST_CASE("a member of the details that is malformed, missing or unknown is an error naming it, never left out",
          "[details]") {
  const HeuristicDetails h{9, 2, some_subspace(), 0.75, some_choices(true), 4, true};
  json j = details_json(h);
  j["method"] = "heuristic";
  // The error parse_details throws for `file`, as "field: message".
  auto error = [](const json& file) -> std::string {
    try {
      parse_details(file);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  auto with = [&](const std::function<void(json&)>& edit) {
    json bad = j;
    edit(bad);
    return error(bad);
  };

  CHECK(with([](json& b) { b["choices"]["step4_region"][1] = {1}; }) ==
        "choices.step4_region[1]: must be a point [x, y]");
  CHECK(with([](json& b) { b["choices"]["Y"] = {-1, "a"}; }) == "choices.Y[1]: must be a finite number");
  CHECK(with([](json& b) { b["subspace"].erase("ranges"); }) == "subspace.ranges: is required");
  CHECK(with([](json& b) { b["alternative"] = -1; }) == "alternative: must be an integer >= 0");
  CHECK(with([](json& b) { b.erase("lps_solved"); }) == "lps_solved: is required");
  CHECK(with([](json& b) { b["subspace"]["sgin"] = 1; }) == "subspace.sgin: unknown field (did you mean \"sign\"?)");
  CHECK(with([](json& b) { b["choices"]["step1"][0]["fingr"] = 0; }) ==
        "choices.step1[0].fingr: unknown field (did you mean \"finger\"?)");

  GlobalDetails g;
  g.bounding_sets =
      std::vector<BoundingSet>{{BoundingRole::ccw, {"0n", "1n"}, {0, 1}, 0.0, std::nullopt, std::nullopt}};
  json file = details_json(g);
  file["method"] = "global";
  file["bounding_sets"][0]["role"] = "sideways";
  CHECK(error(file) == "bounding_sets[0].role: must be \"ccw\" or \"cw\"");

  // Without any of the method's fields (answered before it ran, refused, or
  // written by hand), or of a name that is no method's, there are none.
  CHECK(std::holds_alternative<std::monostate>(parse_details(json{{"method", "heuristic"}, {"status", "none"}})));
  json other = j;
  other["method"] = "known";
  CHECK(std::holds_alternative<std::monostate>(parse_details(other)));
}

TEST_CASE("the figure draws the construction of the typed details, no JSON between", "[details]") {
  const Problem problem = test::square_pinwheel();  // built in code
  for (Method m : {Method::heuristic, Method::optimize, Method::global}) {
    CAPTURE(to_string(m));
    Result r = solve(problem, m);
    REQUIRE(r.status == Status::found);
    const Construction drawn = construction_of(problem, r);
    REQUIRE(drawn.points.size() == 2);
    CHECK(drawn.points[0].name == "X");
    CHECK(drawn.points[1].name == "Y");
    if (auto* g = std::get_if<GlobalDetails>(&r.details)) {
      // Each set's lines go through its corner grasp's contacts.
      REQUIRE(g->bounding_sets);
      for (std::size_t k = 0; k < 2; ++k) CHECK(drawn.points[k].lines.size() == (*g->bounding_sets)[k].forces.size());
      g->bounding_sets->pop_back();
      CHECK(construction_of(problem, r).points.size() == 1);
    } else {
      // Algorithm 2's X and Y are the choices'; moving X in the details moves
      // the drawn point and its lines.
      std::optional<Algorithm2Choices>& choices = m == Method::heuristic ? std::get<HeuristicDetails>(r.details).choices
                                                                         : std::get<OptimizeDetails>(r.details).choices;
      REQUIRE(choices);
      REQUIRE(choices->x);
      CHECK(*drawn.points[0].point == *choices->x);
      CHECK(*drawn.points[1].point == choices->y);
      CHECK(drawn.points[0].lines.size() == 3);
      CHECK(drawn.step4_region.size() == choices->step4_region->size());
      choices->x = Vec2(0.125, -0.25);
      const Construction moved = construction_of(problem, r);
      CHECK(*moved.points[0].point == Vec2(0.125, -0.25));
      for (const LineOfAction& line : moved.points[0].lines) CHECK(line.point == Vec2(0.125, -0.25));
    }
    if (figures_available()) {
      const std::filesystem::path file = test::scratch_dir("details-figure") / (to_string(m) + ".svg");
      write_figure(problem, r, file.string());
      CHECK(std::filesystem::file_size(file) > 0);
    }
  }
  // lp reports no construction.
  CHECK(construction_of(problem, solve(problem, Method::lp)).points.empty());
}
