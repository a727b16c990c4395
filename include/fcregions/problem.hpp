#pragma once
// The problem (docs/formats.md): a polygon, its centre of mass, friction, and the
// fingers with their kinematic limits. Validated on load and by solve()
// (validate()); the rest of the library trusts a Problem it is given.

#include <optional>
#include <string>
#include <vector>

#include "fcregions/polygon.hpp"

namespace fcregions {

// A closed interval of arc length on an edge.
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
  double length() const { return hi - lo; }
};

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
  std::size_t edge = 0;
  std::optional<Interval> reach;    // kinematic limit on the edge, clipped onto it
  std::optional<Disk> workspace;    // the contact must lie in this disk or annulus
  std::optional<double> friction;   // overrides Problem::friction
};

struct Problem {
  std::string name;
  Polygon polygon;
  Vec2 center_of_mass;
  double friction = 0.0;
  std::vector<Finger> fingers;
  double min_gap = 0.0;
  // The torque scale rho of the grasp quality (quality.hpp); default
  // length_scale().
  std::optional<double> torque_scale;
  // The threshold q on the Ferrari-Canny quality of every grasp in the
  // regions (docs/quality.md, section 7); absent or 0: force closure only.
  std::optional<double> min_quality = std::nullopt;
  std::vector<DistanceLimit> distances = {};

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
  // length tolerance (see tolerance.hpp).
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
// edge with its reach inside that edge (0 <= a < b <= length) and its
// workspace finite with 0 <= inner_radius <= radius, min_gap >= 0, the
// distance limits on two distinct existing fingers with finite bounds
// 0 <= min <= max (at least one given), torque_scale, when given,
// positive and finite, and min_quality, when given, finite and >= 0. Throws InputError naming the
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

}  // namespace fcregions
