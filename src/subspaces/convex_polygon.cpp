#include "subspaces/convex_polygon.hpp"

#include <algorithm>
#include <cmath>

namespace fcregions {

ConvexPolygon clip(const ConvexPolygon& polygon, const PlaneForm& f) {
  const std::vector<Vec2>& v = polygon.vertices;
  ConvexPolygon out;
  auto push = [&](const Vec2& p) {
    if (out.vertices.empty() || out.vertices.back() != p) out.vertices.push_back(p);
  };
  for (std::size_t a = 0; a < v.size(); ++a) {
    const Vec2& p = v[a];
    const Vec2& q = v[(a + 1) % v.size()];
    const double fp = f.at(p), fq = f.at(q);
    if (fp <= 0) push(p);
    if ((fp <= 0) != (fq <= 0)) {
      // From the inside vertex towards the outside one, so that the edge
      // taken in either direction gives the same point.
      const Vec2& in = fp <= 0 ? p : q;
      const Vec2& outside = fp <= 0 ? q : p;
      const double fin = std::min(fp, fq), fout = std::max(fp, fq);
      push(in + (fin / (fin - fout)) * (outside - in));
    }
  }
  if (out.vertices.size() > 1 && out.vertices.front() == out.vertices.back()) out.vertices.pop_back();
  return out;
}

double area(const ConvexPolygon& polygon) {
  const std::vector<Vec2>& v = polygon.vertices;
  double twice = 0;
  for (std::size_t a = 1; a + 1 < v.size(); ++a) twice += cross(v[a] - v[0], v[a + 1] - v[0]);
  return std::abs(twice) / 2;
}

Vec2 centre(const ConvexPolygon& polygon) {
  const std::vector<Vec2>& v = polygon.vertices;
  Vec2 weighted = Vec2::Zero();
  double total = 0;
  for (std::size_t a = 1; a + 1 < v.size(); ++a) {
    const double w = cross(v[a] - v[0], v[a + 1] - v[0]);
    weighted += w * (v[0] + v[a] + v[a + 1]) / 3;
    total += w;
  }
  if (total != 0) return weighted / total;
  Vec2 mean = Vec2::Zero();
  for (const Vec2& p : v) mean += p;
  return mean / static_cast<double>(v.size());
}

}  // namespace fcregions
