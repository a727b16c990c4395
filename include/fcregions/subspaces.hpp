#pragma once
// The FC-space as a union of convex FC-subspaces (paper section 3,
// Propositions 1-2, Lemma 1, Algorithm 1).
//
// A subspace is named by four primitive forces (h, k, i, j): f_i and f_j have
// Infinite directional ranges and are consecutive vertices of the force
// polygon; {h, k, i} and {h, k, j} are minimal positively dependent sets.
//   sigma(t)   = beta_{i,hk} tau_h + beta_{i,kh} tau_k - tau_i    (eqs. 21/25)
//   epsilon(t) = beta_{j,hk} tau_h + beta_{j,kh} tau_k - tau_j    (eqs. 22/26)
// are affine in the fingers' arc lengths (eq. 7 holds because both primitive
// torques of a finger are functions of its one arc length). The subspace is
// {sign * sigma > 0, sign * epsilon < 0}.

#include <array>
#include <string>
#include <vector>

#include "fcregions/affine.hpp"
#include "fcregions/closure.hpp"
#include "fcregions/wrench.hpp"

namespace fcregions {

enum class RangeType { limited, infinite };
std::string to_string(RangeType r);

struct Subspace {
  // Indices into GraspModel::primitives, in the roles h, k, i, j.
  std::array<std::size_t, 4> forces{};
  std::array<RangeType, 4> ranges{};  // directional-range type of each, same order
  AffineForm sigma;
  AffineForm epsilon;
  int sign = 1;  // +1: sigma > 0 and epsilon < 0; -1: sigma < 0 and epsilon > 0

  // Where t lies with respect to this subspace: fc inside, critical on its
  // boundary (within tol::kMargin * L), not_fc outside.
  Closure contains(const std::vector<double>& t, double length_scale) const;
};

// Every convex FC-subspace of the model (Algorithm 1, extended where the
// paper's version misses FC grasps; see the implementation's notes). Empty
// when the model admits no FC grasp.
std::vector<Subspace> fc_subspaces(const GraspModel& model);

}  // namespace fcregions
