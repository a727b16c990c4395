// Algorithm 2's constructions in the object plane (algorithm2.hpp) and the
// heuristic built on them, checked against the contact-space algebra of the
// subspaces (sigma and epsilon as affine forms) that they never use.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "io/method_details_json.hpp"
#include "subspaces/algorithm2.hpp"
#include "subspaces/box_lp.hpp"
#include "methods/heuristic.hpp"
#include "model/problem_json.hpp"
#include "fcregions/solve.hpp"
#include "base/tolerance.hpp"
#include "support/closed_forms.hpp"
#include "support/random_problems.hpp"
#include "support/transforms.hpp"

using namespace fcregions;
using namespace fcregions::test;
using Catch::Matchers::WithinAbs;

namespace {

// A few roundings of numbers of order one: what separates two computations
// of the same length or coordinate that take different but exact-in-theory
// paths (an interval's middle as lo + (hi - lo) / 2 or (lo + hi) / 2).
constexpr double kRoundoff = 16 * std::numeric_limits<double>::epsilon();

std::vector<Interval> allowed_of(const Problem& p) {
  std::vector<Interval> a;
  for (std::size_t i = 0; i < p.fingers.size(); ++i) a.push_back(*p.allowed(i));
  return a;
}

// The corner of `regions` at the ends sigma pins (upper when side > 0),
// with 0 for ends that are free (sigma does not depend on them).
std::vector<double> corner(const std::vector<Interval>& regions, int side, bool sigma) {
  std::vector<double> t;
  for (const Interval& iv : regions) {
    const double s = (side > 0) == sigma ? iv.hi : iv.lo;
    t.push_back(std::isfinite(s) ? s : 0.0);
  }
  return t;
}

}  // namespace

TEST_CASE("the lines through X and through Y make sigma and epsilon vanish at the two corners") {
  // Concurrency in the plane is sigma = 0 (resp. epsilon = 0) in the contact
  // space, for every subspace type, on random problems with friction and
  // without, for any step-1 choice and any Y.
  Rng rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (int c = 0; c < sample_cases(60); ++c) {
    RandomProblemOptions o;
    o.fingers = c % 2 ? 3 : 4;
    o.friction = c % 2 ? 0.2 + unit(rng) : 0.0;
    o.convex = c % 3 != 1;
    o.shared_edges = c % 3 == 0;
    Problem problem = random_problem(rng, o);
    problem.min_gap = o.shared_edges ? 0.05 * problem.length_scale() : 0.0;  // a third, where it binds
    const GraspModel model = build_grasp_model(problem);
    const double L = problem.length_scale();
    for (const Subspace& s : fc_subspaces(model)) {
      const Algorithm2 a(problem, model, s, allowed_of(problem));
      std::vector<double> step1;
      for (std::size_t f : a.step1_fingers()) step1.push_back(unit(rng) * problem.polygon.edge(problem.fingers[f].edge).length);
      const std::optional<Vec2> x = a.point_x(step1);
      REQUIRE(x);
      std::vector<double> step5;  // Y in plane coordinates, (Y - c) / L, or its arc length
      if (a.step5_size() == 1)
        step5.push_back(unit(rng) * problem.polygon.edge(problem.fingers[a.step5_fingers()[0]].edge).length);
      else
        step5 = {unit(rng) - 0.5, unit(rng) - 0.5};
      const Vec2 y = a.point_y(step5);
      const std::vector<Interval> regions = a.directional_regions(*x, y);
      INFO(describe(problem, step1) << "  Y " << y << "  " << details_json(subspace_details(model, s)).dump());
      // Concurrent lines make the critical value 0 up to rounding: 1e-9 L, a
      // literal (the width of closure.hpp's critical band today), so that the
      // allowed error does not move with tol::kMargin.
      CHECK_THAT(s.sigma.at(corner(regions, a.side(), true)), WithinAbs(0.0, 1e-9 * L));
      CHECK_THAT(s.epsilon.at(corner(regions, a.side(), false)), WithinAbs(0.0, 1e-9 * L));
      ++checked;
    }
  }
  CHECK(checked > 100);
}

