#include "support/random_problems.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <nlohmann/json.hpp>

#include "model/dependent_sets.hpp"
#include "model/problem_json.hpp"
#include "fcregions/result.hpp"
#include "constraints/constraints.hpp"
#include "fcregions/solve.hpp"
#include "quality/quality.hpp"

namespace fcregions::test {
namespace {
constexpr double kTwoPi = 6.283185307179586;

std::vector<double> sorted_angles(Rng& rng, std::size_t n) {
  // Angles spread at least a little apart, so no edge is vanishingly short.
  std::uniform_real_distribution<double> jitter(-0.35, 0.35);
  std::vector<double> a;
  for (std::size_t i = 0; i < n; ++i) a.push_back((i + 0.5 + jitter(rng)) * kTwoPi / n);
  std::sort(a.begin(), a.end());
  return a;
}

// In a third of the problems, a min_gap of 2 % to 20 % of the shortest edge
// (so that two or three fingers still fit on any edge); 0 otherwise. It
// binds only where fingers share an edge.
double random_min_gap(Rng& rng, const Polygon& poly) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (unit(rng) >= 1.0 / 3) return 0.0;
  double shortest = poly.edge(0).length;
  for (std::size_t k = 1; k < poly.size(); ++k) shortest = std::min(shortest, poly.edge(k).length);
  return (0.02 + 0.18 * unit(rng)) * shortest;
}
}  // namespace

std::vector<Vec2> random_convex_polygon(Rng& rng, std::size_t n) {
  std::uniform_real_distribution<double> axis(0.5, 1.5);
  const double ax = axis(rng), ay = axis(rng);
  std::vector<Vec2> v;
  for (double t : sorted_angles(rng, n)) v.emplace_back(ax * std::cos(t), ay * std::sin(t));
  return v;
}

std::vector<Vec2> random_star_polygon(Rng& rng, std::size_t n) {
  std::uniform_real_distribution<double> radius(0.3, 1.0);
  std::vector<Vec2> v;
  for (double t : sorted_angles(rng, n)) {
    const double r = radius(rng);
    v.emplace_back(r * std::cos(t), r * std::sin(t));
  }
  return v;
}

std::vector<Vec2> regular_polygon(std::size_t n, double phase) {
  std::vector<Vec2> v;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = phase + kTwoPi * i / n;
    v.emplace_back(std::cos(t), std::sin(t));
  }
  return v;
}

Problem random_problem(Rng& rng, const RandomProblemOptions& o) {
  std::uniform_int_distribution<std::size_t> count(o.min_vertices, o.max_vertices);
  const std::size_t n = count(rng);
  Polygon poly(o.convex ? random_convex_polygon(rng, n) : random_star_polygon(rng, n));
  std::uniform_real_distribution<double> unit(0.0, 1.0), jitter(-0.1, 0.1);
  const Vec2 com = poly.centroid() + Vec2(jitter(rng), jitter(rng));
  std::vector<std::size_t> edges(n);
  for (std::size_t k = 0; k < n; ++k) edges[k] = k;
  std::shuffle(edges.begin(), edges.end(), rng);
  std::vector<Finger> fingers;
  for (std::size_t i = 0; i < o.fingers; ++i) {
    Finger f;
    const bool share = o.shared_edges && i > 0 && unit(rng) < 0.4;
    f.edge = share ? fingers[i - 1].edge : edges[i % n];
    const Edge& e = poly.edge(f.edge);
    if (o.kinematic_limits && unit(rng) < 0.5) {
      double a = unit(rng) * e.length, b = unit(rng) * e.length;
      if (a > b) std::swap(a, b);
      if (b - a > 1e-3 * e.length) f.reach = Interval{a, b};
    }
    if (o.kinematic_limits && unit(rng) < 0.3) {
      const Vec2 c = e.point_at(unit(rng) * e.length) + 0.2 * Vec2(jitter(rng), jitter(rng));
      f.workspace = Disk{c, (0.2 + unit(rng)) * e.length};
    }
    fingers.push_back(f);
  }
  const double gap = random_min_gap(rng, poly);
  return Problem{"random", std::move(poly), com, o.friction, std::move(fingers), gap, std::nullopt};
}

std::vector<double> random_grasp(Rng& rng, const Problem& problem) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> s;
  for (std::size_t i = 0; i < problem.fingers.size(); ++i) {
    const Interval iv = problem.allowed(i).value_or(
        Interval{0.0, problem.polygon.edge(problem.fingers[i].edge).length});
    s.push_back(iv.lo + unit(rng) * iv.length());
  }
  return s;
}

