// The exact force-closure test and box certificate (closure.hpp), against
// closed forms, an independent reference test, and invariances.

#include <catch2/catch.hpp>
#include <cmath>

#include "fcregions/closure.hpp"
#include "closure/closure_model.hpp"
#include "model/wrench_vectors.hpp"
#include "support/closed_forms.hpp"
#include "support/random_problems.hpp"
#include "support/reference_closure.hpp"
#include "support/transforms.hpp"

using namespace fcregions;
using namespace fcregions::test;

namespace {

std::vector<Interval> centred(double w, double length) {
  const Interval iv{(w - length) / 2, (w + length) / 2};
  return {iv, iv};
}

// The reference margin of a grasp, torques scaled by the length scale.
double reference(const GraspModel& model, const std::vector<double>& s) {
  std::vector<Eigen::Vector3d> w = wrenches(model, s);
  for (Eigen::Vector3d& x : w) x.z() /= model.length_scale;
  return reference_margin(w);
}

}  // namespace

TEST_CASE("two friction fingers on opposite square edges are independent exactly up to min(mu,1)*w") {
  for (double w : {0.01, 1.0, 30.0})
    for (double mu : {0.2, 0.5, 0.9, 1.0, 2.0}) {
      CAPTURE(w, mu);
      const GraspModel model = build_grasp_model(square_opposite_fingers(w, mu));
      const double best = std::min(mu, 1.0) * w;
      for (double fraction : {0.5, 0.9, 0.999})
        CHECK(certify_box(model, centred(w, fraction * best)).closure == Closure::fc);
      // At the optimum the corners are critical grasps (when mu <= 1).
      CHECK(certify_box(model, centred(w, best)).closure == (mu <= 1 ? Closure::critical : Closure::fc));
      if (mu < 0.99) {
        const ClosureVerdict v = certify_box(model, centred(w, 1.01 * mu * w));
        REQUIRE(v.closure == Closure::not_fc);
        REQUIRE(v.counter_example.size() == 2);
        // The counter-example is inside the box and really not FC.
        for (double s : v.counter_example) CHECK(std::abs(s - w / 2) < 1.01 * mu * w / 2);
        CHECK(grasp_verdict(model, v.counter_example).closure == Closure::not_fc);
        CHECK(std::abs(v.counter_example[0] + v.counter_example[1] - w) > mu * w);
      }
    }
}

TEST_CASE("the square pinwheel and its mirror are independent and no region can be longer than 1") {
  const GraspModel model = build_grasp_model(square_pinwheel());
  for (const auto& regions : {pinwheel_regions(), mirror_pinwheel_regions()}) {
    CHECK(certify_box(model, regions).closure == Closure::critical);
    for (std::size_t i = 0; i < 4; ++i) {
      // Lengthen region i by 1 % at its end inside the edge.
      std::vector<Interval> longer = regions;
      (longer[i].lo == 0 ? longer[i].hi : longer[i].lo) += longer[i].lo == 0 ? 0.01 : -0.01;
      CAPTURE(i);
      const ClosureVerdict v = certify_box(model, longer);
      CHECK(v.closure == Closure::not_fc);
      CHECK(grasp_verdict(model, v.counter_example).closure == Closure::not_fc);
    }
  }
  // A point strictly inside the pinwheel is FC with a positive margin.
  const ClosureVerdict inside = grasp_verdict(model, {1.5, 1.5, 0.5, 0.5});
  CHECK(inside.closure == Closure::fc);
  CHECK(*inside.margin > 0.1);
}

