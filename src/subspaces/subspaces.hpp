#pragma once
// The FC-space as a union of convex FC-subspaces (paper section 3,
// Propositions 1-2, Lemma 1, Algorithm 1). Derivation: docs/subspaces.md.
//
// A subspace is named by four primitive forces (h, k, i, j): f_i and f_j have
// Infinite directional ranges and are consecutive vertices of the force
// polygon; {h, k, i} and {h, k, j} are minimal positively dependent sets.
//   sigma(t)   = beta_{i,hk} tau_h + beta_{i,kh} tau_k - tau_i    (eqs. 21/25)
//   epsilon(t) = beta_{j,hk} tau_h + beta_{j,kh} tau_k - tau_j    (eqs. 22/26)
// are affine in the fingers' arc lengths (eq. 7 holds because both primitive
// torques of a finger are functions of its one arc length). The subspace is
// {sign * sigma > 0, sign * epsilon < 0}.
//
// Particular cases (Proposition 2) are the limits the paper describes, kept
// exact: when f_i is antiparallel to f_h, the set {h, k, i} degenerates to the
// pair {h, i} and beta_{i,hk} = -1, beta_{i,kh} = 0 (sigma = -tau_h - tau_i);
// likewise epsilon with the pair {k, j} when f_j is antiparallel to f_k.
// Antiparallel means within tol::kAngle, as in dependent_sets.hpp.
//
// With v = {h,k,i} and w = {h,k,j} and their normalised weights (those of
// dependent_sets.hpp), sigma = -T_v / lambda_i and epsilon = -T_w / lambda_j.

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "model/affine.hpp"
#include "fcregions/closure.hpp"
#include "fcregions/problem.hpp"

namespace fcregions {

enum class RangeType { limited, infinite };
std::string to_string(RangeType r);

// The coefficients of eqs. (10)-(11): f_i = beta_{i,jk} f_j + beta_{i,kj} f_k,
// i.e. beta_{i,jk} = sin(th_i - th_k) / sin(th_j - th_k) and
// beta_{i,kj} = sin(th_j - th_i) / sin(th_j - th_k). Nothing when f_j and f_k
// are parallel or antiparallel (within tol::kAngle): Proposition 1's case
// without an extreme.
struct Beta {
  double jk = 0.0;  // beta_{i,jk}
  double kj = 0.0;  // beta_{i,kj}
};
std::optional<Beta> beta(const Vec2& fi, const Vec2& fj, const Vec2& fk);

// Directional-range types of four forces (Propositions 1-2), or nothing when
// they do not positively span the plane (no FC grasp uses them). A force's
// range is Limited exactly when it belongs to both minimal positively
// dependent subsets of the four: two Limited and two Infinite in the general
// case, one Limited with one antiparallel pair, none with two.
std::optional<std::array<RangeType, 4>> directional_ranges(const std::array<Vec2, 4>& forces);

struct Subspace {
  // Indices into GraspModel::primitives, in the roles h, k, i, j.
  std::array<std::size_t, 4> forces{};
  std::array<RangeType, 4> ranges{};  // directional-range type of each, same order
  AffineForm sigma;
  AffineForm epsilon;
  int sign = 1;  // +1: sigma > 0 and epsilon < 0; -1: sigma < 0 and epsilon > 0

  // The coefficients of sigma and epsilon: beta_i = {beta_{i,hk}, beta_{i,kh}},
  // beta_j = {beta_{j,hk}, beta_{j,kh}}; all non-positive (Proposition 1).
  Beta beta_i;
  Beta beta_j;
  // Lemma 1, per force in the order of `forces`: inside this subspace, an
  // Infinite range is unbounded towards +infinity (+1) or -infinity (-1);
  // 0 for a Limited range. For f_i it is -sign and for f_j +sign.
  std::array<int, 4> infinite_toward{};
  // Weights of f_i in {h,k,i} and of f_j in {h,k,j}, normalised to sum 1
  // within each set, so that T_{hki} = -lambda_i * sigma and
  // T_{hkj} = -lambda_j * epsilon (docs/theory.md section 2).
  double lambda_i = 1.0;
  double lambda_j = 1.0;

  // min(sign * lambda_i * sigma(t), -sign * lambda_j * epsilon(t)): positive
  // inside, in the length units of closure.hpp's margin, and never larger
  // than that margin (this subspace's four forces are some of the grasp's).
  double margin(const std::vector<double>& t) const;
  // The largest margin over a box of arc lengths (exact: the maximum of the
  // minimum of two affine forms, by its dual over the mixing weight).
  double max_margin(const std::vector<Interval>& box) const;
  // Where t lies with respect to this subspace: fc inside, critical on its
  // boundary (within tol::kMargin * L), not_fc outside.
  Closure contains(const std::vector<double>& t, double length_scale) const;
};

// How the subspaces are found: the paper's Algorithm 1 (extended where it
// misses FC grasps, see docs/subspaces.md), or the reference it is checked
// against, every 4-subset of the primitive forces tested on its own. Both
// give the same subspaces with the same roles, in different orders.
enum class SubspaceSearch { algorithm1, enumeration };

// Every convex FC-subspace of the model: each positively spanning set of
// four primitive forces once, with both sign patterns (sign +1 first).
// Empty when the model admits no FC grasp.
std::vector<Subspace> fc_subspaces(const GraspModel& model, SubspaceSearch search = SubspaceSearch::algorithm1);
// The same subspaces, one at a time, without holding them all (their number
// grows as n^4 with the number n of primitive forces).
void for_each_fc_subspace(const GraspModel& model, const std::function<void(const Subspace&)>& visit,
                          SubspaceSearch search = SubspaceSearch::algorithm1);

// Membership in the union: fc when t is inside some subspace, critical when
// it is inside none but on the boundary of one, not_fc otherwise.
Closure in_fc_space(const std::vector<Subspace>& subspaces, const std::vector<double>& t, double length_scale);
// The largest Subspace::margin at t, or -infinity when there is no subspace.
double best_margin(const std::vector<Subspace>& subspaces, const std::vector<double>& t);

}  // namespace fcregions
