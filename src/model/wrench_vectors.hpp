#pragma once
// Wrenches as Eigen vectors (f_x, f_y, tau), where the library computes with
// them (the quality, the tests' independent hulls): the public types
// (problem.hpp, quality.hpp) hold plain numbers.

#include <Eigen/Core>
#include <vector>

#include "fcregions/problem.hpp"

namespace fcregions {

inline Eigen::Vector3d wrench(const Primitive& p, double s) { return {p.force.x(), p.force.y(), p.torque(s)}; }

// The primitive wrenches of the grasp with finger i at arc length s[i].
std::vector<Eigen::Vector3d> wrenches(const GraspModel& model, const std::vector<double>& s);

inline Eigen::Vector3d to_eigen(const WrenchDirection& u) { return {u[0], u[1], u[2]}; }
inline WrenchDirection to_direction(const Eigen::Vector3d& u) { return {u.x(), u.y(), u.z()}; }

}  // namespace fcregions
