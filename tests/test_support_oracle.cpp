// The hemispherical minimum of the support function (min_support,
// quality.hpp) against oracles that do not share its code:
//  - qhull's facets and a brute-force equator. For an FC wrench set (the
//    origin inside the hull), min over a closed hemisphere H of
//    h(u) = max_j u . w_j is the least of the distances of the hull's facets
//    whose outward normal lies in H and of the minimum on the equator (the
//    farthest point of the polar polytope inside H is one of its vertices
//    in H or a point of its section by u_tau = 0); the equator's minimum is
//    the distance from the origin to the nearest edge of the 2-D hull of the
//    forces, found here over every pair of forces, not by min_support's
//    sorted gap.
//  - a dense grid of directions, which needs no theorem at all: the minimum
//    is at most every sampled value and at least the least of them less the
//    grid's Lipschitz bound.
//  - a wrench just outside the binding facet (by 1e-7 and 1e-8 of the
//    largest wrench): the facet no longer supports, so the minimum rises,
//    and the rise is seen (a plane accepted with a slack wider than
//    tol::kHullPlane, or a wrench of the same force dropped, gives the old
//    value back).
// Wrench sets are random: unit forces at random angles with random torques,
// pairs of wrenches of one force (two fingers on one edge), and the
// primitive wrenches of random grasps of random problems.

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "closure/closure_model.hpp"
#include "quality/quality.hpp"
#include "support/random_problems.hpp"
#include "support/wrench_hull.hpp"

using namespace fcregions;
using namespace fcregions::test;

namespace {

constexpr double kPi = 3.14159265358979323846;
// How closely min_support and the oracles must agree, relative to the
// largest wrench: both round a few dozen products of numbers of order 1
// (about 1e-15 each); 1e-11 leaves room for that and stays 50 times below the
// smallest effect the tests look for (a rise of 0.05 * 1e-8).
constexpr double kAgree = 1e-11;
// The sets kept: FC with a hull quality of at least this, so that every
// candidate's sign and every hemisphere test is far from rounding.
constexpr double kClearlyFc = 1e-3;

using Wrenches = std::vector<Eigen::Vector3d>;

double largest_norm(const Wrenches& w) {
  double r = 0;
  for (const Eigen::Vector3d& x : w) r = std::max(r, x.norm());
  return r;
}

bool in(const Eigen::Vector3d& u, Hemisphere h) {
  return h == Hemisphere::whole || (h == Hemisphere::up ? u.z() >= 0 : u.z() <= 0);
}

// The minimum on the equator: the distance from the origin to the nearest
// supporting line of the forces' 2-D hull (the origin inside it), by brute
// force over every pair.
double equator_oracle(const Wrenches& w) {
  double best = INFINITY;
  for (std::size_t i = 0; i < w.size(); ++i)
    for (std::size_t j = i + 1; j < w.size(); ++j) {
      const Eigen::Vector2d a = w[i].head<2>(), d = w[j].head<2>() - a;
      if (d.norm() == 0) continue;
      const Eigen::Vector2d n = Eigen::Vector2d(d.y(), -d.x()).normalized();
      for (const double side : {1.0, -1.0}) {
        const double offset = side * n.dot(a);
        bool supports = true;
        for (const Eigen::Vector3d& x : w) supports = supports && side * n.dot(x.head<2>()) <= offset + 1e-14;
        if (supports) best = std::min(best, offset);
      }
    }
  return best;
}

struct Oracle {
  double value = INFINITY;
  bool on_equator = false;  // the equator strictly below every facet in H
};

Oracle hemisphere_oracle(const Wrenches& w, Hemisphere h) {
  Oracle o;
  const auto facets = wrench_hull(w);
  REQUIRE(facets);
  for (const HullFacet& f : *facets)
    if (in(f.normal, h)) o.value = std::min(o.value, -f.offset);
  if (h != Hemisphere::whole) {
    const double e = equator_oracle(w);
    o.on_equator = e < o.value - 1e-9;
    o.value = std::min(o.value, e);
  }
  return o;
}

// Random unit forces with random torques; with `pairs`, every force twice
// (two fingers on one edge: one force, two torques).
// With `tall`, torques of up to 10 and six to ten forces.
Wrenches random_set(Rng& rng, bool pairs, bool tall = false) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int forces = (tall ? 6 : 3) + static_cast<int>(unit(rng) * 5);
  const double torque = tall ? 10.0 : std::vector<double>{0.3, 1.0, 3.0}[static_cast<std::size_t>(unit(rng) * 3) % 3];
  return random_wrenches(rng, forces, torque, pairs ? 2 : 1);
}

