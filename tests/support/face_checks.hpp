#pragma once
// Independent checks of regions on faces (tests/test_faces.cpp,
// tests/test_library_faces.cpp): a face walked edge by edge, the closed
// pieces of a region enumerated here (not by model/face's code), every
// combination of pieces certified by the LP certificate, and sampled grasps
// tested by the reference test (support/reference_closure.hpp).

#include <Eigen/Dense>
#include <utility>
#include <vector>

#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"
#include "support/random_problems.hpp"

namespace fcregions::test {

// A finger's face walked edge by edge: its edges and the arc length at
// which each begins.
struct Walk {
  std::vector<std::size_t> edges;
  std::vector<double> starts;
  double length = 0.0;
};
Walk walk(const Problem& p, std::size_t i);

// The closed pieces of the open region (lo, hi): every edge whose open span
// meets it, with the part of [lo, hi] on it in the edge's arc length.
std::vector<std::pair<std::size_t, Interval>> pieces_of(const Problem& p, const Walk& w, Interval s);

// The problem with every finger on the given edge, no reach.
Problem on_edges(const Problem& p, const std::vector<std::size_t>& edges);

// Every combination of the regions' pieces is an independent box by the LP
// certificate (REQUIREd); returns the number of combinations.
std::size_t require_every_combination_certified(const Problem& p, const std::vector<Region>& regions);

// `count` grasps drawn uniformly from the open regions are FC by the
// reference test (REQUIREd). Every finger has the problem's friction.
void require_sampled_grasps_fc(Rng& rng, const Problem& p, const std::vector<Region>& regions, int count);

}  // namespace fcregions::test
