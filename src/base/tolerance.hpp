#pragma once
// Every tolerance of the library, named once, with the reason for its value.
//
// Lengths are compared relative to the problem's length scale L (the largest
// distance from the centre of mass to a vertex, see Problem::length_scale):
// a tolerance `k` below means `k * L` in the problem's units. Torques of unit
// forces are lengths too, so the same rule applies to them.

namespace fcregions::tol {

// Band around zero in which an LP margin (a torque of unit forces, relative
// to L) counts as zero: the grasp is critical, neither FC nor clearly not FC.
// GLPK is run with primal/dual tolerances of kSolver = 1e-11 on data of order one, so
// its optimum is off by far less; 1e-9 of the object's size is also far below
// any finger-placement accuracy a robot has.
inline constexpr double kMargin = 1e-9;

// Rounding, in units of the machine epsilon times |y|, of the certifying
// LP's margin at its optimal direction y (closure.cpp; the forces have unit
// length). The forces come from the vertices correct to a few ulps and each
// row sums three products, so a margin computed at a large y (forces that
// span the plane by a hair, as on a needle) is known only to a few ulps of
// |y|: on a needle whose forces span the plane by 1e-7 rad (|y| = 5.6e6) the
// LP and the corner certificate differed by 7 eps |y|. 64 leaves a factor of
// nine; at the |y| of order one of an ordinary problem the term is 1e-14,
// far below kMargin.
inline constexpr double kLpRoundingUlps = 64;

// Angle (radians) under which two force directions count as parallel or
// antiparallel, and a gap between consecutive force directions counts as
// exactly pi. Directions come from atan2/sin/cos of data of order one, so
// they carry errors around 1e-15; 1e-12 leaves three orders of room.
inline constexpr double kAngle = 1e-12;

// Relative length by which an input interval end may stick out of its edge
// and still be clipped onto it (docs/formats.md: 1e-9 * |edge|).
inline constexpr double kClip = 1e-9;

// Relative length by which a region may exceed its finger's allowed interval,
// or two regions on one edge may come closer than min_gap, and still count as
// within the constraints. Results are written with 17 significant digits,
// so anything above a few ulps of L would do; 1e-9 matches kMargin.
inline constexpr double kConstraint = 1e-9;

// Shortest region a method reports, relative to L: a box whose minimum
// length is at most kRegion * L holds no region worth the name (its open
// intervals are within the resolution kConstraint of every check), so the
// method answers `none` rather than a region of zero length.
inline constexpr double kRegion = 1e-9;

// Feasibility tolerance handed to the solvers of the region methods (GLPK's
// primal and dual tolerances in the box LP, NLopt's constraint tolerance), on
// problems scaled by L so that every coefficient is of order one. As in the
// certifying LP (closure.cpp), 1e-11 leaves two orders of magnitude below
// kMargin and kConstraint, so a solver's slack never decides a certificate.
inline constexpr double kSolver = 1e-11;

// Slack with which a plane through three primitive wrenches counts as a
// supporting plane of their hull in the quality computation (quality.hpp),
// relative to the largest wrench norm (at least 1: forces are unit vectors).
// A true facet's wrenches lie on the plane computed from them up to a few
// ulps of that norm, so 1e-12 accepts every facet with three orders of room;
// a plane accepted with slack k bounds epsilon from below by its offset
// minus k (docs/quality.md, section 3), so the slack is also the largest
// error the quality can have, three orders below the 1e-9 to which the
// tests compare it with qhull.
inline constexpr double kHullPlane = 1e-12;

// Band above the threshold q in which a corner's hemisphere minimum counts
// as q: the corner binds (the trade-off curve's knees, tradeoff.hpp), and
// within which two facets of a corner attain its minimum together. The
// threshold stage moves a corner that binds onto q by bisection to the
// resolution of doubles, so its value is q up to the rounding of the
// quality (kHullPlane); a corner that a kinematic limit stops instead is
// above q by the quality a region end's move changes, of the order of the
// length it could still move. Quality is dimensionless; 1e-9 matches
// kConstraint's resolution of lengths and leaves three orders above
// kHullPlane.
inline constexpr double kBindingQuality = 1e-9;

}  // namespace fcregions::tol
