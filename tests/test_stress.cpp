// Numerical stress: tiny and huge objects, far from the origin, nearly
// parallel edges, nearly collinear vertices, extreme friction, needle-thin
// polygons, crowded edges. Each answer is a certified result consistent with
// its unperturbed twin, or `none` - never an uncertified region, a NaN, or
// a region outside the constraints.

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "model/problem_json.hpp"
#include "io/result_json.hpp"
#include "fcregions/solve.hpp"
#include "base/tolerance.hpp"
#include "support/closed_forms.hpp"
#include "support/random_problems.hpp"
#include "support/transforms.hpp"
#include "support/run_cli.hpp"
#include "constraints/constraints.hpp"

using namespace fcregions;
using namespace fcregions::test;
using Catch::Matchers::WithinAbs;

namespace {

// Rounding in the exact methods' optimum, relative to L: region ends come
// from torques of order L in double precision, a few ulps of L (about
// 1e-16 L on the needles below); 1e-12 leaves room for conditioning and is
// still 1e-4 of the smallest optimum it is compared with (5e-9 L).
constexpr double kRounding = 1e-12;

// Every method on `p`: found results certified, finite and within the
// constraints. Returns the results in kAllMethods order.
std::vector<Result> solve_all_soundly(const Problem& p) {
  std::vector<Result> results;
  for (Method m : kAllMethods) {
    const Result r = solve(p, m);
    INFO("method " << to_string(m) << "  problem " << to_json(p).dump() << "  result " << to_json(r, p).dump());
    if (r.status == Status::found) {
      CHECK(r.certified);
      CHECK(std::isfinite(r.min_length()));
      CHECK_FALSE(constraint_violation(p, box_of(r.regions)));
    } else {
      CHECK_FALSE(r.reason.empty());
    }
    results.push_back(r);
  }
  return results;
}

// Methods that reach the optimum of their search space: their answers on a
// perturbed problem must stay near the unperturbed one's.
bool is_exact(Method m) { return m == Method::lp || m == Method::global; }

void check_near(const Problem& twin, const Problem& perturbed, double relative) {
  const std::vector<Result> a = solve_all_soundly(twin), b = solve_all_soundly(perturbed);
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (!is_exact(kAllMethods[k])) continue;
    INFO("method " << to_string(kAllMethods[k]));
    REQUIRE(a[k].status == b[k].status);
    CHECK_THAT(b[k].min_length(), WithinAbs(a[k].min_length(), relative * a[k].min_length()));
  }
}

Problem with_polygon(const Problem& p, std::vector<Vec2> vertices) {
  Problem out = p;
  out.polygon = Polygon(std::move(vertices));
  return out;
}

}  // namespace

TEST_CASE("objects of 1e-6 and 1e6 units, or 1e6 from the origin, get the same regions to scale") {
  for (double mu : {0.0, 0.5}) {
    const Problem base = mu == 0 ? square_pinwheel() : square_opposite_fingers(2.0, mu);
    for (const Similarity& t : {Similarity{1e-6, 0.3, Vec2::Zero()}, Similarity{1e6, -1.1, Vec2::Zero()},
                                Similarity{1.0, 0.0, Vec2(1e6, -1e6)}}) {
      CAPTURE(mu, t.scale, t.shift.x());
      const std::vector<Result> a = solve_all_soundly(base), b = solve_all_soundly(transformed(base, t));
      for (std::size_t k = 0; k < a.size(); ++k) {
        if (!is_exact(kAllMethods[k])) continue;
        // Far from the origin, coordinates lose 1e6 * 2^-52 ~ 2e-10 absolute.
        CHECK_THAT(b[k].min_length(), WithinAbs(t.scale * a[k].min_length(), 1e-8 * t.scale * a[k].min_length()));
      }
    }
  }
}

