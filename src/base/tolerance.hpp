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

// The one test of kAngle. `sine` is the sine of the angle between two unit
// directions, always computed by direction_sine (geometry/directions.hpp),
// never otherwise: the same number decides whether two forces are an
// antiparallel pair (dependent_sets.hpp), whether a triple's weight (which
// is that sine of its other two forces) is too small to count, whether the
// largest gap between the force directions is pi (forces_span_plane) and
// whether two lines of action meet (Algorithm 1's step 1, Algorithm 2's X).
// Below 1e-12, sin(x) = x to 1e-24 relative, so the sine is the angle.
//
// At the boundary (|sine| = kAngle exactly) the lines count as parallel.
// Either side would do, but only one may: within kAngle two forces are a
// dependent pair and no triple holding both counts, beyond it the other way
// round, so exactly one description of the pair exists. Both have the same
// limit (a triple whose weight on its third force tends to 0 tends to the
// pair, its torque T_v to the pair's), so the FC-space, hence every optimal
// answer, is continuous across the boundary; only the heuristic's default
// choices follow the description and jump there, as they jump at exact
// antiparallelism in exact arithmetic (docs/methods.md). When two tests of
// one pair read numbers a rounding apart, both fail at the boundary and the
// pair vanishes from the FC-space: every method answered none on issue 26's
// rectangle. NaN counts as parallel: no line is met, no set made of it.
inline bool lines_parallel(double sine) { return !(sine > kAngle || sine < -kAngle); }

// Relative length by which an input interval end may stick out of its edge
// and still be clipped onto it (docs/formats.md: 1e-9 * |edge|).
inline constexpr double kClip = 1e-9;

// Relative length by which a region may exceed its finger's allowed interval,
// or two regions on one edge may come closer than min_gap, and still count as
// within the constraints. Results are written with 17 significant digits,
// so anything above a few ulps of L would do; 1e-9 matches kMargin.
inline constexpr double kConstraint = 1e-9;

// The one tie rule of lengths: a box replaces the best so far only when its
// shortest region is longer by more than kConstraint * L, so that rounding
// never decides between equally long boxes (the first one found stays), and
// a search that prunes by a bound prunes exactly the candidates this rule
// would refuse (bound not longer, so neither is the box). NaN is never
// longer. `L` is the problem's length scale.
inline double tie_bound(double best, double L) { return best + kConstraint * L; }
inline bool longer(double length, double best, double L) { return length > tie_bound(best, L); }

// Shortest region a method reports, relative to L: a box whose minimum
// length is at most kRegion * L holds no region worth the name (its open
// intervals are within the resolution kConstraint of every check), so the
// method answers `none` rather than a region of zero length.
inline constexpr double kRegion = 1e-9;

// The one test of kRegion: whether a box whose shortest region is `length`
// holds regions (NaN does not). The searches that start from no box use
// kRegion * L as the length to beat, with the same strict >.
inline bool is_region(double length, double L) { return length > kRegion * L; }

// Resolution, relative to L, of the growth of regions across the vertices of
// their faces (pipeline/face_solve.hpp): each bisection step costs the
// two-corner certificate of every combination of pieces, and a region
// longer by less than 1e-7 L is not worth those; 23 steps per metre of
// face instead of the 30 that kConstraint would take.
inline constexpr double kFaceGrowth = 1e-7;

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
