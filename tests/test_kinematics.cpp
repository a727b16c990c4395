// The kinematics kernels (src/kinematics.hpp, docs/kinematics.md):
// annulus pieces against closed forms and direct point distances; the
// largest and smallest fingertip distance over a box against brute-force
// grids and a nested golden-section search; the NLopt constraints against
// the kernels and their gradients against central differences; the square
// with a maximum opening against its closed form.

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "fcregions/closure.hpp"
#include "geometry/kinematics.hpp"
#include "base/tolerance.hpp"
#include "support/closed_forms.hpp"
#include "support/random_problems.hpp"

using namespace fcregions;
using namespace fcregions::kinematics;
using test::Rng;

namespace {

Edge make_edge(const Vec2& a, const Vec2& b) {
  Edge e;
  e.start = a;
  e.end = b;
  e.length = (b - a).norm();
  e.direction = (b - a) / e.length;
  e.inward = Vec2(-e.direction.y(), e.direction.x());
  return e;
}

std::string show(const Vec2& v) {
  std::ostringstream os;
  os.precision(17);
  os << "(" << v.x() << ", " << v.y() << ")";
  return os.str();
}

std::string show(const Interval& r) {
  std::ostringstream os;
  os.precision(17);
  os << "[" << r.lo << ", " << r.hi << "]";
  return os.str();
}

// A pair of regions as the failing case prints it.
std::string describe(const Edge& e_i, const Interval& r_i, const Edge& e_j, const Interval& r_j) {
  return "edge i " + show(e_i.start) + " -> " + show(e_i.end) + " region " + show(r_i) + "; edge j " +
         show(e_j.start) + " -> " + show(e_j.end) + " region " + show(r_j);
}

double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

Vec2 random_point(Rng& rng, double half_width) {
  return {uniform(rng, -half_width, half_width), uniform(rng, -half_width, half_width)};
}

bool within(const std::vector<Interval>& pieces, double s) {
  for (const Interval& p : pieces)
    if (p.lo <= s && s <= p.hi) return true;
  return false;
}

bool same(const std::vector<Interval>& got, const std::vector<Interval>& want, double tol) {
  if (got.size() != want.size()) return false;
  for (std::size_t k = 0; k < got.size(); ++k)
    if (std::abs(got[k].lo - want[k].lo) > tol || std::abs(got[k].hi - want[k].hi) > tol) return false;
  return true;
}

std::string show(const std::vector<Interval>& pieces) {
  std::string s;
  for (const Interval& p : pieces) s += show(p) + " ";
  return s.empty() ? "none" : s;
}

}  // namespace

