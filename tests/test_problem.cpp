// Loading and validating problem files (docs/formats.md "Problem files").

#include <catch2/catch.hpp>
#include <cfloat>
#include <cmath>
#include <nlohmann/json.hpp>

#include "fcregions/problem.hpp"
#include "model/problem_json.hpp"
#include "fcregions/solve.hpp"

using namespace fcregions;
using nlohmann::json;

namespace {

json square() {
  return json::parse(R"({"polygon": [[-1, -1], [1, -1], [1, 1], [-1, 1]],
                         "fingers": [{"edge": 1}, {"edge": 3}]})");
}

// The field path and message of the InputError that `j` raises.
std::pair<std::string, std::string> rejection(const json& j) {
  try {
    parse_problem(j, "t");
  } catch (const InputError& e) {
    return {e.field(), e.what()};
  }
  FAIL("accepted: " << j.dump());
  return {};
}

}  // namespace

TEST_CASE("a minimal problem gets the documented defaults") {
  const Problem p = parse_problem(square(), "file-stem");
  CHECK(p.name == "file-stem");
  CHECK(p.center_of_mass == Vec2(0, 0));  // the centroid of the square, exact in binary
  CHECK(p.friction == 0);
  CHECK(p.min_gap == 0);
  REQUIRE(p.fingers.size() == 2);
  CHECK(p.allowed(0)->lo == 0);
  CHECK(p.allowed(0)->hi == 2);
}

TEST_CASE("per-finger friction overrides the global one") {
  json j = square();
  j["friction"] = 0.5;
  j["fingers"][1]["friction"] = 0.0;
  const Problem p = parse_problem(j, "t");
  CHECK(p.friction_of(0) == 0.5);
  CHECK(p.friction_of(1) == 0.0);
}

TEST_CASE("reach and workspace cut the allowed interval of a finger") {
  json j = square();
  j["fingers"][0]["reach"] = {0.2, 1.8};
  // Edge 1 is x = 1, s = y + 1. A disk of radius 0.5 around (1.3, 0.5) cuts
  // it where (y - 0.5)^2 <= 0.25 - 0.09, i.e. |y - 0.5| <= 0.4.
  j["fingers"][0]["workspace"] = {{"center", {1.3, 0.5}}, {"radius", 0.5}};
  const Problem p = parse_problem(j, "t");
  // The chord's end 1.5 - 0.4 to rounding (1.3 - 1 is not exact), the reach end exactly.
  CHECK_THAT(p.allowed(0)->lo, Catch::Matchers::WithinAbs(1.1, 8 * DBL_EPSILON));
  CHECK(p.allowed(0)->hi == 1.8);
}

TEST_CASE("a workspace disk that misses its edge is valid and leaves no allowed position") {
  json j = square();
  j["fingers"][1]["workspace"] = {{"center", {5, 5}}, {"radius", 1}};
  const Problem p = parse_problem(j, "t");
  CHECK_FALSE(p.allowed(1));
}

TEST_CASE("a reach end within 1e-9 of the edge length outside it is clipped onto the edge") {
  json j = square();
  j["fingers"][0]["reach"] = {-1e-10, 2 + 1e-10};
  const Problem p = parse_problem(j, "t");
  CHECK(p.allowed(0)->lo == 0);
  CHECK(p.allowed(0)->hi == 2);
}

