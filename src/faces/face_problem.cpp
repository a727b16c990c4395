#include "faces/face_problem.hpp"

#include <algorithm>

namespace fcregions {

std::vector<Face> faces_of(const Problem& problem) {
  std::vector<Face> out;
  for (const Finger& f : problem.fingers) out.push_back(face_of(problem.polygon, f));
  return out;
}

std::optional<Problem> edge_problem(const Problem& problem, const std::vector<Face>& faces,
                                    const std::vector<std::size_t>& choice) {
  Problem p = problem;
  for (std::size_t i = 0; i < p.fingers.size(); ++i) {
    Finger& f = p.fingers[i];
    const std::size_t k = choice[i];
    f.edge = faces[i].edges[k];
    f.face_last = std::nullopt;
    if (!f.reach) continue;
    const double start = faces[i].starts[k], length = p.polygon.edge(f.edge).length;
    const Interval local{std::clamp(f.reach->lo - start, 0.0, length), std::clamp(f.reach->hi - start, 0.0, length)};
    if (!(local.lo < local.hi)) return std::nullopt;
    if (local.lo == 0.0 && local.hi == length)
      f.reach = std::nullopt;  // the whole edge: as an edge finger without a reach
    else
      f.reach = local;
  }
  return p;
}

double combination_count(const std::vector<std::size_t>& sizes) {
  double n = 1;
  for (std::size_t s : sizes) n *= static_cast<double>(s);
  return n;
}

}  // namespace fcregions
