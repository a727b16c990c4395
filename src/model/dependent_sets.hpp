#pragma once
// Minimal positively dependent sets of force directions (docs/theory.md section 2).
//
// A set v of primitive forces is minimal positively dependent when some
// weights lambda > 0 give sum lambda_j f_j = 0 and no proper subset does:
// an antiparallel pair, or a triple whose directions have the origin strictly
// inside their triangle. The weights are fixed by the directions alone; we
// normalise them to sum to 1. The combined torque
//   T_v(t) = sum_{j in v} lambda_j tau_j(t)
// is then the pure torque that the forces of v make together, affine in the
// arc lengths; T_v = 0 exactly when their lines of action are concurrent
// (collinear for a pair): a critical grasp.
//
// Tolerance: a pair counts as antiparallel when antiparallel(f_a, f_b)
// (geometry/directions.hpp: |sin| <= tol::kAngle); a triple counts only when
// each of its weights, before normalising, exceeds tol::kAngle (a smaller
// weight is the limit of an antiparallel pair, which the pair already
// covers). Both read one number, direction_sine, under one predicate,
// tol::lines_parallel, so each near-antiparallel pair is described exactly
// once, as a pair or inside triples (base/tolerance.hpp says why that is the
// whole of the boundary's answer).
//
// A triple's weights are the sines of its other two forces, taken with
// direction_sine (accurate_cross): on a needle with friction the three forces
// of a triple can be nearly collinear, every weight of order 1e-9, and plain
// cross products would be off by 1e-8 relative, which torques of order L
// turn into errors of T_v far beyond the critical band.

#include <array>
#include <cstdint>
#include <vector>

#include "base/large_array.hpp"
#include "model/affine.hpp"
#include "fcregions/problem.hpp"

namespace fcregions {

struct DependentSet {
  std::vector<std::size_t> members;  // indices into GraspModel::primitives, increasing
  std::vector<double> weights;       // lambda, same order, positive, summing to 1
  AffineForm torque;                 // T_v as a function of the arc lengths
  // A positive multiple of T_v computed from the cone edges (problem.hpp),
  // without the rounding of cos phi: exact on axis-parallel dyadic data. Its
  // sign and its zero set are T_v's, not its scale: the pair LP, whose
  // answer no positive factor of a row changes, reads it; margins read
  // `torque`.
  AffineForm cone_torque;
};

// The weights of a minimal positively dependent pair or triple of unit
// vectors (normalised to sum to 1), or an empty vector when the vectors are
// not one under the tolerance above.
std::vector<double> dependence_weights(const std::vector<Vec2>& forces);

// T_v of one dependent set, stored flat: a set has at most three forces, so
// at most three fingers. Unused slots have coefficient 0 and finger 0.
struct TorqueRow {
  double constant = 0.0;
  std::array<double, 3> coef{};
  std::array<std::uint32_t, 3> finger{};

  double at(const double* t) const {
    return constant + coef[0] * t[finger[0]] + coef[1] * t[finger[1]] + coef[2] * t[finger[2]];
  }
  double at(const std::vector<double>& t) const { return at(t.data()); }
  // d T_v / d t_i.
  double coefficient(std::size_t i) const;
};

// Every minimal positively dependent set of the model's primitive forces, in
// lexicographic order of members (pairs and triples interleaved).
std::vector<DependentSet> dependent_sets(const GraspModel& model);

// A set's members stored flat (indices into GraspModel::primitives,
// increasing): what the fast test, the certificate, growing and global read,
// without the dense forms of DependentSet (2 N doubles a set: 89 MB of them
// for the 87 360 sets of a 64-finger hand with friction).
struct SetMembers {
  std::array<std::uint32_t, 3> index{};
  std::uint32_t count = 0;
  const std::uint32_t* begin() const { return index.data(); }
  const std::uint32_t* end() const { return index.data() + count; }
};

// The lexicographic order of members as an integer: a, b and c + 1 (0 for a
// pair, which comes before the triples that begin with it); for members
// below kMaxKeyedPrimitive.
inline constexpr std::uint32_t kMaxKeyedPrimitive = std::uint32_t{1} << 20;
inline std::uint64_t set_key(const SetMembers& m) {
  return (std::uint64_t{m.index[0]} << 42) | (std::uint64_t{m.index[1]} << 21) |
         (m.count == 3 ? std::uint64_t{m.index[2]} + 1 : 0);
}

// The same sets, in the same order, flat: members(k), and torque[k] /
// cone[k] equal to the flat forms of dependent_sets()[k].torque and
// .cone_torque bit for bit (the same sums in the same order).
struct DependentRows {
  LargeArray<SetMembers> members;
  LargeArray<TorqueRow> torque, cone;
};
DependentRows dependent_rows(const GraspModel& model);
// The same with the model's side table already made (side_table.hpp).
class SideTable;
DependentRows dependent_rows(const GraspModel& model, const SideTable& sides);

}  // namespace fcregions
