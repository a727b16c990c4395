// The box quality (box_quality, quality.hpp) against an oracle that does
// not share its theorem: the least qhull quality over every corner of the
// box (support/wrench_hull.hpp). The worst grasp of a box is a corner
// (docs/quality.md, Theorem 2: min over the box = min(eps_up(A), eps_down(B))
// >= min(eps(A), eps(B)), and A, B are grasps of the box), so the two agree
// whichever hemisphere binds; the boxes are asymmetric on purpose, so that
// it is sometimes the upper hemisphere at the low corner and sometimes the
// lower one at the high corner, and each test case sees both (counted).
// Also: hemisphere minima that lie on the equator, in closed form.

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "closure/closure_model.hpp"
#include "model/wrench_vectors.hpp"
#include "quality/quality.hpp"
#include "support/closed_forms.hpp"
#include "support/random_problems.hpp"
#include "support/transforms.hpp"
#include "support/wrench_hull.hpp"

using namespace fcregions;
using namespace fcregions::test;

namespace {

// qhull's quality of the grasp t with torques over rho (by default L, the
// quality's rho when the problem sets no torque_scale), 0 when not FC.
double qhull_epsilon(const GraspModel& model, const std::vector<double>& t, double rho = 0) {
  std::vector<Eigen::Vector3d> w = scaled_wrenches(model, t);
  if (rho > 0)
    for (Eigen::Vector3d& x : w) x.z() *= model.length_scale / rho;
  return std::max(0.0, hull_quality(w));
}

std::string show(const std::vector<Interval>& box) {
  std::ostringstream os;
  os.precision(17);
  for (const Interval& iv : box) os << "[" << iv.lo << ", " << iv.hi << "] ";
  return os.str();
}

struct Binding {
  int low = 0, high = 0;  // boxes whose worst corner is the all-lower-ends / all-upper-ends one
};

// box_quality against the least qhull quality over the corners, and the
// corner it reports against qhull's quality there; which extreme corner
// qhull finds worst is counted.
void check_box(const Problem& p, const std::vector<Interval>& box, Binding& binding) {
  const GraspModel model = build_grasp_model(p);
  const double rho = p.torque_scale.value_or(model.length_scale);
  const ClosureModel closure(model);
  const std::size_t n = box.size();
  double least = INFINITY;
  std::vector<double> lows, highs;
  for (const Interval& iv : box) {
    lows.push_back(iv.lo);
    highs.push_back(iv.hi);
  }
  for (std::size_t mask = 0; mask < (std::size_t{1} << n); ++mask) {
    std::vector<double> t(n);
    for (std::size_t i = 0; i < n; ++i) t[i] = mask >> i & 1 ? box[i].hi : box[i].lo;
    least = std::min(least, qhull_epsilon(model, t, rho));
  }
  const BoxQuality q = box_quality(closure, rho, box);
  INFO(describe(p, lows) << "  box " << show(box) << "  box_quality " << q.epsilon << "  qhull corner minimum "
                         << least);
  CHECK_THAT(q.epsilon, Catch::Matchers::WithinAbs(least, 1e-9));
  CHECK_THAT(qhull_epsilon(model, q.grasp, rho), Catch::Matchers::WithinAbs(least, 1e-9));
  const double at_low = qhull_epsilon(model, lows, rho), at_high = qhull_epsilon(model, highs, rho);
  if (least > 1e-6 && std::abs(at_low - at_high) > 1e-6) (at_low < at_high ? binding.low : binding.high) += 1;
}

// A box of the unit facing square (square_opposite_fingers(1, mu)) from
// the fingers' intervals.
std::vector<Interval> square_box(double lo0, double hi0, double lo1, double hi1) { return {{lo0, hi0}, {lo1, hi1}}; }

// Boxes of the facing square whose worst corner is the low one (D = t0 + t1
// - 1 most negative there: the box reaches far below D = 0 and little
// above) and the high one, for mu = 0.5 (FC iff |D| < 0.5).
const std::vector<std::vector<Interval>> kLowWorst = {square_box(0.30, 0.55, 0.45, 0.50),
                                                      square_box(0.28, 0.40, 0.40, 0.62),
                                                      square_box(0.40, 0.41, 0.35, 0.60)};
const std::vector<std::vector<Interval>> kHighWorst = {square_box(0.45, 0.70, 0.50, 0.55),
                                                       square_box(0.60, 0.72, 0.38, 0.60),
                                                       square_box(0.59, 0.60, 0.40, 0.65)};

void check_square(const Problem& p, double scale, bool clockwise) {
  // The clockwise problem is `base` reversed; its boxes are mapped the same way.
  Binding binding;
  const Problem base = transformed(square_opposite_fingers(1.0, 0.5), {scale, 0.3, Vec2(1.0, 2.0)});
  for (const auto& list : {kLowWorst, kHighWorst})
    for (const std::vector<Interval>& unit : list) {
      std::vector<Interval> box;
      for (const Interval& iv : unit) box.push_back({iv.lo * scale, iv.hi * scale});
      check_box(p, clockwise ? reversed_box(base, box) : box, binding);
    }
  // Three boxes worst at each extreme corner (the corners swap ends with
  // the orientation, not their grasps).
  CHECK(binding.low == 3);
  CHECK(binding.high == 3);
}

// Random boxes: about an FC grasp, each region a random share (up to 30 %)
// of the finger's allowed interval at a random offset. Families: 0
// friction, 1 frictionless, 2 shared edges, 3 star-shaped, 4 clockwise,
// 5 degenerate directions (degenerate_problem), 6 kinematic limits; with a
// `torque_divisor`, the problem's torque_scale is L / torque_divisor (tall
// wrench hulls, whose hemispheres bind on the equator more often).
void check_random(int family, std::uint64_t seed, double torque_divisor = 0) {
  Rng rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Binding binding;
  int boxes = 0, attempts = 0;
  const int wanted = sample_cases(40);
  while (boxes < wanted && attempts < 100 * wanted) {
    ++attempts;
    RandomProblemOptions o;
    o.fingers = 2 + static_cast<std::size_t>(attempts % 3);
    o.friction = family == 1 ? 0.0 : 0.2 + unit(rng);
    if (family == 1) o.fingers = 4 + static_cast<std::size_t>(attempts % 2);
    o.shared_edges = family == 2;
    o.convex = family != 3;
    o.kinematic_limits = family == 6;
    Problem p = family == 5 ? degenerate_problem(rng, 2 + attempts % 3, attempts % 2 == 0) : random_problem(rng, o);
    if (family == 4) p = reversed(p);
    if (torque_divisor > 0) p.torque_scale = p.length_scale() / torque_divisor;
    bool reachable = true;
    for (std::size_t i = 0; i < p.fingers.size(); ++i) reachable = reachable && p.allowed(i).has_value();
    if (!reachable) continue;
    const GraspModel model = build_grasp_model(p);
    const std::vector<double> c = random_grasp(rng, p);
    if (qhull_epsilon(model, c) < 1e-3) continue;
    std::vector<Interval> box;
    for (std::size_t i = 0; i < c.size(); ++i) {
      const Interval a = *p.allowed(i);
      const double length = 0.3 * unit(rng) * a.length(), before = unit(rng) * length;
      box.push_back({std::max(a.lo, c[i] - before), std::min(a.hi, c[i] - before + length)});
    }
    ++boxes;
    check_box(p, box, binding);
  }
  INFO("boxes " << boxes << " of " << attempts << " attempts; worst at the low corner " << binding.low
                << ", at the high corner " << binding.high);
  CHECK(boxes == wanted);
  CHECK(binding.low >= wanted / 6);
  CHECK(binding.high >= wanted / 6);
}

}  // namespace

