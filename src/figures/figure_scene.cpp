#include "figures/figure_scene.hpp"

#include "model/face.hpp"

#include <algorithm>

namespace fcregions::figure {

Scene::Scene(const Problem& problem, const Result& result, cairo_t* cr, const FigureOptions& options)
    : problem_(problem),
      result_(result),
      model_(build_grasp_model(problem)),
      construction_(construction_of(problem, result)),
      fixed_(fixed_ends(problem, result)),
      chains_(hand_chains(problem, result)),
      paint_(cr, std::min(options.width, options.height) / 720.0),
      layout_{double(options.width), double(options.height),
              options.width - std::clamp(0.3 * options.width, 180.0, 340.0), 56 * paint_.u()},
      view_(fit()) {}

// Polygon, centre of mass, and near the object the construction, the
// fingers' bases (workspace centres), the chains' elbows and the workspace
// disks of radius up to half the object's diameter. Not the annuli, whose
// fingers' chains are framed, nor larger disks: a hand's annulus is some
// times the object's size and would shrink it to a corner of the canvas.
View Scene::fit() const {
  Vec2 lo = problem_.center_of_mass, hi = lo;
  for (const Vec2& v : problem_.polygon.vertices()) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  const Vec2 centre = (lo + hi) / 2;
  const double reach = 1.5 * (hi - lo).norm();  // farther points stay out of view
  const double small = (hi - lo).norm() / 2;    // a disk framed whole
  // The square of half-side r about p, when p is near the object.
  auto include = [&](const Vec2& p, double r = 0) {
    if ((p - centre).norm() <= reach) lo = lo.cwiseMin(p - Vec2::Constant(r)), hi = hi.cwiseMax(p + Vec2::Constant(r));
  };
  for (const ConcurrencyPoint& c : construction_.points)
    if (c.point) include(*c.point);
  for (const Vec2& p : construction_.step4_region) include(p);
  for (const Finger& f : problem_.fingers) {
    if (!f.workspace) continue;
    include(f.workspace->center, f.workspace->inner_radius > 0 || f.workspace->radius > small ? 0 : f.workspace->radius);
  }
  for (const Chain& c : chains_) include(c.elbow);
  const double m = layout_.margin;
  return View(lo, hi, m, m, layout_.legend_x - 2 * m, layout_.height - 2 * m - 24 * paint_.u());
}

Vec2 Scene::at(std::size_t finger, double s) const {
  // face_point on an edge finger is the edge's point_at(s), exactly.
  return view_(face_point(problem_.polygon, face_of(problem_.polygon, problem_.fingers[finger]), s));
}

Vec2 Scene::outward(std::size_t finger) const {
  return -View::direction(problem_.polygon.edge(problem_.fingers[finger].edge).inward);
}

Vec2 Scene::outward(std::size_t finger, double s) const {
  const Face face = face_of(problem_.polygon, problem_.fingers[finger]);
  std::size_t k = 0;
  while (k + 1 < face.edges.size() && s > face.starts[k + 1]) ++k;
  return -View::direction(problem_.polygon.edge(face.edges[k]).inward);
}

}  // namespace fcregions::figure
