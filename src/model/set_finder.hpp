#pragma once
// The dependent sets that reach a value at one grasp, found without making
// every set (docs/theory.md section 12, "Sets on demand").
//
// Lift each primitive to (f_x, tau_x(t)). For any plane z = alpha + beta . f
// let d_x = alpha + beta . f_x - tau_x(t), the depth of primitive x below it.
// A set's normalised weights lambda have sum lambda_x f_x = 0 and
// sum lambda_x = 1, so T_v(t) = alpha - sum lambda_x d_x, whatever the
// plane; every weight is at most 1/2 (Lemma 4), so
//   T_v(t) <= alpha - (d_(1) + d_(2)) / 2,
// the two smallest depths of v's members. A set with T_v(t) >= floor thus
// has two members whose depths sum to at most 2 (alpha - floor): with the
// plane of the hull's surface above the origin (where alpha is the largest
// T_v), only the pairs of shallow primitives, and a third member each, are
// looked at. Each candidate is made exactly as dependent_rows makes it (the
// same operations, set_numbers.hpp) and kept by its own row's value, so
// the sets found are dependent_rows' sets with that value, row for row.
//
// Immutable once made (a const SetFinder may be read by many threads).

#include <cstdint>
#include <functional>
#include <utility>
#include <optional>
#include <vector>

#include "geometry/hull_surface.hpp"
#include "model/dependent_sets.hpp"
#include "model/side_table.hpp"

namespace fcregions {

// One dependent set with its two rows, as dependent_rows makes them.
struct SetRow {
  SetMembers members;
  TorqueRow torque, cone;
};

// The set with these members (ascending), if they are one, made as
// dependent_rows makes it.
std::optional<SetRow> set_row_of(const GraspModel& model, const std::uint32_t* members, std::size_t count);
// The set of a triangle of the hull's surface at t (indices ascending):
// the triple itself, or, when it is not one (the origin on one of its
// sides: an antiparallel pair), the pair of a side with the largest
// sign * T at t. Nothing when none of them is a set.
std::optional<SetRow> triangle_set(const GraspModel& model, const Triple& triangle, const std::vector<double>& t,
                                   double sign);

class SetFinder {
 public:
  // O(P^2) for P primitives: the side table. `angular` is the primitives'
  // angular order (angular_order of their forces: ClosureModel has it),
  // found here when not given.
  explicit SetFinder(const GraspModel& model);
  SetFinder(const GraspModel& model, std::vector<std::size_t> angular);

  // The number of sets dependent_rows makes (the same test, counted from
  // the side table's bit rows without visiting the triples: O(P^2 / 64)
  // and the pairs of parallel forces, docs/theory.md section 12.1).
  std::size_t count() const;
  const SideTable& sides() const { return sides_; }

  std::optional<SetRow> set(const std::uint32_t* members, std::size_t count) const {
    return set_row_of(model_, members, count);
  }
  // The set of largest sign * T_v(t) by the surface above the origin (up to
  // a wrap that rounding bent); nothing when the surface gives none.
  std::optional<SetRow> top(const std::vector<double>& t, double sign) const;

  // Every set with sign * T_v(t) >= floor by its torque row, in the order
  // of dependent_rows, its rows dependent_rows' to the bit. Nothing when the
  // surface gives no plane, or when the pairs that may hold two members of
  // such a set close more than `limit` triples (counted on the side table's
  // bit rows before any is made): reading every set is then as cheap.
  std::optional<DependentRows> reaching(const std::vector<double>& t, double sign, double floor,
                                        std::size_t limit) const;
  // The same sets handed to `found` one at a time as they are made, in no
  // set order, without storing them; false (and no set made) where
  // reaching gives nothing.
  bool each_reaching(const std::vector<double>& t, double sign, double floor, std::size_t limit,
                     const std::function<void(const SetRow&)>& found) const;

 private:
  struct Shallow {
    std::vector<Eigen::Vector3d> w;             // the lifted primitives
    std::vector<std::size_t> order;             // the primitives by depth (ties by index)
    std::vector<double> depth;                  // depth[r]: that of order[r]
    double reach = 0;                           // the most a set's two first members' depths may sum to
    std::vector<std::pair<std::size_t, std::size_t>> pairs;  // ranks i < j of a set's possible first two
    double size = 0;                            // of the torques
  };
  std::optional<Shallow> shallow(const std::vector<double>& t, double sign, double floor, std::size_t limit) const;
  std::vector<Eigen::Vector3d> lifted(const std::vector<double>& t, double sign) const;

  GraspModel model_;
  SideTable sides_;
  std::vector<std::size_t> order_;  // angular_order of the lifted primitives (their forces')
};

}  // namespace fcregions
