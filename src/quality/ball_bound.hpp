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
// hull on a facet, the cut of that facet is the facet's condition to first
// order: about an optimum where one facet binds on each side the bound is
// the optimum itself, where two meet on a side it exceeds it by a small
// slope times the node's width (the corner bound of threshold_exact.cpp by
// about its own slope). Internal: the exact threshold stage
// (pipeline/threshold_exact.hpp) stands on it.

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "quality/quality.hpp"
#include "quality/quality_frame.hpp"

namespace fcregions {

// sum_k coef[k] x[finger[k]] >= rhs (a low corner's cut) or <= rhs (a high
// corner's), every coef > 0; at most three fingers (a triangle of forces).
struct BallCut {
  std::array<std::size_t, 3> finger{};
  std::array<double, 3> coef{};
  std::size_t terms = 0;
  double rhs = 0.0;
  // The coefficient of finger i (0 when the cut does not hold it).
  double of(std::size_t i) const;
};

// The longest z in [0, zmax] for which some low corner A with p <= A <= q
// and A + z <= hi (every coordinate) has up's sum >= up.rhs and down's sum
// at A + z <= down.rhs; either cut may be absent (nullptr). -1 when none,
// not even z = 0. Exact up to rounding; every step of its search is an
// upper bound on it (section 7.6), so it is one however the search ends.
double longest_under_cuts(const BallCut* up, const BallCut* down, const std::vector<double>& p,
                          const std::vector<double>& q, const std::vector<double>& hi, double zmax);

// The cuts of a point of the sphere of radius q on each hemisphere: one of
// `low` holds at the low corner of every box of quality >= q, one of
// `high` at its high corner. Not `usable` when a direction was not a
// direction (zero or not finite): then they bound nothing.
struct BallCuts {
  bool usable = false;
  std::vector<BallCut> low, high;
};

struct BallBoundResult {
  double length;                // the bound; zmax when it bounds nothing shorter
  std::vector<bool> deciding;   // the fingers of the pair of cuts that attains it
};

class BallBound {
 public:
  explicit BallBound(const QualityFrame& frame);

  // The cuts of the points q up and q down of the sphere (up: a direction
  // with u_tau >= 0, down with u_tau <= 0, unit or not): where the ball is
  // nearest the hull, the hemisphere minima's directions, they are tightest.
  BallCuts cuts(const Eigen::Vector3d& up, const Eigen::Vector3d& down) const;
  // The cuts of the point y of the ball on one hemisphere's side (section
  // 7.6): one for each triangle of primitive forces that holds y_f.
  std::vector<BallCut> cuts_of(const Eigen::Vector3d& y, Hemisphere side) const;

  // The bound on the boxes [A, A + z] of the node p <= A <= q within the
  // frame's intervals, z <= zmax, that keep q: the longest box under one
  // low cut and one high cut, over every pair (zmax when not usable).
  BallBoundResult bound(const std::vector<double>& p, const std::vector<double>& q, double zmax,
                        const BallCuts& cuts) const;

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
