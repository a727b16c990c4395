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
  std::vector<double> centre;
  for (const Region& r : plain.regions) centre.push_back((r.s.lo + r.s.hi) / 2);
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
    if (r.status != Status::found) continue;
    std::vector<double> c;
    for (const Region& g : r.regions) c.push_back((g.s.lo + g.s.hi) / 2);
    best = std::max(best, grasp_quality(build_grasp_model(p), torque_scale(p), c).epsilon);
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

TEST_CASE("seeded threshold sweep: certified, above a certified random search, closed on 95 %",
          "[.][sweep]") {
  // Hidden (a sweep: `fcregions_tests "[sweep]" --cases 1` runs 300
  // problems, a few minutes): 2 to 6 fingers, friction and frictionless,
  // every fourth with a distance limit or an annulus (hand_limited), the
  // rest thresholded at a fraction of the best centre epsilon.
  Rng rng(3131);
  test::SearchOptions options;
  options.starts = 4;
  int cases = 0, closed = 0;
  for (int k = 0; k < test::cases(300); ++k) {
    std::optional<Problem> p;
    if (k % 4 == 3) {
      p = hand_limited(rng, k);
    } else {
      test::RandomProblemOptions o;
      o.fingers = 2 + k % 5;
      o.friction = k % 3 == 0 ? 0.0 : 0.2 + 0.2 * (k % 4);
      o.convex = k % 5 != 4;
      Problem q = test::random_problem(rng, o);
      const Result plain = solve(q, Method::global);
      if (plain.status == Status::found) {
        std::vector<double> c;
        for (const Region& g : plain.regions) c.push_back((g.s.lo + g.s.hi) / 2);
        const double best = grasp_quality(build_grasp_model(q), torque_scale(q), c).epsilon;
        if (best > 1e-6) {
          q.min_quality = best * (0.2 + 0.2 * (k % 4));
          p = q;
        }
      }
    }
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
    if (search && search->length > 0) CHECK(global.min_length() >= search->length - same_length(*p));
    const bool ok = global.bounds && global.bounds->upper - global.min_length() <= kExactGap * global.min_length();
    closed += ok;
    if (!ok)
      WARN("open: k " << k << ", gap " << (global.bounds ? global.bounds->upper - global.min_length() : -1)
                      << ", lower " << global.min_length() << ", nodes " << global.threshold->nodes);
  }
  WARN(cases << " problems found, closed to 1e-9 relative on " << closed);
  CHECK(closed >= 0.95 * cases);
}