TEST_CASE("annulus pieces of a two-link finger: closed forms and every degenerate case", "[kinematics]") {
  // Edge y = 0 from (0, 0) to (40, 0), base at (20, H). The fingertip of
  // links l1, l2 lies at distances [|l1 - l2|, l1 + l2] from the base, on the
  // line at s = 20 +- sqrt(rho^2 - H^2): with H = 12, l1 = 16.5, l2 = 3.5 the
  // circles r = 13, R = 20 give 20 +- 5 and 20 +- 16 (and H = 3 with circles
  // of radius 5 give 20 +- 4).
  const Edge e = make_edge({0, 0}, {40, 0});
  const Interval edge{0, 40};
  auto pieces = [&](double h, double r, double big_r, Interval in) {
    return annulus_pieces(e, Annulus{Vec2(20, h), r, big_r}, in);
  };
  struct Case {
    const char* what;
    double h, r, big_r;
    Interval in;
    std::vector<Interval> want;
  };
  const std::vector<Case> cases{
      {"two pieces", 12, 16.5 - 3.5, 16.5 + 3.5, edge, {{4, 15}, {25, 36}}},
      {"reach cuts both", 12, 13, 20, {10, 30}, {{10, 15}, {25, 30}}},
      {"reach inside the hole", 12, 13, 20, {17, 23}, {}},
      {"reach keeps one piece", 12, 13, 20, {0, 20}, {{4, 15}}},
      {"reach ends on a piece's end: a point", 12, 13, 20, {15, 20}, {{15, 15}}},
      {"r = 0 is the disk", 3, 0, 5, edge, {{16, 24}}},
      {"r = R: two points", 3, 5, 5, edge, {{16, 16}, {24, 24}}},
      {"inner circle tangent: no hole", 3, 3, 5, edge, {{16, 24}}},
      {"inner circle passes the line by less than kClip * |edge|: no hole", 3 - 1e-12, 3, 5, edge, {{16, 24}}},
      {"centre on the line", 0, 3, 5, edge, {{15, 17}, {23, 25}}},
      {"centre on the line, r = 0", 0, 0, 5, edge, {{15, 25}}},
      {"outer circle tangent: one point", 5, 2, 5, edge, {{20, 20}}},
      {"outer circle misses the line by less than kClip * |edge|: a point", 5 + 1e-12, 2, 5, edge, {{20, 20}}},
      {"annulus misses the line", 6, 2, 5, edge, {}},
      {"annulus beyond the reach's end", 12, 13, 20, {0, 3}, {}},
      {"a point annulus at the foot, r = R = H", 3, 3, 3, edge, {{20, 20}}},
  };
  for (const Case& c : cases) {
    const std::vector<Interval> got = pieces(c.h, c.r, c.big_r, c.in);
    INFO(c.what << ": got " << show(got) << ", want " << show(c.want));
    CHECK(same(got, c.want, 1e-9));
  }
  // r = 0 agrees with disk_chord (which Problem::allowed uses) exactly.
  for (double h : {0.0, 1.0, 4.9, 5.0}) {
    const std::optional<Interval> chord = disk_chord(e, Vec2(20, h), 5);
    REQUIRE(chord);
    const std::vector<Interval> got = pieces(h, 0, 5, {-1e9, 1e9});
    REQUIRE(got.size() == 1);
    CHECK(got[0].lo == chord->lo);
    CHECK(got[0].hi == chord->hi);
  }
}

TEST_CASE("annulus pieces hold exactly the points at a distance in [r, R]", "[kinematics]") {
  // Seeded random edges and annuli, with the degenerate families on purpose:
  // a line through the hole, r = 0, r = R, centre on the line, inner and
  // outer circle tangent. Each
  // piece end inside `within` lies on one of the circles; every sampled
  // point clearly inside the annulus is in a piece, every point clearly
  // outside is in none (distances by direct evaluation |p(s) - c|).
  Rng rng(12);
  const int n = test::cases(3000);
  int two_pieces = 0, points = 0;
  for (int k = 0; k < n; ++k) {
    const Edge e = make_edge(random_point(rng, 5), random_point(rng, 5));
    const Vec2 normal(-e.direction.y(), e.direction.x());
    const double foot = uniform(rng, -0.5, 1.5) * e.length;
    double h = uniform(rng, 0, 4), r = uniform(rng, 0, 4), big_r = r + uniform(rng, 0, 4);
    switch (k % 6) {
      case 0: h = uniform(rng, 0, r); break;  // the line crosses the hole
      case 1: r = 0; break;
      case 2: big_r = r; break;
      case 3: h = 0; break;
      case 4: h = r; break;
      case 5: h = big_r; break;
    }
    const Annulus a{e.start + foot * e.direction + h * normal, r, big_r};
    const Interval in = k % 2 ? Interval{0, e.length} : Interval{uniform(rng, 0, 0.5) * e.length, e.length};
    const std::vector<Interval> got = annulus_pieces(e, a, in);
    INFO("edge " << show(e.start) << " -> " << show(e.end) << ", annulus at " << show(a.center) << " radii ["
                 << a.inner_radius << ", " << a.radius << "], within " << show(in) << ": " << show(got));
    REQUIRE(got.size() <= 2);
    two_pieces += got.size() == 2;
    for (std::size_t p = 0; p < got.size(); ++p) {
      REQUIRE(got[p].lo <= got[p].hi);
      points += got[p].lo == got[p].hi;
      if (p == 1) REQUIRE(got[0].hi < got[1].lo);
      for (double s : {got[p].lo, got[p].hi}) {
        CHECK(in.lo <= s);
        CHECK(s <= in.hi);
        if (s == in.lo || s == in.hi) continue;
        const double d = (e.point_at(s) - a.center).norm();
        CHECK(std::min(std::abs(d - a.inner_radius), std::abs(d - a.radius)) <= 1e-12 * 10);
      }
    }
    // Above the tangency slack tol::kClip * |edge| and rounding, far below the random features.
    const double slack = 10 * tol::kClip * e.length;
    for (int t = 0; t <= 200; ++t) {
      const double s = std::min(in.lo + (in.hi - in.lo) * t / 200, in.hi);
      const double d = (e.point_at(s) - a.center).norm();
      if (d > a.inner_radius + slack && d < a.radius - slack) CHECK(within(got, s));
      if (d < a.inner_radius - slack || d > a.radius + slack) CHECK_FALSE(within(got, s));
    }
  }
  CHECK(two_pieces > n / 30);
  CHECK(points > 0);
  WARN(n << " random annuli: " << two_pieces << " with two pieces, " << points << " pieces that are points");
}

