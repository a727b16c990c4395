#pragma once
// The triangles of the upper (or lower) surface of the convex hull of a
// grasp's wrenches, found by wrapping the polygon of force directions: the
// few planes min_support has to test instead of every triple
// (docs/quality.md, section 3, "The hull's surface").
//
// Every primitive wrench w_j = (f_j, tau_j / rho) has a unit force, so the
// wrenches lie on the vertical unit cylinder and their projections f_j on
// the unit circle are in convex position. The upper surface of their hull
// (the facets whose outward normal has u_tau > 0) is then a triangulation
// of the polygon of the distinct force directions, each lifted to the
// largest torque of its force; the lower surface likewise with the least
// torque. Wrapping it costs O(P^2) orientation tests in the worst case
// (O(P log P) typically), against the C(P, 3) planes of the full scan.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

namespace fcregions {

// One triangle of a surface: indices into the wrenches given, ascending.
using Triple = std::array<std::size_t, 3>;

// The wrenches' indices in counter-clockwise order of their force's angle
// (atan2), wrenches of one force next to each other.
std::vector<std::size_t> angular_order(const std::vector<Eigen::Vector3d>& wrenches);

// The triangles of the upper surface (upper = true) or the lower one, as
// indices into `wrenches`, from their angular_order; empty when fewer than
// three force directions are distinct (no surface to wrap). Ties between
// coplanar apexes are broken by the first met, so a flat facet comes back
// as some triangulation of it. In exact arithmetic every triangle is a
// facet of the hull or part of one; rounding can make a near-flat wrap
// bend the wrong way, which the caller detects by testing each plane's
// support.
std::vector<Triple> hull_surface(const std::vector<Eigen::Vector3d>& wrenches, const std::vector<std::size_t>& order,
                                 bool upper);

// The triangle of the upper (or lower) surface above (below) the origin of
// the force plane, as indices into `wrenches`, ascending: the wrap of
// hull_surface descending only into the sub-polygon that holds the origin
// (O(P) a level), the closed triangle (the origin may lie on one of its
// sides, a chord through two antiparallel forces). Nothing when fewer than
// three force directions are distinct, the origin is not strictly inside
// the polygon, or rounding puts it beyond both chords of a triangle.
// Rounding can pick a triangle of a bent wrap: the caller tests its plane
// (docs/theory.md section 12).
std::optional<Triple> surface_above_origin(const std::vector<Eigen::Vector3d>& wrenches, bool upper);
// The same from the wrenches' angular_order, which depends on their forces
// alone: a caller asking at many grasps of one model computes it once.
std::optional<Triple> surface_above_origin(const std::vector<Eigen::Vector3d>& wrenches,
                                           const std::vector<std::size_t>& order, bool upper);

}  // namespace fcregions
