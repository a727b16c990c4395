#pragma once
// Simple polygons: edges, inward normals, arc length <-> point.
//
// Conventions: vertices v0 ... v(n-1); edge k runs from vk to v((k+1) mod n).
// Either orientation is accepted. `orientation()` is +1 for counter-clockwise,
// -1 for clockwise; the inward normal of an edge is its unit direction turned
// by +90 degrees times the orientation (to the left of a CCW edge).

#include <optional>
#include <string>
#include <vector>

#include "fcregions/error.hpp"
#include "fcregions/vec2.hpp"

namespace fcregions {

struct Edge {
  Vec2 start;
  Vec2 end;
  double length = 0.0;
  Vec2 direction;  // unit vector from start to end
  Vec2 inward;     // unit inward normal

  Vec2 point_at(double s) const { return start + s * direction; }
};

class Polygon {
 public:
  // Builds the polygon. Throws InputError (field "polygon") with a message
  // that names the offending vertex or edge when it is not simple (fewer than 3
  // vertices, repeated vertex, zero-length edge, zero area, or two edges that
  // touch other than adjacent edges at their shared vertex).
  explicit Polygon(std::vector<Vec2> vertices);

  const std::vector<Vec2>& vertices() const { return vertices_; }
  std::size_t size() const { return vertices_.size(); }
  const Edge& edge(std::size_t k) const { return edges_[k]; }
  const std::vector<Edge>& edges() const { return edges_; }
  int orientation() const { return orientation_; }
  double signed_area() const { return signed_area_; }
  Vec2 centroid() const;  // area centroid

 private:
  std::vector<Vec2> vertices_;
  std::vector<Edge> edges_;
  double signed_area_ = 0.0;
  int orientation_ = 1;
};

// Why `vertices` is not a simple polygon, or nothing when it is one.
std::optional<std::string> simplicity_error(const std::vector<Vec2>& vertices);

}  // namespace fcregions
