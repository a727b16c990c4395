#pragma once
// One subspace and one order of optimize (optimize.hpp), as NLopt sees it:
// the region program (solvers/region_program.hpp) whose leading variables
// are Algorithm 2's free choices, all lengths / L: q = the step-1 arc
// lengths, then Y in plane coordinates ((Y - centre of mass) / L,
// algorithm2.hpp) or Y's arc length on its edge. The fingers with ends as
// variables are those on a shared edge or in a distance limit (every
// finger, for the threshold's program). The affine rows keep every region
// within its construction at q and its allowed interval. Internal.

#include <vector>

#include "fcregions/problem.hpp"
#include "solvers/region_program.hpp"
#include "subspaces/algorithm2.hpp"

namespace fcregions {

class SubspaceProgram : public RegionProgram {
 public:
  // `limited`: the problem with the distance limits the program keeps.
  // every_end: every finger's a_f, b_f are variables (the threshold's
  // program), not only those of shared edges and distance limits.
  SubspaceProgram(const Algorithm2& algorithm, const Problem& limited, const std::vector<Interval>& allowed,
                  const EdgeOrder& order, bool every_end = false);

  // The step-1 arc lengths and Y of the variables.
  std::vector<double> step1(const std::vector<double>& x) const;
  Vec2 y_of(const std::vector<double>& x) const;

  // The start of a run: its parameters, its regions for the fingers with
  // ends and z at its shortest region, which satisfies every constraint.
  std::vector<double> start(const Algorithm2::Run& run) const;

 private:
  // The directional regions (in units of L) at the parameters q; NaN when
  // X does not exist there.
  std::vector<Interval> regions_at(const std::vector<double>& q) const;
  void bounds(const std::vector<Interval>& allowed);
  void rows(const std::vector<Interval>& allowed, const EdgeOrder& order);

  const Algorithm2& algorithm_;
  std::size_t m1_ = 0, m_ = 0;  // step-1 variables, all leading variables
};

}  // namespace fcregions
