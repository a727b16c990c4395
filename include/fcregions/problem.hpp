#pragma once
// The problem (docs/formats.md): a polygon, its centre of mass, friction, and the
// fingers with their kinematic limits. Validated on load and by solve()
// (validate()); the rest of the library trusts a Problem it is given.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "fcregions/geometry.hpp"

namespace fcregions {


// The workspace of a finger: the contact lies at a distance in
// [inner_radius, radius] from `center` (an annulus: a two-link finger based
// at `center`, docs/kinematics.md; a disk when inner_radius = 0).
struct Disk {
  Vec2 center = Vec2::Zero();
  double radius = 0.0;
  double inner_radius = 0.0;
};

// A limit on the distance between the contact points of two fingers
// (`distances` in the problem file): for every grasp in the regions,
// min <= |p_i - p_j| <= max. At least one bound is given.
struct DistanceLimit {
  std::size_t i = 0, j = 0;
  std::optional<double> min, max;
};

struct Finger {
  std::size_t edge = 0;             // the edge, or the first edge of the face
  std::optional<Interval> reach;    // kinematic limit on the edge (on a face: an arc-length interval), clipped onto it
  std::optional<Disk> workspace;    // the contact must lie in this disk or annulus
  std::optional<double> friction;   // overrides Problem::friction
  // A finger on a face (docs/formats.md, "Faces"): the consecutive edges
  // edge, edge + 1, ..., face_last (indices mod n), its coordinate the arc
  // length from vertex `edge`. Absent: the edge alone (a face of one edge is
  // read as that edge, so it never carries one).
  std::optional<std::size_t> face_last;
};

struct Problem {
  std::string name;
  Polygon polygon;
  Vec2 center_of_mass;
  double friction = 0.0;
  std::vector<Finger> fingers;
  double min_gap = 0.0;
  // The torque scale rho of the grasp quality (docs/quality.md); default
  // length_scale().
  std::optional<double> torque_scale;
  // The threshold q on the Ferrari-Canny quality of every grasp in the
  // regions (docs/quality.md, section 7); absent or 0: force closure only.
  std::optional<double> min_quality = std::nullopt;
  std::vector<DistanceLimit> distances = {};
  // The problem file's `meta` value, the user's own data, as JSON text:
  // never read by the library, written back wherever the problem is
  // (problem_text, an SQLite library's object).
  std::optional<std::string> meta = std::nullopt;

  // Whether some finger is on a face of more than one edge (Finger::face_last):
  // solve() then runs the face driver (docs/theory.md, "Regions on faces").
  bool has_faces() const;

  double friction_of(std::size_t finger) const {
    return fingers[finger].friction.value_or(friction);
  }
  // Where finger i may touch its edge: the edge, cut by `reach` and by the
  // workspace disk. Nothing when the disk misses the (reach of the) edge.
  // An annulus's hole is not removed: allowed_pieces removes it.
  std::optional<Interval> allowed(std::size_t finger) const;
  // The allowed set itself: the edge cut by `reach` and by the workspace
  // disk or annulus, at most two disjoint intervals in increasing order
  // (kinematics::annulus_pieces), none when the workspace misses.
  std::vector<Interval> allowed_pieces(std::size_t finger) const;
  // Largest distance from the centre of mass to a vertex: the scale of every
  // length tolerance (the library's tolerances: src/base/tolerance.hpp).
  double length_scale() const;
};

// Vertices a problem may have: the simplicity check costs n^2 / 2 segment
// tests, about a second at this size.
inline constexpr std::size_t kMaxVertices = 20000;

// Largest friction coefficient accepted (`friction`, `fingers[i].friction`).
// Physical coefficients are below about 10, and a friction cone of
// mu = 1e4 is within 1e-4 rad of the half-plane it tends to, so nothing
// real is lost. Above it the problem is ill-conditioned: torques move with
// arc length at the rate cos(phi) = 1 / hypot(1, mu), so lengths computed
// from torques lose digits as mu grows, GLPK starts to cycle on box LPs
// from mu = 1e5, and the two edges of a cone are 2 / mu from antiparallel,
// so from mu = 2 / tol::kAngle = 2e12 they count as antiparallel and no
// grasp is FC. Measured with every method: the shipped square-friction
// problems reach their mu -> infinity limit, certified, up to mu = 1e12
// (but for the heuristic on the min-gap square, not optimal at any mu);
// 1800 random problems at mu = 1e4 and 900 at 1e5 gave no uncertified
// answer, while at 1e6 one in 900 did (a global region 1e-6 L outside its
// allowed interval). 1e4 keeps a factor of 100 below that first failure.
inline constexpr double kMaxFriction = 1e4;

// Checks every value of a problem, for problems built in code as for files
// (the loaders call it): the polygon (at most kMaxVertices finite
// vertices; Polygon is simple by construction), a finite centre of mass at a finite distance from it,
// friction in [0, kMaxFriction], at least one finger, each on an existing
// edge with its reach inside that edge (0 <= a < b <= length), or on a face
// of existing edges that neither holds every edge nor turns by more than
// 180 degrees (model/face.hpp) with its reach inside the face, and its
// workspace finite with 0 <= inner_radius <= radius, min_gap >= 0, the
// distance limits on two distinct existing fingers with finite bounds
// 0 <= min <= max (at least one given), torque_scale, when given,
// positive and finite, min_quality, when given, finite and >= 0, and meta,
// when given, JSON text. Throws InputError naming the
// field as the file would ("fingers[2].edge"), with the loader's message.
// solve() calls it.
void validate(const Problem& problem);

// Reads and validates a problem file (docs/formats.md). Its name, when the
// file has no "name", is the file's name without directory and extension. A
// reach that leaves its edge by no more than tol::kClip of the edge's length
// (rounding in the file) is cut onto it. Throws InputError naming the field,
// and with an empty field for a file that cannot be read or is not JSON.
Problem load_problem(const std::string& path);
// The same from the file's text; `default_name` is used when it has no "name".
Problem parse_problem_text(const std::string& text, const std::string& default_name);

// The problem as a problem file's text (2-space indented JSON), which
// load_problem reads back (for reproducing failing random cases and for
// writing generated problems).
std::string problem_text(const Problem& p);

// ---------------------------------------------------------------------------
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


// A direction u = (u_x, u_y, u_tau) of wrench space.
using WrenchDirection = std::array<double, 3>;

}  // namespace fcregions
