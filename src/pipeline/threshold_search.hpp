#pragma once
// The box search of the threshold stage (threshold.hpp): whether a box
// keeps q within the constraints, the box optimize and global improve to
// with NLopt over the low corner, and every region grown on its own as far
// as the box keeps q. Internal.

#include <cstddef>
#include <utility>
#include <vector>

#include "constraints/constraints.hpp"
#include "fcregions/problem.hpp"
#include "quality/quality_frame.hpp"

namespace fcregions {

// Consecutive fingers on one edge (i before j), min_gap apart.
using EdgeOrder = std::vector<std::pair<std::size_t, std::size_t>>;

class ThresholdSearch {
 public:
  ThresholdSearch(const Problem& problem, const QualityFrame& frame);

  const Problem& problem() const { return *problem_; }
  const QualityFrame& frame() const { return *frame_; }

  // Whether the box is within the constraints and keeps q.
  bool keeps(const std::vector<Interval>& box) const;
  // The first half of keeps: whether the box is within the constraints.
  bool within_constraints(const std::vector<Interval>& box) const;

  // The longest z for the low corner a: within the allowed intervals, the
  // order of the fingers sharing an edge (as in `order`, min_gap apart),
  // c_down(a + z) >= q and the annulus pieces and distance limits;
  // negative when no z >= 0 qualifies, by how far.
  double length_at(const std::vector<double>& a, const EdgeOrder& order) const;

  // From a box that keeps q: NLopt over the low corner a, maximising
  // length_at(a) under c_up(a) >= q; the box it ends at when it keeps q
  // and is longer, else the box itself.
  std::vector<Interval> improve(const std::vector<Interval>& box) const;

  // Every region grown on its own, each end as far as the box stays
  // within the constraints and keeps q (both monotone in the step).
  std::vector<Interval> grow(std::vector<Interval> box) const;

  // Consecutive fingers on one edge, in the order of the corner a.
  EdgeOrder order_of(const std::vector<double>& a) const;

 private:
  // Every region in one annulus piece and every distance limit kept, with
  // no slack.
  bool within_hand_limits(const std::vector<Interval>& box) const;

  const Problem* problem_;
  const QualityFrame* frame_;
  ConstraintCheck check_;  // constraint_violation, its data made once
  bool kinematic_;  // annuli or distance limits (hand_limits::active): length_at checks them too
};

}  // namespace fcregions
