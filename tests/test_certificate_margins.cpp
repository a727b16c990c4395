// The tolerances of the closure tests pinned by behaviour, with literals:
// grasps and boxes whose margin is delta * L in closed form
// (square_opposite_margin, closed_forms.hpp) are FC at delta = 3e-9, 1e-7,
// 5e-7, critical at +-5e-10 and not FC at -3e-9, -1e-7, -5e-7, by each test
// asked on its own: the fast test of a grasp (ClosureModel::test), the
// two-corner certificate (ClosureModel::certify), the LP's verdict and
// certificate (grasp_verdict, certify_box) and their conjunction
// (passes_certificates). Each box has exactly one corner at the margin
// under test, the other comfortably FC, so a certificate that reads the
// wrong corner, or the wrong rotation sense at a corner, says so; the
// counter-example of a box that fails is the failing corner (the two-corner
// certificate) or a grasp of the box that the closed form calls not FC (the
// LP's), and the reason names the rotation sense the closed form says fails.
//
// The same on four problems: the unit square, one scaled by 40, turned and
// listed clockwise, one scaled by 1e-3 and one clockwise (the corners swap
// with the orientation; the tolerances scale with L).

#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "closure/certificate.hpp"
#include "closure/closure_model.hpp"
#include "fcregions/closure.hpp"
#include "support/closed_forms.hpp"
#include "support/transforms.hpp"

using namespace fcregions;
using namespace fcregions::test;

namespace {

// square_opposite_fingers(1, mu) moved by `motion` and, when `clockwise`,
// listed the other way round.
struct FacingSquare {
  double mu;
  Similarity motion;
  bool clockwise;

  Problem base() const { return transformed(square_opposite_fingers(1.0, mu), motion); }
  Problem problem() const { return clockwise ? reversed(base()) : base(); }
  // A grasp or box of the unit square, in the problem's arc lengths.
  std::vector<double> grasp(const std::vector<double>& t) const {
    const std::vector<double> s = transformed(t, motion);
    return clockwise ? reversed_grasp(base(), s) : s;
  }
  std::vector<Interval> box(const std::vector<Interval>& b) const {
    std::vector<Interval> s;
    for (const Interval& iv : b) s.push_back({iv.lo * motion.scale, iv.hi * motion.scale});
    return clockwise ? reversed_box(base(), s) : s;
  }
};

const FacingSquare kUnit{0.5, {}, false};
const FacingSquare kTurnedClockwise{0.5, {40.0, 0.7, Vec2(3.0, -2.0)}, true};
const FacingSquare kTiny{0.2, {1e-3, -2.1, Vec2(-5e-3, 1e-3)}, false};
const FacingSquare kClockwise{0.8, {}, true};

Closure expected_state(double delta) {
  return delta > 1e-9 ? Closure::fc : delta >= -1e-9 ? Closure::critical : Closure::not_fc;
}

// Which corner of a box holds the grasp under test: the low one (both lower
// ends on the unit square; D = -mu w + ..., where the counter-clockwise
// sense fails first) or the high one (D = mu w - ..., clockwise).
enum class Corner { low, high };

// The grasp of the unit square with margin delta * L on the side `corner`,
// the fingers at 45 % and 55 % of t0 + t1 = 1 + D (within the edges up to
// mu = 0.8).
std::vector<double> grasp_at(double mu, double delta, Corner corner) {
  const double L = std::sqrt(0.5);  // centre to vertex of the unit square
  const double d = mu - 2 * delta * L * std::sqrt(1 + mu * mu);  // |D|
  const double sum = corner == Corner::low ? 1 - d : 1 + d;
  return {0.45 * sum, 0.55 * sum};
}

// A box with the grasp as its `corner` and its other corner near D = 0, the
// most robust grasp of these edges (each end moved by mu / 2).
std::vector<Interval> box_at(const std::vector<double>& t, double mu, Corner corner) {
  const double h = corner == Corner::low ? mu / 2 : -mu / 2;
  std::vector<Interval> box;
  for (double x : t) box.push_back({std::min(x, x + h), std::max(x, x + h)});
  return box;
}

// "counter-clockwise" for the low corner, "clockwise" for the high one, as
// the whole word of the certificates' reasons.
std::string sense(Corner corner) {
  return corner == Corner::low ? "a pure counter-clockwise torque" : "a pure clockwise torque";
}

// One grasp under test: its problem, the unit square's grasp t at margin
// delta * L on the side `corner`, and the state it must have.
struct Level {
  Level(const FacingSquare& family, double delta, Corner corner)
      : problem(family.problem()),
        model(build_grasp_model(problem)),
        closure(model),
        L(model.length_scale),
        mu(family.mu),
        t(grasp_at(mu, delta, corner)),
        want(expected_state(delta)) {}
  Problem problem;
  GraspModel model;
  ClosureModel closure;
  double L, mu;
  std::vector<double> t;
  Closure want;
};

void check_grasp(const FacingSquare& family, double delta, Corner corner) {
  const Level level(family, delta, corner);
  const GraspModel& model = level.model;
  const ClosureModel& closure = level.closure;
  const double L = level.L, mu = level.mu;
  const std::vector<double>& t = level.t;
  const std::vector<double> s = family.grasp(t);
  const Closure want = level.want;
  INFO("grasp (" << s[0] << ", " << s[1] << ") of the unit-square grasp (" << t[0] << ", " << t[1]
                 << "), margin " << delta << " L, L = " << L);
  // The closed form itself, in the problem's units.
  REQUIRE(square_opposite_margin(1.0, mu, t[0], t[1]) * family.motion.scale ==
          Approx(delta * L).margin(1e-13 * L).epsilon(0));
  CHECK(closure.test(s) == want);
  CHECK_THAT(closure.margin(s), Catch::Matchers::WithinAbs(delta * L, 1e-13 * L));
  const ClosureVerdict lp = grasp_verdict(model, s);
  CHECK(lp.closure == want);
  REQUIRE(lp.margin);
  CHECK_THAT(*lp.margin, Catch::Matchers::WithinAbs(delta * L, 1e-11 * L));
}

void check_box(const FacingSquare& family, double delta, Corner corner) {
  const Level level(family, delta, corner);
  const GraspModel& model = level.model;
  const ClosureModel& closure = level.closure;
  const double L = level.L, mu = level.mu;
  const std::vector<Interval> unit_box = box_at(level.t, mu, corner);
  const std::vector<Interval> box = family.box(unit_box);
  const std::vector<double> corner_grasp = family.grasp(level.t);
  const Closure want = level.want;
  INFO("box [" << box[0].lo << ", " << box[0].hi << "] x [" << box[1].lo << ", " << box[1].hi << "], its "
               << (corner == Corner::low ? "low" : "high") << " corner at margin " << delta << " L, L = " << L);
  // The other corner: D within 1e-5 of 0, margin near mu / (2 sqrt(1 + mu^2)).
  const std::vector<double> other = {corner == Corner::low ? unit_box[0].hi : unit_box[0].lo,
                                     corner == Corner::low ? unit_box[1].hi : unit_box[1].lo};
  REQUIRE(std::abs(other[0] + other[1] - 1) < 1e-5);

  const ClosureVerdict fast = closure.certify(box);
  CHECK(fast.closure == want);
  REQUIRE(fast.margin);
  CHECK_THAT(*fast.margin, Catch::Matchers::WithinAbs(delta * L, 1e-13 * L));
  if (want == Closure::not_fc) {
    // The failing corner itself, and the sense that fails there.
    CHECK(fast.counter_example == corner_grasp);
    CHECK(fast.reason.find(sense(corner)) != std::string::npos);
  }

  const ClosureVerdict lp = certify_box(model, box);
  CHECK(lp.closure == want);
  REQUIRE(lp.margin);
  CHECK_THAT(*lp.margin, Catch::Matchers::WithinAbs(delta * L, 1e-11 * L));
  if (want == Closure::not_fc) {
    REQUIRE(lp.counter_example.size() == 2);
    CHECK(lp.reason.find(sense(corner)) != std::string::npos);
    // A grasp of the box, not FC by the LP and by the closed form.
    for (std::size_t i = 0; i < 2; ++i) {
      CHECK(lp.counter_example[i] >= box[i].lo);
      CHECK(lp.counter_example[i] <= box[i].hi);
    }
    CHECK(grasp_verdict(model, lp.counter_example).closure == Closure::not_fc);
  }
  CHECK(passes_certificates(level.problem, closure, box) == (want != Closure::not_fc));
}

void check_level(const FacingSquare& family, double delta) {
  for (Corner corner : {Corner::low, Corner::high}) {
    check_grasp(family, delta, corner);
    check_box(family, delta, corner);
  }
}

}  // namespace

