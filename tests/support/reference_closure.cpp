#include "support/reference_closure.hpp"

#include <Eigen/Dense>
#include <algorithm>

namespace fcregions::test {

double reference_margin(const std::vector<Eigen::Vector3d>& w) {
  if (w.size() < 3) return 0.0;
  Eigen::MatrixXd m(3, w.size());
  for (std::size_t j = 0; j < w.size(); ++j) m.col(j) = w[j];
  if (Eigen::JacobiSVD<Eigen::MatrixXd>(m).singularValues()(2) < 1e-12) return 0.0;
  double margin = 1e300;
  for (std::size_t a = 0; a < w.size(); ++a)
    for (std::size_t b = a + 1; b < w.size(); ++b) {
      Eigen::Vector3d n = w[a].cross(w[b]);
      if (n.norm() < 1e-12) continue;  // (nearly) parallel: other pairs span their planes
      n.normalize();
      double most = 0, least = 0;
      for (const Eigen::Vector3d& x : w) {
        most = std::max(most, n.dot(x));
        least = std::min(least, n.dot(x));
      }
      margin = std::min(margin, std::min(most, -least));
    }
  return margin;
}

}  // namespace fcregions::test
