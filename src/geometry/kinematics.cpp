#include "geometry/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/tolerance.hpp"

namespace fcregions::kinematics {
namespace {

// Where a centre lies relative to an edge's line: the foot s0 = (c - start) . d
// of its perpendicular and its distance h = |(c - start) x d| from the line,
// both straight from c - start.
struct Foot {
  double s0 = 0.0;
  double h = 0.0;
};

Foot foot(const Edge& edge, const Vec2& center) {
  const Vec2 w = center - edge.start;
  return {w.dot(edge.direction), std::abs(cross(w, edge.direction))};
}

// Half the chord of a circle of radius r at distance h < r from the line:
// sqrt(r^2 - h^2) formed as sqrt((r - h)(r + h)), so nothing cancels. Monotone
// in r in floating point too: r <= R gives half(h, r) <= half(h, R).
double half_chord(double h, double r) { return std::sqrt((r - h) * (r + h)); }

// The open chord (s0 - half, s0 + half) that the inner disk removes, when the
// line passes more than tol::kClip * |edge| inside its circle; nothing for a
// circle that the line misses, touches or nearly touches (r = 0 included:
// h >= 0 > -slack), and nothing when the chord rounds to a point.
std::optional<Interval> inner_hole(const Edge& edge, const Foot& f, double r) {
  if (!(f.h < r - tol::kClip * edge.length)) return std::nullopt;
  const double half = half_chord(f.h, r);
  if (!(half > 0)) return std::nullopt;
  return Interval{f.s0 - half, f.s0 + half};
}

// The offset from `to`'s start of the point of `from` at s: the difference of
// the starts first, which is exact for nearby starts.
Vec2 offset(const Edge& from, double s, const Edge& to) { return (from.start - to.start) + s * from.direction; }

// The point of the segment r of `edge` nearest to the point at offset w from
// edge.start: its position s, the point's signed height above the line
// (d x w) and the signed excess t - s of its projection t = w . d beyond the
// segment (0 when t is inside). The distance is hypot(height, excess): the
// perpendicular and the along-line parts, neither formed from a difference of
// nearby points.
struct Nearest {
  double s = 0.0;
  double height = 0.0;
  double excess = 0.0;
  double distance() const { return std::hypot(height, excess); }
  double squared() const { return height * height + excess * excess; }
};

Nearest nearest(const Edge& edge, const Interval& r, const Vec2& w) {
  const double t = w.dot(edge.direction);
  const double s = std::clamp(t, r.lo, r.hi);
  return {s, cross(edge.direction, w), t - s};
}

// Where the segment r of `edge` crosses the line of `line` strictly (its ends
// strictly on opposite sides): the ends' signed heights have opposite signs,
// so their difference does not cancel and the ratio is in [0, 1].
std::optional<double> crossing_of_line(const Edge& edge, const Interval& r, const Edge& line) {
  const double lo = cross(line.direction, offset(edge, r.lo, line));
  const double hi = cross(line.direction, offset(edge, r.hi, line));
  if (!((lo < 0 && hi > 0) || (lo > 0 && hi < 0))) return std::nullopt;
  return r.lo + (r.hi - r.lo) * (lo / (lo - hi));
}

}  // namespace

std::optional<Interval> disk_chord(const Edge& edge, const Vec2& center, double radius) {
  // Solving |start + s d - c|^2 = r^2 instead would subtract the squares of
  // |c - start| and s0 and keep only the square root of their rounding. Here
  // the only error is h's own rounding (a few ulps of |c - start|, inherent
  // in where c lies), which a centre on the line turns into an error of its
  // square over 2r.
  const Foot f = foot(edge, center);
  if (f.h > radius + tol::kClip * edge.length) return std::nullopt;
  const double half = f.h < radius ? half_chord(f.h, radius) : 0.0;
  return Interval{f.s0 - half, f.s0 + half};
}

std::vector<Interval> annulus_pieces(const Edge& edge, const Annulus& annulus, const Interval& within) {
  const std::optional<Interval> outer = disk_chord(edge, annulus.center, annulus.radius);
  if (!outer) return {};
  // The hole is centred on the same foot and no wider (half_chord is
  // monotone in r), so both pieces keep lo <= hi; for r = R they are points.
  std::vector<Interval> line{*outer};
  if (const std::optional<Interval> hole = inner_hole(edge, foot(edge, annulus.center), annulus.inner_radius))
    line = {{outer->lo, hole->lo}, {hole->hi, outer->hi}};
  std::vector<Interval> pieces;
  for (const Interval& p : line) {
    const Interval cut{std::max(p.lo, within.lo), std::min(p.hi, within.hi)};
    if (cut.lo <= cut.hi) pieces.push_back(cut);
  }
  return pieces;
}

double distance(const Edge& e_i, double s_i, const Edge& e_j, double s_j) {
  return (offset(e_i, s_i, e_j) - s_j * e_j.direction).norm();
}

Extreme max_distance(const Edge& e_i, const Interval& r_i, const Edge& e_j, const Interval& r_j) {
  Extreme best{-1.0, {}};
  for (double s_i : {r_i.lo, r_i.hi})
    for (double s_j : {r_j.lo, r_j.hi}) {
      const double d = distance(e_i, s_i, e_j, s_j);
      if (d > best.distance) best = {d, {s_i, s_j}};
    }
  return best;
}

namespace {

// The smallest value found by golden sections of a convex, 1-Lipschitz f on
// [lo, hi], stopping at a bracket of `width`: at most the minimum + width.
template <class F>
double golden_minimum(const F& f, double lo, double hi, double width) {
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  while (hi - lo > width) {
    if (f1 <= f2) {
      hi = x2, x2 = x1, f2 = f1;
      x1 = hi - r * (hi - lo), f1 = f(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2;
      x2 = lo + r * (hi - lo), f2 = f(x2);
    }
  }
  return std::min({f1, f2, f(lo), f(hi)});
}

}  // namespace

double longest_within_max(const Edge& e_i, const Interval& r_i, const Edge& e_j, const Interval& r_j, double max,
                          double slack) {
  // Each golden section errs by at most its width (the distance moves by at
  // most as much as either point), so the nested one by at most 2 width.
  const double width = slack / 4;
  const auto smallest_largest = [&](double l) {
    const auto over_j = [&](double a_i) {
      const auto largest = [&](double a_j) {
        return max_distance(e_i, {a_i, a_i + l}, e_j, {a_j, a_j + l}).distance;
      };
      return golden_minimum(largest, r_j.lo, r_j.hi - l, width);
    };
    return golden_minimum(over_j, r_i.lo, r_i.hi - l, width);
  };
  const auto fits = [&](double l) { return smallest_largest(l) <= max + slack + 2 * width; };
  double lo = 0.0, hi = std::min(r_i.length(), r_j.length());
  if (!fits(lo)) return 0.0;
  if (fits(hi)) return hi;
  while (hi - lo > width) {  // lo fits, hi does not
    const double mid = 0.5 * (lo + hi);
    (fits(mid) ? lo : hi) = mid;
  }
  return hi;
}

Extreme min_distance(const Edge& e_i, const Interval& r_i, const Edge& e_j, const Interval& r_j) {
  Extreme best{std::numeric_limits<double>::infinity(), {}};
  auto consider = [&](double d, const PairGrasp& g) {
    if (d < best.distance) best = {d, g};
  };
  for (double s_i : {r_i.lo, r_i.hi}) {
    const Nearest n = nearest(e_j, r_j, offset(e_i, s_i, e_j));
    consider(n.distance(), {s_i, n.s});
  }
  for (double s_j : {r_j.lo, r_j.hi}) {
    const Nearest n = nearest(e_i, r_i, offset(e_j, s_j, e_i));
    consider(n.distance(), {n.s, s_j});
  }
  const std::optional<double> s_i = crossing_of_line(e_i, r_i, e_j), s_j = crossing_of_line(e_j, r_j, e_i);
  if (s_i && s_j) consider(distance(e_i, *s_i, e_j, *s_j), {*s_i, *s_j});
  return best;
}

std::array<Constraint, 4> max_distance_constraints(const Edge& e_i, const Interval& r_i, const Edge& e_j,
                                                   const Interval& r_j, double max) {
  std::array<Constraint, 4> out;
  for (int k = 0; k < 4; ++k) {
    const int end_i = k / 2, end_j = 2 + k % 2;  // gradient slots of the corner's two ends
    const double s_i = end_i == 0 ? r_i.lo : r_i.hi, s_j = end_j == 2 ? r_j.lo : r_j.hi;
    const Vec2 v = offset(e_i, s_i, e_j) - s_j * e_j.direction;  // p_i - p_j
    out[k].value = v.squaredNorm() - max * max;
    out[k].gradient[end_i] = 2 * v.dot(e_i.direction);
    out[k].gradient[end_j] = -2 * v.dot(e_j.direction);
  }
  return out;
}

std::array<Constraint, 4> min_distance_constraints(const Edge& e_i, const Interval& r_i, const Edge& e_j,
                                                   const Interval& r_j, double min) {
  std::array<Constraint, 4> out;
  for (int k = 0; k < 4; ++k) {
    // The end's point (finger p, slot `end`) and the other finger's segment
    // (finger q, slots lo and lo + 1).
    const bool of_i = k < 2;
    const Edge &p = of_i ? e_i : e_j, &q = of_i ? e_j : e_i;
    const Interval &r_p = of_i ? r_i : r_j, &r_q = of_i ? r_j : r_i;
    const int end = k, lo = of_i ? 2 : 0;
    const double s = k % 2 == 0 ? r_p.lo : r_p.hi;
    const Nearest n = nearest(q, r_q, offset(p, s, q));
    // phi = min over c in r_q of |w - c d_q|^2 = height^2 + excess^2. By the
    // envelope theorem d phi / d s = 2 (w - c d_q) . d_p with
    // w - c d_q = height * n_q + excess * d_q (n_q = d_q turned by +90
    // degrees, n_q . d_p = d_q x d_p); d phi / d(the pinned end of r_q) =
    // -2 excess, and the other end does not enter.
    out[k].value = min * min - n.squared();
    out[k].gradient[end] = -2 * (n.height * cross(q.direction, p.direction) + n.excess * q.direction.dot(p.direction));
    if (n.excess < 0) out[k].gradient[lo] = 2 * n.excess;
    if (n.excess > 0) out[k].gradient[lo + 1] = 2 * n.excess;
  }
  return out;
}

}  // namespace fcregions::kinematics
