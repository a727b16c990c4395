// The `optimize` method: NLopt over Algorithm 2's free choices.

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

TEST_CASE("optimize gives the same regions and details every time it runs") {
  Rng rng(5);
  for (int c = 0; c < cases(10); ++c) {
    RandomProblemOptions o;
    o.fingers = 3 + c % 3;
    o.friction = 0.4;
    o.kinematic_limits = c % 2 == 0;
    o.shared_edges = c % 3 == 0;
    Problem p = random_problem(rng, o);
    p.min_gap = o.shared_edges ? 0.05 * p.length_scale() : 0.0;  // a third, where it binds
    const Result a = solve(p, Method::optimize), b = solve(p, Method::optimize);
    INFO(describe(p, {}));
    REQUIRE(a.status == b.status);
    CHECK(details_json(a.details) == details_json(b.details));
    for (std::size_t i = 0; i < a.regions.size(); ++i) {
      CHECK(a.regions[i].s.lo == b.regions[i].s.lo);
      CHECK(a.regions[i].s.hi == b.regions[i].s.hi);
    }
  }
}

TEST_CASE("optimize reports its choices of X, Y and the step-1 points and SLSQP's result code") {
  const Result r = solve(square_opposite_fingers(2.0, 0.5), Method::optimize);
  REQUIRE(r.status == Status::found);
  const OptimizeDetails& d = std::get<OptimizeDetails>(r.details);
  REQUIRE(d.choices);
  CHECK(d.choices->x);
  CHECK_FALSE(d.choices->step1.empty());
  // Here the heuristic's best start is not optimal, so SLSQP improved it.
  REQUIRE(d.nlopt);
  REQUIRE(d.nlopt->local_run);
  const NloptRun& run = *d.nlopt->local_run;
  CHECK(run.algorithm == "LD_SLSQP");
  CHECK(run.result > 0);
  // Square of side 2 and mu = 0.5: min(mu, 1) w = 1, to within the solver's
  // accuracy (tol::kSolver L), bounded by tol::kConstraint L.
  REQUIRE(d.subspace_min_length);
  CHECK_THAT(*d.subspace_min_length, WithinAbs(1.0, tol::kConstraint * 2.0));
  // Every NLopt run is bounded: SLSQP stopped for one of its own reasons,
  // not at the evaluation or time limit (NLOPT_MAXEVAL_REACHED = 5,
  // NLOPT_MAXTIME_REACHED = 6).
  CHECK(run.result != 5);
  CHECK(run.result != 6);
}

TEST_CASE("optimize's branch and bound skips subspaces but not the best one") {
  // With many subspaces the bound prunes some; the optimum still equals lp's.
  Rng rng(8);
  RandomProblemOptions o;
  o.fingers = 6;
  o.friction = 0.5;
  int pruned = 0;
  for (int c = 0; c < cases(6); ++c) {
    o.shared_edges = c % 3 == 0;
    Problem p = random_problem(rng, o);
    p.min_gap = o.shared_edges ? 0.05 * p.length_scale() : 0.0;  // a third, where it binds
    const Result r = solve(p, Method::optimize), l = solve(p, Method::lp);
    INFO(describe(p, {}));
    REQUIRE(r.status == l.status);
    if (r.status != Status::found) continue;
    pruned += details_json(r.details).at("explored").get<int>() < details_json(r.details).at("subspaces_and_orders").get<int>();
    // Two solvers of one LP: the agreement of test_paper_methods.cpp.
    CHECK_THAT(details_json(r.details).at("subspace_min_length").get<double>(),
               WithinAbs(details_json(l.details).at("subspace_min_length").get<double>(), 1e-6 * p.length_scale()));
  }
  CHECK(pruned > 0);
}

TEST_CASE("optimize keeps the heuristic's box when it grows longer: two fingers per edge of a triangle get half an edge") {
  // Two regions on one edge of length 2 have at most half of it, 1, and
  // global certifies the halves. NLopt's best construction lies in a subspace of
  // four of the six forces and reaches 0.5 (lp's optimum); grown, it splits
  // an edge 0.53 : 1.47 (what optimize returned before it kept the
  // heuristic's box). The heuristic's construction is shorter but splits
  // every edge in the middle, and grows to the halves.
  const Problem p = triangle_two_fingers_per_edge();
  const double margin = tol::kConstraint * p.length_scale();
  const Result optimize = solve(p, Method::optimize), heuristic = solve(p, Method::heuristic),
               lp = solve(p, Method::lp), global = solve(p, Method::global);
  for (const Result* r : {&optimize, &heuristic, &lp, &global}) {
    INFO(r->method);
    REQUIRE(r->status == Status::found);
    CHECK(r->certified);
  }
  CHECK_THAT(global.min_length(), WithinAbs(1.0, margin));
  CHECK_THAT(optimize.min_length(), WithinAbs(1.0, margin));
  CHECK(optimize.min_length() >= heuristic.min_length() - margin);
  const OptimizeDetails& d = std::get<OptimizeDetails>(optimize.details);
  REQUIRE(d.nlopt_min_length);
  CHECK_THAT(*d.nlopt_min_length, WithinAbs(std::get<LpDetails>(lp.details).subspace_min_length.value(), margin));
  CHECK_THAT(*d.nlopt_min_length, WithinAbs(0.5, margin));
  // The construction described is the heuristic's, and nlopt has no local run.
  const HeuristicDetails& h = std::get<HeuristicDetails>(heuristic.details);
  CHECK(d.subspace_min_length == h.subspace_min_length);
  REQUIRE(d.nlopt);
  CHECK_FALSE(d.nlopt->local_run);
}
