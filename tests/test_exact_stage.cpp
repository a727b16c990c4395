// The exact threshold stage (pipeline/threshold_exact.hpp) on its own, from
// no incumbent and no bound known before: its box keeps q and every
// constraint, its proven bound is never below regions another method found
// under the threshold (optimize's, certified by solve), and a closed
// bracket is no shorter than them, on the pinwheel's closed form and on
// seeded problems of every kind of constraint the stage bounds (friction,
// frictionless, distance limits, annuli, reach, fingers sharing an edge,
// clockwise polygons, other scales). Through `solve` the stage starts from
// the other stages' box, which hides a bound that prunes too much: the
// bracket then closes on that box, right or wrong.

#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <limits>

#include "base/tolerance.hpp"
#include "closure/closure_model.hpp"
#include "constraints/constraints.hpp"
#include "fcregions/solve.hpp"
#include "methods/method.hpp"
#include "pipeline/threshold_exact.hpp"
#include "pipeline/threshold_search.hpp"
#include "quality/quality.hpp"
#include "quality/quality_frame.hpp"
#include "support/closed_forms.hpp"
#include "support/random_problems.hpp"
#include "support/transforms.hpp"

using namespace fcregions;
using test::Rng;

namespace {

// Nodes for the seeded problems: the bound is proven at any budget, and
// most of them close within it (the counts below).
constexpr std::size_t kBudget = 1000;

// The stage alone on p (its min_quality set), as solve would set it up.
ExactThreshold exact_alone(const Problem& p, std::size_t budget = kExactNodes) {
  std::vector<Interval> allowed;
  for (std::size_t i = 0; i < p.fingers.size(); ++i) allowed.push_back(p.allowed(i).value());
  const ClosureModel closure(build_grasp_model(p));
  const QualityFrame frame(closure, torque_scale(p), *p.min_quality, allowed);
  const ThresholdSearch search(p, frame);
  return exact_threshold(search, std::nullopt, std::numeric_limits<double>::infinity(), budget);
}

// Lengths that agree up to the slack of every length check.
double same_length(const Problem& p) { return tol::kConstraint * p.length_scale(); }

// The stage's box keeps q (box_quality and its corner grasps' epsilon) and
// every constraint, its length the reported lower end.
void check_box(const Problem& p, const ExactThreshold& e) {
  if (!e.box) return;
  const ClosureModel closure(build_grasp_model(p));
  const double q = *p.min_quality;
  CHECK(box_quality(closure, torque_scale(p), *e.box).epsilon >= q);
  std::vector<double> low, high;
  for (const Interval& s : *e.box) low.push_back(s.lo), high.push_back(s.hi);
  CHECK(grasp_quality(closure.model(), torque_scale(p), low).epsilon >= q * (1 - 1e-12));
  CHECK(grasp_quality(closure.model(), torque_scale(p), high).epsilon >= q * (1 - 1e-12));
  const std::optional<std::string> outside = constraint_violation(p, *e.box);
  CHECK(!outside);
  // The box is [a, a + z] with e.lower = z: equal up to the rounding of
  // a + z - a, a few ulps of arc lengths (edges are at most 2 L long).
  CHECK(std::abs(min_length(*e.box) - e.lower) <= 2e-15 * p.length_scale());
}

struct Counts {
  int problems = 0, found = 0, closed = 0;
};

// p against optimize under its threshold: optimize's regions keep q
// within the constraints (solve certifies them), so no proven bound is
// below them, and a closed bracket's box is no shorter.
void check_against_optimize(const Problem& p, Counts& counts) {
  INFO(problem_text(p));
  const Result other = solve(p, Method::optimize);
  if (other.status != Status::found) return;
  ++counts.problems;
  const ExactThreshold e = exact_alone(p, kBudget);
  CAPTURE(other.min_length(), e.lower, e.upper, e.closed, e.nodes);
  check_box(p, e);
  CHECK(e.upper >= e.lower);
  CHECK(e.upper >= other.min_length() - same_length(p));
  counts.found += e.box.has_value();
  counts.closed += e.closed;
  if (e.closed) CHECK(e.lower >= other.min_length() - same_length(p) - kExactGap * e.lower);
}

// p with a threshold some grasp reaches (k picks the fraction).
std::optional<Problem> thresholded(const Problem& p, int k) {
  return test::with_reachable_threshold(p, 0.3 + 0.15 * (k % 4));
}

// `count` seeded problems of one kind (`make`), each thresholded and
// checked; every kind has problems to check, the stage finds a box on each
// and closes on some (under distance limits on 3 of 12 within kBudget,
// elsewhere on most: the warning says).
void sweep(std::uint64_t seed, int count, const std::function<std::optional<Problem>(Rng&, int)>& make) {
  Rng rng(seed);
  Counts counts;
  const int n = test::sample_cases(count);
  for (int k = 0; k < n; ++k)
    if (const std::optional<Problem> p = make(rng, k)) check_against_optimize(*p, counts);
  WARN(counts.problems << " of " << n << " problems with regions under q; the stage alone found a box on "
                       << counts.found << ", closed on " << counts.closed);
  // A share of a reduced sample (the sanitizer stage's four) says nothing:
  // nor that none of its two or three closes, where a quarter do (under a
  // distance limit; which problems are drawn follows global's force-closure
  // boxes, and a tie broken otherwise draws others).
  CHECK(counts.problems >= (n == count ? n / 2 : 1));
  CHECK(counts.found == counts.problems);
  if (n == count) CHECK(counts.closed >= 1);
}

// A random problem of `fingers` fingers (friction mu, 0: frictionless).
Problem plain_problem(Rng& rng, std::size_t fingers, double mu) {
  test::RandomProblemOptions options;
  options.fingers = fingers;
  options.friction = mu;
  return test::random_problem(rng, options);
}

// The distance between the centres of global's force-closure regions of
// fingers 0 and 1 of p (nothing when it finds none).
std::optional<double> centre_distance(const Problem& p) {
  const Result r = solve(p, Method::global);
  if (r.status != Status::found) return std::nullopt;
  const Edge &e0 = p.polygon.edge(p.fingers[0].edge), &e1 = p.polygon.edge(p.fingers[1].edge);
  auto mid = [](const Interval& s) { return (s.lo + s.hi) / 2; };
  return (e0.point_at(mid(r.regions[0].s)) - e1.point_at(mid(r.regions[1].s))).norm();
}

}  // namespace

