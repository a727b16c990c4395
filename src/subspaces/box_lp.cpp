#include "subspaces/box_lp.hpp"
#include "model/dependent_sets.hpp"

#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "solvers/glpk_simplex.hpp"

namespace fcregions {
namespace {

using GlpProblem = std::unique_ptr<glp_prob, decltype(&glp_delete_prob)>;

// One row of the LP: sum of (column, coefficient) pairs and its bounds.
struct Row {
  std::vector<std::pair<int, double>> terms;
  int type = GLP_LO;
  double lo = 0.0, hi = 0.0;
};

// The row "min over the box of f >= 0" (sense = +1) or "max over the box of
// f <= 0" (sense = -1), in columns a_i = 1 + i, b_i = 1 + n + i, scaled by L
// and divided by its largest coefficient. A torque moves with arc length at
// the rate cos(phi) (problem.hpp), so at high friction these rows are tiny
// next to the length rows (1e-4 at mu = 1e4), and GLPK cycles on such
// degenerate LPs (it pivoted forever on one at mu = 1e4); divided, the row
// is a length like every other row, and GLPK's tolerance bounds a length
// error (kSolver * L) rather than a torque error.
Row corner_row(const AffineForm& f, int sense, double L) {
  const int n = static_cast<int>(f.coef.size());
  double largest = 0;
  for (double c : f.coef) largest = std::max(largest, std::abs(c));
  const double unit = largest > 0 ? largest : 1.0;
  Row row;
  for (int i = 0; i < n; ++i) {
    const double c = f.coef[i];
    if (c == 0) continue;
    // The minimum takes a_i where c > 0, the maximum takes b_i there.
    const bool lower_end = (c > 0) == (sense > 0);
    row.terms.push_back({lower_end ? 1 + i : 1 + n + i, c / unit});
  }
  row.type = sense > 0 ? GLP_LO : GLP_UP;
  row.lo = row.hi = -f.constant / L / unit;
  return row;
}

}  // namespace

std::string to_string(LpStatus s) {
  switch (s) {
    case LpStatus::optimal: return "optimal";
    case LpStatus::infeasible: return "infeasible";
    case LpStatus::pruned: return "pruned";
    case LpStatus::failed: break;
  }
  return "failed";
}

EdgeOrder same_edge_groups(const std::vector<std::size_t>& edges) {
  std::map<std::size_t, std::vector<std::size_t>> by_edge;
  for (std::size_t i = 0; i < edges.size(); ++i) by_edge[edges[i]].push_back(i);
  EdgeOrder groups;
  for (auto& [edge, fingers] : by_edge)
    if (fingers.size() > 1) groups.push_back(std::move(fingers));
  return groups;
}

std::vector<EdgeOrder> same_edge_orders(const std::vector<std::size_t>& edges) {
  return same_edge_orders(edges, [](const std::vector<std::size_t>&) { return true; });
}

std::vector<EdgeOrder> same_edge_orders(const std::vector<std::size_t>& edges,
                                        const std::function<bool(const std::vector<std::size_t>&)>& keep) {
  std::vector<EdgeOrder> orders{{}};
  for (std::vector<std::size_t> group : same_edge_groups(edges)) {
    std::vector<EdgeOrder> next;
    do {
      if (!keep(group)) continue;
      for (EdgeOrder order : orders) {
        order.push_back(group);
        next.push_back(std::move(order));
      }
    } while (std::next_permutation(group.begin(), group.end()));
    orders = std::move(next);
  }
  return orders;
}

double chain_capacity(const std::vector<Interval>& within, const std::vector<std::size_t>& chain, double gap) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < chain.size(); ++p)
    for (std::size_t q = p; q < chain.size(); ++q) {
      const double count = static_cast<double>(q - p + 1);
      best = std::min(best, (within[chain[q]].hi - within[chain[p]].lo - (count - 1) * gap) / count);
    }
  return best;
}

BoxLp box_lp_of(const Problem& problem, std::vector<Interval> allowed) {
  BoxLp lp;
  lp.allowed = std::move(allowed);
  for (const Finger& f : problem.fingers) lp.edges.push_back(f.edge);
  lp.min_gap = problem.min_gap;
  lp.length_scale = problem.length_scale();
  return lp;
}

