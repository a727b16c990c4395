// The Ferrari-Canny quality (quality.hpp, docs/quality.md): one grasp
// against qhull (tests/support/wrench_hull.hpp) and closed forms; a box
// against the minimum over its corners and sampled grasps; invariances; the
// problem's torque_scale, the result's quality and its JSON.

#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "closure/closure_model.hpp"
#include "model/problem_json.hpp"
#include "quality/quality.hpp"
#include "io/result_json.hpp"
#include "fcregions/solve.hpp"
#include "model/wrench_vectors.hpp"
#include "support/face_checks.hpp"
#include "support/closed_forms.hpp"
#include "support/random_problems.hpp"
#include "support/transforms.hpp"
#include "support/wrench_hull.hpp"
#include "support/run_cli.hpp"

using namespace fcregions;
using test::Rng;

namespace {

// qhull's epsilon of the grasp, wrenches scaled by rho: 0 when the origin
// is not inside (flat hull, or a facet at or behind it).
double qhull_epsilon(const GraspModel& model, double rho, const std::vector<double>& t) {
  std::vector<Eigen::Vector3d> w = wrenches(model, t);
  for (Eigen::Vector3d& x : w) x.z() /= rho;
  return std::max(0.0, test::hull_quality(w));
}

// max_j u . w_j: the support at u, to check that u attains epsilon.
double support_at(const GraspModel& model, double rho, const std::vector<double>& t, const Eigen::Vector3d& u) {
  double h = -INFINITY;
  for (const Eigen::Vector3d& w : quality_wrenches(model, rho, t)) h = std::max(h, u.dot(w));
  return h;
}

// The k-th random problem of the quality tests: the property sweep
// (frictionless and friction, convex and star-shaped, limits, shared edges)
// and, every third, degenerate directions (parallel edges, several fingers
// per edge, mu = tan(pi/n)).
Problem quality_problem(Rng& rng, int k) {
  if (k % 3 == 2) return test::degenerate_problem(rng, 2 + k % 5, k % 2 == 1);
  return test::sweep_problem(rng, k);
}

// Finger i's allowed intervals, when every finger can reach its edge.
std::optional<std::vector<Interval>> allowed_intervals(const Problem& p) {
  std::vector<Interval> out;
  for (std::size_t i = 0; i < p.fingers.size(); ++i) {
    const std::optional<Interval> a = p.allowed(i);
    if (!a) return std::nullopt;
    out.push_back(*a);
  }
  return out;
}

// A random grasp; in a quarter of them, fingers sharing an edge touch it at
// one point (duplicate wrenches, the limit min_gap -> 0).
std::vector<double> quality_grasp(Rng& rng, const Problem& p) {
  std::vector<double> t = test::random_grasp(rng, p);
  if (std::uniform_int_distribution<int>(0, 3)(rng) == 0)
    for (std::size_t i = 0; i < t.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (p.fingers[i].edge == p.fingers[j].edge) t[i] = t[j];
  return t;
}

std::string show(const std::vector<Interval>& box) {
  std::ostringstream os;
  os.precision(17);
  for (const Interval& iv : box) os << "[" << iv.lo << ", " << iv.hi << "] ";
  return os.str();
}

}  // namespace

TEST_CASE("epsilon of a grasp equals qhull's on random grasps, FC or not", "[quality]") {
  Rng rng(1101);
  const int grasps = test::cases(100000);
  int fc = 0, problems = 0, flat = 0;
  double worst = 0, worst_direction = 0;
  while (problems * 50 < grasps) {
    const Problem p = quality_problem(rng, problems++);
    const GraspModel model = build_grasp_model(p);
    const double rho = torque_scale(p);
    for (int g = 0; g < 50; ++g) {
      const std::vector<double> t = quality_grasp(rng, p);
      const GraspQuality q = grasp_quality(model, rho, t);
      const double reference = qhull_epsilon(model, rho, t);
      fc += reference > 0;
      flat += test::hull_quality(quality_wrenches(model, rho, t)) == -INFINITY;
      const double error = std::abs(q.epsilon - reference);
      worst = std::max(worst, error);
      if (error > 1e-9) FAIL_CHECK("epsilon " << q.epsilon << " qhull " << reference << ": " << test::describe(p, t));
      // u is a unit vector attaining epsilon (h(u) = epsilon for FC grasps,
      // h(u) <= 0 otherwise).
      const double h = support_at(model, rho, t, to_eigen(q.direction));
      const double miss = std::abs(to_eigen(q.direction).norm() - 1) + (q.epsilon > 0 ? std::abs(h - q.epsilon) : std::max(0.0, h));
      worst_direction = std::max(worst_direction, miss);
      if (miss > 1e-11) FAIL_CHECK("h(u) = " << h << " for epsilon " << q.epsilon << ": " << test::describe(p, t));
    }
  }
  WARN(problems * 50 << " grasps (" << fc << " FC, " << flat << " flat hulls) of " << problems
                     << " problems: max |epsilon - qhull| = " << worst << ", max direction miss " << worst_direction);
  CHECK(fc * 5 > problems * 50);  // a fair share of FC grasps
  CHECK(worst <= 1e-9);
}

TEST_CASE("epsilon matches closed forms: two friction fingers facing each other, the frictionless pinwheel",
          "[quality]") {
  // Square of side w, fingers at the midpoints of opposite edges, friction
  // mu = tan(phi), c = cos(phi), s = sin(phi). With k = (w/2) / rho the four
  // wrenches (-c, +-s, +-k s) and (c, +-s, -+k s) sum to 0: a tetrahedron
  // whose four facets are all at the distance c s k / sqrt(k^2 + c^2) from
  // the origin (docs/quality.md, section 5). For rho = w / sqrt(2) (the
  // default) it is mu / sqrt((1 + mu^2)(3 + mu^2)), whatever w.
  for (const double w : {0.01, 1.0, 30.0})
    for (const double mu : {0.2, 0.5, 1.0, 2.0}) {
      Problem p = test::square_opposite_fingers(w, mu);
      const std::vector<double> t{w / 2, w / 2};
      const double expected = mu / std::sqrt((1 + mu * mu) * (3 + mu * mu));
      CAPTURE(w, mu);
      CHECK(std::abs(grasp_quality(build_grasp_model(p), torque_scale(p), t).epsilon - expected) <= 1e-15);
      for (const double rho : {0.1 * w, w, 7 * w}) {
        p.torque_scale = rho;
        const double c = 1 / std::hypot(1, mu), s = mu * c, k = w / 2 / rho;
        CHECK(std::abs(grasp_quality(build_grasp_model(p), torque_scale(p), t).epsilon -
                       c * s * k / std::sqrt(k * k + c * c)) <= 1e-15);
      }
    }
  // The pinwheel on [-1, 1]^2 (rho = sqrt(2)): the grasp at y = a on the
  // right edge, -a on the left, x = a on the top, -a on the bottom has the
  // wrenches (-1, 0, b), (1, 0, b), (0, -1, -b), (0, 1, -b), b = a / rho, a
  // tetrahedron with every facet at b / sqrt(1 + 4 b^2); for the box of such
  // grasps with a in [a0, a1] per finger the worst is a0 / sqrt(2 + (a0 + a1)^2)
  // (docs/quality.md, section 5), at both corners.
  const Problem p = test::square_pinwheel();
  const GraspModel model = build_grasp_model(p);
  const ClosureModel closure(model);
  const double rho = torque_scale(p);
  CHECK(rho == std::sqrt(2.0));
  for (const double a : {0.1, 0.5, 1.0}) {
    const double b = a / rho;
    CHECK(std::abs(grasp_quality(model, rho, {1 + a, 1 + a, 1 - a, 1 - a}).epsilon - b / std::sqrt(1 + 4 * b * b)) <=
          1e-15);
  }
  CHECK(grasp_quality(model, rho, {1.5, 1.5, 0.5, 0.5}).epsilon == Approx(1 / (2 * std::sqrt(3.0))).epsilon(1e-15));
  for (const auto& [a0, a1] : {std::pair{0.1, 0.4}, std::pair{0.25, 1.0}, std::pair{0.0, 1.0}}) {
    const std::vector<Interval> box{{1 + a0, 1 + a1}, {1 + a0, 1 + a1}, {1 - a1, 1 - a0}, {1 - a1, 1 - a0}};
    const BoxQuality q = box_quality(closure, rho, box);
    CAPTURE(a0, a1);
    CHECK(std::abs(q.epsilon - a0 / std::sqrt(2 + (a0 + a1) * (a0 + a1))) <= 1e-15);
    CHECK(q.torque_scale == rho);
  }
  // Not FC: 0, with a direction no wrench has a positive component along.
  const GraspQuality no = grasp_quality(model, rho, {0.2, 1.5, 0.5, 0.5});
  CHECK(no.epsilon == 0);
  CHECK(support_at(model, rho, {0.2, 1.5, 0.5, 0.5}, to_eigen(no.direction)) <= 1e-12);
  // The equator: forces along +-x and +-y leave gaps of pi/2.
  CHECK(std::abs(equator_support(quality_wrenches(model, rho, {1.5, 1.5, 0.5, 0.5})).value - std::sqrt(0.5)) <= 1e-15);
}

TEST_CASE("box quality equals the minimum over its corners and is below every sampled grasp", "[quality]") {
  Rng rng(1102);
  const int boxes = test::cases(500), samples = 1000;
  int positive = 0, attempts = 0;
  double worst_corner = 0, worst_qhull = 0, closest_sample = INFINITY;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  while (positive < boxes && attempts < 40 * boxes) {
    const Problem p = quality_problem(rng, attempts++);
    const GraspModel model = build_grasp_model(p);
    const double rho = torque_scale(p);
    // A box about an FC grasp, each interval a random part of the finger's
    // allowed interval around it.
    const std::optional<std::vector<Interval>> allowed = allowed_intervals(p);
    const std::vector<double> centre = test::random_grasp(rng, p);
    if (!allowed || grasp_quality(model, rho, centre).epsilon <= 0) continue;
    const ClosureModel closure(model);
    std::vector<Interval> box;
    const double size = 0.2 * std::pow(unit(rng), 2);
    for (std::size_t i = 0; i < centre.size(); ++i) {
      const Interval a = (*allowed)[i];
      box.push_back({std::max(a.lo, centre[i] - size * unit(rng) * a.length()),
                     std::min(a.hi, centre[i] + size * unit(rng) * a.length())});
    }
    const BoxQuality q = box_quality(closure, rho, box);
    if (q.epsilon <= 1e-12) continue;  // positive beyond rounding
    ++positive;
    const std::string input = test::describe(p, centre) + " box " + show(box);
    // Every corner, by this code and by qhull.
    const std::size_t n = box.size();
    double corner_min = INFINITY, qhull_min = INFINITY;
    for (std::size_t mask = 0; mask < (std::size_t{1} << n); ++mask) {
      std::vector<double> t(n);
      for (std::size_t i = 0; i < n; ++i) t[i] = mask >> i & 1 ? box[i].hi : box[i].lo;
      corner_min = std::min(corner_min, grasp_quality(model, rho, t).epsilon);
      qhull_min = std::min(qhull_min, qhull_epsilon(model, rho, t));
    }
    // Relative 1e-12, or 1e-15 absolute for the smallest qualities: the two
    // minima come from the wrenches of different corners, each rounded.
    const double allowance = 1e-12 * std::max(q.epsilon, 1e-3);
    const double corner_error = std::abs(q.epsilon - corner_min) / corner_min;
    worst_corner = std::max(worst_corner, corner_error);
    worst_qhull = std::max(worst_qhull, std::abs(q.epsilon - qhull_min));
    if (std::abs(q.epsilon - corner_min) > allowance || std::abs(q.epsilon - qhull_min) > 1e-9)
      FAIL_CHECK("box " << q.epsilon << " corners " << corner_min << " qhull " << qhull_min << ": " << input);
    // The reported corner attains it.
    if (std::abs(grasp_quality(model, rho, q.grasp).epsilon - q.epsilon) > allowance)
      FAIL_CHECK("the corner's own epsilon differs: " << input);
    for (int k = 0; k < samples; ++k) {
      std::vector<double> t(n);
      for (std::size_t i = 0; i < n; ++i) t[i] = box[i].lo + unit(rng) * box[i].length();
      const double e = grasp_quality(model, rho, t).epsilon;
      closest_sample = std::min(closest_sample, (e - q.epsilon) / q.epsilon);
      if (e < q.epsilon - allowance) FAIL_CHECK("sample " << e << " below the box's " << q.epsilon << ": " << input);
    }
  }
  WARN(positive << " boxes with positive quality of " << attempts << " problems, " << samples
                << " samples each: max relative |box - corner min| = " << worst_corner
                << ", max |box - qhull corner min| = " << worst_qhull
                << ", smallest relative (sample - box) = " << closest_sample);
  CHECK(positive == boxes);
}

TEST_CASE("epsilon is invariant under rigid motions, scaling and vertex order reversal", "[quality]") {
  // Translating or rotating the plane moves no arc length and rotates the
  // force part of every wrench (an orthogonal map of R^3); scaling by s
  // scales torques and the default rho by s; reversing the vertex order
  // swaps the l and r primitives of each finger. The wrench set is the same
  // up to an orthogonal map, so epsilon is, and so is a box's.
  Rng rng(1103);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), shift(-50.0, 50.0), log_scale(-6.0, 6.0);
  int compared = 0;
  double worst = 0;
  for (int k = 0; k < test::cases(400); ++k) {
    const Problem p = quality_problem(rng, k);
    const std::optional<std::vector<Interval>> allowed = allowed_intervals(p);
    const std::vector<double> t = test::random_grasp(rng, p);
    const double e = grasp_quality(build_grasp_model(p), torque_scale(p), t).epsilon;
    if (!allowed || e <= 0) continue;
    ++compared;
    const double scale = std::exp(log_scale(rng));  // shifts in proportion: arms keep their digits
    const test::Similarity sim{scale, angle(rng), scale * Vec2(shift(rng), shift(rng))};
    const Problem moved = test::transformed(p, sim), flipped = test::reversed(p);
    const double e_moved = grasp_quality(build_grasp_model(moved), torque_scale(moved), test::transformed(t, sim)).epsilon;
    const double e_flipped =
        grasp_quality(build_grasp_model(flipped), torque_scale(flipped), test::reversed_grasp(p, t)).epsilon;
    worst = std::max({worst, std::abs(e_moved - e), std::abs(e_flipped - e)});
    if (std::abs(e_moved - e) > 1e-12 || std::abs(e_flipped - e) > 1e-12)
      FAIL_CHECK(e << " moved " << e_moved << " reversed " << e_flipped << ": " << test::describe(p, t));
    // The box about t: reversal exchanges the low and high corners.
    std::vector<Interval> box;
    for (std::size_t i = 0; i < t.size(); ++i) {
      const Interval a = (*allowed)[i];
      box.push_back({std::max(a.lo, t[i] - 0.01 * a.length()), std::min(a.hi, t[i] + 0.01 * a.length())});
    }
    const double b = box_quality(ClosureModel(build_grasp_model(p)), torque_scale(p), box).epsilon;
    const double b_flipped =
        box_quality(ClosureModel(build_grasp_model(flipped)), torque_scale(flipped), test::reversed_box(p, box)).epsilon;
    if (std::abs(b - b_flipped) > 1e-12) FAIL_CHECK("box " << b << " reversed " << b_flipped << ": " << test::describe(p, t));
  }
  WARN(compared << " FC grasps: max change under the transforms " << worst);
  CHECK(compared > test::cases(400) / 5);
  // An explicit torque_scale is a length: scaling the problem keeps epsilon
  // only when it is scaled too.
  Problem p = test::square_opposite_fingers(2.0, 0.5);
  p.torque_scale = 0.7;
  Problem big = test::transformed(p, {3.0, 0.0, Vec2::Zero()});
  const double e = grasp_quality(build_grasp_model(p), torque_scale(p), {1.0, 1.0}).epsilon;
  big.torque_scale = 2.1;
  CHECK(std::abs(grasp_quality(build_grasp_model(big), torque_scale(big), {3.0, 3.0}).epsilon - e) <= 1e-15);
  big.torque_scale = 0.7;
  CHECK(std::abs(grasp_quality(build_grasp_model(big), torque_scale(big), {3.0, 3.0}).epsilon - e) > 1e-3);
}

