#pragma once
// What the solve() pipeline hands a method and what a method hands back
// (the methods: heuristic.hpp, optimize.hpp, lp.hpp, global/global.hpp; the
// pipeline: pipeline/solve.cpp). No method includes another: a method that
// starts from other methods' answers (global under distance limits) asks
// the pipeline for them through SolveContext::seeds.

#include <algorithm>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "closure/closure_model.hpp"
#include "fcregions/result.hpp"
#include "fcregions/problem.hpp"

namespace fcregions {

// The shortest region of a box (infinity for a box of no region).
inline double min_length(const std::vector<Interval>& box) {
  double z = std::numeric_limits<double>::infinity();
  for (const Interval& region : box) z = std::min(z, region.length());
  return z;
}

// What one method found before the shared pipeline: its best box (one
// interval per finger, within the constraints and independent), or nothing
// and why; plus what produced it (subspace, choices, solver codes).
struct MethodOutcome {
  std::optional<std::vector<Interval>> box;
  std::string reason;
  MethodDetails details;
  // With distance limits (hand_limits::CombinationSearch): the largest
  // over the combinations of pieces of the min length the method reached
  // before its box was fitted to the limits, capped by what the max
  // distance limits allow (kinematics::longest_within_max); a combination's
  // shortest piece where the method was not run.
  double unfitted = 0.0;
  // A box the method found besides `box` that keeps the context's distance
  // limits and passes both certificates (global's polish, polish.hpp):
  // `box` stays the bound, this one competes to be the answer.
  std::optional<std::vector<Interval>> within_distances;
  // With min_quality q > 0: a box the method built under the threshold
  // itself (optimize, NLopt over Algorithm 2's choices), within the
  // constraints, every grasp of quality >= q; the threshold stage
  // (pipeline/threshold.hpp) takes it when it is longer than its own.
  std::optional<std::vector<Interval>> within_threshold;
};

struct SolveContext;

// The answers of optimize and the heuristic on a context, as the pipeline
// gives them: global polishes them too under distance limits, so that
// global >= optimize >= heuristic there.
struct Seeds {
  MethodOutcome optimize;
  MethodOutcome heuristic;
};
using SeedSource = std::function<Seeds(const SolveContext&)>;

// What every method may assume: each finger has an allowed interval
// (`allowed[i]`, already cut by reach and workspace) and the force
// directions positively span the plane.
struct SolveContext {
  const Problem& problem;
  const ClosureModel& closure;
  std::vector<Interval> allowed;
  // The distance limits of the problem the combination search stripped them from
  // (pipeline/hand_limits.hpp): a method may honour them itself (optimize
  // does); its box is fitted to them afterwards either way.
  std::vector<DistanceLimit> distances = {};
  // Set by the pipeline for global: the other methods' answers on this
  // context, computed on request.
  SeedSource seeds = {};
};

}  // namespace fcregions
