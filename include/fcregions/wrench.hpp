#pragma once
// Wrenches of point contacts (paper section 2).
//
// A frictionless finger pushes along its edge's inward normal n (primitive
// `n`). With Coulomb friction mu > 0 it pushes anywhere in the friction cone,
// spanned by two primitive forces at +-phi = +-atan(mu) from the normal: `l`
// turned counter-clockwise (theta + phi) and `r` turned clockwise
// (theta - phi). Forces are unit vectors. The torque about the centre of mass
// c of a force f applied at p is (p - c) x f (counter-clockwise positive). On
// edge k the contact is p(s) = v_k + s * d_k, so the torque is affine in the
// arc length:
//   tau(s) = tau0 + kappa * s,  tau0 = (v_k - c) x f,  kappa = d_k x f,
// and both primitives of one finger share the finger's s, which is eq. (7).
//
// Computed without atan, so that nothing cancels at any friction: with
// cos phi = 1 / hypot(1, mu) and sin phi = mu / hypot(1, mu), and n = o J d
// (J the turn by +90 degrees, o the polygon's orientation, so J n = -o d),
//   f_l = cos phi n - o sin phi d,   f_r = cos phi n + o sin phi d,
//   kappa = d x f = cos phi (d x n) = o cos phi   (d x d = 0, d x J d = 1),
//   tau0 = cos phi (arm x n) -+ o sin phi (arm x d),  arm = v_k - c.
// kappa is set to o cos phi exactly rather than computed as a cross product:
// at large mu, d x f would be the difference of two products of order one
// and lose cos phi entirely (docs/theory.md section 3).
//
// Each primitive also keeps its cone edge unnormalised: g = hypot(1, mu) f
// = n -+ o mu d, with the torque g0 = (arm x n) -+ o mu (arm x d) at s = 0 and
// d g0 / d s = o. These skip the rounding of cos phi, so on a polygon with
// axis-parallel edges and dyadic data (friction 0.5, integer vertices) they
// are exact; the pair LP reads its rows from them (dependent_sets.hpp).

#include <string>
#include <vector>

#include "fcregions/problem.hpp"

namespace fcregions {

enum class PrimitiveKind { normal, left, right };

struct Primitive {
  std::size_t finger = 0;
  PrimitiveKind kind = PrimitiveKind::normal;
  Vec2 force;         // unit vector
  double tau0 = 0.0;  // torque at s = 0
  double kappa = 0.0; // d tau / d s
  Vec2 cone_edge;          // g = |g| force, |g| = cone_length = hypot(1, mu)
  double cone_length = 1.0;
  double cone_tau0 = 0.0;  // g's torque at s = 0; it rises by o per unit of s

  double torque(double s) const { return tau0 + kappa * s; }  // the wrench at s is (force, torque(s))
};

// "2n", "3l", "3r": finger index and primitive kind, as the CLI prints them.
std::string label(const Primitive& p);

struct GraspModel {
  std::size_t finger_count = 0;
  std::vector<Primitive> primitives;  // grouped by finger, in finger order
  double length_scale = 1.0;          // Problem::length_scale()
  int orientation = 1;                // of the polygon
};

GraspModel build_grasp_model(const Problem& problem);

}  // namespace fcregions
