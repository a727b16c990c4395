#pragma once
// The faces a polygon offers (`fcregions faces PROBLEM --max-turn DEG`):
// the maximal chains of edges whose turning angle at every inner vertex is
// at most a given angle, each cut, where it must be, into faces that
// model/face.hpp accepts (fewer than n edges, turning by at most 180 degrees
// from their first edge).

#include <cstddef>
#include <vector>

#include "fcregions/geometry.hpp"

namespace fcregions {

struct FaceSpan {
  std::size_t first = 0, last = 0;  // edges first ... last, mod n
};

// The signed turning angle at vertex v (radians, counter-clockwise
// positive): from edge v - 1's direction to edge v's.
double turning_at(const Polygon& polygon, std::size_t v);

// The polygon cut at every vertex whose turning angle exceeds max_turn in
// absolute value (radians), in order of their first edge: a chain of the
// edges between two such vertices, cut greedily from its first edge into
// faces of at most 180 degrees of turning. Without any such vertex the
// boundary is one ring, cut the same way from the vertex that turns most.
std::vector<FaceSpan> smooth_faces(const Polygon& polygon, double max_turn);

}  // namespace fcregions
