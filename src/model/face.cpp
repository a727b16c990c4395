#include "model/face.hpp"

#include <algorithm>
#include <cmath>

#include "base/number_text.hpp"
#include "base/tolerance.hpp"

namespace fcregions {

std::size_t face_size(std::size_t first, std::size_t last, std::size_t n) { return (last + n - first) % n + 1; }

Face face_of(const Polygon& polygon, const Finger& finger) {
  const std::size_t n = polygon.size();
  const std::size_t count = finger.face_last ? face_size(finger.edge, *finger.face_last, n) : 1;
  Face face;
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t e = (finger.edge + k) % n;
    face.edges.push_back(e);
    face.starts.push_back(face.length);
    face.length += polygon.edge(e).length;
  }
  return face;
}

Vec2 face_point(const Polygon& polygon, const Face& face, double s) {
  std::size_t k = 0;
  while (k + 1 < face.edges.size() && s > face.starts[k + 1]) ++k;
  // Not clamped onto the edge: on a face of one edge this is the edge's
  // point_at(s) exactly, as results have always written it.
  return polygon.edge(face.edges[k]).point_at(s - face.starts[k]);
}

std::vector<FacePiece> face_pieces(const Face& face, const Polygon& polygon, Interval s) {
  // A single edge keeps its region as it is: a face of one edge is an edge.
  if (face.edges.size() == 1) return {{face.edges[0], s}};
  std::vector<FacePiece> out;
  for (std::size_t k = 0; k < face.edges.size(); ++k) {
    const double length = polygon.edge(face.edges[k]).length, a = face.starts[k];
    const double b = k + 1 < face.edges.size() ? face.starts[k + 1] : face.length;
    if (!(s.lo < b && s.hi > a)) continue;
    out.push_back({face.edges[k], {std::clamp(s.lo - a, 0.0, length), std::clamp(s.hi - a, 0.0, length)}});
  }
  return out;
}

std::optional<std::string> face_shape_error(const Polygon& polygon, std::size_t first, std::size_t last) {
  const std::size_t n = polygon.size(), count = face_size(first, last, n);
  if (count == n)
    return "holds all " + std::to_string(n) + " edges of the polygon: a face is a chain of at most n - 1 edges";
  const double pi = std::acos(-1.0);
  double turned = 0.0;
  for (std::size_t k = 0; k + 1 < count; ++k) {
    const Vec2 a = polygon.edge((first + k) % n).direction, b = polygon.edge((first + k + 1) % n).direction;
    turned += std::atan2(cross(a, b), a.dot(b));
    if (std::abs(turned) > pi + tol::kAngle)
      return "turns by " + exact_number(std::abs(turned) * 180 / pi) + " degrees from its first edge at vertex " +
             std::to_string((first + k + 1) % n) + ", more than 180: it folds back on itself";
  }
  return std::nullopt;
}

}  // namespace fcregions

namespace fcregions {

void require_edges_only(const Problem& problem, const std::string& what) {
  for (std::size_t i = 0; i < problem.fingers.size(); ++i) {
    const Finger& f = problem.fingers[i];
    if (f.face_last && *f.face_last != f.edge)
      throw InputError("fingers[" + std::to_string(i) + "].face",
                       what + " does not take faces: give each finger an edge (solve, check and figures take faces)");
  }
}

}  // namespace fcregions
