// Issue 31: global's threshold stage closes its bracket (docs/quality.md
// section 7.4). The outside sweep's four findings, on its own input and on
// seeded problems with a threshold and a distance limit or an annulus:
// global is never `none` where another method finds regions, never below
// another method, the same at every scale from 1e-3 to 1e3; optimize is
// never `none` where a method finds regions.

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "base/tolerance.hpp"
#include "closure/closure_model.hpp"
#include "fcregions/solve.hpp"
#include "geometry/kinematics.hpp"
#include "pipeline/threshold_exact.hpp"
#include "pipeline/threshold_search.hpp"
#include "quality/quality_frame.hpp"
#include "quality/quality.hpp"
#include "support/independent_search.hpp"
#include "support/random_problems.hpp"
#include "support/transforms.hpp"

using namespace fcregions;
using test::Rng;

namespace {

// The sweep's input (issue 31): global answered none, every other method
// found regions (heuristic 0.3083, optimize 0.4215, lp 0.3011).
Problem issue_problem() {
  return parse_problem_text(R"({"polygon": [[9.39003199, 3.43908407], [-4.97784086, 8.67300988],
    [-9.65666945, -2.59783279], [-4.59142572, -8.88362594], [-2.50999919, -9.67987108],
    [-2.09984892, -9.77704631], [8.77636373, -4.79327025]], "friction": 0.2,
    "fingers": [{"edge": 5}, {"edge": 0}, {"edge": 4}, {"edge": 1}],
    "distances": [{"fingers": [1, 3], "max": 13.822237970845768}], "min_quality": 0.08521938884544171})",
                            "issue-31");
}

// The centre grasp of a result's regions, and its epsilon on p.
std::vector<double> centres(const Result& r) {
  std::vector<double> c;
  for (const Region& g : r.regions) c.push_back((g.s.lo + g.s.hi) / 2);
  return c;
}
double centre_epsilon(const Problem& p, const Result& r) {
  return grasp_quality(build_grasp_model(p), torque_scale(p), centres(r)).epsilon;
}

// Random problem k with a hand limit that binds somewhere and a threshold
// some grasp reaches: a distance maximum between fingers 0 and 1 (k even)
// a little above their distance at the centre of global's force-closure
// box, or (k odd) finger 0's workspace an annulus whose hole takes the
// middle third of its edge; q a fraction of the best epsilon of the
// centres of every method's box. Nothing when no method finds a box.
std::optional<Problem> hand_limited(Rng& rng, int k) {
  test::RandomProblemOptions options;
  options.fingers = 3 + k % 2;
  options.friction = k % 3 == 0 ? 0.0 : 0.3 + 0.2 * (k % 4);
  options.convex = k % 5 != 4;
  Problem p = test::random_problem(rng, options);
  const Result plain = solve(p, Method::global);
  if (plain.status != Status::found) return std::nullopt;
  const std::vector<double> centre = centres(plain);
  const Edge& e0 = p.polygon.edge(p.fingers[0].edge);
  if (k % 2 == 0) {
    const Edge& e1 = p.polygon.edge(p.fingers[1].edge);
    const double d = (e0.point_at(centre[0]) - e1.point_at(centre[1])).norm();
    p.distances.push_back({0, 1, std::nullopt, d + 0.02 * p.length_scale()});
  } else {
    const Vec2 mid = e0.point_at(e0.length / 2);
    p.fingers[0].workspace = Disk{mid, 4 * p.length_scale(), e0.length / 6};
  }
  double best = 0;
  for (Method m : kAllMethods) {
    const Result r = solve(p, m);
    if (r.status == Status::found) best = std::max(best, centre_epsilon(p, r));
  }
  if (!(best > 1e-6)) return std::nullopt;
  p.min_quality = best * (0.3 + 0.15 * (k % 4));
  return p;
}

// Lengths that agree up to the resolution of every length check.
double same_length(const Problem& p) { return tol::kConstraint * p.length_scale(); }

