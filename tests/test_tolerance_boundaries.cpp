// Every named tolerance (src/base/tolerance.hpp) at its boundary: inputs
// that put the quantity a tolerance is tested on at k * tol, for k on a fine
// grid about 1 and on both sides of zero, give answers (status, min_length)
// that move no more than the geometry does, with every method (issue 26).
//
// The families are built from their answers (closed forms below): a
// rectangle W x H with one finger on the bottom edge and one on the top
// edge, friction mu. Two such contacts hold by force closure exactly when
// the segment between them lies inside both friction cones, |x_a - x_b| <
// mu H; two regions (x-intervals) are independent exactly when every pair
// of their points is, max(b1 - a0, a1 - b0) <= mu H (open intervals). That
// maximum is at least the mean of the two lengths, so the shortest is at
// most mu H, and two equal intervals of length min(mu H, W) reach it:
//   min_length = min(mu H, W, the length the kinematic limits leave).
// The families tilt, rotate and restrict this rectangle so that each
// tolerance is crossed, and a failure prints the problem as JSON.

#include <catch2/catch.hpp>
#include <array>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "base/tolerance.hpp"
#include "fcregions/closure.hpp"
#include "fcregions/error.hpp"
#include "fcregions/solve.hpp"
#include "model/dependent_sets.hpp"
#include "model/problem_json.hpp"
#include "subspaces/subspaces.hpp"
#include "support/random_problems.hpp"

using namespace fcregions;
using namespace fcregions::test;
using nlohmann::json;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::array<double, 7> kGrid{0.9, 0.99, 0.999, 1.0, 1.001, 1.01, 1.1};
constexpr std::array<Method, 4> kMethods{Method::heuristic, Method::optimize, Method::lp, Method::global};

// The rectangle of the families: bottom edge 0 from (0, 0) to (W, 0), top
// edge 2 from (W, H + W tan(tilt)) to (0, H) (the top edge turned by `tilt`
// about its left end), the whole turned by `turn` about the origin and
// moved by `shift`. Finger 0 on the bottom, finger 1 on the top.
struct Rectangle {
  double width = 2.0, height = 1.4, friction = 1.0;
  double tilt = 0.0, turn = 0.0;
  Vec2 shift = Vec2::Zero();
  json bottom_finger = json::object();  // extra members of finger 0 (reach, workspace)

  Vec2 place(double x, double y) const {
    const double c = std::cos(turn), s = std::sin(turn);
    return Vec2(c * x - s * y, s * x + c * y) + shift;
  }
  json problem() const {
    json polygon = json::array();
    for (const Vec2& v : {place(0, 0), place(width, 0), place(width, height + width * std::tan(tilt)),
                          place(0, height)})
      polygon.push_back({v.x(), v.y()});
    json bottom = bottom_finger;
    bottom["edge"] = 0;
    return {{"name", "rectangle"}, {"polygon", polygon}, {"friction", friction},
            {"fingers", json::array({bottom, {{"edge", 2}}})}};
  }
};

Problem problem_of(const json& j) { return parse_problem(j, "rectangle"); }

// What a test compares: the status and the shortest region (0 for none).
struct Answer {
  Status status = Status::none;
  double min_length = 0.0;
  bool certified = false;
};

Answer answer_of(const Problem& p, Method m) {
  const Result r = solve(p, m);
  return {r.status, r.status == Status::found ? r.min_length() : 0.0, r.certified};
}

std::string describe(const json& problem, Method m, const Answer& a) {
  std::ostringstream out;
  out.precision(17);
  out << to_string(m) << ": " << to_string(a.status) << " min_length " << a.min_length << "\n  problem: "
      << problem.dump();
  return out.str();
}

// How exactly a method returns the closed form, relative to L. Every region
// end in these families is a reach end, a chord end or the crossing of two
// lines, a few operations on data of order L, and lp, global and optimize
// return it to rounding (measured: 2e-16 L); 1e-13 is some 500 ulps, and ten
// times finer than the grid's step at the length tolerances (1e-3 * 1e-9 L),
// so the status must come out on the closed form's side at every k but 1.
constexpr double kExact = 1e-13;

// The heuristic is the paper's construction with default choices, not an
// optimum: it is only bounded by the closed form, and between neighbouring
// inputs it may move by what they move plus the resolution of every length
// check (tol::kConstraint * L: boxes within it count as equally long, the
// first found stays), never more.
constexpr double kHeuristicStep = tol::kConstraint;

// What the closed form says at one input: min_length (for regions above
// kRegion * L), and how far the closed form itself may be off (the part of
// the geometry it leaves out), in the problem's units.
struct Expected {
  double length = 0.0;
  double slack = 0.0;
};

