// The `lp` method: the box LP of every convex FC-subspace.

#include <catch2/catch.hpp>
#include <cfloat>

#include "fcregions/solve.hpp"
#include "support/closed_forms.hpp"

using namespace fcregions;
using namespace fcregions::test;

TEST_CASE("lp reports the subspace, the condition, the order and GLPK's codes of its optimum") {
  const Result r = solve(square_pinwheel(), Method::lp);
  REQUIRE(r.status == Status::found);
  const LpDetails& d = std::get<LpDetails>(r.details);
  REQUIRE(d.subspace);
  CHECK(d.subspace->fig5 == "four infinite");
  CHECK(d.subspace->condition == (d.subspace->sign == 1 ? 1 : 2));
  REQUIRE(d.glpk);
  CHECK(d.glpk->simplex == 0);
  CHECK(d.glpk->status == 5);  // GLP_OPT
  REQUIRE(d.order);
  CHECK(d.order->empty());
  CHECK(d.subspaces >= 2);
}

TEST_CASE("a finger outside the subspace's four forces keeps its whole allowed interval") {
  // A third finger on the bottom edge plays no part in the FC pair of the
  // side edges: with the pair's regions at mu w = 1.5 it keeps [0, 3].
  Problem p = square_opposite_fingers(3.0, 0.5);
  Finger bottom;
  bottom.edge = 0;
  p.fingers.push_back(bottom);
  const Result r = solve(p, Method::lp);
  REQUIRE(r.status == Status::found);
  CHECK(r.certified);
  // GLPK's optimum is a vertex, exact to rounding; the bottom finger's region
  // is its allowed interval, [0, 3] exactly.
  CHECK_THAT(*std::get<LpDetails>(r.details).subspace_min_length, Catch::Matchers::WithinAbs(1.5, 8 * DBL_EPSILON * 1.5));
  CHECK(r.regions[2].s.lo == 0.0);
  CHECK(r.regions[2].s.hi == 3.0);
}

TEST_CASE("lp names the missing subspaces when no four primitive forces positively span the plane") {
  // Three frictionless fingers on a triangle span the plane with their
  // forces but no four forces exist.
  std::vector<Finger> f(3);
  f[1].edge = 1;
  f[2].edge = 2;
  const Problem p{"triangle", Polygon({{0, 0}, {4, 0}, {1, 3}}), Vec2(5.0 / 3, 1.0), 0.0, f, 0.0, std::nullopt};
  const Result r = solve(p, Method::lp);
  CHECK(r.status == Status::none);
  CHECK_THAT(r.reason, Catch::Contains("no convex FC-subspace"));
}
