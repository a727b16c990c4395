#pragma once
// Seeded random problems for property tests. Every generator takes the
// random engine; a failing case prints its problem as JSON (to_json) and
// grasp, which pastes back into a problem file.

#include <random>
#include <vector>

#include "fcregions/problem.hpp"

namespace fcregions::test {

// Scale of the random case counts (tests/main.cpp: --cases).
inline double case_scale = 1.0;
inline int cases(int base) { return std::max(1, static_cast<int>(base * case_scale)); }

using Rng = std::mt19937_64;

// Convex: n points on an ellipse at sorted random angles.
std::vector<Vec2> random_convex_polygon(Rng& rng, std::size_t n);
// Star-shaped about the origin, random radii: simple, usually not convex.
std::vector<Vec2> random_star_polygon(Rng& rng, std::size_t n);
// Regular n-gon of circumradius 1 (parallel edges when n is even).
std::vector<Vec2> regular_polygon(std::size_t n, double phase = 0.0);

struct RandomProblemOptions {
  std::size_t fingers = 4;
  double friction = 0.0;          // 0: frictionless
  bool convex = true;
  std::size_t min_vertices = 3, max_vertices = 8;
  bool kinematic_limits = false;  // random reach intervals and workspace disks
  bool shared_edges = false;      // put several fingers on one edge on purpose
};

// A valid problem: random polygon, centre of mass near the centroid, fingers
// on random edges (distinct while there are enough edges, unless
// shared_edges).
Problem random_problem(Rng& rng, const RandomProblemOptions& options);

// A random grasp: finger i uniformly on its allowed interval (or its edge).
std::vector<double> random_grasp(Rng& rng, const Problem& problem);

// "problem JSON + grasp" on one line, for CAPTURE/INFO on failure.
std::string describe(const Problem& problem, const std::vector<double>& grasp);

}  // namespace fcregions::test
