#pragma once
// Points and directions of the plane: a small value type with the few
// operations the library uses (named as in Eigen, which the library uses
// internally, so that both read alike).

#include <algorithm>
#include <cmath>
#include <ostream>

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

}  // namespace fcregions
