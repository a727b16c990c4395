#include "model/smooth_faces.hpp"

#include <algorithm>
#include <cmath>

#include "base/tolerance.hpp"

namespace fcregions {
namespace {

// The chain of `count` edges from `first`, cut greedily into faces: each
// takes edges while its turning from its first edge stays within 180
// degrees (tol::kAngle of slack, as the face check has).
void cut_chain(const Polygon& polygon, std::size_t first, std::size_t count, std::vector<FaceSpan>& out) {
  const std::size_t n = polygon.size();
  const double pi = std::acos(-1.0);
  std::size_t k = 0;
  while (k < count) {
    const std::size_t start = k;
    double turned = 0.0;
    ++k;
    while (k < count && k - start + 1 < n) {
      const double next = turned + turning_at(polygon, (first + k) % n);
      if (std::abs(next) > pi + tol::kAngle) break;
      turned = next;
      ++k;
    }
    out.push_back({(first + start) % n, (first + k - 1) % n});
  }
}

}  // namespace

double turning_at(const Polygon& polygon, std::size_t v) {
  const std::size_t n = polygon.size();
  const Vec2 a = polygon.edge((v + n - 1) % n).direction, b = polygon.edge(v).direction;
  return std::atan2(cross(a, b), a.dot(b));
}

std::vector<FaceSpan> smooth_faces(const Polygon& polygon, double max_turn) {
  const std::size_t n = polygon.size();
  std::vector<std::size_t> breaks;
  for (std::size_t v = 0; v < n; ++v)
    if (std::abs(turning_at(polygon, v)) > max_turn) breaks.push_back(v);
  std::vector<FaceSpan> out;
  if (breaks.empty()) {
    std::size_t sharpest = 0;
    for (std::size_t v = 1; v < n; ++v)
      if (std::abs(turning_at(polygon, v)) > std::abs(turning_at(polygon, sharpest))) sharpest = v;
    cut_chain(polygon, sharpest, n, out);
  } else {
    for (std::size_t b = 0; b < breaks.size(); ++b) {
      const std::size_t from = breaks[b], to = breaks[(b + 1) % breaks.size()];
      cut_chain(polygon, from, (to + n - from - 1) % n + 1, out);
    }
  }
  std::sort(out.begin(), out.end(), [](const FaceSpan& a, const FaceSpan& b) { return a.first < b.first; });
  return out;
}

}  // namespace fcregions
