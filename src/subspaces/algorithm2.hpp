#pragma once
// Proposition 3 and Algorithm 2 of the paper on one convex FC-subspace, as
// constructions in the object plane. Shared by the heuristic (default
// choices, heuristic.hpp) and by optimize (NLopt over the same choices,
// optimize.hpp); docs/methods.md has the derivation.
//
// Roles and sides. The subspace is {sign * sigma > 0, sign * epsilon < 0}
// with sigma = 0 when the lines of action of f_h, f_k, f_i are concurrent and
// epsilon = 0 when those of f_h, f_k, f_j are. Every coefficient of sigma and
// epsilon in the arc lengths has the sign -orientation (beta <= 0 and
// kappa = orientation * cos(phi)), so a box lies in the subspace's closure iff
// sigma's concurrency holds at one corner and epsilon's at the opposite one:
// Proposition 3. Condition 1 (sign = +1) puts sigma at the tau+ ends,
// condition 2 (sign = -1) at the tau- ends; in arc length, sigma pins the
// upper ends (larger s) of the fingers of f_h, f_k, f_i when
// side() = sign * orientation = +1, the lower ends otherwise, and epsilon
// pins the opposite ends of the fingers of f_h, f_k, f_j. The other ends are
// free: they reach the allowed interval (step 6).
//
// The steps, with the free choices that the paper leaves open:
//  1. the sigma-side ends of f_h and f_k: two arc lengths (`step1`). When two
//     of f_h, f_k, f_i belong to one finger (both its primitives, eq. 7), the
//     lines through that finger's one contact point meet there: X lies on its
//     edge and step 1 chooses that one arc length.
//  2. X, where the lines of action of f_h and f_k through the step-1 points
//     meet; f_i's line through X cuts the edge of f_i at its sigma-side end.
//  3. each sigma-side end must leave room inside the allowed interval.
//  4. the region where Y, the meeting point of the lines of f_h, f_k, f_j at
//     the epsilon-side ends, may lie: half-planes keeping each of f_h's and
//     f_k's epsilon-side ends between its sigma-side end and the allowed
//     limit (tau+ > tau-), and f_j's epsilon-side end before the sigma-side
//     limit of its finger (R_fc_j meets R_j; when f_i and f_j share a finger,
//     before f_i's end: eq. 7). A convex polygon; a segment of an edge when
//     two of f_h, f_k, f_j share a finger (Y is then their contact point).
//  5. Y (`step5`: its coordinates, or its arc length on that edge) projects
//     along f_h, f_k, f_j onto their edges: the epsilon-side ends.
//  6. the regions, cut to the allowed intervals; fingers sharing an edge are
//     then kept apart by min_gap (place_regions).
// Keeping f_h's and f_k's epsilon ends inside the allowed intervals loses
// nothing (moving one back towards its limit moves f_j's end outwards), and
// neither does choosing the step-1 points inside them.
//
// Plane coordinates. Every point of the plane that this class takes or
// returns (X, Y, the step-4 polygon, point_x, point_y) is in the frame of
// the centre of mass c scaled by the length scale L: y = (p - c) / L. Torques
// are taken about c already, and |v - c| <= L for every vertex v, so the
// construction works on numbers of order one wherever the object lies: in
// world coordinates 1e6 from the origin, the lines' constants lose ten
// digits to cancellation. Arc lengths stay in the problem's units.
// choices() gives points back in world coordinates, for figures.
//
// Degeneracies. The line of a force through y cuts its edge at
// s(y) = (y - start) . d - ((y - start) . n) tan(phi), n the inward normal,
// with tan(phi) = (f . d) / (f . n) and f . n = o * kappa, o the polygon's
// orientation and kappa the torque's slope of the grasp model (exact, never
// the cross product of two nearly parallel unit vectors). A point on the
// force's own edge (X or Y at a finger's contact point) is cut at its own
// arc length, without tan(phi), which would multiply the rounding of
// (y - start) . n. When a form that is used is not finite (kappa zero or
// subnormal), every run fails at step 2; when f_h and f_k are parallel
// (within tol::kAngle) X does not exist. No run returns a region with an
// end that is not finite.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "fcregions/problem.hpp"
#include "fcregions/result.hpp"
#include "subspaces/box_lp.hpp"
#include "subspaces/convex_polygon.hpp"
#include "subspaces/placement.hpp"
#include "subspaces/subspaces.hpp"

