// The global method against computations that share none of its code: the
// closed form of the hexagon with fingers on alternate edges, and a
// certified independent search (support/independent_search.hpp: boxes of
// one length judged by the LP certificate alone). The search's boxes are
// strict lower bounds that global must reach; boxes 0.1 % longer than the
// optimum near the search's box and near global's must fail the LP
// certificate. This derives the expected values of problems/global-*.json
// (problems/README.md) and checks global's shared-edge path (the simplex)
// on random problems with fingers sharing edges and min_gap > 0.

#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "fcregions/closure.hpp"
#include "model/problem_json.hpp"
#include "fcregions/solve.hpp"
#include "base/tolerance.hpp"
#include "support/independent_search.hpp"
#include "support/random_problems.hpp"
#include "support/refuted_box.hpp"
#include "support/run_cli.hpp"
#include "support/shipped_problems.hpp"
#include "constraints/constraints.hpp"

using namespace fcregions;
using namespace fcregions::test;
using Catch::Matchers::WithinAbs;

namespace {

// How far below the expected optimum the search may stop, relative. Over
// ten seeds it stopped within 6e-7 of it on the shipped problems (the
// hexagon: 8e-9); its boxes are strictly FC, so it cannot reach the optimum,
// whose box touches critical grasps.
constexpr double kShippedReach = 1e-5;

// Every box near `near` whose regions are all at least 1.001 * z long fails
// both certificates, each with a counter-example grasp inside it that is
// not FC (support/refuted_box.hpp).
// Returns how many such boxes were drawn.
int check_longer_boxes_fail(Rng& rng, const Problem& p, const std::vector<Interval>& near, double z, int boxes) {
  const ClosureModel closure(build_grasp_model(p));
  int drawn = 0;
  for (int attempt = 0; attempt < 50 * boxes && drawn < boxes; ++attempt) {
    const std::optional<std::vector<Interval>> box = longer_box_near(rng, p, near, 1.001 * z);
    if (!box) continue;
    ++drawn;
    check_refuted(closure, *box, "a box 0.1 % longer than the optimum");
  }
  return drawn;
}

// Fingers sharing edges on purpose (at least one edge carries two or more),
// min_gap > 0 in two cases out of three (2 % to 22 % of the shortest shared
// edge), friction in every other case, kinematic limits in every fourth.
Problem shared_edge_problem(Rng& rng, int k) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (;;) {
    RandomProblemOptions o;
    o.friction = k % 2 == 1 ? 0.1 + unit(rng) : 0.0;
    o.fingers = (o.friction > 0 ? 3 : 4) + k % 2;
    o.convex = k % 3 != 0;
    o.shared_edges = true;
    o.kinematic_limits = k % 4 == 0;
    Problem p = random_problem(rng, o);
    double shortest = 0;
    for (std::size_t i = 0; i < p.fingers.size(); ++i)
      for (std::size_t j = i + 1; j < p.fingers.size(); ++j)
        if (p.fingers[i].edge == p.fingers[j].edge) {
          const double length = p.polygon.edge(p.fingers[i].edge).length;
          shortest = shortest == 0 ? length : std::min(shortest, length);
        }
    if (shortest == 0) continue;
    p.min_gap = k % 3 == 2 ? 0.0 : (0.02 + 0.2 * unit(rng)) * shortest;
    return p;
  }
}

}  // namespace

TEST_CASE("the hexagon with fingers on alternate edges has the closed-form optimum sqrt(3) * mu") {
  // problems/README.md: with apothem h = sqrt(3) / 2 and unit edges, the
  // triples of the three fingers' forces turned the same way bound all the
  // others on the whole edge cube, so z* = 2 h mu, attained by the regions
  // [1/2 - h mu, 1/2 + h mu], critical at both corners.
  const nlohmann::json j =
      read_json_file(test::source_dir() + "/problems/global-hexagon-alternate-edges.json");
  const Problem p = parse_problem(j, "");
  const double h = std::sqrt(3.0) / 2, mu = p.friction, closed = 2 * h * mu;
  CHECK_THAT(j["expected"]["global"]["min_length"].get<double>(), WithinAbs(closed, 1e-15));
  const std::vector<Interval> box(3, Interval{0.5 - h * mu, 0.5 + h * mu});
  CHECK_FALSE(constraint_violation(p, box));
  const ClosureVerdict v = certify_box(build_grasp_model(p), box);
  CHECK(v.closure == Closure::critical);
  const Result r = solve(p, Method::global);
  REQUIRE(r.status == Status::found);
  CHECK(r.certified);
  CHECK_THAT(r.min_length(), WithinAbs(closed, 1e-12 * closed));
}

