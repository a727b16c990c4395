#pragma once
// The contact-space box LP (GLPK): the largest box of contact positions, by
// its shortest side, on which one affine form stays >= 0 and another <= 0.
//
// Variables: a_i <= b_i, the region [a_i, b_i] of each finger, and z, the
// shortest region length. Maximise z subject to
//   b_i - a_i >= z                                  (every finger)
//   allowed[i].lo <= a_i,  b_i <= allowed[i].hi      (reach and workspace)
//   min over the box of `nonnegative` >= 0           (one linear constraint)
//   max over the box of `nonpositive` <= 0           (one linear constraint)
//   b_p + min_gap <= a_q                             (p just before q on a shared edge)
// An affine form c0 + sum c_i t_i takes its minimum over the box at the
// corner t_i = a_i where c_i > 0 and t_i = b_i where c_i < 0, so
// "nonnegative >= 0 on the whole box" is the single constraint
// c0 + sum_{c>0} c_i a_i + sum_{c<0} c_i b_i >= 0; likewise for `nonpositive`
// at the opposite corner. With nonnegative = sign * sigma and nonpositive =
// sign * epsilon this is the LP of one convex FC-subspace (lp.hpp); with
// nonnegative = T_v and nonpositive = T_w of docs/theory.md
// section 5 it is one pair of the global method.
//
// The gap constraints need the order of the fingers along each shared edge;
// `same_edge_orders` lists every order and the second `solve_box_lp` takes
// the best of them. Lengths are scaled by the length scale L inside, so
// every coefficient GLPK sees is of order one.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "model/affine.hpp"
#include "fcregions/problem.hpp"

namespace fcregions {

// For every edge that carries several fingers, those fingers by increasing
// arc length: the order the gap constraints follow.
using EdgeOrder = std::vector<std::vector<std::size_t>>;

// The fingers of each edge that carries several, in increasing finger index
// (an EdgeOrder in which every edge keeps the finger order).
EdgeOrder same_edge_groups(const std::vector<std::size_t>& edges);
// Every EdgeOrder: the product over shared edges of all orders of their
// fingers. One empty order when no edge is shared.
std::vector<EdgeOrder> same_edge_orders(const std::vector<std::size_t>& edges);
// The same, keeping only the orders of which every chain passes `keep`, in
// the same order as the filtered list: the chains are filtered edge by
// edge, so the product never holds an order that is dropped (2^16 of them,
// one kept, for 16 edges of two interchangeable fingers).
std::vector<EdgeOrder> same_edge_orders(const std::vector<std::size_t>& edges,
                                        const std::function<bool(const std::vector<std::size_t>&)>& keep);

// The largest common length z of regions laid along one edge in `chain`
// order, each inside its finger's interval of `within` (increasing along the
// chain), with `gap` between consecutive ones: the smallest, over the runs
// chain[p..q], of (within[chain[q]].hi - within[chain[p]].lo - (q - p) gap) /
// (q - p + 1). These are the only conditions of a chain of difference
// constraints, so z fits iff z <= the capacity.
double chain_capacity(const std::vector<Interval>& within, const std::vector<std::size_t>& chain, double gap);

struct BoxLp {
  std::vector<Interval> allowed;          // per finger
  std::vector<std::size_t> edges;         // per finger: the edge it touches
  double min_gap = 0.0;
  double length_scale = 1.0;              // L
  std::optional<AffineForm> nonnegative;  // must be >= 0 at its minimum over the box
  std::optional<AffineForm> nonpositive;  // must be <= 0 at its maximum over the box
  // Distance limits between two fingers of one edge, which are linear: the
  // distance is |s_i - s_j|, so a maximum D is b_j - a_i <= D and
  // b_i - a_j <= D, and a minimum d is a_q - b_p >= d for p before q in the
  // order (left out of the LP without gap constraints, a relaxation).
  std::vector<DistanceLimit> same_edge_limits;
};

// The box LP of a problem, without the two forms.
BoxLp box_lp_of(const Problem& problem, std::vector<Interval> allowed);

// pruned: the LP without gap constraints showed that no order can beat the
// bound it was asked to beat (min_length is that relaxed optimum, no box).
// failed: GLPK proved nothing (a pivot or time limit, a numerical failure;
// see `reason`): no box, and no claim that none exists.
enum class LpStatus { optimal, infeasible, pruned, failed };
std::string to_string(LpStatus s);

struct BoxLpSolution {
  LpStatus status = LpStatus::infeasible;
  double min_length = 0.0;    // z, when optimal
  std::vector<Interval> box;  // when optimal: within `allowed`, each side >= z
  EdgeOrder order;            // the order it was solved with
  int simplex_code = 0;       // glp_simplex's return code (0: solved)
  int glpk_status = 0;        // glp_get_status (GLP_OPT, GLP_NOFEAS, ...)
  std::size_t lps_solved = 0; // GLPK runs behind this answer
  std::string reason;         // when failed: what GLPK returned
};

// The LP for one order of the fingers on shared edges.
BoxLpSolution solve_box_lp(const BoxLp& lp, const EdgeOrder& order);

// The best over every order of `same_edge_orders(lp.edges)` (the first best
// one on ties). The LP without gap constraints bounds them all and is solved
// first when an edge is shared: when its optimum is not above `to_beat`, the
// answer is `pruned` and no order is tried. An order is also skipped when the
// allowed intervals of two consecutive fingers cannot even hold the gap.
BoxLpSolution solve_box_lp(const BoxLp& lp, double to_beat = -1.0);

}  // namespace fcregions