namespace {

// Random region pairs, by family: generic, parallel, collinear, one edge,
// touching (an end of j on segment i), sharing a vertex, crossing, and
// zero-length regions.
struct Pair {
  Edge e_i, e_j;
  Interval r_i, r_j;
};

Interval random_region(Rng& rng, const Edge& e) {
  double a = uniform(rng, 0, e.length), b = uniform(rng, 0, e.length);
  if (a > b) std::swap(a, b);
  return {a, b};
}

Pair random_pair(Rng& rng, int family) {
  const Edge e_i = make_edge(random_point(rng, 5), random_point(rng, 5));
  const Interval r_i = random_region(rng, e_i);
  const double sign = uniform(rng, 0, 1) < 0.5 ? -1 : 1;
  const double len = uniform(rng, 0.5, 8);
  Edge e_j = make_edge(random_point(rng, 5), random_point(rng, 5));
  switch (family) {
    case 1: {  // parallel, either way
      const Vec2 a = random_point(rng, 5);
      e_j = make_edge(a, a + sign * len * e_i.direction);
      break;
    }
    case 2: {  // collinear
      const Vec2 a = e_i.start + uniform(rng, -5, 5) * e_i.direction;
      e_j = make_edge(a, a + sign * len * e_i.direction);
      break;
    }
    case 3: e_j = e_i; break;
    case 4: {  // an end of j's region on i's region
      const Vec2 a = e_i.point_at(uniform(rng, r_i.lo, r_i.hi));
      e_j = make_edge(a, random_point(rng, 5));
      return {e_i, e_j, r_i, {0, uniform(rng, 0, e_j.length)}};
    }
    case 5: {  // adjacent edges of a polygon sharing a vertex, both regions reaching it
      e_j = make_edge(e_i.end, random_point(rng, 5));
      return {e_i, e_j, {uniform(rng, 0, e_i.length), e_i.length}, {0, uniform(rng, 0, e_j.length)}};
    }
    case 6: {  // crossing at x
      const Vec2 x = e_i.point_at(uniform(rng, r_i.lo, r_i.hi));
      const double angle = uniform(rng, 0, M_PI), before = uniform(rng, 0.1, 4);
      const Vec2 d(std::cos(angle), std::sin(angle));
      e_j = make_edge(x - before * d, x + uniform(rng, 0.1, 4) * d);
      return {e_i, e_j, r_i, {uniform(rng, 0, before), uniform(rng, before, e_j.length)}};
    }
    case 7: {  // zero-length regions
      const double s_i = uniform(rng, 0, e_i.length), s_j = uniform(rng, 0, e_j.length);
      return {e_i, e_j, {s_i, s_i}, sign > 0 ? Interval{s_j, s_j} : random_region(rng, e_j)};
    }
  }
  return {e_i, e_j, r_i, random_region(rng, e_j)};
}

// min over [lo, hi] of a convex f by golden sections: its value.
template <class F>
double golden_min(F f, double lo, double hi) {
  const double g = (std::sqrt(5.0) - 1) / 2;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 90; ++it) {
    if (f1 <= f2) {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = f(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = f(x2);
    }
  }
  return std::min({f1, f2, f(lo), f(hi)});
}

bool in_box(const PairGrasp& g, const Interval& r_i, const Interval& r_j) {
  return r_i.lo <= g.s_i && g.s_i <= r_i.hi && r_j.lo <= g.s_j && g.s_j <= r_j.hi;
}

}  // namespace

