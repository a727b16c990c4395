// Force closure of frictionless grasps decided exactly, in integers, against
// both of the library's tests (the LP's grasp_verdict and the fast
// ClosureModel::test).
//
// On a polygon with integer vertices and an integer centre of mass, a
// finger at the fraction a / b of edge k (from vertex k) touches
// p = v_k + (a / b) d, d = v_{k+1} - v_k, and pushes along the inward normal
// n = (-d_y, d_x) (counter-clockwise polygon). Its primitive wrench is a
// positive multiple of w = (b n, (b p - b c) x n), whose entries are
// integers; force closure (the w_j positively span R^3) does not change
// when a wrench is multiplied by a positive number, so it is decided on
// these integers exactly:
//  - K = {u : u . w_j <= 0 for all j}. When the w_j span R^3, K is a
//    pointed cone, {0} exactly when the grasp is FC; otherwise each of its
//    extreme rays makes two independent constraints active, so it is a
//    multiple of w_i x w_k. So the grasp is FC iff no +-(w_i x w_k) != 0
//    lies in K.
//  - When some do, the origin is outside the hull of the w_j (some u has
//    u . w_j < 0 for all j: the grasp is not FC, margin < 0) iff K has an
//    interior, and then the sum of the rays found (every extreme ray among
//    them) is interior; otherwise the origin is on the hull's boundary (a
//    critical grasp, margin 0: the lines of action concurrent).
// Lattice polygons and positions at sixths of an edge make critical grasps
// common (normals through one point, parallel edges, fingers at vertices),
// which is where floating point has to be right. The library sees the
// positions as doubles (s = (a / b) |d|, rounded), which moves a critical
// grasp by about 1e-16: within its band, so it must say critical.

#include <catch2/catch.hpp>
#include <array>
#include <sstream>

#include "closure/closure_model.hpp"
#include "fcregions/closure.hpp"
#include "support/random_problems.hpp"

using namespace fcregions;
using namespace fcregions::test;