// One test case per problem and margin: each is a separate way for a
// tolerance to be wrong (Catch2 names them apart by __COUNTER__).
#define FACING_SQUARE_LEVELS(family, label)                                                                      \
  TEST_CASE(label ": margin 3e-9 L is FC by every test", "[tolerance][certificate]") { check_level(family, 3e-9); } \
  TEST_CASE(label ": margin 1e-7 L is FC by every test", "[tolerance][certificate]") { check_level(family, 1e-7); } \
  TEST_CASE(label ": margin 5e-7 L is FC by every test", "[tolerance][certificate]") { check_level(family, 5e-7); } \
  TEST_CASE(label ": margin 5e-10 L is critical by every test", "[tolerance][certificate]") {                      \
    check_level(family, 5e-10);                                                                                     \
  }                                                                                                                 \
  TEST_CASE(label ": margin -5e-10 L is critical by every test", "[tolerance][certificate]") {                     \
    check_level(family, -5e-10);                                                                                    \
  }                                                                                                                 \
  TEST_CASE(label ": margin -3e-9 L is not FC by every test", "[tolerance][certificate]") {                        \
    check_level(family, -3e-9);                                                                                     \
  }                                                                                                                 \
  TEST_CASE(label ": margin -1e-7 L is not FC by every test", "[tolerance][certificate]") {                        \
    check_level(family, -1e-7);                                                                                     \
  }                                                                                                                 \
  TEST_CASE(label ": margin -5e-7 L is not FC by every test", "[tolerance][certificate]") {                        \
    check_level(family, -5e-7);                                                                                     \
  }

FACING_SQUARE_LEVELS(kUnit, "unit square")
FACING_SQUARE_LEVELS(kTurnedClockwise, "turned clockwise square x40")
FACING_SQUARE_LEVELS(kTiny, "square x1e-3, mu 0.2")
FACING_SQUARE_LEVELS(kClockwise, "clockwise square, mu 0.8")
