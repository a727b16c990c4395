#pragma once
// The sets that decide a box's two corners, as the two-corner certificate
// found them, and the LP certificate started from them (docs/theory.md
// section 4): the certifying LP of case (B) is optimal at the box's low
// corner with the rows of the set with the largest T there active, and
// that of case (C) at the high corner with the set of the smallest T, so
// the basis they make is optimal (a run of GLPK proves it without pivots)
// whenever the two-corner certificate read the same numbers.

#include <vector>

#include "fcregions/closure.hpp"
#include "model/dependent_sets.hpp"

namespace fcregions {

struct DecidingSets {
  SetMembers ccw;  // a set with the largest T_v at the low corner (count 0: none known)
  SetMembers cw;   // a set with the smallest T_w at the high corner
};

// How the two LPs of a certificate ran (case (B), then (C)): from the
// start's triple or not, the simplex iterations of the run that counts, and
// its rows of primitives (every one, or the start's set's and those added).
struct CertificateRuns {
  struct Lp {
    bool started = false;
    int pivots = 0;
    std::size_t rows = 0;
  };
  Lp lp[2];
};

// From this many primitive wrenches on, each LP is solved on its set's rows
// first; below, the full LP, one GLPK problem for both signs, costs less
// than a problem made for the set's rows (whole solves, minima of 4 000:
// alternate-mu0 at N = 4, 4 wrenches, 12.4 us on every row against 13.0 on
// the set's; alternate-mu0.1 at N = 3, 6, 13.9 against 14.3; at 8 the
// set's rows win, alternate-mu0 at N = 8 16.1 against 17.2). Since every LP
// of a certificate shares one problem (closure.cpp, shape_for), the two are
// within the noise below 8 (3 instead: 0.4 us less at N = 3, 0.4 more at
// alternate-mu0.1's N = 4, which takes the set's rows either way).
inline constexpr std::size_t kSetRowsFrom = 8;

// certify_box (fcregions/closure.hpp), each LP solved on the rows of its
// corner's set first (from kSetRowsFrom wrenches; a relaxation, rows below
// its optimum added), started from that set's basis when it is a triple,
// and on every row when the set's rows do not give the full LP's optimum. A started run that does not
// end in a proven optimum (GLPK's own retry included, glpk_simplex.hpp) is
// run again from the usual start: the verdict never rests on the sets, only
// on GLPK's runs and every row's value at the point they give. `runs`, when
// given, says how they ran.
ClosureVerdict certify_box(const GraspModel& model, const std::vector<Interval>& box, const DecidingSets& start,
                           CertificateRuns* runs = nullptr);

}  // namespace fcregions
