// The trade-off curve (tradeoff.hpp, docs/quality.md section 8): its
// envelopes are non-increasing and bracket each other, every point's
// regions keep their q, q = 0 is solve()'s answer, the pinwheel's closed
// form at every point, q_max above every sampled grasp and nothing found
// above it, and the command line.

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "closure/closure_model.hpp"
#include "fcregions/figure.hpp"
#include "quality/quality.hpp"
#include "io/result_json.hpp"
#include "base/tolerance.hpp"
#include "fcregions/tradeoff.hpp"
#include "pipeline/threshold_exact.hpp"
#include "support/closed_forms.hpp"
#include "support/random_problems.hpp"
#include "support/run_cli.hpp"
#include "support/shipped_problems.hpp"
#include "support/wrench_hull.hpp"
#include "constraints/constraints.hpp"
#include "fcregions/solve.hpp"

using namespace fcregions;
using test::Rng;
namespace fs = std::filesystem;

namespace {

// Lengths that agree up to the resolution of every length check.
double same_length(const Problem& p) { return tol::kConstraint * p.length_scale(); }

// The facets a found point lists at each corner against qhull's hull of
// that corner's wrenches (tests/support/wrench_hull.hpp, torques scaled by
// L = rho here): every plane of the hull at the corner's minimum (within
// 1e-9) whose normal lies in the corner's hemisphere has its vertices
// within one listed facet, and the list holds no more than those planes
// and the equator's direction.
void check_facets(const Problem& p, const ClosureModel& closure, const TradeoffPoint& pt) {
  if (p.torque_scale || pt.q == 0 || !pt.binds) return;
  const std::vector<Interval> box = box_of(pt.result.regions);
  for (const CornerFacet& f : pt.binds->facets) {
    CAPTURE(f.corner, f.value);
    const bool low = f.corner == "low";
    const std::vector<double> t = low ? closure.low_corner(box) : closure.high_corner(box);
    const auto hull = test::wrench_hull(test::scaled_wrenches(closure.model(), t));
    if (!hull || !(f.value > 0)) continue;  // a flat hull: qhull builds none
    // qhull triangulates: its facets on one plane are merged.
    std::vector<std::pair<Eigen::Vector3d, std::set<std::string>>> planes;
    for (const test::HullFacet& h : *hull) {
      if (std::abs(-h.offset - f.value) > 1e-9 || (low ? h.normal.z() < -1e-12 : h.normal.z() > 1e-12)) continue;
      auto same = std::find_if(planes.begin(), planes.end(),
                               [&](const auto& plane) { return (plane.first - h.normal).norm() <= 1e-9; });
      if (same == planes.end()) same = planes.insert(planes.end(), {h.normal, {}});
      for (int j : h.points) same->second.insert(label(closure.model().primitives[j]));
    }
    for (const auto& plane : planes) {
      const auto& vertices = plane.second;  // not a structured binding: clang 14 cannot capture one
      CAPTURE(std::vector<std::string>(vertices.begin(), vertices.end()));
      CHECK(std::any_of(f.facets.begin(), f.facets.end(), [&](const std::vector<std::string>& listed) {
        return std::all_of(vertices.begin(), vertices.end(), [&](const std::string& v) {
          return std::find(listed.begin(), listed.end(), v) != listed.end();
        });
      }));
    }
    CHECK(f.facets.size() <= planes.size() + 1);
  }
}

// What holds for every curve: q from 0 to q_max increasing; each found
// point's regions keep its q (box_quality, exact, and its corners by
// grasp_quality) with its raw bounds in order; both envelopes
// non-increasing, the lower one at least the raw lower bound and the upper
// one at most the raw upper bound; and the lower envelope never above the
// upper one (a box certified at q' >= q against a bound proven at
// q'' <= q: independent computations that must agree).
void check_curve(const Problem& p, const Tradeoff& curve, std::size_t points) {
  INFO(problem_text(p));
  REQUIRE(curve.points.size() == points);
  CHECK(curve.points.front().q == 0);
  CHECK(curve.points.back().q == curve.q_max.epsilon);
  const ClosureModel closure(build_grasp_model(p));
  const double rho = torque_scale(p);
  for (std::size_t k = 0; k < points; ++k) {
    const TradeoffPoint& pt = curve.points[k];
    CAPTURE(k, pt.q);
    if (k > 0) CHECK((pt.q > curve.points[k - 1].q || curve.q_max.epsilon == 0));
    CHECK(!pt.result.failed_certificate());
    if (pt.result.status == Status::found) {
      const std::vector<Interval> box = box_of(pt.result.regions);
      CHECK(box_quality(closure, rho, box).epsilon >= pt.q);
      for (const auto& corner : {closure.low_corner(box), closure.high_corner(box)})
        CHECK(grasp_quality(closure.model(), rho, corner).epsilon >= pt.q - 1e-12);
      REQUIRE(pt.lower);
      CHECK(*pt.lower == pt.result.min_length());
      if (pt.upper) CHECK(*pt.lower <= *pt.upper + same_length(p));
      REQUIRE(pt.binds);
      check_facets(p, closure, pt);
    } else {
      CHECK(!pt.lower);
    }
    if (pt.lower) CHECK(pt.lower_envelope >= *pt.lower);
    if (pt.upper) {
      REQUIRE(pt.upper_envelope);
      CHECK(*pt.upper_envelope <= *pt.upper);
    }
    if (pt.upper_envelope) CHECK(pt.lower_envelope <= *pt.upper_envelope + same_length(p));
    if (k > 0) {
      const TradeoffPoint& before = curve.points[k - 1];
      CHECK(pt.lower_envelope <= before.lower_envelope);
      if (before.upper_envelope) {
        REQUIRE(pt.upper_envelope);
        CHECK(*pt.upper_envelope <= *before.upper_envelope);
      }
    }
    if (pt.lower_from) {
      REQUIRE(*pt.lower_from >= k);
      CHECK(curve.points[*pt.lower_from].lower == pt.lower_envelope);
    }
  }
}

// A random grasp of the allowed sets, when it is feasible (no two fingers
// of one edge closer than min_gap or out of order, every distance limit
// kept: problems here have none).
std::optional<std::vector<double>> feasible_grasp(Rng& rng, const Problem& p) {
  const std::vector<double> t = test::random_grasp(rng, p);
  std::vector<Interval> box;
  for (std::size_t i = 0; i < t.size(); ++i) {
    bool inside = false;
    for (const Interval& piece : p.allowed_pieces(i)) inside = inside || (piece.lo <= t[i] && t[i] <= piece.hi);
    if (!inside) return std::nullopt;
    box.push_back({t[i], t[i]});
  }
  if (constraint_violation(p, box)) return std::nullopt;
  return t;
}

// q_max is the epsilon of a feasible grasp, at least that of every
// sampled feasible grasp, and its proven upper bound is above both; just
// above it (1e-6 relative) the method finds nothing (tradeoff_curve's
// probes restart the search where it does).
void check_q_max(Rng& rng, const Problem& p, const BestGrasp& best, Method method) {
  INFO(problem_text(p));
  const GraspModel model = build_grasp_model(p);
  const double rho = torque_scale(p);
  CHECK(best.upper >= best.epsilon);
  if (best.epsilon > 0) {
    REQUIRE(best.grasp.size() == p.fingers.size());
    CHECK(grasp_quality(model, rho, best.grasp).epsilon == best.epsilon);
  }
  int sampled = 0;
  for (int k = 0; k < test::cases(300); ++k) {
    const auto t = feasible_grasp(rng, p);
    if (!t) continue;
    ++sampled;
    const double epsilon = grasp_quality(model, rho, *t).epsilon;
    CHECK(epsilon <= best.epsilon);
    CHECK(epsilon <= best.upper);
  }
  // A problem with no feasible grasp (a workspace that misses its edge)
  // gives none to either sampling.
  CHECK((sampled > 0) == (best.sampled > 0));
  Problem above = p;
  above.min_quality = best.epsilon * (1 + 1e-6) + 1e-12;
  const Result r = solve(above, method);
  CHECK(r.status != Status::found);
}

std::string without_seconds(const Result& r, const Problem& p) {
  Result copy = r;
  copy.seconds = 0;
  return result_file_text({copy}, p).value_or("uncertified");
}

}  // namespace