// The checks every family makes at one input, for every method: the status
// on the closed form's side of tol::kRegion * L (either side within
// kExact), certified regions, and lp, global and optimize at the closed
// form. Returns the heuristic's answer for the family's own continuity test.
Answer check_methods(const json& input, const Expected& e) {
  const Problem p = problem_of(input);
  const double L = p.length_scale(), floor = tol::kRegion * L, exact = kExact * L + e.slack;
  Answer heuristic;
  for (Method m : kMethods) {
    const Answer a = answer_of(p, m);
    INFO(describe(input, m, a) << "\n  expected min_length " << e.length << " +- " << exact);
    if (e.length > floor + exact) CHECK(a.status == Status::found);
    if (e.length < floor - exact) CHECK(a.status == Status::none);
    if (a.status == Status::found) {
      CHECK(a.certified);
      CHECK(a.min_length > floor);
      if (m == Method::heuristic) CHECK(a.min_length <= e.length + exact);
      else CHECK(std::abs(a.min_length - e.length) <= exact);
    }
    if (m == Method::heuristic) heuristic = a;
  }
  return heuristic;
}

// One input of a sweep: the swept value (a length), the problem, the
// closed form, the heuristic's answer.
struct Step {
  double x = 0.0;
  json input;
  double expected = 0.0;
  Answer heuristic;
};
using Sweep = std::vector<Step>;

// Checks one input and records it in the sweep.
void check_step(Sweep& sweep, double x, const json& input, const Expected& e) {
  sweep.push_back({x, input, e.length, check_methods(input, e)});
}

// What min_length the closed form allows an answer to report: `length`
// above kRegion * L, 0 (none) below, either within kExact of it.
std::pair<double, double> reported(const Problem& p, double length) {
  const double L = p.length_scale(), floor = tol::kRegion * L;
  if (length > floor + kExact * L) return {length, length};
  if (length < floor - kExact * L) return {0.0, 0.0};
  return {0.0, length};
}

// The heuristic's answers along one sweep move from one input to the next
// by no more than the reported closed form does (a status included: none
// reports 0), plus the swept value's own move (the construction's ends are
// midpoints and crossings of lines through the limits, which move with
// them at most as fast), plus kHeuristicStep * L.
void check_heuristic_steps(const Sweep& sweep) {
  for (std::size_t n = 1; n < sweep.size(); ++n) {
    const Step &a = sweep[n - 1], &b = sweep[n];
    const Problem pa = problem_of(a.input), pb = problem_of(b.input);
    const auto [lo_a, hi_a] = reported(pa, a.expected);
    const auto [lo_b, hi_b] = reported(pb, b.expected);
    const double step = kHeuristicStep * pb.length_scale() + std::abs(b.x - a.x), move = b.heuristic.min_length - a.heuristic.min_length;
    INFO(describe(a.input, Method::heuristic, a.heuristic) << "\nthen " << describe(b.input, Method::heuristic, b.heuristic));
    CHECK(move <= hi_b - lo_a + step);
    CHECK(move >= lo_b - hi_a - step);
  }
}

// Every signed k of the grid, in increasing order: -1.1 .. -0.9, 0.9 .. 1.1.
std::vector<double> signed_grid() {
  std::vector<double> out;
  for (auto k = kGrid.rbegin(); k != kGrid.rend(); ++k) out.push_back(-*k);
  out.insert(out.end(), kGrid.begin(), kGrid.end());
  return out;
}

// A random frame for a family: turned by any angle, moved by up to 2 L, so
// that no boundary value is met exactly by axis-parallel data; case 0 is
// the axis-parallel frame itself.
Rectangle framed(Rng& rng, int c, Rectangle r) {
  if (c == 0) return r;
  std::uniform_real_distribution<double> turn(0, 2 * kPi), shift(-3, 3);
  r.turn = turn(rng);
  r.shift = Vec2(shift(rng), shift(rng));
  return r;
}

// How far a top edge turned by `tilt` moves the closed form min(mu H, W):
// the window of directions of the segment between the contacts narrows by
// |tilt| (tan by (1 + mu^2) |tilt|, so the offset by that times H) and the
// height varies by W |tilt| along the top (mu W |tilt|): at most
// (1 + mu^2) (W + H) |tilt|.
double tilt_slack(const Rectangle& r) {
  return (1 + r.friction * r.friction) * (r.width + r.height) * std::abs(r.tilt);
}

double closed_form(const Rectangle& r, double limit = std::numeric_limits<double>::infinity()) {
  return std::min({r.friction * r.height, r.width, limit});
}

}  // namespace

