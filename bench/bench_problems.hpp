#pragma once
// Problems the benchmark programs share.

#include <cmath>
#include <random>
#include <vector>

#include "fcregions/problem.hpp"

namespace fcregions::bench {

// Regular n-gon of circumradius 1, one finger per edge, centre of mass at
// the centre.
inline Problem regular_problem(std::size_t n, double mu) {
  std::vector<Vec2> v;
  for (std::size_t k = 0; k < n; ++k) {
    const double a = 0.1 + 2 * 3.14159265358979323846 * k / n;
    v.emplace_back(std::cos(a), std::sin(a));
  }
  std::vector<Finger> f(n);
  for (std::size_t i = 0; i < n; ++i) f[i].edge = i;
  return Problem{"regular", Polygon(v), Vec2(0, 0), mu, std::move(f), 0.0};
}

// A fixed irregular convex polygon of `vertices` edges (points on an ellipse
// at jittered angles), centre of mass at its centroid, finger i on edge
// (5 i) mod vertices: distinct edges while fingers <= vertices and
// gcd(5, vertices) = 1, several fingers per edge beyond.
inline Problem irregular_problem(std::size_t fingers, double mu, std::size_t vertices) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  std::vector<Vec2> v;
  for (std::size_t k = 0; k < vertices; ++k) {
    const double a = (k + 0.5 + jitter(rng)) * 2 * 3.14159265358979323846 / vertices;
    v.emplace_back(1.3 * std::cos(a), 0.8 * std::sin(a));
  }
  Polygon poly(v);
  std::vector<Finger> f(fingers);
  for (std::size_t i = 0; i < fingers; ++i) f[i].edge = 5 * i % vertices;
  const Vec2 com = poly.centroid();
  return Problem{"bench", std::move(poly), com, mu, std::move(f), 0.0};
}

}  // namespace fcregions::bench
