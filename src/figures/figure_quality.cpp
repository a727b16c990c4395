#include "figures/figure_quality.hpp"

namespace fcregions::figure {

namespace {

// The length of an arrow head, in units; a shorter arrow is not drawn.
constexpr double kArrowHead = 9;

}  // namespace

const BoxQuality* worst(const Result& result) {
  return result.threshold && result.quality && result.quality->grasp.size() == result.regions.size()
             ? &*result.quality
             : nullptr;
}

std::optional<Vec2> disturbance(const Scene& scene) {
  const BoxQuality* q = worst(scene.result());
  if (!q) return std::nullopt;
  const double u = scene.paint().u();
  const Vec2 force = -60 * u * View::direction(Vec2(q->direction[0], q->direction[1]));
  if (force.norm() < kArrowHead * u) return std::nullopt;
  return force;
}

void worst_mark(const Painter& paint, const Vec2& at) {
  paint.colour({1, 1, 1});
  paint.dot(at, 5);
  cairo_fill(paint.cr());
  paint.colour(kWorst);
  paint.width(2);
  paint.dot(at, 5);
  cairo_stroke(paint.cr());
}

void arrow(const Painter& paint, const Vec2& from, const Vec2& to) {
  const Vec2 d = (to - from) / (to - from).norm(), side(-d.y(), d.x());
  const double h = kArrowHead * paint.u();
  paint.width(2);
  paint.segment(from, to - 0.5 * h * d);
  paint.path({to, to - h * d + 0.45 * h * side, to - h * d - 0.45 * h * side});
  cairo_fill(paint.cr());
}

void draw_worst_grasp(const Scene& scene) {
  const BoxQuality* q = worst(scene.result());
  if (!q) return;
  const Painter& paint = scene.paint();
  for (const Region& r : scene.result().regions) worst_mark(paint, scene.at(r.finger, q->grasp[r.finger]));
  if (const std::optional<Vec2> force = disturbance(scene)) {
    const Vec2 c = scene.view()(scene.problem().center_of_mass);
    paint.colour(kWorst);
    arrow(paint, c, c + *force);
    paint.text_beyond("\u2212u", c + *force, *force / force->norm(), 4, 12, true);
  }
}

}  // namespace fcregions::figure