// ---------------------------------------------------------------------------
// kAngle: whether two force directions are antiparallel.

TEST_CASE("the rectangle of issue 26, its top edge turned by exactly kAngle, holds min(mu H, W) with every method",
          "[tolerance]") {
  // The outside sweep's input, verbatim: W = 2, H = 1.4, mu = 1, the top
  // edge turned by 1e-12 rad (2 * tan(1e-12) = 2e-12 up at x = 2). Facing
  // fingers hold anywhere along min(mu H, W) = 1.4; every method answered
  // none, because the near-antiparallel pairs were neither a dependent pair
  // (|cross| = 1.00003e-12 > kAngle) nor inside a triple (its weight, the
  // same sine to 1.5 ulps, 9.99992e-13 <= kAngle).
  const json input = json::parse(R"({"polygon": [[0, 0], [2, 0], [2, 1.4000000000019999], [0, 1.4]],
                                     "friction": 1.0, "fingers": [{"edge": 0}, {"edge": 2}]})");
  Rectangle r;
  r.tilt = 1e-12;
  const Answer heuristic = check_methods(input, {closed_form(r), tilt_slack(r)});
  // The heuristic's construction describes the pair as a pair here, as on
  // the untilted rectangle: the same box.
  Rectangle flat;
  const Answer untilted = answer_of(problem_of(flat.problem()), Method::heuristic);
  CHECK(heuristic.status == Status::found);
  CHECK(std::abs(heuristic.min_length - untilted.min_length) <= kHeuristicStep * problem_of(input).length_scale());
}

namespace {

// One rectangle with its top edge turned by k * kAngle for every signed k.
// The heuristic answers as on the untilted rectangle (the pair described as
// a pair) while |tilt| < kAngle and as just beyond it (two triples) after:
// its default choices follow the description, and in exact arithmetic it
// already jumps at tilt 0 (on the issue's rectangle 0.9 at 0, 1.1 at any
// other tilt); kAngle only moves that jump, and at k = 1 it is either.
void sweep_tilts(const Rectangle& base) {
  auto heuristic_at = [&](double tilt) {
    Rectangle r = base;
    r.tilt = tilt;
    return answer_of(problem_of(r.problem()), Method::heuristic);
  };
  const Answer as_pair = heuristic_at(0.0);
  for (double k : signed_grid()) {
    Rectangle r = base;
    r.tilt = k * tol::kAngle;
    const json input = r.problem();
    const Answer h = check_methods(input, {closed_form(r), tilt_slack(r)});
    if (std::abs(k) == 1.0) continue;
    const Answer beyond = heuristic_at((k < 0 ? -10 : 10) * tol::kAngle);
    const Answer& expected = std::abs(k) < 1 ? as_pair : beyond;
    INFO(describe(input, Method::heuristic, h) << "\n  expected as at tilt " << (std::abs(k) < 1 ? 0 : 10 * k / std::abs(k))
                                               << " kAngle: " << expected.min_length);
    CHECK(h.status == expected.status);
    CHECK(std::abs(h.min_length - expected.min_length) <= kHeuristicStep * problem_of(input).length_scale());
  }
}

}  // namespace

TEST_CASE("a top edge turned by k kAngle either way changes no answer by more than the turn does", "[tolerance]") {
  for (double mu : {0.5, 1.0, 2.0}) {
    Rectangle r;
    r.friction = mu;
    sweep_tilts(r);
  }
  Rng rng(2612);
  std::uniform_real_distribution<double> width(1, 3), height(0.5, 2), mu(0.2, 2);
  for (int c = 1; c <= cases(20); ++c) {
    Rectangle r = framed(rng, c, {});
    r.width = width(rng), r.height = height(rng), r.friction = mu(rng);
    sweep_tilts(r);
  }
}

TEST_CASE("forces that span the plane by k kAngle either way leave no region, with every method", "[tolerance]") {
  // The top edge turned by gamma = 1e-3 and mu = tan((gamma + eps) / 2):
  // the bottom cone [-a, a] and the top one [gamma - a, gamma + a] about the
  // vertical leave the segment between the contacts a window of directions
  // of width eps = 2a - gamma, so regions of at most H eps (1 + mu^2) / 2
  // (the window in offsets, halved between the two fingers): 1e-12 L here,
  // far below kRegion * L, and no force set spans the plane for eps < 0.
  Rng rng(2613);
  for (int c = 0; c <= cases(6); ++c) {
    const Rectangle frame = framed(rng, c, {});
    for (double k : signed_grid()) {
      Rectangle r = frame;
      r.tilt = 1e-3;
      const double eps = k * tol::kAngle;
      r.friction = std::tan((r.tilt + eps) / 2);
      const double window = eps > 0 ? r.height * eps * (1 + r.friction * r.friction) / 2 : 0.0;
      check_methods(r.problem(), {window, window});
    }
  }
}