TEST_CASE("the trade-off curve reproduces the pinwheel's closed form at each point", "[tradeoff]") {
  const Problem p = load_problem(test::shipped_problem("square-pinwheel.json"));
  const std::size_t points = 5;
  const Tradeoff curve = tradeoff_curve(p, Method::global, points);
  check_curve(p, curve, points);
  // The symmetric grasp at offset 1 (the square's corners) has
  // epsilon b / sqrt(1 + 4 b^2), b = 1 / rho = 1 / sqrt(2) (docs/quality.md
  // section 5): 1 / sqrt(6).
  CHECK(curve.q_max.epsilon >= 1 / std::sqrt(6.0) - 1e-12);
  // The proven bound closes on it here (measured: within 1e-9 relative).
  CHECK(curve.q_max.upper >= 1 / std::sqrt(6.0) - 1e-12);
  CHECK(curve.q_max.upper - curve.q_max.epsilon <= kExactGap * curve.q_max.epsilon);
  for (const TradeoffPoint& pt : curve.points) {
    CAPTURE(pt.q);
    if (pt.q == 0) {
      CHECK(std::abs(*pt.lower - 1) <= 1e-12);  // the pinwheel regions (closed_forms.hpp)
      continue;
    }
    const double z = test::pinwheel_length(pt.q);
    if (!(z > tol::kRegion * p.length_scale())) {
      CHECK(pt.result.status != Status::found);  // q_max: regions of length 0 are no answer
      continue;
    }
    REQUIRE(pt.result.status == Status::found);
    // The symmetric regions keep q, so the proven bound is at least z.
    REQUIRE(pt.upper);
    CHECK(pt.upper_is == "proven");
    CHECK(*pt.upper >= z - 1e-12);
    CHECK(std::abs(*pt.lower - z) <= 1e-9);
    WARN("q = " << pt.q << ": lower - z = " << *pt.lower - z << ", upper - z = " << *pt.upper - z << ", binds "
                << pt.binds->label);
  }
}