// The primitive wrenches of a random grasp of a random problem with
// torques over rho = L / divisor: tall hulls, whose hemispheres often bind
// on the equator.
Wrenches grasp_wrenches(Rng& rng, const RandomProblemOptions& o, double divisor) {
  const Problem p = random_problem(rng, o);
  const GraspModel model = build_grasp_model(p);
  return quality_wrenches(model, model.length_scale / divisor, random_grasp(rng, p));
}

// Random grasps at rho = L / 4, friction or not, shared edges half the time.
Wrenches grasp_set(Rng& rng, int k) {
  RandomProblemOptions o;
  o.fingers = 2 + static_cast<std::size_t>(k % 4);
  o.friction = k % 5 == 0 ? 0.0 : 0.3 + (k % 7) * 0.2;
  if (o.friction == 0.0) o.fingers = 4 + static_cast<std::size_t>(k % 3);
  o.shared_edges = k % 2 == 0;
  return grasp_wrenches(rng, o, 4);
}

// Random grasps as grasp_set's at rho = L.
Wrenches flat_grasp_set(Rng& rng, int k) {
  RandomProblemOptions o;
  o.fingers = 2 + static_cast<std::size_t>(k % 4);
  o.friction = 0.3 + (k % 7) * 0.2;
  o.shared_edges = k % 2 == 0;
  return grasp_wrenches(rng, o, 1);
}

// Frictionless grasps on star-shaped polygons at rho = L / 10.
Wrenches frictionless_star_set(Rng& rng, int k) {
  RandomProblemOptions o;
  o.fingers = 4 + static_cast<std::size_t>(k % 4);
  o.convex = false;
  return grasp_wrenches(rng, o, 10);
}

// FC sets from `make`, `wanted` of them (at most 200 tries each).
template <typename Make>
std::vector<Wrenches> fc_sets(std::uint64_t seed, int wanted, Make make) {
  Rng rng(seed);
  std::vector<Wrenches> sets;
  for (int k = 0; static_cast<int>(sets.size()) < wanted && k < 200 * wanted; ++k) {
    Wrenches w = make(rng, k);
    if (hull_quality(w) >= kClearlyFc) sets.push_back(std::move(w));
  }
  REQUIRE(static_cast<int>(sets.size()) == wanted);
  return sets;
}

// min_support against qhull's facets and the brute equator on every set;
// returns how many of them bound on the equator.
int check_against_oracle(const std::vector<Wrenches>& sets, Hemisphere h) {
  int equator = 0;
  for (const Wrenches& w : sets) {
    const Oracle o = hemisphere_oracle(w, h);
    const Support s = min_support(w, h);
    INFO(wrench_text(w) << "\nmin_support " << s.value << ", oracle " << o.value);
    REQUIRE_THAT(s.value, Catch::Matchers::WithinAbs(o.value, kAgree * largest_norm(w)));
    CHECK(in(s.direction, h));
    equator += o.on_equator;
  }
  return equator;
}

auto synthetic(bool pairs, bool tall = false) {
  return [pairs, tall](Rng& rng, int) { return random_set(rng, pairs, tall); };
}

}  // namespace