// The four findings on one problem (`scales`: also solve it scaled).
void check_findings(const Problem& p, bool scales, int& closed) {
  INFO(problem_text(p));
  const Result global = solve(p, Method::global);
  bool any = global.status == Status::found;
  for (Method m : {Method::heuristic, Method::optimize, Method::lp}) {
    const Result r = solve(p, m);
    CAPTURE(to_string(m));
    if (r.status != Status::found) continue;
    any = true;
    REQUIRE(global.status == Status::found);
    CHECK(global.min_length() >= r.min_length() - same_length(p));
  }
  if (any) CHECK(solve(p, Method::optimize).status == Status::found);
  if (global.status != Status::found) return;
  CHECK(global.certified);
  REQUIRE(global.bounds);
  REQUIRE(global.threshold);
  const bool optimal = global.threshold->made == ThresholdRegions::Made::optimal;
  closed += optimal;
  if (optimal) CHECK(global.bounds->upper - global.min_length() <= kExactGap * global.min_length());
  if (!scales) return;
  for (const double s : {1e-3, 0.1, 10.0, 1e3}) {
    CAPTURE(s);
    test::Similarity t;
    t.scale = s;
    const Result scaled = solve(test::transformed(p, t), Method::global);
    REQUIRE(scaled.status == Status::found);
    // Each closed answer is within kExactGap of the optimum, so two are
    // within it of each other.
    if (optimal && scaled.threshold->made == ThresholdRegions::Made::optimal)
      CHECK(std::abs(scaled.min_length() / s - global.min_length()) <= kExactGap * global.min_length());
    CHECK(scaled.min_length() / s <= global.bounds->upper * (1 + kExactGap));
    CHECK(global.min_length() <= scaled.bounds->upper / s * (1 + kExactGap));
  }
}

}  // namespace

TEST_CASE("issue 31's input: global finds the optimum, at every scale", "[quality][exact]") {
  const Problem p = issue_problem();
  int closed = 0;
  check_findings(p, true, closed);
  CHECK(closed == 1);
  // Edge 4 is 0.4215 long and optimize fills it: that is the optimum.
  const Result global = solve(p, Method::global);
  CHECK(std::abs(global.min_length() - p.polygon.edge(4).length) <= same_length(p));
}

TEST_CASE("a start on a distance limit and outside it without the slack is not the answer of global", "[quality][exact]") {
  // The sweep's findings at --cases 10 (k 46): the force-closure box sits
  // on the distance limit, q does not bind at its corners, so its shrunk
  // box is itself, outside the limit without the checker's slack, and it
  // tied with a start inside it: global answered none.
  const Problem p = parse_problem_text(
      R"({"center_of_mass": [-0.008987253490573638, -0.08213612495000994],
    "distances": [{"fingers": [0, 1], "max": 2.3362468827809724}], "fingers": [{"edge": 2}, {"edge": 6}, {"edge": 5}],
    "friction": 0.7, "min_gap": 0.13631038239317356, "min_quality": 0.23730651176018697,
    "polygon": [[1.2421245226300799, 0.188988769057596], [0.22065981687842817, 1.0634397488896918],
    [-0.961328198916678, 0.6994422651839816], [-1.2533832352833068, -0.12297621066532122],
    [-0.4856549660630645, -0.9968523306599072], [0.2678117837434133, -1.0554724534847915],
    [1.0611537678725522, -0.5841546846547591]]})",
      "distance-limit-start");
  int closed = 0;
  check_findings(p, false, closed);
  const Result global = solve(p, Method::global);
  REQUIRE(global.status == Status::found);
  CHECK(global.certified);
}

TEST_CASE("global and optimize under a threshold and a hand limit: the sweep's findings", "[quality][exact]") {
  Rng rng(3101);
  int cases = 0, closed = 0;
  for (int k = 0; k < test::cases(8); ++k) {
    const std::optional<Problem> p = hand_limited(rng, k);
    if (!p) continue;
    ++cases;
    check_findings(*p, k < test::cases(2), closed);
  }
  WARN(cases << " problems, global's bracket closed on " << closed);
  CHECK(cases >= test::cases(8) / 2);
}

