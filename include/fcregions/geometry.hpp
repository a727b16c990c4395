#pragma once
// The plane's value types: points and directions (Vec2), arc-length
// intervals on an edge (Interval), and simple polygons with their edges.
//
// Vec2 is a small value type with the few operations the library uses
// (named as in Eigen, which the library uses internally, so that both read
// alike).
//
// Polygon conventions: vertices v0 ... v(n-1); edge k runs from vk to
// v((k+1) mod n). Either orientation is accepted. `orientation()` is +1 for
// counter-clockwise, -1 for clockwise; the inward normal of an edge is its
// unit direction turned by +90 degrees times the orientation (to the left of
// a CCW edge).

#include <algorithm>
#include <cmath>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "fcregions/error.hpp"

namespace fcregions {

class Vec2 {
 public:
  Vec2() = default;  // (0, 0)
  Vec2(double x, double y) : x_(x), y_(y) {}
  static Vec2 Zero() { return {0.0, 0.0}; }
  static Vec2 Constant(double c) { return {c, c}; }

  double x() const { return x_; }
  double y() const { return y_; }
  double& x() { return x_; }
  double& y() { return y_; }

  Vec2& operator+=(const Vec2& b) { return x_ += b.x_, y_ += b.y_, *this; }
  Vec2& operator-=(const Vec2& b) { return x_ -= b.x_, y_ -= b.y_, *this; }
  Vec2& operator*=(double s) { return x_ *= s, y_ *= s, *this; }
  Vec2& operator/=(double s) { return x_ /= s, y_ /= s, *this; }

  double dot(const Vec2& b) const { return x_ * b.x_ + y_ * b.y_; }
  double squaredNorm() const { return x_ * x_ + y_ * y_; }
  double norm() const { return std::sqrt(squaredNorm()); }  // as Eigen computes it: same digits
  Vec2 cwiseAbs() const { return {std::abs(x_), std::abs(y_)}; }
  Vec2 cwiseMin(const Vec2& b) const { return {std::min(x_, b.x_), std::min(y_, b.y_)}; }
  Vec2 cwiseMax(const Vec2& b) const { return {std::max(x_, b.x_), std::max(y_, b.y_)}; }
  double maxCoeff() const { return std::max(x_, y_); }
  bool allFinite() const { return std::isfinite(x_) && std::isfinite(y_); }
  // Eigen's relative comparison: |a - b| <= precision * min(|a|, |b|).
  bool isApprox(const Vec2& b, double precision = 1e-12) const;

 private:
  double x_ = 0.0;
  double y_ = 0.0;
};

inline Vec2 operator+(Vec2 a, const Vec2& b) { return a += b; }
inline Vec2 operator-(Vec2 a, const Vec2& b) { return a -= b; }
inline Vec2 operator-(const Vec2& a) { return {-a.x(), -a.y()}; }
inline Vec2 operator*(Vec2 a, double s) { return a *= s; }
inline Vec2 operator*(double s, Vec2 a) { return a *= s; }
inline Vec2 operator/(Vec2 a, double s) { return a /= s; }
inline bool operator==(const Vec2& a, const Vec2& b) { return a.x() == b.x() && a.y() == b.y(); }
inline bool operator!=(const Vec2& a, const Vec2& b) { return !(a == b); }
inline std::ostream& operator<<(std::ostream& out, const Vec2& v) { return out << v.x() << " " << v.y(); }

inline bool Vec2::isApprox(const Vec2& b, double precision) const {
  return (*this - b).norm() <= precision * std::min(norm(), b.norm());
}

// z-component of the cross product a x b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// The same to within 1.5 ulps of the exact value, however nearly parallel a
// and b are (Kahan's algorithm: fma gives the rounding error of one product
// exactly). cross() loses the relative accuracy of a x b when it is small:
// both products carry an absolute error of about eps |a| |b|.
inline double accurate_cross(const Vec2& a, const Vec2& b) {
  const double w = a.y() * b.x();
  const double e = std::fma(-a.y(), b.x(), w);  // w - a.y b.x, exactly
  return std::fma(a.x(), b.y(), -w) + e;
}


// A closed interval of arc length on an edge.
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  double length() const { return hi - lo; }
};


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
