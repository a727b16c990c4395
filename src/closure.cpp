#include "fcregions/closure.hpp"

#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "fcregions/tolerance.hpp"
#include "glpk_simplex.hpp"

namespace fcregions {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct TorqueLpResult {
  glpk::Run run;               // proves an optimum or unboundedness, or nothing
  double m = 0.0;              // optimum, relative to the length scale
  std::vector<double> t;       // optimal contact positions (problem units)
};

// Case (B) (sign = +1) or (C) (sign = -1) of closure.hpp, in coordinates
// scaled by the length scale L so that every coefficient is of order one.
TorqueLpResult torque_lp(const GraspModel& model, const std::vector<Interval>& box, int sign) {
  const double L = model.length_scale;
  const int n = static_cast<int>(model.finger_count);
  const int rows = static_cast<int>(model.primitives.size());
  // Columns: 1 = y_x, 2 = y_y, 3 = m, 4 + i = t_i / L.
  std::unique_ptr<glp_prob, decltype(&glp_delete_prob)> lp(glp_create_prob(), glp_delete_prob);
  glp_set_obj_dir(lp.get(), GLP_MAX);
  glp_add_cols(lp.get(), 3 + n);
  for (int c = 1; c <= 3; ++c) glp_set_col_bnds(lp.get(), c, GLP_FR, 0, 0);
  glp_set_obj_coef(lp.get(), 3, 1.0);
  for (int i = 0; i < n; ++i) {
    const double lo = box[i].lo / L, hi = box[i].hi / L;
    glp_set_col_bnds(lp.get(), 4 + i, lo < hi ? GLP_DB : GLP_FX, lo, std::max(lo, hi));
  }
  glp_add_rows(lp.get(), rows);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  auto put = [&](int r, int c, double v) { ia.push_back(r); ja.push_back(c); ar.push_back(v); };
  for (int r = 1; r <= rows; ++r) {
    const Primitive& p = model.primitives[r - 1];
    put(r, 1, p.force.x());
    put(r, 2, p.force.y());
    put(r, 3, 1.0);
    put(r, 4 + static_cast<int>(p.finger), sign * p.kappa);
    glp_set_row_bnds(lp.get(), r, GLP_UP, 0, -sign * p.tau0 / L);
  }
  glp_load_matrix(lp.get(), static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  TorqueLpResult out;
  out.run = glpk::simplex(lp.get());
  if (out.run.outcome != glpk::Outcome::optimal) return out;
  const double yx = glp_get_col_prim(lp.get(), 1), yy = glp_get_col_prim(lp.get(), 2);
  out.t.resize(n);
  for (int i = 0; i < n; ++i)
    out.t[i] = std::clamp(glp_get_col_prim(lp.get(), 4 + i) * L, box[i].lo, box[i].hi);
  // Recompute m at the solver's (y, t) so that a positive value is a genuine
  // separating direction, not an artefact of the solver's feasibility slack.
  out.m = std::numeric_limits<double>::infinity();
  for (const Primitive& p : model.primitives)
    out.m = std::min(out.m, -(p.force.x() * yx + p.force.y() * yy + sign * p.torque(out.t[p.finger]) / L));
  return out;
}

bool box_is_point(const std::vector<Interval>& box) {
  return std::all_of(box.begin(), box.end(), [](const Interval& iv) { return iv.lo == iv.hi; });
}

std::vector<double> midpoint(const std::vector<Interval>& box) {
  std::vector<double> t;
  for (const Interval& iv : box) t.push_back((iv.lo + iv.hi) / 2);
  return t;
}

// A non-FC grasp in the open box near `t` (an LP optimum, often a corner),
// or `t` itself when the box is degenerate or no nearby inner point is
// clearly non-FC.
std::vector<double> pull_inside(const GraspModel& model, const std::vector<Interval>& box,
                                const std::vector<double>& t) {
  const std::vector<double> mid = midpoint(box);
  for (double lambda : {1e-3, 1e-6}) {
    std::vector<double> inner(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) inner[i] = t[i] + lambda * (mid[i] - t[i]);
    const ClosureVerdict verdict = grasp_verdict(model, inner);
    if (verdict.closure == Closure::not_fc && !verdict.solver_failed) return inner;
  }
  return t;
}

}  // namespace

std::string to_string(Closure c) {
  switch (c) {
    case Closure::fc: return "fc";
    case Closure::critical: return "critical";
    case Closure::not_fc: break;
  }
  return "not_fc";
}

Closure classify(double margin, double tolerance) {
  if (margin > tolerance) return Closure::fc;
  if (margin >= -tolerance) return Closure::critical;
  return Closure::not_fc;
}

Closure forces_span_plane(const GraspModel& model) {
  std::vector<double> angles;
  for (const Primitive& p : model.primitives) angles.push_back(std::atan2(p.force.y(), p.force.x()));
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + 2 * kPi - angles.back();
  for (std::size_t i = 1; i < angles.size(); ++i) gap = std::max(gap, angles[i] - angles[i - 1]);
  if (gap < kPi - tol::kAngle) return Closure::fc;
  if (gap <= kPi + tol::kAngle) return Closure::critical;
  return Closure::not_fc;
}

ClosureVerdict certify_box(const GraspModel& model, const std::vector<Interval>& box) {
  ClosureVerdict v;
  const Closure span = forces_span_plane(model);
  if (span != Closure::fc) {
    v.closure = box_is_point(box) ? span : Closure::not_fc;
    v.counter_example = midpoint(box);
    v.reason = "the force directions do not positively span the plane";
    return v;
  }
  v.forces_span = true;
  double worst = -std::numeric_limits<double>::infinity();
  std::vector<double> worst_t;
  for (int sign : {+1, -1}) {
    const TorqueLpResult r = torque_lp(model, box, sign);
    // The LP is always feasible (y = 0 and m very negative), so anything but
    // an optimum or unboundedness is a run that proved nothing: no verdict.
    if (r.run.outcome == glpk::Outcome::failed || r.run.outcome == glpk::Outcome::infeasible) {
      v.closure = Closure::not_fc;
      v.solver_failed = true;
      v.reason = "unknown: the certifying LP proved nothing (" + glpk::describe(r.run) + ")";
      return v;
    }
    const bool unbounded = r.run.outcome == glpk::Outcome::unbounded;
    if (unbounded || r.m > worst) {
      worst = unbounded ? std::numeric_limits<double>::infinity() : r.m;
      worst_t = unbounded ? midpoint(box) : r.t;
      v.reason = std::string("no combination of the finger forces makes a pure ") +
                 (sign > 0 ? "counter-clockwise" : "clockwise") + " torque";
    }
  }
  v.margin = -worst * model.length_scale;
  v.closure = classify(-worst, tol::kMargin);
  if (v.closure == Closure::fc) {
    v.reason.clear();
  } else if (v.closure == Closure::not_fc) {
    v.counter_example = box_is_point(box) ? worst_t : pull_inside(model, box, worst_t);
  } else {
    v.reason = "critical: the lines of action of some forces are concurrent";
  }
  return v;
}

ClosureVerdict grasp_verdict(const GraspModel& model, const std::vector<double>& s) {
  std::vector<Interval> box;
  for (double x : s) box.push_back({x, x});
  return certify_box(model, box);
}

}  // namespace fcregions
