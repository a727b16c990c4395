#pragma once
// The boxes of the threshold stage that keep q before growing
// (threshold.hpp): each method's box shrunk towards its best grasp,
// optimize and global's improved by NLopt, and global's longest box of the
// relaxation behind its bound. Internal.

#include <limits>
#include <utility>
#include <vector>

#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"
#include "methods/method.hpp"
#include "pipeline/threshold.hpp"
#include "pipeline/threshold_search.hpp"

namespace fcregions {

struct ThresholdStarts {
  // Boxes that keep q, each with how it was made; the longest once grown
  // is the answer (growing can lift a shorter box past a longer one).
  std::vector<std::pair<std::vector<Interval>, ThresholdRegions::Made>> found;
  double floor = 0.0;  // the longest of them before growing
  // The largest epsilon of the method boxes' best grasps.
  double best_epsilon = -std::numeric_limits<double>::infinity();
};

// The boxes for meet_threshold's arguments (threshold.hpp); for global, the
// bound's record into `out` (record.cuts, upper).
ThresholdStarts threshold_starts(const ThresholdSearch& search, Method method, const MethodOutcome& outcome,
                                 bool kinematic, const MethodOutcome* also, ThresholdOutcome& out);

}  // namespace fcregions
