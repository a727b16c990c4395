// The hull's surface (geometry/hull_surface.hpp) as min_support's source of
// candidate planes, against the full scan over every triple of wrenches
// (PlaneSource::every_triple), which needs no geometry at all: the same
// value and the same direction, bit for bit, and the same answer of
// planes_reach at thresholds just below, at and just above the minimum.
// The sets: random unit forces with random torques (and pairs of one
// force), the primitive wrenches of random grasps of random problems
// (friction, frictionless, shared edges, star-shaped), of degenerate ones
// (regular polygons with parallel edges, mu = tan(pi / n), several fingers
// per edge), of grasps at the edges' midpoints and ends of regular polygons
// (flat and symmetric hulls), and the two corners of global's regions on
// the shipped benchmark instances up to 64 fingers, where the quality of
// results is computed. And the surface itself: a triangulation of the
// polygon of distinct forces (that many triangles less two, each plane
// supporting every wrench).

#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "closure/closure_model.hpp"
#include "fcregions/solve.hpp"
#include "geometry/hull_surface.hpp"
#include "quality/quality.hpp"
#include "support/random_problems.hpp"
#include "support/run_cli.hpp"

using namespace fcregions;
using namespace fcregions::test;

namespace {

constexpr double kPi = 3.14159265358979323846;
using Wrenches = std::vector<Eigen::Vector3d>;

// Random unit forces with random torques; with `pairs`, every force twice.
Wrenches random_set(Rng& rng, bool pairs) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int forces = 3 + static_cast<int>(unit(rng) * 30);
  const double torque = std::vector<double>{0.01, 0.3, 1.0, 10.0}[static_cast<std::size_t>(unit(rng) * 4) % 4];
  return random_wrenches(rng, forces, torque, pairs ? 2 : 1);
}

Wrenches grasp_wrenches(const Problem& p, const std::vector<double>& t, double divisor) {
  const GraspModel model = build_grasp_model(p);
  return quality_wrenches(model, model.length_scale / divisor, t);
}

// The same answers from both plane sources, in the hemispheres given.
void require_same(const Wrenches& w,
                  std::initializer_list<Hemisphere> hemispheres = {Hemisphere::up, Hemisphere::down, Hemisphere::whole}) {
  INFO(wrench_text(w));
  for (const Hemisphere h : hemispheres) {
    INFO("hemisphere " << static_cast<int>(h));
    const Support facets = min_support(w, h, PlaneSource::facets);
    const Support every = min_support(w, h, PlaneSource::every_triple);
    REQUIRE(facets.value == every.value);
    REQUIRE(facets.direction == every.direction);
    if (h == Hemisphere::whole) continue;
    // planes_reach(q): no candidate plane below q supports; the same from
    // both sources at thresholds about the minimum and between the
    // equator and the facets. When a plane, not the equator, gives the
    // minimum, that is "the minimum >= q".
    const double equator = equator_support(w).value;
    for (const double q : {std::nextafter(every.value, -INFINITY), every.value, std::nextafter(every.value, INFINITY),
                           every.value + 1e-6, equator, (every.value + equator) / 2, every.value + 0.1})
      REQUIRE(planes_reach(w, h, q, PlaneSource::facets) == planes_reach(w, h, q, PlaneSource::every_triple));
    if (!(every.value < equator)) continue;
    for (const double q : {std::nextafter(every.value, -INFINITY), every.value, std::nextafter(every.value, INFINITY),
                           every.value + 1e-6})
      REQUIRE(planes_reach(w, h, q, PlaneSource::facets) == (every.value >= q));
  }
}

