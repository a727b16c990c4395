#include "search_zones.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/tolerance.hpp"
#include "model/wrench_vectors.hpp"
#include "support/wrench_hull.hpp"

namespace fcregions::bench {
namespace {

// w is in the zone: beyond every plane of the zone, moved in to rho.
struct Zone {
  std::vector<Eigen::Vector3d> normals;
  bool holds(const Eigen::Vector3d& w, double rho) const {
    return std::all_of(normals.begin(), normals.end(), [&](const Eigen::Vector3d& n) { return n.dot(w) >= rho; });
  }
};

}  // namespace

bool respects_min_gap(const Problem& problem, const std::vector<double>& grasp) {
  for (std::size_t i = 0; i < grasp.size(); ++i)
    for (std::size_t j = i + 1; j < grasp.size(); ++j)
      if (problem.fingers[i].edge == problem.fingers[j].edge && std::abs(grasp[i] - grasp[j]) < problem.min_gap)
        return false;
  return true;
}

std::optional<std::vector<Interval>> search_zone_regions(const Problem& problem, const GraspModel& model,
                                                         const std::vector<double>& prototype,
                                                         const SearchZoneOptions& options) {
  const std::size_t n = problem.fingers.size();
  if (!respects_min_gap(problem, prototype)) return std::nullopt;
  const std::vector<Eigen::Vector3d> wrenches = test::scaled_wrenches(model, prototype);
  const std::optional<std::vector<test::HullFacet>> hull = test::wrench_hull(wrenches);
  if (!hull) return std::nullopt;
  double quality = std::numeric_limits<double>::infinity();
  for (const test::HullFacet& f : *hull) quality = std::min(quality, -f.offset);
  if (!(quality > tol::kMargin)) return std::nullopt;
  const double rho = options.quality_fraction * quality;
  // The zones of each hull vertex, by finger.
  std::vector<std::vector<Zone>> zones(n);
  {
    std::vector<Zone> of_point(wrenches.size());
    std::vector<bool> vertex(wrenches.size(), false);
    for (const test::HullFacet& f : *hull)
      for (int p : f.points) {
        of_point[p].normals.push_back(f.normal);
        vertex[p] = true;
      }
    for (std::size_t p = 0; p < wrenches.size(); ++p)
      if (vertex[p]) zones[model.primitives[p].finger].push_back(std::move(of_point[p]));
  }
  std::vector<std::vector<std::size_t>> primitives(n);
  for (std::size_t p = 0; p < model.primitives.size(); ++p) primitives[model.primitives[p].finger].push_back(p);
  auto qualifies = [&](std::size_t i, double s) {
    for (const Zone& z : zones[i]) {
      bool held = false;
      for (std::size_t p : primitives[i]) {
        Eigen::Vector3d w = wrench(model.primitives[p], s);
        w.z() /= model.length_scale;
        if ((held = z.holds(w, rho))) break;
      }
      if (!held) return false;
    }
    return true;
  };
  std::vector<Interval> box(n);
  for (std::size_t i = 0; i < n; ++i) {
    Interval limit = *problem.allowed(i);
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i || problem.fingers[j].edge != problem.fingers[i].edge) continue;
      const double middle = (prototype[i] + prototype[j]) / 2;
      if (prototype[j] > prototype[i]) limit.hi = std::min(limit.hi, middle - problem.min_gap / 2);
      else limit.lo = std::max(limit.lo, middle + problem.min_gap / 2);
    }
    const double step = problem.polygon.edge(problem.fingers[i].edge).length /
                        static_cast<double>(options.points_per_edge - 1);
    const double s0 = prototype[i];
    double down = 0, up = 0;  // points taken below and above s0
    while (s0 - (down + 1) * step >= limit.lo && qualifies(i, s0 - (down + 1) * step)) ++down;
    while (s0 + (up + 1) * step <= limit.hi && qualifies(i, s0 + (up + 1) * step)) ++up;
    box[i] = {s0 - down * step, s0 + up * step};
  }
  return box;
}

}  // namespace fcregions::bench
