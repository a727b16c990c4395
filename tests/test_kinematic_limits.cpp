// Annular workspaces and fingertip distance limits in solve() (issue 12;
// docs/kinematics.md section 7): inactive limits change nothing,
// the square with a maximum opening against its closed form, and seeded
// random problems whose every answer holds its constraints, checked by the
// certificate and, independently of the kernels, by the point distances of
// sampled grasps; global's proven upper bound against a certified random
// search, and optimize's NLopt run with the limits against that bound.

#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "model/problem_json.hpp"
#include "fcregions/solve.hpp"
#include "base/tolerance.hpp"
#include "support/closed_forms.hpp"
#include "support/independent_search.hpp"
#include "support/random_problems.hpp"
#include "constraints/constraints.hpp"

using namespace fcregions;

namespace {

bool same_result(const Result& a, const Result& b) {
  if (a.status != b.status || a.reason != b.reason || a.certified != b.certified ||
      a.regions.size() != b.regions.size())
    return false;
  for (std::size_t i = 0; i < a.regions.size(); ++i)
    if (a.regions[i].s.lo != b.regions[i].s.lo || a.regions[i].s.hi != b.regions[i].s.hi) return false;
  return true;
}

// The largest distance from any vertex to any other: longer than any two
// contact points can be apart.
double diameter(const Problem& p) {
  double d = 0;
  for (const Vec2& u : p.polygon.vertices())
    for (const Vec2& v : p.polygon.vertices()) d = std::max(d, (u - v).norm());
  return d;
}

// Every constraint of the problem at the grasp s, by point distances only
// (no kernel): the distance of each contact from its workspace centre and
// of each limited pair from each other, with `slack`.
std::optional<std::string> broken_at(const Problem& p, const std::vector<double>& s, double slack) {
  std::vector<Vec2> x;
  for (std::size_t i = 0; i < p.fingers.size(); ++i) x.push_back(p.polygon.edge(p.fingers[i].edge).point_at(s[i]));
  for (std::size_t i = 0; i < p.fingers.size(); ++i)
    if (const auto& w = p.fingers[i].workspace) {
      const double r = (x[i] - w->center).norm();
      if (r > w->radius + slack || r < w->inner_radius - slack)
        return "finger " + std::to_string(i) + " is " + std::to_string(r) + " from its base";
    }
  for (const DistanceLimit& d : p.distances) {
    const double r = (x[d.i] - x[d.j]).norm();
    if ((d.max && r > *d.max + slack) || (d.min && r < *d.min - slack))
      return "fingers " + std::to_string(d.i) + ", " + std::to_string(d.j) + " are " + std::to_string(r) + " apart";
  }
  return std::nullopt;
}

// A random problem with annuli about random bases (holes of up to 90 % of
// the radius) on about half the fingers and a random min or max distance
// limit on about half the pairs, drawn about their distance at a random
// grasp so that they bind; min_gap > 0 in a third.
Problem random_kinematic_problem(test::Rng& rng, int k) {
  std::uniform_real_distribution<double> unit(0, 1);
  test::RandomProblemOptions o;
  o.fingers = 2 + k % 3;
  o.friction = k % 2 ? 0.2 + unit(rng) : 0.0;
  if (o.friction == 0.0) o.fingers += 1;
  o.convex = k % 4 != 3;
  o.shared_edges = k % 5 == 4;
  Problem p = test::random_problem(rng, o);
  if (k % 3 == 0 && p.min_gap == 0.0) p.min_gap = 0.02 * unit(rng) * p.length_scale();
  const std::vector<double> g = test::random_grasp(rng, p);
  for (std::size_t i = 0; i < p.fingers.size(); ++i) {
    if (unit(rng) < 0.5) continue;
    const Edge& e = p.polygon.edge(p.fingers[i].edge);
    const Vec2 base = e.point_at(e.length * unit(rng)) + p.length_scale() * Vec2(unit(rng) - 0.5, unit(rng) - 0.5);
    const double far = (e.point_at(0) - base).norm(), far2 = (e.point_at(e.length) - base).norm();
    const double radius = std::max(far, far2) * (0.7 + 0.5 * unit(rng));
    p.fingers[i].reach.reset();
    p.fingers[i].workspace = Disk{base, radius, 0.9 * unit(rng) * radius};
  }
  for (std::size_t i = 0; i < p.fingers.size(); ++i)
    for (std::size_t j = i + 1; j < p.fingers.size(); ++j) {
      if (unit(rng) < 0.5) continue;
      const double r = (p.polygon.edge(p.fingers[i].edge).point_at(g[i]) -
                        p.polygon.edge(p.fingers[j].edge).point_at(g[j]))
                           .norm();
      DistanceLimit d{i, j, {}, {}};
      if (unit(rng) < 0.5)
        d.max = r * (1.0 + 0.3 * unit(rng));
      else
        d.min = r * (1.0 - 0.3 * unit(rng));
      p.distances.push_back(d);
    }
  return p;
}

using nlohmann::json;

json square_with_limits() {
  return json{{"polygon", {{0, 0}, {2, 0}, {2, 2}, {0, 2}}},
              {"friction", 0.5},
              {"fingers",
               {{{"edge", 1}, {"workspace", {{"center", {2.5, 1}}, {"radius", 3}, {"inner_radius", 1}}}},
                {{"edge", 3}},
                {{"edge", 0}}}},
              {"distances", {{{"fingers", {0, 1}}, {"min", 1}, {"max", 2.5}}, {{"fingers", {2, 1}}, {"max", 3}}}}};
}

std::pair<std::string, std::string> rejection(const json& j) {
  try {
    parse_problem(j, "t");
  } catch (const InputError& e) {
    return {e.field(), e.what()};
  }
  return {"accepted", ""};
}

}  // namespace

