// Size limits (pipeline/size_limits.hpp): large problems are solved in bounded time and
// memory, or refused with a message naming what is too large.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "pipeline/size_limits.hpp"
#include "model/problem_json.hpp"
#include "base/tolerance.hpp"
#include "support/random_problems.hpp"

using namespace fcregions;

namespace {

Problem regular(std::size_t vertices, std::size_t fingers, double mu) {
  std::vector<Finger> f(fingers);
  for (std::size_t i = 0; i < fingers; ++i) f[i].edge = i * vertices / fingers;
  return Problem{"regular", Polygon(test::regular_polygon(vertices)), Vec2(0, 0), mu, f, 0.0, std::nullopt};
}

}  // namespace

TEST_CASE("a polygon of 10^4 vertices is solved by every method") {
  const Problem p = regular(10000, 4, 0.3);
  for (Method m : kAllMethods) {
    INFO(to_string(m));
    const Result r = solve(p, m);
    CHECK(r.status == Status::found);
    CHECK(r.certified);
  }
}

TEST_CASE("a polygon of more vertices than the limit is refused on load") {
  nlohmann::json j;
  j["polygon"] = nlohmann::json::array();
  for (const Vec2& v : test::regular_polygon(kMaxVertices + 1)) j["polygon"].push_back({v.x(), v.y()});
  j["fingers"] = {{{"edge", 0}}};
  CHECK_THROWS_WITH(parse_problem(j, "t"), Catch::Contains("at most 20000"));
}

TEST_CASE("200 fingers are refused by every method with the count that is too large") {
  const Problem p = regular(200, 200, 0.0);
  for (Method m : kAllMethods) {
    INFO(to_string(m));
    const Result r = solve(p, m);
    CHECK(r.status == Status::refused);
    REQUIRE(r.refusal);
    CHECK(r.refusal->value > r.refusal->limit);
    CHECK(r.reason == r.refusal->reason);
    CHECK(r.regions.empty());
    CHECK_FALSE(r.certified);
  }
  // 200 primitive forces: C(200, 2) + C(200, 3) dependent sets, 2 C(200, 4) subspaces.
  const Refusal global = *size_limits::refusal(p, Method::global), lp = *size_limits::refusal(p, Method::lp);
  CHECK(global.count == "dependent_sets");
  CHECK(global.value == 19900 + 1313400);
  CHECK(global.limit == size_limits::kMaxDependentSets);
  CHECK_THAT(global.reason, Catch::Contains("1333300 dependent force sets"));
  CHECK(lp.count == "subspace_visits");
  CHECK(lp.value == 2.0 * 64684950);
  CHECK(lp.limit == size_limits::kMaxSubspaceVisits);
  CHECK_THAT(lp.reason, Catch::Contains("subspace"));
}

namespace {

// Fingers on edge 0 of a square of side 3 with friction 0.5, each with the
// reach interval `reaches[i]` (none: the whole edge), and one plain finger
// on the opposite edge so that the forces span the plane.
Problem crowded_edge(const std::vector<std::optional<Interval>>& reaches) {
  std::vector<Finger> fingers;
  for (const std::optional<Interval>& reach : reaches) fingers.push_back(Finger{0, reach, std::nullopt, std::nullopt, std::nullopt});
  fingers.push_back(Finger{2, std::nullopt, std::nullopt, std::nullopt, std::nullopt});
  return Problem{"crowded", Polygon({{0, 0}, {3, 0}, {3, 3}, {0, 3}}), Vec2(1.5, 1.5), 0.5, fingers, 0.0,
                 std::nullopt};
}

}  // namespace

TEST_CASE("orders refuse only the methods that enumerate them") {
  // Eight interchangeable fingers on one edge: 8! = 40320 orders for the
  // paper's methods, one distinguishable order for the global method.
  const Problem p = crowded_edge(std::vector<std::optional<Interval>>(8));
  for (Method m : {Method::heuristic, Method::optimize, Method::lp}) {
    INFO(to_string(m));
    const Result r = solve(p, m);
    CHECK(r.status == Status::refused);
    REQUIRE(r.refusal);
    CHECK(r.refusal->count == "finger_orders");
    CHECK(r.refusal->value == 40320);
    CHECK(r.refusal->limit == size_limits::kMaxOrders);
    CHECK_THAT(r.reason, Catch::Contains("40320 ways"));
  }
  CHECK_FALSE(size_limits::refusal(p, Method::global));
  // The eight regions share the edge of length 3, so none is longer than
  // 3/8; a region there lies within 3/8 < mu * 3 of the opposite finger's
  // position, so every grasp holds an antipodal FC pair and 3/8 is reached.
  const Result r = solve(p, Method::global);
  CHECK(r.status == Status::found);
  CHECK(r.certified);
  CHECK_THAT(r.min_length(), Catch::Matchers::WithinAbs(3.0 / 8, tol::kConstraint * p.length_scale()));
}

TEST_CASE("the global method counts the orders of fingers that are not interchangeable") {
  // Fingers with different reach intervals are not interchangeable: 8!/m!
  // distinguishable orders when m of the eight share one reach interval.
  std::vector<std::optional<Interval>> reaches;
  for (int i = 0; i < 8; ++i) reaches.push_back(Interval{0.1 * i, 3.0});
  const std::optional<Refusal> distinct = size_limits::refusal(crowded_edge(reaches), Method::global);
  REQUIRE(distinct);
  CHECK(distinct->count == "finger_orders");
  CHECK(distinct->value == 40320);
  CHECK(distinct->limit == size_limits::kMaxDistinguishableOrders);
  CHECK_THAT(distinct->reason, Catch::Contains("40320 distinguishable ways"));
  reaches[1] = reaches[2] = reaches[0];
  const std::optional<Refusal> three_alike = size_limits::refusal(crowded_edge(reaches), Method::global);
  REQUIRE(three_alike);
  CHECK(three_alike->value == 40320 / 6);
  reaches[3] = reaches[0];
  CHECK_FALSE(size_limits::refusal(crowded_edge(reaches), Method::global));  // 40320 / 24 = 1680
  // Ten interchangeable fingers: one distinguishable order, but the global
  // method lists all 10! before dropping the swaps.
  const std::optional<Refusal> listed =
      size_limits::refusal(crowded_edge(std::vector<std::optional<Interval>>(10)), Method::global);
  REQUIRE(listed);
  CHECK(listed->value == 3628800);
  CHECK(listed->limit == size_limits::kMaxListedOrders);
}

TEST_CASE("a problem whose answer needs no method is answered, not refused") {
  // Eight fingers on one edge alone: their forces cannot span the plane.
  Problem p = crowded_edge(std::vector<std::optional<Interval>>(8));
  p.fingers.pop_back();
  for (Method m : kAllMethods) {
    INFO(to_string(m));
    const Result r = solve(p, m);
    CHECK(r.status == Status::none);
    CHECK_THAT(r.reason, Catch::Contains("cannot positively span"));
  }
}

TEST_CASE("the global method takes problems too large for the paper's methods") {
  const Problem p = regular(24, 24, 0.3);
  CHECK(size_limits::refusal(p, Method::lp));
  CHECK_FALSE(size_limits::refusal(p, Method::global));
  const Result r = solve(p, Method::global);
  CHECK(r.status == Status::found);
  CHECK(r.certified);
}