namespace {

using Int = __int128;
using Lattice = std::array<long long, 2>;
using Wrench = std::array<Int, 3>;

Int dot(const Wrench& a, const Wrench& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Wrench cross(const Wrench& a, const Wrench& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
bool is_zero(const Wrench& a) { return a[0] == 0 && a[1] == 0 && a[2] == 0; }
long long turn(const Lattice& o, const Lattice& a, const Lattice& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

enum class Exact { fc, critical, outside, flat, forces_do_not_span };

// Whether the forces (b n_j, the wrenches' first two entries) positively
// span the plane strictly: no u != 0 with u . f_j <= 0 for every j, the
// candidates being +-perp(f_j) (the extreme rays of that cone in 2-D).
bool forces_span_strictly(const std::vector<Wrench>& w) {
  for (const Wrench& f : w)
    for (const Int sign : {Int(1), Int(-1)}) {
      const Int ux = -sign * f[1], uy = sign * f[0];
      bool separates = true;
      for (const Wrench& x : w) separates = separates && ux * x[0] + uy * x[1] <= 0;
      if (separates) return false;
    }
  return true;
}

// The exact verdict on the wrenches (flat: they do not span R^3; forces
// that do not positively span the plane strictly: this file does not decide
// those further, see the test case).
Exact decide(const std::vector<Wrench>& w) {
  if (!forces_span_strictly(w)) return Exact::forces_do_not_span;
  bool spans = false;
  std::vector<Wrench> rays;
  for (std::size_t i = 0; i < w.size(); ++i)
    for (std::size_t k = i + 1; k < w.size(); ++k) {
      const Wrench c = cross(w[i], w[k]);
      if (is_zero(c)) continue;
      for (const Wrench& x : w) spans = spans || dot(c, x) != 0;
      for (const Int sign : {Int(1), Int(-1)}) {
        const Wrench u{sign * c[0], sign * c[1], sign * c[2]};
        bool in_k = true;
        for (const Wrench& x : w) in_k = in_k && dot(u, x) <= 0;
        if (in_k) rays.push_back(u);
      }
    }
  if (!spans) return Exact::flat;
  if (rays.empty()) return Exact::fc;
  Wrench sum{0, 0, 0};
  for (const Wrench& u : rays)
    for (int a = 0; a < 3; ++a) sum[a] += u[a];
  for (const Wrench& x : w)
    if (dot(sum, x) >= 0) return Exact::critical;
  return Exact::outside;
}

// The convex hull of lattice points, counter-clockwise, no collinear vertex
// (Andrew's monotone chain, exact).
std::vector<Lattice> hull(std::vector<Lattice> p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return {};
  std::vector<Lattice> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && turn(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && turn(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

struct LatticeGrasp {
  std::vector<Lattice> vertices;
  Lattice com;
  std::vector<std::size_t> edges;
  std::vector<long long> at;  // finger i at at[i] / kParts of its edge
};

constexpr long long kParts = 6;

std::vector<Wrench> exact_wrenches(const LatticeGrasp& g) {
  std::vector<Wrench> w;
  const std::size_t n = g.vertices.size();
  for (std::size_t i = 0; i < g.edges.size(); ++i) {
    const Lattice& v = g.vertices[g.edges[i]];
    const Lattice& next = g.vertices[(g.edges[i] + 1) % n];
    const long long dx = next[0] - v[0], dy = next[1] - v[1];
    const Int nx = -dy, ny = dx;
    const Int rx = kParts * v[0] + g.at[i] * dx - kParts * g.com[0], ry = kParts * v[1] + g.at[i] * dy - kParts * g.com[1];
    w.push_back({kParts * nx, kParts * ny, rx * ny - ry * nx});
  }
  return w;
}

Problem to_problem(const LatticeGrasp& g) {
  std::vector<Vec2> v;
  for (const Lattice& x : g.vertices) v.emplace_back(double(x[0]), double(x[1]));
  std::vector<Finger> fingers;
  for (std::size_t e : g.edges) {
    Finger f;
    f.edge = e;
    fingers.push_back(f);
  }
  return Problem{"lattice", Polygon(v), Vec2(double(g.com[0]), double(g.com[1])), 0.0, fingers, 0.0, std::nullopt};
}

std::vector<double> arc_lengths(const Problem& p, const LatticeGrasp& g) {
  std::vector<double> s;
  for (std::size_t i = 0; i < g.edges.size(); ++i)
    s.push_back(static_cast<double>(g.at[i]) / kParts * p.polygon.edge(g.edges[i]).length);
  return s;
}

// A random lattice polygon with a lattice centre of mass strictly inside,
// 4 to 6 fingers at sixths of their edges: half the time the hull of seven
// points of [-5, 5]^2 and fingers on random edges; else an axis-parallel
// rectangle with a finger on each side (and up to two more), where lines
// of action often coincide (critical grasps).
std::optional<LatticeGrasp> random_lattice_grasp(Rng& rng) {
  std::uniform_int_distribution<long long> coordinate(-5, 5), part(0, kParts);
  LatticeGrasp g;
  const bool rectangle = std::uniform_int_distribution<int>(0, 1)(rng) == 1;
  if (rectangle) {
    const long long x0 = coordinate(rng), x1 = coordinate(rng), y0 = coordinate(rng), y1 = coordinate(rng);
    if (x0 >= x1 || y0 >= y1) return std::nullopt;
    g.vertices = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  } else {
    std::vector<Lattice> points;
    for (int k = 0; k < 7; ++k) points.push_back({coordinate(rng), coordinate(rng)});
    g.vertices = hull(points);
  }
  if (g.vertices.size() < 3) return std::nullopt;
  g.com = {coordinate(rng) / 2, coordinate(rng) / 2};
  for (std::size_t k = 0; k < g.vertices.size(); ++k)
    if (turn(g.vertices[k], g.vertices[(k + 1) % g.vertices.size()], g.com) <= 0) return std::nullopt;
  const std::size_t fingers = 4 + std::uniform_int_distribution<std::size_t>(0, 2)(rng);
  std::uniform_int_distribution<std::size_t> edge(0, g.vertices.size() - 1);
  for (std::size_t i = 0; i < fingers; ++i) {
    g.edges.push_back(rectangle && i < 4 ? i : edge(rng));
    g.at.push_back(part(rng));
  }
  return g;
}

std::string show(const Problem& p, const std::vector<double>& s, Exact exact) {
  std::ostringstream os;
  os << describe(p, s) << "\nexact: "
     << (exact == Exact::fc ? "fc" : exact == Exact::critical ? "critical" : exact == Exact::outside ? "not fc" : "flat");
  return os.str();
}

}  // namespace

// Not decided here: grasps whose forces do not positively span the plane
// strictly (two antiparallel normals, the others on one side of them, as
// parallel edges of a lattice polygon give). The library calls the forces
// `critical` then (their widest gap is pi within tol::kAngle) and every such
// grasp critical, whatever its torques, while a grasp whose antiparallel
// pair is a couple (lines of action apart) is exactly not FC; no box of such
// grasps is certified either way (the certificates need the forces to span).
TEST_CASE("frictionless lattice grasps: the LP and the fast test agree with the exact integer verdict",
          "[closure]") {
  Rng rng(6101);
  std::array<int, 4> seen{};
  int checked = 0;
  const int wanted = sample_cases(3000);  // shares of it are asserted below
  for (int k = 0; checked < wanted && k < 100 * wanted; ++k) {
    const auto g = random_lattice_grasp(rng);
    if (!g) continue;
    const Exact exact = decide(exact_wrenches(*g));
    if (exact == Exact::flat || exact == Exact::forces_do_not_span) continue;
    const Problem p = to_problem(*g);
    const GraspModel model = build_grasp_model(p);
    const std::vector<double> s = arc_lengths(p, *g);
    const Closure lp = grasp_verdict(model, s).closure, fast = ClosureModel(model).test(s);
    INFO(show(p, s, exact) << "\nLP " << to_string(lp) << ", fast " << to_string(fast));
    const Closure expected = exact == Exact::fc ? Closure::fc : exact == Exact::critical ? Closure::critical : Closure::not_fc;
    CHECK(lp == expected);
    CHECK(fast == expected);
    ++seen[static_cast<std::size_t>(exact)];
    ++checked;
  }
  INFO("fc " << seen[0] << ", critical " << seen[1] << ", not fc " << seen[2] << " of " << checked);
  CHECK(checked == wanted);
  CHECK(seen[0] >= wanted / 20);
  CHECK(seen[1] >= wanted / 60);  // about 2.7 %: the rectangles' coinciding lines of action
  CHECK(seen[2] >= wanted / 20);
}
