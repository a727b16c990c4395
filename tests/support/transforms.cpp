#include "support/transforms.hpp"

#include <cmath>

namespace fcregions::test {

Vec2 Similarity::apply(const Vec2& p) const {
  const double c = std::cos(angle), s = std::sin(angle);
  return scale * Vec2(c * p.x() - s * p.y(), s * p.x() + c * p.y()) + shift;
}

Problem stretched(const Problem& p, double factor) {
  std::vector<Vec2> vertices;
  for (const Vec2& v : p.polygon.vertices()) vertices.emplace_back(v.x(), factor * v.y());
  Problem q = p;
  q.polygon = Polygon(std::move(vertices));
  q.center_of_mass = Vec2(p.center_of_mass.x(), factor * p.center_of_mass.y());
  for (Finger& f : q.fingers) f = Finger{f.edge, std::nullopt, std::nullopt, std::nullopt, std::nullopt};
  q.min_gap *= factor;
  q.torque_scale.reset();
  return q;
}

Problem transformed(const Problem& p, const Similarity& t) {
  std::vector<Vec2> v;
  for (const Vec2& x : p.polygon.vertices()) v.push_back(t.apply(x));
  Problem out = p;
  out.polygon = Polygon(std::move(v));
  out.center_of_mass = t.apply(p.center_of_mass);
  for (Finger& f : out.fingers) {
    if (f.reach) f.reach = Interval{t.scale * f.reach->lo, t.scale * f.reach->hi};
    if (f.workspace)
      f.workspace = Disk{t.apply(f.workspace->center), t.scale * f.workspace->radius, t.scale * f.workspace->inner_radius};
  }
  out.min_gap = t.scale * p.min_gap;
  for (DistanceLimit& d : out.distances) {
    if (d.min) *d.min *= t.scale;
    if (d.max) *d.max *= t.scale;
  }
  if (p.torque_scale) out.torque_scale = t.scale * *p.torque_scale;  // a length, like every other
  return out;
}

std::vector<double> transformed(const std::vector<double>& s, const Similarity& t) {
  std::vector<double> out;
  for (double x : s) out.push_back(t.scale * x);
  return out;
}

Problem reversed(const Problem& p) {
  const std::size_t n = p.polygon.size();
  std::vector<Vec2> v(p.polygon.vertices().rbegin(), p.polygon.vertices().rend());
  Problem out = p;
  out.polygon = Polygon(std::move(v));
  for (Finger& f : out.fingers) {
    const double length = p.polygon.edge(f.edge).length;
    if (f.reach) f.reach = Interval{length - f.reach->hi, length - f.reach->lo};
    f.edge = (2 * n - 2 - f.edge) % n;
  }
  return out;
}

std::vector<double> reversed_grasp(const Problem& original, const std::vector<double>& s) {
  std::vector<double> out;
  for (std::size_t i = 0; i < s.size(); ++i) out.push_back(original.polygon.edge(original.fingers[i].edge).length - s[i]);
  return out;
}

std::vector<Interval> reversed_box(const Problem& original, const std::vector<Interval>& box) {
  std::vector<Interval> out;
  for (std::size_t i = 0; i < box.size(); ++i) {
    const double length = original.polygon.edge(original.fingers[i].edge).length;
    out.push_back({length - box[i].hi, length - box[i].lo});
  }
  return out;
}

}  // namespace fcregions::test

namespace fcregions::test {

Problem relabelled(const Problem& p, std::size_t shift) {
  const std::size_t n = p.polygon.size();
  std::vector<Vec2> v;
  for (std::size_t k = 0; k < n; ++k) v.push_back(p.polygon.vertices()[(k + shift) % n]);
  Problem out = p;
  out.polygon = Polygon(std::move(v));
  for (Finger& f : out.fingers) f.edge = (f.edge + n - shift % n) % n;
  return out;
}

Problem permuted(const Problem& p, const std::vector<std::size_t>& order) {
  Problem out = p;
  out.fingers.clear();
  for (std::size_t i : order) out.fingers.push_back(p.fingers[i]);
  return out;
}

}  // namespace fcregions::test
