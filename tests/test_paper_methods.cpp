// The paper's three methods against each other on seeded random problems:
// optimize (NLopt over Algorithm 2's choices in the object plane) and lp
// (GLPK on sigma and epsilon in the contact space) find the same optimum in
// the best subspace; the heuristic never beats them; every region set is
// certified. They are compared on "subspace_min_length", the shortest region
// before growing (optimize's NLopt optimum: "nlopt_min_length" when it kept
// the heuristic's box): growing may leave the subspace and lengthen the
// shortest region of a non-optimal box, so lp's grown length may fall below
// the heuristic's; optimize keeps the heuristic's box then, and never does.

#include <catch2/catch.hpp>

#include <cmath>

#include "io/method_details_json.hpp"
#include "fcregions/solve.hpp"
#include "base/tolerance.hpp"
#include "support/closed_forms.hpp"
#include "support/random_problems.hpp"

using namespace fcregions;
using namespace fcregions::test;
using Catch::Matchers::WithinAbs;

namespace {

// Agreement demanded of two solvers of the same LP, relative to L: far
// looser than their accuracy (tol::kSolver, about 1e-11), far tighter than
// any real difference.
constexpr double kAgreement = 1e-6;

struct Family {
  const char* name;
  std::size_t min_fingers, max_fingers;
  bool friction;
  int cases;
};

double objective(const Result& r) { return details_json(r.details).at("subspace_min_length").get<double>(); }

// NLopt's optimum of the construction: optimize's objective, unless its
// regions are the heuristic's (they grew longer), which keeps NLopt's apart.
double nlopt_objective(const Result& r) {
  const nlohmann::json d = details_json(r.details);
  return d.contains("nlopt_min_length") ? d.at("nlopt_min_length").get<double>() : objective(r);
}

// Whether lp found regions.
bool check_methods_agree(const Problem& problem) {
  const Result heuristic = solve(problem, Method::heuristic);
  const Result optimize = solve(problem, Method::optimize);
  const Result lp = solve(problem, Method::lp);
  const double L = problem.length_scale();
  INFO(describe(problem, {}));
  INFO("heuristic: " << heuristic.reason << "  optimize: " << optimize.reason << "  lp: " << lp.reason);
  CHECK(optimize.status == lp.status);
  // The heuristic finds regions exactly when some subspace holds them.
  CHECK(heuristic.status == lp.status);
  for (const Result* r : {&heuristic, &optimize, &lp}) {
    INFO(r->method);
    if (r->status == Status::found) CHECK(r->certified);
    if (r->status == Status::found) CHECK(r->min_length() >= objective(*r) - tol::kConstraint * L);
  }
  if (lp.status != Status::found || optimize.status != Status::found) return false;
  CHECK_THAT(nlopt_objective(optimize), WithinAbs(objective(lp), kAgreement * L));
  if (heuristic.status == Status::found) {
    CHECK(objective(heuristic) <= nlopt_objective(optimize) + tol::kConstraint * L);
    // optimize keeps the heuristic's box when that grows longer.
    CHECK(heuristic.min_length() <= optimize.min_length() + tol::kConstraint * L);
  }
  return true;
}

// Both solvers reach the optimum to within their accuracy (tol::kSolver,
// about 1e-11 L); tol::kConstraint, the resolution of every length check,
// bounds that with two orders to spare.
void check_closed_form(const Problem& problem, double optimum) {
  const double margin = tol::kConstraint * problem.length_scale();
  for (Method m : {Method::optimize, Method::lp}) {
    const Result r = solve(problem, m);
    INFO(to_string(m) << " on " << describe(problem, {}) << ": " << r.reason);
    REQUIRE(r.status == Status::found);
    CHECK(r.certified);
    CHECK_THAT(objective(r), WithinAbs(optimum, margin));
    CHECK_THAT(r.min_length(), WithinAbs(optimum, margin));
  }
}

}  // namespace

TEST_CASE("two friction fingers on opposite edges of a square get min(mu, 1) w from optimize and lp") {
  const double w = 2.5;
  for (double mu : {0.2, 0.5, 1.0, 2.0}) check_closed_form(square_opposite_fingers(w, mu), std::min(mu, 1.0) * w);
}

TEST_CASE("the frictionless pinwheel on [-1, 1]^2 gets 1 from optimize and lp") {
  check_closed_form(square_pinwheel(), 1.0);
}

