// The fast FC test and the two-corner certificate (closure/closure_model.hpp) against
// the LP test and certificate (closure.hpp), which share no code with them
// but the wrench model: on random grasps and boxes, near-critical ones on
// purpose, and on the degenerate geometry the problem lives on.

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "fcregions/closure.hpp"
#include "model/dependent_sets.hpp"
#include "closure/closure_model.hpp"
#include "base/tolerance.hpp"
#include "support/random_problems.hpp"
#include "support/transforms.hpp"

using namespace fcregions;
using namespace fcregions::test;

namespace {

// The LP margin is recomputed at GLPK's optimal vertex, solved with primal
// and dual tolerances of 1e-11 on data scaled by L; the fast margin is the
// same quantity (closure/closure_model.hpp) in closed form. So they agree within
// 1e-11 * L, and their verdicts agree unless the margin is that close to the
// edge of the critical band (+-kMargin * L), where rounding decides.
constexpr double kAgree = 1e-11;

// The critical band's half-width relative to L, as a literal (1e-9, the
// tol::kMargin of today): the comparisons below do not move with the
// constant; test_certificate_margins.cpp pins the band itself.
constexpr double kBand = 1e-9;

bool near_band_edge(double margin, double L) {
  return std::abs(std::abs(margin) - kBand * L) <= kAgree * L;
}

// The k-th problem of the grasp sweeps: the general sweep, and every third
// one a degenerate one (parallel edges, shared edges, friction tan(pi/n)) or
// a near-regular one.
Problem grasp_sweep_problem(Rng& rng, int k) {
  if (k % 3 != 2) return sweep_problem(rng, k);
  if (k % 2 == 0) return degenerate_problem(rng, 2 + k % 5, k % 4 == 0);
  const double mu = k % 4 == 1 ? 0.0 : 0.05 + std::uniform_real_distribution<double>(0.0, 1.5)(rng);
  return near_regular_problem(rng, mu == 0 ? 4 + k % 4 : 2 + k % 4, mu, k % 8 == 1 ? 0.0 : 0.02);
}

struct Agreement {
  int compared = 0, near_critical = 0, fc = 0, not_fc = 0;
};

// One grasp through both tests; counts what it saw.
void check_grasp(const GraspModel& model, const ClosureModel& fast, const Problem& p, const std::vector<double>& s,
                 Agreement& a) {
  const ClosureVerdict lp = grasp_verdict(model, s);
  const Closure quick = fast.test(s);
  INFO(describe(p, s) << "  lp " << to_string(lp.closure) << "  fast " << to_string(quick));
  ++a.compared;
  if (fast.forces_span() != Closure::fc) {
    CHECK(quick == lp.closure);
    return;
  }
  REQUIRE(lp.margin);
  const double L = model.length_scale;
  CHECK_THAT(fast.margin(s), Catch::Matchers::WithinAbs(*lp.margin, kAgree * L));
  if (!near_band_edge(*lp.margin, L)) CHECK(quick == lp.closure);
  a.near_critical += std::abs(*lp.margin) <= 2 * kBand * L;
  a.fc += lp.closure == Closure::fc;
  a.not_fc += lp.closure == Closure::not_fc;
}

}  // namespace

TEST_CASE("the fast test and its margin agree with the LP test on random and near-critical grasps") {
  Rng rng(5150);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Agreement a;
  for (int k = 0; k < cases(2000); ++k) {
    const Problem p = grasp_sweep_problem(rng, k);
    const GraspModel model = build_grasp_model(p);
    const ClosureModel fast(model);
    const double L = model.length_scale;
    for (int g = 0; g < 20; ++g) check_grasp(model, fast, p, random_grasp(rng, p), a);
    for (int g = 0; g < 25; ++g)
      check_grasp(model, fast, p, grasp_near_critical(rng, p, model, 2 * kBand * L * unit(rng)), a);
    for (int g = 0; g < 5; ++g) check_grasp(model, fast, p, grasp_on_concurrency(rng, p, model), a);
  }
  CHECK(a.compared >= cases(2000) * 50);
  // The sample holds plenty of every answer, and of grasps within 2e-9 * L
  // of the boundary (concurrent lines of action within 1e-9 of each other).
  CHECK(a.fc > a.compared / 10);
  CHECK(a.not_fc > a.compared / 10);
  CHECK(a.near_critical > a.compared / 10);
}

