#pragma once
// The max-min LP of one pair of dependent sets (docs/theory.md sections 5
// and 6 hold the proofs).
//
// For a set v that is to make the counter-clockwise pure torque and a set w
// that is to make the clockwise one, the best box whose regions all have one
// length z is
//   maximise z  s.t.  lo_i <= a_i,  a_i + z <= hi_i      (allowed intervals)
//                     fingers on one edge in a given order, min_gap apart,
//                     T_v(low corner) >= 0,  T_w(high corner) <= 0,
// which by the two-corner theorem says exactly "the box is independent and
// v, w certify it". It is solved in the frame x_i = o * s_i (o the polygon's
// orientation), where every T is nondecreasing and the low corner holds the
// lower ends.
//
// Closed form, when no two fingers share an edge (Farkas' lemma on the two
// coupling constraints, the box kept): with c, d the frame coefficients of
// T_v, T_w, S their sums and len_i = hi_i - lo_i,
//   z* = min( min_i len_i,  -T_w(lo) / S_w,  min over theta of z_theta ),
//   z_theta = [T_v(lo) - theta T_w(lo) + sum_{e_i > 0} e_i len_i]
//             / [theta S_w + sum_{e_i > 0} e_i],     e_i = c_i - theta d_i,
// over theta in {0} and the ratios c_i / d_i of the fingers both sets use
// (theta = 0 gives T_v(hi) / S_v). With shared edges this value, which
// ignores the order constraints, is an upper bound; when the box the closed
// form builds keeps the order it is the optimum, otherwise the exact
// optimum comes from a small simplex (simplex.hpp).

#include <algorithm>
#include <limits>
#include <optional>
#include <vector>

#include "subspaces/box_lp.hpp"  // EdgeOrder, chain_capacity
#include "model/dependent_sets.hpp"
#include "closure/closure_model.hpp"
#include "fcregions/problem.hpp"

namespace fcregions {

struct PairBox {
  double length = 0.0;        // z
  std::vector<Interval> box;  // one region per finger, each of length z
  bool by_simplex = false;    // solved by the simplex, not in closed form
};

class PairLp {
 public:
  // `allowed[i]`: finger i's allowed interval. Set indices below refer to
  // `sets` (every set, closure.rows(), in the first form); `closure` and
  // `sets` must outlive this, and `sets` may grow meanwhile.
  PairLp(const ClosureModel& closure, const std::vector<Interval>& allowed, EdgeOrder order, double min_gap);
  PairLp(const ClosureModel& closure, const DependentRows& sets, const std::vector<Interval>& allowed, EdgeOrder order,
         double min_gap);

  // A set's row in the frame: T = constant + sum coef[k] * x[finger[k]],
  // coef >= 0 (see below), with its slope and its value at the frame's
  // lower ends. The search makes it once for each set it reads, for every
  // pair the set is in.
  struct FrameRow {
    TorqueRow row;
    double slope = 0.0;  // sum of coef
    double at_lo = 0.0;  // T(lo)
  };
  FrameRow frame_row(std::size_t set) const;

  // The largest length the kinematic constraints alone allow.
  double length_cap() const { return cap_; }
  // Bounds from one set alone: no box certified by (v, w) is longer than
  // min(ccw_bound(v), cw_bound(w)); both include length_cap().
  // Computed on each call from the set's row (a few flops): global reads
  // each once, into its bound order, and stores them there.
  double ccw_bound(std::size_t v) const;
  double cw_bound(std::size_t w) const;
  // Both bounds of set k at once, and of a set given by its cone row.
  void bounds(std::size_t k, double& ccw, double& cw) const { bounds(bound_terms(sets_->cone[k]), ccw, cw); }
  void bounds(const TorqueRow& cone, double& ccw, double& cw) const { bounds(bound_terms(cone), ccw, cw); }
  // The numbers the bounds divide: the ccw bound is min(cap, at_hi / slope),
  // the cw one min(cap, -at_lo / slope) (infinite roots for slope 0), so a
  // reader can tell that a bound does not beat a value without dividing
  // (BoundOrder). Inline: global reads every set's, in one loop.
  struct BoundTerms {
    double at_hi, at_lo, slope;
  };
  BoundTerms bound_terms(std::size_t k) const { return bound_terms(sets_->cone[k]); }
  BoundTerms bound_terms(const TorqueRow& cone) const {
    const double c0 = frame(cone.coef[0]), c1 = frame(cone.coef[1]), c2 = frame(cone.coef[2]);
    double slope = 0.0;
    slope += c0;
    slope += c1;
    slope += c2;
    const auto& f = cone.finger;
    return {cone.constant + c0 * hi_[f[0]] + c1 * hi_[f[1]] + c2 * hi_[f[2]],
            cone.constant + c0 * lo_[f[0]] + c1 * lo_[f[1]] + c2 * lo_[f[2]], slope};
  }
  double ccw_bound(const BoundTerms& t) const { return std::min(cap_, largest_root(t.at_hi, t.slope)); }
  double cw_bound(const BoundTerms& t) const { return std::min(cap_, largest_root(-t.at_lo, t.slope)); }
  void bounds(const BoundTerms& t, double& ccw, double& cw) const {
    ccw = ccw_bound(t);
    cw = cw_bound(t);
  }
  // The largest z with num - den * z >= 0, for den >= 0.
  static double largest_root(double num, double den) {
    if (den > 0) return num / den;
    return num >= 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  }
  // The allowed intervals in the frame (lower and upper ends).
  const std::vector<double>& frame_lo() const { return lo_; }
  const std::vector<double>& frame_hi() const { return hi_; }
  // Whether v and w use no common finger: then, without order constraints,
  // the optimum of the pair is min(ccw_bound(v), cw_bound(w)).
  bool disjoint(std::size_t v, std::size_t w) const;
  bool disjoint(const FrameRow& v_row, std::size_t w) const;
  bool has_order_constraints() const { return !chains_.empty(); }

