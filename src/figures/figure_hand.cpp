#include "figures/figure_hand.hpp"

#include <cmath>

#include "figures/figure_scene.hpp"
#include "model/face.hpp"

namespace fcregions::figure {

std::optional<Chain> chain_to(const Problem& problem, std::size_t finger, const Vec2& tip, const Vec2& away) {
  const std::optional<Disk>& w = problem.fingers[finger].workspace;
  if (!w || !(w->inner_radius > 0)) return std::nullopt;
  const double l1 = (w->radius + w->inner_radius) / 2, l2 = (w->radius - w->inner_radius) / 2;
  const Vec2 to_tip = tip - w->center;
  const double d = to_tip.norm();
  if (!(d > 0)) return std::nullopt;
  // The elbow: at l1 from the base and l2 from the tip, a along the line
  // and h off it (law of cosines); h^2 < 0 when the tip is out of reach
  // (beyond a rounding: clamped to the straight chain).
  const double a = (l1 * l1 - l2 * l2 + d * d) / (2 * d), h2 = l1 * l1 - a * a;
  const double slack = 1e-9 * l1 * l1;  // rounding of a tip on a circle of the annulus
  if (h2 < -slack) return std::nullopt;
  const Vec2 u = to_tip / d, n(-u.y(), u.x());
  const double h = std::sqrt(std::max(h2, 0.0));
  const Vec2 mid = w->center + a * u;
  const Vec2 e1 = mid + h * n, e2 = mid - h * n;
  return Chain{finger, w->center, (e1 - away).norm() >= (e2 - away).norm() ? e1 : e2, tip};
}

std::vector<Chain> hand_chains(const Problem& problem, const Result& result) {
  std::vector<Chain> chains;
  for (const Region& r : result.regions) {
    const Vec2 tip = face_point(problem.polygon, face_of(problem.polygon, problem.fingers[r.finger]), (r.s.lo + r.s.hi) / 2);
    if (const std::optional<Chain> c = chain_to(problem, r.finger, tip, problem.center_of_mass)) chains.push_back(*c);
  }
  return chains;
}

void link_pen(const Painter& paint, std::size_t finger) {
  paint.colour(finger_colour(finger), 0.7);
  paint.width(3);
  paint.solid();
}

void draw_hand(const Scene& scene) {
  const Painter& paint = scene.paint();
  for (const Chain& c : scene.chains()) {
    const Vec2 base = scene.view()(c.base), elbow = scene.view()(c.elbow), tip = scene.view()(c.tip);
    link_pen(paint, c.finger);
    cairo_set_line_cap(paint.cr(), CAIRO_LINE_CAP_ROUND);
    cairo_move_to(paint.cr(), base.x(), base.y());
    cairo_line_to(paint.cr(), elbow.x(), elbow.y());
    cairo_line_to(paint.cr(), tip.x(), tip.y());
    cairo_stroke(paint.cr());
    cairo_set_line_cap(paint.cr(), CAIRO_LINE_CAP_BUTT);
    for (const Vec2& joint : {elbow, tip}) {
      paint.colour({1, 1, 1});
      paint.dot(joint, 3.2);
      cairo_fill_preserve(paint.cr());
      paint.colour(finger_colour(c.finger));
      paint.width(1.3);
      cairo_stroke(paint.cr());
    }
  }
}

}  // namespace fcregions::figure