TEST_CASE("the upper hemisphere's minimum is qhull's or the equator's: random wrench sets", "[quality]") {
  const int n = sample_cases(200);
  CHECK(check_against_oracle(fc_sets(4101, n, synthetic(false)), Hemisphere::up) >= n / 10);
}

TEST_CASE("the lower hemisphere's minimum is qhull's or the equator's: random wrench sets", "[quality]") {
  const int n = sample_cases(200);
  CHECK(check_against_oracle(fc_sets(4102, n, synthetic(false)), Hemisphere::down) >= n / 10);
}

// With two wrenches of every force, a vertical pair and any third wrench
// span a plane of horizontal normal: the equator's minimum is a facet's too,
// never strictly below them (so no count of it here).
TEST_CASE("the upper hemisphere's minimum is qhull's or the equator's: pairs of one force", "[quality]") {
  check_against_oracle(fc_sets(4103, sample_cases(200), synthetic(true)), Hemisphere::up);
}

TEST_CASE("the lower hemisphere's minimum is qhull's or the equator's: pairs of one force", "[quality]") {
  check_against_oracle(fc_sets(4104, sample_cases(200), synthetic(true)), Hemisphere::down);
}

TEST_CASE("the upper hemisphere's minimum is qhull's or the equator's: tall wrench sets", "[quality]") {
  const int n = sample_cases(200);
  CHECK(check_against_oracle(fc_sets(4119, n, synthetic(false, true)), Hemisphere::up) >= n / 10);
}

TEST_CASE("the lower hemisphere's minimum is qhull's or the equator's: tall wrench sets", "[quality]") {
  const int n = sample_cases(200);
  CHECK(check_against_oracle(fc_sets(4120, n, synthetic(false, true)), Hemisphere::down) >= n / 10);
}

TEST_CASE("the whole sphere's minimum is qhull's nearest facet: pairs of one force", "[quality]") {
  check_against_oracle(fc_sets(4105, sample_cases(200), synthetic(true)), Hemisphere::whole);
}

TEST_CASE("the hemispheres' minima are qhull's or the equator's: grasps at a small torque scale", "[quality]") {
  const auto sets = fc_sets(4106, sample_cases(200), grasp_set);
  const int up = check_against_oracle(sets, Hemisphere::up), down = check_against_oracle(sets, Hemisphere::down);
  INFO("on the equator: up " << up << ", down " << down << " of " << sets.size());
  CHECK(up + down >= static_cast<int>(sets.size()) / 10);
}

TEST_CASE("the hemispheres' minima are qhull's or the equator's: frictionless grasps, star-shaped polygons",
          "[quality]") {
  const auto sets = fc_sets(4118, sample_cases(200), frictionless_star_set);
  const int up = check_against_oracle(sets, Hemisphere::up), down = check_against_oracle(sets, Hemisphere::down);
  INFO("on the equator: up " << up << ", down " << down << " of " << sets.size());
  CHECK(up + down >= static_cast<int>(sets.size()) / 10);
}

// ---------------------------------------------------------------------------