TEST_CASE("the fast margin agrees with the LP margin on friction needles") {
  // Stretched 1e3 to 1e9 times, the cone edges of a polygon with friction
  // form a few classes of nearly parallel directions, and a dependent triple
  // of two from one class and one from the opposite class has all three
  // weights of order 1/K (K the stretch). Their cross products must keep
  // their relative accuracy, else T_v is off by about eps K L (the fuzz find
  // tests/fuzz/regressions/global-uncertified-needle-five-fingers-mu1.json).
  Rng rng(20261220);
  Agreement a;
  for (int k = 0; k < cases(200); ++k) {
    RandomProblemOptions options;
    options.fingers = 3 + k % 4;
    options.friction = k % 2 == 0 ? 1.0 : std::uniform_real_distribution<double>(0.2, 2.0)(rng);
    options.convex = k % 3 != 0;
    options.shared_edges = k % 4 == 0;
    const Problem base = random_problem(rng, options);
    for (double factor : {1e3, 1e6, 1e9}) {
      const Problem p = stretched(base, factor);
      const GraspModel model = build_grasp_model(p);
      const ClosureModel fast(model);
      for (int g = 0; g < 10; ++g) check_grasp(model, fast, p, random_grasp(rng, p), a);
    }
  }
  CHECK(a.compared >= cases(200) * 30);
  CHECK(a.fc > a.compared / 10);
}

TEST_CASE("the two-corner certificate agrees with the LP certificate on random boxes, margins included") {
  Rng rng(6160);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int fc = 0, not_fc = 0, compared = 0;
  for (int k = 0; k < cases(3000); ++k) {
    const Problem p = grasp_sweep_problem(rng, k);
    const GraspModel model = build_grasp_model(p);
    const ClosureModel fast(model);
    const double L = model.length_scale;
    const std::vector<double> s = k % 2 == 0 ? random_grasp(rng, p) : grasp_near_critical(rng, p, model, 0.0);
    const double fraction = std::pow(10.0, -3 * unit(rng));  // 1e-3 .. 1 of the allowed interval
    std::vector<Interval> box;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const Interval allowed = p.allowed(i).value_or(Interval{0.0, p.polygon.edge(p.fingers[i].edge).length});
      const double half = fraction * allowed.length() * unit(rng);
      box.push_back({std::max(allowed.lo, s[i] - half), std::min(allowed.hi, s[i] + half)});
    }
    const ClosureVerdict lp = certify_box(model, box), quick = fast.certify(box);
    INFO(describe(p, s) << "  box fraction " << fraction << "  lp " << to_string(lp.closure) << "  fast "
                        << to_string(quick.closure));
    ++compared;
    if (fast.forces_span() != Closure::fc) {
      CHECK(quick.closure == Closure::not_fc);
      CHECK(lp.closure == Closure::not_fc);
      continue;
    }
    REQUIRE(lp.margin);
    REQUIRE(quick.margin);
    CHECK_THAT(*quick.margin, Catch::Matchers::WithinAbs(*lp.margin, kAgree * L));
    if (near_band_edge(*lp.margin, L)) continue;
    CHECK(quick.closure == lp.closure);
    if (quick.closure == Closure::not_fc) {
      // The counter-example is a corner of the box, and really not FC.
      REQUIRE(quick.counter_example.size() == box.size());
      for (std::size_t i = 0; i < box.size(); ++i)
        CHECK((quick.counter_example[i] == box[i].lo || quick.counter_example[i] == box[i].hi));
      CHECK(grasp_verdict(model, quick.counter_example).closure == Closure::not_fc);
    }
    fc += quick.closure == Closure::fc;
    not_fc += quick.closure == Closure::not_fc;
  }
  CHECK(fc > compared / 10);
  CHECK(not_fc > compared / 10);
}

