#pragma once
// Global's box under distance limits (issue 12; docs/kinematics.md section
// 7). global solves its problem without the distance limits; the box it
// finds bounds the answer with them (Result::bounds), and shrinking it about
// its centres until it keeps them (hand_limits::fit_distances) is a
// lower bound that can fall far below. This polishes that lower bound: with
// the pair of dependent sets (v, w) that certify global's box fixed, the
// boxes they certify are those with
//   T_v(low corner) >= 0  and  T_w(high corner) <= 0,
// two linear constraints on the region ends (closure/closure_model.hpp), so LD_SLSQP
// maximises the min length z over region ends a_i <= b_i within the
// allowed intervals, the order of fingers on shared edges (min_gap apart),
// those two rows, and the distance limits as smooth constraints with exact
// gradients (kinematics.hpp). It starts from a box fitted to the limits
// (or from the box itself when its centre breaks one), and from the box with
// the regions of the fingers in the context's limits (those that can bind)
// slid to either end of their allowed intervals, when there are at most 5
// such fingers (a local run stays on the side of a minimum distance it
// starts on), each with the pair that certifies that start best (largest
// T_v at its low corner, smallest T_w at its high one). Internal.

#include <optional>
#include <vector>

#include "methods/method.hpp"

namespace fcregions {

// The longest of `found` fitted to the context's distance limits and the
// polished boxes (from `found` fitted, and with `slide` from its slid
// starts too), among those that keep every constraint of the context and
// its distance limits exactly (fit_distances) and pass both certificates;
// nothing when none does. `found` is an independent box of the context.
std::optional<std::vector<Interval>> polish_within_distances(const SolveContext& context,
                                                             const std::vector<Interval>& found, bool slide);

}  // namespace fcregions