TEST_CASE("the largest and smallest distance over a box against grids and golden sections", "[kinematics]") {
  // The grid holds the corners, so its largest distance is the corners'
  // unless the distance is not convex. The smallest distance is at most the
  // grid's and at least the grid's minus half a cell in each coordinate (the
  // distance is 1-Lipschitz in each contact point), and equals the nested
  // golden-section minimum of the convex distance (inner: over s_j; outer:
  // over s_i of that partial minimum, convex too).
  Rng rng(1212);
  const int n = test::cases(4000);
  const int grid = 40;
  const double tol = 1e-11;  // rounding on coordinates of size 10
  double worst_golden = 0;
  int zero = 0;
  for (int k = 0; k < n; ++k) {
    const Pair c = random_pair(rng, k % 8);
    INFO("case " << k << " (family " << k % 8 << "): " << describe(c.e_i, c.r_i, c.e_j, c.r_j));
    const Extreme hi = max_distance(c.e_i, c.r_i, c.e_j, c.r_j), lo = min_distance(c.e_i, c.r_i, c.e_j, c.r_j);
    REQUIRE(in_box(hi.grasp, c.r_i, c.r_j));
    REQUIRE(in_box(lo.grasp, c.r_i, c.r_j));
    CHECK(hi.distance == distance(c.e_i, hi.grasp.s_i, c.e_j, hi.grasp.s_j));
    CHECK(std::abs(lo.distance - distance(c.e_i, lo.grasp.s_i, c.e_j, lo.grasp.s_j)) <= tol);
    double grid_max = 0, grid_min = HUGE_VAL;
    for (int a = 0; a <= grid; ++a)
      for (int b = 0; b <= grid; ++b) {
        const double s_i = c.r_i.lo + c.r_i.length() * a / grid, s_j = c.r_j.lo + c.r_j.length() * b / grid;
        const double d = (c.e_i.point_at(s_i) - c.e_j.point_at(s_j)).norm();
        grid_max = std::max(grid_max, d);
        grid_min = std::min(grid_min, d);
      }
    CHECK(std::abs(grid_max - hi.distance) <= tol);
    CHECK(lo.distance <= grid_min + tol);
    CHECK(lo.distance >= grid_min - (c.r_i.length() + c.r_j.length()) / (2 * grid) - tol);
    auto over_j = [&](double s_i) {
      return golden_min([&](double s_j) { return (c.e_i.point_at(s_i) - c.e_j.point_at(s_j)).norm(); }, c.r_j.lo,
                        c.r_j.hi);
    };
    const double golden = golden_min(over_j, c.r_i.lo, c.r_i.hi);
    CHECK(std::abs(golden - lo.distance) <= 1e-7);
    worst_golden = std::max(worst_golden, std::abs(golden - lo.distance));
    zero += lo.distance <= tol;
  }
  CAPTURE(worst_golden, zero);
  CHECK(zero >= n * 3 / 8);  // one edge (often), touching, shared vertex, crossing
  WARN("largest |golden section - min_distance| over " << n << " pairs: " << worst_golden << "; " << zero
                                                        << " pairs at distance 0");
}

