#pragma once
// Affine functions of the fingers' arc lengths: c0 + sum_i c_i t_i.
// Torques of primitive forces, and every combination of them (sigma and
// epsilon of the paper, T_v of docs/theory.md), are of this form.

#include <vector>

#include "fcregions/problem.hpp"

namespace fcregions {

struct AffineForm {
  double constant = 0.0;
  std::vector<double> coef;  // one per finger

  double at(const std::vector<double>& t) const {
    double v = constant;
    for (std::size_t i = 0; i < coef.size(); ++i) v += coef[i] * t[i];
    return v;
  }
  // Extremes over a box of arc lengths: each is reached at a corner, chosen
  // coefficient by coefficient.
  double min_over(const std::vector<Interval>& box) const {
    double v = constant;
    for (std::size_t i = 0; i < coef.size(); ++i) v += coef[i] * (coef[i] > 0 ? box[i].lo : box[i].hi);
    return v;
  }
  double max_over(const std::vector<Interval>& box) const {
    double v = constant;
    for (std::size_t i = 0; i < coef.size(); ++i) v += coef[i] * (coef[i] > 0 ? box[i].hi : box[i].lo);
    return v;
  }
};

// sign * f, for sign +1 or -1: the box LP takes a subspace's sigma and
// epsilon times the subspace's sign (subspaces/box_lp.hpp).
inline AffineForm times(int sign, AffineForm f) {
  f.constant *= sign;
  for (double& c : f.coef) c *= sign;
  return f;
}

}  // namespace fcregions
