#pragma once
// The fast exact force-closure test and the two-corner box certificate
// (proof in docs/theory.md, sections 1-4).
//
// A grasp t is FC iff (i) the force directions positively span the plane,
// (ii) max_v T_v(t) > 0 and (iii) min_w T_w(t) < 0, over the minimal
// positively dependent sets v, w. Every T_v is affine in t with coefficients
// lambda_j * kappa_j = lambda_j * orientation * cos(phi): all of one sign,
// so T_v is monotone in every t_i in the same direction. Hence over a box,
// min_box T_v and max_box T_w are reached at two fixed opposite corners, and
// a box is independent iff (i), max_v min_box T_v >= 0 and
// min_w max_box T_w <= 0: two corner grasps decide the box.
//
// Margin: min(max_v T_v(t), -min_w T_w(t)) with the weights of each set
// summing to 1. This is exactly the LP margin of closure.hpp (the LP's dual
// is the maximum of sum lambda_j tau_j over the normalised dependent weights,
// whose vertices are the sets), so the two tests share one scale, and both
// compare it with tol::kMargin * L: within that band of zero the answer is
// `critical`.

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "base/large_array.hpp"
#include "fcregions/closure.hpp"

namespace fcregions {

// The minimal positively dependent sets and their torques T_v, stored flat
// (internal types: model/dependent_sets.hpp, model/set_finder.hpp).
struct DecidingSets;
struct DependentSet;
struct DependentRows;
struct SetMembers;
struct SetRow;
struct TorqueRow;
class SetCursor;
class SetFinder;

// The grasp model with its minimal positively dependent sets and their
// torques: everything the fast test and the two-corner certificate read.
// Every set is made only when something reads them all (rows(), and what
// reads rows: test, margin, the scan); the number of sets, the
// certificate from the hull's surface and the sets that reach a value at
// one grasp (reaching, top_set) are found without them (model/set_finder.hpp).
class ClosureModel {
 public:
  explicit ClosureModel(GraspModel model);
  // Out of line: the sets' types are internal.
  ClosureModel(const ClosureModel&);
  ClosureModel(ClosureModel&&) noexcept;
  ClosureModel& operator=(const ClosureModel&);
  ClosureModel& operator=(ClosureModel&&) noexcept;
  ~ClosureModel();

  // Exact three-state test of the grasp with finger i at arc length t[i]:
  // the sets in turn until both senses are settled (an FC grasp stops
  // early); a grasp that the first 64 P sets leave open (P primitive
  // wrenches), with as many left, asks the hull's surface
  // (test_by_envelope), and the scan goes on only where that cannot decide.
  Closure test(const std::vector<double>& t) const;
  // The same verdict from the triangles of the hull's surface above and
  // below the origin (docs/theory.md section 12), or nothing when they
  // cannot decide as the scan would.
  std::optional<Closure> test_by_envelope(const std::vector<double>& t) const;
  // The grasp's margin (see above); -inf when no set is dependent. Only
  // meaningful when forces_span() is fc.
  double margin(const std::vector<double>& t) const;
  // Two-corner certificate of a box, with its margin (the smaller corner
  // margin, equal to the LP certificate's); a counter-example corner when
  // not_fc. From 512 sets on it asks the hull's surface first
  // (certify_by_envelope), else and when that cannot decide it scans every
  // set at both corners (certify_by_scan): the same verdict and
  // counter-example either way, the margin the same up to rounding. With
  // `deciding`, the sets it read the corners' numbers from go there (the LP
  // certificate's start: deciding_sets.hpp).
  ClosureVerdict certify(const std::vector<Interval>& box, DecidingSets* deciding = nullptr) const;
  ClosureVerdict certify_by_scan(const std::vector<Interval>& box, DecidingSets* deciding = nullptr) const;
  // The certificate from the triangle of the hull's surface above the
  // origin at each corner (docs/theory.md section 12): one set's T there
  // and a bound no set passes, O(P) a level of the wrap instead of O(D);
  // nothing when that cannot decide as the scan would (a bent wrap, the
  // origin beyond both chords of a triangle by rounding, a corner within
  // rounding of a band's edge).
  std::optional<ClosureVerdict> certify_by_envelope(const std::vector<Interval>& box,
                                                    DecidingSets* deciding = nullptr) const;

