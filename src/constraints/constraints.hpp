#pragma once
// The problem's constraints checked on a box of regions (docs/formats.md,
// docs/kinematics.md sections 2 and 7): one finite, ordered region per
// finger inside its allowed set (a piece of it, when an annulus cuts the
// edge), fingers on one edge apart by min_gap, and the hand's distance
// limits between fingertips over the whole box. Every method, the
// certificate and the pipeline ask these; nothing here solves anything.

#include <optional>
#include <string>
#include <vector>

#include "fcregions/problem.hpp"

namespace fcregions {

// Why `box` breaks the problem's kinematic constraints (not one interval per
// finger, an end that is not a finite number or ends reversed, outside a
// finger's allowed interval, or two fingers on one edge overlapping or closer
// than min_gap), or nothing when it keeps them. Lengths are compared with tol::kConstraint * L of slack.
std::optional<std::string> constraint_violation(const Problem& problem, const std::vector<Interval>& box);

// The same check with what it needs of the problem computed once (the
// allowed intervals and pieces, the slack), for the threshold searches
// that ask it of thousands of boxes: constraint_violation(problem, box) is
// ConstraintCheck(problem).violation(box). `problem` must outlive it.
class ConstraintCheck {
 public:
  explicit ConstraintCheck(const Problem& problem);
  std::optional<std::string> violation(const std::vector<Interval>& box) const;

 private:
  // A region in no single piece of its finger's allowed set, or a distance
  // limit broken (a box that passes the other checks).
  std::optional<std::string> hand_violation(const std::vector<Interval>& box) const;

  const Problem* problem_;
  double slack_;  // tol::kConstraint * L
  std::vector<std::optional<Interval>> allowed_;
  std::vector<std::vector<Interval>> pieces_;  // of the fingers with a workspace (pieces_made_)
  std::vector<bool> pieces_made_;
  std::vector<std::size_t> edges_;             // each finger's edge
  bool shared_edge_ = false;                   // whether two fingers share one
};

// Why the box breaks one of the problem's distance limits (the first
// broken, naming the grasp (s_i, s_j) that breaks it and its distance),
// allowing `slack`; nothing when it keeps them all.
std::optional<std::string> distances_violation(const Problem& problem, const std::vector<Interval>& box, double slack);

// The box with the regions of the fingers in a distance limit shrunk about
// their centres to the fraction t of their lengths.
std::vector<Interval> shrunk_about_centres(const Problem& problem, const std::vector<Interval>& box, double t);

// The box that passes every distance limit (within the slack), found by
// shrinking the regions of the fingers in a limit about their centres by a
// common factor (bisection; the boxes are nested, so each limit holds from
// some factor down). Nothing when the centre grasp itself breaks a limit.
std::optional<std::vector<Interval>> fit_distances(const Problem& problem, const std::vector<Interval>& box);

}  // namespace fcregions