TEST_CASE("reach intervals that keep opposite fingers apart by d leave (mu w - d) / 2") {
  // Square w = 3, mu = 0.5; finger 0 (right edge, s = y) reaches y in
  // [0, 1], finger 1 (left edge, s = 3 - y) y in [1.3, 3]. Every grasp has
  // y2 > y1, so the box needs only b2 - a1 <= mu w, hence
  // l1 + l2 <= mu w - (1.3 - 1) and the optimum is 0.6.
  Problem p = square_opposite_fingers(3.0, 0.5);
  p.fingers[0].reach = Interval{0.0, 1.0};
  p.fingers[1].reach = Interval{0.0, 1.7};
  check_closed_form(p, 0.6);
}

TEST_CASE("workspace disks that keep opposite fingers apart leave the same closed form") {
  // Disks of radius 0.5 centred 0.3 and 0.2 outside the right and left
  // edges allow y1 in [0.1, 0.9] and y2 in [2 - sqrt(0.21), 2 + sqrt(0.21)].
  Problem p = square_opposite_fingers(3.0, 0.5);
  p.fingers[0].workspace = Disk{Vec2(3.3, 0.5), 0.5};
  p.fingers[1].workspace = Disk{Vec2(-0.2, 2.0), 0.5};
  check_closed_form(p, (1.5 - (2 - std::sqrt(0.21) - 0.9)) / 2);
}

TEST_CASE("two fingers sharing an edge min_gap apart split it, the facing finger keeps them FC") {
  // Fingers 0 and 2 on the right edge of length 3, 0.6 apart: at most 1.2
  // each; finger 1 facing finger 0 makes the pair FC on such regions, since
  // 1.2 < mu w = 1.5, whatever finger 2 does.
  Problem p = square_opposite_fingers(3.0, 0.5);
  p.fingers.push_back(p.fingers[0]);
  p.min_gap = 0.6;
  check_closed_form(p, 1.2);
}

TEST_CASE("two friction fingers on a 45 degree wedge with mu = 1 get 4 - 2 sqrt 2 (Fig. 5d)") {
  // sigma = 4 sqrt2 - sqrt2 s0 - s1 >= 0 at the upper ends, epsilon =
  // 4 - s0 - sqrt2 s1 <= 0 at the lower ends: with a0 = 4 - sqrt2 a1 tight,
  // z <= a1 / (1 + sqrt2), largest at a0 = 0: z = 2 sqrt2 / (1 + sqrt2).
  std::vector<Finger> f(2);
  f[1].edge = 1;
  const Problem p{"wedge", Polygon({{0, 0}, {4, 0}, {1, 3}}), Vec2(5.0 / 3, 1.0), 1.0, f, 0.0, std::nullopt};
  check_closed_form(p, 4 - 2 * std::sqrt(2.0));
}

TEST_CASE("optimize and lp agree and the heuristic never beats them on random problems") {
  const Family families[] = {
      {"friction, 2-6 fingers", 2, 6, true, 300},
      {"frictionless, 4-8 fingers", 4, 8, false, 250},
  };
  Rng rng(20240504);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int solved = 0, found = 0;
  for (const Family& family : families) {
    INFO(family.name);
    for (int c = 0; c < cases(family.cases); ++c) {
      RandomProblemOptions o;
      o.fingers = family.min_fingers + c % (family.max_fingers - family.min_fingers + 1);
      o.friction = family.friction ? 0.1 + 0.9 * unit(rng) : 0.0;
      o.convex = c % 2 == 0;
      o.kinematic_limits = c % 4 < 2;
      o.shared_edges = c % 3 == 0;
      o.min_vertices = 3;
      o.max_vertices = family.friction ? 6 : 8;
      Problem problem = random_problem(rng, o);
      // In a third, where it binds.
      problem.min_gap = o.shared_edges ? 0.05 * (0.05 + unit(rng)) * problem.length_scale() : 0.0;
      found += check_methods_agree(problem);
      ++solved;
    }
  }
  // Enough of them have regions for the comparison to mean something.
  CHECK(found >= solved / 3);
}

TEST_CASE("optimize and lp agree on problems with parallel edges and shared edges") {
  Rng rng(77);
  int found = 0;
  for (int c = 0; c < cases(80); ++c) {
    Problem problem = degenerate_problem(rng, 2 + c % 5, c % 2 == 0);
    problem.min_gap = c % 3 == 0 ? 0.05 * problem.length_scale() : 0.0;  // a third
    found += check_methods_agree(problem);
  }
  // Not vacuous: a quarter of them at least have regions.
  INFO(found << " of " << cases(80) << " have regions");
  CHECK(found >= cases(80) / 4);
}
