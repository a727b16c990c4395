#pragma once
// Half-planes and convex polygons of the plane, for the region where Y may
// lie in step 4 of Algorithm 2 (algorithm2.hpp), in its plane coordinates.

#include <vector>

#include "fcregions/geometry.hpp"

namespace fcregions {

// An affine function of a point of the plane: grad . y + constant.
struct PlaneForm {
  Vec2 grad = Vec2::Zero();
  double constant = 0.0;
  double at(const Vec2& y) const { return grad.dot(y) + constant; }
};

// A convex polygon, vertices in order; two vertices make a segment, none the
// empty set.
struct ConvexPolygon {
  std::vector<Vec2> vertices;
};
// The part of `polygon` where f <= 0 (Sutherland-Hodgman for one half-plane).
ConvexPolygon clip(const ConvexPolygon& polygon, const PlaneForm& f);
double area(const ConvexPolygon& polygon);
// The area centroid; the midpoint of a segment.
Vec2 centre(const ConvexPolygon& polygon);

}  // namespace fcregions