// The pinwheel (frictionless, four fingers): the symmetric regions of
// length 1 - a0, a0 = q sqrt(2 + (a0 + 1)^2), are the optimum
// (support/closed_forms.hpp, docs/quality.md section 7.3).
TEST_CASE("the exact stage alone closes on the pinwheel's closed form", "[quality][exact]") {
  Problem p = test::square_pinwheel();
  for (const double q : {0.02, 0.1, 0.3}) {
    p.min_quality = q;
    const double z = test::pinwheel_length(q);
    const ExactThreshold e = exact_alone(p);
    CAPTURE(q, z, e.lower, e.upper, e.nodes);
    CHECK(e.closed);
    REQUIRE(e.box);
    check_box(p, e);
    CHECK(std::abs(e.lower - z) <= kExactGap * z);
    CHECK(e.upper >= z * (1 - kExactGap));
  }
}

TEST_CASE("the exact stage alone, friction fingers: bound above optimize's regions, box keeps q", "[quality][exact]") {
  sweep(3101, 16, [](Rng& rng, int k) {
    return thresholded(plain_problem(rng, 2 + k % 3, 0.2 + 0.15 * (k % 5)), k);
  });
}

TEST_CASE("the exact stage alone, frictionless fingers: bound above optimize's regions, box keeps q",
          "[quality][exact]") {
  sweep(3102, 16, [](Rng& rng, int k) { return thresholded(plain_problem(rng, 4 + k % 2, 0.0), k); });
}

