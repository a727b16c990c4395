// Size limits (limits.hpp): large problems are solved in bounded time and
// memory, or refused with a message naming what is too large.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "fcregions/limits.hpp"
#include "support/random_problems.hpp"

using namespace fcregions;

namespace {

Problem regular(std::size_t vertices, std::size_t fingers, double mu) {
  std::vector<Finger> f(fingers);
  for (std::size_t i = 0; i < fingers; ++i) f[i].edge = i * vertices / fingers;
  return Problem{"regular", Polygon(test::regular_polygon(vertices)), Vec2(0, 0), mu, f, 0.0};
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
    CHECK_THROWS_AS(solve(p, m), InputError);
    CHECK(limits::refusal(p, m));
  }
  CHECK_THAT(*limits::refusal(p, Method::global), Catch::Contains("dependent force sets"));
  CHECK_THAT(*limits::refusal(p, Method::lp), Catch::Contains("subspace"));
}

TEST_CASE("too many fingers on one edge are refused for their orders") {
  Problem p = regular(4, 8, 0.5);
  for (Finger& f : p.fingers) f.edge = 0;
  CHECK_THAT(*limits::refusal(p, Method::global), Catch::Contains("40320 ways"));
}

TEST_CASE("the global method takes problems too large for the paper's methods") {
  const Problem p = regular(24, 24, 0.3);
  CHECK(limits::refusal(p, Method::lp));
  CHECK_FALSE(limits::refusal(p, Method::global));
  const Result r = solve(p, Method::global);
  CHECK(r.status == Status::found);
  CHECK(r.certified);
}