TEST_CASE("the q = 0 point is solve()'s answer, byte for byte", "[tradeoff]") {
  for (const std::string name : {"square-pinwheel.json", "fig5c-triangle-friction.json", "square-friction-reach.json"}) {
    Problem p = load_problem(test::shipped_problem(name));
    p.min_quality = 0.05;  // the curve ignores the problem's own threshold
    Problem plain = p;
    plain.min_quality = std::nullopt;
    for (Method m : {Method::global, Method::optimize}) {
      CAPTURE(name, to_string(m));
      const Tradeoff curve = tradeoff_curve(p, m, 2);
      CHECK(without_seconds(curve.points.front().result, p) == without_seconds(solve(plain, m), p));
    }
  }
}

TEST_CASE("the trade-off curve is non-increasing on the shipped problems", "[tradeoff]") {
  Rng rng(1111);
  int knees = 0;
  for (const std::string& file : test::shipped_problem_share()) {
    const Problem p = load_problem(file);
    CAPTURE(file);
    const Tradeoff curve = tradeoff_curve(p, Method::global, 3);
    check_curve(p, curve, 3);
    for (const TradeoffPoint& pt : curve.points) knees += pt.knee;
    if (p.distances.empty()) check_q_max(rng, p, curve.q_max, Method::global);
  }
  WARN("knees on the shipped problems at K = 3: " << knees);
}