Problem degenerate_problem(Rng& rng, std::size_t fingers, bool friction) {
  const std::size_t sides[] = {4, 6, 8};
  const std::size_t n = sides[std::uniform_int_distribution<int>(0, 2)(rng)];
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> edge(0, n - 1);
  Polygon poly(regular_polygon(n, unit(rng)));
  std::vector<Finger> f(fingers);
  for (Finger& finger : f) finger.edge = edge(rng);
  const double mu = !friction ? 0.0 : unit(rng) < 0.5 ? std::tan(kTwoPi / (2 * n)) : 0.1 + unit(rng);
  const Vec2 com = unit(rng) < 0.5 ? poly.centroid() : poly.centroid() + 0.1 * Vec2(unit(rng), unit(rng));
  const double gap = random_min_gap(rng, poly);
  return Problem{"degenerate", std::move(poly), com, mu, std::move(f), gap, std::nullopt};
}

std::vector<double> grasp_on_concurrency(Rng& rng, const Problem& problem, const GraspModel& model) {
  std::vector<double> s = random_grasp(rng, problem);
  const std::vector<DependentSet> sets = dependent_sets(model);
  if (sets.empty()) return s;
  const DependentSet& v = sets[std::uniform_int_distribution<std::size_t>(0, sets.size() - 1)(rng)];
  const std::size_t finger = model.primitives[v.members[0]].finger;
  // T_v is affine in s[finger] with a non-zero coefficient (docs/theory.md section 3).
  const double moved = s[finger] - v.torque.at(s) / v.torque.coef[finger];
  const Interval iv = problem.allowed(finger).value_or(
      Interval{0.0, problem.polygon.edge(problem.fingers[finger].edge).length});
  if (moved >= iv.lo && moved <= iv.hi) s[finger] = moved;
  return s;
}

Problem sweep_problem(Rng& rng, int k) {
  RandomProblemOptions o;
  o.friction = k % 2 == 0 ? 0.0 : std::uniform_real_distribution<double>(0.05, 2.0)(rng);
  o.fingers = o.friction == 0 ? 3 + (k / 2) % 6 : 2 + (k / 2) % 5;
  o.convex = (k / 3) % 3 != 0;
  o.kinematic_limits = (k / 5) % 2 == 1;
  o.shared_edges = (k / 7) % 3 == 0;
  return random_problem(rng, o);
}

Problem near_regular_problem(Rng& rng, std::size_t fingers, double friction, double jitter) {
  const std::size_t n = std::uniform_int_distribution<std::size_t>(std::max<std::size_t>(fingers, 3), 8)(rng);
  std::uniform_real_distribution<double> unit(0.0, 1.0), shake(-jitter, jitter);
  std::vector<Vec2> v = regular_polygon(n, kTwoPi * unit(rng));
  for (Vec2& p : v) p += Vec2(shake(rng), shake(rng));
  Polygon poly(v);
  std::vector<std::size_t> edges(n);
  for (std::size_t k = 0; k < n; ++k) edges[k] = k;
  std::shuffle(edges.begin(), edges.end(), rng);
  std::vector<Finger> f(fingers);
  for (std::size_t i = 0; i < fingers; ++i) f[i].edge = edges[i];
  const Vec2 com = poly.centroid();
  const double gap = random_min_gap(rng, poly);
  return Problem{"near-regular", std::move(poly), com, friction, std::move(f), gap, std::nullopt};
}

std::vector<double> grasp_near_critical(Rng& rng, const Problem& problem, const GraspModel& model, double margin) {
  std::vector<double> s = random_grasp(rng, problem);
  const std::vector<DependentSet> sets = dependent_sets(model);
  if (sets.empty()) return s;
  for (int round = 0; round < 4; ++round) {
    std::size_t ccw = 0, cw = 0;
    for (std::size_t k = 1; k < sets.size(); ++k) {
      if (sets[k].torque.at(s) > sets[ccw].torque.at(s)) ccw = k;
      if (sets[k].torque.at(s) < sets[cw].torque.at(s)) cw = k;
    }
    const bool ccw_binds = sets[ccw].torque.at(s) < -sets[cw].torque.at(s);
    const DependentSet& v = sets[ccw_binds ? ccw : cw];
    const double target = ccw_binds ? margin : -margin;
    const std::size_t m = std::uniform_int_distribution<std::size_t>(0, v.members.size() - 1)(rng);
    const std::size_t finger = model.primitives[v.members[m]].finger;
    const double moved = s[finger] - (v.torque.at(s) - target) / v.torque.coef[finger];
    const Interval iv = problem.allowed(finger).value_or(
        Interval{0.0, problem.polygon.edge(problem.fingers[finger].edge).length});
    s[finger] = std::clamp(moved, iv.lo, iv.hi);
  }
  return s;
}

