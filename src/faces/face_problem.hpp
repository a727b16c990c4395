#pragma once
// A problem on faces seen one edge per finger: the edge problems that the
// face driver solves and that the piece certificate checks (docs/theory.md,
// "Regions on faces").

#include <cstddef>
#include <optional>
#include <vector>

#include "fcregions/problem.hpp"
#include "model/face.hpp"

namespace fcregions {

// Every finger's face, in finger order (a face of one edge for an edge finger).
std::vector<Face> faces_of(const Problem& problem);

// The edge problem of one choice of an edge per finger (`choice[i]` indexes
// faces[i].edges): finger i on that edge, its face's reach mapped into the
// edge's arc length (dropped where the edge lies wholly inside it), its
// workspace and friction kept; the problem's other fields unchanged.
// Nothing when a finger's reach meets its chosen edge in less than an interval.
std::optional<Problem> edge_problem(const Problem& problem, const std::vector<Face>& faces,
                                    const std::vector<std::size_t>& choice);

// Visits every combination of one index per list, lists[i] having sizes[i]
// entries, the last index running fastest; stops when `visit` returns false.
// Returns whether every combination was visited.
template <class Visit>
bool for_each_combination(const std::vector<std::size_t>& sizes, Visit visit) {
  for (std::size_t s : sizes)
    if (s == 0) return true;
  std::vector<std::size_t> at(sizes.size(), 0);
  while (true) {
    if (!visit(at)) return false;
    std::size_t i = at.size();
    while (i > 0 && ++at[i - 1] == sizes[i - 1]) at[--i] = 0;
    if (i == 0) return true;
  }
}

// The product of the sizes, as a double (it can overflow an integer).
double combination_count(const std::vector<std::size_t>& sizes);

}  // namespace fcregions