namespace fcregions {

// 1 when sign = +1 (sigma = 0 at the tau+ ends), 2 otherwise.
int proposition3_condition(const Subspace& s);
// What a result says about its subspace: the four forces as labels ("2n",
// "3l"), their range types, sign, condition and the type of the paper's
// Fig. 5 (a: two Limited ranges, b: one, c: a finger contributes both its
// primitives, both Infinite; d: a finger contributes both, one Limited;
// "four infinite": two antiparallel pairs, Fig. 2c).
SubspaceSummary subspace_details(const GraspModel& model, const Subspace& s);

class Algorithm2 {
 public:
  Algorithm2(const Problem& problem, const GraspModel& model, const Subspace& subspace,
             std::vector<Interval> allowed);

  int side() const { return side_; }
  const Subspace& subspace() const { return subspace_; }
  // Whether some role's line of action cuts its edge at no finite point:
  // then no choice gives regions (every run fails at step 2).
  bool degenerate() const { return degenerate_; }
  // Plane coordinates (see above) back to the world.
  Vec2 to_world(const Vec2& y) const { return origin_ + scale_ * y; }

  // Whose arc lengths steps 1 and 5 choose: the fingers of f_h and f_k (or
  // the one finger on whose edge X lies); for step 5, empty when Y is free
  // in the plane, else the finger on whose edge Y lies.
  const std::vector<std::size_t>& step1_fingers() const { return step1_fingers_; }
  const std::vector<std::size_t>& step5_fingers() const { return step5_fingers_; }
  std::size_t step5_size() const { return step5_fingers_.empty() ? 2 : 1; }

  // Step 2: X from the step-1 arc lengths; nothing when f_h and f_k are
  // parallel (no subspace has them so) or X is not finite.
  std::optional<Vec2> point_x(const std::vector<double>& step1) const;
  // Y from the step-5 parameters (its plane coordinates, or its arc length
  // on the edge of step5_fingers()[0]), and back.
  Vec2 point_y(const std::vector<double>& step5) const;
  std::vector<double> step5_of(const Vec2& y) const;

  // Steps 2 and 5: each finger's region on its directional range: the ends
  // that the lines through X and Y pin down, +-infinity where free.
  std::vector<Interval> directional_regions(const Vec2& x, const Vec2& y) const;
  // Step 6 (first half): those regions cut to the allowed intervals; an end
  // may cross the other (an empty candidate).
  std::vector<Interval> candidates(const std::vector<Interval>& directional) const;
  // Step 3: the first finger whose sigma-side end, pinned by X, leaves no room
  // in its allowed interval.
  std::optional<std::size_t> step3_failure(const Vec2& x) const;
  // Step 4: where Y may lie, given X.
  ConvexPolygon step4_region(const Vec2& x) const;
  // A Y for an X whose step-4 region is empty: f_h's and f_k's epsilon ends
  // at their allowed limits (what optimize starts from, infeasible or not).
  Vec2 widest_y(const Vec2& x) const;

  // An upper bound on the shortest region of any choice: each pinned end is
  // affine in the step-1 arc lengths (sigma side) or in f_h's and f_k's
  // epsilon ends (epsilon side), all inside the allowed intervals, so its
  // farthest position is at a corner of that box; every finger's region is
  // at most as long as its two farthest ends allow. Gaps are ignored.
  double length_bound() const;
  // Per finger, the interval its region never leaves whatever the choices:
  // from the farthest its epsilon end gets to the farthest its sigma end
  // gets (corners of the same boxes), cut to the allowed interval. Regions
  // laid in these (place_regions) bound the shortest region for an order.
  std::vector<Interval> reach() const;

