// The constraint checker (constraints/constraints.hpp) on boxes of the
// unit square whose answers are closed forms: distance limits over a box
// (the farthest and nearest grasp), the pieces of an annulus, min_gap
// between fingers sharing an edge. Each limit is placed 1e-6 either side of
// the closed form, far beyond the checker's slack of 1e-9 L, so one side
// must be refused and the other accepted.
//
// The unit square [0, 1]^2 is counter-clockwise: edge 0 (bottom) s = x,
// edge 1 (right) s = y, edge 2 (top) s = 1 - x, edge 3 (left) s = 1 - y.

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "constraints/constraints.hpp"
#include "support/closed_forms.hpp"

using namespace fcregions;
using namespace fcregions::test;

namespace {

// Fingers on the right and left edges: the contacts (1, t0) and (0, 1 - t1)
// are sqrt(1 + D^2) apart, D = t0 + t1 - 1, so over a box the farthest
// grasp is the corner with the largest |D| and the nearest one has the
// least |D| (D = 0 when the box holds it).
Problem facing_with(std::optional<double> min, std::optional<double> max) {
  Problem p = square_opposite_fingers(1.0, 0.5);
  p.distances.push_back({0, 1, min, max});
  return p;
}

bool refused(const Problem& p, const std::vector<Interval>& box, const std::string& mentions) {
  const std::optional<std::string> why = constraint_violation(p, box);
  INFO((why ? *why : std::string("accepted")));
  return why && why->find(mentions) != std::string::npos;
}

}  // namespace

TEST_CASE("a max distance just below the farthest grasp refuses the box (its low corner), just above accepts it",
          "[constraints]") {
  // D in [-0.5, -0.2]: the farthest grasp (0.1, 0.4), sqrt(1.25) apart.
  const std::vector<Interval> box = {{0.1, 0.3}, {0.4, 0.5}};
  const double far = std::sqrt(1.25);
  CHECK(refused(facing_with(std::nullopt, far - 1e-6), box, "(s_0, s_1) = (0.1, 0.4)"));
  CHECK(refused(facing_with(std::nullopt, far - 1e-6), box, "more than the max"));
  CHECK_FALSE(constraint_violation(facing_with(std::nullopt, far + 1e-6), box));
}

TEST_CASE("a max distance just below the farthest grasp refuses the box (its high corner), just above accepts it",
          "[constraints]") {
  // D in [0.1, 0.4]: the farthest grasp (0.8, 0.6), sqrt(1.16) apart.
  const std::vector<Interval> box = {{0.6, 0.8}, {0.5, 0.6}};
  const double far = std::sqrt(1.16);
  CHECK(refused(facing_with(std::nullopt, far - 1e-6), box, "(s_0, s_1) = (0.8, 0.6)"));
  CHECK_FALSE(constraint_violation(facing_with(std::nullopt, far + 1e-6), box));
}

TEST_CASE("a max distance on adjacent edges refuses the box by its farthest corner", "[constraints]") {
  // Fingers on the bottom (t0, 0) and the right edge (1, t1): (1 - t0)^2 +
  // t1^2, largest at t0 = 0.2, t1 = 0.7 (1.13), least at (0.5, 0.3) (0.34).
  Problem p = square_opposite_fingers(1.0, 0.5);
  p.fingers[0].edge = 0;
  p.fingers[1].edge = 1;
  const std::vector<Interval> box = {{0.2, 0.5}, {0.3, 0.7}};
  p.distances = {{0, 1, std::nullopt, std::sqrt(1.13) - 1e-6}};
  CHECK(refused(p, box, "(s_0, s_1) = (0.2, 0.7)"));
  p.distances = {{0, 1, std::nullopt, std::sqrt(1.13) + 1e-6}};
  CHECK_FALSE(constraint_violation(p, box));
  p.distances = {{0, 1, std::sqrt(0.34) + 1e-6, std::nullopt}};
  CHECK(refused(p, box, "(s_0, s_1) = (0.5, 0.3)"));
  p.distances = {{0, 1, std::sqrt(0.34) - 1e-6, std::nullopt}};
  CHECK_FALSE(constraint_violation(p, box));
}