TEST_CASE("the smallest distance in closed form: crossing, parallel, one edge, a shared corner", "[kinematics]") {
  // An X: (0, 0) -> (4, 4) and (0, 4) -> (4, 0) cross at (2, 2), s = 2 sqrt 2 on both.
  const Edge up = make_edge({0, 0}, {4, 4}), down = make_edge({0, 4}, {4, 0});
  const double len = 4 * std::sqrt(2.0), mid = len / 2;
  const Extreme x = min_distance(up, {0, len}, down, {0, len});
  CHECK(x.distance <= 1e-15);
  CHECK(std::abs(x.grasp.s_i - mid) <= 1e-14);
  CHECK(std::abs(x.grasp.s_j - mid) <= 1e-14);
  // The same X cut short of the crossing on one segment: the nearest point
  // of `down` to the end (1, 1) of up's region [0, sqrt 2] is (2, 2), at sqrt 2.
  const Extreme short_x = min_distance(up, {0, std::sqrt(2.0)}, down, {0, len});
  CHECK(std::abs(short_x.distance - std::sqrt(2.0)) <= 1e-15);
  CHECK(short_x.grasp.s_i == std::sqrt(2.0));
  CHECK(std::abs(short_x.grasp.s_j - mid) <= 1e-14);
  // Parallel and opposite: y = 0 running right and y = 3 running left; x
  // ranges [1, 2] and [5, 6] are 3 apart along, 3 across.
  const Edge bottom = make_edge({0, 0}, {10, 0}), top = make_edge({10, 3}, {0, 3});
  CHECK(std::abs(min_distance(bottom, {1, 2}, top, {4, 5}).distance - std::hypot(3.0, 3.0)) <= 1e-15);
  CHECK(min_distance(bottom, {1, 7}, top, {4, 5}).distance == 3);  // overlapping x ranges
  // One edge: the gap between the regions, zero when they overlap.
  CHECK(min_distance(bottom, {1, 2}, bottom, {4.5, 6}).distance == 2.5);
  CHECK(min_distance(bottom, {1, 5}, bottom, {4.5, 6}).distance == 0);
  CHECK(min_distance(bottom, {4.5, 6}, bottom, {1, 2}).distance == 2.5);
  // Square [0, 2]^2, bottom edge (s = x) and right edge (s = y): the regions
  // are b_i away from the corner and a_j above it at their nearest ends, and
  // the largest distance is between the far ends.
  const Edge e0 = make_edge({0, 0}, {2, 0}), e1 = make_edge({2, 0}, {2, 2});
  const Extreme near = min_distance(e0, {0.5, 1.5}, e1, {0.25, 1}), far = max_distance(e0, {0.5, 1.5}, e1, {0.25, 1});
  CHECK(std::abs(near.distance - std::hypot(0.5, 0.25)) <= 1e-15);
  CHECK((near.grasp.s_i == 1.5 && near.grasp.s_j == 0.25));
  CHECK(std::abs(far.distance - std::hypot(1.5, 1.0)) <= 1e-15);
  CHECK((far.grasp.s_i == 0.5 && far.grasp.s_j == 1));
  CHECK(min_distance(e0, {0.5, 2}, e1, {0, 1}).distance == 0);  // both reach the corner
  // Zero-length regions: the distance between two points.
  CHECK(min_distance(e0, {1, 1}, e1, {1, 1}).distance == std::hypot(1.0, 1.0));
  CHECK(max_distance(e0, {1, 1}, e1, {1, 1}).distance == std::hypot(1.0, 1.0));
}

namespace {

// Central differences of constraint k of `f` in each region end.
template <class F>
std::array<double, 4> central_differences(F f, const Pair& c, int k, double step) {
  std::array<double, 4> out{};
  for (int v = 0; v < 4; ++v) {
    Pair plus = c, minus = c;
    double* ends_plus[4] = {&plus.r_i.lo, &plus.r_i.hi, &plus.r_j.lo, &plus.r_j.hi};
    double* ends_minus[4] = {&minus.r_i.lo, &minus.r_i.hi, &minus.r_j.lo, &minus.r_j.hi};
    *ends_plus[v] += step;
    *ends_minus[v] -= step;
    out[v] = (f(plus)[k].value - f(minus)[k].value) / (2 * step);
  }
  return out;
}

}  // namespace