TEST_CASE("four friction fingers, one per edge of a turned square, are FC over the whole edges when mu > 1") {
  // Two fingers on opposite edges with mu >= 1 are FC wherever they are (the
  // segment between them is at most 45 degrees from either normal), and more
  // fingers keep closure: the whole-edge box is FC with a positive margin.
  // GLPK once called this LP infeasible at friction 5 and 27 degrees.
  std::vector<Finger> fingers(4);
  for (std::size_t i = 0; i < 4; ++i) fingers[i].edge = i;
  const auto whole_edges = [](const Problem& p) {
    std::vector<Interval> box;
    for (const Edge& e : p.polygon.edges()) box.push_back({0, e.length});
    return box;
  };
  {  // the find itself (tests/fuzz/regressions/lp-certificate-infeasible-rotated-square-mu5.json)
    const Problem find{"find",
                       Polygon({{-0.6598162824642664, -1.2508566957869456},
                                {1.2508566957869456, -0.6598162824642664},
                                {0.6598162824642664, 1.2508566955869456},
                                {-1.2508566957869456, 0.6598162824642664}}),
                       Vec2(0, 0), 5.0, fingers, 0.0, std::nullopt};
    const Problem located{find.name, find.polygon, find.polygon.centroid(), 5.0, fingers, 0.0, std::nullopt};
    const ClosureVerdict v = certify_box(build_grasp_model(located), whole_edges(located));
    CHECK(v.closure == Closure::fc);
    CHECK_FALSE(v.solver_failed);
  }
  for (double mu : {1.5, 5.0, 100.0})
    for (int k = 0; k < 90; ++k) {
      const double angle = k * 3.14159265358979323846 / 180;
      const Problem square{"square", Polygon({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}), Vec2(0, 0), mu, fingers, 0.0,
                           std::nullopt};
      const Problem turned = transformed(square, Similarity{1.0, angle, Vec2(0.3, -0.2)});
      CAPTURE(mu, k);
      const ClosureVerdict v = certify_box(build_grasp_model(turned), whole_edges(turned));
      CHECK(v.closure == Closure::fc);
      CHECK_FALSE(v.solver_failed);
    }
}

TEST_CASE("a needle whose forces span the plane by 1e-7 rad gets the corner certificate's verdict") {
  // A fuzz find (tests/fuzz/regressions/heuristic-uncertified-needle-five-
  // fingers.json): the heuristic's box has critical corners, the independent
  // corner certificate says critical, and GLPK called the certifying LP
  // unbounded (its optimal direction is of length 6e6).
  std::vector<Finger> fingers(5);
  const std::size_t edges[] = {0, 1, 2, 2, 3};
  for (std::size_t i = 0; i < 5; ++i) fingers[i].edge = edges[i];
  const Problem needle{"needle",
                       Polygon({{-0.6598162824642664, 57869456.0},
                                {1.2508566957869456, -0.65981869456},
                                {1.2508565981628246, 1.2508566957869456},
                                {-2.2508566957869456, 0.6598162824642664}}),
                       Vec2(-0.5532721151829798, 19289819.30355765), 0.0, fingers, 0.0, std::nullopt};
  const std::vector<Interval> box{{28934727.693017602, 51213757.70132491},
                                  {0.0, 1.910675390346948},
                                  {0.0, 1.7756213534425909},
                                  {1.7756213534425909, 3.5512427068851817},
                                  {28934727.35164594, 28934727.67009187}};
  const GraspModel model = build_grasp_model(needle);
  const ClosureVerdict corners = ClosureModel(model).certify(box);
  REQUIRE(corners.closure == Closure::critical);
  const ClosureVerdict lp = certify_box(model, box);
  CHECK_FALSE(lp.solver_failed);
  CHECK(lp.closure == Closure::critical);
}

TEST_CASE("three frictionless fingers are never force-closure") {
  Rng rng(3);
  for (int k = 0; k < cases(300); ++k) {
    RandomProblemOptions o;
    o.fingers = 3;
    o.convex = k % 2 == 0;
    const Problem p = random_problem(rng, o);
    const std::vector<double> s = random_grasp(rng, p);
    INFO(describe(p, s));
    CHECK(grasp_verdict(build_grasp_model(p), s).closure != Closure::fc);
  }
}