namespace {

// The seeded threshold sweep's problem k (Rng(3131) drawn in order): 2 to 6
// fingers, friction and frictionless, every fourth with a distance limit
// or an annulus (hand_limited), the rest thresholded at a fraction of the
// best centre epsilon; nothing when global finds no force closure.
std::optional<Problem> sweep_problem(Rng& rng, int k) {
  if (k % 4 == 3) return hand_limited(rng, k);
  test::RandomProblemOptions o;
  o.fingers = 2 + k % 5;
  o.friction = k % 3 == 0 ? 0.0 : 0.2 + 0.2 * (k % 4);
  o.convex = k % 5 != 4;
  Problem q = test::random_problem(rng, o);
  const Result plain = solve(q, Method::global);
  if (plain.status != Status::found) return std::nullopt;
  const double best = centre_epsilon(q, plain);
  if (!(best > 1e-6)) return std::nullopt;
  q.min_quality = best * (0.2 + 0.2 * (k % 4));
  return q;
}

// The sweep's must-shows on its first `count` problems: every result of
// global certified (box_quality >= q and 1 000 sampled grasps), never
// below a certified random search (4 starts), nor its proven bound, and, when `share` (the whole
// sample was run: a share of a few problems says nothing), the bracket
// closed to kExactGap relative on at least 95 % of the found results; the
// open ones are listed (k, gap, lower, nodes).
void sweep(int count, bool share) {
  Rng rng(3131);
  test::SearchOptions options;
  options.starts = 4;
  int cases = 0, closed = 0;
  for (int k = 0; k < count; ++k) {
    const std::optional<Problem> p = sweep_problem(rng, k);
    if (!p) continue;
    INFO(problem_text(*p));
    const Result global = solve(*p, Method::global);
    if (global.status != Status::found) continue;
    ++cases;
    const double q = *p->min_quality;
    const ClosureModel closure(build_grasp_model(*p));
    const std::vector<Interval> box = box_of(global.regions);
    CHECK(global.certified);
    CHECK(box_quality(closure, torque_scale(*p), box).epsilon >= q);
    std::uniform_real_distribution<double> unit(0, 1);
    for (int g = 0; g < 1000; ++g) {
      std::vector<double> t;
      for (const Interval& s : box) t.push_back(s.lo + unit(rng) * s.length());
      CHECK(grasp_quality(closure.model(), torque_scale(*p), t).epsilon >= q - tol::kHullPlane);
    }
    const std::optional<test::CertifiedBox> search = test::certified_search(*p, rng, options);
    if (search && search->length > 0) {
      CHECK(global.min_length() >= search->length - same_length(*p));
      // The proven bound is not below a box that keeps q either.
      if (global.bounds) CHECK(global.bounds->upper >= search->length - same_length(*p));
    }
    const bool ok = global.bounds && global.bounds->upper - global.min_length() <= kExactGap * global.min_length();
    closed += ok;
    if (!ok)
      WARN("open: k " << k << ", gap " << (global.bounds ? global.bounds->upper - global.min_length() : -1)
                      << ", lower " << global.min_length() << ", nodes " << global.threshold->nodes);
  }
  WARN(cases << " problems found, closed to 1e-9 relative on " << closed);
  CHECK(cases >= count / 2);
  if (share) CHECK(closed >= 0.95 * cases);
}

}  // namespace

TEST_CASE("seeded threshold sweep on its first 60 problems: certified and above a certified random search and closed on 95 %",
          "[quality][exact]") {
  // About 7 s (measured: 50 found, 48 closed, k 12 and 27 open at the
  // 4 000-node budget). The sanitizer stage's tenth runs the first 15
  // (test::sample_cases) for the certificates and the search, not the share:
  // k 3, open, is among them (4 found of the first 6, 3 closed).
  const int count = test::sample_cases(60);
  sweep(count, count >= 60);
}

TEST_CASE("seeded threshold sweep: certified, above a certified random search, closed on 95 %",
          "[.][sweep]") {
  // Hidden (a sweep: `fcregions_tests "[sweep]" --cases 1` runs 300
  // problems, about a minute; bench/RESULTS.md has its numbers).
  const int count = test::cases(300);
  sweep(count, count >= 60);
}