TEST_CASE("annuli and distance limits: read, written back, and every bad value named by its field",
          "[kinematics]") {
  const Problem p = parse_problem(square_with_limits(), "t");
  REQUIRE(p.fingers[0].workspace);
  CHECK(p.fingers[0].workspace->inner_radius == 1);
  CHECK_FALSE(p.fingers[1].workspace);
  REQUIRE(p.distances.size() == 2);
  CHECK((p.distances[0].i == 0 && p.distances[0].j == 1 && *p.distances[0].min == 1 && *p.distances[0].max == 2.5));
  CHECK((p.distances[1].i == 2 && !p.distances[1].min && *p.distances[1].max == 3));
  CHECK(to_json(parse_problem(to_json(p), "t")) == to_json(p));
  // The base (2.5, 1) is 0.5 from edge 1 (x = 2, s = y): the hole r = 1
  // cuts y in (1 - sqrt(0.75), 1 + sqrt(0.75)); the outer circle R = 3 holds
  // the whole edge. allowed() keeps the disk's meaning: the whole edge.
  const std::vector<Interval> pieces = p.allowed_pieces(0);
  REQUIRE(pieces.size() == 2);
  CHECK(std::abs(pieces[0].lo - 0) + std::abs(pieces[0].hi - (1 - std::sqrt(0.75))) <= 1e-15);
  CHECK(std::abs(pieces[1].lo - (1 + std::sqrt(0.75))) + std::abs(pieces[1].hi - 2) <= 1e-15);
  CHECK((p.allowed(0)->lo == 0 && p.allowed(0)->hi == 2));
  CHECK(p.allowed_pieces(1).size() == 1);

  struct Case {
    const char* what;
    std::function<void(json&)> spoil;
    std::string field, message;
  };
  const std::vector<Case> cases = {
      {"a negative inner radius", [](json& j) { j["fingers"][0]["workspace"]["inner_radius"] = -1; },
       "fingers[0].workspace.inner_radius", ">= 0"},
      {"an inner radius above the radius", [](json& j) { j["fingers"][0]["workspace"]["inner_radius"] = 4; },
       "fingers[0].workspace.inner_radius", "exceeds the radius"},
      {"distances not an array", [](json& j) { j["distances"] = 1; }, "distances", "array"},
      {"a limit without fingers", [](json& j) { j["distances"][1].erase("fingers"); }, "distances[1].fingers",
       "required"},
      {"one finger index", [](json& j) { j["distances"][0]["fingers"] = {1}; }, "distances[0].fingers", "pair"},
      {"a negative finger index", [](json& j) { j["distances"][0]["fingers"][1] = -1; },
       "distances[0].fingers[1]", "finger index"},
      {"a finger index out of range", [](json& j) { j["distances"][1]["fingers"][0] = 3; },
       "distances[1].fingers[0]", "3 is out of range (the problem has 3 fingers)"},
      {"the same finger twice", [](json& j) { j["distances"][0]["fingers"] = {1, 1}; }, "distances[0].fingers",
       "two different fingers"},
      {"neither bound", [](json& j) { j["distances"][1].erase("max"); }, "distances[1]", "min or a max"},
      {"a negative min", [](json& j) { j["distances"][0]["min"] = -0.5; }, "distances[0].min", ">= 0"},
      {"a max that is not a number", [](json& j) { j["distances"][0]["max"] = "far"; }, "distances[0].max",
       "number"},
      {"min above max", [](json& j) { j["distances"][0]["min"] = 3; }, "distances[0]", "exceeds max"},
  };
  for (const Case& c : cases) {
    json j = square_with_limits();
    c.spoil(j);
    INFO(c.what << ": " << j.dump());
    const auto [field, message] = rejection(j);
    CHECK(field == c.field);
    CHECK_THAT(message, Catch::Contains(c.message));
  }
  // Values JSON cannot carry, in a problem built in code.
  const double nan = std::nan("");
  Problem q = p;
  q.distances[0].max = nan;
  CHECK_THROWS_WITH(validate(q), Catch::Contains("distances[0].max: must be finite"));
  q = p;
  q.fingers[0].workspace->inner_radius = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(validate(q), Catch::Contains("fingers[0].workspace.inner_radius: must be finite"));
  CHECK_THROWS_AS(solve(q, Method::heuristic), InputError);
}