namespace {

Vec2 unit_at(double angle) { return {std::cos(angle), std::sin(angle)}; }

GraspModel model_of(const std::vector<Vec2>& forces) {
  GraspModel m;
  for (const Vec2& f : forces) {
    Primitive p;
    p.force = f;
    m.primitives.push_back(p);
  }
  m.finger_count = 1;
  return m;
}

std::string angles_text(double theta, double eta, double other) {
  std::ostringstream out;
  out.precision(17);
  out << "a at " << theta << " rad, b at a + pi + " << eta << ", c at " << other;
  return out.str();
}

}  // namespace

TEST_CASE("two nearly antiparallel forces are a dependent pair or inside a triple, never both nor neither",
          "[tolerance]") {
  // a at theta, b at theta + pi + eta, c where {a, b, c} is positively
  // dependent when the pair is not: inside the arc from a to b that is wider
  // than pi. The triple's weight on c is sin(eta), the pair's sine: one
  // number under one test decides both, in every order of the forces.
  Rng rng(2614);
  std::uniform_real_distribution<double> angle(-kPi, kPi), spread(-kPi / 4, kPi / 4);
  for (int c = 0; c < cases(1000); ++c)
    for (double k : signed_grid()) {
      const double theta = angle(rng), eta = k * tol::kAngle;
      const double other = theta + kPi / 2 + (eta < 0 ? kPi : 0) + spread(rng);
      const Vec2 a = unit_at(theta), b = unit_at(theta + kPi + eta), x = unit_at(other);
      INFO(angles_text(theta, eta, other));
      const bool pair = !dependence_weights({a, b}).empty();
      CHECK(pair == !dependence_weights({b, a}).empty());
      for (const std::vector<Vec2>& triple : {std::vector<Vec2>{a, b, x}, {b, x, a}, {x, a, b}, {a, x, b}, {b, a, x}})
        CHECK(pair == dependence_weights(triple).empty());
      if (std::abs(k) < 1) CHECK(pair);
      if (std::abs(k) > 1) CHECK_FALSE(pair);
    }
}

TEST_CASE("four forces span the plane exactly when they make a convex FC-subspace, at k kAngle either way",
          "[tolerance]") {
  // a at theta, b at theta + pi - eps, c and d in the other arc (pi + eps
  // wide): the empty arc from a to b is the largest gap, so the forces span
  // the plane for eps > 0; then {a, b, c} and {a, b, d} are the two
  // dependent sets (each with weight sin(eps) on c or d), and within kAngle
  // the antiparallel pair {a, b} is the only one. forces_span_plane (the
  // pipeline's and global's test) and the dependent sets (Algorithm 1's)
  // must say the same.
  Rng rng(2615);
  std::uniform_real_distribution<double> angle(-kPi, kPi), part(0.2, 0.45);
  for (int c = 0; c < cases(1000); ++c)
    for (double k : signed_grid()) {
      const double theta = angle(rng), eps = k * tol::kAngle, b = theta + kPi - eps, rest = kPi + eps;
      const double c1 = b + part(rng) * rest, c2 = b + (1 - part(rng)) * rest;
      const std::array<Vec2, 4> forces{unit_at(theta), unit_at(b), unit_at(c1), unit_at(c2)};
      INFO(angles_text(theta, -eps, c1) << ", d at " << c2);
      const Closure span = forces_span_plane(model_of({forces.begin(), forces.end()}));
      CHECK((span == Closure::fc) == directional_ranges(forces).has_value());
      if (k > 1) CHECK(span == Closure::fc);
      if (std::abs(k) < 1) CHECK(span == Closure::critical);
      if (k < -1) CHECK(span == Closure::not_fc);
    }
}

// ---------------------------------------------------------------------------
// Lengths and margins.

TEST_CASE("friction so small that every margin is k kMargin L gives regions exactly above kRegion L", "[tolerance]") {
  // mu = k kRegion L / H: the closed form mu H is k kRegion L, and the
  // largest margin of any grasp (the torque of the pair of cone edges at
  // x_a = x_b) is of order mu H cos(phi) / 2, so kMargin L is crossed too.
  Rng rng(2616);
  for (int c = 0; c <= cases(6); ++c) {
    const Rectangle frame = framed(rng, c, {});
    for (double k : kGrid) {
      Rectangle r = frame;
      const double L = problem_of(r.problem()).length_scale();
      r.friction = k * tol::kRegion * L / r.height;
      check_methods(r.problem(), {closed_form(r), 0.0});
    }
  }
}

