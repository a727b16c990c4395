#pragma once
// Faces (docs/formats.md, "Faces"): a run of consecutive edges that a
// finger may touch anywhere along, its coordinate the arc length from the
// face's first vertex. A finger on one edge is on a face of that one edge,
// so everything here serves both.
//
// A contact at a vertex inside a face is a contact on either edge there, so
// a region (an open arc-length interval) is, for the certificates, the set
// of its closed per-edge pieces: one per edge it overlaps with positive
// length, in that edge's own coordinates (docs/theory.md, "Regions on faces").

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "fcregions/problem.hpp"

namespace fcregions {

// A closed part of a region on one edge, in the edge's arc length.
struct FacePiece {
  std::size_t edge = 0;
  Interval s;
};

struct Face {
  std::vector<std::size_t> edges;  // polygon edge indices, in vertex order
  std::vector<double> starts;      // the face's arc length where each edge begins
  double length = 0.0;             // the face's arc length
};

// Whether the finger is on a face of more than one edge.
inline bool on_face(const Finger& finger) { return finger.face_last && *finger.face_last != finger.edge; }

// The number of edges of the face [first, last] on a polygon of n edges.
std::size_t face_size(std::size_t first, std::size_t last, std::size_t n);

// The finger's face: its edges from `edge` to face_last, or its edge alone.
Face face_of(const Polygon& polygon, const Finger& finger);

// The point at arc length s of the face: on the first edge whose span holds s
// (its point_at, not clamped, beyond the face's ends).
Vec2 face_point(const Polygon& polygon, const Face& face, double s);

// The closed pieces of the region `s` (an arc-length interval of the face):
// the edges the open interval overlaps, each with its part of the region.
std::vector<FacePiece> face_pieces(const Face& face, const Polygon& polygon, Interval s);

// Why the face [first, last] (both < n) is not one: it holds every edge of
// the polygon (a closed ring, no chain), or its direction turns by more than
// 180 degrees from its first edge's (it folds back on itself). A chain of
// edges of a simple polygon is itself simple, so nothing else can fail.
std::optional<std::string> face_shape_error(const Polygon& polygon, std::size_t first, std::size_t last);

}  // namespace fcregions

namespace fcregions {

// Throws InputError naming the first finger on a face of more than one edge
// ("fingers[1].face"), for what takes edges only: `what` ("tradeoff") "does
// not take faces".
void require_edges_only(const Problem& problem, const std::string& what);

}  // namespace fcregions
