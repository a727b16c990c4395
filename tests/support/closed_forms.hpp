#pragma once
// Problems whose answers are known in closed form.

#include "fcregions/problem.hpp"

namespace fcregions::test {

// Square [0, w]^2 (counter-clockwise), two fingers with friction mu on the
// right edge (edge 1, s = y) and the left edge (edge 3, s = w - y). Two
// friction fingers are FC iff the segment between them lies strictly inside
// both friction cones: |y_1 - y_2| < mu * w. Centred regions of length L
// are therefore independent iff L <= min(mu, 1) * w.
Problem square_opposite_fingers(double w, double mu);

// [-1, 1]^2, one frictionless finger per edge, in the order right (edge 1),
// left (edge 3), top (edge 2), bottom (edge 0). The pinwheel regions - the
// upper half of the right edge, the lower half of the left edge, the right
// half of the top edge, the left half of the bottom edge - are independent,
// and so is their mirror image; the best equal regions have length 1.
Problem square_pinwheel();
std::vector<Interval> pinwheel_regions();
std::vector<Interval> mirror_pinwheel_regions();

// An equilateral triangle of side 2 with two frictionless fingers on each
// edge (fingers 0-5 on edges 0, 2, 1, 0, 2, 1). Two regions share each edge,
// so none is longer than 1, and the halves of every edge are independent:
// the best equal regions have length 1.
Problem triangle_two_fingers_per_edge();

// The pinwheel's regions for a quality threshold q (docs/quality.md
// sections 5 and 7.3): the box with every offset in [a0, 1] has worst
// epsilon a0 / sqrt(2 + (a0 + 1)^2), so the symmetric regions for q have
// length 1 - a0 with a0 = q sqrt(2 + (a0 + 1)^2), a contraction for
// q < 1 / 2 (its slope is at most q (a0 + 1) / sqrt(2 + (a0 + 1)^2) < q):
// iterated to its fixed point.
double pinwheel_length(double q);

}  // namespace fcregions::test