std::optional<std::vector<Interval>> longer_box_near(Rng& rng, const Problem& problem,
                                                     const std::vector<Interval>& box, double min_length) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Interval> out, allowed;
  for (std::size_t i = 0; i < box.size(); ++i) {
    const std::optional<Interval> a = problem.allowed(i);
    if (!a) return std::nullopt;
    const double length = std::min(a->length(), std::max(box[i].length(), min_length * (1 + 0.01 * unit(rng) * unit(rng))));
    if (length < min_length) return std::nullopt;
    const double centre = (box[i].lo + box[i].hi) / 2 + 0.05 * min_length * (unit(rng) - 0.5);
    const double lo = std::clamp(centre - length / 2, a->lo, a->hi - length);
    out.push_back({lo, lo + length});
    allowed.push_back(*a);
  }
  // Fingers sharing an edge keep their order in `box`, pushed min_gap apart
  // upwards, then pulled back under their upper limits.
  for (std::size_t e = 0; e < problem.polygon.size(); ++e) {
    std::vector<std::size_t> chain;
    for (std::size_t i = 0; i < box.size(); ++i)
      if (problem.fingers[i].edge == e) chain.push_back(i);
    std::sort(chain.begin(), chain.end(), [&](std::size_t a, std::size_t b) {
      return box[a].lo + box[a].hi < box[b].lo + box[b].hi;
    });
    auto shift = [&](std::size_t i, double by) { out[i] = {out[i].lo + by, out[i].hi + by}; };
    for (std::size_t k = 1; k < chain.size(); ++k)
      shift(chain[k], std::max(0.0, out[chain[k - 1]].hi + problem.min_gap - out[chain[k]].lo));
    for (std::size_t k = chain.size(); k-- > 0;) {
      const double ceiling = k + 1 < chain.size() ? std::min(allowed[chain[k]].hi, out[chain[k + 1]].lo - problem.min_gap)
                                                  : allowed[chain[k]].hi;
      shift(chain[k], std::min(0.0, ceiling - out[chain[k]].hi));
    }
  }
  if (constraint_violation(problem, out)) return std::nullopt;
  return out;
}

std::string describe(const Problem& problem, const std::vector<double>& grasp) {
  return "problem: " + to_json(problem).dump() + "  grasp: " + nlohmann::json(grasp).dump();
}

std::optional<Problem> with_reachable_threshold(Problem p, double fraction) {
  const Result plain = solve(p, Method::global);
  if (plain.status != Status::found) return std::nullopt;
  std::vector<double> centre;
  for (const Region& r : plain.regions) centre.push_back((r.s.lo + r.s.hi) / 2);
  const double best = grasp_quality(build_grasp_model(p), torque_scale(p), centre).epsilon;
  if (!(best > 1e-6)) return std::nullopt;
  p.min_quality = best * fraction;
  return p;
}

std::vector<Eigen::Vector3d> random_wrenches(Rng& rng, int forces, double torque, int copies) {
  constexpr double kTwoPi = 6.28318530717958647692;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> w;
  for (int k = 0; k < forces; ++k) {
    const double a = kTwoPi * unit(rng);
    for (int copy = 0; copy < copies; ++copy) w.emplace_back(std::cos(a), std::sin(a), torque * (2 * unit(rng) - 1));
  }
  return w;
}

std::vector<Interval> box_around(Rng& rng, const Problem& p, const std::vector<double>& t, double L) {
  std::uniform_real_distribution<double> decade(-6.0, -1.0), unit(0.0, 1.0);
  std::vector<Interval> box;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double length = L * std::pow(10.0, decade(rng)), before = unit(rng) * length;
    const Interval allowed = *p.allowed(i);
    box.push_back({std::max(allowed.lo, t[i] - before), std::min(allowed.hi, t[i] - before + length)});
  }
  return box;
}

std::string wrench_text(const std::vector<Eigen::Vector3d>& w) {
  std::ostringstream os;
  os.precision(17);
  os << "wrenches";
  for (const Eigen::Vector3d& x : w) os << " (" << x.x() << ", " << x.y() << ", " << x.z() << ")";
  return os.str();
}

}  // namespace fcregions::test
