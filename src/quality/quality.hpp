#pragma once
// The Ferrari-Canny quality epsilon of a grasp and its exact worst case over
// a box of contact positions (definitions and proofs in docs/quality.md).
//
// The primitive wrenches of a grasp are w_j = (f_j, tau_j / rho): the unit
// primitive forces of problem.hpp and their torques about the centre of mass
// divided by the torque scale rho (torque_scale()). With the support function
// h(u) = max_j u . w_j over unit vectors u of R^3, the quality is
//   epsilon = max(0, min_u h(u)),
// the radius of the largest ball about the origin inside the convex hull of
// the w_j: positive exactly for FC grasps, 0 for every other grasp (critical
// or not FC). Scaling the polygon and the centre of mass by s scales tau and
// the default rho alike, so epsilon is dimensionless and unchanged (an
// explicit torque_scale must be scaled with the problem for that).
//
// Over a box of contact positions, with A = ClosureModel::low_corner and
// B = ClosureModel::high_corner (the corners where every T_v is smallest and
// largest), the worst quality is (docs/quality.md, Theorem 2)
//   min over the box of epsilon = max(0, min(eps_up(A), eps_down(B))),
// eps_up(A) the minimum of h_A over the closed hemisphere u_tau >= 0 and
// eps_down(B) that of h_B over u_tau <= 0: two corners decide it, as they
// decide force closure.
//
// Cost: O(P^2) time and O(P) memory for P primitive wrenches (P <= 2N): the
// wrenches lie on the unit cylinder (unit forces), so the facets of their
// hull facing a hemisphere are a triangulation of the polygon of force
// directions, wrapped in O(P^2) orientation tests at worst, and each
// facet's plane is tested against the P wrenches. Where rounding bends the
// wrap (a facet's plane not supporting the wrenches), the candidates are
// every plane through three wrenches, C(P, 3) planes each tested against
// the P wrenches: O(P^4). Either way the planes are tested as the full scan
// tests them, so coplanar, collinear and duplicate wrenches (frictionless
// fingers, parallel edges, fingers sharing an edge) need no special case.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"

namespace fcregions {

class ClosureModel;

// The torque scale rho: the problem's torque_scale, else its length scale
// (the largest distance from the centre of mass to a vertex).
double torque_scale(const Problem& problem);


// epsilon of one grasp, and a unit u attaining it (in wrench coordinates
// (f_x, f_y, tau / rho)). For a grasp that is not FC, epsilon is 0 and u is a
// direction in which no primitive wrench has a positive component
// (h(u) <= 0, up to tol::kHullPlane): the grasp cannot resist a disturbance
// along -u.
// (GraspQuality is in result.hpp.)
GraspQuality grasp_quality(const GraspModel& model, double rho, const std::vector<double>& t);

// The worst epsilon over every grasp of the closed box (one interval per
// finger), the corner grasp that attains it (A when the up hemisphere binds,
// else B) and u; 0 when some grasp of the box is not FC.
// (BoxQuality is in result.hpp.)
BoxQuality box_quality(const ClosureModel& closure, double rho, const std::vector<Interval>& box);

// The problem's quality threshold q (0: none).
inline double min_quality(const Problem& problem) { return problem.min_quality.value_or(0.0); }

// ---------------------------------------------------------------------------
// The support function of a grasp's wrenches, minimised over a hemisphere of
// directions: the computation behind grasp_quality and box_quality.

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
// Where the candidate planes come from: the triples of the hull's facets
// in the hemisphere (hull_surface.hpp; the full scan's answer, from O(P^2)
// work), or every triple of wrenches (the O(P^4) scan itself, which the
// facets fall back on when rounding bends their wrap, and the tests'
// reference); `fastest`: the facets from 10 wrenches on, below that the
// scan (its C(9, 3) = 84 planes cost about as much as sorting the forces
// by angle and wrapping them).
enum class PlaneSource { fastest, facets, every_triple };
Support min_support(const std::vector<Eigen::Vector3d>& wrenches, Hemisphere hemisphere,
                    PlaneSource source = PlaneSource::fastest);

// Whether no candidate plane of min_support (through three wrenches,
// supporting them all, its normal in the hemisphere) is below q: then
// min_support(wrenches, hemisphere).value >= q iff
// equator_support(wrenches).value >= q, which is the same for every grasp
// on the same edges and so decided once. Only the planes below q are
// tested, and the first that supports ends it: the threshold searches'
// predicate, far cheaper than the minimum itself.
bool planes_reach(const std::vector<Eigen::Vector3d>& wrenches, Hemisphere hemisphere, double q,
                  PlaneSource source = PlaneSource::fastest);

// The first candidate plane of planes_reach below q that supports the
// wrenches (its offset and normal), none when planes_reach holds: a
// direction of the hemisphere along which every wrench is within
// tol::kHullPlane * max_j |w_j| of an offset below q.
std::optional<Support> plane_below(const std::vector<Eigen::Vector3d>& wrenches, Hemisphere hemisphere, double q,
                                   PlaneSource source = PlaneSource::fastest);

// min of h over the equator u_tau = 0: the force-only support, cos(G / 2)
// with G the widest angular gap between consecutive force directions (the
// distance from the origin to the nearest edge of the hull of the forces
// when G < pi); the same for every grasp on the same edges.
Support equator_support(const std::vector<Eigen::Vector3d>& wrenches);

}  // namespace fcregions