TEST_CASE("a min distance is met inside the box, not at a corner, when the box holds D = 0", "[constraints]") {
  // D in [-0.2, 0.2]: the nearest grasps are 1 apart (D = 0), every corner farther.
  const std::vector<Interval> box = {{0.4, 0.6}, {0.4, 0.6}};
  CHECK(refused(facing_with(1 + 1e-6, std::nullopt), box, "less than the min"));
  CHECK_FALSE(constraint_violation(facing_with(1 - 1e-6, std::nullopt), box));
}

TEST_CASE("a region across an annulus's hole, or from a piece into it, lies in no piece and is refused",
          "[constraints]") {
  // The right edge's finger works in the annulus about (2, 0.5) with radii
  // 1.05 and 1.5: the contact (1, y) is sqrt(1 + (y - 0.5)^2) from it, so the
  // hole removes |y - 0.5| < sqrt(1.05^2 - 1) and the pieces are
  // [0, 0.5 - r] and [0.5 + r, 1], r = sqrt(0.1025).
  Problem p = square_opposite_fingers(1.0, 0.5);
  p.fingers[0].workspace = Disk{Vec2(2.0, 0.5), 1.5, 1.05};
  const double r = std::sqrt(0.1025);
  const std::vector<Interval> pieces = p.allowed_pieces(0);
  REQUIRE(pieces.size() == 2);
  CHECK_THAT(pieces[0].hi, Catch::Matchers::WithinAbs(0.5 - r, 1e-12));
  CHECK_THAT(pieces[1].lo, Catch::Matchers::WithinAbs(0.5 + r, 1e-12));
  const Interval other{0.4, 0.6};
  for (const Interval& across : {Interval{0.1, 0.9}, Interval{0.1, 0.5}, Interval{0.5, 0.9}, Interval{0.1, 0.5 - r + 1e-6},
                                 Interval{0.5 + r - 1e-6, 0.95}}) {
    CAPTURE(across.lo, across.hi);
    CHECK(refused(p, {across, other}, "lies in no piece"));
  }
  for (const Interval& within : {Interval{0.05, 0.15}, Interval{0.0, 0.5 - r - 1e-6}, Interval{0.5 + r + 1e-6, 1.0}}) {
    CAPTURE(within.lo, within.hi);
    CHECK_FALSE(constraint_violation(p, {within, other}));
  }
}

TEST_CASE("regions sharing an edge closer than min_gap are refused in either order, min_gap apart accepted",
          "[constraints]") {
  // Two fingers on the bottom edge, one on the top, min_gap 0.2.
  Problem p = square_opposite_fingers(1.0, 0.5);
  p.fingers = {Finger{}, Finger{}, Finger{}};
  p.fingers[0].edge = 0;
  p.fingers[1].edge = 0;
  p.fingers[2].edge = 2;
  p.min_gap = 0.2;
  const Interval top{0.3, 0.6};
  CHECK(refused(p, {{0.1, 0.3}, {0.3 + 0.2 - 1e-6, 0.8}, top}, "closer than min_gap"));
  CHECK(refused(p, {{0.3 + 0.2 - 1e-6, 0.8}, {0.1, 0.3}, top}, "closer than min_gap"));
  CHECK(refused(p, {{0.1, 0.3}, {0.25, 0.8}, top}, "overlapping"));
  CHECK_FALSE(constraint_violation(p, {{0.1, 0.3}, {0.3 + 0.2 + 1e-6, 0.8}, top}));
  CHECK_FALSE(constraint_violation(p, {{0.3 + 0.2 + 1e-6, 0.8}, {0.1, 0.3}, top}));
}