TEST_CASE("the certificate names the grasp that breaks a distance limit", "[kinematics]") {
  // The square above: finger 0 at x = 2 (s = y), finger 1 at x = 0 (s = 2 - y).
  const Problem p = parse_problem(square_with_limits(), "t");
  const std::vector<Interval> ok{{0, 0.1}, {1.7, 2}, {0.9, 1.1}};  // y0 in [0, 0.1], y1 in [0, 0.3]
  CHECK_FALSE(constraint_violation(p, ok));
  // y1 in [0, 1.7]: (y0, y1) = (0, 1.7) is sqrt(4 + 2.89) = 2.62 apart > 2.5.
  const std::optional<std::string> far = constraint_violation(p, {{0, 0.1}, {0.3, 2}, {0.9, 1.1}});
  REQUIRE(far);
  CHECK_THAT(*far, Catch::Contains("distances[0]") && Catch::Contains("(s_0, s_1) = (0, 0.3)") &&
                       Catch::Contains("more than the max 2.5"));
  // A region across the hole of finger 0's annulus.
  const std::optional<std::string> hole = constraint_violation(p, {{0, 1}, {1.7, 2}, {0.9, 1.1}});
  REQUIRE(hole);
  CHECK_THAT(*hole, Catch::Contains("no piece"));
}

TEST_CASE("kinematic limits that bind nothing change no result", "[kinematics]") {
  test::Rng rng(1201);
  int compared = 0;
  for (int k = 0; k < test::cases(60); ++k) {
    test::RandomProblemOptions o;
    o.fingers = 2 + k % 3;
    o.friction = k % 2 ? 0.5 : 0.0;
    if (o.friction == 0.0) o.fingers += 1;
    o.kinematic_limits = k % 3 == 0;
    Problem plain = test::random_problem(rng, o);
    Problem limited = plain;
    const double far = 2 * diameter(plain);
    for (std::size_t j = 1; j < plain.fingers.size(); ++j) limited.distances.push_back({0, j, 0.0, far});
    // An annulus holding the whole edge, its hole away from it, on a finger
    // without a workspace: the allowed interval is unchanged.
    for (Finger& f : limited.fingers)
      if (!f.workspace) {
        const Edge& e = plain.polygon.edge(f.edge);
        f.workspace = Disk{e.point_at(e.length / 2) + far * Vec2(0, 1), 4 * far, 0.1 * far};
      }
    for (Method m : kAllMethods) {
      const Result a = solve(plain, m), b = solve(limited, m);
      INFO(to_string(m) << " on " << to_json(limited).dump());
      CHECK(same_result(a, b));
      ++compared;
    }
  }
  CHECK(compared >= test::cases(60) * 4 * 5 / 6);  // most problems get a limit that binds nothing
}

