#pragma once
// Seeded random problems for property tests. Every generator takes the
// random engine; a failing case prints its problem as JSON (to_json) and
// grasp, which pastes back into a problem file.

#include <Eigen/Core>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "fcregions/problem.hpp"

namespace fcregions::test {

// Scale of the random case counts (tests/main.cpp: --cases).
inline double case_scale = 1.0;
inline int cases(int base) { return std::max(1, static_cast<int>(base * case_scale)); }
// For a test that asserts a proportion of its cases ("at least half have
// regions"): scaled as cases() is, but never below a quarter of `base`, the
// smallest sample those proportions hold at (a tenth of a sample of 60 is
// six problems, too few for any share of them to be expected).
inline int sample_cases(int base) { return std::max(cases(base), base / 4); }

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

// p with min_quality `fraction` of the epsilon of the centre grasp of
// global's force-closure regions (a threshold some grasp reaches); nothing
// when global finds none or that epsilon is below 1e-6.
std::optional<Problem> with_reachable_threshold(Problem p, double fraction);

// A random grasp: finger i uniformly on its allowed interval (or its edge).
std::vector<double> random_grasp(Rng& rng, const Problem& problem);

// Random primitive wrenches (f_x, f_y, tau): `forces` unit forces at
// uniform random angles, each `copies` times (two fingers on one edge: one
// force, two torques), every torque uniform in [-torque, torque].
std::vector<Eigen::Vector3d> random_wrenches(Rng& rng, int forces, double torque, int copies);
// The wrenches to 17 digits, for a failing case's message.
std::string wrench_text(const std::vector<Eigen::Vector3d>& w);

// Degenerate force directions on purpose: a regular polygon with 4, 6 or 8
// vertices (parallel edges, so antiparallel normals), fingers on random
// edges with repeats (several fingers per edge) and, with friction, mu
// either random or tan(pi/n) (then primitives of neighbouring and of
// opposite edges are parallel or antiparallel as well).
Problem degenerate_problem(Rng& rng, std::size_t fingers, bool friction);

// A grasp on a critical hyperplane, non-generic on purpose: a random grasp,
// then one finger of a random minimal positively dependent set moved so that
// the set's lines of action are concurrent (T_v = 0), when that position is
// allowed; otherwise the random grasp itself.
std::vector<double> grasp_on_concurrency(Rng& rng, const Problem& problem, const GraspModel& model);

// The k-th problem of a property sweep: as k runs, every combination of
// frictionless (N = 3..8) or friction (N = 2..6, mu in [0.05, 2]) fingers,
// convex or star-shaped polygons, with or without kinematic limits and
// shared edges recurs.
Problem sweep_problem(Rng& rng, int k);

// Fingers on distinct edges of a regular polygon (n = fingers..8 vertices,
// at least 3), its vertices jittered by up to `jitter` (relative), centre of
// mass at the centroid: where the whole FC-space most often beats one
// subspace.
Problem near_regular_problem(Rng& rng, std::size_t fingers, double friction, double jitter);

// A grasp near the boundary of the FC-space, non-generic on purpose: a random
// grasp, then a few times the binding dependent set (the one that decides
// the margin min(max_v T_v, -min_w T_w)) moved, one of its fingers at a time,
// so that its torque makes the margin `margin` (its lines of action are then
// concurrent within |margin|), as far as the allowed intervals permit.
std::vector<double> grasp_near_critical(Rng& rng, const Problem& problem, const GraspModel& model, double margin);
// A box around the grasp t, region i of length L 10^u (u uniform in
// [-6, -1]) at a random offset, cut to finger i's allowed interval.
std::vector<Interval> box_around(Rng& rng, const Problem& p, const std::vector<double>& t, double L);

// A random box near `box` whose every region is at least `min_length` long:
// each shorter region lengthened (to 1 - 1.01 times min_length) about a
// jittered centre, then shifted into its allowed interval, fingers sharing
// an edge kept in their order and min_gap apart. Nothing when that breaks the problem's constraints
// (a region longer than its allowed interval, regions on one edge closer
// than min_gap).
std::optional<std::vector<Interval>> longer_box_near(Rng& rng, const Problem& problem,
                                                     const std::vector<Interval>& box, double min_length);

// "problem JSON + grasp" on one line, for CAPTURE/INFO on failure.
std::string describe(const Problem& problem, const std::vector<double>& grasp);

}  // namespace fcregions::test