TEST_CASE("torque_scale is read, validated and written back", "[quality]") {
  nlohmann::json j = to_json(test::square_opposite_fingers(2.0, 0.5));
  CHECK(j.find("torque_scale") == j.end());
  CHECK(torque_scale(parse_problem(j, "x")) == parse_problem(j, "x").length_scale());
  j["torque_scale"] = 0.25;
  const Problem p = parse_problem(j, "x");
  CHECK(p.torque_scale == 0.25);
  CHECK(torque_scale(p) == 0.25);
  CHECK(to_json(p)["torque_scale"] == 0.25);
  for (const nlohmann::json& bad : {nlohmann::json(0.0), nlohmann::json(-1.0), nlohmann::json("big")}) {
    j["torque_scale"] = bad;
    CAPTURE(bad);
    try {
      parse_problem(j, "x");
      FAIL("accepted");
    } catch (const InputError& e) {
      CHECK(e.field() == "torque_scale");
    }
  }
  Problem q = p;
  q.torque_scale = INFINITY;
  CHECK_THROWS_AS(validate(q), InputError);
}

TEST_CASE("solve reports the worst quality of its regions, and the result file keeps it", "[quality]") {
  for (const char* name : {"square-pinwheel.json", "square-friction-mu0.5.json", "global-triangle-three-friction.json"}) {
    const Problem p = load_problem(test::source_dir() + "/problems/" + name);
    CAPTURE(name);
    for (Method m : kAllMethods) {
      const Result r = solve(p, m);
      if (r.status != Status::found) {
        CHECK(!r.quality);
        continue;
      }
      REQUIRE(r.quality);
      const BoxQuality expected = box_quality(ClosureModel(build_grasp_model(p)), torque_scale(p), box_of(r.regions));
      CHECK(r.quality->epsilon == expected.epsilon);
      CHECK(r.quality->grasp == expected.grasp);
      CHECK(r.quality->torque_scale == torque_scale(p));
      const Result back = parse_result(nlohmann::json::parse(to_json(r, p).dump()), p);
      REQUIRE(back.quality);
      CHECK(back.quality->epsilon == r.quality->epsilon);
      CHECK(back.quality->grasp == r.quality->grasp);
      CHECK(back.quality->direction == r.quality->direction);
    }
  }
}

