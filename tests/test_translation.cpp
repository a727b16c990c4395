// Far from the origin: random problems translated 1e6 and 1e7 away give every
// method's answer at the origin, certified.
//
// The translated problem T = round(P + shift) is not P moved: its vertices,
// centre of mass and disk centres are rounded to doubles of magnitude D,
// whose spacing u is ulp(D) (2^-33 ~ 1.2e-10 at 1e6, 2^-29 ~ 1.9e-9 at
// 1e7), so each coordinate moves by up to u / 2. Two comparisons follow.
//
// 1. T against B = T - shift, the polygon T really is, back at the origin.
//    Every shift coordinate has magnitude >= 0.38 D, far above the |p| <= 2
//    of the random problems, so by Sterbenz's lemma T - shift is computed
//    exactly: B is T moved, exactly. The library computes only with
//    differences from the centre of mass (and between vertices), and those
//    are exact and equal in T and B, so both must give bit-identical
//    answers: same status, same min length to the last bit. Any arithmetic
//    on world coordinates would show up at the level of u, ten orders above
//    the last bit of a length of order one.
// 2. T against P, the problem as generated: same status, and the method's
//    own optimum (before growing) within kRoundingGain * u / 2. Moving the
//    input points by at most u / 2 moves every line of action and every
//    edge by about as much, and a region end (where a line crosses an edge)
//    by that times a ratio of distances to sines of crossing angles, a few
//    units for these polygons. Over this test's 300 problems the largest
//    difference was 6.4 u / 2 (heuristic at 1e6; lp and optimize 3.9, global
//    3.1); the most seen in any run of an earlier version of this sequence
//    (600 problems, all of full size) was 9.3 u / 2. kRoundingGain = 100
//    leaves a factor ten over that. The grown min length is not compared
//    with P's: where a method has several equally long boxes, rounding may
//    pick another one, and their grown lengths differ by far more than any
//    rounding; in comparison 1 nothing differs, so it is compared there.
//
// Before Algorithm 2 worked relative to the centre of mass, 88 of this
// test's 2400 comparisons failed (uncertified or another status; heuristic
// and optimize, mostly at 1e7 and on the small objects).

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "io/method_details_json.hpp"
#include "model/problem_json.hpp"
#include "fcregions/solve.hpp"
#include "support/random_problems.hpp"
#include "support/transforms.hpp"

using namespace fcregions;
using namespace fcregions::test;

namespace {

constexpr double kRoundingGain = 100.0;
constexpr double kPi = 3.141592653589793;

// The method's own optimum before growing (global's result is its optimum).
double objective(const Result& r) {
  return r.method == "global" ? r.min_length() : details_json(r.details).at("subspace_min_length").get<double>();
}

// The points a problem is given by: vertices, centre of mass, disk centres.
std::vector<Vec2> input_points(const Problem& p) {
  std::vector<Vec2> v = p.polygon.vertices();
  v.push_back(p.center_of_mass);
  for (const Finger& f : p.fingers)
    if (f.workspace) v.push_back(f.workspace->center);
  return v;
}

// The largest |a - b| over the coordinates of the input points.
double largest_move(const Problem& a, const Problem& b) {
  const std::vector<Vec2> pa = input_points(a), pb = input_points(b);
  double d = 0;
  for (std::size_t k = 0; k < pa.size(); ++k) d = std::max(d, (pa[k] - pb[k]).cwiseAbs().maxCoeff());
  return d;
}

// Half the spacing of the doubles at T's largest input coordinate: the most
// rounding moves any of them.
double half_ulp(const Problem& t) {
  double m = 0;
  for (const Vec2& v : input_points(t)) m = std::max(m, v.cwiseAbs().maxCoeff());
  return (std::nextafter(m, HUGE_VAL) - m) / 2;
}

}  // namespace

TEST_CASE("problems translated 1e6 and 1e7 from the origin get the answers they get at the origin") {
  Rng rng(31);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int count = cases(300);
  int with_regions = 0;
  for (int c = 0; c < count; ++c) {
    RandomProblemOptions o;
    const bool friction = c % 2 == 0;
    o.fingers = friction ? 2 + c % 4 : 3 + c % 4;
    o.friction = friction ? 0.1 + unit(rng) : 0.0;
    o.convex = c % 4 < 2;
    o.kinematic_limits = (c / 2) % 2 == 0;
    o.shared_edges = c % 3 == 0;
    Problem p = random_problem(rng, o);
    p.min_gap = o.shared_edges ? 0.05 * (0.1 + unit(rng)) * p.length_scale() : 0.0;  // a third, where it binds
    // Half of them 1/16 the size (the object was 0.05 across), so
    // that the rounding is 16 times larger against L.
    if ((c / 4) % 2 == 1) p = transformed(p, Similarity{1.0 / 16, 0.0, Vec2::Zero()});
    // Both shift coordinates at least D sin(pi / 8) = 0.38 D.
    const double angle = (0.125 + 0.25 * unit(rng)) * kPi + kPi / 2 * std::floor(4 * unit(rng));
    for (double distance : {1e6, 1e7}) {
      const Vec2 shift = distance * Vec2(std::cos(angle), std::sin(angle));
      const Problem t = transformed(p, Similarity{1.0, 0.0, shift});
      const Problem back = transformed(t, Similarity{1.0, 0.0, -shift});
      const double rounding = half_ulp(t);
      INFO("shift " << shift << "  at the origin: " << describe(p, {})
                    << "  translated: " << to_json(t).dump());
      REQUIRE(largest_move(back, p) <= rounding);
      REQUIRE(largest_move(transformed(back, Similarity{1.0, 0.0, shift}), t) == 0);  // back is t, moved exactly
      for (Method m : kAllMethods) {
        const Result at_origin = solve(p, m), far = solve(t, m), moved_back = solve(back, m);
        INFO(to_string(m) << ": at the origin " << at_origin.reason << "  far " << far.reason);
        REQUIRE(far.status == moved_back.status);
        REQUIRE(far.status == at_origin.status);
        if (far.status != Status::found) continue;
        with_regions += m == Method::lp && distance == 1e6;
        CHECK(far.certified);
        CHECK(moved_back.certified);
        CHECK(far.min_length() == moved_back.min_length());
        CHECK(std::abs(objective(far) - objective(at_origin)) <= kRoundingGain * rounding);
      }
    }
  }
  // Enough of them have regions for the comparison to mean something.
  CHECK(with_regions >= count / 3);
}
