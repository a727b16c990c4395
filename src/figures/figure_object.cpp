#include "figures/figure_object.hpp"

#include <string>
#include <vector>

#include "base/number_text.hpp"
#include "model/face.hpp"

namespace fcregions::figure {

namespace {

std::vector<Vec2> polygon_points(const Scene& scene) {
  std::vector<Vec2> pts;
  for (const Vec2& v : scene.problem().polygon.vertices()) pts.push_back(scene.view()(v));
  return pts;
}

void finger_label(const Scene& scene, std::size_t i, const Vec2& where, double alpha) {
  scene.paint().colour(finger_colour(i), alpha);
  scene.paint().text_beyond("F" + std::to_string(i), where, scene.outward(i), 19, 13, true);
}

}  // namespace

void fill_polygon(const Scene& scene) {
  const Painter& paint = scene.paint();
  paint.path(polygon_points(scene));
  paint.colour({0.93, 0.93, 0.93});
  cairo_fill(paint.cr());
}

void outline_polygon(const Scene& scene) {
  const Painter& paint = scene.paint();
  const Polygon& polygon = scene.problem().polygon;
  paint.path(polygon_points(scene));
  paint.colour(kInk);
  paint.width(1.5);
  cairo_stroke(paint.cr());
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Edge& e = polygon.edge(k);
    paint.colour(kMuted);
    paint.text_beyond("e" + std::to_string(k), scene.view()(e.point_at(e.length / 2)), -View::direction(e.inward), 4,
                      9);
  }
}

void draw_cones(const Scene& scene) {
  const Painter& paint = scene.paint();
  const double length = 46 * paint.u();
  for (const Region& r : scene.result().regions) {
    // On a face the model's forces are its first edge's: no cones drawn.
    if (on_face(scene.problem().fingers[r.finger])) continue;
    std::vector<Vec2> forces;
    for (const Primitive& p : scene.model().primitives)
      if (p.finger == r.finger) forces.push_back(View::direction(p.force));
    for (double s : {r.s.lo, r.s.hi}) {
      const Vec2 p = scene.at(r.finger, s);
      const Rgb c = finger_colour(r.finger);
      if (forces.size() == 2) {
        paint.path({p, p + length * forces[0], p + length * forces[1]});
        paint.colour(c, 0.16);
        cairo_fill(paint.cr());
      }
      paint.colour(c, 0.9);
      paint.width(1.2);
      for (const Vec2& f : forces) paint.segment(p, p + length * f);
      if (forces.size() == 1) {  // an arrow head on the normal
        const Vec2 tip = p + length * forces[0], side(-forces[0].y(), forces[0].x());
        paint.path({tip, tip - 7 * paint.u() * forces[0] + 3.5 * paint.u() * side,
                    tip - 7 * paint.u() * forces[0] - 3.5 * paint.u() * side});
        cairo_fill(paint.cr());
      }
    }
  }
}

namespace {

// A region (or a whole face) as its pieces, each along its own edge: on an
// edge, the one segment from s0 to s1.
void draw_pieces(const Scene& scene, std::size_t finger, Interval s) {
  const Problem& problem = scene.problem();
  for (const FacePiece& p : face_pieces(face_of(problem.polygon, problem.fingers[finger]), problem.polygon, s)) {
    const Edge& e = problem.polygon.edge(p.edge);
    scene.paint().segment(scene.view()(e.point_at(p.s.lo)), scene.view()(e.point_at(p.s.hi)));
  }
}

}  // namespace

void draw_regions(const Scene& scene) {
  const Painter& paint = scene.paint();
  const Problem& problem = scene.problem();
  if (scene.result().regions.empty()) {  // no regions: show which edges (faces) the fingers are on
    for (std::size_t i = 0; i < problem.fingers.size(); ++i) {
      const double length = face_of(problem.polygon, problem.fingers[i]).length;
      paint.colour(finger_colour(i), 0.35);
      paint.width(4);
      draw_pieces(scene, i, {0.0, length});
      finger_label(scene, i, scene.at(i, length / 2), 0.5);
    }
    return;
  }
  for (const Region& r : scene.result().regions) {
    const Vec2 a = scene.at(r.finger, r.s.lo), b = scene.at(r.finger, r.s.hi);
    const Rgb c = finger_colour(r.finger);
    paint.colour(c);
    paint.width(7);
    cairo_set_line_cap(paint.cr(), CAIRO_LINE_CAP_BUTT);
    draw_pieces(scene, r.finger, r.s);
    paint.width(1.5);
    for (double s : {r.s.lo, r.s.hi}) {
      const Vec2 end = scene.at(r.finger, s), out = scene.outward(r.finger, s);
      paint.segment(end - 6 * paint.u() * out, end + 6 * paint.u() * out);
    }
    const bool along_face = on_face(problem.fingers[r.finger]);
    finger_label(scene, r.finger, along_face ? scene.at(r.finger, (r.s.lo + r.s.hi) / 2) : (a + b) / 2, 1.0);
  }
}

void draw_centre_of_mass(const Scene& scene) {
  const Painter& paint = scene.paint();
  const Vec2 c = scene.view()(scene.problem().center_of_mass);
  const double r = 5 * paint.u();
  paint.colour(kInk);
  paint.width(1.3);
  paint.dot(c, 5);
  cairo_stroke(paint.cr());
  paint.segment(c - Vec2(r * 1.6, 0), c + Vec2(r * 1.6, 0));
  paint.segment(c - Vec2(0, r * 1.6), c + Vec2(0, r * 1.6));
  paint.text("CM", c + Vec2(r * 1.4, r * 1.4), 11, false, 0, 0);  // below right: X and Y label above right
}

void draw_scale_bar(const Scene& scene) {
  const Painter& paint = scene.paint();
  const Layout& layout = scene.layout();
  const double u = paint.u(), k = scene.view().scale();
  const double length = round_down_nicely(0.2 * layout.legend_x / k);
  const Vec2 a(layout.margin, layout.height - 22 * u), b = a + Vec2(length * k, 0);
  paint.colour(kInk);
  paint.width(2);
  paint.segment(a, b);
  paint.width(1);
  for (const Vec2& end : {a, b}) paint.segment(end - Vec2(0, 4 * u), end + Vec2(0, 4 * u));
  paint.text(format_number(length, 4), (a + b) / 2 - Vec2(0, 6 * u), 10, false, 0.5, 1);
}

}  // namespace fcregions::figure