TEST_CASE("distance constraints: values against the kernels, gradients against central differences",
          "[kinematics]") {
  // Region pairs on the edges of random star-shaped polygons (one edge or
  // two; adjacent ones share a vertex), the setting in which the four side
  // constraints are equivalent to min distance >= d: the largest value of
  // the four is d^2 - min_distance^2 exactly when the segments do not cross,
  // and max distance <= D likewise.
  Rng rng(121212);
  const int n = test::cases(2000);
  const double step = 1e-6;
  double worst_upper = 0, worst_lower = 0;
  for (int k = 0; k < n; ++k) {
    const Polygon poly(test::random_star_polygon(rng, 3 + k % 6));
    const std::size_t ei = rng() % poly.size(), ej = k % 4 == 0 ? ei : rng() % poly.size();
    Pair c{poly.edge(ei), poly.edge(ej), random_region(rng, poly.edge(ei)), random_region(rng, poly.edge(ej))};
    if (k % 8 == 1 && c.e_i.end == c.e_j.start) c.r_i.hi = c.e_i.length, c.r_j.lo = 0;  // both at the vertex
    const double min = uniform(rng, 0, 1), max = uniform(rng, 0.5, 3);
    INFO("case " << k << ": " << describe(c.e_i, c.r_i, c.e_j, c.r_j) << ", min " << min << ", max " << max);
    auto upper = [&](const Pair& p) { return max_distance_constraints(p.e_i, p.r_i, p.e_j, p.r_j, max); };
    auto lower = [&](const Pair& p) { return min_distance_constraints(p.e_i, p.r_i, p.e_j, p.r_j, min); };
    const std::array<Constraint, 4> up = upper(c), low = lower(c);
    double up_value = -HUGE_VAL, low_value = -HUGE_VAL;
    for (int q = 0; q < 4; ++q) up_value = std::max(up_value, up[q].value), low_value = std::max(low_value, low[q].value);
    const double hi = max_distance(c.e_i, c.r_i, c.e_j, c.r_j).distance;
    const double lo = min_distance(c.e_i, c.r_i, c.e_j, c.r_j).distance;
    CHECK(std::abs(up_value - (hi * hi - max * max)) <= 1e-12);
    CHECK(std::abs(low_value - (min * min - lo * lo)) <= 1e-12);
    for (int q = 0; q < 4; ++q) {
      const std::array<double, 4> fd_up = central_differences(upper, c, q, step);
      const std::array<double, 4> fd_low = central_differences(lower, c, q, step);
      for (int v = 0; v < 4; ++v) {
        CAPTURE(q, v, up[q].gradient[v], fd_up[v], low[q].gradient[v], fd_low[v]);
        CHECK(std::abs(up[q].gradient[v] - fd_up[v]) <= 1e-6);
        // C^1 only: a difference across a jump of the second derivative errs
        // by at most the step times the jump (at most 2 here).
        CHECK(std::abs(low[q].gradient[v] - fd_low[v]) <= 1e-6 + 2 * step);
        worst_upper = std::max(worst_upper, std::abs(up[q].gradient[v] - fd_up[v]));
        worst_lower = std::max(worst_lower, std::abs(low[q].gradient[v] - fd_low[v]));
      }
    }
  }
  WARN("largest |gradient - central difference| over " << n << " pairs x 4 constraints x 4 ends: "
                                                         << worst_upper << " (max distance), " << worst_lower
                                                         << " (min distance, step " << step << ")");
}