TEST_CASE("a maximum opening across a square: every method's regions within min(w, mu w, sqrt(D^2 - w^2))",
          "[kinematics]") {
  // docs/kinematics.md section 5: aligned regions are best, l* = min(w, mu w,
  // sqrt(D^2 - w^2)) for D >= w. A method's box is shrunk about its centre
  // (optimize's NLopt run keeps the limit itself), so each method is at most
  // l* and certified, and a method whose box is centred on the square
  // reaches it.
  int reached = 0, runs = 0;
  for (const double w : {1.0, 2.0})
    for (const double mu : {0.3, 0.7, 2.0})
      for (const double ratio : {1.02, 1.2, 1.4}) {
        Problem p = test::square_opposite_fingers(w, mu);
        const double D = ratio * w, expected = std::min({w, mu * w, std::sqrt(D * D - w * w)});
        p.distances.push_back({0, 1, std::nullopt, D});
        for (Method m : kAllMethods) {
          const Result r = solve(p, m);
          INFO(to_string(m) << " on " << to_json(p).dump() << ": " << r.reason);
          REQUIRE(r.status == Status::found);
          CHECK(r.certified);
          CHECK(r.min_length() <= expected * (1 + 1e-9));
          // global and lp bracket the closed form: their min length below,
          // their upper bound (the longest pair within D, for global proven)
          // above and within the checker's slack of it.
          REQUIRE(r.bounds.has_value() == (m == Method::global || m == Method::lp));
          if (r.bounds) {
            CHECK(r.bounds->kind == (m == Method::global ? LengthBounds::Kind::proven : LengthBounds::Kind::relaxation));
            // Where friction binds, upper is global's own optimum: exact up
            // to the rounding of its closed form (0.3 comes out 1 ulp low).
            CHECK(r.bounds->upper >= expected - 1e-12 * w);
            CHECK(r.bounds->upper <= expected + 1e-7 * w);
          }
          ++runs;
          if (std::abs(r.min_length() - expected) <= 1e-9 * w) ++reached;
        }
      }
  // Not vacuous: 60 of the 72 runs reach the closed form today; fewer is a
  // method that stopped reaching it.
  INFO(reached << " of " << runs << " method runs reach the closed form");
  CHECK(runs == 72);
  CHECK(reached >= 60);
  // D < w: the edges are w apart, no grasp at all.
  Problem p = test::square_opposite_fingers(2.0, 0.5);
  p.distances.push_back({0, 1, std::nullopt, 1.9});
  for (Method m : kAllMethods) CHECK(solve(p, m).status == Status::none);
}

