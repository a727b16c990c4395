// What a figure draws besides the regions, read from Result::details. This
// part needs no drawing library, so it is built with or without figures.
#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>

#include "fcregions/figure.hpp"
#include "fcregions/tolerance.hpp"
#include "fcregions/wrench.hpp"

namespace fcregions {
namespace {

using nlohmann::json;

// ---------------------------------------------------------------------------
// Reading the construction from Result::details, in the two forms the
// methods write (anything missing or malformed is left out, never made up):
//
// * Algorithm 2 (heuristic, optimize):
//     "subspace": {"forces": [h, k, i, j], ...}    primitive labels
//     "choices":  {"X": [x, y], "Y": [x, y], "step4_region": [[x, y], ...]}
//   The lines of action of f_h, f_k, f_i meet at X and those of f_h, f_k,
//   f_j at Y, by construction (steps 2 and 5), so they are drawn through X
//   and Y.
// * global:
//     "bounding_sets": [{"role": "ccw" | "cw", "forces": [...],
//                        "grasp": [t_0, ...], "torque": T, "point": [x, y]}]
//   The set whose pure torque bounds the box at its low corner (ccw, drawn
//   as X) and at its high corner (cw, Y). Its lines are drawn through the
//   contacts of that corner grasp; `point` is where they meet, shown only
//   when they do (T = 0 within tol::kMargin * L: otherwise the box is held
//   by the constraints, not by this set).

// j[key], or nothing when j is not an object or has no such key.
const json* field(const json* j, const char* key) {
  if (!j || !j->is_object()) return nullptr;
  const auto it = j->find(key);
  return it == j->end() ? nullptr : &*it;
}

std::optional<Vec2> point_of(const json* j) {
  if (!j || !j->is_array() || j->size() != 2 || !(*j)[0].is_number() || !(*j)[1].is_number()) return std::nullopt;
  const Vec2 p((*j)[0].get<double>(), (*j)[1].get<double>());
  if (!std::isfinite(p.x()) || !std::isfinite(p.y())) return std::nullopt;
  return p;
}

const Primitive* primitive_named(const GraspModel& model, const json& label_json) {
  if (!label_json.is_string()) return nullptr;
  for (const Primitive& p : model.primitives)
    if (label(p) == label_json.get<std::string>()) return &p;
  return nullptr;
}

// Through X and Y of Algorithm 2.
std::vector<ConcurrencyPoint> algorithm2_points(const json& details, const GraspModel& model) {
  std::vector<ConcurrencyPoint> points;
  const json* forces = field(field(&details, "subspace"), "forces");
  const json* choices = field(&details, "choices");
  if (!forces || !forces->is_array() || forces->size() != 4) return points;
  for (const auto& [name, last] : {std::pair<const char*, std::size_t>{"X", 2}, {"Y", 3}}) {
    const std::optional<Vec2> at = point_of(field(choices, name));
    if (!at) continue;
    ConcurrencyPoint c{name, at, {}};
    for (std::size_t role : {std::size_t{0}, std::size_t{1}, last})
      if (const Primitive* p = primitive_named(model, (*forces)[role]))
        c.lines.push_back({label(*p), *at, p->force});
    points.push_back(std::move(c));
  }
  return points;
}

// Through the contacts of global's two corner grasps.
std::vector<ConcurrencyPoint> bounding_set_points(const json& details, const Problem& problem,
                                                  const GraspModel& model) {
  std::vector<ConcurrencyPoint> points;
  const json* sets = field(&details, "bounding_sets");
  if (!sets || !sets->is_array()) return points;
  for (const json& set : *sets) {
    const json *forces = field(&set, "forces"), *grasp = field(&set, "grasp"), *role = field(&set, "role"),
               *torque = field(&set, "torque");
    if (!forces || !forces->is_array() || !grasp || !grasp->is_array() || grasp->size() != model.finger_count ||
        !role || (*role != "ccw" && *role != "cw"))
      continue;
    ConcurrencyPoint c{*role == "ccw" ? "X" : "Y", std::nullopt, {}};
    for (const json& f : *forces) {
      const Primitive* p = primitive_named(model, f);
      if (!p || !(*grasp)[p->finger].is_number()) continue;
      const Edge& e = problem.polygon.edge(problem.fingers[p->finger].edge);
      c.lines.push_back({label(*p), e.point_at((*grasp)[p->finger].get<double>()), p->force});
    }
    if (torque && torque->is_number() && std::abs(torque->get<double>()) <= tol::kMargin * model.length_scale)
      c.point = point_of(field(&set, "point"));
    if (!c.lines.empty()) points.push_back(std::move(c));
  }
  return points;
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
  Construction c;
  const json& details = result.details;
  if (!details.is_object() || result.regions.empty()) return c;
  const GraspModel model = build_grasp_model(problem);
  c.points = algorithm2_points(details, model);
  for (ConcurrencyPoint& p : bounding_set_points(details, problem, model)) c.points.push_back(std::move(p));
  if (const json* region = field(field(&details, "choices"), "step4_region"); region && region->is_array())
    for (const json& v : *region)
      if (auto p = point_of(&v)) c.step4_region.push_back(*p);
  return c;
}

}  // namespace fcregions
