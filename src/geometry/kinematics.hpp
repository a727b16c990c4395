#pragma once
// Geometry kernels of a hand's kinematics (issue 12; docs/kinematics.md has
// the proofs): an annular workspace cuts an edge into at most two pieces, and
// the distance between two fingertips over a box of regions has its largest
// value at a corner pair and its smallest at the distance between two
// segments. Each extreme comes with the grasp that attains it; the NLopt
// constraints come with their gradients. Internal (src/).
//
// Notation: finger i on edge e_i at arc length s_i touches e_i.point_at(s_i);
// its region is the interval [a_i, b_i] of arc length (a_i <= b_i; a_i = b_i
// is a point). Every length is in the problem's units.

#include <array>
#include <optional>
#include <vector>

#include "fcregions/geometry.hpp"

namespace fcregions::kinematics {

// The positions s on the edge's line whose point start + s d lies within
// `radius` of `center`: the chord [s0 - half, s0 + half] about the foot s0 of
// the perpendicular from the centre, computed without cancellation. A line
// that misses the disk by no more than tol::kClip * |edge| touches it (the
// chord is the point s0); nothing when it misses by more. Not cut to the
// edge. Problem::allowed cuts it to the reach.
std::optional<Interval> disk_chord(const Edge& edge, const Vec2& center, double radius);

// The fingertips a planar finger reaches: distances in [inner_radius, radius]
// from `center` (0 <= inner_radius <= radius; a disk when inner_radius = 0).
struct Annulus {
  Vec2 center = Vec2::Zero();
  double inner_radius = 0.0;
  double radius = 0.0;
};

// The positions s in `within` (the reach, or [0, |edge|]) whose point lies in
// the annulus: at most two disjoint closed intervals in increasing order,
// single points included (r = R, tangencies), none when the annulus misses.
// The outer circle is disk_chord's; the inner one removes the open chord
// (s0 - h_r, s0 + h_r) of its disk only when the line passes more than
// tol::kClip * |edge| inside it, so a tangent inner circle removes nothing and
// every returned point is within tol::kClip * |edge| of the annulus.
std::vector<Interval> annulus_pieces(const Edge& edge, const Annulus& annulus, const Interval& within);

// Finger i at s_i and finger j at s_j.
struct PairGrasp {
  double s_i = 0.0;
  double s_j = 0.0;
};

// An extreme distance over a box and a grasp of the box attaining it.
struct Extreme {
  double distance = 0.0;
  PairGrasp grasp;
};

// |e_i.point_at(s_i) - e_j.point_at(s_j)|, formed from the difference of the
// edges' starts (exact for nearby starts) rather than of two rounded points.
double distance(const Edge& e_i, double s_i, const Edge& e_j, double s_j);

// The largest distance over the box [a_i, b_i] x [a_j, b_j]: at one of its
// four corners (the distance is convex on the box).
Extreme max_distance(const Edge& e_i, const Interval& r_i, const Edge& e_j, const Interval& r_j);

// The smallest distance over the box: the distance between the two segments.
// Crossing segments give their crossing point (distance within rounding of
// 0); otherwise the smallest of the four endpoint-to-segment distances, which
// covers parallel, collinear (same edge), touching and zero-length segments.
Extreme min_distance(const Edge& e_i, const Interval& r_i, const Edge& e_j, const Interval& r_j);

// An upper bound on the common length l of two regions, [a_i, a_i + l] in
// r_i and [a_j, a_j + l] in r_j, whose largest distance is at most
// max + slack: the largest l at which the smallest such distance over the
// placements (a_i, a_j) is at most that, to within `slack` above. The
// distance is convex, so the largest one over a box is convex in (a_i, a_j,
// l), its minimum over the placements is nondecreasing in l (a longer pair
// holds a shorter one), and nested golden sections find it; 0 when even two
// points are too far apart. Regions of different lengths hold a pair of
// the shorter length, so no box within the limit has a longer min length.
double longest_within_max(const Edge& e_i, const Interval& r_i, const Edge& e_j, const Interval& r_j, double max,
                          double slack);

// A constraint for NLopt, feasible when value <= 0, and its gradient with
// respect to the region ends (a_i, b_i, a_j, b_j), in that order. Values are
// squared lengths; a caller working in units of L divides them by L^2 and the
// gradients by L.
struct Constraint {
  double value = 0.0;
  std::array<double, 4> gradient{};
};

// max distance <= D as four polynomial (smooth) constraints, one per corner
// pair, in the order (a_i, a_j), (a_i, b_j), (b_i, a_j), (b_i, b_j):
// |p_i - p_j|^2 - D^2 <= 0.
std::array<Constraint, 4> max_distance_constraints(const Edge& e_i, const Interval& r_i, const Edge& e_j,
                                                   const Interval& r_j, double max);

// min distance >= d as four continuously differentiable constraints, one per
// side of the box, in the order s_i = a_i, s_i = b_i, s_j = a_j, s_j = b_j:
// d^2 - (squared distance from that end's point to the other segment) <= 0.
// Together they are equivalent to min_distance >= d > 0 whenever the two
// segments do not cross, as for regions on one edge or on two edges of a
// simple polygon (docs/kinematics.md, section 4). The gradient is continuous;
// the second derivative jumps where the nearest point of the other segment
// reaches one of its ends.
std::array<Constraint, 4> min_distance_constraints(const Edge& e_i, const Interval& r_i, const Edge& e_j,
                                                   const Interval& r_j, double min);

}  // namespace fcregions::kinematics