TEST_CASE("on a square with friction, antiparallel pairs decide a large share of grasps") {
  // Opposite edges of a square have antiparallel friction-cone edges. Without
  // the pairs, the triples alone would misjudge many grasps; with them, the
  // fast test agrees with the LP.
  Rng rng(88);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int compared = 0, wrong_without_pairs = 0;
  for (int k = 0; k < cases(60); ++k) {
    std::vector<Finger> fingers(3 + k % 2);
    for (std::size_t i = 0; i < fingers.size(); ++i) fingers[i].edge = i;
    const Problem p{"square", Polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), Vec2(0.5, 0.5), 0.1 + unit(rng),
                    fingers, 0.0, std::nullopt};
    const GraspModel model = build_grasp_model(p);
    const ClosureModel fast(model);
    for (int g = 0; g < 50; ++g) {
      const std::vector<double> s = random_grasp(rng, p);
      const ClosureVerdict lp = grasp_verdict(model, s);
      INFO(describe(p, s));
      REQUIRE(lp.margin);
      if (near_band_edge(*lp.margin, model.length_scale)) continue;
      CHECK(fast.test(s) == lp.closure);
      double ccw = -INFINITY, cw = INFINITY;
      for (const DependentSet& v : fast.sets()) {
        if (v.members.size() == 2) continue;
        ccw = std::max(ccw, v.torque.at(s));
        cw = std::min(cw, v.torque.at(s));
      }
      const bool triples_say_fc = ccw > fast.tolerance() && cw < -fast.tolerance();
      wrong_without_pairs += triples_say_fc != (lp.closure == Closure::fc);
      ++compared;
    }
  }
  CHECK(wrong_without_pairs > compared / 5);
}

TEST_CASE("nearly antiparallel forces decide like their limit on either side of the angle tolerance") {
  // One side of a unit square turned by eps: its friction-cone edges and the
  // opposite side's are antiparallel within eps. Below tol::kAngle they count
  // as a pair, above it as triples with a tiny weight; either way the fast
  // test must agree with the LP.
  Rng rng(99);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (double eps : {0.0, 1e-14, 3e-13, 1e-12, 3e-12, 1e-10, 1e-8}) {
    CAPTURE(eps);
    const Problem p{"tilted-square",
                    Polygon({{0, 0}, {1, 0}, {1 + eps, 1}, {0, 1}}),
                    Vec2(0.5, 0.5),
                    0.5,
                    {Finger{1, {}, {}, {}, {}}, Finger{3, {}, {}, {}, {}}, Finger{0, {}, {}, {}, {}}},
                    0.0,
                    std::nullopt};
    const GraspModel model = build_grasp_model(p);
    const ClosureModel fast(model);
    Agreement a;
    for (int g = 0; g < cases(400); ++g) check_grasp(model, fast, p, random_grasp(rng, p), a);
    for (int g = 0; g < cases(400); ++g) check_grasp(model, fast, p, grasp_near_critical(rng, p, model, 0.0), a);
    CHECK(a.fc > 0);
    CHECK(a.not_fc > 0);
  }
}

TEST_CASE("huge friction coefficients keep the fast test exact") {
  Rng rng(1000000);
  // 1e6 is beyond kMaxFriction (validate() refuses it) on purpose: the fast
  // test does not rely on the limit to stay exact.
  for (double mu : {10.0, 1e3, 1e6}) {
    CAPTURE(mu);
    for (int k = 0; k < cases(20); ++k) {
      RandomProblemOptions o;
      o.fingers = 2 + k % 3;
      o.friction = mu;
      o.convex = k % 2 == 0;
      const Problem p = random_problem(rng, o);
      const GraspModel model = build_grasp_model(p);
      const ClosureModel fast(model);
      Agreement a;
      for (int g = 0; g < 40; ++g) check_grasp(model, fast, p, random_grasp(rng, p), a);
      for (int g = 0; g < 20; ++g) check_grasp(model, fast, p, grasp_near_critical(rng, p, model, 0.0), a);
    }
  }
}