TEST_CASE("every class of bad input is rejected with the path of the offending field") {
  struct Case {
    const char* what;
    std::function<void(json&)> spoil;
    std::string field;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"not an object", [](json& j) { j = json::array(); }, "", "JSON object"},
      {"no polygon", [](json& j) { j.erase("polygon"); }, "polygon", "required"},
      {"polygon of the wrong type", [](json& j) { j["polygon"] = "square"; }, "polygon", "array"},
      {"a vertex of the wrong type", [](json& j) { j["polygon"][2] = {1, "1"}; }, "polygon[2][1]", "number"},
      {"an infinite coordinate", [](json& j) { j["polygon"][1][0] = std::numeric_limits<double>::infinity(); },
       "polygon[1][0]", "finite"},
      {"a NaN coordinate", [](json& j) { j["polygon"][1][0] = std::nan(""); }, "polygon[1][0]", "finite"},
      {"two vertices", [](json& j) { j["polygon"] = {{0, 0}, {1, 0}}; }, "polygon", "at least 3"},
      {"a repeated vertex", [](json& j) { j["polygon"] = {{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}, {1, 1}}; },
       "polygon", "repeated"},
      {"a zero-length edge", [](json& j) { j["polygon"] = {{0, 0}, {1, 0}, {1, 0}, {0, 1}}; }, "polygon",
       "zero length"},
      {"a self-intersecting polygon", [](json& j) { j["polygon"] = {{0, 0}, {2, 2}, {2, 0}, {0, 2}}; },
       "polygon", "intersect"},
      {"no fingers", [](json& j) { j.erase("fingers"); }, "fingers", "required"},
      {"an empty finger list", [](json& j) { j["fingers"] = json::array(); }, "fingers", "at least one"},
      {"a finger without an edge", [](json& j) { j["fingers"][1] = json::object(); }, "fingers[1].edge",
       "required"},
      {"an edge index of the wrong type", [](json& j) { j["fingers"][0]["edge"] = "1"; }, "fingers[0].edge",
       "integer"},
      {"an edge index out of range", [](json& j) { j["fingers"][1]["edge"] = 7; }, "fingers[1].edge",
       "7 is out of range (the polygon has 4 edges)"},
      {"a negative edge index", [](json& j) { j["fingers"][1]["edge"] = -1; }, "fingers[1].edge", "out of range"},
      {"a huge edge index", [](json& j) { j["fingers"][1]["edge"] = 18446744073709551615ull; }, "fingers[1].edge",
       "18446744073709551615 is out of range"},
      {"a centre of mass too far away", [](json& j) { j["center_of_mass"] = {1e308, -1e308}; }, "center_of_mass",
       "too far"},
      {"negative friction", [](json& j) { j["friction"] = -0.1; }, "friction", ">= 0"},
      {"negative finger friction", [](json& j) { j["fingers"][0]["friction"] = -1; }, "fingers[0].friction",
       ">= 0"},
      {"an empty reach", [](json& j) { j["fingers"][0]["reach"] = {1, 1}; }, "fingers[0].reach", "empty"},
      {"a reversed reach", [](json& j) { j["fingers"][0]["reach"] = {1.5, 0.5}; }, "fingers[0].reach", "empty"},
      {"a reach off the edge", [](json& j) { j["fingers"][0]["reach"] = {0, 3}; }, "fingers[0].reach",
       "leaves the edge"},
      {"a reach that is not an interval", [](json& j) { j["fingers"][0]["reach"] = 1; }, "fingers[0].reach",
       "interval"},
      {"a negative workspace radius",
       [](json& j) { j["fingers"][0]["workspace"] = {{"center", {0, 0}}, {"radius", -1}}; },
       "fingers[0].workspace.radius", ">= 0"},
      {"a workspace without a centre", [](json& j) { j["fingers"][0]["workspace"] = {{"radius", 1}}; },
       "fingers[0].workspace.center", "required"},
      {"a negative min_gap", [](json& j) { j["min_gap"] = -1; }, "min_gap", ">= 0"},
      {"a name that is not a string", [](json& j) { j["name"] = 3; }, "name", "string"},
      {"a centre of mass that is not a point", [](json& j) { j["center_of_mass"] = {1}; }, "center_of_mass",
       "point"},
  };
  for (const Case& c : cases) {
    json j = square();
    c.spoil(j);
    INFO(c.what << ": " << j.dump());
    const auto [field, message] = rejection(j);
    CHECK(field == c.field);
    CHECK_THAT(message, Catch::Contains(c.message));
  }
}

TEST_CASE("a problem survives a round trip through its JSON form") {
  json j = square();
  j["friction"] = 0.3;
  j["fingers"][0]["reach"] = {0.2, 1.8};
  j["fingers"][1]["workspace"] = {{"center", {-1.5, 0}}, {"radius", 1}};
  j["min_gap"] = 0.1;
  const Problem p = parse_problem(j, "t");
  const Problem q = parse_problem(to_json(p), "other");
  CHECK(to_json(q) == to_json(p));
  // The public text form is that JSON, and reads back the same way.
  CHECK(json::parse(problem_text(p)) == to_json(p));
  CHECK(to_json(parse_problem_text(problem_text(p), "other")) == to_json(p));
}

TEST_CASE("problem text that is not JSON, or not a problem, names what is wrong as a file would") {
  CHECK_THROWS_WITH(parse_problem_text("{", "t"), Catch::StartsWith("is not valid JSON: "));
  try {
    parse_problem_text(R"({"polygon": [[0, 0], [1, 0], [0, 0]], "fingers": [{"edge": 0}]})", "t");
    FAIL("accepted a polygon with a repeated vertex");
  } catch (const Error& e) {  // every error of the library is one
    const auto* input = dynamic_cast<const InputError*>(&e);
    REQUIRE(input != nullptr);
    CHECK(input->field() == "polygon");
  }
}

