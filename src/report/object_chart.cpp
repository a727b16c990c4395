// The object's chart (charts.hpp): its vertices and edges numbered, each
// edge's direction of s.
#include <algorithm>

#include "report/charts.hpp"
#include "report/svg_writer.hpp"

namespace fcregions::report {
namespace {

// Object to device coordinates: uniform scale, y up, the polygon's box
// centred in the canvas less `margin` all round.
struct Fit {
  Vec2 centre, device;
  double k = 1.0;
  Vec2 operator()(const Vec2& p) const {
    return {device.x() + (p.x() - centre.x()) * k, device.y() - (p.y() - centre.y()) * k};
  }
};

Fit fit(const std::vector<Vec2>& vertices, double width, double height, double margin) {
  Vec2 lo = vertices.front(), hi = vertices.front();
  for (const Vec2& v : vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Vec2 size = (hi - lo).cwiseMax(Vec2::Constant(1e-300));
  return {(lo + hi) / 2, Vec2(width / 2, height / 2),
          std::min((width - 2 * margin) / size.x(), (height - 2 * margin) / size.y())};
}

// A device direction from an object one (y flipped).
Vec2 device(const Vec2& d) { return {d.x(), -d.y()}; }

void draw_edge(SvgWriter& svg, const Edge& edge, std::size_t k, const Fit& to) {
  const Vec2 a = to(edge.start), b = to(edge.end), along = device(edge.direction), out = -device(edge.inward);
  const double length = (b - a).norm(), arrow = std::min(18.0, 0.3 * length);
  // From s = 0 (the start) a short arrow along the edge, just inside it.
  const Vec2 from = a + 0.1 * length * along + 5 * -out, to_tip = from + arrow * along;
  svg.line(from, to_tip, "stroke=\"#777\" stroke-width=\"1.2\"");
  const Vec2 side(-along.y(), along.x());
  svg.polygon({to_tip, to_tip - 5 * along + 3 * side, to_tip - 5 * along - 3 * side}, "fill=\"#777\"");
  svg.text("e" + std::to_string(k), (a + b) / 2 + 14 * out, "middle", "font-size=\"12\" fill=\"#1f4e8c\"");
}

}  // namespace

std::string object_svg(const Problem& object, double width, double height) {
  const std::vector<Vec2>& vertices = object.polygon.vertices();
  const Fit to = fit(vertices, width, height, 34);
  SvgWriter svg(width, height, "the object " + object.name + ", its vertices and edges numbered");
  std::vector<Vec2> outline;
  for (const Vec2& v : vertices) outline.push_back(to(v));
  svg.polygon(outline, "fill=\"#eeeeee\" stroke=\"#333\" stroke-width=\"1.5\"");
  const std::size_t n = vertices.size();
  for (std::size_t k = 0; k < n; ++k) draw_edge(svg, object.polygon.edge(k), k, to);
  for (std::size_t k = 0; k < n; ++k) {
    // Outside the vertex, along the sum of its two edges' outward normals.
    const Edge& before = object.polygon.edge((k + n - 1) % n);
    const Edge& after = object.polygon.edge(k);
    Vec2 out = -device(before.inward + after.inward);
    out = out.norm() > 1e-12 ? Vec2(out / out.norm()) : Vec2(0, -1);
    svg.circle(outline[k], 2.5, "fill=\"#333\"");
    svg.text("v" + std::to_string(k), outline[k] + 12 * out, "middle", "font-size=\"11\" fill=\"#333\"");
  }
  const Vec2 cm = to(object.center_of_mass);
  svg.line(cm - Vec2(6, 0), cm + Vec2(6, 0), "stroke=\"#333\"");
  svg.line(cm - Vec2(0, 6), cm + Vec2(0, 6), "stroke=\"#333\"");
  svg.text("CM", cm + Vec2(8, -8), "start", "font-size=\"11\" fill=\"#333\"");
  return svg.finish();
}

}  // namespace fcregions::report