  // The corner of `box` where every T_v is smallest (lower ends when the
  // polygon is counter-clockwise) and the opposite one.
  std::vector<double> low_corner(const std::vector<Interval>& box) const;
  std::vector<double> high_corner(const std::vector<Interval>& box) const;

  // max_v T_v(t) (a pure counter-clockwise torque is available iff > 0) and
  // min_w T_w(t) (a clockwise one iff < 0); -inf / +inf without any set.
  double best_ccw(const std::vector<double>& t) const;
  double best_cw(const std::vector<double>& t) const;

  const GraspModel& model() const { return model_; }
  // The number of sets (counted, not made), and set k's members (indices
  // into model().primitives).
  std::size_t set_count() const;
  const SetMembers& members(std::size_t k) const;
  // Every set with sign * T_v(t) >= floor by its torque row, in the order of
  // rows(), the rows the same to the bit, found on demand (set_finder.hpp);
  // nothing when the surface is not selective there (the triples its pairs
  // close, each counted from up to three of them, would number more than
  // about a quarter of the sets, or, once rows() has been made, more than
  // a thirty-second of them), or, once rows() has been made, below 512
  // sets: then reading rows() is as cheap.
  std::optional<DependentRows> reaching(const std::vector<double>& t, double sign, double floor) const;
  // The same sets handed to `found` as they are made, in no set order;
  // false (no set made) where reaching declines with rows() not made, and
  // always once rows() has been made (its caller, a band of the bound
  // order, then reads those instead).
  bool each_reaching(const std::vector<double>& t, double sign, double floor,
                     const std::function<void(const SetRow&)>& found) const;
  // The set of the triangle of the hull's surface above (sign +1) or below
  // (-1) the origin at t: the largest (smallest) T_v there, up to a wrap
  // that rounding bent; nothing when the surface gives none.
  std::optional<SetRow> top_set(const std::vector<double>& t, double sign) const;
  // Every set one at a time, in the order of rows(), made as they are
  // (set_cursor.hpp): for a reader of the first few sets of that order.
  SetCursor cursor() const;
  // Every set, flat, made on the first call (thread-safe; copies share it).
  const DependentRows& rows() const;
  // Whether rows() has been made (something read every set).
  bool has_rows() const;
  // The sets with their dense forms, in the same order (dependent_sets()):
  // built on the first call (2 N doubles a set), for the tests and
  // diagnostics; the library reads members() and the rows below.
  const std::vector<DependentSet>& sets() const;
  const LargeArray<TorqueRow>& torques() const;  // torques()[k] is sets()[k].torque, flat
  // The same from the cone edges (sets()[k].cone_torque): a positive
  // multiple of each row without the rounding of cos phi, for the pair LP.
  const LargeArray<TorqueRow>& cone_torques() const;
  Closure forces_span() const { return span_; }
  double tolerance() const { return tolerance_; }  // tol::kMargin * L

 private:
  // What is made on first use, once (thread-safe; copies share it): the
  // dense sets, every set's rows, the finder, the count of the sets, the
  // primitives' angular order.
  struct Made;

  const SetFinder& finder() const;
  const std::vector<std::size_t>& angular() const;
  std::size_t reaching_limit() const;
  // With sign +1: a bound on max_v T_v(t), and in `value` the T of one set
  // (so the best is in [value, bound]), whose members go to `set` when
  // given; with sign -1 the same of -min_w T_w(t). Nothing when the surface
  // cannot say.
  std::optional<double> envelope_bound(const std::vector<double>& t, double sign, double& value,
                                       SetMembers* set = nullptr) const;
  void fill_verdict(double ccw, double cw, const std::vector<double>& low, const std::vector<double>& high,
                    ClosureVerdict& v) const;

  GraspModel model_;
  std::shared_ptr<Made> made_;
  Closure span_;
  double tolerance_;
};

}  // namespace fcregions