TEST_CASE("the LP test agrees with the facet-enumeration reference on random grasps") {
  Rng rng(2024);
  int compared = 0, near_boundary = 0, fc = 0;
  for (int k = 0; k < cases(12000); ++k) {
    RandomProblemOptions o;
    o.friction = k % 2 == 0 ? 0.0 : std::uniform_real_distribution<double>(0.05, 2.0)(rng);
    o.fingers = o.friction == 0 ? 4 + k % 4 : 2 + k % 4;
    o.convex = k % 3 != 0;
    o.shared_edges = k % 5 == 0;
    const Problem p = random_problem(rng, o);
    const GraspModel model = build_grasp_model(p);
    const std::vector<double> s = random_grasp(rng, p);
    const double ref = reference(model, s);
    const Closure lp = grasp_verdict(model, s).closure;
    INFO(describe(p, s) << "  reference margin " << ref << "  lp " << to_string(lp));
    // The reference is 0 up to rounding for non-FC grasps; between 1e-12 and
    // 1e-7 a grasp is too close to the boundary for two tolerances to agree.
    if (ref > 1e-7) {
      CHECK(lp == Closure::fc);
      ++fc;
    } else if (ref < 1e-12) {
      CHECK(lp != Closure::fc);
    } else {
      ++near_boundary;
    }
    ++compared;
  }
  CHECK(near_boundary < compared / 1000 + 1);
  CHECK(fc > compared / 10);  // the sample holds plenty of both answers
  CHECK(fc < compared * 9 / 10);
}

TEST_CASE("translating, rotating, scaling or reversing a problem changes no verdict") {
  Rng rng(77);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (int k = 0; k < cases(400); ++k) {
    RandomProblemOptions o;
    o.friction = k % 2 == 0 ? 0.0 : 0.1 + unit(rng);
    o.fingers = o.friction == 0 ? 4 + k % 3 : 2 + k % 3;
    o.convex = k % 3 != 0;
    o.kinematic_limits = true;
    const Problem p = random_problem(rng, o);
    const GraspModel model = build_grasp_model(p);
    const std::vector<double> s = random_grasp(rng, p);
    // Regions around the grasp, to check box certificates too.
    std::vector<Interval> box;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double length = p.polygon.edge(p.fingers[i].edge).length;
      box.push_back({std::max(0.0, s[i] - 0.02 * length), std::min(length, s[i] + 0.02 * length)});
    }
    const ClosureVerdict grasp = grasp_verdict(model, s), region = certify_box(model, box);
    if (grasp.closure == Closure::critical || region.closure == Closure::critical) continue;
    INFO(describe(p, s));
    const Similarity t{0.001 + 1000 * unit(rng), 6.3 * unit(rng), Vec2(1e3 * unit(rng), -1e3 * unit(rng))};
    CAPTURE(t.scale, t.angle, t.shift.x(), t.shift.y());
    const GraspModel moved = build_grasp_model(transformed(p, t));
    std::vector<Interval> moved_box;
    for (const Interval& iv : box) moved_box.push_back({t.scale * iv.lo, t.scale * iv.hi});
    CHECK(grasp_verdict(moved, transformed(s, t)).closure == grasp.closure);
    CHECK(certify_box(moved, moved_box).closure == region.closure);
    const ClosureVerdict moved_grasp = grasp_verdict(moved, transformed(s, t));
    REQUIRE(moved_grasp.margin.has_value() == grasp.margin.has_value());
    if (grasp.margin)
      CHECK_THAT(*moved_grasp.margin, Catch::Matchers::WithinAbs(t.scale * *grasp.margin, 1e-9 * t.scale));
    const GraspModel mirror = build_grasp_model(reversed(p));
    CHECK(grasp_verdict(mirror, reversed_grasp(p, s)).closure == grasp.closure);
    CHECK(certify_box(mirror, reversed_box(p, box)).closure == region.closure);
    ++checked;
  }
  CHECK(checked > cases(400) * 9 / 10);
}
