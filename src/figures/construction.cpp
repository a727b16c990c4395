// What a figure draws besides the regions, read from Result::details. This
// part needs no drawing library, so it is built with or without figures.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <tuple>

#include "fcregions/figure.hpp"
#include "base/tolerance.hpp"
#include "fcregions/problem.hpp"

namespace fcregions {
namespace {

// ---------------------------------------------------------------------------
// The construction in the methods' details (result.hpp); what is
// missing (a result read from a file may lack it) or names a force the
// problem does not have is left out, never made up:
//
// * Algorithm 2 (heuristic, optimize): the subspace's forces f_h, f_k, f_i,
//   f_j and the choices X, Y and step-4 region. The lines of action of f_h,
//   f_k, f_i meet at X and those of f_h, f_k, f_j at Y, by construction
//   (steps 2 and 5), so they are drawn through X and Y.
// * global: the bounding sets whose pure torque bounds the box at its low
//   corner (ccw, drawn as X) and at its high corner (cw, Y). Their lines are
//   drawn through the contacts of that corner grasp; `point` is where they
//   meet, shown only when they do (torque 0 within tol::kMargin * L:
//   otherwise the box is held by the constraints, not by this set).

const Primitive* primitive_named(const GraspModel& model, const std::string& name) {
  for (const Primitive& p : model.primitives)
    if (label(p) == name) return &p;
  return nullptr;
}

bool finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

// Through X and Y of Algorithm 2.
std::vector<ConcurrencyPoint> algorithm2_points(const std::optional<SubspaceSummary>& subspace,
                                                const std::optional<Algorithm2Choices>& choices,
                                                const GraspModel& model) {
  std::vector<ConcurrencyPoint> points;
  if (!subspace || !choices) return points;
  for (const auto& [name, at, last] : {std::tuple<const char*, std::optional<Vec2>, std::size_t>{"X", choices->x, 2},
                                       {"Y", choices->y, 3}}) {
    if (!at || !finite(*at)) continue;
    ConcurrencyPoint c{name, at, {}};
    for (std::size_t role : {std::size_t{0}, std::size_t{1}, last})
      if (const Primitive* p = primitive_named(model, subspace->forces[role]))
        c.lines.push_back({label(*p), *at, p->force});
    points.push_back(std::move(c));
  }
  return points;
}

// Through the contacts of global's two corner grasps.
std::vector<ConcurrencyPoint> bounding_set_points(const std::optional<std::vector<BoundingSet>>& sets,
                                                  const Problem& problem, const GraspModel& model) {
  std::vector<ConcurrencyPoint> points;
  if (!sets) return points;
  for (const BoundingSet& set : *sets) {
    if (set.grasp.size() != model.finger_count) continue;
    ConcurrencyPoint c{set.role == BoundingRole::ccw ? "X" : "Y", std::nullopt, {}};
    for (const std::string& f : set.forces) {
      const Primitive* p = primitive_named(model, f);
      if (!p || !std::isfinite(set.grasp[p->finger])) continue;
      const Edge& e = problem.polygon.edge(problem.fingers[p->finger].edge);
      c.lines.push_back({label(*p), e.point_at(set.grasp[p->finger]), p->force});
    }
    if (std::abs(set.torque) <= tol::kMargin * model.length_scale && set.point && finite(*set.point))
      c.point = set.point;
    if (!c.lines.empty()) points.push_back(std::move(c));
  }
  return points;
}

std::vector<Vec2> step4_region(const std::optional<Algorithm2Choices>& choices) {
  std::vector<Vec2> region;
  if (choices && choices->step4_region)
    for (const Vec2& v : *choices->step4_region)
      if (finite(v)) region.push_back(v);
  return region;
}

// Algorithm 2's construction, of a method that runs it.
template <class Details>
Construction algorithm2_construction(const Details& d, const GraspModel& model) {
  return {algorithm2_points(d.subspace, d.choices, model), step4_region(d.choices)};
}

}  // namespace

std::optional<FigureFormat> figure_format(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find('/', dot) != std::string::npos) return std::nullopt;
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == "svg") return FigureFormat::svg;
  if (ext == "png") return FigureFormat::png;
  if (ext == "pdf") return FigureFormat::pdf;
  return std::nullopt;
}

Construction construction_of(const Problem& problem, const Result& result) {
  if (result.regions.empty()) return {};
  const GraspModel model = build_grasp_model(problem);
  if (const auto* h = std::get_if<HeuristicDetails>(&result.details)) return algorithm2_construction(*h, model);
  if (const auto* o = std::get_if<OptimizeDetails>(&result.details)) return algorithm2_construction(*o, model);
  if (const auto* g = std::get_if<GlobalDetails>(&result.details))
    return {bounding_set_points(g->bounding_sets, problem, model), {}};
  return {};  // lp reports no construction
}

}  // namespace fcregions