TEST_CASE("every successful run of Algorithm 2 gives a box inside its subspace's closure") {
  Rng rng(12);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int runs = 0;
  for (int c = 0; c < cases(60); ++c) {
    RandomProblemOptions o;
    o.fingers = 3 + c % 3;
    o.friction = c % 2 ? 0.2 + unit(rng) : 0.0;
    if (o.friction == 0.0) o.fingers += 1;
    o.kinematic_limits = c % 2 == 0;
    o.shared_edges = c % 3 == 0;
    Problem problem = random_problem(rng, o);
    problem.min_gap = o.shared_edges ? 0.05 * problem.length_scale() : 0.0;  // a third, where it binds
    if (std::any_of(problem.fingers.begin(), problem.fingers.end(), [&](const Finger& f) {
          return !problem.allowed(&f - problem.fingers.data());
        }))
      continue;
    const GraspModel model = build_grasp_model(problem);
    const double L = problem.length_scale();
    for (const Subspace& s : fc_subspaces(model)) {
      const Algorithm2 a(problem, model, s, allowed_of(problem));
      for (const std::vector<double>& choice : a.step1_choices()) {
        const Algorithm2::Run r = a.run(choice);
        if (r.failed_step != 0) continue;
        INFO(describe(problem, choice) << "  " << details_json(subspace_details(model, s)).dump());
        const std::vector<Interval>& box = r.placement.box;
        CHECK(r.placement.min_length > 0);
        CHECK(s.sign * s.sigma.min_over(box) >= -1e-9 * L);
        CHECK(s.sign * s.epsilon.max_over(box) <= 1e-9 * L);
        CHECK(a.length_bound() >= r.placement.min_length - 1e-9 * L);
        ++runs;
      }
    }
  }
  CHECK(runs > 100);
}

TEST_CASE("the heuristic's default choice puts the step-1 points at the middle of the allowed intervals") {
  const Problem problem = square_pinwheel();
  const Result r = solve(problem, Method::heuristic);
  REQUIRE(r.status == Status::found);
  CHECK(r.certified);
  const HeuristicDetails& d = std::get<HeuristicDetails>(r.details);
  REQUIRE(d.alternative == std::size_t{0});
  CHECK(d.from_lp_box == false);
  REQUIRE(d.choices);
  for (const Step1Choice& point : d.choices->step1) {
    const Interval allowed = *problem.allowed(point.finger);
    CHECK_THAT(point.s, WithinAbs((allowed.lo + allowed.hi) / 2, kRoundoff * problem.length_scale()));
  }
}

TEST_CASE("when Algorithm 2 fails in every subspace the heuristic says which step failed") {
  const Problem problem = parse_problem(nlohmann::json::parse(R"({
    "center_of_mass": [-0.2467916085564318, 0.07358376715183754],
    "fingers": [{"edge": 2, "reach": [0.7988559734963446, 1.4499117993101907]},
                {"edge": 3, "reach": [1.2988882250634395, 2.146022050003415]},
                {"edge": 1, "reach": [1.0344920073202855, 1.333271135380621]},
                {"edge": 0, "reach": [0.5847277738327978, 0.7636966793184533]}],
    "polygon": [[0.3089616502353591, 1.0966661651736245], [-0.9642311469729729, 0.7660063789650913],
                [-1.0051796481139923, -0.7261060435345974], [0.4338214531851098, -1.064992278647681]]})"),
                                        "narrow-reach");
  REQUIRE_FALSE(fc_subspaces(build_grasp_model(problem)).empty());
  const Result r = solve(problem, Method::heuristic);
  CHECK(r.status == Status::none);
  CHECK_THAT(r.reason, Catch::Contains("step 3") && Catch::Contains("step 4"));
  CHECK(solve(problem, Method::lp).status == Status::none);
}

TEST_CASE("clipping a convex polygon by a half-plane keeps the part where the form is not positive") {
  const ConvexPolygon square{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}};
  const ConvexPolygon left = clip(square, PlaneForm{Vec2(1, 0), -0.5});  // x <= 0.5
  CHECK_THAT(area(left), WithinAbs(1.0, kRoundoff));
  CHECK_THAT(centre(left).x(), WithinAbs(0.25, kRoundoff));
  CHECK_THAT(centre(left).y(), WithinAbs(1.0, kRoundoff));
  CHECK(clip(square, PlaneForm{Vec2(1, 0), -5.0}).vertices.size() == 4);  // x <= 5
  CHECK(clip(square, PlaneForm{Vec2(1, 0), 5.0}).vertices.empty());        // x <= -5
  const ConvexPolygon segment = clip(ConvexPolygon{{{0, 0}, {4, 0}}}, PlaneForm{Vec2(1, 0), -1.0});
  REQUIRE(segment.vertices.size() == 2);
  CHECK_THAT(centre(segment).x(), WithinAbs(0.5, kRoundoff));
}

