#pragma once
// What a solver returns: one region per finger, plus what produced it.

#include <optional>
#include <string>
#include <vector>

#include "fcregions/method_details.hpp"
#include "fcregions/problem.hpp"
#include "fcregions/quality.hpp"

namespace fcregions {

struct Region {
  std::size_t finger = 0;
  Interval s;  // arc-length interval on the finger's edge
};

// found: regions, certified or not (see Result::certified); none: the
// method answered that it has no regions; refused: the problem is too large
// for the method (limits.hpp), which did not run.
enum class Status { found, none, refused };
std::string to_string(Status s);
std::optional<Status> status_from_string(const std::string& name);

// The count that made a method refuse a problem, and the method's limit on it
// (limits.hpp).
struct Refusal {
  std::string count;  // "finger_orders", "subspace_visits", "dependent_sets" or "piece_combinations"
  double value = 0.0;
  double limit = 0.0;
  std::string reason;  // in words, naming the count
};

// With min_quality q > 0, global's regions are a certified lower bound and
// `upper` (proven) the relaxation bound of docs/quality.md section 7.2.
// With distance limits between fingertips (Problem::distances) a method's
// regions come from boxes shrunk to meet them (docs/kinematics.md), so its
// min length is a certified lower bound, bracketed by `upper`:
// - proven (global): no region set under every constraint has a longer min
//   length: the exact optimum with the distance limits dropped;
// - relaxation (lp): the method's own optimum with the distance limits
//   dropped, a bound of its formulation only.
// The gap is upper - min_length; zero when no limit shrank the regions.
struct LengthBounds {
  enum class Kind { proven, relaxation };
  Kind kind = Kind::proven;
  double upper = 0.0;
};
std::string to_string(LengthBounds::Kind k);

// With a min_quality q > 0 (Problem::min_quality): how the regions were
// brought to q (docs/quality.md section 7); every grasp in them has
// quality >= q (box_quality).
// - shrunk: the method's force-closure box, each corner moved towards the
//   box's best grasp until it keeps q (heuristic, lp; and every method
//   with annuli or distance limits): a lower bound on the optimum;
// - improved: then its low corner moved by NLopt under the threshold
//   (optimize, global), or (global) a longer box of the relaxation behind
//   Result::bounds that keeps q: still a lower bound;
// - optimal (global): the min length equals the proven upper bound in
//   Result::bounds, within tol::kConstraint * L.
struct ThresholdRegions {
  enum class Made { shrunk, improved, optimal };
  double min_quality = 0.0;
  Made made = Made::shrunk;
  std::size_t cuts = 0;  // global: the directions of the relaxation behind Result::bounds
};
std::string to_string(ThresholdRegions::Made m);

struct Result {
  std::string problem;
  std::string method;
  Status status = Status::none;
  std::string reason;              // why `none` or `refused`
  std::optional<Refusal> refusal;  // when `refused`; its reason is `reason`
  std::vector<Region> regions;     // one per finger, in finger order, when found
  double seconds = 0.0;
  bool certified = false;
  // The worst Ferrari-Canny epsilon over the closed regions, with the corner
  // grasp and the direction attaining it (quality.hpp); found results only.
  std::optional<BoxQuality> quality;
  std::optional<LengthBounds> bounds;  // found results with distance limits, global and lp; global with min_quality > 0
  std::optional<ThresholdRegions> threshold;  // found results with min_quality > 0
  MethodDetails details;  // what produced the regions (method_details.hpp)

  double min_length() const;
  // Regions that failed their certificate: a bug. Nothing uncertified is
  // written or counted as found.
  bool failed_certificate() const { return status == Status::found && !certified; }
};

// The box of contact positions that the regions span, in finger order.
std::vector<Interval> box_of(const std::vector<Region>& regions);

// Why `box` breaks the problem's kinematic constraints (not one interval per
// finger, an end that is not a finite number or ends reversed, outside a
// finger's allowed interval, or two fingers on one edge overlapping or closer
// than min_gap), or nothing when it keeps them. Lengths are compared with tol::kConstraint * L of slack.
std::optional<std::string> constraint_violation(const Problem& problem, const std::vector<Interval>& box);

}  // namespace fcregions
