#include "support/wrench_hull.hpp"

#include <cstdio>
#include <limits>

extern "C" {
#include <libqhull_r/libqhull_r.h>
}

#include "base/tolerance.hpp"
#include "model/wrench_vectors.hpp"

namespace fcregions::test {
namespace {

// Runs qhull on the wrenches and hands every facet to `visit`; false when
// qhull fails (flat input). qhull's messages go to /dev/null: a flat hull
// is an answer here, not an error.
template <typename Visit>
bool for_each_facet(const std::vector<Eigen::Vector3d>& wrenches, Visit visit) {
  if (wrenches.size() < 4) return false;  // cannot span R^3 (qhull would say the same, louder)
  static FILE* const quiet = std::fopen("/dev/null", "w");
  std::vector<coordT> points;
  points.reserve(3 * wrenches.size());
  for (const Eigen::Vector3d& w : wrenches) points.insert(points.end(), {w.x(), w.y(), w.z()});
  char options[] = "qhull Qt";
  qhT qh_qh;
  qhT* qh = &qh_qh;
  qh_zero(qh, quiet);
  const int code =
      qh_new_qhull(qh, 3, static_cast<int>(wrenches.size()), points.data(), False, options, nullptr, quiet);
  if (code == 0) {
    facetT* facet;
    FORALLfacets visit(qh, facet);
  }
  qh_freeqhull(qh, !qh_ALL);
  int long_blocks, long_bytes;
  qh_memfreeshort(qh, &long_blocks, &long_bytes);
  return code == 0;
}

}  // namespace

std::vector<Eigen::Vector3d> scaled_wrenches(const GraspModel& model, const std::vector<double>& t) {
  std::vector<Eigen::Vector3d> w = wrenches(model, t);
  for (Eigen::Vector3d& x : w) x.z() /= model.length_scale;
  return w;
}

std::optional<std::vector<HullFacet>> wrench_hull(const std::vector<Eigen::Vector3d>& wrenches) {
  std::vector<HullFacet> facets;
  const bool ok = for_each_facet(wrenches, [&](qhT* qh, facetT* f) {
    HullFacet h{{f->normal[0], f->normal[1], f->normal[2]}, f->offset, {}};
    vertexT *vertex, **vertexp;
    FOREACHvertex_(f->vertices) h.points.push_back(qh_pointid(qh, vertex->point));
    facets.push_back(std::move(h));
  });
  if (!ok) return std::nullopt;
  return facets;
}

double hull_quality(const std::vector<Eigen::Vector3d>& wrenches) {
  double quality = std::numeric_limits<double>::infinity();
  const bool ok = for_each_facet(wrenches, [&](qhT*, facetT* f) { quality = std::min(quality, -f->offset); });
  return ok ? quality : -std::numeric_limits<double>::infinity();
}

bool hull_force_closure(const GraspModel& model, const std::vector<double>& t) {
  return hull_quality(scaled_wrenches(model, t)) > tol::kMargin;
}

}  // namespace fcregions::test