TEST_CASE("a problem built in code is validated as its file would be, and solve refuses it") {
  // Each spoiled value, set on the Problem and in the equivalent JSON: both
  // are refused with the same field and message (the loader's), and solve()
  // throws before reading anything out of range.
  struct Case {
    const char* what;
    std::function<void(Problem&)> spoil_problem;
    std::function<void(json&)> spoil_json;
  };
  const double nan = std::nan("");
  const std::vector<Case> cases = {
      {"an edge index out of range", [](Problem& p) { p.fingers[1].edge = 7; },
       [](json& j) { j["fingers"][1]["edge"] = 7; }},
      {"no fingers", [](Problem& p) { p.fingers.clear(); }, [](json& j) { j["fingers"] = json::array(); }},
      {"friction above the maximum", [](Problem& p) { p.friction = 2 * kMaxFriction; },
       [](json& j) { j["friction"] = 2 * kMaxFriction; }},
      {"negative finger friction", [](Problem& p) { p.fingers[0].friction = -1; },
       [](json& j) { j["fingers"][0]["friction"] = -1; }},
      {"a reach off the edge", [](Problem& p) { p.fingers[0].reach = Interval{0, 3}; },
       [](json& j) { j["fingers"][0]["reach"] = {0, 3}; }},
      {"a reversed reach", [](Problem& p) { p.fingers[0].reach = Interval{1.5, 0.5}; },
       [](json& j) { j["fingers"][0]["reach"] = {1.5, 0.5}; }},
      {"a negative workspace radius", [](Problem& p) { p.fingers[0].workspace = Disk{Vec2(0, 0), -1}; },
       [](json& j) { j["fingers"][0]["workspace"] = {{"center", {0, 0}}, {"radius", -1}}; }},
      {"a negative min_gap", [](Problem& p) { p.min_gap = -1; }, [](json& j) { j["min_gap"] = -1; }},
      {"a centre of mass too far away", [](Problem& p) { p.center_of_mass = Vec2(1e308, -1e308); },
       [](json& j) { j["center_of_mass"] = {1e308, -1e308}; }},
  };
  for (const Case& c : cases) {
    Problem p = parse_problem(square(), "t");
    c.spoil_problem(p);
    json j = square();
    c.spoil_json(j);
    INFO(c.what << ": " << j.dump());
    const auto [field, message] = rejection(j);
    try {
      validate(p);
      FAIL("validate accepted it");
    } catch (const InputError& e) {
      CHECK(e.field() == field);
      CHECK(std::string(e.what()) == message);
    }
    CHECK_THROWS_AS(solve(p, Method::global), InputError);
  }
  // Values JSON cannot carry are refused too.
  Problem p = parse_problem(square(), "t");
  p.min_gap = nan;
  CHECK_THROWS_WITH(validate(p), Catch::Contains("min_gap: must be finite"));
  p = parse_problem(square(), "t");
  p.fingers[0].workspace = Disk{Vec2(nan, 0), 1};
  CHECK_THROWS_WITH(validate(p), Catch::Contains("fingers[0].workspace.center[0]: must be finite"));
  p = parse_problem(square(), "t");
  p.center_of_mass = Vec2(0, nan);
  CHECK_THROWS_WITH(validate(p), Catch::Contains("center_of_mass[1]: must be finite"));
  // The paths are made only for the value that fails (problem.cpp): each
  // still names its own finger and field.
  p = parse_problem(square(), "t");
  p.fingers[1].reach = Interval{nan, 0.5};
  CHECK_THROWS_WITH(validate(p), Catch::Contains("fingers[1].reach[0]: must be finite"));
  p = parse_problem(square(), "t");
  p.fingers[1].reach = Interval{0.5, nan};
  CHECK_THROWS_WITH(validate(p), Catch::Contains("fingers[1].reach[1]: must be finite"));
  p = parse_problem(square(), "t");
  p.fingers[1].friction = nan;
  CHECK_THROWS_WITH(validate(p), Catch::Contains("fingers[1].friction: must be finite"));
  p = parse_problem(square(), "t");
  p.fingers[0].workspace = Disk{Vec2(0, 0), 1, nan};
  CHECK_THROWS_WITH(validate(p), Catch::Contains("fingers[0].workspace.inner_radius: must be finite"));
  p = parse_problem(square(), "t");
  p.friction = nan;
  CHECK_THROWS_WITH(validate(p), Catch::Contains("friction: must be finite"));
  // And a valid one passes, as loaded.
  CHECK_NOTHROW(validate(parse_problem(square(), "t")));
}

