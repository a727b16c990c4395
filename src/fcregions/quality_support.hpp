#pragma once
// The support function of a grasp's wrenches, minimised over a hemisphere of
// directions: the computation behind grasp_quality and box_quality
// (quality.hpp; docs/quality.md).

#include <Eigen/Core>
#include <vector>

#include "fcregions/quality.hpp"

namespace fcregions {

// The grasp's primitive wrenches (f_x, f_y, tau / rho), finger i at t[i].
std::vector<Eigen::Vector3d> quality_wrenches(const GraspModel& model, double rho, const std::vector<double>& t);

// Where u may point: every direction, or one closed hemisphere of the
// torque axis.
enum class Hemisphere { whole, up, down };  // up: u_tau >= 0, down: u_tau <= 0

// min of h(u) = max_j u . w_j over unit u in the hemisphere, and a u
// attaining it. Exact (to the rounding of a few planes) when positive;
// otherwise `value` is <= 0 (not the signed distance from the origin to the
// hull) and h(direction) <= value + tol::kHullPlane * max_j |w_j|.
struct Support {
  double value = 0.0;
  Eigen::Vector3d direction = Eigen::Vector3d::Zero();
};
Support min_support(const std::vector<Eigen::Vector3d>& wrenches, Hemisphere hemisphere);

// min of h over the equator u_tau = 0: the force-only support, cos(G / 2)
// with G the widest angular gap between consecutive force directions (the
// distance from the origin to the nearest edge of the hull of the forces
// when G < pi); the same for every grasp on the same edges.
Support equator_support(const std::vector<Eigen::Vector3d>& wrenches);

}  // namespace fcregions