TEST_CASE("reversing the vertex order swaps the corners and changes no certificate") {
  Rng rng(4242);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < cases(300); ++k) {
    const Problem p = sweep_problem(rng, k);
    const ClosureModel fast(build_grasp_model(p)), mirror(build_grasp_model(reversed(p)));
    const std::vector<double> s = random_grasp(rng, p);
    std::vector<Interval> box;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double half = 0.05 * unit(rng) * p.polygon.edge(p.fingers[i].edge).length;
      box.push_back({std::max(0.0, s[i] - half), std::min(p.polygon.edge(p.fingers[i].edge).length, s[i] + half)});
    }
    INFO(describe(p, s));
    const ClosureVerdict here = fast.certify(box), there = mirror.certify(reversed_box(p, box));
    CHECK(there.closure == here.closure);
    CHECK(mirror.test(reversed_grasp(p, s)) == fast.test(s));
    if (here.margin && there.margin)
      CHECK_THAT(*there.margin, Catch::Matchers::WithinAbs(*here.margin, 1e-12 * fast.model().length_scale));
  }
}

TEST_CASE("a dependent triple's weights are the circumcentre's, none above one half") {
  // docs/theory.md section 12, Lemma 4: unit forces put the origin at the
  // circumcentre of their triangle, whose barycentric coordinates are
  // proportional to (sin 2A, sin 2B, sin 2C), A, B, C the triangle's angles
  // (computed here from its sides, independently of the cross products
  // dependence_weights takes); an acute triangle gives each at most 1/2.
  Rng rng(4412);
  std::uniform_real_distribution<double> angle(-3.14159265358979323846, 3.14159265358979323846);
  int dependent = 0;
  double largest = 0;
  for (int k = 0; k < cases(20000); ++k) {
    const double a = angle(rng), b = angle(rng), c = angle(rng);
    const std::vector<Vec2> f{{std::cos(a), std::sin(a)}, {std::cos(b), std::sin(b)}, {std::cos(c), std::sin(c)}};
    const std::vector<double> w = dependence_weights(f);
    if (w.empty()) continue;
    ++dependent;
    CAPTURE(a, b, c);
    double sin2[3], sum = 0;
    for (std::size_t j = 0; j < 3; ++j) {
      const Vec2 p = f[(j + 1) % 3] - f[j], q = f[(j + 2) % 3] - f[j];
      const double corner = std::atan2(std::abs(cross(p, q)), p.dot(q));  // the angle at f[j]
      sin2[j] = std::sin(2 * corner);
      sum += sin2[j];
    }
    for (std::size_t j = 0; j < 3; ++j) {
      CHECK(w[j] == Approx(sin2[j] / sum).epsilon(0).margin(1e-9));
      CHECK(w[j] <= 0.5 + 4 * std::numeric_limits<double>::epsilon());
      largest = std::max(largest, w[j]);
    }
  }
  CHECK(dependent > cases(20000) / 8);  // a quarter of random triples hold the origin
  CHECK(largest > 0.49);                // and the bound is approached (a near-right triangle)
}

TEST_CASE("the weights of a nearly collinear dependent triple keep their relative accuracy") {
  // Directions at theta, theta + d1 and theta + pi + d2 (0 < d2 < d1): the
  // origin lies inside their thin triangle, and every weight is of order d1.
  // The reference weights are the cross products in long double (64-bit
  // significand: relative error below 1e-19 / 1e-9 = 1e-10 here). Plain
  // double cross products of unit vectors carry an absolute error of about
  // 1e-16, i.e. a relative one of 1e-7 at d1 = 1e-9.
  Rng rng(715);
  double worst = 0;
  for (int k = 0; k < cases(2000); ++k) {
    const double theta = std::uniform_real_distribution<double>(-3.14159, 3.14159)(rng);
    const double d1 = std::pow(10.0, std::uniform_real_distribution<double>(-9, -3)(rng)), d2 = d1 * std::uniform_real_distribution<double>(0.05, 0.95)(rng);
    const std::vector<Vec2> f{{std::cos(theta), std::sin(theta)},
                              {std::cos(theta + d1), std::sin(theta + d1)},
                              {std::cos(theta + 3.14159265358979323846 + d2), std::sin(theta + 3.14159265358979323846 + d2)}};
    const std::vector<double> w = dependence_weights(f);
    CAPTURE(theta, d1, d2);
    REQUIRE(w.size() == 3);
    auto ref_cross = [](const Vec2& a, const Vec2& b) {
      return static_cast<long double>(a.x()) * b.y() - static_cast<long double>(a.y()) * b.x();
    };
    const long double r[3] = {ref_cross(f[1], f[2]), ref_cross(f[2], f[0]), ref_cross(f[0], f[1])};
    const long double sum = r[0] + r[1] + r[2];
    for (std::size_t j = 0; j < 3; ++j) {
      const double rel = static_cast<double>(std::abs(w[j] - r[j] / sum) / (r[j] / sum));
      worst = std::max(worst, rel);
      CHECK(rel <= 1e-9);
    }
  }
  WARN("largest relative weight error: " << worst);
}

