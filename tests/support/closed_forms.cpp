#include "support/closed_forms.hpp"

#include <cmath>

namespace fcregions::test {

Problem square_opposite_fingers(double w, double mu) {
  Finger right, left;
  right.edge = 1;
  left.edge = 3;
  return Problem{"square-opposite", Polygon({{0, 0}, {w, 0}, {w, w}, {0, w}}), Vec2(w / 2, w / 2), mu,
                 {right, left}, 0.0, std::nullopt};
}

Problem square_pinwheel() {
  std::vector<Finger> fingers(4);
  const std::size_t edges[] = {1, 3, 2, 0};
  for (std::size_t i = 0; i < 4; ++i) fingers[i].edge = edges[i];
  return Problem{"square-pinwheel", Polygon({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}), Vec2(0, 0), 0.0,
                 fingers, 0.0, std::nullopt};
}

Problem triangle_two_fingers_per_edge() {
  std::vector<Finger> fingers(6);
  const std::size_t edges[] = {0, 2, 1};
  for (std::size_t i = 0; i < 6; ++i) fingers[i].edge = edges[i % 3];
  return Problem{"triangle-two-per-edge", Polygon({{0, 0}, {2, 0}, {1, std::sqrt(3.0)}}),
                 Vec2(1, std::sqrt(3.0) / 3), 0.0, fingers, 0.0, std::nullopt};
}

// Edge 1 runs up (s = y + 1), edge 3 down (s = 1 - y), edge 2 left
// (s = 1 - x), edge 0 right (s = x + 1).
std::vector<Interval> pinwheel_regions() { return {{1, 2}, {1, 2}, {0, 1}, {0, 1}}; }
std::vector<Interval> mirror_pinwheel_regions() { return {{0, 1}, {0, 1}, {1, 2}, {1, 2}}; }

double pinwheel_length(double q) {
  double a0 = 0;
  for (int k = 0; k < 200; ++k) a0 = q * std::sqrt(2 + (a0 + 1) * (a0 + 1));
  return 1 - a0;
}

}  // namespace fcregions::test

namespace fcregions::test {

double square_opposite_margin(double w, double mu, double t0, double t1) {
  return (mu * w - std::abs(t0 + t1 - w)) / (2 * std::sqrt(1 + mu * mu));
}

}  // namespace fcregions::test
