#include "figures/figure_limits.hpp"

#include <cmath>
#include <optional>
#include <string>

#include "base/number_text.hpp"

namespace fcregions::figure {

void workspace_pen(const Painter& paint, const Rgb& colour) {
  paint.colour(colour, 0.8);
  paint.width(1.2);
  paint.dash({3, 3});
}

void base_mark(const Painter& paint, const Vec2& at, const Rgb& colour) {
  const double h = 3.5 * paint.u();
  paint.colour(colour);
  cairo_rectangle(paint.cr(), at.x() - h, at.y() - h, 2 * h, 2 * h);
  cairo_fill(paint.cr());
}

std::vector<Vec2> frame_crossings(const Vec2& c, double r, double w, double h) {
  std::vector<Vec2> out;
  // The circle on the line x = at (vertical) or y = at, within [0, span] along it.
  auto on_line = [&](bool vertical, double at, double span) {
    const double across = vertical ? c.x() : c.y(), along = vertical ? c.y() : c.x();
    const double h2 = r * r - (at - across) * (at - across);
    if (h2 < 0) return;
    for (double sign : {-1.0, 1.0}) {
      if (sign > 0 && h2 == 0) break;  // tangent: one point
      const double t = along + sign * std::sqrt(h2);
      if (t >= 0 && t <= span) out.push_back(vertical ? Vec2(at, t) : Vec2(t, at));
    }
  };
  on_line(true, 0, h);
  on_line(true, w, h);
  on_line(false, 0, w);
  on_line(false, h, w);
  return out;
}

InFrame circle_in_frame(const Scene& scene, const Vec2& c, double r) {
  const double w = scene.layout().legend_x, h = scene.layout().height;
  if (!frame_crossings(c, r, w, h).empty()) return InFrame::leaves;
  return scene.visible(c + Vec2(r, 0)) ? InFrame::inside : InFrame::beyond;
}

void leaves_mark(const Painter& paint, const Vec2& at, const Vec2& radial, const Rgb& colour) {
  paint.colour(colour);
  paint.width(2.5);
  paint.segment(at - 8 * paint.u() * radial, at + 8 * paint.u() * radial);
}

void draw_workspaces(const Scene& scene) {
  const Painter& paint = scene.paint();
  for (std::size_t i = 0; i < scene.problem().fingers.size(); ++i) {
    const std::optional<Disk>& disk = scene.problem().fingers[i].workspace;
    if (!disk) continue;
    const Vec2 c = scene.view()(disk->center);
    for (double radius : {disk->radius, disk->inner_radius}) {
      if (radius <= 0) continue;
      const double r = radius * scene.view().scale();
      cairo_new_path(paint.cr());
      cairo_arc(paint.cr(), c.x(), c.y(), r, 0, 2 * kPi);
      workspace_pen(paint, finger_colour(i));
      cairo_stroke(paint.cr());
      paint.solid();
      for (const Vec2& p : frame_crossings(c, r, scene.layout().legend_x, scene.layout().height))
        leaves_mark(paint, p, (p - c) / r, finger_colour(i));
    }
    base_mark(paint, c, finger_colour(i));
  }
}

void distance_line(const Painter& paint, const Vec2& a, const Vec2& b) {
  paint.colour(kInk, 0.8);
  paint.width(1.2);
  paint.dash({1, 3});
  cairo_set_line_cap(paint.cr(), CAIRO_LINE_CAP_ROUND);
  paint.segment(a, b);
  paint.solid();
  cairo_set_line_cap(paint.cr(), CAIRO_LINE_CAP_BUTT);
}

namespace {

// Where a finger is drawn in a distance limit: its region's midpoint, or
// its edge's without regions.
Vec2 finger_middle(const Scene& scene, std::size_t finger) {
  for (const Region& r : scene.result().regions)
    if (r.finger == finger) return scene.at(finger, (r.s.lo + r.s.hi) / 2);
  return scene.at(finger, scene.problem().polygon.edge(scene.problem().fingers[finger].edge).length / 2);
}

}  // namespace

void draw_distance_limits(const Scene& scene) {
  for (const DistanceLimit& limit : scene.problem().distances) {
    const Vec2 a = finger_middle(scene, limit.i), b = finger_middle(scene, limit.j);
    distance_line(scene.paint(), a, b);
    std::string label = "d";
    if (limit.min) label = format_number(*limit.min, 4) + " \u2264 " + label;
    if (limit.max) label += " \u2264 " + format_number(*limit.max, 4);
    const Vec2 along = (b - a).norm() > 0 ? (b - a) / (b - a).norm() : Vec2(1, 0);
    const Vec2 side(along.y(), -along.x());  // above a left-to-right line
    scene.paint().label_beyond(label, (a + b) / 2, side.y() <= 0 ? side : Vec2(-side), 4, 10, kInk);
  }
}

void fixed_mark(const Painter& paint, const Vec2& end, const Vec2& out, const Vec2& along) {
  const double u = paint.u();
  const Vec2 tip = end + 2 * u * out, base = end + 10 * u * out;
  paint.colour(kFixed);
  paint.path({tip, base + 4 * u * along, base - 4 * u * along});
  cairo_fill(paint.cr());
}

void draw_fixed_ends(const Scene& scene) {
  for (const FixedEnd& f : scene.fixed()) {
    const Vec2 out = scene.outward(f.finger), along(-out.y(), out.x());
    fixed_mark(scene.paint(), scene.at(f.finger, f.s), out, along);
  }
}

}  // namespace fcregions::figure