namespace {

// Every pair and triple of primitives, in lexicographic order, that
// dependence_weights accepts: the enumeration without the side signs that
// let ClosureModel skip candidates.
std::vector<std::vector<std::size_t>> every_dependent_set(const GraspModel& model) {
  std::vector<std::vector<std::size_t>> out;
  const auto& prims = model.primitives;
  for (std::size_t a = 0; a < prims.size(); ++a)
    for (std::size_t b = a + 1; b < prims.size(); ++b) {
      if (!dependence_weights({prims[a].force, prims[b].force}).empty()) out.push_back({a, b});
      for (std::size_t c = b + 1; c < prims.size(); ++c)
        if (!dependence_weights({prims[a].force, prims[b].force, prims[c].force}).empty()) out.push_back({a, b, c});
    }
  return out;
}

// The flat sets of `closure` against the brute-force list and the dense
// forms of dependent_sets(), bit for bit.
void check_flat_sets(const Problem& p) {
  const GraspModel model = build_grasp_model(p);
  const ClosureModel closure(model);
  const std::vector<std::vector<std::size_t>> expected = every_dependent_set(model);
  INFO(describe(p, {}));
  REQUIRE(closure.set_count() == expected.size());
  const std::vector<DependentSet>& dense = closure.sets();
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const SetMembers& m = closure.members(k);
    CHECK(std::vector<std::size_t>(m.begin(), m.end()) == expected[k]);
    CHECK(dense[k].members == expected[k]);
    std::vector<Vec2> forces;
    for (std::size_t member : expected[k]) forces.push_back(model.primitives[member].force);
    CHECK(dense[k].weights == dependence_weights(forces));  // the pair tables' weights, weights_of's bits
    CHECK(closure.torques()[k].constant == dense[k].torque.constant);
    CHECK(closure.cone_torques()[k].constant == dense[k].cone_torque.constant);
    for (std::size_t i = 0; i < model.finger_count; ++i) {
      CHECK(closure.torques()[k].coefficient(i) == dense[k].torque.coef[i]);
      CHECK(closure.cone_torques()[k].coefficient(i) == dense[k].cone_torque.coef[i]);
    }
  }
}

}  // namespace

TEST_CASE("the flat dependent sets are every pair and triple the exact test accepts, with the dense forms' torques") {
  // Random, degenerate (parallel and antiparallel forces, mu = tan(pi/n))
  // and tilted-square problems on both sides of tol::kAngle: the side
  // signs skip only candidates the exact test rejects.
  Rng rng(321);
  for (int k = 0; k < cases(40); ++k) check_flat_sets(sweep_problem(rng, k));
  for (int k = 0; k < cases(20); ++k) check_flat_sets(degenerate_problem(rng, 3 + k % 4, k % 2 == 1));
  // More than 64 forces: the side screen's bit rows span several words.
  for (std::size_t n : {33, 40, 50}) {
    std::vector<Finger> fingers;
    for (std::size_t e = 0; e < n; ++e) fingers.push_back(Finger{e, {}, {}, {}, {}});
    check_flat_sets(Problem{"regular", Polygon(regular_polygon(n, 0.1)), Vec2(0.01, -0.02), 0.05, fingers, 0.0,
                            std::nullopt});
  }
  for (double eps : {0.0, 1e-14, 9.9e-13, 1e-12, 1.01e-12, 3e-12, 1e-8})
    check_flat_sets(Problem{"tilted-square", Polygon({{0, 0}, {1, 0}, {1 + eps, 1}, {0, 1}}), Vec2(0.5, 0.5), 0.5,
                            {Finger{1, {}, {}, {}, {}}, Finger{3, {}, {}, {}, {}}, Finger{0, {}, {}, {}, {}}},
                            0.0, std::nullopt});
}