TEST_CASE("edges 1e-9 rad from parallel behave like parallel ones") {
  // Friction fingers on the left and right edges of a square whose right edge
  // leans by 1e-9 rad.
  const Problem square = square_opposite_fingers(2.0, 0.5);
  const Problem leaning = with_polygon(square, {{0, 0}, {2, 0}, {2 - 2e-9, 2}, {0, 2}});
  check_near(square, leaning, 1e-6);
}

TEST_CASE("a vertex 1e-12 off a straight edge changes no optimum") {
  // The pinwheel square with its bottom edge split at a vertex 1e-12 off the line.
  Problem pinwheel = square_pinwheel();
  Problem split = with_polygon(pinwheel, {{-1, -1}, {0, -1 - 1e-12}, {1, -1}, {1, 1}, {-1, 1}});
  // Edges 1, 2, 3 of the square are edges 2, 3, 4 of the split polygon;
  // the bottom finger keeps the left half, edge 0.
  for (Finger& f : split.fingers)
    if (f.edge != 0) ++f.edge;
  const std::vector<Result> results = solve_all_soundly(split);
  for (std::size_t k = 0; k < results.size(); ++k)
    if (is_exact(kAllMethods[k])) CHECK_THAT(results[k].min_length(), WithinAbs(1.0, 1e-6));
}

TEST_CASE("friction from 1e-6 to 1e3 keeps the square's closed form min(mu, 1) * w") {
  for (double mu : {1e-6, 1e-3, 0.1, 1.0, 10.0, 1e3}) {
    CAPTURE(mu);
    const std::vector<Result> results = solve_all_soundly(square_opposite_fingers(2.0, mu));
    for (std::size_t k = 0; k < results.size(); ++k)
      if (is_exact(kAllMethods[k]))
        CHECK_THAT(results[k].min_length(), WithinAbs(2.0 * std::min(mu, 1.0), 1e-7 * 2.0 * std::min(mu, 1.0)));
  }
}

TEST_CASE("needle-thin polygons get their closed-form optimum, or none below the shortest region") {
  // The rectangle [0, 1] x [0, t]: edge 0 bottom, 1 right, 2 top, 3 left.
  // - Frictionless, one finger per edge: the four wrenches are FC iff the
  //   left and right heights and the bottom and top abscissae are ordered
  //   oppositely (torque balance: (y_r - y_l) and (x_b - x_t) of opposite
  //   signs, neither zero). So in a box the left and right regions do not
  //   overlap: at most t/2 each, which (0, t/2) and (t/2, t) reach.
  // - Friction mu = 0.3 (phi = atan mu), fingers on the bottom, right and
  //   top: the right region is at most the edge, t. The whole right edge
  //   with the bottom and top regions over abscissae (0, l) is independent
  //   for l < 2 sin^2 phi - mu t (about 0.165): the triples {bottom r,
  //   top l, right l} and {bottom r, top l, right r} have pure torques of
  //   opposite signs on all of it (docs/theory.md Lemma 1). So the optimum
  //   is t.
  // An optimum below tol::kRegion * L leaves every method nothing to find.
  for (double thickness : {1e-3, 1e-6, 1e-8, 1e-10}) {
    const Polygon needle({{0, 0}, {1, 0}, {1, thickness}, {0, thickness}});
    for (const bool friction : {true, false}) {
      std::vector<Finger> fingers(friction ? 3 : 4);
      for (std::size_t i = 0; i < fingers.size(); ++i) fingers[i].edge = i;
      const Problem p{"needle", needle, needle.centroid(), friction ? 0.3 : 0.0, fingers, 0.0, std::nullopt};
      const double optimum = friction ? thickness : thickness / 2, shortest = tol::kRegion * p.length_scale();
      CAPTURE(thickness, friction, optimum, to_json(p).dump());
      // No thickness is near the threshold, where rounding would decide.
      REQUIRE((optimum > 2 * shortest || optimum < shortest / 2));
      const std::vector<Result> results = solve_all_soundly(p);
      for (std::size_t k = 0; k < results.size(); ++k) {
        INFO("method " << to_string(kAllMethods[k]));
        if (optimum < shortest) {
          CHECK(results[k].status == Status::none);
          continue;
        }
        CHECK(results[k].status == Status::found);
        CHECK(results[k].min_length() <= optimum + kRounding * p.length_scale());
        if (is_exact(kAllMethods[k]))
          CHECK_THAT(results[k].min_length(), WithinAbs(optimum, kRounding * p.length_scale()));
      }
    }
  }
}

