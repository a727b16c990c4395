#include "figures/figure_construction.hpp"

#include <vector>

namespace fcregions::figure {

bool has_step4_region(const Construction& construction) { return construction.step4_region.size() >= 3; }

void draw_step4_region(const Scene& scene) {
  if (!has_step4_region(scene.construction())) return;
  const Painter& paint = scene.paint();
  std::vector<Vec2> region;
  for (const Vec2& p : scene.construction().step4_region) region.push_back(scene.view()(p));
  paint.path(region);
  paint.colour(kStep4, 0.55);
  cairo_fill_preserve(paint.cr());
  paint.colour(kStep4);
  paint.width(1);
  cairo_stroke(paint.cr());
}

void line_of_action_pen(const Painter& paint, const std::string& point) {
  paint.colour(kInk, 0.75);
  paint.width(1);
  if (point == "Y")
    paint.dash({7, 3, 1.5, 3});
  else
    paint.dash({6, 4});
}

void draw_lines_of_action(const Scene& scene) {
  const Painter& paint = scene.paint();
  for (const ConcurrencyPoint& c : scene.construction().points) {
    for (const LineOfAction& l : c.lines) {
      const Vec2 p = scene.view()(l.point), d = View::direction(l.direction);
      line_of_action_pen(paint, c.name);
      paint.segment(p - scene.far() * d, p + scene.far() * d);
      paint.solid();
      paint.dot(p, 2.5);
      cairo_fill(paint.cr());
    }
  }
}

void draw_concurrency_points(const Scene& scene) {
  const Painter& paint = scene.paint();
  for (const ConcurrencyPoint& c : scene.construction().points) {
    if (!c.point) continue;
    const Vec2 p = scene.view()(*c.point);
    paint.colour({1, 1, 1});
    paint.dot(p, 5.5);
    cairo_fill(paint.cr());
    paint.colour(kInk);
    paint.dot(p, 4);
    cairo_fill(paint.cr());
    paint.text(c.name, p + Vec2(7, -7) * paint.u(), 14, true, 0, 1);
  }
}

}  // namespace fcregions::figure
