// The contact-space box LP (box_lp.hpp) on problems whose optimum is known
// by hand.

#include <catch2/catch.hpp>
#include <cfloat>
#include <cmath>

#include "subspaces/box_lp.hpp"
#include "model/dependent_sets.hpp"

using namespace fcregions;

namespace {

// An LP optimum is a vertex, exact to a few roundings of the data (of order
// one, or scaled by L to it).
Catch::Matchers::Floating::WithinAbsMatcher optimum(double x) {
  return Catch::Matchers::WithinAbs(x, 8 * DBL_EPSILON * std::max(1.0, std::abs(x)));
}

BoxLp two_fingers(Interval a, Interval b) { return BoxLp{{a, b}, {0, 1}, 0.0, 1.0, std::nullopt, std::nullopt, {}}; }

}  // namespace

TEST_CASE("without forms every finger keeps its allowed interval and z is the shortest one") {
  const BoxLpSolution s = solve_box_lp(two_fingers({0, 3}, {1, 1.5}));
  REQUIRE(s.status == LpStatus::optimal);
  CHECK_THAT(s.min_length, optimum(0.5));
  CHECK(s.box[1].lo == 1.0);  // clamped onto the allowed interval
  CHECK(s.box[1].hi == 1.5);
}

TEST_CASE("a nonnegative form is required at its minimum corner: a0 + a1 >= 1 on [0, 1]^2 gives regions [1/2, 1]") {
  BoxLp lp = two_fingers({0, 1}, {0, 1});
  lp.nonnegative = AffineForm{-1.0, {1.0, 1.0}};
  const BoxLpSolution s = solve_box_lp(lp);
  REQUIRE(s.status == LpStatus::optimal);
  CHECK_THAT(s.min_length, optimum(0.5));
  CHECK(lp.nonnegative->min_over(s.box) >= -1e-12);
}

TEST_CASE("a nonpositive form with mixed signs is required at its maximum corner") {
  // t0 - t1 <= 0.25 on the whole box: b0 - a1 <= 0.25, with [0, 1] each:
  // b0 - a0 + b1 - a1 <= 0.25 + (b1 - a0) <= 1.25, so z = 0.625.
  BoxLp lp = two_fingers({0, 1}, {0, 1});
  lp.nonpositive = AffineForm{-0.25, {1.0, -1.0}};
  const BoxLpSolution s = solve_box_lp(lp);
  REQUIRE(s.status == LpStatus::optimal);
  CHECK_THAT(s.min_length, optimum(0.625));
  CHECK(lp.nonpositive->max_over(s.box) <= 1e-12);
}

TEST_CASE("a form that cannot hold anywhere in the allowed box makes the LP infeasible") {
  BoxLp lp = two_fingers({0, 1}, {0, 1});
  lp.nonnegative = AffineForm{-3.0, {1.0, 1.0}};
  const BoxLpSolution s = solve_box_lp(lp);
  CHECK(s.status == LpStatus::infeasible);
  CHECK(s.glpk_status != 0);
}

TEST_CASE("two fingers on one edge share it min_gap apart, in either order") {
  BoxLp lp{{{0, 1}, {0, 1}}, {4, 4}, 0.2, 1.0, std::nullopt, std::nullopt, {}};
  const BoxLpSolution s = solve_box_lp(lp);
  REQUIRE(s.status == LpStatus::optimal);
  CHECK_THAT(s.min_length, optimum(0.4));
  CHECK(s.lps_solved == 3);  // the relaxation and two orders
  REQUIRE(s.order.size() == 1);
  const std::size_t first = s.order[0][0], second = s.order[0][1];
  CHECK(s.box[second].lo >= s.box[first].hi + 0.2);
}