  // The closed form above: the exact optimum of the pair without order
  // constraints, an upper bound with them. Negative when no box exists.
  double closed_form(std::size_t v, std::size_t w) const;
  // The same from the two bounds, ccw_bound(v) and cw_bound(w), as the
  // caller has them (the search's orders carry them: computed again they
  // were a sixth of a small solve).
  double closed_form(std::size_t v, std::size_t w, double ccw_bound_v, double cw_bound_w) const;
  // The same from the two sets' frame rows (frame_row(v), frame_row(w)).
  double closed_form(const FrameRow& v_row, std::size_t w, const FrameRow& w_row, double ccw_bound_v,
                     double cw_bound_w) const;
  // That optimum with a box of its length, built in closed form (order
  // constraints ignored); nothing when it is negative.
  std::optional<PairBox> solve_by_closed_form(std::size_t v, std::size_t w) const;
  // The exact optimum with a box attaining it: the closed form without
  // order constraints; with them the closed form when its box keeps them
  // (the relaxation's optimum is then feasible), the simplex otherwise;
  // nothing when no box of length >= 0 exists.
  std::optional<PairBox> solve(std::size_t v, std::size_t w) const;
  // The same by the dense simplex alone, order constraints or not.
  std::optional<PairBox> solve_by_simplex(std::size_t v, std::size_t w) const;

 private:
  // T in the frame: constant + sum coef[k] * x[finger[k]], coef >= 0. From
  // the cone rows (closure.cone_torques()): the closed form and the simplex
  // are unchanged by a positive factor of a row, and those rows are exact
  // where the data are (friction 0.5 on a square gives exactly 0.5 w).
  // Made when a pair reads it (frame_row), not stored for every set: the
  // bounds read every set once, the pairs only a few hundred, and a stored
  // copy of every row (64 bytes a set, 5.6 MB at 87 360 sets) cost more in
  // page faults than the few multiplications it saves; the bounds likewise
  // (ccw_bound). The search keeps those of the sets it has read (FrameRow).
  // d T / d x_i in the frame, >= 0 by docs/theory.md section 3 (kappa = o cos phi);
  // max() only guards the rounding of cos phi for enormous friction. Looked
  // up by finger in the set's flat row: the closed form does it by finger.
  double frame(double coefficient) const { return std::max(0.0, orientation_ * coefficient); }
  double coefficient(std::size_t set, std::size_t finger) const {
    return frame(sets_->cone[set].coefficient(finger));
  }
  // Whether a box keeps every chain's order, min_gap apart.
  bool keeps_order(const PairBox& box) const;
  PairBox to_arc_length(const std::vector<double>& low_ends, double z) const;
  PairBox closed_form_box(std::size_t v, std::size_t w, double z) const;

  const ClosureModel* closure_;
  const DependentRows* sets_;
  int orientation_;
  double scale_;  // the length scale L
  std::vector<double> lo_, hi_;  // allowed intervals in the frame
  std::vector<std::vector<std::size_t>> chains_;  // shared-edge fingers by increasing frame coordinate
  double gap_;
  double cap_;
};

}  // namespace fcregions
