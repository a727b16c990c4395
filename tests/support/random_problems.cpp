#include "support/random_problems.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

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
  return Problem{"random", std::move(poly), com, o.friction, std::move(fingers), 0.0};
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

std::string describe(const Problem& problem, const std::vector<double>& grasp) {
  return "problem: " + to_json(problem).dump() + "  grasp: " + nlohmann::json(grasp).dump();
}

}  // namespace fcregions::test
