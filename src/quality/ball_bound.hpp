#pragma once
// A bound on the boxes of a branch-and-bound node over low corners from one
// point of the q-ball on each hemisphere (docs/quality.md section 7.6).
// c_up(A) >= q puts every point y of the ball of radius q into the hull of
// the primitive wrenches at A extended down the torque axis, so some
// dependent set of the forces shifted by y_f (a triangle of forces around
// y_f, weights lambda) has sum lambda_j tau_j(A) >= y_tau; each wrench's
// torque is affine in its finger's coordinate, so that is a linear
// condition on A with coefficients >= 0 (a cut), and one of the cuts of y
// holds. Likewise c_down(B) >= q puts a point y' of the lower half into the
// hull extended up, and one of its cuts (sum lambda_j tau_j(B) <= y'_tau)
// holds. The longest box of the node under one cut of each is a small
// linear program, solved exactly below; the largest over the pairs of cuts
// bounds every box of the node that keeps q. Where the ball touches the
// hull near a facet, the cut of that facet is the facet's condition to
// first order, so the bound is tight to second order in the node's width
// (the corner bound of threshold_exact.cpp only to first). Internal: the
// exact threshold stage (pipeline/threshold_exact.hpp) stands on it.

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "quality/quality_frame.hpp"

namespace fcregions {

// sum_k coef[k] x[finger[k]] >= rhs (a low corner's cut) or <= rhs (a high
// corner's), coef >= 0; at most three fingers (a triangle of forces).
struct BallCut {
  std::array<std::size_t, 3> finger{};
  std::array<double, 3> coef{};
  std::size_t terms = 0;
  double rhs = 0.0;
  double length = 0.0;  // the longest box of the node that this cut alone allows
  // The coefficient of finger i (0 when the cut does not hold it).
  double of(std::size_t i) const;
};

// The longest z in [0, zmax] for which some low corner A with p <= A <= q
// and A + z <= hi (every coordinate) has up's sum >= up.rhs and down's sum
// at A + z <= down.rhs; either cut may be absent (nullptr). -1 when none,
// not even z = 0. Exact up to rounding, and never below the optimum by
// more than rounding: every step is an upper bound on it (section 7.6).
double longest_under_cuts(const BallCut* up, const BallCut* down, const std::vector<double>& p,
                          const std::vector<double>& q, const std::vector<double>& hi, double zmax);

struct BallBoundResult {
  double length;                // the bound; zmax when it bounds nothing shorter
  std::vector<bool> deciding;   // the fingers of the pair of cuts that attains it
};

class BallBound {
 public:
  explicit BallBound(const QualityFrame& frame);

  // The bound on the boxes [A, A + z] of the node p <= A <= q within the
  // frame's intervals, z <= zmax, that keep q, from the ball points at the
  // unit directions `up` (u_tau >= 0) and `down` (u_tau <= 0): the
  // hemisphere minima's directions at the node's corners, where the ball
  // touches the hull nearest.
  BallBoundResult bound(const std::vector<double>& p, const std::vector<double>& q, double zmax,
                        const Eigen::Vector3d& up, const Eigen::Vector3d& down) const;

  // The cuts of the ball point y: one for each triangle of primitive
  // forces that holds y_f (section 7.6); `low` for the low corner's.
  std::vector<BallCut> cuts(const Eigen::Vector3d& y, bool low) const;

 private:
  const QualityFrame& frame_;
  std::vector<Eigen::Vector2d> force_;  // each primitive's force
  std::vector<double> torque0_;         // its torque component at frame coordinate 0
  std::vector<double> rate_;            // its torque's rate per unit of its finger's coordinate
  std::vector<std::size_t> finger_;     // its finger
  // The largest torque any primitive has within the frame's intervals:
  // what an error of a weight moves a cut's sum by, at most, per unit.
  double torque_ = 0.0;
};

}  // namespace fcregions