TEST_CASE("regions on a shared edge get the closed-form common length min_gap apart") {
  // One chain [0, 2], [0.5, 1.5], [1, 3] with gap 0.25: the pair (0, 2)
  // allows (3 - 0 - 2 * 0.25) / 3 = 5/6, the middle finger alone 1, the
  // first two (1.5 - 0 - 0.25) / 2 = 0.625: the minimum is 0.625.
  const std::vector<Interval> c{{0, 2}, {0.5, 1.5}, {1, 3}};
  const Placement p = place_regions(c, EdgeOrder{{0, 1, 2}}, 0.25);
  CHECK_THAT(p.min_length, WithinAbs(0.625, kRoundoff));
  for (std::size_t f = 0; f < 3; ++f) CHECK(p.box[f].length() >= 0.625 - kRoundoff);
  CHECK(p.box[1].lo >= p.box[0].hi + 0.25 - kRoundoff);
  CHECK(p.box[2].lo >= p.box[1].hi + 0.25 - kRoundoff);
  // The best order of the same three by themselves.
  const Placement best = place_regions(c, std::vector<std::size_t>{4, 4, 4}, 0.25);
  CHECK(best.min_length >= p.min_length);
}

TEST_CASE("a candidate that is not a number makes the placement not a number") {
  // std::min(inf, NaN) is inf: without care a NaN end would vanish into a
  // finite shortest length.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Interval> c{{0, 1}, {nan, 2}};
  CHECK(std::isnan(place_regions(c, EdgeOrder{}, 0.0).min_length));
  CHECK(std::isnan(place_regions(c, EdgeOrder{{0, 1}}, 0.1).min_length));
  CHECK(std::isnan(place_regions(c, std::vector<std::size_t>{0, 1}, 0.0).min_length));
}

TEST_CASE("Algorithm 2 fails every choice, with no NaN, when a line of action cuts its edge at no finite point") {
  // A grasp model whose torque slope kappa = o cos(phi) rounded to zero (or
  // to a subnormal, whose reciprocal overflows) is what huge friction gave
  // before the wrench model computed cos(phi) exactly; Algorithm 2 must
  // refuse it rather than divide by it.
  const Problem problem = square_opposite_fingers(3.0, 0.5);
  const GraspModel exact = build_grasp_model(problem);
  const std::vector<Subspace> subspaces = fc_subspaces(exact);
  REQUIRE_FALSE(subspaces.empty());
  const std::vector<Interval> allowed = allowed_of(problem);
  for (double kappa : {0.0, 1e-320, std::numeric_limits<double>::quiet_NaN()}) {
    for (const Subspace& s : subspaces) {
      INFO("kappa " << kappa << "  " << details_json(subspace_details(exact, s)).dump());
      GraspModel model = exact;
      model.primitives[s.forces[2]].kappa = kappa;
      const Algorithm2 a(problem, model, s, allowed);
      CHECK(a.degenerate());
      for (const std::vector<double>& choice : a.step1_choices()) {
        const Algorithm2::Run r = a.run(choice);
        CHECK(r.failed_step == 2);
        CHECK_FALSE(r.x);
      }
      CHECK(a.run_from_box(allowed, EdgeOrder{}).failed_step == 2);
      CHECK(a.length_bound() == -std::numeric_limits<double>::infinity());
    }
  }
}

TEST_CASE("Algorithm 2 never returns a number that is not finite, at any friction or choice") {
  // Friction up to 1e300 (the lines of action all but parallel to their
  // edges) and step-1 choices that are not numbers or lie far off the edge:
  // each run either fails or has finite candidates and a finite placement.
  // Beyond kMaxFriction on purpose: validate() refuses such problems, and
  // Algorithm 2 must not rely on that to stay finite.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  int runs = 0, failed = 0;
  for (double mu : {0.5, 1e6, 1e12, 1e15, 1e300}) {
    const Problem problem = square_opposite_fingers(3.0, mu);
    const GraspModel model = build_grasp_model(problem);
    const std::vector<Interval> allowed = allowed_of(problem);
    for (const Subspace& s : fc_subspaces(model)) {
      const Algorithm2 a(problem, model, s, allowed);
      std::vector<std::vector<double>> choices = a.step1_choices();
      choices.push_back(std::vector<double>(choices.front().size(), nan));
      choices.push_back(std::vector<double>(choices.front().size(), 1e300));
      for (const std::vector<double>& choice : choices) {
        const Algorithm2::Run r = a.run(choice);
        INFO("mu " << mu << "  choice " << nlohmann::json(choice).dump() << "  " << details_json(subspace_details(model, s)).dump()
                   << "  " << r.reason);
        ++runs;
        if (r.failed_step != 0) {
          ++failed;
          continue;
        }
        CHECK(r.x->allFinite());
        CHECK(r.y.allFinite());
        CHECK(std::isfinite(r.placement.min_length));
        for (const Interval& iv : r.placement.box) CHECK((std::isfinite(iv.lo) && std::isfinite(iv.hi)));
      }
      CHECK_FALSE(std::isnan(a.length_bound()));
    }
  }
  CHECK(failed > 0);
  CHECK(runs > failed);
}