// A distance maximum between fingers 0 and 1 a little above their distance
// at global's force-closure centres, so that it binds somewhere.
TEST_CASE("the exact stage alone under a distance maximum: bound above optimize's regions, box keeps q",
          "[quality][exact]") {
  sweep(3103, 16, [](Rng& rng, int k) -> std::optional<Problem> {
    Problem p = plain_problem(rng, 3 + k % 2, k % 3 == 0 ? 0.0 : 0.4);
    const std::optional<double> d = centre_distance(p);
    if (!d) return std::nullopt;
    p.distances.push_back({0, 1, std::nullopt, *d + 0.02 * p.length_scale()});
    return thresholded(p, k);
  });
}

// Finger 0's workspace an annulus whose hole takes the middle third of its
// edge: its allowed set two pieces.
TEST_CASE("the exact stage alone with an annulus workspace: bound above optimize's regions, box keeps q",
          "[quality][exact]") {
  sweep(3104, 16, [](Rng& rng, int k) -> std::optional<Problem> {
    Problem p = plain_problem(rng, 3 + k % 2, k % 3 == 0 ? 0.0 : 0.5);
    const Edge& e0 = p.polygon.edge(p.fingers[0].edge);
    p.fingers[0].workspace = Disk{e0.point_at(e0.length / 2), 4 * p.length_scale(), e0.length / 6};
    return thresholded(p, k);
  });
}

// Every finger's reach a random part of its edge (at least half of it).
TEST_CASE("the exact stage alone with reach limits: bound above optimize's regions, box keeps q",
          "[quality][exact]") {
  sweep(3105, 16, [](Rng& rng, int k) {
    Problem p = plain_problem(rng, 2 + k % 3, k % 3 == 0 ? 0.0 : 0.6);
    std::uniform_real_distribution<double> unit(0.0, 0.5);
    for (Finger& f : p.fingers) {
      const double length = p.polygon.edge(f.edge).length, a = unit(rng) * length / 2;
      f.reach = Interval{a, a + length * (0.5 + unit(rng))};
      f.reach->hi = std::min(f.reach->hi, length);
    }
    return thresholded(p, k);
  });
}

// Fingers 0 and 1 on one edge (the stage searches twins in one order).
TEST_CASE("the exact stage alone with two fingers on one edge: bound above optimize's regions, box keeps q",
          "[quality][exact]") {
  sweep(3106, 16, [](Rng& rng, int k) {
    Problem p = plain_problem(rng, 3 + k % 2, k % 3 == 0 ? 0.0 : 0.5);
    p.fingers[1].edge = p.fingers[0].edge;
    return thresholded(p, k);
  });
}

// The vertex order reversed: the frame's orientation o = -1.
TEST_CASE("the exact stage alone on clockwise polygons: bound above optimize's regions, box keeps q",
          "[quality][exact]") {
  sweep(3107, 16, [](Rng& rng, int k) {
    return thresholded(test::reversed(plain_problem(rng, 2 + k % 3, k % 3 == 0 ? 0.0 : 0.4)), k);
  });
}

// Scaled by 1e-3 and 1e3 (q is scale-free: torques are divided by rho,
// which scales too): the stage's brackets overlap the unscaled one's.
TEST_CASE("the exact stage alone at scales 1e-3 and 1e3: its brackets overlap, bound above optimize's regions",
          "[quality][exact]") {
  sweep(3108, 12, [](Rng& rng, int k) -> std::optional<Problem> {
    const std::optional<Problem> p = thresholded(plain_problem(rng, 2 + k % 3, k % 2 == 0 ? 0.0 : 0.5), k);
    if (!p) return std::nullopt;
    const ExactThreshold e = exact_alone(*p, kBudget);
    test::Similarity t;
    t.scale = k % 2 == 0 ? 1e-3 : 1e3;
    const Problem scaled = test::transformed(*p, t);
    const ExactThreshold f = exact_alone(scaled, kBudget);
    CAPTURE(problem_text(*p), t.scale, e.lower, e.upper, f.lower / t.scale, f.upper / t.scale);
    CHECK(f.lower / t.scale <= e.upper * (1 + kExactGap));
    CHECK(e.lower <= f.upper / t.scale * (1 + kExactGap));
    return scaled;
  });
}
