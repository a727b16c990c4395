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

namespace fcregions::test {

// The margin (closure.hpp: -max(m*_B, m*_C), in the problem's length units)
// of the grasp (t0, t1) of square_opposite_fingers(w, mu), with
// D = t0 + t1 - w = y0 - y1 the height of the right finger over the left:
//   margin = (mu w - |D|) / (2 sqrt(1 + mu^2)).
// Derivation: the primitive forces are c (-1, +-mu) at (w, y0) and
// c (1, +-mu) at (0, y1), c = 1 / sqrt(1 + mu^2); about the centre
// (w/2, w/2) their torques are c ((w/2)(+-mu) + y0 - w/2) and
// c (-(w/2)(+-mu) - y1 + w/2). Case (B) is min over y of
// max_j (y . f_j + tau_j); by LP duality it is the largest weighted mean of
// the tau_j over weights lambda >= 0 summing to 1 whose forces cancel
// (lambda_1 + lambda_2 = lambda_3 + lambda_4 and
// lambda_1 - lambda_2 + lambda_3 - lambda_4 = 0, the first and fourth being
// (-1, mu) and (1, -mu)): a mean of the antiparallel pairs {1, 4} and
// {2, 3}, whose means are c (mu w + D) / 2 and c (-mu w + D) / 2, so (B)
// is c (mu w + D) / 2, and (C), the same with -tau, is c (mu w - D) / 2.
// The grasp is FC iff both are positive: |D| < mu w, as above. The low
// corner of a box (both lower ends) has the least D, so it is where a pure
// counter-clockwise torque (case (B)) fails first; the high corner is where
// a clockwise one does.
double square_opposite_margin(double w, double mu, double t0, double t1);

}  // namespace fcregions::test