TEST_CASE("two fingers across a square with a maximum opening D: min(mu w, sqrt(D^2 - w^2))", "[kinematics]") {
  // Square [0, w]^2, finger 0 on the right edge (s = y), finger 1 on the left
  // one (s = w - y). Every grasp of equal regions [c0, c0 + l] and
  // [c1, c1 + l] (in y) is FC iff l + |c0 - c1| <= mu w, and its opening
  // sqrt(w^2 + (y0 - y1)^2) is largest at the corner pairs (low end of one,
  // high end of the other): sqrt(w^2 + (l + |c0 - c1|)^2) <= D. So aligned
  // regions are best and l* = min(mu w, sqrt(D^2 - w^2), w); none for D < w.
  // The test finds l* with the library's exact box certificate and
  // max_distance, by bisection over aligned regions, and checks that no
  // placement of regions 1e-4 longer passes.
  for (const double w : {1.0, 2.0})
    for (const double mu : {0.3, 0.7, 2.0})
      for (const double ratio : {1.02, 1.2, 1.4}) {
        const double D = ratio * w, expected = std::min({mu * w, std::sqrt(D * D - w * w), w});
        const Problem p = test::square_opposite_fingers(w, mu);
        const GraspModel model = build_grasp_model(p);
        const Edge &right = p.polygon.edge(1), &left = p.polygon.edge(3);
        auto passes = [&](double c0, double c1, double l) {
          const std::vector<Interval> box{{c0, c0 + l}, {w - c1 - l, w - c1}};
          return max_distance(right, box[0], left, box[1]).distance <= D &&
                 certify_box(model, box).closure != Closure::not_fc;
        };
        CAPTURE(w, mu, D, expected);
        double lo = 0, hi = w;
        for (int it = 0; it < 60; ++it) {
          const double l = (lo + hi) / 2;
          (passes((w - l) / 2, (w - l) / 2, l) ? lo : hi) = l;
        }
        CHECK(std::abs(lo - expected) <= 1e-8 * w);
        const double longer = expected * (1 + 1e-4);
        bool any = false;
        for (int a = 0; a <= 20; ++a)
          for (int b = 0; b <= 20; ++b) any = any || passes((w - longer) * a / 20, (w - longer) * b / 20, longer);
        CHECK_FALSE(any);
        // The opening binds at the corner pairs low y of one, high y of the
        // other: (a_0, a_1) and (b_0, b_1) in arc length, as the left edge
        // runs down.
        const double l = std::sqrt(D * D - w * w), c = (w - l) / 2;
        const Extreme e = max_distance(right, {c, c + l}, left, {c, c + l});
        CHECK(std::abs(e.distance - D) <= 1e-14 * w);
        CHECK((e.grasp.s_i == c) == (e.grasp.s_j == c));
      }
  // D < w: no grasp at all, whatever the regions: the edges are w apart.
  const Problem p = test::square_opposite_fingers(2.0, 0.5);
  CHECK(min_distance(p.polygon.edge(1), {0, 2}, p.polygon.edge(3), {0, 2}).distance == 2);
}

TEST_CASE("fingertip distances far from the origin: the kernels form offsets from the edges' starts", "[kinematics]") {
  // The same pairs translated by (1e6, -1e6): only the inputs' own rounding
  // (ulps of 1e6, about 1e-10) moves the distances; nothing cancels further.
  Rng rng(1213);
  const Vec2 shift(1e6, -1e6);
  double worst = 0;
  for (int k = 0; k < test::cases(2000); ++k) {
    const Pair c = random_pair(rng, k % 8);
    const Edge far_i = make_edge(c.e_i.start + shift, c.e_i.end + shift);
    const Edge far_j = make_edge(c.e_j.start + shift, c.e_j.end + shift);
    INFO("case " << k << ": " << describe(c.e_i, c.r_i, c.e_j, c.r_j));
    for (const bool largest : {true, false}) {
      auto extreme = largest ? max_distance : min_distance;
      const double near = extreme(c.e_i, c.r_i, c.e_j, c.r_j).distance;
      const double far = extreme(far_i, c.r_i, far_j, c.r_j).distance;
      CHECK(std::abs(near - far) <= 1e-8);
      worst = std::max(worst, std::abs(near - far));
    }
  }
  WARN("largest change of a distance under a translation by 1e6: " << worst);
}

