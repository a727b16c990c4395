// The contact-space box LP (box_lp.hpp) on problems whose optimum is known
// by hand.

#include <catch2/catch.hpp>

#include "fcregions/box_lp.hpp"

using namespace fcregions;

namespace {

BoxLp two_fingers(Interval a, Interval b) { return BoxLp{{a, b}, {0, 1}, 0.0, 1.0, std::nullopt, std::nullopt}; }

}  // namespace

TEST_CASE("without forms every finger keeps its allowed interval and z is the shortest one") {
  const BoxLpSolution s = solve_box_lp(two_fingers({0, 3}, {1, 1.5}));
  REQUIRE(s.status == LpStatus::optimal);
  CHECK(s.min_length == Approx(0.5).epsilon(1e-12));
  CHECK(s.box[1].lo == Approx(1.0));
  CHECK(s.box[1].hi == Approx(1.5));
}

TEST_CASE("a ccw form is required at its minimum corner: a0 + a1 >= 1 on [0, 1]^2 gives regions [1/2, 1]") {
  BoxLp lp = two_fingers({0, 1}, {0, 1});
  lp.ccw = AffineForm{-1.0, {1.0, 1.0}};
  const BoxLpSolution s = solve_box_lp(lp);
  REQUIRE(s.status == LpStatus::optimal);
  CHECK(s.min_length == Approx(0.5).epsilon(1e-12));
  CHECK(lp.ccw->min_over(s.box) >= -1e-12);
}

TEST_CASE("a cw form with mixed signs is required at its maximum corner") {
  // t0 - t1 <= 0.25 on the whole box: b0 - a1 <= 0.25, with [0, 1] each:
  // b0 - a0 + b1 - a1 <= 0.25 + (b1 - a0) <= 1.25, so z = 0.625.
  BoxLp lp = two_fingers({0, 1}, {0, 1});
  lp.cw = AffineForm{-0.25, {1.0, -1.0}};
  const BoxLpSolution s = solve_box_lp(lp);
  REQUIRE(s.status == LpStatus::optimal);
  CHECK(s.min_length == Approx(0.625).epsilon(1e-12));
  CHECK(lp.cw->max_over(s.box) <= 1e-12);
}

TEST_CASE("a form that cannot hold anywhere in the allowed box makes the LP infeasible") {
  BoxLp lp = two_fingers({0, 1}, {0, 1});
  lp.ccw = AffineForm{-3.0, {1.0, 1.0}};
  const BoxLpSolution s = solve_box_lp(lp);
  CHECK(s.status == LpStatus::infeasible);
  CHECK(s.glpk_status != 0);
}

TEST_CASE("two fingers on one edge share it min_gap apart, in either order") {
  BoxLp lp{{{0, 1}, {0, 1}}, {4, 4}, 0.2, 1.0, std::nullopt, std::nullopt};
  const BoxLpSolution s = solve_box_lp(lp);
  REQUIRE(s.status == LpStatus::optimal);
  CHECK(s.min_length == Approx(0.4).epsilon(1e-12));
  CHECK(s.lps_solved == 3);  // the relaxation and two orders
  REQUIRE(s.order.size() == 1);
  const std::size_t first = s.order[0][0], second = s.order[0][1];
  CHECK(s.box[second].lo >= s.box[first].hi + 0.2);
}

TEST_CASE("the relaxation without gaps prunes every order that cannot beat the bound") {
  BoxLp lp{{{0, 1}, {0, 1}}, {4, 4}, 0.2, 1.0, std::nullopt, std::nullopt};
  const BoxLpSolution s = solve_box_lp(lp, 1.0);
  CHECK(s.status == LpStatus::pruned);
  CHECK(s.min_length == Approx(1.0));
  CHECK(s.box.empty());
  CHECK(s.lps_solved == 1);
}

TEST_CASE("lengths are scaled by L inside and come back in problem units") {
  BoxLp lp{{{0, 1000}, {0, 1000}}, {0, 1}, 0.0, 1000.0, AffineForm{-1000.0, {1.0, 1.0}}, std::nullopt};
  const BoxLpSolution s = solve_box_lp(lp);
  REQUIRE(s.status == LpStatus::optimal);
  CHECK(s.min_length == Approx(500.0).epsilon(1e-12));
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
