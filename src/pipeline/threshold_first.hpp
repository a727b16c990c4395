#pragma once
// Global's exact stage before the starts (docs/quality.md section 7.4,
// "First"): the branch and bound of threshold_exact.hpp from the
// force-closure optimum's box shrunk until it keeps q and refined (or from
// no incumbent), under the force-closure optimum, for kFirstNodes nodes,
// then, when it is still open, the direction relaxation of section 7.2
// above the box it found.
// When that closes the bracket its box is the answer and none of the
// starts' NLopt runs (threshold_starts.hpp) are needed. Internal.

#include <cstddef>
#include <vector>

#include "pipeline/threshold_exact.hpp"
#include "pipeline/threshold_search.hpp"

namespace fcregions {

// Nodes of the first search. With the ball's bound (quality/ball_bound.hpp)
// it closes where the starts' NLopt runs used to take most of the time:
// star-mu0.02-N4 at q = 0.008 closes in 3 nodes, 1.4 ms, where with a
// budget of 128 and the corner bound alone the relaxation and the starts
// ran (60 ms); the seeded sweep closes every problem in at most 43 nodes.
// Where it does not close (under a distance limit, which the ball's cuts
// do not see) the nodes only delay the starts: the four findings' 240
// problems with hand limits took 44 s against 41 s with 128. What it
// leaves open the starts and the rest of kExactNodes take up.
inline constexpr std::size_t kFirstNodes = 1024;

struct FirstStage {
  ExactThreshold exact;  // closed when the bracket closed (to kExactGap); its box and bound otherwise
  std::size_t cuts = 0;  // the relaxation's directions (0 when it did not run)
};

// `known`: a proven bound on the min length of every box that keeps q
// (global's force-closure optimum, section 7.2); `fc_box`: the box of that
// optimum, whose shrunk and refined version (about its centre, when the
// centre keeps q) is the search's first incumbent.
FirstStage exact_first(const ThresholdSearch& search, double known, const std::vector<Interval>& fc_box);

}  // namespace fcregions
