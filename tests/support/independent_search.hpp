#pragma once
// A certified lower bound on a problem's best minimum region length, found
// without the global method or any of its parts (dependent sets, pair LP,
// simplex, fast test): a random search over boxes whose regions all have
// one length, each box judged only by the kinematic constraints and by the
// LP certificate certify_box (closure.hpp, GLPK). With a min_quality q > 0
// the judge is box_quality >= q instead (quality.hpp, the two-corner
// formula that the quality tests check against qhull), and a starting
// grasp needs quality >= q.
//
// A box counts only when the certificate finds every grasp of the closed
// box FC (margin above the critical band, Closure::fc): such a box is
// independent beyond any tolerance, so its length is a strict lower bound on
// the optimum (whose box touches critical grasps).
//
// Seeded starting grasps that the LP test finds FC each carry a box of
// length 0; from each, a random local search in position and length accepts
// a proposal only when it is such a box and raises its length plus half its
// certificate margin (a deeper box of one length can grow further), grows
// its step after an accepted proposal and halves it after a run of rejected
// ones. Every start climbs to a coarse step; the best few go on to
// `resolution` times the length scale. How close the bound gets is for the
// caller to measure (the search can stall at a local maximum, never
// overshoot).

#include <optional>
#include <vector>

#include "fcregions/problem.hpp"
#include "support/random_problems.hpp"

namespace fcregions::test {

struct SearchOptions {
  int grasps = 300;          // random grasps tried as starting points
  int starts = 24;           // of which the local search climbs from this many
  double coarse = 1e-3;      // to this step, relative to the length scale L,
  int refined = 3;           // and the best this many on
  double resolution = 1e-8;  // to this one
  int patience = 20;         // rejected proposals in a row before the step halves
};

struct CertifiedBox {
  double length = 0.0;        // every region has this length
  std::vector<Interval> box;  // within the constraints, certified by the LP
};

// The longest certified box the search finds; nothing when no starting grasp
// is FC (or a finger has no allowed position).
std::optional<CertifiedBox> certified_search(const Problem& problem, Rng& rng, const SearchOptions& options = {});

}  // namespace fcregions::test
