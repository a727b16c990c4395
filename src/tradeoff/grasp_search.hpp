#pragma once
// The local searches of best_single_grasp (tradeoff.hpp) over single
// grasps: which grasps are feasible, a compass search, and NLopt's Subplex.
// Internal.

#include <functional>
#include <optional>
#include <random>
#include <vector>

#include "fcregions/problem.hpp"

namespace fcregions {

// Rounds of a compass search (as the threshold stage's: 30 halvings take a
// quarter of a piece below 1e-9 of it, the rest allow moves; on a ridge
// between facets moves can go on in ever smaller gains).
inline constexpr int kCompassRounds = 200;
// Subplex's budget: per coordinate, plus a floor (as the threshold stage's
// COBYLA runs; a run stopped early only leaves epsilon lower).
inline constexpr int kPolishEvaluationsPerCoordinate = 100;
inline constexpr int kMinPolishEvaluations = 300;

// A grasp's epsilon (one arc length per finger).
using Epsilon = std::function<double(const std::vector<double>&)>;

// The allowed pieces of every finger, and whether a grasp is feasible:
// every finger in one of its pieces, the point box within the constraints
// (shared edges' order and min_gap), every distance limit kept.
class Feasible {
 public:
  explicit Feasible(const Problem& problem);
  bool empty() const;
  // The piece of finger i that holds s, if any.
  std::optional<Interval> piece(std::size_t i, double s) const;
  bool operator()(const std::vector<double>& t) const;
  // Finger i uniformly on its allowed set (pieces weighted by length).
  double draw(std::mt19937_64& rng, std::size_t i) const;

 private:
  const Edge& edge(std::size_t finger) const { return problem_.polygon.edge(problem_.fingers[finger].edge); }
  const Problem& problem_;
  std::vector<std::vector<Interval>> pieces_;
};

struct Scored {
  double epsilon;
  std::vector<double> grasp;
};

// Compass search: each coordinate moved by +-its step within its bounds,
// a move kept when it stays feasible and raises epsilon; all steps halved
// when no move does, until they are below tol::kConstraint * L or after
// kCompassRounds rounds. The steps start at a quarter of the bounds.
Scored compass(const Feasible& feasible, const Epsilon& epsilon, Scored x, double floor_step,
               const std::vector<Interval>& bounds);

// The compass search within the pieces that hold x.
Scored compass(const Feasible& feasible, const Epsilon& epsilon, const Scored& x, double floor_step);

// NLopt's Subplex (derivative-free, for epsilon's kinks, where a compass
// search can stall: a ridge between two facets rises along no coordinate)
// from x within its pieces; an infeasible grasp scores -1, below every
// epsilon. Returns the best point met.
Scored subplex(const Feasible& feasible, const Epsilon& epsilon, const Scored& x, double step_floor);

}  // namespace fcregions
