#pragma once
// Independent checks of regions on faces (tests/test_faces.cpp,
// tests/test_library_faces.cpp): a face walked edge by edge, the closed
// pieces of a region enumerated here (not by model/face's code), every
// combination of pieces certified by the LP certificate, and sampled grasps
// tested by the reference test (support/reference_closure.hpp).

#include <Eigen/Dense>
#include <functional>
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

// A finger on the face of edges first..last, nothing else set.
Finger on_face(std::size_t first, std::size_t last);

// The fingers on the regular 256-gon inscribed in the unit circle (vertex k
// at angle 2 pi k / 256), centre of mass at its centre, mu 0.3.
Problem disk_problem(const std::vector<Finger>& fingers);

// Visits every combination of one piece (pieces_of) per finger of the box,
// as the pieces' edges and their parts in edge coordinates; stops when
// `visit` returns false. Returns the number of combinations visited.
std::size_t for_each_piece_combination(
    const Problem& p, const std::vector<Interval>& box,
    const std::function<bool(const std::vector<std::size_t>& edges, const std::vector<Interval>& local)>& visit);

// Every combination of the regions' pieces is an independent box by the LP
// certificate (REQUIREd); returns the number of combinations.
std::size_t require_every_combination_certified(const Problem& p, const std::vector<Region>& regions);

// The verdict of the enumeration above without REQUIREs: whether the LP
// certificate finds no grasp that is not FC on any combination, and the
// edges of the first combination where it does.
struct PiecesVerdict {
  bool independent = true;
  std::size_t combinations = 0;
  std::vector<std::size_t> failing_edges;
};
PiecesVerdict lp_on_every_combination(const Problem& p, const std::vector<Interval>& box);

// The least box quality (box_quality on each combination's edge problem)
// over every combination of the box's pieces.
double worst_combination_quality(const Problem& p, const std::vector<Interval>& box);

// The reference margin (support/reference_closure.hpp) of the grasp `s`
// (edge coordinates) with finger i on edges[i]: from the edges' geometry,
// independent of the grasp model. Positive iff FC.
double reference_margin_on_edges(const Problem& p, const std::vector<std::size_t>& edges, const std::vector<double>& s);

// `count` grasps drawn uniformly from the open regions are FC by the
// reference test (REQUIREd). Every finger has the problem's friction.
void require_sampled_grasps_fc(Rng& rng, const Problem& p, const std::vector<Region>& regions, int count);

}  // namespace fcregions::test
