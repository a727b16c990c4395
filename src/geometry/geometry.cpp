#include "fcregions/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace fcregions {
namespace {

double orient(const Vec2& a, const Vec2& b, const Vec2& c) { return cross(b - a, c - a); }

bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

// Closed segments [a,b] and [c,d] share a point.
bool segments_touch(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = orient(c, d, a), d2 = orient(c, d, b);
  const double d3 = orient(a, b, c), d4 = orient(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  return (d1 == 0 && on_segment(c, d, a)) || (d2 == 0 && on_segment(c, d, b)) ||
         (d3 == 0 && on_segment(a, b, c)) || (d4 == 0 && on_segment(a, b, d));
}

}  // namespace

std::optional<std::string> simplicity_error(const std::vector<Vec2>& v) {
  const std::size_t n = v.size();
  if (n < 3) return "a polygon needs at least 3 vertices, got " + std::to_string(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (v[i] == v[j]) {
        if (j == i + 1 || (i == 0 && j == n - 1))
          return "edge " + std::to_string(j == i + 1 ? i : j) + " has zero length (vertices " +
                 std::to_string(i) + " and " + std::to_string(j) + " coincide)";
        return "vertices " + std::to_string(i) + " and " + std::to_string(j) + " are repeated";
      }
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 &a = v[i], &b = v[(i + 1) % n], &c = v[(i + 2) % n];
    if (orient(a, b, c) == 0 && (b - a).dot(c - b) < 0)
      return "edges " + std::to_string(i) + " and " + std::to_string((i + 1) % n) +
             " fold back onto each other";
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through vertex 0
      if (segments_touch(v[i], v[(i + 1) % n], v[j], v[(j + 1) % n]))
        return "edges " + std::to_string(i) + " and " + std::to_string(j) +
               " intersect (the polygon is not simple)";
    }
  // Shoelace about vertex 0, as in Polygon: well conditioned far from the origin.
  double twice_area = 0;
  for (std::size_t i = 0; i < n; ++i) {
    twice_area += cross(v[i] - v[0], v[(i + 1) % n] - v[0]);
    if (!std::isfinite((v[(i + 1) % n] - v[i]).norm()))
      return "coordinates are too large: the length of edge " + std::to_string(i) + " overflows";
  }
  if (!std::isfinite(twice_area)) return "coordinates are too large: the polygon's area overflows";
  // Only reachable through underflow (a simple polygon has a positive area),
  // but every later step divides by the area.
  if (twice_area == 0) return "the polygon has zero area";
  return std::nullopt;
}

Polygon::Polygon(std::vector<Vec2> vertices) : vertices_(std::move(vertices)) {
  if (auto why = simplicity_error(vertices_)) throw InputError("polygon", *why);
  const std::size_t n = vertices_.size();
  // Shoelace about vertex 0 keeps the sum well conditioned far from the origin.
  double twice_area = 0;
  for (std::size_t i = 1; i + 1 < n; ++i)
    twice_area += cross(vertices_[i] - vertices_[0], vertices_[i + 1] - vertices_[0]);
  signed_area_ = twice_area / 2;
  orientation_ = signed_area_ > 0 ? 1 : -1;
  edges_.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    Edge e;
    e.start = vertices_[k];
    e.end = vertices_[(k + 1) % n];
    e.length = (e.end - e.start).norm();
    e.direction = (e.end - e.start) / e.length;
    e.inward = orientation_ * Vec2(-e.direction.y(), e.direction.x());
    edges_.push_back(e);
  }
}

Vec2 Polygon::centroid() const {
  const Vec2& o = vertices_[0];
  Vec2 sum = Vec2::Zero();
  double twice_area = 0;
  for (std::size_t i = 1; i + 1 < vertices_.size(); ++i) {
    const Vec2 a = vertices_[i] - o, b = vertices_[i + 1] - o;
    const double w = cross(a, b);
    sum += w * (a + b);
    twice_area += w;
  }
  return o + sum / (3 * twice_area);
}

}  // namespace fcregions