TEST_CASE("the heuristic's choices are written in world coordinates") {
  // X, Y and the step-4 polygon of a problem moved by a shift are those of
  // the problem itself, moved by the same shift (the construction works
  // relative to the centre of mass; figures draw these points).
  const Problem problem = square_pinwheel();
  const Vec2 shift(1000.0, -2000.0);
  const Problem moved = transformed(problem, Similarity{1.0, 0.0, shift});
  const nlohmann::json a = details_json(solve(problem, Method::heuristic).details).at("choices");
  const nlohmann::json b = details_json(solve(moved, Method::heuristic).details).at("choices");
  // The shifted coordinates carry the rounding of numbers of order 2000.
  const double tolerance = kRoundoff * 2000;
  auto check_moved = [&](const nlohmann::json& p, const nlohmann::json& q) {
    CHECK_THAT(q.at(0).get<double>(), WithinAbs(p.at(0).get<double>() + shift.x(), tolerance));
    CHECK_THAT(q.at(1).get<double>(), WithinAbs(p.at(1).get<double>() + shift.y(), tolerance));
  };
  check_moved(a.at("X"), b.at("X"));
  check_moved(a.at("Y"), b.at("Y"));
  REQUIRE(a.at("step4_region").size() == b.at("step4_region").size());
  REQUIRE_FALSE(a.at("step4_region").empty());
  for (std::size_t v = 0; v < a.at("step4_region").size(); ++v) check_moved(a.at("step4_region")[v], b.at("step4_region")[v]);
}

TEST_CASE("the heuristic finds the box of a subspace whose default choices all fail (the hexagon of issue 10)") {
  // Two friction fingers; lp's box 0.0586 sits at the end of finger 1's
  // edge, where none of the quarter points of step 1 lands.
  const Problem problem = parse_problem(nlohmann::json::parse(R"({
    "polygon": [[-0.675886, 1.217434], [-0.914242, 0.271803], [-1.155897, 0.153288], [-0.495116, -0.269189],
                [-0.723772, -0.476077], [0.623876, -0.185974]],
    "friction": 0.2, "fingers": [{"edge": 4}, {"edge": 1}]})"),
                                        "hexagon");
  const Result h = solve(problem, Method::heuristic), lp = solve(problem, Method::lp);
  REQUIRE(lp.status == Status::found);
  REQUIRE(h.status == Status::found);
  CHECK(h.certified);
  CHECK(details_json(h.details).at("from_lp_box").get<bool>());
  // The box rebuilt by the construction is as long as the LP's.
  CHECK_THAT(details_json(h.details).at("subspace_min_length").get<double>(),
             WithinAbs(details_json(lp.details).at("subspace_min_length").get<double>(), tol::kConstraint * problem.length_scale()));
}

TEST_CASE("the heuristic finds regions on every random problem where lp does") {
  Rng rng(1010);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int with_regions = 0, from_lp_box = 0;
  const int count = cases(600);
  for (int c = 0; c < count; ++c) {
    RandomProblemOptions o;
    const bool friction = c % 2 == 0;
    o.fingers = friction ? 2 + c % 5 : 3 + c % 5;
    o.friction = friction ? 0.05 + 1.5 * unit(rng) : 0.0;
    o.convex = c % 4 < 2;
    o.kinematic_limits = (c / 2) % 2 == 0;
    o.shared_edges = c % 3 == 0;
    o.max_vertices = 7;
    Problem problem = random_problem(rng, o);
    problem.min_gap = o.shared_edges ? 0.1 * (0.05 + unit(rng)) * problem.length_scale() : 0.0;  // a third
    const Result lp = solve(problem, Method::lp), h = solve(problem, Method::heuristic);
    INFO(describe(problem, {}) << "\n  heuristic: " << h.reason << "\n  lp: " << lp.reason);
    if (lp.status != Status::found) {
      CHECK(h.status != Status::found);
      continue;
    }
    ++with_regions;
    REQUIRE(h.status == Status::found);
    CHECK(h.certified);
    from_lp_box += details_json(h.details).at("from_lp_box").get<bool>();
    // lp is the best single subspace: the heuristic never beats it.
    CHECK(details_json(h.details).at("subspace_min_length").get<double>() <=
          details_json(lp.details).at("subspace_min_length").get<double>() + tol::kConstraint * problem.length_scale());
  }
  CHECK(with_regions >= count / 3);
  // The fallback is what this test is about: it must have been needed.
  CHECK(from_lp_box > 0);
}