// Issue 31's third closed form: two friction fingers facing each other
// across a rectangle of width W (between the fingers) and height G, the
// centre of mass moved off the middle by e along the line between them, a
// torque scale rho of the test's choosing. Unlike the square of
// test_quality_regions.cpp the two lever arms differ, K1 = (W/2 - e) / rho
// (right finger) and K2 = (W/2 + e) / rho (left), and the region length is
// capped by G instead of the width.
//
// Derivation (c = cos phi, s = sin phi, mu = tan phi, Y = y / rho). The
// right finger at (W/2, y) pushes along (-c, +-s) with torque
// (W/2 - e)(+-s) + c y, the left one at (-W/2, y') along (c, +-s) with
// torque -(W/2 + e)(+-s) - c y'; scaled by rho the four wrenches are
//   R+- = (-c, +-s, +-s K1 + c Y),  L+- = (c, +-s, -+s K2 - c Y').
// At Y = Y' = 0 they span a tetrahedron. Its facet through R+, R-, L+ has
// the normal (R+ - R-) x (L+ - R+) ~ (0, 1, K1) x (2c, 0, -s (K1 + K2))
// = (-s (K1 + K2), 2 c K1, -2 c), and n . R+ = n . R- = n . L+ = c s (K1 + K2);
// the reflection (x, y, tau) -> (x, -y, -tau), which swaps R+ with R- and
// L+ with L-, gives the facet through R+, R-, L- with tau component +2 c.
// The facets through L+, L-, R+- are the same with K1 and K2 swapped. So
// each hemisphere (tau > 0, tau < 0) has one facet with norm
//   N_i = sqrt(s^2 (K1 + K2)^2 + 4 c^2 (1 + K_i^2)), i = 1, 2,
// both at offset c s (K1 + K2) and both with |n_tau| = 2 c. (At e = 0,
// K1 = K2 = K, the distance c s (K1 + K2) / N is the square's
// c s K / sqrt(K^2 + c^2).) The equator (forces alone) gives min(s, c),
// which is above every facet's distance: c s (K1 + K2) / N <= c and
// <= s (K1 + K2) / (2 K_max) <= s.
// The box of regions y in [-h, h] on both fingers: its low corner (R at
// -h, L at +h) has every torque moved by -c H (H = h / rho), which moves
// the two up-facets' planes towards the origin by 2 c^2 H / N_i; the high
// corner does the same to the down-facets (the reflection). With the
// box's quality min(eps+(low), eps-(high)) (docs/quality.md section 7):
//   eps(h) = c (s (K1 + K2) - 2 c H) / N,   N = N_i of K_max = max(K1, K2),
// and eps(h) >= q iff
//   2 h <= z(q) = rho (s (K1 + K2) - q N / c) / c,   K1 + K2 = W / rho,
// capped by the edge's length G. The threshold's optimum is min(G, z(q)):
// at the cap no region is longer than its edge; below it, the centred box
// (the problem is symmetric under y -> -y, which maps the low corner to the
// high one). That the centred box is the best of all boxes is not derived
// here: global's closed bracket proves it for e = 0 (any rho, W != G, the
// cap); for e != 0 global finds the centred box's length but its bracket
// stays open (the test below).
double lever_quality(double W, double e, double rho, double mu, double h) {
  const double c = 1 / std::hypot(1.0, mu), s = mu * c, K1 = (W / 2 - e) / rho, K2 = (W / 2 + e) / rho;
  const double N = std::hypot(s * (K1 + K2), 2 * c * std::hypot(1.0, std::max(K1, K2)));
  return c * (s * (K1 + K2) - 2 * c * h / rho) / N;
}

// The optimum under q: min(G, z(q)) above.
double lever_optimum(double W, double G, double e, double rho, double mu, double q) {
  const double c = 1 / std::hypot(1.0, mu), s = mu * c, K1 = (W / 2 - e) / rho, K2 = (W / 2 + e) / rho;
  const double N = std::hypot(s * (K1 + K2), 2 * c * std::hypot(1.0, std::max(K1, K2)));
  return std::min(G, rho * (s * (K1 + K2) - q * N / c) / c);
}

// The rectangle of width W, height G, centre of mass at (e, 0), torque
// scale rho and friction mu, with a finger on each vertical edge (right:
// s = y + G/2, left: s = G/2 - y).
Problem levers(double W, double G, double e, double rho, double mu) {
  const double a = W / 2, b = G / 2;
  Finger right, left;
  right.edge = 1;
  left.edge = 3;
  return Problem{"levers", Polygon({{-a, -b}, {a, -b}, {a, b}, {-a, b}}), Vec2(e, 0), mu, {right, left}, 0.0, rho};
}

// Regions y in [-h, h] on both fingers of levers(W, G, ...).
std::vector<Interval> centred_box(double G, double h) { return {{G / 2 - h, G / 2 + h}, {G / 2 - h, G / 2 + h}}; }