TEST_CASE("random frictionless problems stretched into needles get certified regions from every method") {
  // On a needle every force direction is within about 1/K rad of one line:
  // the certifying LP's separating direction then has components of order
  // K, which GLPK took for unboundedness until closure.cpp rescaled the
  // force plane (tests/fuzz/regressions/lp-certificate-needle-quadrilateral.json).
  // The regions' force closure is checked in exact rational arithmetic by
  // python/tests/test_exact_needles.py.
  Rng rng(20261218);
  int found = 0;
  for (int k = 0; k < cases(100); ++k) {
    RandomProblemOptions options;
    options.fingers = 4 + k % 3;
    options.convex = k % 2 == 0;
    const Problem p = random_problem(rng, options);
    for (double factor : {1e3, 1e6, 1e9}) {
      CAPTURE(k, factor);
      for (const Result& r : solve_all_soundly(stretched(p, factor))) found += r.status == Status::found;
    }
  }
  CHECK(found >= cases(100) * 3 * 4 / 2);
}

TEST_CASE("random friction problems stretched into needles get certified regions from every method") {
  // With friction the cone edges of a needle's edges form nearly parallel
  // pairs, and a dependent triple can have all three weights of order 1/K:
  // computed as plain cross products of unit forces they were off by about
  // eps K relative, which torques of order K turned into margin errors of
  // order one, and global's box failed the certifying LP
  // (tests/fuzz/regressions/global-uncertified-needle-five-fingers-mu1.json).
  const Problem find = load_problem(test::source_dir() +
                                    "/tests/fuzz/regressions/global-uncertified-needle-five-fingers-mu1.json");
  for (const Result& r : solve_all_soundly(find)) CHECK(r.status == Status::found);
  Rng rng(20261219);
  int found = 0;
  for (int k = 0; k < cases(100); ++k) {
    RandomProblemOptions options;
    options.fingers = 4 + k % 3;
    options.friction = k % 2 == 0 ? 1.0 : std::uniform_real_distribution<double>(0.2, 2.0)(rng);
    options.convex = k % 3 != 0;
    options.shared_edges = k % 4 < 2;
    const Problem p = random_problem(rng, options);
    for (double factor : {1e3, 1e6, 1e9}) {
      CAPTURE(k, factor);
      for (const Result& r : solve_all_soundly(stretched(p, factor))) found += r.status == Status::found;
    }
  }
  CHECK(found >= cases(100) * 3 * 4 / 2);
}

TEST_CASE("fingers sharing an edge with min_gap close to the edge length give sound answers") {
  for (double gap : {1.9, 1.99, 1.999999, 2.0}) {
    CAPTURE(gap);
    std::vector<Finger> fingers(3);
    fingers[0].edge = 1;
    fingers[1].edge = 1;
    fingers[2].edge = 3;
    const Polygon square({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
    const std::vector<Result> results = solve_all_soundly(Problem{"crowded", square, Vec2(1, 1), 0.8, fingers, gap, std::nullopt});
    for (const Result& r : results)
      if (r.status == Status::found) CHECK(r.min_length() <= (2.0 - gap) / 2 * (1 + 1e-9));
  }
}

TEST_CASE("every input the fuzzer ever broke something with is a valid problem, answered soundly") {
  // A regression that became bad input would test the loader, not the bug
  // it was kept for: those belong in tests/fuzz/seeds.
  int replayed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(test::source_dir()) / "tests" /
                                                                "fuzz" / "regressions")) {
    INFO(entry.path().string());
    solve_all_soundly(load_problem(entry.path().string()));
    ++replayed;
  }
  CHECK(replayed >= 6);
}