namespace {

// Finger 0's reach [lo, hi] on the bottom edge (arc length = x).
Rectangle with_reach(Rectangle r, double lo, double hi) {
  r.bottom_finger["reach"] = {lo, hi};
  return r;
}

}  // namespace

TEST_CASE("a reach k kRegion L long gives a region exactly above kRegion L", "[tolerance]") {
  Rng rng(2617);
  for (int c = 0; c <= cases(6); ++c) {
    const Rectangle frame = framed(rng, c, {});
    Sweep sweep;
    for (double k : kGrid) {
      Rectangle r = frame;
      const double length = k * tol::kRegion * problem_of(r.problem()).length_scale();
      r = with_reach(r, 0.3, 0.3 + length);
      const double reach = 0.3 + length - 0.3;  // what the problem holds
      check_step(sweep, length, r.problem(), {closed_form(r, reach), 0.0});
    }
    check_heuristic_steps(sweep);
  }
}

TEST_CASE("a reach ending k kConstraint L before or after the friction limit gives the shorter of the two",
          "[tolerance]") {
  // mu = 0.5, H = 1.4: friction allows 0.7; the reach [0.3, 1 + d] allows
  // 0.7 + d, d = k kConstraint L either way.
  Rng rng(2618);
  for (int c = 0; c <= cases(6); ++c) {
    const Rectangle frame = framed(rng, c, {});
    Sweep sweep;
    for (double k : signed_grid()) {
      Rectangle r = frame;
      r.friction = 0.5;
      const double hi = 1.0 + k * tol::kConstraint * problem_of(r.problem()).length_scale();
      r = with_reach(r, 0.3, hi);
      check_step(sweep, hi, r.problem(), {closed_form(r, hi - 0.3), 0.0});
    }
    check_heuristic_steps(sweep);
  }
}

TEST_CASE("a reach leaving its edge by k kClip |edge| is cut onto it up to k = 1 and refused beyond",
          "[tolerance]") {
  // The reach [-k kClip |e|, 1] (outside the edge for k > 0, inside it for
  // k < 0) holds 1 - max(0, -k kClip |e|), mu H = 1.4 allowing more.
  Rng rng(2619);
  for (int c = 0; c <= cases(6); ++c) {
    const Rectangle frame = framed(rng, c, {});
    Sweep sweep;
    for (double k : signed_grid()) {
      Rectangle r = frame;
      const double lo = -k * tol::kClip * r.width;
      r = with_reach(r, lo, 1.0);
      const json input = r.problem();
      INFO(input.dump());
      if (k > 1) {
        CHECK_THROWS_AS(problem_of(input), InputError);
        continue;
      }
      // At k = 1 the edge's length, rounded in a turned frame, decides.
      if (k == 1 && c > 0) continue;
      check_step(sweep, lo, input, {closed_form(r, 1.0 - std::max(0.0, lo)), 0.0});
    }
    check_heuristic_steps(sweep);
  }
}

TEST_CASE("a workspace disk that misses or cuts the edge's line by k kClip |edge| gives its chord", "[tolerance]") {
  // Finger 0's workspace: the disk about (1, -h) of radius R = h + k kClip
  // |e|. It cuts the bottom edge's line in the chord 2 sqrt(R^2 - h^2) for
  // R > h, the region's length (mu H = 1.4 allows more); it touches it at a
  // point (no region) for h - kClip |e| <= R <= h, and misses it below.
  Rng rng(2620);
  constexpr double h = 0.5;
  for (int c = 0; c <= cases(6); ++c) {
    const Rectangle frame = framed(rng, c, {});
    Sweep sweep;
    for (double k : signed_grid()) {
      Rectangle r = frame;
      const double radius = h + k * tol::kClip * r.width;
      const Vec2 center = r.place(1.0, -h);
      r.bottom_finger["workspace"] = {{"center", {center.x(), center.y()}}, {"radius", radius}};
      const double chord = radius > h ? 2 * std::sqrt((radius - h) * (radius + h)) : 0.0;
      // The rounding of the centre and of the edge's vertices (a few ulps of
      // their coordinates) moves h by dh, and the chord by 4 h dh / chord:
      // near tangency the square root magnifies it.
      const double dh = 8 * std::numeric_limits<double>::epsilon() * (center.norm() + r.place(r.width, 0).norm());
      const double slack = chord > 0 ? 4 * h * dh / chord : 0.0;
      check_step(sweep, radius, r.problem(), {chord, slack});
    }
    check_heuristic_steps(sweep);
  }
}
