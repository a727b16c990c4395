#pragma once
// Growing an independent box: once the minimum region length is maximal,
// every region is pushed out as far as the set stays independent and within
// the kinematic constraints (docs/formats.md), so fingers that do not limit the
// minimum get all the room they can.
//
// By the two-corner certificate (closure/closure_model.hpp), moving one finger's
// "low" end (the end of the low corner) outwards lowers every T_v linearly,
// and the box stays independent while some T_v stays >= 0 there; likewise
// for the "high" end and T_w <= 0. So each end moves to an exact root in one
// step. Fingers are taken in order, the low end first; the result depends on
// that order when fingers compete for the same room.

#include <cstddef>
#include <vector>

#include "closure/closure_model.hpp"
#include "fcregions/problem.hpp"

namespace fcregions {

// How a growth read its sets, for the tests (grow.cpp says what each is):
// per corner (0 low, 1 high), the surface's answers (found or declined), at
// the start and by a long read, and the sets read from the made rows and
// from the cursor.
struct GrowthReads {
  int surface_found[2] = {0, 0}, surface_declined[2] = {0, 0};
  int long_reads_found[2] = {0, 0}, long_reads_declined[2] = {0, 0};
  std::size_t rows_read[2] = {0, 0}, cursor_read[2] = {0, 0};
};

// `box` must be independent (certified) and within the constraints; `reads`,
// when given, is added to.
std::vector<Interval> grow_regions(const Problem& problem, const ClosureModel& closure,
                                   std::vector<Interval> box, GrowthReads* reads = nullptr);

}  // namespace fcregions