TEST_CASE("the trade-off curve is non-increasing on random problems", "[tradeoff]") {
  Rng rng(1112);
  for (int k = 0; k < test::cases(12); ++k) {
    test::RandomProblemOptions options;
    options.fingers = 3 + k % 2;
    options.friction = k % 3 == 0 ? 0.0 : 0.3 + 0.2 * (k % 4);
    options.convex = k % 4 != 3;
    options.kinematic_limits = k % 5 == 4;
    const Problem p = test::random_problem(rng, options);
    CAPTURE(k);
    const Method method = k % 3 == 2 ? Method::optimize : Method::global;
    const Tradeoff curve = tradeoff_curve(p, method, 4);
    check_curve(p, curve, 4);
    check_q_max(rng, p, curve.q_max, method);
  }
}

TEST_CASE("the tradeoff command writes the curve, its table and its figure", "[tradeoff][cli]") {
  const fs::path dir = test::scratch_dir("tradeoff-cli");
  const std::string pinwheel = test::shipped_problem("square-pinwheel.json");
  const fs::path out = dir / "curve.json", svg = dir / "curve.svg";
  const test::CliRun r =
      test::run_cli("tradeoff " + pinwheel + " --points 3 -o " + out.string() + " --svg " + svg.string());
  INFO(r.err);
  REQUIRE(r.status == 0);
  CHECK(r.out.find("q_max") != std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(test::slurp(out));
  CHECK(j["problem"] == "square-pinwheel");
  CHECK(j["method"] == "global");
  REQUIRE(j["points"].size() == 3);
  CHECK(j["points"][0]["q"] == 0.0);
  CHECK(j["points"][0]["result"]["status"] == "found");
  CHECK(std::abs(j["points"][1]["lower"].get<double>() - test::pinwheel_length(j["points"][1]["q"].get<double>())) <=
        1e-9);
  if (figures_available()) CHECK(test::slurp(svg).find("<svg") != std::string::npos);
  // Without -o the JSON goes to stdout, and is the same but for the times.
  const test::CliRun plain = test::run_cli("tradeoff " + pinwheel + " --points 3");
  REQUIRE(plain.status == 0);
  const nlohmann::json k = nlohmann::json::parse(plain.out);
  CHECK(k["points"][1]["lower"] == j["points"][1]["lower"]);
}

TEST_CASE("bad tradeoff input exits 2 with one line naming the file or the option", "[tradeoff][cli]") {
  const fs::path dir = test::scratch_dir("tradeoff-bad");
  const std::string pinwheel = test::shipped_problem("square-pinwheel.json");
  const fs::path bad = dir / "bad.json";
  {
    std::ofstream(bad) << R"({"polygon": [[-1,-1],[1,-1],[1,1],[-1,1]], "fingers": [{"edge": 9}]})";
  }
  const fs::path out = dir / "never.json";
  const std::pair<std::string, std::string> cases[] = {
      {"tradeoff " + pinwheel + " --points 1", "--points"},
      {"tradeoff " + pinwheel + " --points -3", "--points"},
      {"tradeoff " + pinwheel + " --points 0", "--points"},
      {"tradeoff " + pinwheel + " --method best", "--method"},
      {"tradeoff " + pinwheel + " --svg curve.txt", "--svg"},
      {"tradeoff " + bad.string() + " -o " + out.string(), bad.string() + ": fingers[0].edge"},
      {"tradeoff " + (dir / "missing.json").string(), (dir / "missing.json").string()},
  };
  for (const auto& [args, names] : cases) {
    CAPTURE(args);
    const test::CliRun r = test::run_cli(args);
    CHECK(r.status == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.err.find(names) != std::string::npos);
    CHECK(r.out.empty());
  }
  CHECK(!fs::exists(out));
}
