#pragma once
// Global's exact stage before the starts (docs/quality.md section 7.4,
// "First"): the branch and bound of threshold_exact.hpp from the
// force-closure optimum's box shrunk until it keeps q and refined (or from
// no incumbent), under the force-closure optimum, for a few nodes, then,
// when it is still
// open, the direction relaxation of section 7.2 above the box it found.
// When that closes the bracket its box is the answer and none of the
// starts' NLopt runs (threshold_starts.hpp) are needed. Internal.

#include <cstddef>
#include <vector>

#include "pipeline/threshold_exact.hpp"
#include "pipeline/threshold_search.hpp"

namespace fcregions {

// Nodes of the first search: the binding instances of problems/bench/ at
// 4 and 8 fingers and q = 0.02, 0.05 close in 16 to 79, or with the
// relaxation after 128 (bench/RESULTS.md, issue 31), at 0.1 to 1 ms a
// node against tens to hundreds of ms for the starts. 128 rather than 64
// or 32: nearregular-mu0.01-N8 at q = 0.05 closes only with the
// relaxation after 128 (with 64 or 32 it fell back to the starts, 0.45 s
// against 0.22 s). What it leaves open the starts and the rest of
// kExactNodes take up.
inline constexpr std::size_t kFirstNodes = 128;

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