namespace {

// The LP of docs/methods.md ("lp") in GLPK, every length divided by L. Columns:
// a_i (1..n), b_i (n+1..2n), z (2n+1).
GlpProblem glpk_problem(const BoxLp& lp, const EdgeOrder& order) {
  const double L = lp.length_scale;
  const int n = static_cast<int>(lp.allowed.size());
  const int z = 2 * n + 1;
  GlpProblem p(glp_create_prob(), glp_delete_prob);
  glp_set_obj_dir(p.get(), GLP_MAX);
  glp_add_cols(p.get(), z);
  for (int i = 0; i < n; ++i) {
    const double lo = lp.allowed[i].lo / L, hi = lp.allowed[i].hi / L;
    for (int col : {1 + i, 1 + n + i}) glp_set_col_bnds(p.get(), col, lo < hi ? GLP_DB : GLP_FX, lo, std::max(lo, hi));
  }
  glp_set_col_bnds(p.get(), z, GLP_LO, 0.0, 0.0);
  glp_set_obj_coef(p.get(), z, 1.0);

  std::vector<Row> rows;
  for (int i = 0; i < n; ++i) rows.push_back({{{1 + n + i, 1.0}, {1 + i, -1.0}, {z, -1.0}}, GLP_LO, 0.0, 0.0});
  if (lp.nonnegative) rows.push_back(corner_row(*lp.nonnegative, +1, L));
  if (lp.nonpositive) rows.push_back(corner_row(*lp.nonpositive, -1, L));
  for (const std::vector<std::size_t>& chain : order)
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      const int before = static_cast<int>(chain[k]), after = static_cast<int>(chain[k + 1]);
      rows.push_back({{{1 + after, 1.0}, {1 + n + before, -1.0}}, GLP_LO, lp.min_gap / L, 0.0});
    }
  for (const DistanceLimit& d : lp.same_edge_limits) {
    const int i = static_cast<int>(d.i), j = static_cast<int>(d.j);
    if (d.max)
      for (const auto& [from, to] : {std::pair{i, j}, std::pair{j, i}})  // b_to - a_from <= D
        rows.push_back({{{1 + n + to, 1.0}, {1 + from, -1.0}}, GLP_UP, 0.0, *d.max / L});
    if (d.min)
      for (const std::vector<std::size_t>& chain : order) {
        const auto at = [&](std::size_t f) { return std::find(chain.begin(), chain.end(), f) - chain.begin(); };
        const auto pi = at(d.i), pj = at(d.j);
        if (pi == static_cast<std::ptrdiff_t>(chain.size()) || pj == static_cast<std::ptrdiff_t>(chain.size())) continue;
        const int before = pi < pj ? i : j, after = pi < pj ? j : i;  // a_after - b_before >= d
        rows.push_back({{{1 + after, 1.0}, {1 + n + before, -1.0}}, GLP_LO, *d.min / L, 0.0});
      }
  }
  glp_add_rows(p.get(), static_cast<int>(rows.size()));
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (const auto& [col, c] : rows[r].terms) {
      ia.push_back(static_cast<int>(r) + 1);
      ja.push_back(col);
      ar.push_back(c);
    }
    glp_set_row_bnds(p.get(), static_cast<int>(r) + 1, rows[r].type, rows[r].lo, rows[r].hi);
  }
  glp_load_matrix(p.get(), static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  return p;
}

// The optimal box, clamped into the allowed intervals, with the gap rows
// made exact: GLPK meets them only up to its tolerance, and regions on one
// edge must never overlap by a rounding error.
std::vector<Interval> optimal_box(glp_prob* p, const BoxLp& lp, const EdgeOrder& order) {
  const double L = lp.length_scale;
  const int n = static_cast<int>(lp.allowed.size());
  std::vector<Interval> box;
  for (int i = 0; i < n; ++i) {
    const Interval& allowed = lp.allowed[i];
    const double a = std::clamp(glp_get_col_prim(p, 1 + i) * L, allowed.lo, allowed.hi);
    const double b = std::clamp(glp_get_col_prim(p, 1 + n + i) * L, a, allowed.hi);
    box.push_back({a, b});
  }
  for (const std::vector<std::size_t>& chain : order)
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      Interval& next = box[chain[k + 1]];
      next.lo = std::min(std::max(next.lo, box[chain[k]].hi + lp.min_gap), next.hi);
    }
  return box;
}

}  // namespace

BoxLpSolution solve_box_lp(const BoxLp& lp, const EdgeOrder& order) {
  const GlpProblem p = glpk_problem(lp, order);
  BoxLpSolution s;
  s.order = order;
  s.lps_solved = 1;
  const glpk::Run run = glpk::simplex(p.get());
  s.simplex_code = run.simplex_code;
  s.glpk_status = run.status;
  if (run.outcome == glpk::Outcome::infeasible) {
    s.status = LpStatus::infeasible;
    return s;
  }
  // The LP is bounded (z is at most the shortest allowed interval), so an
  // unbounded answer is as much a failure as a stopped run.
  if (run.outcome != glpk::Outcome::optimal) {
    s.status = LpStatus::failed;
    s.reason = "GLPK failed: " + glpk::describe(run);
    return s;
  }
  s.status = LpStatus::optimal;
  s.min_length = glp_get_obj_val(p.get()) * lp.length_scale;
  s.box = optimal_box(p.get(), lp, order);
  return s;
}

BoxLpSolution solve_box_lp(const BoxLp& lp, double to_beat) {
  const std::vector<EdgeOrder> orders = same_edge_orders(lp.edges);
  if (orders.size() == 1 && orders.front().empty()) return solve_box_lp(lp, orders.front());
  const BoxLpSolution relaxed = solve_box_lp(lp, EdgeOrder{});
  if (relaxed.status != LpStatus::optimal) return relaxed;
  BoxLpSolution best = relaxed;
  best.status = LpStatus::pruned;
  best.box.clear();
  if (relaxed.min_length <= to_beat) return best;
  best.status = LpStatus::infeasible;
  best.min_length = 0.0;
  std::size_t solved = relaxed.lps_solved;
  for (const EdgeOrder& order : orders) {
    const bool can_hold_gaps = std::all_of(order.begin(), order.end(), [&](const std::vector<std::size_t>& chain) {
      for (std::size_t k = 0; k + 1 < chain.size(); ++k)
        if (lp.allowed[chain[k]].lo + lp.min_gap > lp.allowed[chain[k + 1]].hi) return false;
      return true;
    });
    if (!can_hold_gaps) continue;
    BoxLpSolution s = solve_box_lp(lp, order);
    solved += s.lps_solved;
    if (s.status == LpStatus::failed && best.status != LpStatus::optimal) best = s;
    if (s.status == LpStatus::optimal && (best.status != LpStatus::optimal || s.min_length > best.min_length))
      best = std::move(s);
  }
  best.lps_solved = solved;
  return best;
}

}  // namespace fcregions
