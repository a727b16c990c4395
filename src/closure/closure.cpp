#include "fcregions/closure.hpp"

#include <glpk.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

#include "base/tolerance.hpp"
#include "closure/deciding_sets.hpp"
#include "geometry/directions.hpp"
#include "solvers/glpk_simplex.hpp"

namespace fcregions {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct TorqueLpResult {
  glpk::Run run;               // proves an optimum, or nothing
  bool started = false;        // from the basis of the start's triple
  double objective = 0.0;      // GLPK's optimum of the LP solved (m, relative to the length scale)
  double m = 0.0;              // m recomputed at the solver's point: the least of `values`
  double y_norm = 0.0;         // |y| at the optimum, in the problem's frame
  std::vector<double> t;       // optimal contact positions (problem units)
  std::vector<double> values;  // each primitive's row, -(f . y + sign tau(t) / L), at the optimum
  std::size_t rows = 0;        // the LP's rows of primitives (all, or a set's and those added)
};

// Coordinates of the force plane in which the forces' second moment is the
// identity: principal axes e1, e2 of sum f f^T, each divided by the forces'
// rms component along it. The LP's direction y enters only through y . f, so
// the LP in y' = (s1 y . e1, s2 y . e2) with forces (f . e1 / s1, f . e2 / s2)
// is the same LP. It matters when the forces are nearly collinear (a needle
// whose edges are all within 1e-9 rad of one direction): the separating y
// then has components of order 1 / angle, which the simplex's tolerances
// cannot tell from unboundedness, while y' stays of order one.
struct ForceFrame {
  Vec2 e1, e2;
  double s1 = 1.0, s2 = 1.0;
  Vec2 force(const Vec2& f) const { return {f.dot(e1) / s1, f.dot(e2) / s2}; }
  Vec2 direction(double y1, double y2) const { return e1 * (y1 / s1) + e2 * (y2 / s2); }
};

// Nothing when the forces have no spread across their principal axis (they
// are collinear, which forces_span_plane has ruled out unless it underflows).
std::optional<ForceFrame> whitened_frame(const GraspModel& model) {
  double xx = 0, xy = 0, yy = 0;
  for (const Primitive& p : model.primitives) {
    xx += p.force.x() * p.force.x();
    xy += p.force.x() * p.force.y();
    yy += p.force.y() * p.force.y();
  }
  const double theta = std::atan2(2 * xy, xx - yy) / 2;
  ForceFrame frame;
  frame.e1 = Vec2(std::cos(theta), std::sin(theta));
  frame.e2 = Vec2(-frame.e1.y(), frame.e1.x());
  // The spread along each axis from the components themselves, not from the
  // moment matrix's eigenvalues: no cancellation when one is tiny.
  double m1 = 0, m2 = 0;
  for (const Primitive& p : model.primitives) {
    m1 += std::pow(p.force.dot(frame.e1), 2);
    m2 += std::pow(p.force.dot(frame.e2), 2);
  }
  const double count = static_cast<double>(model.primitives.size());
  frame.s1 = std::sqrt(m1 / count);
  frame.s2 = std::sqrt(m2 / count);
  if (!(frame.s1 > 0) || !(frame.s2 > 0)) return std::nullopt;
  return frame;
}

// A lower bound on min over unit u of max_j u . f_j (the forces in `frame`):
// every u is within half the largest angular gap g of some force, so the
// bound is the shortest force times cos(g / 2). Zero or less when the forces
// do not measurably span the plane positively.
double spanning_depth(const GraspModel& model, const ForceFrame& frame) {
  std::vector<double> angles;
  double shortest = std::numeric_limits<double>::infinity();
  for (const Primitive& p : model.primitives) {
    const Vec2 f = frame.force(p.force);
    angles.push_back(std::atan2(f.y(), f.x()));
    shortest = std::min(shortest, f.norm());
  }
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + 2 * kPi - angles.back();
  for (std::size_t i = 1; i < angles.size(); ++i) gap = std::max(gap, angles[i] - angles[i - 1]);
  return shortest * std::cos(gap / 2);
}

// The basis of a dependent triple's rows at their bounds: y and m basic
// (they solve the three rows as equations: the forces of a dependent triple
// are not collinear, so the three rows (f, 1) are independent), every
// other row basic, every t at the bound torque_lp put it. At the corner
// where the optimum lies, the triple with the largest -sign * (the LP's
// right-hand side) there, T_v for case (B) and -T_w for (C), is the dual's
// optimal vertex (closure_model.hpp: the LP's dual is the maximum over the
// normalised dependent weights), so that basis is optimal; GLPK checks it
// as it would any other (its own factorisation, its primal and dual
// feasibility within kSolver) and pivots on where it is not.
// False (nothing set) when `set` is not a triple of the LP's rows (`rows`:
// the primitive of each).
bool start_at_set(glp_prob* lp, const SetMembers& set, const std::vector<std::uint32_t>& rows) {
  if (set.count != 3) return false;
  int at[3];
  for (std::size_t k = 0; k < 3; ++k) {
    const auto row = std::find(rows.begin(), rows.end(), set.index[k]);
    if (row == rows.end()) return false;
    at[k] = static_cast<int>(row - rows.begin()) + 1;
  }
  for (int c = 1; c <= 3; ++c) glp_set_col_stat(lp, c, GLP_BS);
  for (int r : at) glp_set_row_stat(lp, r, GLP_NU);
  return true;
}

// `lp` with the rows of `rows` primitives and the two that bound y, and the
// columns (y, m, t) of `model`: one problem serves every LP of a
// certificate (the set's rows, the full LP, a rerun), since torque_lp sets
// every bound, coefficient and status. Made afresh for each LP on a set's
// rows, the problem and its factorisation's storage had been a third of
// GLPK's time at 24 primitive wrenches.
void shape_for(glp_prob* lp, const GraspModel& model, std::size_t rows) {
  const int want = static_cast<int>(rows) + 2, have = glp_get_num_rows(lp);
  if (have < want) glp_add_rows(lp, want - have);
  if (have > want) {
    std::vector<int> gone{0};  // GLPK's lists start at 1
    for (int r = want + 1; r <= have; ++r) gone.push_back(r);
    glp_del_rows(lp, have - want, gone.data());
  }
  const int columns = 3 + static_cast<int>(model.finger_count);
  if (glp_get_num_cols(lp) < columns) glp_add_cols(lp, columns - glp_get_num_cols(lp));
}

// Case (B) (sign = +1) or (C) (sign = -1) of closure.hpp, in coordinates
// scaled by the length scale L and by `frame` so that every coefficient is of
// order one; from the basis of `start` when it is a triple (deciding_sets.hpp).
// The rows of the primitives `rows` (every one, or a set's: then a
// relaxation, torque_lp_of_set), and the two that bound y. `lp` is a
// problem of the LP's shape: made for the first LP of a certificate, and
// filled again for the others (every bound, coefficient and status is set
// here; a problem made afresh for each LP cost 1.7 of the 4.4 us an LP took
// at 8 primitive wrenches).
TorqueLpResult torque_lp(glp_prob* lp, const GraspModel& model, const ForceFrame& frame, double depth,
                         const std::vector<Interval>& box, int sign, const std::vector<std::uint32_t>& primitives,
                         const SetMembers& start) {
  const double L = model.length_scale;
  const int n = static_cast<int>(model.finger_count);
  const int rows = static_cast<int>(primitives.size());
  // Columns: 1 = y_x, 2 = y_y, 3 = m, 4 + i = t_i / L.
  glp_set_obj_dir(lp, GLP_MAX);
  for (int c = 1; c <= 3 + n; ++c) glp_set_obj_coef(lp, c, c == 3 ? 1.0 : 0.0);
  for (int c = 1; c <= 2; ++c) {
    glp_set_col_bnds(lp, c, GLP_FR, 0, 0);
    glp_set_col_stat(lp, c, GLP_NF);
  }
  // The simplex starts from the basis of the rows, every column at a bound
  // or, when free, at 0: y = 0, m at its own lower bound, and t at the
  // corner where the optimum lies. Every t_i enters its rows as
  // sign * kappa t_i, and kappa has the polygon's orientation for every
  // force (docs/theory.md section 3), so a larger t tightens every row when
  // sign * orientation > 0: then the low corner, else the high one (started
  // at the low corner, that LP moved every finger to its upper bound, a
  // pivot each: 69 pivots at N = 64 against 3, most of the certificate's
  // time). A lower bound on m at which that point satisfies every row makes
  // the start feasible, so GLPK has no feasibility phase to end: with
  // tolerances of kSolver that phase can stop a hair above them and call
  // this always-feasible LP infeasible (a turned square at friction 5 did).
  // From the high corner the bound holds at the low corner too, so the
  // standard basis that simplex() retries from is feasible as well. The
  // point is feasible, so the optimum is at least its m, and the bound
  // cuts nothing off.
  const bool start_high = sign * model.orientation < 0;
  for (int i = 0; i < n; ++i) {
    const double lo = box[i].lo / L, hi = box[i].hi / L;
    glp_set_col_bnds(lp, 4 + i, lo < hi ? GLP_DB : GLP_FX, lo, std::max(lo, hi));
    glp_set_col_stat(lp, 4 + i, !(lo < hi) ? GLP_NS : start_high ? GLP_NU : GLP_NL);
  }
  double m_floor = std::numeric_limits<double>::infinity();
  // The largest right-hand side less the torque term over the box, for the
  // bound on y below.
  double top = -std::numeric_limits<double>::infinity();
  for (const Primitive& p : model.primitives) {
    const Interval& t = box[p.finger];
    m_floor = std::min(m_floor, -sign * p.torque(t.lo) / L);
    if (start_high) m_floor = std::min(m_floor, -sign * p.torque(t.hi) / L);
    top = std::max({top, -sign * p.torque(t.lo) / L, -sign * p.torque(t.hi) / L});
  }
  m_floor -= 1.0;
  glp_set_col_bnds(lp, 3, GLP_LO, m_floor, 0);
  glp_set_col_stat(lp, 3, GLP_NL);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  ia.reserve(4 * rows + 3), ja.reserve(4 * rows + 3), ar.reserve(4 * rows + 3);
  auto put = [&](int r, int c, double v) { ia.push_back(r); ja.push_back(c); ar.push_back(v); };
  // Every point with m >= m_floor has f_j . y <= top - m_floor for all j,
  // and max_j f_j . y >= depth |y|, so |y| <= (top - m_floor) / depth there:
  // bounding y by that box cuts no point the optimum could be, and leaves
  // GLPK nothing to call unbounded. (Unbounded is what it said on a needle
  // whose forces span the plane by 1e-7 rad, where the optimal y is 6e6.)
  // The bounds are rows, not column bounds, so that y = 0 stays the start.
  const double y_bound = (top - m_floor) / depth;
  for (int c = 1; c <= 2; ++c) {
    put(rows + c, c, 1.0);
    glp_set_row_bnds(lp, rows + c, GLP_DB, -y_bound, y_bound);
    glp_set_row_stat(lp, rows + c, GLP_BS);
  }
  for (int r = 1; r <= rows; ++r) {
    const Primitive& p = model.primitives[primitives[r - 1]];
    const Vec2 f = frame.force(p.force);
    put(r, 1, f.x());
    put(r, 2, f.y());
    put(r, 3, 1.0);
    put(r, 4 + static_cast<int>(p.finger), sign * p.kappa);
    glp_set_row_bnds(lp, r, GLP_UP, 0, -sign * p.tau0 / L);
    glp_set_row_stat(lp, r, GLP_BS);
  }
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  TorqueLpResult out;
  out.rows = primitives.size();
  out.started = start_at_set(lp, start, primitives);
  out.run = glpk::simplex(lp);
  if (out.run.outcome == glpk::Outcome::optimal) {
    out.objective = glp_get_obj_val(lp);
    const Vec2 y = frame.direction(glp_get_col_prim(lp, 1), glp_get_col_prim(lp, 2));
    out.y_norm = y.norm();
    out.t.resize(n);
    for (int i = 0; i < n; ++i) out.t[i] = std::clamp(glp_get_col_prim(lp, 4 + i) * L, box[i].lo, box[i].hi);
    // Recompute m at the solver's (y, t), over every primitive, so that a
    // positive value is a genuine separating direction, not an artefact of
    // the solver's feasibility slack.
    out.m = std::numeric_limits<double>::infinity();
    out.values.reserve(model.primitives.size());
    for (const Primitive& p : model.primitives) {
      out.values.push_back(-(p.force.dot(y) + sign * p.torque(out.t[p.finger]) / L));
      out.m = std::min(out.m, out.values.back());
    }
  }
  if (out.run.attempts > 1) glp_unscale_prob(lp);  // the retry scaled it, for the next LP
  return out;
}

// How far GLPK's optimum may lie from m recomputed at its point, over the
// LP's own rows, for the two to be one optimum: GLPK keeps its rows
// within kSolver of their bounds on data of order one, so a few times
// that. More means a point GLPK's run did not really solve (a nearly
// singular start basis: a reviewer's started LPs on rows that decided
// nothing gave 0.086 for -6e-17): then the LP is solved on every row from
// the usual start.
constexpr double kStartSlack = 10 * tol::kSolver;

// Whether GLPK's optimum and m recomputed at its point over the LP's rows
// (`m`) are one: within kStartSlack, and the recomputation's own rounding
// (m is read from f . y in the problem's frame, known to about
// kLpRoundingUlps eps |y|, as certify_box's band has it), either way: an
// objective below m (a feasible point above GLPK's "optimum") is as wrong
// as one above it.
bool one_optimum(const TorqueLpResult& r, double m) {
  const double slack =
      kStartSlack + tol::kLpRoundingUlps * std::numeric_limits<double>::epsilon() * r.y_norm;
  return std::abs(r.objective - m) <= slack;
}

// The certifying LP on a set's rows first (docs/theory.md section 4,
// "On the deciding set's rows"): its optimum is at least the full LP's (a
// relaxation: fewer rows, the same y bounds), GLPK's objective an upper
// bound on the full LP's optimum; where every other primitive's row holds
// at the solver's (y, t) (t where GLPK left the columns of fingers without
// a row: at a bound) that point is feasible for the full LP, and m there
// (the least of every row, recomputed) a lower bound. Within kStartSlack of
// each other they pin the full LP's optimum, and the result is taken as its.
// Else the rows below the optimum's m are added, the lowest kRowsARound at
// a time, and the smaller LP solved again (rarely more than once), up to
// kMaxSetRows rows; nothing when that ends without a proven
// optimum, or GLPK's objective and m disagree, and the caller solves the
// full LP. At 128 primitive wrenches the full LP's rows made each run cost
// about 28 us with no pivot at all (GLPK's setup and factorisation).
constexpr std::size_t kRowsARound = 2;
constexpr std::size_t kMaxSetRows = 16;

std::optional<TorqueLpResult> torque_lp_of_set(glp_prob* lp, const GraspModel& model, const ForceFrame& frame,
                                               double depth, const std::vector<Interval>& box, int sign,
                                               const SetMembers& set) {
  if (set.count < 2 || model.primitives.size() < kSetRowsFrom) return std::nullopt;
  std::vector<std::uint32_t> rows(set.begin(), set.end());
  for (std::uint32_t m : rows)
    if (m >= model.primitives.size()) return std::nullopt;
  while (true) {
    shape_for(lp, model, rows.size());
    TorqueLpResult r = torque_lp(lp, model, frame, depth, box, sign, rows, set);
    if (r.run.outcome != glpk::Outcome::optimal) return std::nullopt;
    double in_lp = std::numeric_limits<double>::infinity();
    for (std::uint32_t m : rows) in_lp = std::min(in_lp, r.values[m]);
    if (!one_optimum(r, in_lp)) return std::nullopt;
    std::vector<std::pair<double, std::uint32_t>> below;
    for (std::uint32_t j = 0; j < r.values.size(); ++j)
      if (r.values[j] < in_lp && std::find(rows.begin(), rows.end(), j) == rows.end())
        below.emplace_back(r.values[j], j);
    if (below.empty()) return r;  // r.m = in_lp: one_optimum with GLPK's bound on the full LP
    if (rows.size() >= kMaxSetRows) return std::nullopt;
    std::sort(below.begin(), below.end());
    for (std::size_t k = 0; k < below.size() && k < kRowsARound && rows.size() < kMaxSetRows; ++k)
      rows.push_back(below[k].second);
  }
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
  // The directions in the order of their angles; they span the plane when
  // every gap between consecutive ones is below pi. A gap of pi is the
  // angle between two antiparallel directions, so it is told by the test of
  // an antiparallel pair (directions.hpp), not by the angles' difference:
  // the pair that bounds it is then a dependent pair, as dependent_sets
  // finds it, and no pair is critical here and inside a subspace there.
  // Away from pi (by more than kAngle) the angles tell the side robustly.
  std::vector<std::pair<double, Vec2>> by_angle;
  for (const Primitive& p : model.primitives) by_angle.emplace_back(std::atan2(p.force.y(), p.force.x()), p.force);
  std::sort(by_angle.begin(), by_angle.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  bool critical = false;
  for (std::size_t i = 0; i < by_angle.size(); ++i) {
    const auto& [from, f] = by_angle[i == 0 ? by_angle.size() - 1 : i - 1];
    const auto& [to, g] = by_angle[i];
    const double gap = i == 0 ? to + 2 * kPi - from : to - from;
    if (antiparallel(f, g)) critical = true;
    else if (gap > kPi) return Closure::not_fc;
  }
  return critical ? Closure::critical : Closure::fc;
}

ClosureVerdict certify_box(const GraspModel& model, const std::vector<Interval>& box) {
  return certify_box(model, box, DecidingSets{});
}

ClosureVerdict certify_box(const GraspModel& model, const std::vector<Interval>& box, const DecidingSets& start,
                           CertificateRuns* runs) {
  ClosureVerdict v;
  const Closure span = forces_span_plane(model);
  if (span != Closure::fc) {
    v.closure = box_is_point(box) ? span : Closure::not_fc;
    v.counter_example = midpoint(box);
    v.reason = "the force directions do not positively span the plane";
    return v;
  }
  v.forces_span = true;
  const auto unknown = [&v](const std::string& why) {
    v.closure = Closure::not_fc;
    v.solver_failed = true;
    v.reason = "unknown: the certifying LP proved nothing (" + why + ")";
    return v;
  };
  const std::optional<ForceFrame> frame = whitened_frame(model);
  const double depth = frame ? spanning_depth(model, *frame) : 0.0;
  if (!(depth > 0)) return unknown("the force directions have no measurable spread");
  double worst = -std::numeric_limits<double>::infinity();
  std::vector<double> worst_t;
  double y_norm = 0.0;
  // One problem for every LP of the certificate (shape_for).
  std::vector<std::uint32_t> every_row(model.primitives.size());
  for (std::uint32_t j = 0; j < every_row.size(); ++j) every_row[j] = j;
  const glpk::ProblemPtr lp(glp_create_prob(), glp_delete_prob);
  const auto full_lp = [&](int sign, const SetMembers& from) {
    shape_for(lp.get(), model, every_row.size());
    return torque_lp(lp.get(), model, *frame, depth, box, sign, every_row, from);
  };
  for (int sign : {+1, -1}) {
    const SetMembers& from = sign > 0 ? start.ccw : start.cw;
    std::optional<TorqueLpResult> of_set = torque_lp_of_set(lp.get(), model, *frame, depth, box, sign, from);
    TorqueLpResult r = of_set ? std::move(*of_set) : full_lp(sign, from);
    // A started run that proved nothing, or whose point is not its optimum's
    // (kStartSlack): the usual start has not been tried.
    if (r.started && !of_set && (r.run.outcome != glpk::Outcome::optimal || !one_optimum(r, r.m)))
      r = full_lp(sign, SetMembers{});
    if (runs) runs->lp[sign > 0 ? 0 : 1] = {r.started, r.run.pivots, r.rows};
    // The LP is feasible from its first basis and every variable is
    // bounded, so anything but an optimum is a run that proved nothing: no
    // verdict.
    if (r.run.outcome != glpk::Outcome::optimal) return unknown(glpk::describe(r.run));
    y_norm = std::max(y_norm, r.y_norm);
    if (r.m > worst) {
      worst = r.m;
      worst_t = r.t;
      v.reason = std::string("no combination of the finger forces makes a pure ") +
                 (sign > 0 ? "counter-clockwise" : "clockwise") + " torque";
    }
  }
  v.margin = -worst * model.length_scale;
  // The forces are unit vectors correct to a few ulps, and m is recomputed
  // from them in double, so m is known to about kLpRoundingUlps * eps * |y|
  // besides kMargin: that is the band in which the grasp is critical.
  const double band = tol::kMargin + tol::kLpRoundingUlps * std::numeric_limits<double>::epsilon() * y_norm;
  v.closure = classify(-worst, band);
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