TEST_CASE("lp states a distance limit between two fingers of one edge exactly: its bound is its answer",
          "[kinematics]") {
  // Square of side 2, fingers 0 and 1 on edge 1, finger 2 on edge 3, at
  // most D apart on edge 1: the LP's rows keep the limit (box_lp.hpp), so
  // nothing is shrunk and its relaxation bound is its answer; global's
  // proven bound is above it.
  const Polygon square({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  std::vector<Finger> fingers(3);
  fingers[0].edge = fingers[1].edge = 1;
  fingers[2].edge = 3;
  for (double D : {0.6, 1.0, 1.5}) {
    Problem p{"same-edge", square, Vec2(1, 1), 0.6, fingers, 0.0, std::nullopt};
    p.distances.push_back({0, 1, std::nullopt, D});
    const Result lp = solve(p, Method::lp), g = solve(p, Method::global);
    INFO("D = " << D << " " << lp.reason);
    REQUIRE(lp.status == Status::found);
    REQUIRE(g.status == Status::found);
    CHECK(lp.certified);
    REQUIRE(lp.bounds);
    CHECK(lp.bounds->upper - lp.min_length() <= tol::kConstraint * p.length_scale());
    CHECK(lp.min_length() <= g.bounds->upper + tol::kConstraint * p.length_scale());
    CHECK(lp.min_length() <= D / 2 + tol::kConstraint * p.length_scale());  // two regions within D
  }
}

TEST_CASE("random annuli and distance limits: every answer holds them, by certificate and by sampled grasps, "
          "and global >= optimize >= heuristic",
          "[kinematics]") {
  test::Rng rng(1202);
  std::uniform_real_distribution<double> unit(0, 1);
  int problems = 0, found = 0, two_pieces = 0, samples = 0, kept_heuristic = 0;
  for (int k = 0; k < test::cases(300); ++k) {
    const Problem p = random_kinematic_problem(rng, k);
    ++problems;
    for (std::size_t i = 0; i < p.fingers.size(); ++i) two_pieces += p.allowed_pieces(i).size() == 2;
    const double slack = 2 * tol::kConstraint * p.length_scale();
    std::map<Method, double> length;  // 0 without regions
    for (Method m : kAllMethods) {
      const Result r = solve(p, m);
      length[m] = r.status == Status::found ? r.min_length() : 0.0;
      if (const auto* o = std::get_if<OptimizeDetails>(&r.details)) kept_heuristic += o->nlopt_min_length.has_value();
      if (r.status != Status::found) continue;
      ++found;
      INFO(to_string(m) << " on " << to_json(p).dump());
      const std::vector<Interval> box = box_of(r.regions);
      CHECK(r.certified);
      const std::optional<std::string> why = constraint_violation(p, box);
      CHECK_FALSE(why);
      for (int n = 0; n < 1000; ++n) {
        std::vector<double> s;
        for (const Interval& iv : box) s.push_back(iv.lo + unit(rng) * iv.length());
        if (n < 4)  // the corners of the first two fingers first
          for (std::size_t i = 0; i < std::min<std::size_t>(2, s.size()); ++i)
            s[i] = (n >> i) & 1 ? box[i].hi : box[i].lo;
        const std::optional<std::string> broken = broken_at(p, s, slack);
        INFO("grasp " << nlohmann::json(s).dump());
        CHECK_FALSE(broken);
        if (broken) break;
        ++samples;
      }
    }
    // global takes the better of its box and optimize's, each polished
    // within the limits (methods/polish.hpp); optimize keeps them in NLopt,
    // and keeps the heuristic's box when that ends longer (growing can lift
    // a shorter construction past a longer one: result.hpp).
    INFO("global " << length[Method::global] << ", optimize " << length[Method::optimize] << ", heuristic "
                   << length[Method::heuristic] << " on " << to_json(p).dump());
    CHECK(length[Method::global] >= length[Method::optimize] - slack);
    CHECK(length[Method::optimize] >= length[Method::heuristic] - slack);
  }
  WARN(kept_heuristic << " problems where optimize kept the heuristic's box");
  WARN(problems << " problems, " << found << " regions found, " << two_pieces << " fingers with two pieces, "
                << samples << " grasps sampled");
  // Case counts scale with --cases (the sanitizer run takes a quarter).
  CHECK(problems >= test::cases(300));
  CHECK(found >= test::cases(300));
  CHECK(two_pieces >= test::cases(300) / 10);
}

TEST_CASE("global's answer is at least every certified random search with the same constraints, and its proven "
          "upper bound above both",
          "[kinematics]") {
  // The independent search (tests/support/independent_search.hpp) judges
  // boxes by constraint_violation, which holds the pieces of the annuli and
  // the distance limits, and by the LP certificate alone: each box it keeps
  // is a certified region set under every constraint. global must reach it
  // (it is exact without distance limits, and with them its answer is the
  // certified lower end of a bracket), and none may pass a proven bound.
  test::Rng rng(1203);
  test::SearchOptions quick;
  quick.grasps = 1000;
  quick.starts = 8;
  quick.refined = 2;
  quick.resolution = 1e-6;
  int searched = 0, closed = 0, with_limits = 0, found = 0;
  for (int k = 0; k < test::cases(300); ++k) {
    const Problem p = random_kinematic_problem(rng, k);
    with_limits += !p.distances.empty();
    const Result r = solve(p, Method::global);
    INFO(to_json(p).dump() << ": " << r.reason);
    const std::optional<test::CertifiedBox> box = test::certified_search(p, rng, quick);
    if (r.status != Status::found) {
      // Nothing certified to find where global finds nothing.
      CHECK_FALSE((box && box->length > tol::kRegion * p.length_scale()));
      continue;
    }
    ++found;
    const double slack = tol::kConstraint * p.length_scale();
    if (!p.distances.empty()) {
      REQUIRE(r.bounds);
      CHECK(r.bounds->upper >= r.min_length());
      closed += r.bounds->upper - r.min_length() <= 1e-6 * p.length_scale();
    }
    if (box) {
      ++searched;
      // The search's boxes may use constraint_violation's slack on pieces
      // and limits; the bound allows it on the limits only.
      INFO("search " << box->length << ", global " << r.min_length());
      CHECK(box->length <= r.min_length() + slack);
      if (r.bounds) CHECK(box->length <= r.bounds->upper + slack);
    }
  }
  WARN(found << " solved, " << with_limits << " with distance limits, " << searched << " with a certified search, "
             << closed << " with distance limits and a gap under 1e-6 L");
  CHECK(found >= test::cases(300) / 3);
  CHECK(searched >= found * 2 / 3);
}

TEST_CASE("optimize keeps the distance limits in its NLopt run: certified, below global's proven bound, often on it",
          "[kinematics]") {
  // Near-regular polygons, a maximum distance between fingers 0 and 1 of 1
  // to 1.3 times their edges' midpoint distance. Shrinking a box about its
  // centre (what every method's box gets) loses length when the box is not
  // centred on the limit; optimize's NLopt run moves the regions instead.
  test::Rng rng(1204);
  std::uniform_real_distribution<double> unit(0, 1);
  int found = 0, on_bound = 0, binding = 0;
  for (int k = 0; k < test::cases(150); ++k) {
    const std::size_t n = 2 + k % 3, m = 2 * n + 2 * (k % 2);
    std::vector<Vec2> v;
    for (std::size_t i = 0; i < m; ++i) {
      const double a = 2 * M_PI * (static_cast<double>(i) + 0.3 * (unit(rng) - 0.5)) / static_cast<double>(m);
      v.emplace_back(std::cos(a), std::sin(a));
    }
    const Polygon polygon(v);
    std::vector<Finger> fingers(n);
    for (std::size_t i = 0; i < n; ++i) fingers[i].edge = (i * m / n + k) % m;
    Problem p{"near-regular", polygon, polygon.centroid(), 0.2 + 0.6 * unit(rng), fingers, 0.0, std::nullopt};
    const auto mid = [&](std::size_t i) {
      const Edge& e = p.polygon.edge(p.fingers[i].edge);
      return e.point_at(e.length / 2);
    };
    p.distances.push_back({0, 1, std::nullopt, (mid(0) - mid(1)).norm() * (1.0 + 0.3 * unit(rng))});
    const Result g = solve(p, Method::global), o = solve(p, Method::optimize);
    INFO(to_json(p).dump() << ": " << o.reason);
    if (g.status != Status::found || o.status != Status::found) continue;
    ++found;
    CHECK(o.certified);
    REQUIRE(g.bounds);
    CHECK(o.min_length() <= g.bounds->upper + tol::kConstraint * p.length_scale());
    CHECK(g.min_length() >= o.min_length() - tol::kConstraint * p.length_scale());
    binding += g.bounds->upper > g.min_length() + 1e-6 * p.length_scale();
    on_bound += o.min_length() >= g.bounds->upper - 1e-6 * p.length_scale();
  }
  WARN(found << " problems solved, " << binding << " where global's answer is below its bound, " << on_bound
             << " where optimize reaches the bound");
  CHECK(found >= test::cases(150) / 2);
  CHECK(on_bound >= found / 2);
  // global's box shrunk about its centres alone stayed below its bound on
  // 112 of 146; polished within the limits (methods/polish.hpp), 5 of 150.
  CHECK(binding <= found / 10);
}

TEST_CASE("where every NLopt start breaks a distance limit, optimize polishes its box without the limits within "
          "them",
          "[kinematics]") {
  // Found by sweeps of 1000 random kinematic problems (seed 777; k = 376 and
  // 968 alike): optimize used to answer `none` ("NLopt found no box of
  // positive size in any of the N subspaces"): SLSQP stays on the side of a
  // minimum distance it starts on, and every start, from the heuristic's
  // choices, broke one. At k = 538 the heuristic's box (a quarter-point
  // step-1 choice), grown and fitted, kept every limit, and optimize kept it
  // (where a std::get once crashed); at k = 470 the heuristic has none.
  // Global's polish found longer regions in both.
  const std::map<std::string, std::string> problems{
      {"k538", R"({"center_of_mass":[0.021039297066193563,-0.1662179204180386],"distances":[{"fingers":[0,1],"max":1.55248328310343},{"fingers":[1,3],"min":1.196156644156446},{"fingers":[2,3],"max":1.5904959821772957}],"fingers":[{"edge":0,"workspace":{"center":[-0.6261005007809738,-0.7716570703751872],"inner_radius":0.36318795924005476,"radius":2.2529762550825705}},{"edge":1},{"edge":2,"workspace":{"center":[-0.06263659243831138,0.10800742918182249],"inner_radius":1.1214035060609846,"radius":1.4842406046580285}},{"edge":0,"workspace":{"center":[-1.1422300864943795,-0.6798395039212519],"inner_radius":1.1883010625716033,"radius":1.7386970402244544}}],"friction":0.0,"min_gap":0.0,"name":"random","polygon":[[0.2169209500659688,1.1930418920708448],[-1.0033050186138897,-0.7640722772183125],[0.8037470828045093,-0.9483207700387197]]})"},
      {"k470", R"({"center_of_mass":[0.0932898161216085,-0.004956628425675444],"distances":[{"fingers":[0,2],"min":1.7354734623056254},{"fingers":[0,3],"min":1.174627576064376},{"fingers":[1,3],"min":1.1336550452871619},{"fingers":[2,3],"max":1.5549893563207244},{"fingers":[3,4],"min":1.0946369141387882}],"fingers":[{"edge":0,"workspace":{"center":[0.16163014405536605,1.0043890689417234],"inner_radius":1.0058865697642576,"radius":1.4368910030755604}},{"edge":1},{"edge":2},{"edge":0},{"edge":1,"workspace":{"center":[-1.00334840432576,-0.10752807127402372],"inner_radius":0.19396790156735247,"radius":1.7615195426790815}}],"friction":0.0,"min_gap":0.35216254048869233,"name":"random","polygon":[[0.5374063108148137,1.0526612551050711],[-1.110223258947906,-0.11304476411670557],[0.8510270856047317,-0.7763656226254603]]})"}};
  for (const auto& [name, text] : problems) {
    INFO(name);
    const Problem p = parse_problem(json::parse(text), name);
    const Result heuristic = solve(p, Method::heuristic), optimize = solve(p, Method::optimize),
                 global = solve(p, Method::global);
    const double slack = tol::kConstraint * p.length_scale();
    REQUIRE(optimize.status == Status::found);
    CHECK(optimize.certified);
    CHECK_FALSE(constraint_violation(p, box_of(optimize.regions)));
    CHECK(optimize.min_length() > tol::kRegion * p.length_scale());
    if (heuristic.status == Status::found) CHECK(optimize.min_length() >= heuristic.min_length() - slack);
    CHECK(global.min_length() >= optimize.min_length() - slack);
  }
}