TEST_CASE("box quality is qhull's corner minimum on asymmetric boxes of the facing square", "[quality]") {
  check_square(square_opposite_fingers(1.0, 0.5), 1.0, false);
}

TEST_CASE("box quality is qhull's corner minimum on asymmetric boxes of the turned square, clockwise", "[quality]") {
  const Problem base = transformed(square_opposite_fingers(1.0, 0.5), {7.0, 0.3, Vec2(1.0, 2.0)});
  check_square(reversed(base), 7.0, true);
}

TEST_CASE("box quality is qhull's corner minimum on random boxes: friction", "[quality]") { check_random(0, 2711); }
TEST_CASE("box quality is qhull's corner minimum on random boxes: frictionless", "[quality]") {
  check_random(1, 2712);
}
TEST_CASE("box quality is qhull's corner minimum on random boxes: shared edges", "[quality]") {
  check_random(2, 2713);
}
TEST_CASE("box quality is qhull's corner minimum on random boxes: star-shaped polygons", "[quality]") {
  check_random(3, 2714);
}
TEST_CASE("box quality is qhull's corner minimum on random boxes: clockwise polygons", "[quality]") {
  check_random(4, 2715);
}
TEST_CASE("box quality is qhull's corner minimum on random boxes: parallel edges, several fingers per edge",
          "[quality]") {
  check_random(5, 2716);
}
TEST_CASE("box quality is qhull's corner minimum on random boxes: reach intervals and workspaces", "[quality]") {
  check_random(6, 2717);
}
TEST_CASE("box quality is qhull's corner minimum on random boxes: friction, torque scale L / 5", "[quality]") {
  check_random(0, 2718, 5);
}
TEST_CASE("box quality is qhull's corner minimum on random boxes: frictionless, torque scale L / 5", "[quality]") {
  check_random(1, 2719, 5);
}
TEST_CASE("box quality is qhull's corner minimum on random boxes: shared edges, torque scale L / 5", "[quality]") {
  check_random(2, 2720, 5);
}
TEST_CASE("box quality is qhull's corner minimum on random boxes: star-shaped, torque scale L / 20", "[quality]") {
  check_random(3, 2721, 20);
}