TEST_CASE("in the region ends, max-distance constraints are convex and min-distance constraints concave",
          "[kinematics]") {
  // docs/kinematics.md, section 4: each corner's |v|^2 is a convex quadratic
  // and each side's phi a partial minimum of one, so the tangent planes of
  // the corner constraints lie below them (valid cuts) and those of the side
  // constraints above them (d^2 - phi <= its tangent: a conservative linear
  // constraint). Checked on random pairs of end vectors of region pairs on
  // polygon edges, with the midpoint inequalities.
  Rng rng(1214);
  const double tol = 1e-12;
  for (int k = 0; k < test::cases(2000); ++k) {
    const Polygon poly(test::random_star_polygon(rng, 3 + k % 6));
    const std::size_t ei = rng() % poly.size(), ej = k % 4 == 0 ? ei : rng() % poly.size();
    const Edge &e_i = poly.edge(ei), &e_j = poly.edge(ej);
    const Interval x_i = random_region(rng, e_i), x_j = random_region(rng, e_j);
    const Interval y_i = random_region(rng, e_i), y_j = random_region(rng, e_j);
    const Interval m_i{(x_i.lo + y_i.lo) / 2, (x_i.hi + y_i.hi) / 2}, m_j{(x_j.lo + y_j.lo) / 2, (x_j.hi + y_j.hi) / 2};
    INFO("case " << k << ": " << describe(e_i, x_i, e_j, x_j) << "; other ends " << show(y_i) << ", " << show(y_j));
    const std::array<double, 4> step{y_i.lo - x_i.lo, y_i.hi - x_i.hi, y_j.lo - x_j.lo, y_j.hi - x_j.hi};
    for (const bool upper : {true, false}) {
      auto f = [&](const Interval& r_i, const Interval& r_j) {
        return upper ? max_distance_constraints(e_i, r_i, e_j, r_j, 1.0) : min_distance_constraints(e_i, r_i, e_j, r_j, 1.0);
      };
      const std::array<Constraint, 4> at_x = f(x_i, x_j), at_y = f(y_i, y_j), at_m = f(m_i, m_j);
      for (int q = 0; q < 4; ++q) {
        double tangent = at_x[q].value;
        for (int v = 0; v < 4; ++v) tangent += at_x[q].gradient[v] * step[v];
        const double chord = (at_x[q].value + at_y[q].value) / 2;
        CAPTURE(upper, q, at_y[q].value, tangent, at_m[q].value, chord);
        if (upper) {
          CHECK(at_y[q].value >= tangent - tol);
          CHECK(at_m[q].value <= chord + tol);
        } else {
          CHECK(at_y[q].value <= tangent + tol);
          CHECK(at_m[q].value >= chord - tol);
        }
      }
    }
  }
}

TEST_CASE("the longest pair of regions within a maximum distance: closed form, and above every sampled pair",
          "[kinematics]") {
  // Across a square of side w the longest pair within D is aligned regions
  // of length sqrt(D^2 - w^2) (the previous case), capped by w.
  for (const double w : {1.0, 3.0})
    for (const double ratio : {0.9, 1.02, 1.2, 1.5}) {
      const Problem p = test::square_opposite_fingers(w, 0.5);
      const double D = ratio * w, slack = 1e-9 * w;
      const double expected = D < w ? 0.0 : std::min(w, std::sqrt(D * D - w * w));
      const double got = longest_within_max(p.polygon.edge(1), {0, w}, p.polygon.edge(3), {0, w}, D, slack);
      CAPTURE(w, D, expected, got);
      CHECK(got >= expected);
      CHECK(got <= expected + 1e-7 * w);
    }
  // Random pieces of random edges: every sampled pair of regions of one
  // length within D is at most the bound (soundness), and the best sampled
  // pair comes within a few percent of it (the bound is not loose).
  Rng rng(1301);
  int pairs = 0, tight = 0;
  for (int k = 0; k < test::cases(200); ++k) {
    const Pair q = random_pair(rng, k % 6);
    if (q.r_i.length() <= 0 || q.r_j.length() <= 0) continue;
    const double near = min_distance(q.e_i, q.r_i, q.e_j, q.r_j).distance;
    const double far = max_distance(q.e_i, q.r_i, q.e_j, q.r_j).distance;
    const double D = near + uniform(rng, 0, 1) * (far - near), slack = 1e-9 * 10;
    const double bound = longest_within_max(q.e_i, q.r_i, q.e_j, q.r_j, D, slack);
    double best = 0;
    for (int n = 0; n < 20000; ++n) {
      const double l = uniform(rng, 0, std::min(q.r_i.length(), q.r_j.length()));
      const double a_i = uniform(rng, q.r_i.lo, q.r_i.hi - l), a_j = uniform(rng, q.r_j.lo, q.r_j.hi - l);
      if (max_distance(q.e_i, {a_i, a_i + l}, q.e_j, {a_j, a_j + l}).distance <= D) best = std::max(best, l);
    }
    CAPTURE(k, q.e_i.start, q.e_i.end, q.e_j.start, q.e_j.end, q.r_i.lo, q.r_i.hi, q.r_j.lo, q.r_j.hi, D);
    CHECK(best <= bound);
    ++pairs;
    tight += bound - best <= 0.05 * std::min(q.r_i.length(), q.r_j.length());
  }
  WARN(tight << " of " << pairs << " bounds within 5 % of the best of 20000 sampled pairs");
  CHECK(tight >= 0.9 * pairs);
}