TEST_CASE("global under a threshold reaches the closed form of two facing fingers on a rectangle with any lever arms",
          "[quality][exact]") {
  struct Case {
    double W, G, e, rho, mu;
  };
  // Tall and flat rectangles, the centre of mass to the right or the left,
  // rho below and above the half width; mu < 1 and > 1. At fraction 0.4
  // the second one's z(q) = 1.8 is capped by its edge, G = 1.
  const Case cases[] = {{2.0, 3.0, 0.3, 0.7, 0.5}, {2.0, 1.0, -0.25, 1.6, 1.5}, {1.0, 2.5, 0.1, 0.4, 1.2},
                        {3.0, 1.2, -0.6, 2.5, 0.3}};
  const double fractions[] = {0.8, 0.4};  // q, of the midpoint grasp's epsilon
  for (const Case& k : cases) {
    CAPTURE(k.W, k.G, k.e, k.rho, k.mu);
    // The box quality's closed form, unequal arms, wherever the box is FC.
    const Problem lever = levers(k.W, k.G, k.e, k.rho, k.mu);
    const ClosureModel closure(build_grasp_model(lever));
    for (const double h : {0.0, 0.1 * k.G, 0.3 * k.G})
      if (lever_quality(k.W, k.e, k.rho, k.mu, h) > 0) {
        CAPTURE(h);
        CHECK(std::abs(box_quality(closure, k.rho, centred_box(k.G, h)).epsilon -
                       lever_quality(k.W, k.e, k.rho, k.mu, h)) <= 1e-14);
      }
    // The optimum under q, closed, with equal arms (e = 0: the exact stage
    // does not close unequal ones, below).
    Problem p = levers(k.W, k.G, 0.0, k.rho, k.mu);
    for (int f = 0; f < std::min(2, test::cases(2)); ++f) {
      const double q = fractions[f] * lever_quality(k.W, 0.0, k.rho, k.mu, 0);
      const double z = lever_optimum(k.W, k.G, 0.0, k.rho, k.mu, q);
      CAPTURE(q, z);
      p.min_quality = q;
      const Result r = solve(p, Method::global);
      REQUIRE(r.status == Status::found);
      REQUIRE(r.threshold);
      CHECK(r.threshold->made == ThresholdRegions::Made::optimal);
      REQUIRE(r.bounds);
      CHECK(std::abs(r.min_length() - z) <= kExactGap * z);
      CHECK(std::abs(r.bounds->upper - z) <= kExactGap * z);
    }
  }
  // Unequal arms: global's box is the closed form's, and its proven bound
  // is above it, but the bracket stays open (measured: the 2 000-node
  // budget, upper - z = 2.5e-6 here, 1.2e-5 relative; with e = 0 the same
  // rectangle closes in 33 nodes). One solve, 0.35 s (the whole node
  // budget, several seconds under the sanitizers): not in the sanitizer
  // stage's tenth of the cases.
  if (test::cases(10) < 10) return;
  const Case& k = cases[0];
  Problem p = levers(k.W, k.G, k.e, k.rho, k.mu);
  p.min_quality = fractions[0] * lever_quality(k.W, k.e, k.rho, k.mu, 0);
  const double z = lever_optimum(k.W, k.G, k.e, k.rho, k.mu, *p.min_quality);
  const Result r = solve(p, Method::global);
  REQUIRE(r.status == Status::found);
  REQUIRE(r.bounds);
  CHECK(std::abs(r.min_length() - z) <= kExactGap * z);
  CHECK(r.bounds->upper >= z * (1 - kExactGap));
  WARN("unequal arms: lower - z = " << r.min_length() - z << ", upper - z = " << r.bounds->upper - z);
}

// The exact stage on its own (pipeline/threshold_exact.hpp), started with no
// incumbent and no bound known before: its branch and bound alone must find
// the closed form of two facing fingers with centred mass (e = 0, where the
// centred box is optimal: global's closed bracket above) and close on it.
// Through `solve` the stage starts from the other stages' box, which hides
// a bound that prunes too much; here nothing does.
TEST_CASE("the exact threshold stage alone, from no incumbent, closes on two facing fingers' closed form",
          "[quality][exact]") {
  struct Case {
    double W, G, rho, mu;
  };
  const Case cases[] = {{2.0, 3.0, 0.7, 0.5}, {2.0, 1.0, 1.6, 1.5}, {1.0, 2.5, 0.4, 1.2}, {3.0, 1.2, 2.5, 0.3}};
  for (const Case& k : cases)
    for (const double fraction : {0.8, 0.4}) {
      const double q = fraction * lever_quality(k.W, 0.0, k.rho, k.mu, 0.0);
      const double z = lever_optimum(k.W, k.G, 0.0, k.rho, k.mu, q);
      const Problem p = levers(k.W, k.G, 0.0, k.rho, k.mu);
      const ClosureModel closure(build_grasp_model(p));
      const QualityFrame frame(closure, k.rho, q, {{0.0, k.G}, {0.0, k.G}});
      const ThresholdSearch search(p, frame);
      const ExactThreshold exact = exact_threshold(search, std::nullopt);
      CAPTURE(k.W, k.G, k.rho, k.mu, q, z, exact.lower, exact.upper, exact.nodes);
      CHECK(exact.closed);
      REQUIRE(exact.box);
      CHECK(std::abs(exact.lower - z) <= kExactGap * z);
      CHECK(exact.upper >= z * (1 - kExactGap));
    }
}
