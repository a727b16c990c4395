#pragma once
// The search-zone method of Roa and Suárez for independent contact regions,
// as icrcpp (Krug et al.) implements it, on polygons. Written from its
// description; what users of that library would get on our instances.
//
// From a force-closure prototype grasp: the convex hull of its primitive
// wrenches (tests/support/wrench_hull.hpp) contains a ball about the origin of radius r,
// its quality. Each facet's plane, moved parallel to itself to touch the
// ball of radius rho = quality_fraction * r, bounds a half-space beyond it;
// a vertex of the hull (a primitive wrench of some finger) has one
// "primitive search zone", the intersection of the half-spaces of the facets
// around it, and a finger's search zone is the set of its vertices' zones.
// A contact point qualifies for a finger when each of the finger's primitive
// zones holds at least one primitive wrench of the point: any grasp of
// qualifying points then has a hull containing the ball of radius rho, so it
// is FC (the condition is sufficient, not necessary). Each finger's region
// grows outwards along its edge from the prototype's contact, over points
// spaced edge / (points_per_edge - 1) apart, while the points qualify
// (icrcpp's breadth-first search over mesh vertices, here a line), and
// stops at its allowed interval and, for fingers sharing an edge, half-way
// between their prototype contacts less half of min_gap.
//
// Regions are the spans of the qualifying points: the points themselves are
// certified by the argument above, the segments between them are not (the
// benchmark asks certify_box).

#include <optional>
#include <vector>

#include "fcregions/problem.hpp"

namespace fcregions::bench {

// quality_fraction 0.01: the global method guarantees force closure and no
// more, so the baseline keeps almost none of the prototype's quality; the
// regions are then within one point of the limit rho -> 0 on the benchmark
// instances (0.001 gains at most one point per finger, 0.1 loses 3-10 %).
struct SearchZoneOptions {
  double quality_fraction = 0.01;
  std::size_t points_per_edge = 101;
};

// Whether fingers sharing an edge are at least min_gap apart in `grasp`.
bool respects_min_gap(const Problem& problem, const std::vector<double>& grasp);

// The regions grown from `prototype` (finger i at arc length prototype[i]);
// nothing when the prototype is not FC by the hull test or breaks min_gap.
std::optional<std::vector<Interval>> search_zone_regions(const Problem& problem, const GraspModel& model,
                                                         const std::vector<double>& prototype,
                                                         const SearchZoneOptions& options);

}  // namespace fcregions::bench
