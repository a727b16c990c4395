#include "tradeoff/binding.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>
#include <Eigen/Geometry>

#include "base/tolerance.hpp"
#include "quality/quality.hpp"

namespace fcregions {
namespace {

// Every facet at which the corner's hemisphere minimum `value` is attained
// (within tol::kBindingQuality: symmetric problems tie), each as the labels
// of the primitive wrenches on its plane: the supporting planes through
// three wrenches with their normal in the hemisphere (docs/quality.md,
// Theorem 1) and the equator's direction. min_support gives one minimiser;
// the label needs them all, or a tie would be a knee.
std::vector<std::vector<std::string>> minimum_facets(const GraspModel& model, const std::vector<Eigen::Vector3d>& w,
                                                     Hemisphere hemisphere, double value) {
  double largest = 0;
  for (const Eigen::Vector3d& x : w) largest = std::max(largest, x.norm());
  const double slack = tol::kHullPlane * largest;
  std::set<std::vector<std::string>> facets;
  auto add = [&](const Eigen::Vector3d& u, double d) {
    if (std::abs(d - value) > tol::kBindingQuality) return;
    std::vector<std::string> on;
    for (std::size_t j = 0; j < w.size(); ++j) {
      const double x = u.dot(w[j]);
      if (x > d + slack) return;  // not a supporting plane
      if (x >= d - slack) on.push_back(label(model.primitives[j]));
    }
    facets.insert(on);
  };
  const Support equator = equator_support(w);
  add(equator.direction, equator.value);
  for (std::size_t i = 0; i < w.size(); ++i)
    for (std::size_t j = i + 1; j < w.size(); ++j)
      for (std::size_t k = j + 1; k < w.size(); ++k) {
        const Eigen::Vector3d a = w[j] - w[i], b = w[k] - w[i];
        const Eigen::Vector3d n = a.cross(b);
        if (!(n.norm() > 0)) continue;
        for (const double side : {1.0, -1.0}) {
          const Eigen::Vector3d u = side * n / n.norm();
          if ((hemisphere == Hemisphere::up && u.z() < 0) || (hemisphere == Hemisphere::down && u.z() > 0)) continue;
          add(u, u.dot(w[i]));
        }
      }
  return {facets.begin(), facets.end()};
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

// The dependent sets a result's details report: global's bounding sets,
// else the four forces of the subspace.
std::vector<std::vector<std::string>> detail_sets(const MethodDetails& details) {
  std::vector<std::vector<std::string>> sets;
  if (const auto* g = std::get_if<GlobalDetails>(&details)) {
    if (g->bounding_sets)
      for (const BoundingSet& b : *g->bounding_sets) sets.push_back(b.forces);
    return sets;
  }
  std::visit(
      [&](const auto& d) {
        if constexpr (!std::is_same_v<std::decay_t<decltype(d)>, std::monostate> &&
                      !std::is_same_v<std::decay_t<decltype(d)>, GlobalDetails>) {
          if (d.subspace) sets.push_back({d.subspace->forces.begin(), d.subspace->forces.end()});
        }
      },
      details);
  return sets;
}

}  // namespace

Binding binding_of(const ClosureModel& closure, double rho, double q, const Result& r) {
  Binding b;
  b.sets = detail_sets(r.details);
  if (q == 0) {
    std::vector<std::string> words;
    for (const auto& set : b.sets) words.push_back("{" + joined(set) + "}");
    b.label = words.empty() ? "force closure" : "sets " + joined(words);
    return b;
  }
  const std::vector<Interval> box = box_of(r.regions);
  std::vector<std::string> parts;
  for (const bool low : {true, false}) {
    const std::vector<double> t = low ? closure.low_corner(box) : closure.high_corner(box);
    const std::vector<Eigen::Vector3d> w = quality_wrenches(closure.model(), rho, t);
    const Support s = min_support(w, low ? Hemisphere::up : Hemisphere::down);
    CornerFacet f;
    f.corner = low ? "low" : "high";
    f.value = s.value;
    f.facets = minimum_facets(closure.model(), w, low ? Hemisphere::up : Hemisphere::down, s.value);
    f.binds = s.value <= q + tol::kBindingQuality;
    if (f.binds) {
      std::vector<std::string> words;
      for (const auto& facet : f.facets) words.push_back("{" + joined(facet) + "}");
      parts.push_back(f.corner + " " + joined(words));
    }
    b.facets.push_back(std::move(f));
  }
  b.label = parts.empty() ? "kinematic limits" : parts.size() == 1 ? parts[0] : parts[0] + "; " + parts[1];
  return b;
}

}  // namespace fcregions