namespace {

// A direction grid over the sphere: rows of latitude at a step of `step`
// (the equator among them), each row at a longitude step of about `step`.
// Every unit vector is within `step` of a grid point (its nearest row is
// within step / 2 of latitude and that row's nearest point within step / 2
// of arc along it).
std::vector<Eigen::Vector3d> direction_grid(double step) {
  std::vector<Eigen::Vector3d> grid;
  const int rows = static_cast<int>(std::ceil(kPi / 2 / step));
  for (int r = -rows; r <= rows; ++r) {
    const double lat = std::clamp(r * step, -kPi / 2, kPi / 2);
    const int around = std::max(1, static_cast<int>(std::ceil(2 * kPi * std::cos(lat) / step)));
    for (int k = 0; k < around; ++k) {
      const double lon = 2 * kPi * k / around;
      grid.emplace_back(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
    }
  }
  return grid;
}

void check_against_grid(const Wrenches& w, Hemisphere h, const std::vector<Eigen::Vector3d>& grid, double step) {
  double least = INFINITY;
  for (const Eigen::Vector3d& u : grid) {
    if (!in(u, h)) continue;
    double value = -INFINITY;
    for (const Eigen::Vector3d& x : w) value = std::max(value, u.dot(x));
    least = std::min(least, value);
  }
  const Support s = min_support(w, h);
  // h is Lipschitz in u with constant max |w_j|, and every direction of H is
  // within `step` of a grid point in H (the equator row is in both halves).
  INFO(wrench_text(w) << "\nmin_support " << s.value << ", grid minimum " << least);
  CHECK(s.value <= least + kAgree * largest_norm(w));
  CHECK(s.value >= least - step * largest_norm(w));
}

}  // namespace

TEST_CASE("the hemispheres' minima lie between a dense direction grid's minimum and its Lipschitz bound",
          "[quality]") {
  const double step = 0.01;
  const std::vector<Eigen::Vector3d> grid = direction_grid(step);
  REQUIRE(grid.size() > 100000);
  for (const bool pairs : {false, true})
    for (const Wrenches& w : fc_sets(4107 + pairs, cases(20), synthetic(pairs)))
      for (const Hemisphere h : {Hemisphere::up, Hemisphere::down, Hemisphere::whole})
        check_against_grid(w, h, grid, step);
}

// ---------------------------------------------------------------------------

namespace {

// w with one wrench added just outside the facet that binds min over H:
// the force of one of the facet's wrenches w_a (so the forces, and the
// equator, are unchanged) and the torque that puts it at distance
// eta * max |w_j| beyond the facet's plane. The plane no longer supports
// the set, so the minimum rises; nothing when the facet does not bind
// (the equator does), is too steep for the construction (|n_tau| < 0.1) or
// the rise is below eta / 20 (the origin's foot near the facet's edge).
std::optional<Wrenches> pushed_out(const Wrenches& w, Hemisphere h, double eta) {
  const auto facets = wrench_hull(w);
  REQUIRE(facets);
  const Oracle before = hemisphere_oracle(w, h);
  const HullFacet* binding = nullptr;
  for (const HullFacet& f : *facets)
    if (in(f.normal, h) && std::abs(-f.offset - before.value) < 1e-12) binding = &f;
  if (!binding || std::abs(binding->normal.z()) < 0.1) return std::nullopt;
  const Eigen::Vector3d& a = w[static_cast<std::size_t>(binding->points[0])];
  const double r = largest_norm(w);
  Wrenches out = w;
  out.emplace_back(a.x(), a.y(), a.z() + eta * r / binding->normal.z());
  if (hemisphere_oracle(out, h).value < before.value + eta * r / 20) return std::nullopt;
  return out;
}

template <typename Make>
void check_pushed_out(std::uint64_t seed, Hemisphere h, Make make) {
  int used = 0;
  for (const double eta : {1e-7, 1e-8})
    for (const Wrenches& w : fc_sets(seed, sample_cases(100), make)) {
      const auto out = pushed_out(w, h, eta);
      if (!out) continue;
      ++used;
      const Oracle o = hemisphere_oracle(*out, h);
      const Support s = min_support(*out, h);
      INFO(wrench_text(*out) << "\neta " << eta << ": min_support " << s.value << ", oracle " << o.value
                      << ", before the wrench was added " << hemisphere_oracle(w, h).value);
      REQUIRE_THAT(s.value, Catch::Matchers::WithinAbs(o.value, kAgree * largest_norm(*out)));
    }
  CHECK(used >= sample_cases(100) / 2);
}

}  // namespace

TEST_CASE("a wrench 1e-7 or 1e-8 beyond the nearest facet raises the quality, and min_support sees it",
          "[quality]") {
  check_pushed_out(4108, Hemisphere::whole, synthetic(false));
}

TEST_CASE("a wrench 1e-7 or 1e-8 beyond the upper hemisphere's binding facet raises its minimum", "[quality]") {
  check_pushed_out(4109, Hemisphere::up, synthetic(false));
}

TEST_CASE("a wrench 1e-7 or 1e-8 beyond the lower hemisphere's binding facet raises its minimum", "[quality]") {
  check_pushed_out(4110, Hemisphere::down, synthetic(false));
}

TEST_CASE("a wrench 1e-7 or 1e-8 beyond the nearest facet raises the quality: pairs of one force", "[quality]") {
  check_pushed_out(4112, Hemisphere::whole, synthetic(true));
}

TEST_CASE("a wrench 1e-7 or 1e-8 beyond a hemisphere's binding facet raises its minimum: pairs of one force",
          "[quality]") {
  check_pushed_out(4113, Hemisphere::up, synthetic(true));
  check_pushed_out(4114, Hemisphere::down, synthetic(true));
}

TEST_CASE("a wrench 1e-7 or 1e-8 beyond the nearest facet raises a grasp's quality", "[quality]") {
  check_pushed_out(4115, Hemisphere::whole, grasp_set);
}

TEST_CASE("a wrench 1e-7 or 1e-8 beyond the nearest facet raises the quality: tall wrench sets", "[quality]") {
  check_pushed_out(4121, Hemisphere::whole, synthetic(false, true));
}

TEST_CASE("a wrench 1e-7 or 1e-8 beyond the nearest facet raises a frictionless grasp's quality", "[quality]") {
  check_pushed_out(4124, Hemisphere::whole, frictionless_star_set);
}

TEST_CASE("a wrench 1e-7 or 1e-8 beyond a hemisphere's binding facet raises a frictionless grasp's minimum",
          "[quality]") {
  check_pushed_out(4125, Hemisphere::up, frictionless_star_set);
  check_pushed_out(4126, Hemisphere::down, frictionless_star_set);
}

TEST_CASE("a wrench 1e-7 or 1e-8 beyond a hemisphere's binding facet raises a grasp's minimum", "[quality]") {
  check_pushed_out(4116, Hemisphere::up, grasp_set);
  check_pushed_out(4117, Hemisphere::down, grasp_set);
}

// Grasps at a torque scale four times grasp_set's (rho = L): flatter hulls,
// whose binding facets face nearer the torque axis, where a plane's slack
// is all on the torque of the wrench pushed out.
TEST_CASE("a wrench 1e-7 or 1e-8 beyond the nearest facet raises a grasp's quality at a torque scale of L",
          "[quality]") {
  check_pushed_out(4127, Hemisphere::whole, flat_grasp_set);
}

TEST_CASE("a wrench 1e-7 or 1e-8 beyond a hemisphere's binding facet raises a grasp's minimum at a torque scale of L",
          "[quality]") {
  check_pushed_out(4128, Hemisphere::up, flat_grasp_set);
  check_pushed_out(4129, Hemisphere::down, flat_grasp_set);
}

TEST_CASE("grasp quality is qhull's on grasps whose fingers share edges, at a small torque scale", "[quality]") {
  Rng rng(4111);
  int checked = 0;
  for (int k = 0; checked < sample_cases(100) && k < 100000; ++k) {
    RandomProblemOptions o;
    o.fingers = 3 + static_cast<std::size_t>(k % 3);
    o.friction = 0.2 + (k % 5) * 0.3;
    o.shared_edges = true;
    const Problem p = random_problem(rng, o);
    const GraspModel model = build_grasp_model(p);
    const std::vector<double> t = random_grasp(rng, p);
    const double rho = model.length_scale / 4;
    const Wrenches w = quality_wrenches(model, rho, t);
    const double oracle = hull_quality(w);
    if (oracle < kClearlyFc) continue;
    ++checked;
    INFO(describe(p, t) << "\nrho " << rho);
    REQUIRE_THAT(grasp_quality(model, rho, t).epsilon, Catch::Matchers::WithinAbs(oracle, kAgree * largest_norm(w)));
  }
  CHECK(checked == sample_cases(100));
}