// Wrenches with forces at the angles `degrees` (unit) and torques `torques`.
std::vector<Eigen::Vector3d> wrench_set(const std::vector<double>& degrees, const std::vector<double>& torques) {
  std::vector<Eigen::Vector3d> w;
  for (std::size_t k = 0; k < degrees.size(); ++k) {
    const double a = degrees[k] * 3.14159265358979323846 / 180;
    w.emplace_back(std::cos(a), std::sin(a), torques[k]);
  }
  return w;
}

// For u = (u_f, u_tau) of unit length in the upper hemisphere and forces
// whose widest gap is G: h(u) >= max_j u_f . f_j + u_tau min_j tau_j >=
// |u_f| cos(G / 2) + u_tau tau_min, a linear function of (|u_f|, u_tau) on
// the quarter circle, least at an end: >= min(cos(G / 2), tau_min). So
// when every torque is at least cos(G / 2), the upper minimum is
// cos(G / 2), on the equator (attained there by the bisector of the gap);
// likewise the lower one when every torque is at most -cos(G / 2).
TEST_CASE("the upper hemisphere's minimum lies on the equator when every torque exceeds cos(G/2)", "[quality]") {
  // Gaps 100, 100, 80, 80 degrees: G = 100.
  const auto w = wrench_set({0, 100, 200, 280}, {0.9, 1.0, 2.0, 0.7});
  const Support s = min_support(w, Hemisphere::up);
  CHECK_THAT(s.value, Catch::Matchers::WithinAbs(std::cos(50 * 3.14159265358979323846 / 180), 1e-12));
  CHECK(s.direction.z() == 0);
  CHECK_THAT(equator_support(w).value, Catch::Matchers::WithinAbs(std::cos(50 * 3.14159265358979323846 / 180), 1e-15));
}

TEST_CASE("the lower hemisphere's minimum lies on the equator when every torque is below -cos(G/2)", "[quality]") {
  // Gaps 60, 150, 150: G = 150.
  const auto w = wrench_set({10, 70, 220}, {-0.3, -0.5, -1.2});
  const Support s = min_support(w, Hemisphere::down);
  CHECK_THAT(s.value, Catch::Matchers::WithinAbs(std::cos(75 * 3.14159265358979323846 / 180), 1e-12));
  CHECK(s.direction.z() == 0);
}

TEST_CASE("a hemisphere's minimum is on the equator with friction pairs of equal force", "[quality]") {
  // Two fingers on one edge and one on another: pairs of equal force, the
  // larger torque on the second of each (gaps 40, 160, 160 degrees: G = 160).
  const auto w = wrench_set({0, 0, 40, 40, 200, 200}, {0.3, 2.0, 0.4, 1.5, 0.2, 0.9});
  const Support s = min_support(w, Hemisphere::up);
  CHECK_THAT(s.value, Catch::Matchers::WithinAbs(std::cos(80 * 3.14159265358979323846 / 180), 1e-12));
  CHECK(s.direction.z() == 0);
}