TEST_CASE("meta is the user's own: any JSON value, never read, carried through untouched") {
  json j = square();
  j["meta"] = json::parse(R"({"owner": "lab 3", "frcition": [1, null, {"x": 2.5}], "n": 7})");
  const Problem p = parse_problem(j, "t");
  REQUIRE(p.meta);
  CHECK(json::parse(*p.meta) == j["meta"]);
  CHECK(to_json(p)["meta"] == j["meta"]);
  CHECK(parse_problem_text(problem_text(p), "t").meta == p.meta);
  json without = j;
  without.erase("meta");
  CHECK_FALSE(parse_problem(without, "t").meta);
  CHECK_FALSE(to_json(parse_problem(without, "t")).contains("meta"));
  j["meta"] = nullptr;  // null counts as absent, as for every field
  CHECK_FALSE(parse_problem(j, "t").meta);
  Problem built = p;
  built.meta = "{not json";
  CHECK_THROWS_WITH(validate(built), "meta: must be JSON text");
}

TEST_CASE("a finger may be its edge index alone, as in Python: 2 is {\"edge\": 2}") {
  json plain = square(), objects = square();
  plain["fingers"] = {1, 3};
  CHECK(to_json(parse_problem(plain, "t")) == to_json(parse_problem(objects, "t")));
  plain["fingers"] = {1, 4};
  CHECK(rejection(plain) ==
        std::pair<std::string, std::string>{"fingers[1]", "fingers[1]: 4 is out of range (the polygon has 4 edges)"});
  plain["fingers"] = {1, -1};
  CHECK(rejection(plain).first == "fingers[1]");
  plain["fingers"] = {1, 3.0};
  CHECK(rejection(plain).second == "fingers[1]: must be an object {edge, ...} or an edge index");
}

TEST_CASE("an unknown field anywhere in a problem is an error naming its path, the nearest name suggested") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"polygon": [[-1, -1], [1, -1], [1, 1], [-1, 1]], "frcition": 0.5, "fingers": [1, 3]})",
       "frcition: unknown field (did you mean \"friction\"?)"},
      {R"({"polygon": [[-1, -1], [1, -1], [1, 1], [-1, 1]], "fingers": [{"edge": 1, "frcition": 0.5}, 3]})",
       "fingers[0].frcition: unknown field (did you mean \"friction\"?)"},
      {R"({"polygon": [[-1, -1], [1, -1], [1, 1], [-1, 1]], "fingers": [1, 3], "colour": "red"})",
       "colour: unknown field"},
      {R"({"polgon": [[-1, -1], [1, -1], [1, 1], [-1, 1]], "fingers": [1, 3]})",
       "polgon: unknown field (did you mean \"polygon\"?)"},  // before "polygon: is required"
      {R"({"polygon": [[-1, -1], [1, -1], [1, 1], [-1, 1]], "fingers": [1, 3], "expected": {"glbal": {}}})",
       "expected.glbal: unknown field (did you mean \"global\"?)"},
  };
  for (const auto& [text, message] : cases) {
    CAPTURE(text);
    CHECK_THROWS_WITH(parse_problem_text(text, "t"), message);
  }
}

TEST_CASE("a closed ring loses its repeated last vertex and says so once (a last vertex merely near the first stays)") {
  json closed = square();
  closed["polygon"].push_back({-1, -1});  // shapely's exterior.coords, OpenCV's and scikit-image's contours
  ReadNotes notes;
  const Problem p = parse_problem(closed, "t", &notes);
  CHECK(to_json(p) == to_json(parse_problem(square(), "t")));  // everything else unchanged
  REQUIRE(notes.closed_ring);
  CHECK(*notes.closed_ring ==
        "the last vertex (4) repeats vertex 0 (a closed ring): it is dropped, leaving 4 vertices");
  ReadNotes none;
  parse_problem(square(), "t", &none);
  CHECK_FALSE(none.closed_ring);
  // The edge indices are those of the open ring: the closing edge 4 is gone.
  closed["fingers"] = {1, 4};
  CHECK(rejection(closed).second == "fingers[1]: 4 is out of range (the polygon has 4 edges)");
  // A last vertex one ulp away is a real (short) fifth edge, valid as before.
  json near = square();
  near["polygon"].push_back({-1, std::nextafter(-1.0, 0.0)});
  ReadNotes kept;
  CHECK(parse_problem(near, "t", &kept).polygon.size() == 5);
  CHECK_FALSE(kept.closed_ring);
  // Only the one repeat goes: a ring closed twice still has a zero-length edge.
  json twice = closed;
  twice["fingers"] = {1, 3};
  twice["polygon"].push_back({-1, -1});
  CHECK(rejection(twice).second == "polygon: edge 4 has zero length (vertices 0 and 4 coincide)");
}
