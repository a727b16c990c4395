#include "figures/figure_navigation.hpp"

#include <set>
#include <string>

#include "base/number_text.hpp"

namespace fcregions::figure {

void draw_vertex_numbers(const Scene& scene) {
  const Painter& paint = scene.paint();
  const Polygon& polygon = scene.problem().polygon;
  const std::size_t n = polygon.size();
  paint.colour(kMuted);
  for (std::size_t k = 0; k < n; ++k) {
    // Outside the vertex: along the sum of its two edges' outward normals.
    const Vec2 out = -View::direction(polygon.edge((k + n - 1) % n).inward + polygon.edge(k).inward);
    const double norm = out.norm();
    paint.text_beyond("v" + std::to_string(k), scene.view()(polygon.vertices()[k]),
                      norm > 1e-12 ? Vec2(out / norm) : Vec2(0, -1), 5, 9);
  }
}

void draw_s_arrows(const Scene& scene) {
  const Painter& paint = scene.paint();
  std::set<std::size_t> edges;
  for (const Finger& f : scene.problem().fingers) edges.insert(f.edge);
  for (std::size_t k : edges) {
    const Edge& e = scene.problem().polygon.edge(k);
    const Vec2 along = View::direction(e.direction), in = View::direction(e.inward);
    const double length = (scene.view()(e.end) - scene.view()(e.start)).norm();
    const double arrow = std::min(28 * paint.u(), 0.25 * length);
    const Vec2 from = scene.view()(e.start) + 6 * paint.u() * in, tip = from + arrow * along;
    paint.colour(kMuted);
    paint.width(1.2);
    paint.segment(from, tip);
    const Vec2 side(-along.y(), along.x());
    paint.path({tip, tip - 6 * paint.u() * along + 3 * paint.u() * side, tip - 6 * paint.u() * along - 3 * paint.u() * side});
    cairo_fill(paint.cr());
    paint.dot(from, 1.8);
    cairo_fill(paint.cr());
  }
}

void draw_end_values(const Scene& scene) {
  const Painter& paint = scene.paint();
  for (const Region& r : scene.result().regions)
    for (double s : {r.s.lo, r.s.hi}) {
      paint.colour(finger_colour(r.finger));
      paint.text_beyond("s=" + format_number(s, 3), scene.at(r.finger, s), scene.outward(r.finger), 8, 8);
    }
}

}  // namespace fcregions::figure