TEST_CASE("distance limits between two fingers of one edge are rows of the LP: closed forms") {
  // Two fingers on one edge, both allowed [0, 1], no gap. A maximum D on
  // their distance: the far ends of the two regions are at most D apart,
  // so 2 z <= D. A minimum d: the near ends are d apart, 2 z + d <= 1.
  for (double D : {0.5, 0.8}) {
    BoxLp lp{{{0, 1}, {0, 1}}, {4, 4}, 0.0, 1.0, std::nullopt, std::nullopt, {{0, 1, std::nullopt, D}}};
    const BoxLpSolution s = solve_box_lp(lp);
    REQUIRE(s.status == LpStatus::optimal);
    CHECK_THAT(s.min_length, optimum(D / 2));
    CHECK(std::max(s.box[0].hi, s.box[1].hi) - std::min(s.box[0].lo, s.box[1].lo) <= D + 1e-12);
  }
  for (double d : {0.3, 0.6}) {
    BoxLp lp{{{0, 1}, {0, 1}}, {4, 4}, 0.0, 1.0, std::nullopt, std::nullopt, {{0, 1, d, std::nullopt}}};
    const BoxLpSolution s = solve_box_lp(lp);
    REQUIRE(s.status == LpStatus::optimal);
    CHECK_THAT(s.min_length, optimum((1 - d) / 2));
    CHECK(std::max(s.box[0].lo, s.box[1].lo) - std::min(s.box[0].hi, s.box[1].hi) >= d - 1e-12);
  }
}

TEST_CASE("the relaxation without gaps prunes every order that cannot beat the bound") {
  BoxLp lp{{{0, 1}, {0, 1}}, {4, 4}, 0.2, 1.0, std::nullopt, std::nullopt, {}};
  const BoxLpSolution s = solve_box_lp(lp, 1.0);
  CHECK(s.status == LpStatus::pruned);
  CHECK_THAT(s.min_length, optimum(1.0));
  CHECK(s.box.empty());
  CHECK(s.lps_solved == 1);
}

TEST_CASE("lengths are scaled by L inside and come back in problem units") {
  BoxLp lp{{{0, 1000}, {0, 1000}}, {0, 1}, 0.0, 1000.0, AffineForm{-1000.0, {1.0, 1.0}}, std::nullopt, {}};
  const BoxLpSolution s = solve_box_lp(lp);
  REQUIRE(s.status == LpStatus::optimal);
  CHECK_THAT(s.min_length, optimum(500.0));
}

TEST_CASE("same-edge orders are the product of the permutations of each shared edge") {
  CHECK(same_edge_orders({0, 1, 2}).size() == 1);
  CHECK(same_edge_orders({0, 1, 2}).front().empty());
  const std::vector<EdgeOrder> orders = same_edge_orders({3, 5, 3, 5, 5, 7});
  CHECK(orders.size() == 2 * 6);
  const EdgeOrder groups = same_edge_groups({3, 5, 3, 5, 5, 7});
  REQUIRE(groups.size() == 2);
  CHECK(groups[0] == std::vector<std::size_t>{0, 2});
  CHECK(groups[1] == std::vector<std::size_t>{1, 3, 4});
}

TEST_CASE("torque rows of size cos(phi) are solved like rows of order one") {
  // A subspace's LP of a random problem at mu = 1e4 (the subspace's forms as
  // GLPK received them, L = 1), on which GLPK's primal simplex cycled before
  // the torque rows were divided by their largest coefficient. The nonpositive form
  // bounds b_2 and b_4 from above and nothing else binds (every allowed
  // interval is far longer), so z* = -c0 / (c_4 + c_2), at b_2 = b_4 = z.
  const double c0 = -9.83659330662404e-09, c2 = 2.02113003535457e-08, c4 = 2.00002911905484e-4;
  BoxLp lp;
  lp.allowed = {{0.703768517474527, 1.00278046029917},
                {0, 1.44195264594462},
                {0, 0.486687800933395},
                {0.333944422209617, 0.772096431707856},
                {0, 0.663986946218494}};
  lp.edges = {0, 1, 2, 3, 4};
  lp.nonnegative = AffineForm{c0, {0, 9.99999995e-05, c2, 0, 1.00002912405484e-4}};
  lp.nonpositive = AffineForm{c0, {0, 0, c2, 0, c4}};
  const BoxLpSolution s = solve_box_lp(lp);
  REQUIRE(s.status == LpStatus::optimal);
  CHECK_THAT(s.min_length, optimum(-c0 / (c4 + c2)));
  // Both forms hold on the box to rounding of the torques (of size c0).
  CHECK(lp.nonnegative->min_over(s.box) >= -8 * DBL_EPSILON * -c0);
  CHECK(lp.nonpositive->max_over(s.box) <= 8 * DBL_EPSILON * -c0);
}