  // One run of the algorithm with the given step-1 arc lengths and Y at the
  // centre of the step-4 region. `failed_step` is 0 on success (every region
  // longer than tol::kRegion * L); otherwise the step that failed, with the
  // reason. When X exists, `y`, `candidates` and `placement` are filled in
  // even on failure (with widest_y when step 4 fails), so that optimize can
  // start from the least bad run. `order` is the order of the fingers on
  // shared edges; without one, each edge's best.
  struct Run {
    int failed_step = 0;
    std::string reason;
    std::vector<double> step1;
    std::optional<Vec2> x;
    Vec2 y = Vec2::Zero();
    std::vector<Interval> candidates;
    Placement placement;
  };
  Run run(const std::vector<double>& step1, const EdgeOrder* order = nullptr) const;
  // Steps 2, 5 and 6 for a Y chosen by the caller (optimize's), without the
  // checks of steps 3 and 4: the placement alone decides success (step 6).
  Run run_at(const std::vector<double>& step1, const Vec2& y, const EdgeOrder* order = nullptr) const;
  // The choices that reproduce a box in the subspace's closure: step 1 at
  // its sigma-side ends of f_h and f_k (or of the finger on whose edge X
  // lies), Y where the lines through its epsilon-side ends of f_h and f_k
  // meet (or at that end of the finger on whose edge Y lies). The lines
  // through X and Y then pin f_i's and f_j's ends at or beyond the box's
  // (sigma and epsilon are monotone), so the run's candidates contain the
  // box and its shortest region is at least the box's, up to rounding.
  Run run_from_box(const std::vector<Interval>& box, const EdgeOrder& order) const;

  // The step-1 choices the heuristic tries in order: the middle of the
  // allowed intervals first, then the quarter points (3 per arc length).
  std::vector<std::vector<double>> step1_choices() const;

  // Run's choices: step-1 arc lengths with their fingers, X, Y, and the
  // step-4 region for that X (its vertices), points in world coordinates.
  Algorithm2Choices choices(const Run& r) const;

 private:
  // Where the lines of action of f_h and f_k meet when applied at arc
  // lengths sh and sk of their edges; nothing when they are parallel or the
  // point is not finite.
  std::optional<Vec2> meet_hk(double sh, double sk) const;
  // A run with its step-1 choice and X, or failed at step 2.
  Run start(const std::vector<double>& step1) const;
  // Steps 5 and 6 for X and Y: the candidates and their placement, and
  // whether every region is longer than tol::kRegion * L.
  void place(Run& r, const EdgeOrder* order) const;
  Vec2 edge_point(std::size_t finger, double s) const;
  // The fingers whose epsilon ends parametrise Y: f_h's and f_k's, or the
  // one on whose edge Y lies.
  std::vector<std::size_t> epsilon_fingers() const;
  // Every corner of the product of those fingers' allowed intervals.
  std::vector<std::vector<double>> corners(const std::vector<std::size_t>& fingers) const;
  double sigma_limit(std::size_t finger) const;    // allowed end on the sigma side
  double epsilon_limit(std::size_t finger) const;  // allowed end on the epsilon side
  // The sigma-side end of a finger cut to its allowed interval (its limit when
  // sigma does not pin it).
  double sigma_end(std::size_t finger, const Vec2& x) const;

  const Problem& problem_;
  Subspace subspace_;
  std::vector<Interval> allowed_;
  std::vector<std::size_t> edges_;
  Vec2 origin_ = Vec2::Zero();  // the centre of mass
  double scale_ = 1.0;          // the length scale L
  int side_ = 1;
  bool degenerate_ = false;
  std::array<std::size_t, 4> finger_{};  // finger of each role h, k, i, j
  std::array<Vec2, 4> force_{};
  // Per role r: the arc length on f_r's edge where f_r's line through X
  // (sigma roles) or Y (epsilon roles), in plane coordinates, cuts it; when
  // X or Y lies on that edge (the finger shares two roles), the point's own
  // arc length.
  std::array<PlaneForm, 4> sigma_cut_{};
  std::array<PlaneForm, 4> epsilon_cut_{};
  std::optional<std::size_t> x_finger_;  // the finger on whose edge X lies
  std::optional<std::size_t> y_finger_;  // the finger on whose edge Y lies
  std::vector<std::size_t> step1_fingers_;
  std::vector<std::size_t> step5_fingers_;
};

}  // namespace fcregions