// The surface of each side: distinct forces - 2 triangles; and where the
// distinct forces are clearly apart (more than 1e-9 radians: not two
// friction edges of neighbouring edges meeting at mu = tan(pi / n), an ulp
// apart, which min_support leaves to the full scan), their planes support
// every wrench to within the rounding of a few products.
void require_triangulation(const Wrenches& w) {
  INFO(wrench_text(w));
  std::vector<Eigen::Vector2d> forces;
  for (const Eigen::Vector3d& x : w) forces.push_back(x.head<2>());
  std::sort(forces.begin(), forces.end(),
            [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return std::tie(a.x(), a.y()) < std::tie(b.x(), b.y()); });
  forces.erase(std::unique(forces.begin(), forces.end()), forces.end());
  const std::size_t distinct = forces.size();
  std::vector<double> angles;
  for (const Eigen::Vector2d& f : forces) angles.push_back(std::atan2(f.y(), f.x()));
  std::sort(angles.begin(), angles.end());
  bool apart = angles.back() - angles.front() < 2 * kPi - 1e-9;
  for (std::size_t k = 1; k < angles.size(); ++k) apart = apart && angles[k] - angles[k - 1] > 1e-9;
  double largest = 0;
  for (const Eigen::Vector3d& x : w) largest = std::max(largest, x.norm());
  const std::vector<std::size_t> order = angular_order(w);
  for (const bool upper : {true, false}) {
    const std::vector<Triple> surface = hull_surface(w, order, upper);
    REQUIRE(surface.size() == (distinct >= 3 ? distinct - 2 : 0));
    if (!apart) continue;
    for (const Triple& t : surface) {
      Eigen::Vector3d u = (w[t[1]] - w[t[0]]).cross(w[t[2]] - w[t[0]]).normalized();
      if ((u.z() > 0) != upper) u = -u;
      const double d = u.dot(w[t[0]]);
      for (const Eigen::Vector3d& x : w) REQUIRE(u.dot(x) <= d + 1e-12 * largest);
    }
  }
}

void check_both(const Wrenches& w) {
  require_same(w);
  require_triangulation(w);
}

}  // namespace

TEST_CASE("the hull's facets give min_support the full scan's answer: random wrench sets", "[quality]") {
  Rng rng(8101);
  for (int k = 0; k < cases(600); ++k) check_both(random_set(rng, k % 3 == 0));
}

TEST_CASE("the hull's facets give min_support the full scan's answer: grasps of random problems", "[quality]") {
  Rng rng(8102);
  for (int k = 0; k < cases(600); ++k) {
    RandomProblemOptions o;
    o.fingers = 2 + static_cast<std::size_t>(k % 7);
    o.friction = k % 4 == 0 ? 0.0 : 0.05 + (k % 9) * 0.15;
    o.convex = k % 3 != 0;
    o.shared_edges = k % 5 == 0;
    o.max_vertices = 12;
    const Problem p = random_problem(rng, o);
    INFO(problem_text(p));
    check_both(grasp_wrenches(p, random_grasp(rng, p), std::vector<double>{1, 4, 20}[k % 3]));
  }
}

TEST_CASE("the hull's facets give min_support the full scan's answer: degenerate polygons", "[quality]") {
  Rng rng(8103);
  for (int k = 0; k < cases(400); ++k) {
    const Problem p = degenerate_problem(rng, 2 + static_cast<std::size_t>(k % 6), k % 3 != 0);
    INFO(problem_text(p));
    check_both(grasp_wrenches(p, random_grasp(rng, p), k % 2 == 0 ? 1 : 4));
  }
}

TEST_CASE("the hull's facets give min_support the full scan's answer: regular polygons at midpoints and ends",
          "[quality]") {
  for (const std::size_t n : {3u, 4u, 6u, 8u, 12u, 32u})
    for (const double mu : {0.0, 0.2, std::tan(kPi / static_cast<double>(n))}) {
      const std::vector<Vec2> vertices = regular_polygon(n);
      std::vector<Finger> fingers(n);
      for (std::size_t e = 0; e < n; ++e) fingers[e].edge = e;
      const Problem p{"regular", Polygon(vertices), Vec2(0, 0), mu, fingers, 0.0, std::nullopt};
      const double side = (vertices[1] - vertices[0]).norm();
      for (const double at : {0.0, 0.5, 1.0}) {
        INFO("n " << n << ", mu " << mu << ", at " << at);
        check_both(grasp_wrenches(p, std::vector<double>(n, at * side), 1));
      }
    }
}

TEST_CASE("the hull's facets give min_support the full scan's answer: corners of global's regions on bench instances",
          "[quality]") {
  namespace fs = std::filesystem;
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(source_dir()) / "problems" / "bench")) {
    if (entry.path().extension() != ".json" || entry.path().filename().string().rfind("object-", 0) == 0) continue;
    const Problem p = load_problem(entry.path().string());
    if (p.fingers.size() > 64) continue;
    const Result r = solve(p, Method::global);
    REQUIRE(r.status == Status::found);
    std::vector<Interval> box;
    for (const Region& g : r.regions) box.push_back(g.s);
    const ClosureModel closure(build_grasp_model(p));
    INFO(entry.path().filename().string());
    // The hemisphere box_quality asks of each corner.
    require_same(quality_wrenches(closure.model(), torque_scale(p), closure.low_corner(box)), {Hemisphere::up});
    require_same(quality_wrenches(closure.model(), torque_scale(p), closure.high_corner(box)), {Hemisphere::down});
    ++checked;
  }
  CHECK(checked >= 20);
}
