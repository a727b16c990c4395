// The region ends a figure marks as held by a kinematic limit (figure.hpp).
// Geometry only: built with or without figures.
#include <algorithm>
#include <cmath>

#include "fcregions/figure.hpp"
#include "geometry/kinematics.hpp"
#include "base/tolerance.hpp"

namespace fcregions {
namespace {

bool near(double a, double b, double slack) { return std::abs(a - b) <= slack; }

const Region* region_of(const Result& result, std::size_t finger) {
  for (const Region& r : result.regions)
    if (r.finger == finger) return &r;
  return nullptr;
}

// The allowed set's boundaries that are not the edge's own ends.
std::vector<double> limit_boundaries(const Problem& problem, std::size_t finger, double slack) {
  const double length = problem.polygon.edge(problem.fingers[finger].edge).length;
  std::vector<double> out;
  for (const Interval& piece : problem.allowed_pieces(finger))
    for (double b : {piece.lo, piece.hi})
      if (!near(b, 0.0, slack) && !near(b, length, slack)) out.push_back(b);
  return out;
}

void add(std::vector<FixedEnd>& out, const FixedEnd& f) {
  const bool known = std::any_of(out.begin(), out.end(), [&](const FixedEnd& g) {
    return g.finger == f.finger && g.s == f.s && g.by == f.by;
  });
  if (!known) out.push_back(f);
}

// The ends of `r` at the position s of an active grasp.
void add_grasp_end(std::vector<FixedEnd>& out, const Region& r, double s, double slack) {
  for (double end : {r.s.lo, r.s.hi})
    if (near(s, end, slack)) add(out, {r.finger, end, FixedBy::distance});
}

// A maximum is attained at corner pairs (docs/kinematics.md section 3):
// every corner pair at the maximum, ties included (aligned regions on
// parallel edges have two).
void add_max_ends(std::vector<FixedEnd>& out, const Edge& ei, const Region& ri, const Edge& ej, const Region& rj,
                  double max, double slack) {
  for (double si : {ri.s.lo, ri.s.hi})
    for (double sj : {rj.s.lo, rj.s.hi})
      if (near(kinematics::distance(ei, si, ej, sj), max, slack)) {
        add(out, {ri.finger, si, FixedBy::distance});
        add(out, {rj.finger, sj, FixedBy::distance});
      }
}

// A minimum is attained on a side of the box, an end of one region against
// the other region (section 3): every end whose distance to the other
// region is the minimum, and the other region's end where that distance is
// attained, if it is one.
void add_min_ends(std::vector<FixedEnd>& out, const Edge& ei, const Region& ri, const Edge& ej, const Region& rj,
                  double min, double slack) {
  for (double si : {ri.s.lo, ri.s.hi}) {
    const kinematics::Extreme e = kinematics::min_distance(ei, Interval{si, si}, ej, rj.s);
    if (!near(e.distance, min, slack)) continue;
    add(out, {ri.finger, si, FixedBy::distance});
    add_grasp_end(out, rj, e.grasp.s_j, slack);
  }
}

}  // namespace

std::vector<FixedEnd> fixed_ends(const Problem& problem, const Result& result) {
  const double slack = tol::kConstraint * problem.length_scale();
  std::vector<FixedEnd> out;
  for (const Region& r : result.regions) {
    if (r.finger >= problem.fingers.size()) continue;
    for (double b : limit_boundaries(problem, r.finger, slack))
      for (double end : {r.s.lo, r.s.hi})
        if (near(end, b, slack)) add(out, {r.finger, end, FixedBy::allowed_set});
  }
  for (const DistanceLimit& limit : problem.distances) {
    const Region* ri = region_of(result, limit.i);
    const Region* rj = region_of(result, limit.j);
    if (!ri || !rj) continue;
    const Edge& ei = problem.polygon.edge(problem.fingers[limit.i].edge);
    const Edge& ej = problem.polygon.edge(problem.fingers[limit.j].edge);
    if (limit.max) add_max_ends(out, ei, *ri, ej, *rj, *limit.max, slack);
    if (limit.min && *limit.min > slack) {  // a minimum of 0 fixes nothing
      add_min_ends(out, ei, *ri, ej, *rj, *limit.min, slack);
      add_min_ends(out, ej, *rj, ei, *ri, *limit.min, slack);
    }
  }
  return out;
}

}  // namespace fcregions
