#include "subspaces/placement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fcregions {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

Placement place_regions(const std::vector<Interval>& candidates, const EdgeOrder& order, double min_gap) {
  Placement out{candidates, kInf, order};
  std::vector<bool> chained(candidates.size(), false);
  for (const std::vector<std::size_t>& chain : order) {
    const double z = chain_capacity(candidates, chain, min_gap);
    out.min_length = std::min(out.min_length, z);
    double next = -kInf;
    for (std::size_t f : chain) {
      chained[f] = true;
      const double lo = std::max(candidates[f].lo, next);
      out.box[f] = {lo, std::max(lo, std::min(lo + z, candidates[f].hi))};
      next = lo + z + min_gap;
    }
  }
  for (std::size_t f = 0; f < candidates.size(); ++f)
    if (!chained[f]) out.min_length = std::min(out.min_length, candidates[f].length());
  // std::min drops a NaN operand; a candidate that is not a number must not
  // vanish into a finite length.
  for (const Interval& c : candidates)
    if (std::isnan(c.lo) || std::isnan(c.hi)) out.min_length = kNaN;
  return out;
}

Placement place_regions(const std::vector<Interval>& candidates, const std::vector<std::size_t>& edges,
                        double min_gap) {
  EdgeOrder order;
  for (std::vector<std::size_t> group : same_edge_groups(edges)) {
    std::vector<std::size_t> best = group;
    double best_z = -kInf;
    do {
      const double z = chain_capacity(candidates, group, min_gap);
      if (z > best_z) {
        best_z = z;
        best = group;
      }
    } while (std::next_permutation(group.begin(), group.end()));
    order.push_back(best);
  }
  return place_regions(candidates, order, min_gap);
}

}  // namespace fcregions
