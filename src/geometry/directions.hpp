#pragma once
// Directions compared under the angle tolerance: the one quantity that
// tol::lines_parallel reads (base/tolerance.hpp), and the two tests made of it.

#include "base/tolerance.hpp"
#include "fcregions/geometry.hpp"

namespace fcregions {

// sin of the angle from unit direction a to unit direction b (a x b), to 1.5
// ulps however nearly parallel they are (accurate_cross), and exactly
// antisymmetric: direction_sine(b, a) is -direction_sine(a, b) to the bit.
// accurate_cross is not (its two products are rounded in a different order),
// and a triple reads the sine of each pair of its forces in the order of the
// cycle (b, c), (c, a), (a, b): without a fixed order, the pair {a, c} would be
// tested with one rounding as a pair and with another in the triple.
inline double direction_sine(const Vec2& a, const Vec2& b) {
  const bool swapped = b.x() < a.x() || (b.x() == a.x() && b.y() < a.y());
  return swapped ? -accurate_cross(b, a) : accurate_cross(a, b);
}

// Whether the lines of two unit directions are parallel within tol::kAngle
// (the directions parallel or antiparallel).
inline bool lines_parallel(const Vec2& a, const Vec2& b) { return tol::lines_parallel(direction_sine(a, b)); }

// Whether two unit directions are antiparallel within tol::kAngle: a minimal
// positively dependent pair, and a gap of pi between consecutive directions.
inline bool antiparallel(const Vec2& a, const Vec2& b) { return a.dot(b) < 0 && lines_parallel(a, b); }

}  // namespace fcregions
