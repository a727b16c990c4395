// Every method's regions on random hand problems against a check of the
// constraints that shares no code with constraints/: the contact points
// from the polygon's vertices, distances between segments in closed form.
// Over a box of regions, the distance between two contacts moving along
// their segments is a convex function of (s_i, s_j), so its maximum is at
// one of the four corners; its minimum is the distance between the two
// region segments (0 when they cross). A contact's distance from a
// workspace centre is convex along the region: the largest at an end, the
// least at the foot of the perpendicular (clamped to the region).
// The same check decides random boxes too, against constraint_violation.
// Each problem sets one kind of limit where it binds (the limit between the
// least and the largest value over the fingers' whole edges), so that the
// regions press against it: each test case counts the results that reach
// their limit within 1e-6 L, and requires a share of them.

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "constraints/constraints.hpp"
#include "fcregions/solve.hpp"
#include "support/random_problems.hpp"
#include "support/transforms.hpp"

using namespace fcregions;
using namespace fcregions::test;

namespace {

// The slack of the check, relative to the problem's length scale: the
// solvers' answers are decided at 1e-9 L (tol::kConstraint); 1e-8 L leaves
// room for the rounding of the points here and is far below the 1e-6 L at
// which a limit is counted as reached.
constexpr double kSlack = 1e-8;
constexpr double kReached = 1e-6;

// The contact at arc length s along edge k, from the vertices.
Vec2 contact(const Problem& p, std::size_t k, double s) {
  const std::vector<Vec2>& v = p.polygon.vertices();
  const Vec2 a = v[k], b = v[(k + 1) % v.size()];
  return a + s / (b - a).norm() * (b - a);
}

struct Segment {
  Vec2 a, b;
};

Segment region_segment(const Problem& p, std::size_t finger, const Interval& s) {
  const std::size_t k = p.fingers[finger].edge;
  return {contact(p, k, s.lo), contact(p, k, s.hi)};
}

double point_segment(const Vec2& x, const Segment& g) {
  const Vec2 d = g.b - g.a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((x - g.a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (g.a + t * d - x).norm();
}

double turn(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

bool cross_each_other(const Segment& g, const Segment& h) {
  const double d1 = turn(g.b - g.a, h.a - g.a), d2 = turn(g.b - g.a, h.b - g.a);
  const double d3 = turn(h.b - h.a, g.a - h.a), d4 = turn(h.b - h.a, g.b - h.a);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

double segment_distance(const Segment& g, const Segment& h) {
  if (cross_each_other(g, h)) return 0.0;
  return std::min({point_segment(g.a, h), point_segment(g.b, h), point_segment(h.a, g), point_segment(h.b, g)});
}

double farthest(const Segment& g, const Segment& h) {
  return std::max({(g.a - h.a).norm(), (g.a - h.b).norm(), (g.b - h.a).norm(), (g.b - h.b).norm()});
}

enum class Limit { max_distance, min_distance, annulus, min_gap };

// The fingers' whole edges as segments.
Segment edge_segment(const Problem& p, std::size_t finger) {
  const std::size_t k = p.fingers[finger].edge;
  return {contact(p, k, 0.0), contact(p, k, p.polygon.edge(k).length)};
}

// Finger i's workspace: an annulus centred off the middle of its edge, with
// a hole over the edge's middle and an outer circle short of its ends (two
// pieces).
void add_annulus(Rng& rng, Problem& p, std::size_t i) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Edge& e = p.polygon.edge(p.fingers[i].edge);
  const double h = (0.1 + 0.3 * unit(rng)) * e.length;
  const Vec2 c = e.point_at(e.length / 2) + h * e.inward;
  const double reach = std::hypot(h, e.length / 2);
  const Disk annulus{c, reach - (0.05 + 0.2 * unit(rng)) * (reach - h), h + (0.1 + 0.3 * unit(rng)) * (reach - h)};
  if (annulus.inner_radius < annulus.radius) p.fingers[i].workspace = annulus;
}

// A random problem with one limit of kind `limit` that binds (with
// `convex` false, on a star-shaped polygon).
Problem hand_problem(Rng& rng, Limit limit, int k, bool convex = true) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  RandomProblemOptions o;
  o.fingers = 2 + static_cast<std::size_t>(k % 3);
  o.friction = 0.4 + unit(rng);
  o.shared_edges = limit == Limit::min_gap;
  o.convex = convex;
  Problem p = random_problem(rng, o);
  const Segment e0 = edge_segment(p, 0), e1 = edge_segment(p, 1);
  const double lo = segment_distance(e0, e1), hi = farthest(e0, e1);
  if (limit == Limit::max_distance) p.distances.push_back({0, 1, std::nullopt, lo + (0.3 + 0.5 * unit(rng)) * (hi - lo)});
  if (limit == Limit::min_distance) p.distances.push_back({0, 1, lo + (0.2 + 0.4 * unit(rng)) * (hi - lo), std::nullopt});
  if (limit == Limit::annulus) add_annulus(rng, p, 0);
  if (limit == Limit::min_gap) p.min_gap = (0.05 + 0.2 * unit(rng)) * p.polygon.edge(p.fingers[0].edge).length;
  return p;
}

// How far the box (one interval per finger) is inside the problem's limits
// (negative: outside), the least over every limit, relative to L;
// +infinity when it has none.
double least_room(const Problem& p, const std::vector<Interval>& box) {
  double room = INFINITY;
  for (const DistanceLimit& d : p.distances) {
    const Segment g = region_segment(p, d.i, box[d.i]), h = region_segment(p, d.j, box[d.j]);
    if (d.max) room = std::min(room, *d.max - farthest(g, h));
    if (d.min) room = std::min(room, segment_distance(g, h) - *d.min);
  }
  for (std::size_t i = 0; i < box.size(); ++i)
    if (const auto& w = p.fingers[i].workspace) {
      const Segment g = region_segment(p, i, box[i]);
      room = std::min({room, w->radius - std::max((g.a - w->center).norm(), (g.b - w->center).norm()),
                       point_segment(w->center, g) - w->inner_radius});
    }
  for (std::size_t i = 0; i < box.size(); ++i)
    for (std::size_t j = 0; j < box.size(); ++j)
      if (i != j && p.fingers[i].edge == p.fingers[j].edge && box[i].lo <= box[j].lo)
        room = std::min(room, box[j].lo - box[i].hi - p.min_gap);
  return room / p.length_scale();
}

std::vector<Interval> box_of(const Result& r) {
  std::vector<Interval> box;
  for (const Region& g : r.regions) box.push_back(g.s);
  return box;
}

std::string show(const Problem& p, const Result& r) {
  std::ostringstream os;
  os.precision(17);
  os << describe(p, {}) << "\n" << r.method << " regions";
  for (const Region& g : r.regions) os << " [" << g.s.lo << ", " << g.s.hi << "]";
  return os.str();
}

void check_method(Limit limit, Method method, std::uint64_t seed) {
  Rng rng(seed);
  const int wanted = sample_cases(24);
  int found = 0, reached = 0;
  for (int k = 0; found < wanted && k < 20 * wanted; ++k) {
    const Problem p = hand_problem(rng, limit, k);
    const Result r = solve(p, method);
    if (r.status != Status::found) continue;
    ++found;
    const double room = least_room(p, box_of(r));
    INFO(show(p, r) << "\nleast room to a limit " << room << " L");
    REQUIRE(r.certified);
    REQUIRE(room >= -kSlack);
    reached += room < kReached;
  }
  INFO("found " << found << ", at a limit " << reached);
  CHECK(found == wanted);
  CHECK(reached >= wanted / 4);
}

}  // namespace

TEST_CASE("global's regions keep a max distance, checked in closed form", "[constraints]") {
  check_method(Limit::max_distance, Method::global, 5101);
}
TEST_CASE("lp's regions keep a max distance, checked in closed form", "[constraints]") {
  check_method(Limit::max_distance, Method::lp, 5102);
}
TEST_CASE("optimize's regions keep a max distance, checked in closed form", "[constraints]") {
  check_method(Limit::max_distance, Method::optimize, 5103);
}
TEST_CASE("global's regions keep a min distance, checked in closed form", "[constraints]") {
  check_method(Limit::min_distance, Method::global, 5104);
}
TEST_CASE("lp's regions keep a min distance, checked in closed form", "[constraints]") {
  check_method(Limit::min_distance, Method::lp, 5105);
}
TEST_CASE("optimize's regions keep a min distance, checked in closed form", "[constraints]") {
  check_method(Limit::min_distance, Method::optimize, 5106);
}
TEST_CASE("global's regions stay in an annulus, checked in closed form", "[constraints]") {
  check_method(Limit::annulus, Method::global, 5107);
}
TEST_CASE("lp's regions stay in an annulus, checked in closed form", "[constraints]") {
  check_method(Limit::annulus, Method::lp, 5108);
}
TEST_CASE("optimize's regions stay in an annulus, checked in closed form", "[constraints]") {
  check_method(Limit::annulus, Method::optimize, 5109);
}
TEST_CASE("heuristic's regions stay in an annulus, checked in closed form", "[constraints]") {
  check_method(Limit::annulus, Method::heuristic, 5110);
}
TEST_CASE("global's regions keep min_gap on shared edges, checked directly", "[constraints]") {
  check_method(Limit::min_gap, Method::global, 5111);
}
TEST_CASE("lp's regions keep min_gap on shared edges, checked directly", "[constraints]") {
  check_method(Limit::min_gap, Method::lp, 5112);
}
TEST_CASE("optimize's regions keep min_gap on shared edges, checked directly", "[constraints]") {
  check_method(Limit::min_gap, Method::optimize, 5113);
}
TEST_CASE("heuristic's regions keep min_gap on shared edges, checked directly", "[constraints]") {
  check_method(Limit::min_gap, Method::heuristic, 5114);
}

// ---------------------------------------------------------------------------

namespace {

// The problems of hand_problem, or: star-shaped; clockwise (reversed);
// scaled by 1e3 or 1e-3 (turned and moved too); with the vertices
// relabelled; every finger in an annulus; every finger on one edge.
enum class Family { convex, star, clockwise, scaled, tiny, relabelled, every_finger, one_edge };

// Random boxes (each interval anywhere on its edge, a random share of it):
// constraint_violation refuses exactly those outside a limit by the check
// above, except within 1e-7 L of a limit (the checker's slack and this
// file's rounding live there). Both answers must be seen often.
void check_boxes(Limit limit, Family family, std::uint64_t seed) {
  Rng rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int wanted = sample_cases(300);  // shares of it are asserted below
  int refused = 0, accepted = 0;
  for (int k = 0; refused + accepted < wanted && k < 10 * wanted; ++k) {
    Problem p = hand_problem(rng, limit, k, family != Family::star);
    if (family == Family::one_edge)
      for (Finger& f : p.fingers) f.edge = p.fingers[0].edge;
    if (family == Family::every_finger)
      for (std::size_t i = 0; i < p.fingers.size(); ++i) add_annulus(rng, p, i);
    if (family == Family::clockwise) p = reversed(p);
    if (family == Family::scaled) p = transformed(p, {1e3, 0.7, Vec2(-4e3, 2e3)});
    if (family == Family::tiny) p = transformed(p, {1e-3, -2.1, Vec2(5e-3, 1e-3)});
    if (family == Family::relabelled) p = relabelled(p, 1 + static_cast<std::size_t>(k) % (p.polygon.size() - 1));
    std::vector<Interval> box;
    for (const Finger& f : p.fingers) {
      // Short boxes where a limit leaves little of each edge (two pieces of
      // an annulus, fingers crowded on one edge), so that both answers come.
      const double length = p.polygon.edge(f.edge).length;
      const double most = family == Family::every_finger ? 0.1
                          : family == Family::one_edge   ? 0.4 / static_cast<double>(p.fingers.size())
                          : limit == Limit::annulus      ? 0.3
                                                         : 1.0;
      const double share = most * unit(rng) * length, at = unit(rng) * (length - share);
      box.push_back({at, at + share});
    }
    const double room = least_room(p, box);
    if (std::abs(room) < 1e-7) continue;
    const std::optional<std::string> why = constraint_violation(p, box);
    std::ostringstream os;
    os.precision(17);
    for (const Interval& iv : box) os << " [" << iv.lo << ", " << iv.hi << "]";
    INFO(describe(p, {}) << "\nbox" << os.str() << "\nroom " << room << " L; checker: " << (why ? *why : "accepted"));
    REQUIRE(why.has_value() == (room < 0));
    (why ? refused : accepted) += 1;
  }
  INFO("refused " << refused << ", accepted " << accepted);
  CHECK(refused + accepted == wanted);
  CHECK(refused >= wanted / 10);
  // Every finger in its annulus at once is rarer: a twentieth.
  CHECK(accepted >= wanted / (family == Family::every_finger ? 20 : 10));
}

}  // namespace

TEST_CASE("random boxes: the checker refuses exactly those beyond a max distance", "[constraints]") {
  check_boxes(Limit::max_distance, Family::convex, 5201);
}
TEST_CASE("random boxes: the checker refuses exactly those beyond a max distance, clockwise", "[constraints]") {
  check_boxes(Limit::max_distance, Family::clockwise, 5202);
}
TEST_CASE("random boxes: the checker refuses exactly those beyond a max distance, scaled by 1e3", "[constraints]") {
  check_boxes(Limit::max_distance, Family::scaled, 5203);
}
TEST_CASE("random boxes: the checker refuses exactly those within a min distance", "[constraints]") {
  check_boxes(Limit::min_distance, Family::convex, 5204);
}
TEST_CASE("random boxes: the checker refuses exactly those within a min distance, clockwise", "[constraints]") {
  check_boxes(Limit::min_distance, Family::clockwise, 5205);
}
TEST_CASE("random boxes: the checker refuses exactly those out of an annulus", "[constraints]") {
  check_boxes(Limit::annulus, Family::convex, 5206);
}
TEST_CASE("random boxes: the checker refuses exactly those out of an annulus, clockwise", "[constraints]") {
  check_boxes(Limit::annulus, Family::clockwise, 5207);
}
TEST_CASE("random boxes: the checker refuses exactly those out of an annulus, scaled by 1e3", "[constraints]") {
  check_boxes(Limit::annulus, Family::scaled, 5208);
}
TEST_CASE("random boxes: the checker refuses exactly those closer than min_gap", "[constraints]") {
  check_boxes(Limit::min_gap, Family::convex, 5209);
}
TEST_CASE("random boxes: the checker refuses exactly those closer than min_gap, clockwise", "[constraints]") {
  check_boxes(Limit::min_gap, Family::clockwise, 5210);
}
TEST_CASE("random boxes: the checker refuses exactly those closer than min_gap, scaled by 1e3", "[constraints]") {
  check_boxes(Limit::min_gap, Family::scaled, 5211);
}
TEST_CASE("random boxes: the checker refuses exactly those closer than min_gap, scaled by 1e-3", "[constraints]") {
  check_boxes(Limit::min_gap, Family::tiny, 5212);
}
TEST_CASE("random boxes: the checker refuses exactly those closer than min_gap, star-shaped", "[constraints]") {
  check_boxes(Limit::min_gap, Family::star, 5213);
}
TEST_CASE("random boxes: the checker refuses exactly those closer than min_gap, vertices relabelled",
          "[constraints]") {
  check_boxes(Limit::min_gap, Family::relabelled, 5214);
}
TEST_CASE("random boxes: the checker refuses exactly those closer than min_gap, every finger on one edge",
          "[constraints]") {
  check_boxes(Limit::min_gap, Family::one_edge, 5215);
}
TEST_CASE("random boxes: the checker refuses exactly those out of an annulus, scaled by 1e-3", "[constraints]") {
  check_boxes(Limit::annulus, Family::tiny, 5216);
}
TEST_CASE("random boxes: the checker refuses exactly those out of an annulus, star-shaped", "[constraints]") {
  check_boxes(Limit::annulus, Family::star, 5217);
}
TEST_CASE("random boxes: the checker refuses exactly those out of an annulus, vertices relabelled", "[constraints]") {
  check_boxes(Limit::annulus, Family::relabelled, 5218);
}
TEST_CASE("random boxes: the checker refuses exactly those out of annuli on every finger", "[constraints]") {
  check_boxes(Limit::annulus, Family::every_finger, 5219);
}
TEST_CASE("random boxes: the checker refuses exactly those beyond a max distance, scaled by 1e-3", "[constraints]") {
  check_boxes(Limit::max_distance, Family::tiny, 5220);
}
TEST_CASE("random boxes: the checker refuses exactly those within a min distance, star-shaped", "[constraints]") {
  check_boxes(Limit::min_distance, Family::star, 5221);
}