TEST_CASE("a certified independent search confirms the expected optimum of every problems/global-*.json and fig5c") {
  int checked = 0;
  for (const std::string& file : shipped_problem_files()) {
    if (file.find("/global-") == std::string::npos && file.find("/fig5c-") == std::string::npos) continue;
    INFO(file);
    const nlohmann::json j = read_json_file(file);
    const Problem p = parse_problem(j, "");
    const double expected = j["expected"]["global"]["min_length"];
    Rng rng(2024);
    const std::optional<CertifiedBox> search = certified_search(p, rng);
    REQUIRE(search);
    CAPTURE(expected, search->length);
    // The search's box: within the constraints, every grasp of it FC.
    CHECK_FALSE(constraint_violation(p, search->box));
    CHECK(certify_box(build_grasp_model(p), search->box).closure == Closure::fc);
    // A strict lower bound, within kShippedReach of the expected value.
    CHECK(search->length < expected);
    CHECK(search->length >= (1 - kShippedReach) * expected);
    // Global reaches it, and reports the expected value.
    const Result r = solve(p, Method::global);
    REQUIRE(r.status == Status::found);
    CHECK(r.certified);
    CHECK(r.min_length() >= search->length);
    CHECK_THAT(r.min_length(), WithinAbs(expected, 1e-12 * expected));
    // Nothing 0.1 % longer near either box.
    CHECK(check_longer_boxes_fail(rng, p, search->box, expected, 300) == 300);
    CHECK(check_longer_boxes_fail(rng, p, box_of(r.regions), expected, 300) == 300);
    ++checked;
  }
  CHECK(checked == 4);
}

// Two of the figures' problems carry lp's and optimize's own answer as their
// expected value (their notes say so): the certified search, which uses
// none of the methods, brackets it from below, and no box 0.1 % longer near
// the search's box is independent, so on these problems the best subspace
// holds the whole FC-space's optimum and the files' values are confirmed by
// a computation that shares nothing with lp or optimize. (Not fig5c: there
// the search finds 0.966 over the whole FC-space, above the best
// subspace's 0.790, so it confirms nothing of lp's value; it confirms
// global's, above, and lp's 0.790 is the value on which GLPK and NLopt
// agree.)
TEST_CASE("a certified independent search confirms the expected optimum of problems/fig5a and fig5b") {
  for (const char* name : {"fig5a-quadrilateral.json", "fig5b-trapezoid.json"}) {
    INFO(name);
    const nlohmann::json j = read_json_file(shipped_problem(name));
    const Problem p = parse_problem(j, "");
    const double expected = j["expected"]["lp"]["min_length"];
    Rng rng(2025);
    SearchOptions options;
    options.grasps = 100;
    options.starts = 8;
    options.refined = 2;
    const std::optional<CertifiedBox> search = certified_search(p, rng, options);
    REQUIRE(search);
    CAPTURE(expected, search->length);
    CHECK(certify_box(build_grasp_model(p), search->box).closure == Closure::fc);
    CHECK(search->length < expected);
    CHECK(search->length >= (1 - kShippedReach) * expected);
    CHECK(check_longer_boxes_fail(rng, p, search->box, expected, 100) == 100);
  }
}

TEST_CASE("global reaches the certified search on random problems with fingers sharing edges and min_gap > 0") {
  Rng rng(8128);
  // The search stops short of the optimum by this much or less, relative, in
  // most cases (it can stall at a local maximum or miss an order of the
  // fingers on an edge); global must reach it in every case.
  constexpr double kReach = 1e-4;
  SearchOptions options;
  options.starts = 12;
  int found = 0, with_gap = 0, reached = 0, longer = 0;
  const int total = cases(80);
  for (int k = 0; k < total; ++k) {
    const Problem p = shared_edge_problem(rng, k);
    INFO("case " << k << "  " << to_json(p).dump());
    const Result r = solve(p, Method::global);
    Rng search_rng(k);  // the search's own seed: the problems do not depend on its draws
    const std::optional<CertifiedBox> search = certified_search(p, search_rng, options);
    CAPTURE(r.reason, search ? search->length : -1.0);
    if (r.status != Status::found) {
      CHECK(r.status == Status::none);
      CHECK((!search || search->length <= tol::kRegion * p.length_scale()));
      continue;
    }
    ++found;
    with_gap += p.min_gap > 0;
    CHECK(r.certified);
    const std::vector<Interval> box = box_of(r.regions);
    CHECK_FALSE(constraint_violation(p, box));
    CHECK(certify_box(build_grasp_model(p), box).closure != Closure::not_fc);
    if (search) {
      CHECK(r.min_length() >= search->length);
      reached += search->length >= (1 - kReach) * r.min_length();
    }
    longer += check_longer_boxes_fail(search_rng, p, box, r.min_length(), 200);
  }
  CAPTURE(total, found, with_gap, reached, longer);
  // The longer boxes were drawn (2000 for 35 problems at full cases: the
  // constraints leave room for most).
  CHECK(longer >= found * 25);
  CHECK(found >= total / 4);
  CHECK(with_gap >= found / 3);
  CHECK(reached >= found * 3 / 4);
}