TEST_CASE("solve computes the quality only when asked for, or when min_quality holds the regions to it", "[quality]") {
  for (const char* name : {"square-pinwheel.json", "square-friction-mu0.5.json", "global-triangle-three-friction.json",
                           "bench/star-mu0.02-N8.json"}) {
    const Problem p = load_problem(test::source_dir() + "/problems/" + name);
    CAPTURE(name);
    for (Method m : kAllMethods) {
      CAPTURE(to_string(m));
      const Result with = solve(p, m), without = solve(p, m, SolveOptions{false});
      // The same answer, certified alike, without the quality.
      REQUIRE(without.status == with.status);
      CHECK(without.certified == with.certified);
      REQUIRE(without.regions.size() == with.regions.size());
      for (std::size_t i = 0; i < with.regions.size(); ++i) {
        CHECK(without.regions[i].s.lo == with.regions[i].s.lo);
        CHECK(without.regions[i].s.hi == with.regions[i].s.hi);
      }
      CHECK(!without.quality);
      CHECK(to_json(without, p).count("quality") == 0);
      CHECK(bool(with.quality) == (with.status == Status::found));
    }
    if (p.fingers.size() > 4) continue;  // the threshold stage is slow at N = 8
    Problem held = p;
    held.min_quality = 0.02;
    const Result r = solve(held, Method::global, SolveOptions{false});
    REQUIRE(r.status == Status::found);  // each of the three keeps regions at 0.02
    REQUIRE(r.quality);  // the regions are held to min_quality: it is computed
    CHECK(r.quality->epsilon >= 0.02);
  }
  // On faces the grown regions' certificate computes it: the result has it.
  const Problem faces = test::disk_problem({test::on_face(236, 19), test::on_face(108, 147)});
  const Result on_faces = solve(faces, Method::global, SolveOptions{false});
  REQUIRE(on_faces.status == Status::found);
  CHECK(on_faces.quality);
  CHECK(on_faces.min_length() == solve(faces, Method::global).min_length());
}
