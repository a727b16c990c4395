#pragma once
// Step 6 of Algorithm 2 (algorithm2.hpp): regions laid inside candidate
// intervals, kept min_gap apart along each shared edge.

#include <vector>

#include "fcregions/geometry.hpp"
#include "subspaces/box_lp.hpp"

namespace fcregions {

// Step 6 with shared edges: inside each finger's candidate interval, regions
// kept `min_gap` apart along each shared edge in the order given, as long as
// possible by their shortest one. For a chain c_1 .. c_m along one edge, the
// largest common length is min over p <= q of
// (hi_q - lo_p - (q - p) min_gap) / (q - p + 1), and the regions are laid
// from the low end of the edge with that length. `min_length` is the
// shortest region over all fingers; negative when the candidates cannot hold
// regions at all.
struct Placement {
  std::vector<Interval> box;
  double min_length = 0.0;
  EdgeOrder order;
};
Placement place_regions(const std::vector<Interval>& candidates, const EdgeOrder& order, double min_gap);
// The same with, on each shared edge independently, its best order.
Placement place_regions(const std::vector<Interval>& candidates, const std::vector<std::size_t>& edges,
                        double min_gap);

}  // namespace fcregions
