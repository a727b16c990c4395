// Algorithm 2's constructions in the object plane (algorithm2.hpp) and the
// heuristic built on them, checked against the contact-space algebra of the
// subspaces (sigma and epsilon as affine forms) that they never use.

#include <catch2/catch.hpp>

#include "fcregions/algorithm2.hpp"
#include "fcregions/heuristic.hpp"
#include "fcregions/solve.hpp"
#include "fcregions/tolerance.hpp"
#include "support/closed_forms.hpp"
#include "support/random_problems.hpp"

using namespace fcregions;
using namespace fcregions::test;

namespace {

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
  for (int c = 0; c < cases(60); ++c) {
    RandomProblemOptions o;
    o.fingers = c % 2 ? 3 : 4;
    o.friction = c % 2 ? 0.2 + unit(rng) : 0.0;
    o.convex = c % 3 != 0;
    o.shared_edges = c % 4 == 0;
    const Problem problem = random_problem(rng, o);
    const GraspModel model = build_grasp_model(problem);
    const double L = problem.length_scale();
    for (const Subspace& s : fc_subspaces(model)) {
      const Algorithm2 a(problem, model, s, allowed_of(problem));
      std::vector<double> step1;
      for (std::size_t f : a.step1_fingers()) step1.push_back(unit(rng) * problem.polygon.edge(problem.fingers[f].edge).length);
      const std::optional<Vec2> x = a.point_x(step1);
      REQUIRE(x);
      std::vector<double> step5;
      if (a.step5_size() == 1)
        step5.push_back(unit(rng) * problem.polygon.edge(problem.fingers[a.step5_fingers()[0]].edge).length);
      else
        step5 = {problem.center_of_mass.x() + (unit(rng) - 0.5) * L, problem.center_of_mass.y() + (unit(rng) - 0.5) * L};
      const Vec2 y = a.point_y(step5);
      const std::vector<Interval> regions = a.directional_regions(*x, y);
      INFO(describe(problem, step1) << "  Y " << y.transpose() << "  " << subspace_details(model, s).dump());
      CHECK(s.sigma.at(corner(regions, a.side(), true)) == Approx(0.0).margin(1e-9 * L));
      CHECK(s.epsilon.at(corner(regions, a.side(), false)) == Approx(0.0).margin(1e-9 * L));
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
    o.kinematic_limits = c % 3 == 0;
    const Problem problem = random_problem(rng, o);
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
        INFO(describe(problem, choice) << "  " << subspace_details(model, s).dump());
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
  REQUIRE(r.details.at("alternative") == 0);
  for (const auto& point : r.details.at("choices").at("step1")) {
    const Interval allowed = *problem.allowed(point.at("finger").get<std::size_t>());
    CHECK(point.at("s").get<double>() == Approx((allowed.lo + allowed.hi) / 2));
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
  CHECK(area(left) == Approx(1.0));
  CHECK(centre(left).x() == Approx(0.25));
  CHECK(centre(left).y() == Approx(1.0));
  CHECK(clip(square, PlaneForm{Vec2(1, 0), -5.0}).vertices.size() == 4);  // x <= 5
  CHECK(clip(square, PlaneForm{Vec2(1, 0), 5.0}).vertices.empty());        // x <= -5
  const ConvexPolygon segment = clip(ConvexPolygon{{{0, 0}, {4, 0}}}, PlaneForm{Vec2(1, 0), -1.0});
  REQUIRE(segment.vertices.size() == 2);
  CHECK(centre(segment).x() == Approx(0.5));
}

TEST_CASE("regions on a shared edge get the closed-form common length min_gap apart") {
  // One chain [0, 2], [0.5, 1.5], [1, 3] with gap 0.25: the pair (0, 2)
  // allows (3 - 0 - 2 * 0.25) / 3 = 5/6, the middle finger alone 1, the
  // first two (1.5 - 0 - 0.25) / 2 = 0.625: the minimum is 0.625.
  const std::vector<Interval> c{{0, 2}, {0.5, 1.5}, {1, 3}};
  const Placement p = place_regions(c, EdgeOrder{{0, 1, 2}}, 0.25);
  CHECK(p.min_length == Approx(0.625));
  for (std::size_t f = 0; f < 3; ++f) CHECK(p.box[f].length() >= 0.625 - 1e-12);
  CHECK(p.box[1].lo >= p.box[0].hi + 0.25 - 1e-12);
  CHECK(p.box[2].lo >= p.box[1].hi + 0.25 - 1e-12);
  // The best order of the same three by themselves.
  const Placement best = place_regions(c, std::vector<std::size_t>{4, 4, 4}, 0.25);
  CHECK(best.min_length >= p.min_length);
}
